#include "players/search/parallel_rounds.hpp"

#include <algorithm>

namespace jamsim::search {

RoundTimer::RoundTimer(PlannerThreads& threads, Step below)
    : child_ns_(&threads.child_ns[std::min(static_cast<std::size_t>(below),
                                           PlannerThreads::kLevels - 1)]),
      leaves_(below == 0) {}

// Until a level is timed, a round of children with subtrees goes (they usually repay it), one of
// last-stage children by its count of attacks. min_work = 0 sends every round (tests).
bool RoundTimer::share(std::size_t count, std::size_t attacks, const RoundSharing& sharing) const {
  const double per_child = child_ns_->load(std::memory_order_relaxed);
  const double min_ns = leaves_ ? sharing.min_ns : sharing.min_ns_subtrees;
  return sharing.min_work == 0 ||
         (per_child > 0.0 ? static_cast<double>(count) * per_child >= min_ns
                          : !leaves_ || count * attacks >= sharing.min_work);
}

void RoundTimer::learn(double ns, std::size_t count) {
  const double sample = ns / static_cast<double>(count);
  const double old = child_ns_->load(std::memory_order_relaxed);
  child_ns_->store(old > 0.0 ? 0.8 * old + 0.2 * sample : sample, std::memory_order_relaxed);
}

}  // namespace jamsim::search
