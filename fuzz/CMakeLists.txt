# libFuzzer targets (JAMSIM_FUZZ=ON, clang only): one per parser of outside input. Each links the
# smallest library that holds its parser; scripts/fuzz.sh builds and runs them on fuzz/corpus/.
function(jamsim_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} jamsim_warnings)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  target_compile_definitions(fuzz_${name} PRIVATE JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

jamsim_fuzz_target(scenario jamsim_scenario)
jamsim_fuzz_target(plan_reply jamsim_scenario)
jamsim_fuzz_target(state_reply jamsim_cosim)
jamsim_fuzz_target(peer_endpoint jamsim_cosim)
jamsim_fuzz_target(hello jamsim_cosim)
jamsim_fuzz_target(trace jamsim_cli)
jamsim_fuzz_target(study jamsim_study)
jamsim_fuzz_target(set jamsim_scenario)
