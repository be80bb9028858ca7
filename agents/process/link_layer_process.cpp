#include "agents/process/link_layer_process.hpp"

namespace jamsim {

void LinkLayerProcess::attach(Kernel& kernel) {
  id_ = kernel.add(*this);
  kernel.subscribe<JamChanged>(id_);
  kernel.subscribe<RecoveryChanged>(id_);
}

void LinkLayerProcess::start(Kernel& kernel) {
  kernel.send(id_, id_, 0, Phase::settle, SettleDue{});
}

void LinkLayerProcess::handle(const Event& event, Kernel& kernel) {
  if (const auto* jam = event.as<JamChanged>()) {
    level_[static_cast<std::size_t>(jam->edge)] = jam->level;
  } else if (const auto* rec = event.as<RecoveryChanged>()) {
    boosted_[static_cast<std::size_t>(rec->edge)] = rec->boosted;
  } else if (event.as<SettleDue>() != nullptr) {
    EdgeSet active(model_.edges());
    for (int e = 0; e < model_.edges(); ++e)
      if (model_.is_up(e, level_[static_cast<std::size_t>(e)],
                       boosted_[static_cast<std::size_t>(e)]))
        active.set(e);
    const Step k = event.key.step;
    kernel.publish(id_, k, Phase::settle, LinksSettled{k, active});
    kernel.send(id_, id_, k + 1, Phase::settle, SettleDue{});
  }
}

}  // namespace jamsim
