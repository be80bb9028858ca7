#pragma once

#include <cstddef>
#include <cstdint>

namespace jamsim {

struct PlannerOptions {
  // A decision that would expand more tree nodes than this is refused (PlannerLimitError).
  std::uint64_t node_limit = 20'000'000;
  // Threads the search runs on (results do not depend on it).
  int threads = 1;
  // A round of children is searched in parallel only when (children x the node's attacks) reaches
  // this: smaller rounds do not repay waking a thread. Not a scenario key; tests set it to 0 to
  // send every eligible round through the parallel path.
  std::size_t parallel_min_work = 2048;
};

}  // namespace jamsim
