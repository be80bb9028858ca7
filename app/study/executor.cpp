#include "app/study/executor.hpp"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <exception>
#include <mutex>
#include <thread>

#include "app/study/run_dispatcher.hpp"

namespace jamsim::study {

unsigned default_jobs() {
  return std::max(1u, std::thread::hardware_concurrency());
}

ExecuteCounts execute(const NextId& next_id, const RunSource& source, const RunFunction& run,
                      const ResultsLayout& layout, ResultsWriter& out,
                      const ExecuteOptions& options) {
  const unsigned jobs = options.jobs == 0 ? default_jobs() : options.jobs;
  RunDispatcher dispatcher(next_id, options);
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
