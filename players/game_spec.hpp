// The immutable description of the game both players know (full information, MODEL.md section
// 6): graph, link model, utility weights, attack mode, costs, energy, schedules and horizons.
#pragma once

#include <array>

#include "agents/action.hpp"
#include "agents/graph.hpp"
#include "agents/link_model.hpp"
#include "players/energy.hpp"
#include "players/role.hpp"
#include "players/schedule.hpp"

namespace jamsim {

enum class AttackMode { edge, node };

// The name scenarios, traces and the protocol use: "edge" or "node".
inline const char* to_string(AttackMode mode) {
  return mode == AttackMode::node ? "node" : "edge";
}

struct PlayerSpec {
  EnergyParams energy;
  DecisionSchedule schedule = DecisionSchedule::never();
  int horizon = 1;
};

struct GameSpec {
  Graph graph;
  LinkModel link = LinkModel::binary(0);
  double a = 1.0;  // weight of the disagreement z_k
  double b = 0.0;  // weight of the agent-group index c
  AttackMode mode = AttackMode::edge;
  double cost_normal = 1.0;   // per edge (per node in node mode)
  double cost_strong = 2.0;   // per edge (per node in node mode)
  double cost_recover = 1.0;  // per edge
  std::array<PlayerSpec, 2> players;

  const PlayerSpec& player(Role r) const { return players[static_cast<std::size_t>(index(r))]; }

  double attacker_cost(const Action& act) const {
    if (mode == AttackMode::node)
      return cost_normal * act.normal_nodes.count() + cost_strong * act.strong_nodes.count();
    return cost_normal * act.normal.count() + cost_strong * act.strong.count();
  }
  double defender_cost(const Action& act) const { return cost_recover * act.recover.count(); }
  double cost(Role r, const Action& act) const {
    return r == Role::attacker ? attacker_cost(act) : defender_cost(act);
  }
  // The exact planner's forms (players/game, players/search), in the same operations.
  double attacker_cost(const MaskAction& act) const {
    if (mode == AttackMode::node)
      return cost_normal * popcount(act.normal_nodes) + cost_strong * popcount(act.strong_nodes);
    return cost_normal * popcount(act.normal) + cost_strong * popcount(act.strong);
  }
  double defender_cost(const MaskAction& act) const { return cost_recover * popcount(act.recover); }
  double cost(Role r, const MaskAction& act) const {
    return r == Role::attacker ? attacker_cost(act) : defender_cost(act);
  }

  // The edge sets a node attack jams: every edge at a strongly attacked node is strong, every
  // other edge at a normally attacked node is normal (MODEL.md section 2).
  Action node_attack(const EdgeSet& normal_nodes, const EdgeSet& strong_nodes) const {
    Action act;
    act.normal_nodes = normal_nodes;
    act.strong_nodes = strong_nodes;
    act.normal = EdgeSet(graph.edge_count());
    act.strong = EdgeSet(graph.edge_count());
    strong_nodes.for_each([&](int v) { act.strong |= graph.incident(v); });
    normal_nodes.for_each([&](int v) { act.normal |= graph.incident(v); });
    act.normal -= act.strong;
    return act;
  }
  MaskAction node_attack(Mask normal_nodes, Mask strong_nodes) const {
    MaskAction act;
    act.normal_nodes = normal_nodes;
    act.strong_nodes = strong_nodes;
    for_each_bit(strong_nodes, [&](int v) { act.strong |= graph.incident_mask(v); });
    for_each_bit(normal_nodes, [&](int v) { act.normal |= graph.incident_mask(v); });
    act.normal &= ~act.strong;
    return act;
  }
  // Whether the exact planner's 64-bit masks hold this game's sets: at most 64 edges named by
  // masks (graph.mask_width(): a local view holds the others up), and in node mode at most 64
  // agents named by node masks (graph.node_mask_width(): a view attacks only those, and masks
  // every edge at them).
  bool fits_masks() const {
    return graph.mask_width() <= kMaxMaskBits &&
           (mode != AttackMode::node || graph.node_mask_width() <= kMaxMaskBits);
  }
  // The units an attack names: masked edges, or in node mode masked agents.
  int attack_units() const {
    return mode == AttackMode::node ? graph.node_mask_width() : graph.mask_width();
  }

  // Stage payoff of the attacker, u^A = a z - b c; the defender's is its negative.
  double attacker_payoff(double z, double c) const { return a * z - b * c; }
};

}  // namespace jamsim
