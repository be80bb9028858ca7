// The one rule of what a player may do at a step (MODEL.md sections 2 and 3): used by scripts
// (app/scenario), plan replies (players/strategies/external_strategy.cpp) and the player
// processes' check of every plan. Each caller turns a problem into its own error, with its own
// location (a scenario line, a JSON path, a logic_error).
#pragma once

#include <optional>

#include "agents/action.hpp"
#include "agents/mask.hpp"
#include "players/game_spec.hpp"
#include "players/role.hpp"
#include "sim/step.hpp"

namespace jamsim {

struct ActionProblem {
  enum class Kind {
    wrong_role,     // an attacker recovers, or a defender jams
    out_of_range,   // an edge (a node for `nodes`) the network does not have
    not_disjoint,   // an element both normal and strong
    node_mismatch,  // node mode: the edge sets are not what the node sets jam; edge mode: nodes
    unaffordable,   // the action costs more than the supply left at the step
  };
  Kind kind;
  bool nodes = false;  // the elements are nodes (node mode), not edges
  EdgeSet which{};     // the offending elements, for out_of_range and not_disjoint
  int first = -1;      // the lowest of them
  double cost = 0.0;   // for unaffordable: the action's cost, what was spent, the supply
  double spent = 0.0;
  double supply = 0.0;
};

// The sets of an action: roles, ranges, disjointness and the node-mode rule.
std::optional<ActionProblem> check_action_sets(const GameSpec& g, Role who, const Action& a);
// Whether a cost fits the budget at step k after `spent` (for a spec still being built).
std::optional<ActionProblem> check_affordable(const EnergyParams& energy, double cost, double spent,
                                              Step k);
// Whether `a` fits the budget at step k after `spent`.
std::optional<ActionProblem> check_affordable(const GameSpec& g, Role who, const Action& a,
                                              double spent, Step k);
// Both, sets first.
std::optional<ActionProblem> check_action(const GameSpec& g, Role who, const Action& a,
                                          double spent, Step k);

}  // namespace jamsim
