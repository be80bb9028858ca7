add_library(jamsim_players
  schedule.cpp
  player_process.cpp
  scripted_strategy.cpp
  external_strategy.cpp
  jam_game.cpp
  rolling_horizon.cpp
)
target_link_libraries(jamsim_players PUBLIC jamsim_agents jamsim_kernel Boost::boost Threads::Threads spdlog::spdlog
                      nlohmann_json::nlohmann_json
                      PRIVATE jamsim_warnings)
