# The application, one folder per concern, bottom up: errors, text <- scenario <- cosim <- trace
# (the recorder) <- run <- analyze <- study (`jamsim sweep`) <- cli (the subcommands and the `jamsim`
# executable).
configure_file(cli/version.hpp.in ${CMAKE_BINARY_DIR}/generated/app/version.hpp @ONLY)
add_library(jamsim_version INTERFACE)
target_include_directories(jamsim_version INTERFACE $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)

jamsim_library(jamsim_errors app/errors)
target_link_libraries(jamsim_errors INTERFACE jamsim_players_core)

jamsim_library(jamsim_text app/text)

jamsim_library(jamsim_scenario app/scenario scenario/yaml_reader.cpp scenario/scenario_loader.cpp
               scenario/scenario_network.cpp scenario/scenario_generate.cpp scenario/scenario_script.cpp
               scenario/scenario_overrides.cpp
               scenario/endpoint.cpp scenario/peer_token.cpp scenario/strategies.cpp
               scenario/link_models.cpp)
target_link_libraries(jamsim_scenario PUBLIC jamsim_players jamsim_agents_generate jamsim_errors jamsim_text
                      PRIVATE yaml-cpp)

jamsim_library(jamsim_cosim app/cosim cosim/hello.cpp cosim/listener.cpp cosim/peer_link.cpp
               cosim/cosim_session.cpp cosim/external_swarm.cpp)
target_link_libraries(jamsim_cosim PUBLIC jamsim_scenario jamsim_agents_process Boost::boost
                      nlohmann_json::nlohmann_json Threads::Threads)

jamsim_library(jamsim_trace app/trace trace/recorder.cpp trace/line_writer.cpp trace/trace_record.cpp
               trace/trace_diff.cpp trace/trace_diff_fields.cpp trace/trace_diff_report.cpp)
target_link_libraries(jamsim_trace PUBLIC jamsim_cosim jamsim_players_process
                      nlohmann_json::nlohmann_json fmt::fmt PRIVATE jamsim_version)

jamsim_library(jamsim_run app/run run/simulation.cpp)
target_link_libraries(jamsim_run PUBLIC jamsim_trace spdlog::spdlog)

jamsim_library(jamsim_analyze app/analyze analyze/analyze.cpp analyze/paper_facts.cpp
               analyze/read_trace.cpp analyze/trace_checks.cpp analyze/implication_rules.cpp
               analyze/implications.cpp analyze/judge.cpp analyze/report_json.cpp
               analyze/report_text.cpp analyze/run_theory.cpp)
target_link_libraries(jamsim_analyze PUBLIC jamsim_trace PRIVATE fmt::fmt)

# `jamsim view` (docs/viewer.md): the page built from viewer/ at build time and compiled in.
include(${CMAKE_SOURCE_DIR}/cmake/JamsimViewer.cmake)
jamsim_library(jamsim_view app/view view/view_command.cpp view/page_data.cpp ${JAMSIM_VIEWER_SOURCE})
target_link_libraries(jamsim_view PUBLIC jamsim_trace PRIVATE jamsim_run fmt::fmt
                      nlohmann_json::nlohmann_json)

# Studies (`jamsim sweep`, docs/studies.md): the study file, its runs' points, seeds and draws; the
# results file, its manifest, resume, selections, merge and the executor; each run's metrics (its summary and the theory's side).
jamsim_library(jamsim_study app/study study/study.cpp study/study_file.cpp study/canonical.cpp
               study/canonical_yaml.cpp study/run_seed.cpp
               study/draws.cpp study/run_plan.cpp study/check_study.cpp study/list_lengths.cpp
               study/run_list.cpp study/results_layout.cpp study/results_writer.cpp
               study/results_scan.cpp study/manifest.cpp study/selection.cpp study/merge.cpp
               study/executor.cpp study/run_dispatcher.cpp study/stop_signals.cpp study/progress_line.cpp
               study/study_runner.cpp study/input_error_at.cpp study/run_metrics.cpp
               study/study_run.cpp)
target_link_libraries(jamsim_study PUBLIC jamsim_scenario jamsim_errors jamsim_analyze
                      PRIVATE jamsim_run fmt::fmt yaml-cpp Boost::boost nlohmann_json::nlohmann_json
                              Threads::Threads)
# The draws' formula rounds after each operation (docs/studies.md); a fused multiply-add would not.
set_source_files_properties(study/draws.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# Studies over MPI ranks: the only target that links MPI. Without MPI the same API, a world of one
# rank (app/study/mpi_none.cpp).
if(JAMSIM_MPI)
  add_library(jamsim_study_mpi STATIC study/mpi_study.cpp study/mpi_session.cpp
              study/mpi_executor.cpp)
  target_link_libraries(jamsim_study_mpi PRIVATE MPI::MPI_CXX)
else()
  add_library(jamsim_study_mpi STATIC study/mpi_study.cpp study/mpi_none.cpp)
endif()
target_link_libraries(jamsim_study_mpi PUBLIC jamsim_study PRIVATE jamsim_warnings Threads::Threads)
add_library(jamsim::study_mpi ALIAS jamsim_study_mpi)

jamsim_library(jamsim_cli app/cli cli/commands.cpp cli/trace_command.cpp cli/trace_diff_command.cpp
               cli/sweep_command.cpp)
target_link_libraries(jamsim_cli PUBLIC jamsim_run jamsim_analyze jamsim_study
                      PRIVATE jamsim_study_mpi fmt::fmt)

add_executable(jamsim cli/main.cpp)
set_target_properties(jamsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(jamsim PRIVATE jamsim_cli jamsim_view jamsim_version CLI11::CLI11 jamsim_warnings)
