// The co-simulation session of one run: it owns the peer hub, admits the external peers before
// step 0, turns peer notices into `peer` trace events, and says bye (or error) to every peer at
// the end. It is added to the kernel first, so its join runs before anything else of step 0 and
// inside the kernel's error handling: a peer that cannot join still leaves a closed trace.
#pragma once

#include <string>

#include "players/peer_channel.hpp"
#include "sim/kernel.hpp"
#include "sim/peer_link.hpp"
#include "sim/scenario.hpp"

namespace jamsim {

class CosimSession final : public Process {
 public:
  // Expects a peer for every external player and for network.dynamics external.
  CosimSession(const Scenario& scenario, Step steps);

  static bool needed(const Scenario& scenario);

  std::string name() const override { return "cosim"; }
  void attach(Kernel& kernel);
  void start(Kernel& kernel) override;
  void handle(const Event& event, Kernel& kernel) override;
  void finish(Kernel& kernel) override;

  // The channel of an expected peer ("attacker", "defender", "swarm").
  PeerChannel& channel(const std::string& role);
  // Publishes a `peer` event at the step and phase being delivered.
  void notice(PeerEvent event);

 private:
  struct Peer {
    std::string role;
    std::string endpoint;
    bool abort = true;
    std::string fallback;
    PeerChannel* channel = nullptr;
  };

  PeerHub hub_;
  std::vector<Peer> peers_;
  Kernel* kernel_ = nullptr;
  ProcessId id_ = kBroadcast;
};

}  // namespace jamsim
