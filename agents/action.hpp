// One player's action at one step, as edge and node sets. The attacker fills `normal`/`strong`
// (and, in node mode, the node sets they come from); the defender fills `recover`.
#pragma once

#include "agents/edge_set.hpp"

namespace jamsim {

struct Action {
  EdgeSet normal;
  EdgeSet strong;
  EdgeSet recover;
  EdgeSet normal_nodes;  // node mode only
  EdgeSet strong_nodes;  // node mode only

  bool empty() const {
    return normal.none() && strong.none() && recover.none() && normal_nodes.none() &&
           strong_nodes.none();
  }
  friend bool operator==(const Action&, const Action&) = default;
};

// The same action in 64-bit masks: the exact planner's own form (players/game, players/search),
// for graphs of at most 64 edges (64 nodes in node mode). Converted at the planner's boundary.
struct MaskAction {
  Mask normal = 0;
  Mask strong = 0;
  Mask recover = 0;
  Mask normal_nodes = 0;  // node mode only
  Mask strong_nodes = 0;  // node mode only

  bool empty() const { return (normal | strong | recover | normal_nodes | strong_nodes) == 0; }
  friend bool operator==(const MaskAction&, const MaskAction&) = default;
};

// Precondition: no member at or above 64.
inline MaskAction to_mask_action(const Action& a) {
  return {a.normal.to_mask(), a.strong.to_mask(), a.recover.to_mask(), a.normal_nodes.to_mask(),
          a.strong_nodes.to_mask()};
}

inline Action to_action(const MaskAction& a, int edges, int nodes) {
  return {EdgeSet::from_mask(a.normal, edges), EdgeSet::from_mask(a.strong, edges),
          EdgeSet::from_mask(a.recover, edges), EdgeSet::from_mask(a.normal_nodes, nodes),
          EdgeSet::from_mask(a.strong_nodes, nodes)};
}

}  // namespace jamsim
