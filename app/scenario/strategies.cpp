#include "app/scenario/strategies.hpp"

#include <memory>

#include "app/scenario/scenario.hpp"
#include "players/search/rolling_horizon.hpp"
#include "players/strategies/scripted_strategy.hpp"

namespace jamsim {
namespace {

std::unique_ptr<Strategy> make_rolling_horizon(const StrategyContext& c) {
  return std::make_unique<RollingHorizonStrategy>(c.scenario.player(c.role).planner);
}

std::unique_ptr<Strategy> make_scripted(const StrategyContext& c) {
  return std::make_unique<ScriptedStrategy>(c.scenario.player(c.role).script);
}

// Built only for a run: while a scenario is only checked there is no peer to play it.
std::unique_ptr<Strategy> make_external(const StrategyContext& c) {
  if (c.channel == nullptr) return nullptr;
  const ExternalPeerConfig& peer = c.scenario.player(c.role).external;
  ExternalStrategyOptions options;
  options.reply_timeout = peer.reply_timeout;
  options.abort_on_error = peer.on_error == ExternalPeerConfig::OnError::abort;
  options.fallback_rolling_horizon = peer.fallback == ExternalPeerConfig::Fallback::rolling_horizon;
  options.planner = c.scenario.player(c.role).planner;
  return std::make_unique<ExternalStrategy>(*c.channel, options, c.notice);
}

Strategies built_in() {
  Strategies s;
  // In the order the loader's "expected one of" message lists them.
  s.add({"rolling-horizon", {.needs_horizon = true}, make_rolling_horizon});
  s.add({"scripted", {.takes_script = true}, make_scripted});
  s.add({"none", {.idle = true}, [](const StrategyContext&) { return nullptr; }});
  s.add({"external", {.takes_peer = true}, make_external});
  return s;
}

}  // namespace

Strategies& strategies() {
  static Strategies registry = built_in();
  return registry;
}

const StrategyEntry* no_strategy() {
  static const StrategyEntry* none = strategies().find("none");
  return none;
}

}  // namespace jamsim
