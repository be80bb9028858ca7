// The parallel rounds of the planner's search: the threads a planner keeps, when a round of
// children is shared between them (and what timing each round teaches), and the loop that
// shares one. Which thread searches a child never changes what the search finds.
#pragma once

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

#include "players/search/planner_options.hpp"
#include "sim/step.hpp"

namespace jamsim {

// Worker threads for the root's branches; the calling thread is always one of the workers.
class PlannerThreads {
 public:
  explicit PlannerThreads(int threads)
      : pool(static_cast<std::size_t>(threads - 1)), helpers(threads - 1) {}
  boost::asio::thread_pool pool;
  int helpers;
  // Running means of the time one child of a round takes to search, in ns (0: none timed yet),
  // over this planner's rounds, by the stages below the children (0: last-stage children; the
  // last entry holds every deeper level). Only which thread searches a child depends on them.
  static constexpr std::size_t kLevels = 4;
  std::array<std::atomic<double>, kLevels> child_ns{};
};

namespace search {

// Thrown inside a worker when another worker has failed: the search is being abandoned.
struct Abandoned {};

// The options that decide which rounds are shared (PlannerOptions' parallel_* fields).
struct RoundSharing {
  explicit RoundSharing(const PlannerOptions& options)
      : min_work(options.parallel_min_work),
        min_ns(options.parallel_min_ns),
        min_ns_subtrees(options.parallel_min_ns_subtrees) {}
  std::size_t min_work;
  double min_ns;
  double min_ns_subtrees;
};

// Whether a round of `count` children of a node at `depth` and stage t of a game ending at `end`
// may be shared at all: at depths 1 and 2, where a round holds many children, and at the root
// when its children have at most one stage below them. A root round with deeper children holds
// few of very different sizes (an attacker that saves its energy has a far larger subtree than
// one that spends it): sharing it would make the depth-1 rounds below it serial.
inline bool round_may_share(int depth, Step t, Step end, std::size_t count) {
  return t < end && count >= 2 && (depth == 1 || depth == 2 || (depth == 0 && end - t <= 2));
}

// The timing of the rounds whose children have `below` stages under them. No count predicts a
// child's cost (it depends on how soon its attacks are bounded out), so a round is predicted
// from its level's running mean, and shared only when that repays waking a thread.
class RoundTimer {
 public:
  RoundTimer(PlannerThreads& threads, Step below);
  // Whether a round of `count` children, of a node with `attacks` attacks, goes to every thread.
  bool share(std::size_t count, std::size_t attacks, const RoundSharing& sharing) const;
  // Learns from a round of `count` children that took `ns` on one thread (its wall time when
  // serial, the workers' busy time when not).
  void learn(double ns, std::size_t count);

 private:
  std::atomic<double>* child_ns_;
  bool leaves_;
};

// One parallel loop over a round's children. It lives on the heap: a helper that the pool starts
// only after the loop is over finds nothing left to claim and touches nothing else.
struct Region {
  std::atomic<std::size_t> next{0};
  std::size_t count = 0;
  std::size_t done = 0;  // under `lock`
  std::mutex lock;
  std::condition_variable all_done;
  std::exception_ptr error;          // the first failure, under `lock`
  std::atomic<double> busy_ns{0.0};  // the workers' time in the loop, summed
};

// What a shared round found: the first failure (null if none) and the workers' time in it.
struct RoundOutcome {
  std::exception_ptr error;
  double busy_ns;
};

// Runs search_one(worker, i) for i in 0 .. count - 1 on `self` and every helper (each helper a
// worker of the pool), each i claimed by one worker in order; returns once all are done. After
// a failure (`failed` set) the remaining claims are skipped.
template <class Worker, class SearchOne>
RoundOutcome share_round(PlannerThreads& threads, Worker& self, const std::vector<Worker*>& helpers,
                         std::atomic<bool>& failed, std::size_t count, SearchOne search_one) {
  auto region = std::make_shared<Region>();
  region->count = count;
  auto work = [region, &failed, search_one](Worker& worker) {
    auto mark = std::chrono::steady_clock::now();
    for (;;) {
      const std::size_t i = region->next.fetch_add(1, std::memory_order_relaxed);
      if (i >= region->count) return;
      std::exception_ptr failure;
      try {
        if (!failed.load(std::memory_order_relaxed)) search_one(worker, i);
      } catch (const Abandoned&) {
        // Another worker failed first and holds the error.
      } catch (...) {
        failed.store(true, std::memory_order_relaxed);
        failure = std::current_exception();
      }
      {  // counted before `done`, so that the waiting thread sees every child's time
        const auto now = std::chrono::steady_clock::now();
        region->busy_ns.fetch_add(std::chrono::duration<double, std::nano>(now - mark).count(),
                                  std::memory_order_relaxed);
        mark = now;
      }
      const std::lock_guard<std::mutex> hold(region->lock);
      if (failure && !region->error) region->error = failure;
      if (++region->done == region->count) region->all_done.notify_all();
    }
  };
  for (Worker* helper : helpers) boost::asio::post(threads.pool, [work, helper] { work(*helper); });
  work(self);
  std::unique_lock<std::mutex> hold(region->lock);
  region->all_done.wait(hold, [&] { return region->done == region->count; });
  return {region->error, region->busy_ns.load(std::memory_order_relaxed)};
}

}  // namespace search
}  // namespace jamsim
