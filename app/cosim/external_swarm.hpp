// The swarm played by another process (network.dynamics external, docs/protocol.md): at each
// settled step it sends the active edges and reads X[k+1] back, validated (n rows of d finite
// numbers), then publishes SwarmUpdated with z, c and the components computed here from the
// graph, so the trace means the same with either swarm. It lives in sim/ because it needs the
// socket layer, which agents/ must not depend on. A swarm peer has no fallback: errors abort.
#pragma once

#include <string>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"
#include "agents/process/events.hpp"
#include "agents/process/phase.hpp"
#include "players/strategies/peer_channel.hpp"
#include "sim/kernel.hpp"

namespace jamsim {

class ExternalSwarmProcess final : public Process {
 public:
  ExternalSwarmProcess(Graph graph, State x0, PeerChannel& channel, double reply_timeout)
      : graph_(std::move(graph)),
        x_(std::move(x0)),
        channel_(channel),
        reply_timeout_(reply_timeout) {}

  std::string name() const override { return "swarm"; }
  void attach(Kernel& kernel);
  void handle(const Event& event, Kernel& kernel) override;

  const State& state() const { return x_; }

 private:
  Graph graph_;
  State x_;
  PeerChannel& channel_;
  double reply_timeout_;
  ProcessId id_ = kBroadcast;
};

// The `step` message for step k (active edges E_k, and X[k] for reference).
std::string swarm_step_message(Step k, const EdgeSet& active, const State& x);
// Parses and validates a `state` reply: X[k+1] as rows x cols. Throws PeerError naming `peer`
// and the field.
State parse_state_reply(const std::string& line, Step k, Eigen::Index rows, Eigen::Index cols,
                        const std::string& peer);

}  // namespace jamsim
