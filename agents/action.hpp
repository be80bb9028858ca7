// One player's action at one step, as edge and node sets. The attacker fills `normal`/`strong`
// (and, in node mode, the node sets they come from); the defender fills `recover`.
#pragma once

#include "agents/mask.hpp"

namespace jamsim {

struct Action {
  Mask normal = 0;
  Mask strong = 0;
  Mask recover = 0;
  Mask normal_nodes = 0;  // node mode only
  Mask strong_nodes = 0;  // node mode only

  bool empty() const { return (normal | strong | recover | normal_nodes | strong_nodes) == 0; }
  friend bool operator==(const Action&, const Action&) = default;
};

}  // namespace jamsim
