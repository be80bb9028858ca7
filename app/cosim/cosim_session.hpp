// The co-simulation session of one run: it owns the peer hub, admits the external peers before
// step 0, turns peer notices into `peer` trace events, and says bye (or error) to every peer at
// the end. Its join timer has the phase `join`, before anything else of step 0, and runs inside
// the kernel's error handling: a peer that cannot join still leaves a closed trace.
#pragma once

#include <string>

#include "agents/process/phase.hpp"
#include "app/cosim/peer_events.hpp"
#include "app/cosim/peer_link.hpp"
#include "app/scenario/scenario.hpp"
#include "players/strategies/external_strategy.hpp"
#include "players/strategies/peer_channel.hpp"
#include "sim/kernel.hpp"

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
  // Publishes a fallback decision as a `peer` event at the step and phase being delivered.
  void notice(const FallbackNotice& fallback);

 private:
  struct Peer {
    std::string role;
    std::string endpoint;
    bool token = false;
    bool abort = true;
    PeerEvent::Fallback fallback = PeerEvent::Fallback::none;
    PeerChannel* channel = nullptr;
  };

  PeerHub hub_;
  std::vector<Peer> peers_;
  Kernel* kernel_ = nullptr;
  ProcessId id_ = kBroadcast;
};

}  // namespace jamsim
