// The events of the link layer and the swarm. Every payload is plain data (no pointers back into
// a process), so an event can be recorded, compared in a test, or sent over a socket.
#pragma once

#include "agents/consensus.hpp"
#include "agents/edge_set.hpp"
#include "agents/link_model.hpp"
#include "sim/step.hpp"

namespace jamsim {

// The link layer's own timer: settle the links of the step.
struct SettleDue {};

// Link-layer changes: one event per edge whose state changed since the previous step.
struct JamChanged {
  int edge;
  JamLevel level;
  double power;  // jamming power at the receivers
};
struct RecoveryChanged {
  int edge;
  bool boosted;
  double power;  // transmit power now in use
};

struct LinksSettled {
  Step k;
  EdgeSet active;
};

struct SwarmUpdated {
  Step k;
  State x_next;  // X[k+1]
  double z;
  double c;
  int components;
};

}  // namespace jamsim
