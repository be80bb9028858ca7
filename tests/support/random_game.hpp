// Seeded random games for the model's and the planners' tests, without the application (links
// the players libraries only): connected graphs, game specs, and decisions of either player with
// energy spent, the opponent's commitments and the attack of the step. Everything is drawn from
// the generator handed in, so a failing seed reproduces exactly.
#pragma once

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "players/game_spec.hpp"
#include "players/snapshot.hpp"

namespace jamsim::test {

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int pick(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

inline Graph random_graph(std::mt19937& rng, int n, int max_edges) {
  std::vector<Edge> edges;
  // A random spanning tree keeps the graph connected; extra edges are added without repeats.
  for (int v = 1; v < n; ++v) edges.push_back({pick(rng, 0, v - 1), v});
  const int extra = pick(rng, 0, std::max(0, max_edges - (n - 1)));
  for (int tries = 0; tries < 50 && static_cast<int>(edges.size()) < n - 1 + extra; ++tries) {
    const int u = pick(rng, 0, n - 1);
    const int v = pick(rng, 0, n - 1);
    if (u == v) continue;
    const bool seen = std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
      return (e.u == u && e.v == v) || (e.u == v && e.v == u);
    });
    if (!seen) edges.push_back({u, v});
  }
  const int most = max_degree(n, edges);
  std::vector<double> weights;
  for (std::size_t e = 0; e < edges.size(); ++e) weights.push_back(uniform(rng, 0.05, 0.9 / most));
  return Graph(n, edges, weights);
}

// A connected graph with m edges on as few or as many agents as that allows.
inline Graph random_graph_of_edges(std::mt19937& rng, int m) {
  int max_n = m + 1;
  int min_n = 2;
  while (min_n * (min_n - 1) / 2 < m) ++min_n;
  const int n = pick(rng, std::max(min_n, 3), max_n);
  std::vector<Edge> edges;
  auto present = [&](int u, int v) {
    return std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
      return (e.u == u && e.v == v) || (e.u == v && e.v == u);
    });
  };
  for (int v = 1; v < n; ++v) edges.push_back({pick(rng, 0, v - 1), v});
  while (static_cast<int>(edges.size()) < m) {
    const int u = pick(rng, 0, n - 1);
    const int v = pick(rng, 0, n - 1);
    if (u != v && !present(u, v)) edges.push_back({u, v});
  }
  std::shuffle(edges.begin(), edges.end(), rng);
  const int most = max_degree(n, edges);
  std::vector<double> weights;
  // Quarter-multiples make exact ties common; random weights make near-ties.
  const bool round = pick(rng, 0, 1) == 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
    weights.push_back(round ? 0.25 / most : uniform(rng, 0.05, 0.9 / most));
  return Graph(n, edges, weights);
}

inline PlayerSpec random_decision_player(std::mt19937& rng, int max_horizon) {
  PlayerSpec p;
  p.energy = {uniform(rng, 0.5, 3.0), uniform(rng, 0.5, 2.0)};
  if (pick(rng, 0, 3) == 0)
    p.energy = {static_cast<double>(pick(rng, 1, 3)), static_cast<double>(pick(rng, 1, 2))};
  p.horizon = pick(rng, 1, max_horizon);
  p.schedule = DecisionSchedule::periodic(pick(rng, 1, p.horizon), pick(rng, 0, 2));
  return p;
}

inline Action random_attack(std::mt19937& rng, const GameSpec& g) {
  if (g.mode == AttackMode::node) {
    const Mask nodes = low_bits(g.graph.agents());
    const Mask strong =
        static_cast<Mask>(pick(rng, 0, 7)) & nodes & (pick(rng, 0, 2) == 0 ? nodes : 0);
    const Mask normal = static_cast<Mask>(pick(rng, 0, 15)) & nodes & ~strong;
    return to_action(g.node_attack(normal, strong), g.graph.edge_count(), g.graph.agents());
  }
  MaskAction a;
  a.strong = static_cast<Mask>(pick(rng, 0, 63)) & g.graph.all_edges_mask() &
             (pick(rng, 0, 2) == 0 ? ~Mask{0} : 0);
  a.normal = static_cast<Mask>(pick(rng, 0, 63)) & g.graph.all_edges_mask() & ~a.strong;
  return to_action(a, g.graph.edge_count(), g.graph.agents());
}

