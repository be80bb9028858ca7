// The stream to one external process (a player or the swarm), as the co-simulation protocol sees
// it: whole lines in and out, each with a deadline (docs/protocol.md). The socket behind it lives
// in app/cosim/peer_link; players and tests see only this interface, so the protocol code does not
// depend on the transport.
#pragma once

#include <chrono>
#include <stdexcept>
#include <string>

#include "players/error.hpp"

namespace jamsim {

// The version of docs/protocol.md that this jamsim speaks; a peer's hello must name it or an
// older one still served (version 1: no token).
inline constexpr int kProtocolVersion = 2;
inline constexpr int kOldestProtocolVersion = 1;

// A peer broke the protocol, went silent past its deadline, or went away. The message names the
// peer ("attacker peer: ...") and, for a bad message, the field.
class PeerError : public Error {
 public:
  PeerError(const std::string& message, bool fatal)
      : Error(message, ErrorKind::run_failed), fatal_(fatal) {}
  // The stream can no longer be trusted (closed, broken framing, broken hello), so the link is
  // dropped; a bad but complete message leaves the stream in step and the link open.
  bool fatal() const { return fatal_; }

 private:
  bool fatal_;
};

class PeerChannel {
 public:
  using Clock = std::chrono::steady_clock;

  virtual ~PeerChannel() = default;
  // "attacker", "defender" or "swarm".
  virtual const std::string& role() const = 0;
  virtual bool open() const = 0;
  // Why the channel is not open (never joined, closed by an error); empty while it is open.
  virtual const std::string& closed_reason() const = 0;
  // One line without its newline. Both throw PeerError at the deadline or on any failure; a fatal
  // error closes the channel.
  virtual void send_line(const std::string& line, Clock::time_point deadline) = 0;
  virtual std::string receive_line(Clock::time_point deadline) = 0;
  // Best effort, never blocks: tells the peer and closes the stream.
  virtual void close(const std::string& reason, const std::string& last_line) = 0;
};

inline std::string peer_label(const std::string& role) {
  return role + " peer";
}

// Capped at ~30 years: a timeout written as 1e20 must not overflow the clock's integer ticks.
inline PeerChannel::Clock::duration timeout_duration(double seconds) {
  return std::chrono::duration_cast<PeerChannel::Clock::duration>(
      std::chrono::duration<double>(seconds < 1e9 ? seconds : 1e9));
}

inline PeerChannel::Clock::time_point deadline_after(double seconds) {
  return PeerChannel::Clock::now() + timeout_duration(seconds);
}

}  // namespace jamsim
