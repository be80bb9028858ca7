// The strategies a scenario may name: one registry (players/strategies/strategy_registry.hpp)
// whose entries the loader checks `strategy` against and the run builds each player from. The
// built-in ones are registered in strategies.cpp, one line each; a program or a test may add
// more before it loads a scenario.
#pragma once

#include <functional>

#include "players/role.hpp"
#include "players/strategies/external_strategy.hpp"
#include "players/strategies/strategy_registry.hpp"

namespace jamsim {

struct Scenario;

// What a factory is given: the scenario (the player's config, the planner's options) and, for
// a player played by a peer, the peer's stream and where its fallback decisions are recorded.
struct StrategyContext {
  const Scenario& scenario;
  Role role;
  PeerChannel* channel = nullptr;  // null when only checking a scenario, or for no peer
  std::function<void(FallbackNotice)> notice;
};

using Strategies = StrategyRegistry<StrategyContext>;
using StrategyEntry = Strategies::Entry;

// The registry, with the built-in strategies: rolling-horizon, scripted, none, external.
Strategies& strategies();

// The entry of a player that plays nothing (a default PlayerConfig's).
const StrategyEntry* no_strategy();

// The name a scenario, the trace and `analyze` use.
inline const char* to_string(const StrategyEntry* strategy) {
  return strategy->name.c_str();
}

}  // namespace jamsim
