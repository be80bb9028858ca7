include(GoogleTest)

# One binary per source file; the folders mirror the source tree, and each test links the
# smallest library it needs (so a test of the model cannot lean on the application). The support
# headers follow the same layers: graphs.hpp (agents), snapshots.hpp and random_game.hpp
# (players), run.hpp, random_scenario.hpp and scenarios.hpp (app), commands.hpp (cli).
function(jamsim_test src)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main
                                        jamsim_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "JAMSIM_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  set_property(GLOBAL APPEND PROPERTY JAMSIM_LISTED_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/${src})
endfunction()

jamsim_test(sim/test_kernel.cpp jamsim_kernel)

jamsim_test(agents/test_mask.cpp jamsim_agents)
jamsim_test(agents/test_edge_set.cpp jamsim_agents)
jamsim_test(agents/test_graph.cpp jamsim_agents)
jamsim_test(agents/test_clustering.cpp jamsim_agents)
jamsim_test(agents/test_consensus.cpp jamsim_agents)
jamsim_test(agents/test_link_model.cpp jamsim_agents)
jamsim_test(agents/test_connectivity.cpp jamsim_agents)
jamsim_test(agents/test_random.cpp jamsim_agents_generate)
jamsim_test(agents/generate/test_generate_network.cpp jamsim_agents_generate)
jamsim_test(agents/generate/test_network_weights.cpp jamsim_agents_generate)
jamsim_test(agents/generate/test_geometry_gains.cpp jamsim_agents_generate)

jamsim_test(players/test_energy_schedule.cpp jamsim_players_core)
jamsim_test(players/test_action_check.cpp jamsim_players_core)
jamsim_test(players/codec/test_json_codec.cpp jamsim_players_codec)
jamsim_test(players/game/test_tie_break.cpp jamsim_players_game)
jamsim_test(players/game/test_jam_game.cpp jamsim_players_game)
jamsim_test(players/game/test_disagreement_bound.cpp jamsim_players_game)
jamsim_test(players/search/test_planner.cpp jamsim_players_search)
jamsim_test(players/search/test_fast_rules.cpp jamsim_players_search)
jamsim_test(players/search/test_local_game.cpp jamsim_players_search)
jamsim_test(players/search/test_planner_paper_equations.cpp jamsim_players_search)
jamsim_test(players/search/test_planner_conformance.cpp jamsim_baseline)
jamsim_test(players/search/test_baseline_planner.cpp jamsim_baseline jamsim_bench_cases)
jamsim_test(players/search/test_approximate_planners.cpp jamsim_players_search)
jamsim_test(players/process/test_player_process.cpp jamsim_run)

