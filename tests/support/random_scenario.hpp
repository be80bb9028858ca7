// Seeded random small scenarios for whole-run property tests: random horizons, periods, offsets,
// energies and costs, both attack modes, on the graphs of support/random_game.hpp. Everything is
// drawn from the generator handed in, so a failing seed reproduces exactly.
#pragma once

#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "app/scenario/scenario.hpp"
#include "support/random_game.hpp"

namespace jamsim::test {

struct RandomScenarioShape {
  int min_agents = 3;
  int max_agents = 4;
  int max_edges = 5;
  int max_horizon = 3;
  bool allow_node_mode = true;
  bool allow_offsets = true;
};

inline PlayerSpec random_player(std::mt19937& rng, const RandomScenarioShape& shape) {
  PlayerSpec p;
  p.energy = {uniform(rng, 0.5, 3.0), uniform(rng, 0.5, 2.5)};
  p.horizon = pick(rng, 1, shape.max_horizon);
  const int period = pick(rng, 1, p.horizon);
  const int offset = shape.allow_offsets ? pick(rng, 0, 2) : 0;
  p.schedule = DecisionSchedule::periodic(period, offset);
  return p;
}

inline Scenario random_scenario(std::mt19937& rng, Step steps,
                                const RandomScenarioShape& shape = {}) {
  Scenario s;
  s.name = "random";
  s.path = "random.yaml";
  s.steps = steps;
  auto game = std::make_shared<GameSpec>();
  const int n = pick(rng, shape.min_agents, shape.max_agents);
  game->graph = random_graph(rng, n, shape.max_edges);
  game->link = LinkModel::binary(game->graph.edge_count());
  game->a = 1.0;
  game->b = pick(rng, 0, 1) == 0 ? 0.0 : 0.5;
  game->mode = shape.allow_node_mode && pick(rng, 0, 3) == 0 ? AttackMode::node : AttackMode::edge;
  game->cost_normal = 1.0;
  game->cost_strong = std::vector<double>{1.5, 2.0, 3.0}[static_cast<std::size_t>(pick(rng, 0, 2))];
  game->cost_recover = uniform(rng, 0.5, 1.5);
  game->players[0] = random_player(rng, shape);
  game->players[1] = random_player(rng, shape);
  s.x0 = State(n, 1);
  for (int i = 0; i < n; ++i) s.x0(i, 0) = static_cast<double>(pick(rng, 0, 9));
  s.game = game;
  s.attacker.strategy = strategies().find("rolling-horizon");
  s.defender.strategy = strategies().find("rolling-horizon");
  return s;
}

}  // namespace jamsim::test
