// The graphs and decisions the benchmarks time, built by hand (no scenario file): the paper's path
// of three agents and a ladder of path, cycle, star, complete and random connected graphs. Every
// case is a fixed function of its parameters (random graphs and states come from a seeded
// std::mt19937), so two runs time exactly the same decisions.
#pragma once

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "players/game_spec.hpp"
#include "players/snapshot.hpp"

namespace jamsim::bench {

enum class Family { paper, path, cycle, star, complete, random };

inline const char* to_string(Family f) {
  switch (f) {
    case Family::paper:
      return "paper";
    case Family::path:
      return "path";
    case Family::cycle:
      return "cycle";
    case Family::star:
      return "star";
    case Family::complete:
      return "complete";
    case Family::random:
      return "random";
  }
  return "?";
}

// Agents of the family's graph with m edges; 0 when the family has no such graph.
inline int agents_for(Family f, int m) {
  switch (f) {
    case Family::paper:
      return m == 2 ? 3 : 0;
    case Family::path:
    case Family::star:
      return m >= 1 ? m + 1 : 0;
    case Family::cycle:
      return m >= 3 ? m : 0;
    case Family::complete:
      for (int n = 2; n * (n - 1) / 2 <= m; ++n)
        if (n * (n - 1) / 2 == m) return n;
      return 0;
    case Family::random: {  // about 1.5 edges per agent, and room for m edges
      if (m < 2) return 0;
      int n = std::max(3, (2 * m + 2) / 3);
      while (n * (n - 1) / 2 < m) ++n;
      return n;
    }
  }
  return 0;
}

// A connected graph: a random spanning tree, then random extra edges.
inline std::vector<Edge> random_edges(int n, int m, std::mt19937& rng) {
  std::vector<Edge> edges;
  std::vector<std::vector<char>> used(static_cast<std::size_t>(n),
                                      std::vector<char>(static_cast<std::size_t>(n), 0));
  auto add = [&](int u, int v) {
    if (u > v) std::swap(u, v);
    if (u == v || used[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)] != 0) return false;
    used[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)] = 1;
    edges.push_back({u, v});
    return true;
  };
  for (int v = 1; v < n; ++v) add(std::uniform_int_distribution<int>(0, v - 1)(rng), v);
  std::uniform_int_distribution<int> node(0, n - 1);
  while (static_cast<int>(edges.size()) < m) add(node(rng), node(rng));
  return edges;
}

inline Graph make_graph(Family f, int m, std::uint32_t seed = 1) {
  const int n = agents_for(f, m);
  if (n == 0) throw std::invalid_argument("no such graph");
  std::vector<Edge> edges;
  switch (f) {
    case Family::paper:
    case Family::path:
      for (int i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
      break;
    case Family::cycle:
      for (int i = 0; i < n; ++i)
        edges.push_back({std::min(i, (i + 1) % n), std::max(i, (i + 1) % n)});
      break;
    case Family::star:
      for (int i = 1; i < n; ++i) edges.push_back({0, i});
      break;
    case Family::complete:
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) edges.push_back({i, j});
      break;
    case Family::random: {
      std::mt19937 rng(seed * 7919u + static_cast<std::uint32_t>(m));
      edges = random_edges(n, m, rng);
      break;
    }
  }
  // Equal weights that keep every agent's sum below 1 (0.25 on the paper's path).
  const int most = max_degree(n, edges);
  const double w = f == Family::paper ? 0.25 : 1.0 / (most + 1);
  return Graph(n, edges, std::vector<double>(edges.size(), w));
}

inline State make_state(Family f, int n, std::uint32_t seed = 1) {
  State x(n, 1);
  if (f == Family::paper) {
    x << 1.0, 2.0, 4.0;
    return x;
  }
  std::mt19937 rng(seed * 104729u + static_cast<std::uint32_t>(n));
  std::uniform_int_distribution<int> v(0, 40);
  for (int i = 0; i < n; ++i) x(i, 0) = v(rng) / 4.0;  // quarters: exact in binary, so ties happen
  return x;
}

struct DecisionCase {
  Family family = Family::paper;
  int m = 2;
  int horizon = 3;           // the decider's
  int opponent_horizon = 3;  // the other player's
  int budget = 1;            // simultaneous normal jams (and recoveries) per step
  Role who = Role::attacker;

  std::string name() const {
    std::string s = std::string(bench::to_string(family)) + "/m=" + std::to_string(m) +
                    "/h=" + std::to_string(horizon);
    if (opponent_horizon != horizon) s += "/hq=" + std::to_string(opponent_horizon);
    return s + "/B=" + std::to_string(budget) + "/" + jamsim::to_string(who);
  }
};

// Both players supply `budget` per step from `budget` at k = 0 (kappa = rho = budget), so either
// can act on `budget` edges at once at the root, or save for more later; normal jamming and
// recovery cost 1, strong jamming 2. Both decide every step; the decision is at k = 0, and the
// defender sees the jam the attacker is given here (`attacker_now`).
inline std::shared_ptr<const GameSpec> make_spec(const DecisionCase& c) {
  auto spec = std::make_shared<GameSpec>();
  spec->graph = make_graph(c.family, c.m);
  spec->link = LinkModel::binary(c.m);
  spec->a = 1.0;
  spec->b = 0.0;
  spec->cost_normal = 1.0;
  spec->cost_strong = 2.0;
  spec->cost_recover = 1.0;
  const int h_attacker = c.who == Role::attacker ? c.horizon : c.opponent_horizon;
  const int h_defender = c.who == Role::defender ? c.horizon : c.opponent_horizon;
  const auto budget = static_cast<double>(c.budget);
  spec->players[0] =
      PlayerSpec{EnergyParams{budget, budget}, DecisionSchedule::periodic(1, 0), h_attacker};
  spec->players[1] =
      PlayerSpec{EnergyParams{budget, budget}, DecisionSchedule::periodic(1, 0), h_defender};
  return spec;
}

// A defender decides after the attacker normally jammed the first `budget` edges at k = 0.
inline Snapshot make_snapshot(const DecisionCase& c) {
  Snapshot s;
  s.who = c.who;
  s.k = 0;
  s.spec = make_spec(c);
  s.x = make_state(c.family, s.spec->graph.agents());
  if (c.who == Role::defender) {
    Action jam;
    jam.normal = EdgeSet::from_mask(low_bits(std::min(c.budget, c.m)), c.m);
    s.attacker_now = jam;
  }
  return s;
}

}  // namespace jamsim::bench
