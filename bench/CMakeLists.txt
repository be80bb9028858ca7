# The plain baseline planner is a library of its own so that the tests can check the real
# planner against it (tests/test_baseline_planner.cpp). tests/ may have defined it already.
if(NOT TARGET jamsim_baseline)
  add_library(jamsim_baseline baseline_planner.cpp)
  target_link_libraries(jamsim_baseline PUBLIC jamsim_players PRIVATE jamsim_warnings)
endif()

add_executable(bench_decisions bench_decisions.cpp)
target_link_libraries(bench_decisions PRIVATE jamsim_baseline benchmark::benchmark jamsim_warnings)

add_executable(bench_runs bench_runs.cpp)
target_link_libraries(bench_runs PRIVATE jamsim_sim benchmark::benchmark jamsim_warnings)
target_compile_definitions(bench_runs PRIVATE JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
