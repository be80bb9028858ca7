#include "players/action_check.hpp"

#include <bit>

namespace jamsim {
namespace {

ActionProblem problem(ActionProblem::Kind kind, bool nodes, const EdgeSet& which = EdgeSet()) {
  ActionProblem p{kind};
  p.nodes = nodes;
  p.which = which;
  which.for_each([&](int i) {
    if (p.first < 0) p.first = i;
  });
  return p;
}

// An attacker's sets of one kind of element (edges, or nodes in node mode).
std::optional<ActionProblem> check_jam_sets(const EdgeSet& normal, const EdgeSet& strong,
                                            const EdgeSet& all, bool nodes) {
  if (const EdgeSet outside = (normal | strong) - all; outside.any())
    return problem(ActionProblem::Kind::out_of_range, nodes, outside);
  if (const EdgeSet both = normal & strong; both.any())
    return problem(ActionProblem::Kind::not_disjoint, nodes, both);
  return std::nullopt;
}

}  // namespace

std::optional<ActionProblem> check_action_sets(const GameSpec& g, Role who, const Action& a) {
  const EdgeSet edges = g.graph.all_edges();
  const EdgeSet nodes = EdgeSet::all(g.graph.agents());
  if (who == Role::defender) {
    if (a.normal.any() || a.strong.any() || a.normal_nodes.any() || a.strong_nodes.any())
      return problem(ActionProblem::Kind::wrong_role, false);
    if (const EdgeSet outside = a.recover - edges; outside.any())
      return problem(ActionProblem::Kind::out_of_range, false, outside);
    return std::nullopt;
  }
  if (a.recover.any()) return problem(ActionProblem::Kind::wrong_role, false);
  if (g.mode == AttackMode::node) {
    if (auto p = check_jam_sets(a.normal_nodes, a.strong_nodes, nodes, true)) return p;
    const Action jammed = g.node_attack(a.normal_nodes, a.strong_nodes);
    if (jammed.normal != a.normal || jammed.strong != a.strong)
      return problem(ActionProblem::Kind::node_mismatch, true);
    return std::nullopt;
  }
  if (a.normal_nodes.any() || a.strong_nodes.any())
    return problem(ActionProblem::Kind::node_mismatch, false);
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
