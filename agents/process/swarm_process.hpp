// The swarm: owns X and the graph, and on each settled active set applies the consensus update and
// publishes X[k+1] with z_k, c(G^D_k) and the component count (MODEL.md sections 1 and 5).
#pragma once

#include "agents/consensus.hpp"
#include "agents/graph.hpp"
#include "agents/process/events.hpp"
#include "agents/process/phase.hpp"
#include "sim/kernel.hpp"

namespace jamsim {

class SwarmProcess final : public Process {
 public:
  SwarmProcess(Graph graph, State x0) : graph_(std::move(graph)), x_(std::move(x0)) {}

  std::string name() const override { return "swarm"; }
  void attach(Kernel& kernel);
  void handle(const Event& event, Kernel& kernel) override;

  const State& state() const { return x_; }

 private:
  Graph graph_;
  State x_;
  State next_;
  ProcessId id_ = kBroadcast;
};

}  // namespace jamsim