struct Decision {
  Snapshot snapshot;
  int steps = 1;
};

// A decision of either player at one of its decision steps, with random energies spent so far,
// random commitments of the opponent from its earlier decisions and, for the defender, a random
// attacker action of this step.
inline Decision random_decision(std::mt19937& rng, int min_m = 2, int max_m = 6,
                                int max_horizon = 3) {
  auto spec = std::make_shared<GameSpec>();
  const int m = pick(rng, min_m, max_m);
  spec->graph = random_graph_of_edges(rng, m);
  spec->link = LinkModel::binary(m);
  spec->a = 1.0;
  spec->b = pick(rng, 0, 1) == 0 ? 0.0 : 0.5;
  spec->mode = pick(rng, 0, 3) == 0 ? AttackMode::node : AttackMode::edge;
  spec->cost_normal = 1.0;
  spec->cost_strong = std::vector<double>{1.5, 2.0, 3.0}[static_cast<std::size_t>(pick(rng, 0, 2))];
  spec->cost_recover = pick(rng, 0, 1) == 0 ? 1.0 : uniform(rng, 0.5, 1.5);
  spec->players[0] = random_decision_player(rng, max_horizon);
  spec->players[1] = random_decision_player(rng, max_horizon);

  Decision d;
  Snapshot& s = d.snapshot;
  s.who = pick(rng, 0, 1) == 0 ? Role::attacker : Role::defender;
  const PlayerSpec& me = spec->player(s.who);
  s.k = *me.schedule.first_at_or_after(pick(rng, 0, 4));
  d.steps = static_cast<int>(me.schedule.commitment_end(s.k, me.horizon) - s.k + 1);
  const int n = spec->graph.agents();
  s.x = State(n, 1);
  for (int i = 0; i < n; ++i)
    s.x(i, 0) = pick(rng, 0, 1) == 0 ? pick(rng, 0, 8) : uniform(rng, 0.0, 8.0);
  for (const Role r : {Role::attacker, Role::defender}) {
    const double most = s.k > 0 ? spec->player(r).energy.supply(s.k - 1) : 0.0;
    const double spent = pick(rng, 0, 2) == 0 ? most : uniform(rng, 0.0, most);
    s.spent[static_cast<std::size_t>(index(r))] = spent;
  }
  // The opponent's commitments from decisions before k reach at most to its next decision; like
  // every committed action they are affordable (the defender sees this step's attack).
  const Role q = opponent(s.who);
  const PlayerSpec& qs = spec->player(q);
  const auto next_q = qs.schedule.first_at_or_after(s.k);
  const Step known_to = next_q ? *next_q : s.k + me.horizon;
  double q_spent = s.spent[static_cast<std::size_t>(index(q))];
  auto affordable = [&](Action a, Step t) {
    const double cost = spec->cost(q, a);
    if (!qs.energy.affordable(q_spent, t, cost)) return Action{};
    q_spent += cost;
    return a;
  };
  if (s.who == Role::defender)
    s.attacker_now = pick(rng, 0, 3) == 0 ? Action{} : affordable(random_attack(rng, *spec), s.k);
  for (Step t = s.k; t < known_to && t < s.k + me.horizon; ++t) {
    if (pick(rng, 0, 2) == 0 || (s.who == Role::defender && t == s.k)) continue;
    Action a;
    if (q == Role::attacker)
      a = random_attack(rng, *spec);
    else
      a.recover =
          EdgeSet::from_mask(static_cast<Mask>(pick(rng, 0, 63)) & spec->graph.all_edges_mask(), m);
    s.opponent_commitments.emplace_back(t, affordable(a, t));
  }
  s.spec = spec;
  return d;
}

}  // namespace jamsim::test
