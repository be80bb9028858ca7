// The co-simulation's plan reply (players/strategies/external_strategy.hpp): a peer may send any
// line; it is a Plan, nullopt (stale) or a PeerError. The first byte picks who asks and for how
// many steps, so both players' validation is searched.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/scenario/scenario.hpp"
#include "players/strategies/external_strategy.hpp"
#include "players/strategies/peer_channel.hpp"

namespace {

// Three agents on a path, edge mode, both players planning (scenarios/paper-case-1.yaml).
constexpr const char* kScenario = R"(name: fuzz
steps: 10
network: {agents: 3, edges: [[0, 1], [1, 2]], weights: 0.25, x0: [1, 2, 4], link: {model: binary}}
utility: {a: 1, b: 0}
attacker: {mode: edge, strategy: rolling-horizon, energy: {kappa: 1.5, rho: 1.5},
           cost: {normal: 1, strong: 2}, horizon: 3, period: 1}
defender: {strategy: rolling-horizon, energy: {kappa: 0.5, rho: 0.5}, cost: {recover: 1},
           horizon: 2, period: 2}
)";

jamsim::Snapshot snapshot_for(jamsim::Role who) {
  static const jamsim::Scenario scenario = jamsim::parse_scenario(kScenario, "fuzz.yaml");
  jamsim::Snapshot s;
  s.who = who;
  s.k = 2;
  s.x = scenario.x0;
  s.spec = scenario.game;
  if (who == jamsim::Role::defender) s.attacker_now = jamsim::Action{};
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 64 * 1024) return -1;
  static const jamsim::Snapshot attacker = snapshot_for(jamsim::Role::attacker);
  static const jamsim::Snapshot defender = snapshot_for(jamsim::Role::defender);
  const jamsim::Snapshot& s = (data[0] & 1) ? defender : attacker;
  const int steps = 1 + ((data[0] >> 1) & 3);
  const std::string line(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    (void)jamsim::parse_plan_reply(line, s, steps, "fuzz peer");
  } catch (const jamsim::PeerError&) {
    // The promised refusal: the run applies the peer's fault policy.
  }
  return 0;
}
