// One run of a study, start to end (docs/studies.md, "Running"): the base scenario with the run's
// overrides, loaded, run in memory and measured into its row. What the executor (or an MPI rank)
// calls for each id.
#pragma once

#include <string>

#include "app/study/results_layout.hpp"
#include "app/study/run_plan.hpp"

namespace jamsim::study {

struct StudyRun {
  const RunPlan* plan = nullptr;
  std::string scenario_path;  // the base scenario, as errors name it
  std::string scenario_text;  // its bytes, read once
  ResultsLayout layout;
  std::string traces_dir;     // non-empty: each run's trace as DIR/<run>.trace.jsonl
  std::string scenarios_dir;  // non-empty: each run's resolved scenario as DIR/<run>.yaml
  std::string command;        // recorded in each trace's header
};

// invalid: the resolved scenario does not load, or needs a peer (a study runs no external
// process); failed: the run was refused by a planner limit or ended in an error. Throws
// std::runtime_error when a trace or resolved scenario cannot be written (the executor makes that
// run a failed row).
RunResult run_point(const StudyRun& study, const RunPoint& point);

}  // namespace jamsim::study
