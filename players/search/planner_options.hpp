#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>

namespace jamsim {

// A quarter of the machine's physical memory (sysconf), or 4 GiB when it cannot be read.
inline std::uint64_t default_memory_limit() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;
  return static_cast<std::uint64_t>(pages) / 4 * static_cast<std::uint64_t>(page);
}

// How a player plans (docs/planner.md): the exact search, the one-stage floor, or the exact
// search over a restricted attacker move list of `moves` moves.
enum class PlannerMethod : unsigned char { exact, greedy, restricted };

inline const char* to_string(PlannerMethod method) {
  switch (method) {
    case PlannerMethod::greedy:
      return "greedy";
    case PlannerMethod::restricted:
      return "restricted";
    case PlannerMethod::exact:
      break;
  }
  return "exact";
}

struct PlannerOptions {
  PlannerMethod method = PlannerMethod::exact;
  // method restricted: the attacker moves a decision considers (its budget). A number that covers
  // the decision's whole move list takes the exact planner's path, so the plan is exact's.
  std::uint64_t moves = 32;
  // A decision that creates more tree nodes than this is refused (PlannerLimitError): one per
  // move of its attacker move list, then the nodes it searches, the attacker moves it considers
  // at them and the (attack, reply) pairs it reaches, merged or not, counted again when searched
  // again (docs/model-choices.md). A list longer than the limit is refused before it is built.
  std::uint64_t node_limit = 20'000'000;
  // A decision whose search holds more bytes than this (its move list and its scratch tables,
  // measured as it grows) is refused the same way. Results never depend on it unless it is hit.
  std::uint64_t memory_limit = default_memory_limit();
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
