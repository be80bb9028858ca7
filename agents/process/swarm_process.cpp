#include "agents/process/swarm_process.hpp"

namespace jamsim {

void SwarmProcess::attach(Kernel& kernel) {
  id_ = kernel.add(*this);
  kernel.subscribe<LinksSettled>(id_);
}

void SwarmProcess::handle(const Event& event, Kernel& kernel) {
  const auto* settled = event.as<LinksSettled>();
  if (settled == nullptr) return;
  consensus_step(graph_, settled->active, x_, next_);
  std::swap(x_, next_);
  kernel.publish(id_, settled->k, Phase::settle,
                 SwarmUpdated{settled->k, x_, disagreement(x_), graph_.group_index(settled->active),
                              graph_.component_count(settled->active)});
}

}  // namespace jamsim
