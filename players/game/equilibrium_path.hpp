// How a plan is read off a decision's game (MODEL.md section 7): solve the decider's game at the
// root, take the decider's move and the opponent's reply there, step the state and both energies
// along them, and solve again from that node for each further committed step. The real planner
// and the benchmark's baseline differ only in how they solve a node.
#pragma once

#include <utility>

#include "players/game/jam_game.hpp"
#include "players/snapshot.hpp"

namespace jamsim {

// `solve(x, spent_a, spent_d, t)` solves the decider's game from stage t and returns its value
// (the attacker's payoff to the game's end) and both moves at t as `.value`, `.attack`,
// `.recover`. The plan's `nodes` is the caller's to fill in.
template <class Solve>
Plan follow_equilibrium_path(const JamGame& game, const Snapshot& snapshot, int steps,
                             Solve&& solve) {
  Plan plan;
  State x = snapshot.x;
  double spent_a = snapshot.spent[static_cast<std::size_t>(index(Role::attacker))];
  double spent_d = snapshot.spent[static_cast<std::size_t>(index(Role::defender))];
  const bool attacker = snapshot.who == Role::attacker;
  for (int i = 0; i < steps; ++i) {
    const auto r = solve(static_cast<const State&>(x), spent_a, spent_d, snapshot.k + i);
    if (i == 0) {
      plan.has_value = true;
      plan.value = attacker ? r.value : -r.value;
    }
    MaskAction own;
    MaskAction other;
    if (attacker) {
      own = r.attack;
      other.recover = r.recover;
    } else {
      own.recover = r.recover;
      other = r.attack;
    }
    // The planner's masks become the model's sets here, at its boundary.
    const int edges = game.spec().graph.edge_count();
    const int nodes = game.spec().graph.agents();
    plan.actions.push_back(to_action(own, edges, nodes));
    plan.expected_opponent.push_back(to_action(other, edges, nodes));
    State next;
    game.step(x, r.attack, r.recover, next);
    x = std::move(next);
    spent_a += game.attacker_cost(r.attack);
    spent_d += game.defender_cost(r.recover);
  }
  return plan;
}

}  // namespace jamsim
