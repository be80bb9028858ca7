add_executable(bench_decisions bench_decisions.cpp)
target_link_libraries(bench_decisions PRIVATE jamsim_baseline jamsim_bench_cases benchmark::benchmark jamsim_warnings)

add_executable(bench_runs bench_runs.cpp)
target_link_libraries(bench_runs PRIVATE jamsim_run benchmark::benchmark jamsim_warnings)
target_compile_definitions(bench_runs PRIVATE JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The gap table of docs/planner.md: approximate planners against exact (a plain program).
add_executable(planner_gap planner_gap.cpp)
target_link_libraries(planner_gap PRIVATE jamsim_players_search jamsim_warnings)
