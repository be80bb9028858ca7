// The plain baseline planner: MODEL.md section 7 read as the paper writes its equations. Every
// legal (attacker, defender) move pair at every stage is enumerated and recursed into, each
// opponent continuation game is solved from scratch wherever it is needed, and nothing is
// merged, pruned or cached. It exists to be slow and obviously right: the benchmarks time the
// real planner against it, and the tests check that both choose the same plans.
#pragma once

#include <cstdint>

#include "players/search/rolling_horizon.hpp"

#include "players/game/jam_game.hpp"

namespace jamsim {

class BaselinePlanner {
 public:
  // Past `node_limit` nodes, plan() throws PlannerLimitError: the benchmarks use it to skip
  // cases the baseline would take minutes over.
  explicit BaselinePlanner(std::uint64_t node_limit = UINT64_MAX) : node_limit_(node_limit) {}
  // Same contract as RollingHorizonPlanner::plan. `nodes` counts every game node visited at a
  // stage inside its game's window (each one enumerates all its move pairs).
  Plan plan(const Snapshot& snapshot, int steps) const;

 private:
  std::uint64_t node_limit_;
};

}  // namespace jamsim
