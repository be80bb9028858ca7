#pragma once

#include <cstddef>
#include <cstdint>

namespace jamsim {

struct PlannerOptions {
  // A decision that would expand more tree nodes than this is refused (PlannerLimitError).
  std::uint64_t node_limit = 20'000'000;
  // Threads the search runs on (results do not depend on it).
  int threads = 1;
  // Which rounds of children are searched in parallel (results do not depend on it; neither is
  // a scenario key). A round goes parallel only when its predicted time on one thread (children
  // x the planner's running mean time per child, kept by the stages below the children) reaches
  // parallel_min_ns for last-stage children, parallel_min_ns_subtrees for children with stages
  // below them: smaller rounds do not repay waking a thread. Until the planner has timed a round
  // of that level, a round of children with subtrees goes parallel, and one of last-stage
  // children when (children x the node's attacks) >= parallel_min_work. Tests set
  // parallel_min_work to 0 to send every eligible round through the parallel path.
  std::size_t parallel_min_work = 2048;
  double parallel_min_ns = 200'000;
  double parallel_min_ns_subtrees = 50'000;
};

}  // namespace jamsim
