// Hand-built games and snapshots for planner tests: the paper's path of three agents
// (edges e0 = (0,1), e1 = (1,2), weights 0.25) unless a test builds its own graph.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "players/snapshot.hpp"
#include "support/graphs.hpp"

namespace jamsim::test {

struct PlayerSetup {
  double kappa = 1.0;
  double rho = 1.0;
  int horizon = 1;
  std::optional<Step> period = 1;  // nullopt: never decides
  Step offset = 0;
};

struct GameSetup {
  PlayerSetup attacker;
  PlayerSetup defender;
  double a = 1.0;
  double b = 0.0;
  double cost_normal = 1.0;
  double cost_strong = 2.0;
  double cost_recover = 1.0;
  AttackMode mode = AttackMode::edge;
};

inline std::shared_ptr<const GameSpec> make_game(const GameSetup& g, Graph graph = path3()) {
  auto spec = std::make_shared<GameSpec>();
  spec->link = LinkModel::binary(graph.edge_count());
  spec->graph = std::move(graph);
  spec->a = g.a;
  spec->b = g.b;
  spec->mode = g.mode;
  spec->cost_normal = g.cost_normal;
  spec->cost_strong = g.cost_strong;
  spec->cost_recover = g.cost_recover;
  const PlayerSetup* setups[2] = {&g.attacker, &g.defender};
  for (int i = 0; i < 2; ++i) {
    const PlayerSetup& p = *setups[i];
    spec->players[static_cast<std::size_t>(i)] = PlayerSpec{
        EnergyParams{p.kappa, p.rho},
        p.period ? DecisionSchedule::periodic(*p.period, p.offset) : DecisionSchedule::never(),
        p.horizon};
  }
  return spec;
}

inline Snapshot make_snapshot(std::shared_ptr<const GameSpec> spec, Role who, Step k,
                              std::vector<double> x, double spent_a = 0.0, double spent_d = 0.0,
                              std::optional<Action> attacker_now = std::nullopt) {
  Snapshot s;
  s.who = who;
  s.k = k;
  s.x = State(static_cast<Eigen::Index>(x.size()), 1);
  for (std::size_t i = 0; i < x.size(); ++i) s.x(static_cast<Eigen::Index>(i), 0) = x[i];
  s.spent = {spent_a, spent_d};
  if (who == Role::defender) s.attacker_now = attacker_now.value_or(Action{});
  s.spec = std::move(spec);
  return s;
}

// Sets of at most 64 edges, as in the planner's tests.
inline Action normal(Mask m) {
  Action a;
  a.normal = EdgeSet::from_mask(m, kMaxMaskBits);
  return a;
}
inline Action strong(Mask m) {
  Action a;
  a.strong = EdgeSet::from_mask(m, kMaxMaskBits);
  return a;
}
inline Action recover(Mask m) {
  Action a;
  a.recover = EdgeSet::from_mask(m, kMaxMaskBits);
  return a;
}

}  // namespace jamsim::test
