// What every executor of a study shares (executor.cpp on threads, mpi_executor.cpp over ranks):
// handing out ids under one lock until there are none, a stop is asked for or a row could not be
// written, counting the rows written, and turning a run that throws into its failed row.
#pragma once

#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>

#include "app/study/executor.hpp"

namespace jamsim::study {

// The run's result, or a failed one with the message of what it threw.
RunResult run_guarded(const RunFunction& run, const RunPoint& point);

class RunDispatcher {
 public:
  RunDispatcher(const NextId& next_id, const ExecuteOptions& options)
      : next_id_(next_id), options_(options) {}

  // The next id to run, or nullopt when the study is out of ids, stopped or failed.
  std::optional<std::int64_t> claim();
  // A row of this status was written.
  void written(RunStatus status);
  // Keeps the first error (a row that could not be written); no id is handed out after it.
  void fail(std::exception_ptr e);
  // True once stop_requested said so (asked between messages too: a rank that died sends none).
  bool stopping();
  // The counts, or the first error rethrown.
  ExecuteCounts finish();

 private:
  const NextId& next_id_;
  const ExecuteOptions& options_;
  std::mutex mutex_;
  ExecuteCounts counts_;
  std::exception_ptr error_;
};

}  // namespace jamsim::study
