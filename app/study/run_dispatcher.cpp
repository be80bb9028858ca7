#include "app/study/run_dispatcher.hpp"

#include <utility>

namespace jamsim::study {

RunResult run_guarded(const RunFunction& run, const RunPoint& point) {
  try {
    return run(point);
  } catch (const std::exception& e) {
    return RunResult{RunStatus::failed, e.what(), {}, std::nullopt};
  } catch (...) {
    return RunResult{RunStatus::failed, "unknown error", {}, std::nullopt};
  }
}

std::optional<std::int64_t> RunDispatcher::claim() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (error_) return std::nullopt;
  if (options_.stop_requested && options_.stop_requested()) {
    counts_.interrupted = true;
    return std::nullopt;
  }
  return next_id_();
}

void RunDispatcher::written(RunStatus status) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++(status == RunStatus::ok        ? counts_.ok
     : status == RunStatus::invalid ? counts_.invalid
                                    : counts_.failed);
  if (options_.on_row) options_.on_row(counts_);
}

void RunDispatcher::fail(std::exception_ptr e) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!error_) error_ = std::move(e);
}

bool RunDispatcher::stopping() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return counts_.interrupted || (options_.stop_requested && options_.stop_requested());
}

ExecuteCounts RunDispatcher::finish() {
  if (error_) std::rethrow_exception(error_);
  return counts_;
}

}  // namespace jamsim::study
