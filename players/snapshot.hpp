// What a player knows when it decides (MODEL.md section 6), copied at the decision event. A
// strategy is a pure function of it; nothing in it points back into the running simulation.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "agents/consensus.hpp"
#include "players/game_spec.hpp"

namespace jamsim {

struct Snapshot {
  Role who = Role::attacker;
  Step k = 0;
  State x;                        // X[k]
  std::array<double, 2> spent{};  // both players' energy spent at steps 0..k-1
  // The opponent's actions committed at decisions before k, for steps >= k, ascending by step.
  // Steps missing here (before its first decision, after its last commitment) are empty.
  std::vector<std::pair<Step, Action>> opponent_commitments;
  // The defender sees the attacker's action of step k.
  std::optional<Action> attacker_now;
  std::shared_ptr<const GameSpec> spec;

  const GameSpec& game() const { return *spec; }
};

// A decision's result: the actions for steps k .. k + actions.size() - 1.
struct Plan {
  std::vector<Action> actions;
  // The opponent's moves on the same equilibrium path (known or modelled), one per action: what
  // the decider expects, recorded so a trace shows where expectation and play part.
  std::vector<Action> expected_opponent;
  bool has_value = false;
  double value = 0.0;       // the deciding player's utility over its window
  std::uint64_t nodes = 0;  // tree nodes expanded
  // Nodes the decision created, what planner.node_limit bounds (>= nodes). Never in a trace.
  std::uint64_t created = 0;
  // Rounds of children searched on several threads: 0 with one thread. Never in a trace (it
  // depends on the thread count); tests read it to know the parallel path ran.
  std::uint64_t parallel_rounds = 0;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual const char* name() const = 0;
  // `steps` is how many actions to return (the decision's commitment).
  virtual Plan decide(const Snapshot& snapshot, int steps) = 0;
};

}  // namespace jamsim