jamsim_test(app/scenario/test_scenario_generate.cpp jamsim_scenario)
jamsim_test(app/scenario/test_scenario_loader.cpp jamsim_scenario)
jamsim_test(app/scenario/test_scenario_errors.cpp jamsim_scenario)
jamsim_test(app/scenario/test_strategies.cpp jamsim_run)
jamsim_test(app/scenario/test_link_models.cpp jamsim_run)
jamsim_test(app/scenario/test_yaml_reader.cpp jamsim_scenario)
jamsim_test(app/study/test_study_file.cpp jamsim_study)
jamsim_test(app/study/test_canonical.cpp jamsim_study)
jamsim_test(app/study/test_run_plan.cpp jamsim_study)
jamsim_test(app/study/test_check_study.cpp jamsim_study)
jamsim_test(app/scenario/test_scenario_overrides.cpp jamsim_scenario)
jamsim_test(app/cosim/test_cosim.cpp jamsim_cli)
jamsim_test(app/cosim/test_hello.cpp jamsim_cosim)
jamsim_test(app/trace/test_trace_io.cpp jamsim_cli jamsim_version)
jamsim_test(app/trace/test_recorder.cpp jamsim_run jamsim_version)
jamsim_test(app/trace/test_recorder_scale.cpp jamsim_run)
jamsim_test(app/trace/test_trace_diff.cpp jamsim_trace)
jamsim_test(app/trace/test_decision_method_fields.cpp jamsim_run)
jamsim_test(app/run/test_golden_traces.cpp jamsim_run)
jamsim_test(app/run/test_planner_limits.cpp jamsim_cli)
jamsim_test(app/run/test_plots.cpp jamsim_run)
jamsim_test(app/study/test_plot_study.cpp)
jamsim_test(app/run/test_overridden_runs.cpp jamsim_run)
jamsim_test(app/run/test_planner_properties.cpp jamsim_run)
jamsim_test(app/analyze/test_analysis.cpp jamsim_analyze jamsim_cli)
jamsim_test(app/analyze/test_implications.cpp jamsim_analyze)
jamsim_test(app/analyze/test_trace_checks.cpp jamsim_analyze)
jamsim_test(app/study/test_results_layout.cpp jamsim_study)
jamsim_test(app/study/test_results_resume.cpp jamsim_study)
jamsim_test(app/study/test_study_merge.cpp jamsim_study)
jamsim_test(app/study/test_study_executor.cpp jamsim_study)
jamsim_test(app/study/test_selection.cpp jamsim_study)
jamsim_test(app/study/test_study_manifest.cpp jamsim_study nlohmann_json::nlohmann_json)
jamsim_test(app/study/test_progress_line.cpp jamsim_study)
jamsim_test(app/study/test_study_memory.cpp jamsim_study)
jamsim_test(app/study/test_run_metrics.cpp jamsim_study jamsim_cli)
# The MPI side of studies without MPI (app/study/mpi_none.cpp), built in every build so that its
# refusal to run under mpirun is tested where mpirun exists.
add_library(jamsim_study_mpi_none STATIC ${CMAKE_SOURCE_DIR}/app/study/mpi_study.cpp
            ${CMAKE_SOURCE_DIR}/app/study/mpi_none.cpp)
