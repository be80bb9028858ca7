#include "players/strategies/scripted_strategy.hpp"

#include <algorithm>

namespace jamsim {

Plan ScriptedStrategy::decide(const Snapshot& snapshot, int steps) {
  Plan plan;
  plan.actions.resize(static_cast<std::size_t>(steps));
  auto it = std::lower_bound(script_.begin(), script_.end(), snapshot.k,
                             [](const auto& entry, Step k) { return entry.first < k; });
  for (; it != script_.end() && it->first < snapshot.k + steps; ++it)
    plan.actions[static_cast<std::size_t>(it->first - snapshot.k)] = it->second;
  return plan;
}

}  // namespace jamsim
