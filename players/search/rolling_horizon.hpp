// The exact rolling-horizon planner: backward induction over the decider's window, with the
// opponent's free moves fixed by its zero-sum continuation games (MODEL.md section 7) and the tie
// rules of section 8. `plan` is a pure function of the snapshot.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "players/game/jam_game.hpp"
#include "players/search/planner_options.hpp"

namespace jamsim {

class PlannerLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The value of a game node and the moves chosen there.
struct NodeResult {
  double value = 0.0;  // attacker's payoff summed from this stage to the game's end
  Action attack;       // attacker's move at this stage
  Mask recover = 0;    // defender's move at this stage (its reply to `attack`)
};

class PlannerThreads;
class MoveTables;

class RollingHorizonPlanner {
 public:
  // With options.threads > 1 the planner keeps that many threads (the caller's among them) for
  // the whole of its life; the result never depends on how many.
  explicit RollingHorizonPlanner(PlannerOptions options = {});
  // The decider's moves on its equilibrium path for steps k .. k + steps - 1.
  Plan plan(const Snapshot& snapshot, int steps) const;

 private:
  PlannerOptions options_;
  std::shared_ptr<PlannerThreads> threads_;  // null with one thread
  // Attacker move lists and their search orders from earlier decisions, reused while the
  // scenario and the budget's key stay the same (building them was over half of a 15-edge
  // decision).
  std::shared_ptr<MoveTables> moves_;
};

class RollingHorizonStrategy final : public Strategy {
 public:
  explicit RollingHorizonStrategy(PlannerOptions options) : planner_(options) {}
  const char* name() const override { return "rolling-horizon"; }
  Plan decide(const Snapshot& snapshot, int steps) override {
    return planner_.plan(snapshot, steps);
  }

 private:
  RollingHorizonPlanner planner_;
};

// An upper bound on the nodes the planner expands for the given snapshot (its tree without any
// merging), for refusing a hopeless scenario before it runs.
double tree_size_bound(const Snapshot& snapshot);

}  // namespace jamsim
