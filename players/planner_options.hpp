#pragma once

#include <cstdint>

namespace jamsim {

struct PlannerOptions {
  // A decision that would expand more tree nodes than this is refused (PlannerLimitError).
  std::uint64_t node_limit = 20'000'000;
  // Worker threads for the root's branches (results do not depend on it).
  int threads = 1;
};

}  // namespace jamsim
