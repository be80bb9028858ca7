// The link layer: per-edge power state (jamming level at the receivers, boosted or not). Jam and
// recovery events change it; at the settle phase it asks the link model which edges are up and
// publishes the active set E_k.
#pragma once

#include <vector>

#include "agents/link_model.hpp"
#include "agents/process/events.hpp"
#include "agents/process/phase.hpp"
#include "sim/kernel.hpp"

namespace jamsim {

class LinkLayerProcess final : public Process {
 public:
  explicit LinkLayerProcess(LinkModel model)
      : model_(std::move(model)),
        level_(static_cast<std::size_t>(model_.edges()), JamLevel::none),
        boosted_(static_cast<std::size_t>(model_.edges()), false) {}

  std::string name() const override { return "links"; }
  void attach(Kernel& kernel);
  void start(Kernel& kernel) override;
  void handle(const Event& event, Kernel& kernel) override;

  JamLevel level(int edge) const { return level_[static_cast<std::size_t>(edge)]; }
  bool boosted(int edge) const { return boosted_[static_cast<std::size_t>(edge)]; }

 private:
  LinkModel model_;
  std::vector<JamLevel> level_;
  std::vector<bool> boosted_;
  ProcessId id_ = kBroadcast;
};

}  // namespace jamsim
