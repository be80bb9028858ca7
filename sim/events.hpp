// The events jamsim's processes exchange. Every payload is plain data (no pointers back into a
// process), so an event can be recorded, compared in a test, or sent over a socket.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "agents/action.hpp"
#include "agents/consensus.hpp"
#include "agents/link_model.hpp"

namespace jamsim {

using Step = std::int64_t;

enum class Role : unsigned char { attacker = 0, defender = 1 };
inline const char* to_string(Role r) {
  return r == Role::attacker ? "attacker" : "defender";
}
inline Role opponent(Role r) {
  return r == Role::attacker ? Role::defender : Role::attacker;
}
inline int index(Role r) {
  return static_cast<int>(r);
}

// Self-addressed timers: a process schedules these for itself.
struct DecisionDue {
  Role who;
};
struct ActDue {
  Role who;
};
struct SettleDue {};
struct MeasureDue {};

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

// A player's action of step k, with its energy account after it.
struct ActionTaken {
  Role who;
  Step k;
  Action action;
  double cost;
  double spent;   // cumulative, including this step
  double supply;  // kappa + rho * k
  double wasted;  // cumulative (defender)
};

struct DecisionMade {
  Role who;
  Step k;
  Step window_end;  // k + h - 1
  Step commit_end;  // last step this decision commits
  std::string strategy;
  std::vector<Action> plan;               // actions for k .. commit_end
  std::vector<Action> expected_opponent;  // the opponent's moves the plan expects (may be empty)
  bool has_value = false;
  double value = 0.0;
  std::uint64_t nodes = 0;
  double elapsed_ms = -1.0;  // only with --timings
};

struct LinksSettled {
  Step k;
  Mask active;
};

struct SwarmUpdated {
  Step k;
  State x_next;  // X[k+1]
  double z;
  double c;
  int components;
};

// Co-simulation (docs/protocol.md): an external peer joined, or a player fell back to its
// fallback strategy. Broadcast, it is a `peer` trace event; sent by the co-simulation session to
// itself, it is the session's join timer (so the join runs inside the kernel, where a failure
// still closes the trace).
struct PeerEvent {
  std::string peer;      // attacker, defender, swarm
  std::string event;     // joined, fallback
  std::string name;      // joined: the name the peer gave in its hello
  std::string endpoint;  // joined: where it connected
  std::string fallback;  // fallback: none or rolling-horizon
  std::string reason;    // fallback: what went wrong
};

using Payload =
    std::variant<DecisionDue, ActDue, SettleDue, MeasureDue, JamChanged, RecoveryChanged,
                 ActionTaken, DecisionMade, LinksSettled, SwarmUpdated, PeerEvent>;

}  // namespace jamsim
