# The event kernel: below everything else (it knows event payloads, not processes).
add_library(jamsim_kernel kernel.cpp)
target_include_directories(jamsim_kernel PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(jamsim_kernel PUBLIC Eigen3::Eigen PRIVATE jamsim_warnings)

# Scenario loading, trace and series writers, the run wiring: above agents and players.
add_library(jamsim_sim
  scenario_loader.cpp
  recorder.cpp
  simulation.cpp
  peer_link.cpp
  peer_token.cpp
  cosim_session.cpp
  external_swarm.cpp
  trace_reader.cpp
  commands.cpp
  analyze.cpp
)
target_link_libraries(jamsim_sim
  PUBLIC jamsim_players jamsim_agents jamsim_kernel nlohmann_json::nlohmann_json spdlog::spdlog
  PRIVATE yaml-cpp jamsim_warnings)

add_executable(jamsim main.cpp)
target_link_libraries(jamsim PRIVATE jamsim_sim CLI11::CLI11 jamsim_warnings)
