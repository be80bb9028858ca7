#include "players/action_check.hpp"

#include <bit>

namespace jamsim {
namespace {

ActionProblem problem(ActionProblem::Kind kind, bool nodes, Mask which) {
  ActionProblem p{kind};
  p.nodes = nodes;
  p.which = which;
  p.first = which == 0 ? -1 : std::countr_zero(which);
  return p;
}

// An attacker's sets of one kind of element (edges, or nodes in node mode).
std::optional<ActionProblem> check_jam_sets(Mask normal, Mask strong, Mask all, bool nodes) {
  if (const Mask outside = (normal | strong) & ~all; outside != 0)
    return problem(ActionProblem::Kind::out_of_range, nodes, outside);
  if (const Mask both = normal & strong; both != 0)
    return problem(ActionProblem::Kind::not_disjoint, nodes, both);
  return std::nullopt;
}

}  // namespace

std::optional<ActionProblem> check_action_sets(const GameSpec& g, Role who, const Action& a) {
  const Mask edges = g.graph.all_edges();
  const Mask nodes = low_bits(g.graph.agents());
  if (who == Role::defender) {
    if ((a.normal | a.strong | a.normal_nodes | a.strong_nodes) != 0)
      return problem(ActionProblem::Kind::wrong_role, false, 0);
    if (const Mask outside = a.recover & ~edges; outside != 0)
      return problem(ActionProblem::Kind::out_of_range, false, outside);
    return std::nullopt;
  }
  if (a.recover != 0) return problem(ActionProblem::Kind::wrong_role, false, 0);
  if (g.mode == AttackMode::node) {
    if (auto p = check_jam_sets(a.normal_nodes, a.strong_nodes, nodes, true)) return p;
    const Action jammed = g.node_attack(a.normal_nodes, a.strong_nodes);
    if (jammed.normal != a.normal || jammed.strong != a.strong)
      return problem(ActionProblem::Kind::node_mismatch, true, 0);
    return std::nullopt;
  }
  if ((a.normal_nodes | a.strong_nodes) != 0)
    return problem(ActionProblem::Kind::node_mismatch, false, 0);
  return check_jam_sets(a.normal, a.strong, edges, false);
}

std::optional<ActionProblem> check_affordable(const EnergyParams& energy, double cost, double spent,
                                              Step k) {
  if (energy.affordable(spent, k, cost)) return std::nullopt;
  ActionProblem p{ActionProblem::Kind::unaffordable};
  p.cost = cost;
  p.spent = spent;
  p.supply = energy.supply(k);
  return p;
}

std::optional<ActionProblem> check_affordable(const GameSpec& g, Role who, const Action& a,
                                              double spent, Step k) {
  return check_affordable(g.player(who).energy, g.cost(who, a), spent, k);
}

std::optional<ActionProblem> check_action(const GameSpec& g, Role who, const Action& a,
                                          double spent, Step k) {
  if (auto p = check_action_sets(g, who, a)) return p;
  return check_affordable(g, who, a, spent, k);
}

}  // namespace jamsim
