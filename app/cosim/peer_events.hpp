// The co-simulation's events (docs/protocol.md): the session's join timer, and what became of an
// external peer (it joined, or a player's decision fell back), which the recorder writes as a
// `peer` trace event.
#pragma once

#include <string>

namespace jamsim {

// The session's own timer: join the expected peers (at step 0, Phase::join).
struct JoinDue {};

struct PeerEvent {
  enum class Kind : unsigned char { joined, fallback };
  enum class Fallback : unsigned char { none, rolling_horizon };
  Kind kind = Kind::joined;
  std::string peer;      // attacker, defender, swarm
  std::string name;      // joined: the name the peer gave in its hello
  std::string endpoint;  // joined: where it connected
  bool token = false;    // joined: it proved a token (the trace never holds the token itself)
  Fallback fallback = Fallback::none;
  std::string reason;  // fallback: what went wrong
};

inline const char* to_string(PeerEvent::Kind k) {
  return k == PeerEvent::Kind::joined ? "joined" : "fallback";
}
inline const char* to_string(PeerEvent::Fallback f) {
  return f == PeerEvent::Fallback::none ? "none" : "rolling-horizon";
}

}  // namespace jamsim
