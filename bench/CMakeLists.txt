add_executable(bench_decisions bench_decisions.cpp)
target_link_libraries(bench_decisions PRIVATE jamsim_baseline jamsim_bench_cases benchmark::benchmark jamsim_warnings)

add_executable(bench_runs bench_runs.cpp)
target_link_libraries(bench_runs PRIVATE jamsim_run benchmark::benchmark jamsim_warnings)
target_compile_definitions(bench_runs PRIVATE JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
