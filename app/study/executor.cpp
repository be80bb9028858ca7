#include "app/study/executor.hpp"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <exception>
#include <mutex>
#include <thread>

namespace jamsim::study {

namespace {

RunResult run_guarded(const RunFunction& run, const RunPoint& point) {
  try {
    return run(point);
  } catch (const std::exception& e) {
    return RunResult{RunStatus::failed, e.what(), {}, std::nullopt};
  } catch (...) {
    return RunResult{RunStatus::failed, "unknown error", {}, std::nullopt};
  }
}

class Dispatcher {
 public:
  Dispatcher(const NextId& next_id, const ExecuteOptions& options)
      : next_id_(next_id), options_(options) {}

  std::optional<std::int64_t> claim() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (error_) return std::nullopt;
    if (options_.stop_requested && options_.stop_requested()) {
      counts_.interrupted = true;
      return std::nullopt;
    }
    return next_id_();
  }

  void written(RunStatus status) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++(status == RunStatus::ok        ? counts_.ok
       : status == RunStatus::invalid ? counts_.invalid
                                      : counts_.failed);
    if (options_.on_row) options_.on_row(counts_);
  }

  void fail(std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(e);
  }

  ExecuteCounts finish() {
    if (error_) std::rethrow_exception(error_);
    return counts_;
  }

 private:
  const NextId& next_id_;
  const ExecuteOptions& options_;
  std::mutex mutex_;
  ExecuteCounts counts_;
  std::exception_ptr error_;
};

}  // namespace

unsigned default_jobs() {
  return std::max(1u, std::thread::hardware_concurrency());
}

ExecuteCounts execute(const NextId& next_id, const RunSource& source, const RunFunction& run,
                      const ResultsLayout& layout, ResultsWriter& out,
                      const ExecuteOptions& options) {
  const unsigned jobs = options.jobs == 0 ? default_jobs() : options.jobs;
  Dispatcher dispatcher(next_id, options);
  // Exactly `jobs` workers are posted, each looping over claimed ids: the pool never holds a
  // queue of runs, so what is in memory is bounded by `jobs` whatever the number of runs.
  const auto worker = [&] {
    try {
      while (const auto id = dispatcher.claim()) {
        const RunPoint point = source.at(*id);
        const RunResult result = run_guarded(run, point);
        out.write(format_row(layout, point, result));
        dispatcher.written(result.status);
      }
    } catch (...) {
      dispatcher.fail(std::current_exception());
    }
  };
  boost::asio::thread_pool pool(jobs);
  for (unsigned i = 0; i < jobs; ++i) boost::asio::post(pool, worker);
  pool.join();
  return dispatcher.finish();
}

}  // namespace jamsim::study
