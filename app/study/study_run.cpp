#include "app/study/study_run.hpp"

#include <chrono>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "app/errors/input_error.hpp"
#include "app/run/simulation.hpp"
#include "app/run/staged_file.hpp"
#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario.hpp"
#include "app/study/run_metrics.hpp"

namespace jamsim::study {
namespace {

RunResult refused(RunStatus status, const std::string& why) {
  RunResult r;
  r.status = status;
  r.error = why;
  return r;
}

// A study runs many copies of one scenario at once, possibly on many machines: a peer could not
// be told which run to join, so a point whose players or swarm connect is not a study's run.
std::optional<std::string> needs_a_peer(const Scenario& s) {
  if (s.dynamics == Scenario::Dynamics::external)
    return "network.dynamics: external: a study runs no external process";
  for (const Role r : {Role::attacker, Role::defender})
    if (s.player(r).strategy->traits.takes_peer)
      return std::string(to_string(r)) + ".strategy: " + to_string(s.player(r).strategy) +
             ": a study runs no external process";
  return std::nullopt;
}

// Written under a temporary name and renamed, so a kill never leaves half a scenario.
void write_file(const std::string& path, const std::string& text) {
  StagedFile staged(path, /*stage=*/true);
  std::ofstream out(staged.open_path(), std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    staged.discard();
    throw std::runtime_error(path + ": cannot write");
  }
  if (!staged.keep()) throw std::runtime_error(path + ": cannot rename into place");
}

}  // namespace

RunResult run_point(const StudyRun& study, const RunPoint& point) {
  const std::vector<Override> overrides = study.plan->overrides(point);
  const std::string id = std::to_string(point.id);
  if (!study.scenarios_dir.empty())
    write_file(study.scenarios_dir + "/" + id + ".yaml",
               resolved_scenario_text(study.scenario_text, study.scenario_path, overrides));
  Scenario scenario;
  try {
    scenario = parse_scenario(study.scenario_text, study.scenario_path, overrides);
  } catch (const InputError& e) {
    // An error located at a study's value names its key alone: where the value sits in the
    // study file changes when the study grows, and a resumed row must read as a fresh one.
    if (e.file() != study.scenario_path)
      return refused(RunStatus::invalid,
                     e.key().empty() ? e.message() : e.key() + ": " + e.message());
    return refused(RunStatus::invalid, e.what());
  }
  if (const auto why = needs_a_peer(scenario)) return refused(RunStatus::invalid, *why);
  try {
    check_runnable(scenario, scenario.steps);
  } catch (const UnsupportedError& e) {
    return refused(RunStatus::failed, e.what());
  }

  std::unique_ptr<FileLineWriter> trace;
  if (!study.traces_dir.empty())
    trace = std::make_unique<FileLineWriter>(study.traces_dir + "/" + id + ".trace.jsonl");
  RunOptions options;
  options.command = study.command;
  RunResult result;
  const auto start = std::chrono::steady_clock::now();
  RunSummary summary;
  try {
    summary = run_simulation(scenario, options, trace.get(), nullptr);
  } catch (const std::exception& e) {
    result = refused(RunStatus::failed, e.what());
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  if (trace)
    if (const std::string problem = trace->close(); !problem.empty())
      throw std::runtime_error(problem);
  if (result.status != RunStatus::ok) return result;

  const RunMetrics metrics = metrics_of(scenario, scenario.steps, summary);
  for (const std::string& name : study.layout.metrics)
    result.metrics.push_back(metric_text(metrics, name));
  if (study.layout.timings) result.wall_seconds = wall.count();
  return result;
}

}  // namespace jamsim::study
