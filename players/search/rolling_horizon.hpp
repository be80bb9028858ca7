// The exact rolling-horizon planner: backward induction over the decider's window, with the
// opponent's free moves fixed by its zero-sum continuation games (MODEL.md section 7) and the tie
// rules of section 8. `plan` is a pure function of the snapshot.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "players/error.hpp"
#include "players/game/jam_game.hpp"
#include "players/search/planner_options.hpp"

namespace jamsim {

// A decision refused by planner.node_limit or planner.memory_limit; key() names which.
class PlannerLimitError : public Error {
 public:
  explicit PlannerLimitError(const std::string& what, std::string key = "planner.node_limit")
      : Error(what, ErrorKind::run_failed), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The value of a game node and the moves chosen there.
struct NodeResult {
  double value = 0.0;  // attacker's payoff summed from this stage to the game's end
  MaskAction attack;   // attacker's move at this stage
  Mask recover = 0;    // defender's move at this stage (its reply to `attack`)
};

// Why `method` cannot plan this game, nullopt when it can: exact plays in 64-bit masks (64 edges,
// and 64 agents in node mode); restricted and greedy plan past them on a local view
// (players/search/local_game.hpp). The loader refuses such a scenario with it.
std::optional<std::string> planner_refusal(const GameSpec& spec, PlannerMethod method);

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
  // scenario and the budget's key stay the same: building them dominates a large decision
  // (docs/performance.md, item 6).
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

// An upper bound on the nodes the planner creates for the given snapshot, as node_limit counts
// them (its tree without any merging, every re-search included), or for any snapshot of the same
// decider, step and scenario whose players have spent at least as much. Cheap: it counts the
// attacker's moves and the defender's replies without listing them.
double tree_size_bound(const Snapshot& snapshot);
// Attacker moves in the decision's move list, counted without building it.
double attacker_move_count(const Snapshot& snapshot);

// What a decision with these options searches, bounded as above: the moves of the list it builds
// (restricted: at most `moves` of them) and the nodes of its tree, on the local view it plans on
// past 64 edges. `moves` is an upper bound for restricted, exact for the others.
struct DecisionBound {
  double moves = 0.0;
  double nodes = 0.0;
};
DecisionBound decision_bound(const Snapshot& snapshot, const PlannerOptions& options);
// Bytes one attacker move holds in the planner's tables, for the memory limit.
inline constexpr double kPlannerBytesPerMove = 128.0;

}  // namespace jamsim
