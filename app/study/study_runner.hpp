// One `jamsim sweep` of the selected runs into a results file, start to end (docs/studies.md):
// the manifest, a fresh file or a resumed one, the runs on the executor, and the file rewritten
// sorted by run id. The caller parses the study, builds the RunFunction and prints the outcome.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/study/executor.hpp"
#include "app/study/manifest.hpp"
#include "app/study/results_scan.hpp"
#include "app/study/selection.hpp"

namespace jamsim::study {

struct StudyRunOptions {
  std::string out;      // the results file; its manifest is manifest_path(out)
  bool resume = false;  // reuse the rows of an existing `out` (one that does not exist is fine)
  Selection selection;  // --runs / --shard
  ExecuteOptions execute;
  // Runs the ids; empty: `execute` on threads. run_study_mpi (app/study/mpi_executor.hpp) sets it.
  Executor executor;
  // Told what the user should hear before the runs start (a torn line dropped, rows reused).
  std::function<void(const std::string&)> note;
  // Called once the runs to do are known: (selected runs, of which already done).
  std::function<void(std::int64_t, std::int64_t)> started;
};

struct StudyOutcome {
  RowCounts counts;      // of the selected runs' rows in the sorted file (resumed rows too); when
                         // interrupted, of this session's runs only
  std::int64_t ran = 0;  // runs run this time
  bool interrupted = false;  // stop_requested stopped it: the file is complete rows, unsorted
};

// Throws InputError (exit 2) before running anything when --resume finds a results file whose
// manifest is missing or records another scenario or `set`, or whose rows do not fit this study;
// std::runtime_error when a file cannot be written.
StudyOutcome run_study(const StudyRunOptions& options, const ResultsLayout& layout,
                       const StudyIdentity& study, const RunSource& source, const RunFunction& run);

}  // namespace jamsim::study
