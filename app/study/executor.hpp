// Runs a study's selected runs on a Boost.Asio thread pool (docs/studies.md, "Running"): `jobs`
// workers, each taking the next id, running it and appending its row, so at most `jobs` runs are
// in flight and no row outlives its write (memory flat in the number of runs). Rows are appended
// in completion order; the sorted file is written afterwards (write_sorted).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "app/study/results_layout.hpp"
#include "app/study/results_writer.hpp"
#include "app/study/run_source.hpp"

namespace jamsim::study {

// Runs one run. An exception it throws becomes the run's failed row with the exception's message.
using RunFunction = std::function<RunResult(const RunPoint&)>;
// The next id to run, or nullopt when there is none left; called under the executor's lock.
using NextId = std::function<std::optional<std::int64_t>()>;

struct ExecuteCounts {
  std::int64_t ok = 0, invalid = 0, failed = 0;
  bool interrupted = false;  // stop_requested said so before every id was handed out
  std::int64_t done() const { return ok + invalid + failed; }
};

struct ExecuteOptions {
  unsigned jobs = 0;  // 0: the number of cores
  // Asked before each id is handed out: true stops handing out ids (the runs in flight finish
  // and write their rows).
  std::function<bool()> stop_requested;
  // Called under the lock after each row is written (a progress line).
  std::function<void(const ExecuteCounts&)> on_row;
};

unsigned default_jobs();

// Throws (after the runs in flight have finished) when a row cannot be written or `source` or
// the layout fails; the rows written before stay in the file.
ExecuteCounts execute(const NextId& next_id, const RunSource& source, const RunFunction& run,
                      const ResultsLayout& layout, ResultsWriter& out,
                      const ExecuteOptions& options);

// What runs the ids of a study: `execute` (threads), or the MPI executor
// (app/study/mpi_executor.hpp) that spreads them over MPI ranks; both with execute's contract.
using Executor =
    std::function<ExecuteCounts(const NextId&, const RunSource&, const RunFunction&,
                                const ResultsLayout&, ResultsWriter&, const ExecuteOptions&)>;

}  // namespace jamsim::study