target_link_libraries(jamsim_study_mpi_none PUBLIC jamsim_study PRIVATE jamsim_warnings)
jamsim_test(app/study/test_study_mpi_none.cpp jamsim_study_mpi_none)
# A study under `mpirun -n 2 --oversubscribe`: the test starts mpi_study_driver with mpirun, with
# OpenMPI's allow-run-as-root variables in mpirun's environment only (it refuses root otherwise),
# and LeakSanitizer's suppressions of what libmpi and its plugins keep until exit (lsan-mpi.supp).
if(JAMSIM_MPI)
  add_executable(mpi_study_driver app/study/mpi_study_driver.cpp)
  target_link_libraries(mpi_study_driver PRIVATE jamsim_study_mpi jamsim_warnings)
  target_include_directories(mpi_study_driver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(test_study_mpi app/study/test_study_mpi.cpp)
  target_link_libraries(test_study_mpi PRIVATE jamsim_study GTest::gtest GTest::gtest_main
                                               jamsim_warnings)
  target_include_directories(test_study_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_study_mpi PRIVATE
                             JAMSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}"
                             JAMSIM_MPI_DRIVER="$<TARGET_FILE:mpi_study_driver>")
  add_dependencies(test_study_mpi mpi_study_driver jamsim)
  target_compile_definitions(test_study_mpi PRIVATE JAMSIM_COMMAND="$<TARGET_FILE:jamsim>"
                                                    JAMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_definitions(test_study_mpi PRIVATE
                             JAMSIM_LSAN_MPI="${CMAKE_CURRENT_SOURCE_DIR}/app/study/lsan-mpi.supp")
  gtest_discover_tests(test_study_mpi DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
set_property(GLOBAL APPEND PROPERTY JAMSIM_LISTED_TESTS
             ${CMAKE_CURRENT_SOURCE_DIR}/app/study/test_study_mpi.cpp)
jamsim_test(app/view/test_view_command.cpp jamsim_view)
# `jamsim view` as a build without Node.js has it (app/view/no_viewer.cpp), built in every build.
add_library(jamsim_view_none STATIC ${CMAKE_SOURCE_DIR}/app/view/view_command.cpp
            ${CMAKE_SOURCE_DIR}/app/view/page_data.cpp ${CMAKE_SOURCE_DIR}/app/view/no_viewer.cpp)
target_include_directories(jamsim_view_none PUBLIC ${CMAKE_BINARY_DIR}/include/jamsim_view)
target_link_libraries(jamsim_view_none PUBLIC jamsim_trace PRIVATE jamsim_run fmt::fmt
                      nlohmann_json::nlohmann_json jamsim_warnings)
jamsim_test(app/view/test_view_without_viewer.cpp jamsim_view_none)
jamsim_test(app/cli/test_commands.cpp jamsim_cli)
jamsim_test(app/cli/test_generated_run.cpp jamsim_cli)
jamsim_test(app/cli/test_edge_sets_past_64.cpp jamsim_analyze jamsim_cli)
jamsim_test(app/cli/test_error_kinds.cpp jamsim_cli)
jamsim_test(app/cli/test_input_boundary.cpp jamsim_cli jamsim_version)
jamsim_test(app/cli/test_set_option.cpp jamsim_cli)
jamsim_test(app/cli/test_sweep_command.cpp jamsim_cli)
jamsim_test(app/cli/test_trace_diff_command.cpp jamsim_cli)
# The command line itself too: `diff` must reach the subcommand, not `trace`'s FILE.
add_dependencies(test_trace_diff_command jamsim)
target_compile_definitions(test_trace_diff_command PRIVATE JAMSIM_COMMAND="$<TARGET_FILE:jamsim>")

# A test file not listed above still builds and runs (against the whole application), so a new
# test is never silently skipped; list it above with its smallest library.
file(GLOB_RECURSE JAMSIM_TEST_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
get_property(listed GLOBAL PROPERTY JAMSIM_LISTED_TESTS)
foreach(src ${JAMSIM_TEST_SOURCES})
  if(NOT ${CMAKE_CURRENT_SOURCE_DIR}/${src} IN_LIST listed)
    jamsim_test(${src} jamsim_cli jamsim_version)
  endif()
endforeach()

add_subdirectory(layering)

# The installed package builds a custom strategy in a project of its own.
# Under the sanitizers the installed libraries need the same flags in the scratch project.
set(JAMSIM_SCRATCH_FLAGS)
if(JAMSIM_SANITIZE)
  set(JAMSIM_SCRATCH_FLAGS "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
                           "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME Install.ScratchProjectBuildsAStrategyAgainstTheInstalledPackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${JAMSIM_SCRATCH_FLAGS})
set_tests_properties(Install.ScratchProjectBuildsAStrategyAgainstTheInstalledPackage
                     PROPERTIES TIMEOUT 300)

# The viewer's page in a real browser (tests/browser, docs/viewer.md): Debian's Chromium driven by
# python3-selenium (Debian's python3, where apt installs selenium). Skipped (exit 77), not passed,
# where Chromium, chromedriver or selenium is missing or jamsim was built without the viewer.
find_program(JAMSIM_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(JAMSIM_SYSTEM_PYTHON3 NAMES python3)
add_test(NAME Browser.ViewerPagesInHeadlessChromium
         COMMAND ${JAMSIM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/browser/test_viewer.py
                 $<TARGET_FILE:jamsim> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/browser)
set_tests_properties(Browser.ViewerPagesInHeadlessChromium PROPERTIES LABELS browser
                     SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# Formatting is part of the suite where clang-format is installed (scripts/setup.sh installs it).
find_program(JAMSIM_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(JAMSIM_CLANG_FORMAT AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  add_test(NAME Format.EveryTrackedFileMatchesClangFormat
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-format.sh ${JAMSIM_CLANG_FORMAT})
endif()
