// A strategy that plays a fixed script: at each decision it commits to the scripted actions of
// its committed steps (empty where the script says nothing).
#pragma once

#include <utility>
#include <vector>

#include "players/snapshot.hpp"

namespace jamsim {

class ScriptedStrategy final : public Strategy {
 public:
  explicit ScriptedStrategy(std::vector<std::pair<Step, Action>> script)
      : script_(std::move(script)) {}
  const char* name() const override { return "scripted"; }
  Plan decide(const Snapshot& snapshot, int steps) override;

 private:
  std::vector<std::pair<Step, Action>> script_;  // ascending by step
};

}  // namespace jamsim
