// The co-simulation's join protocol (docs/protocol.md, "hello"): what a peer's first line must say
// to be admitted at an endpoint, checked without a socket. The hub (peer_link.cpp) reads the line
// and acts on the outcome: it adopts the connection for the admitted peer, or writes the refusal
// as an error line, closes the connection and fails the blamed peer's join.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <variant>

namespace jamsim::cosim {

// One peer expected at the endpoint a hello arrived at, as its join stands.
struct HelloSeat {
  enum class State { waiting, joined, failed };
  std::string role;   // "attacker", "defender" or "swarm"
  std::string token;  // empty: none needed (and none admitted)
  State state = State::waiting;
};

// An admitted hello.
struct Hello {
  std::size_t seat = 0;  // the index of the peer it is, among the endpoint's seats
  std::string name;      // quoted by printable(), at most 100 bytes; empty when not given
  int protocol = 0;      // the version it named
};

// A refused hello: the message for the error line and for the blamed peer's join, and that peer,
// when the connection is known to be it (none: it is turned away without blame and the join goes
// on). No message quotes a token, the scenario's or the one the peer sent.
struct HelloRefusal {
  std::string message;
  std::optional<std::size_t> blamed;
};

using HelloOutcome = std::variant<Hello, HelloRefusal>;

// Judges the first line of a connection at `endpoint`, whose expected peers are `seats`: the
// line's role names its peer among the waiting ones (or, without a role, the endpoint's only
// waiting peer is assumed), then the message type, the keys, the protocol version (1 to
// kProtocolVersion), the token (compared in constant time) and the name are checked, in that
// order, so that the first fault is the one reported.
HelloOutcome parse_hello(const std::string& line, const std::string& endpoint,
                         std::span<const HelloSeat> seats);

// The seat a connection must be when its endpoint has a single waiting peer; none otherwise.
std::optional<std::size_t> only_waiting(std::span<const HelloSeat> seats);

}  // namespace jamsim::cosim
