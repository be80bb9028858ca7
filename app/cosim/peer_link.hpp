// The co-simulation transport: jamsim listens on each peer's endpoint (TCP or a Unix stream
// socket), accepts the peers, reads their hellos, and then exchanges JSON lines with each of them
// (docs/protocol.md). Everything runs on one boost::asio::io_context driven by the caller's thread
// with a deadline around every wait, so no read, write, accept or hello can hang the run, and a
// line is capped (kMaxPeerLine) so a flooding peer is an error, not unbounded memory.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "app/scenario/endpoint.hpp"
#include "players/strategies/peer_channel.hpp"

namespace jamsim {

// A line longer than this (without its newline) breaks the protocol.
inline constexpr std::size_t kMaxPeerLine = std::size_t{1} << 20;

// The outcome of one expected peer's join.
struct PeerJoin {
  bool joined = false;
  std::string name;                 // from its hello (may be empty)
  std::string reason;               // why it did not join: names the peer and what went wrong
  int protocol = kProtocolVersion;  // the version its hello named
};

class PeerHub {
 public:
  PeerHub();
  ~PeerHub();
  PeerHub(const PeerHub&) = delete;
  PeerHub& operator=(const PeerHub&) = delete;

  // Registers a peer ("attacker", "defender" or "swarm"). The channel stays closed until join()
  // admits the peer, and lives as long as the hub. `abort_on_failure`: when this peer cannot
  // join, join() stops at once instead of waiting for the others. `welcome` is the line the peer
  // gets once everyone has joined, written within `reply_timeout`.
  // A non-empty `token` must be in the peer's hello (protocol 2); with an empty one, a hello
  // must carry none.
  PeerChannel& expect(const std::string& role, const std::string& endpoint, double join_timeout,
                      double reply_timeout, bool abort_on_failure, std::string welcome,
                      std::string token = "");

  // Listens on every endpoint and admits peers until each expected peer has joined or failed (a
  // bad hello, or no hello within its join_timeout). Then each joined peer gets its welcome,
  // which tells it the run starts. Never throws PeerError: each peer's outcome is in result().
  void join();
  const PeerJoin& result(const std::string& role) const;

  // Sends `last_line` to every open peer (best effort, never blocks), closes every stream and
  // removes the Unix socket files the hub created.
  void shutdown(const std::string& last_line);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jamsim
