// The games bench/planner_gap measures: random and geometric connected graphs with m edges, both
// players deciding every step over the same horizon, with budgets of B attack edges per step.
// Every case is a fixed function of its parameters through one splitmix64 stream (no standard
// distribution, whose output differs between standard libraries).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

#include "players/game_spec.hpp"
#include "players/snapshot.hpp"

namespace jamsim::gap {

enum class Kind { random, geometric };

inline const char* to_string(Kind k) {
  return k == Kind::random ? "random" : "geometric";
}

class Stream {
 public:
  explicit Stream(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t s_;
};

// About 1.5 edges per agent, with room for m edges.
inline int agents_for(int m) {
  int n = std::max(4, (2 * m + 2) / 3);
  while (n * (n - 1) / 2 < m) ++n;
  return n;
}

// Metropolis weights, 1 / (1 + max(d_i, d_j)): every agent's sum stays below 1.
inline Graph weighted(int n, std::vector<Edge> edges) {
  std::vector<int> degree(static_cast<std::size_t>(n), 0);
  for (const Edge& e : edges) {
    ++degree[static_cast<std::size_t>(e.u)];
    ++degree[static_cast<std::size_t>(e.v)];
  }
  std::vector<double> w;
  for (const Edge& e : edges)
    w.push_back(1.0 / (1.0 + std::max(degree[static_cast<std::size_t>(e.u)],
                                      degree[static_cast<std::size_t>(e.v)])));
  return Graph(n, std::move(edges), std::move(w));
}

inline bool has_edge(const std::vector<Edge>& edges, int u, int v) {
  return std::any_of(edges.begin(), edges.end(), [&](const Edge& e) {
    return (e.u == u && e.v == v) || (e.u == v && e.v == u);
  });
}

// A random spanning tree, then random extra edges.
inline Graph random_graph(int m, Stream& rng) {
  const int n = agents_for(m);
  std::vector<Edge> edges;
  for (int v = 1; v < n; ++v) edges.push_back({rng.below(v), v});
  while (static_cast<int>(edges.size()) < m) {
    const int u = rng.below(n);
    const int v = rng.below(n);
    if (u != v && !has_edge(edges, std::min(u, v), std::max(u, v)))
      edges.push_back({std::min(u, v), std::max(u, v)});
  }
  return weighted(n, std::move(edges));
}

// Agents uniform in the unit square: the Euclidean minimum spanning tree (Kruskal), then the
// shortest other pairs up to m edges, as a radio range that just connects the swarm would.
inline Graph geometric_graph(int m, Stream& rng) {
  const int n = agents_for(m);
  std::vector<std::pair<double, double>> at;
  for (int i = 0; i < n; ++i) at.emplace_back(rng.unit(), rng.unit());
  std::vector<std::pair<double, Edge>> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dx =
          at[static_cast<std::size_t>(i)].first - at[static_cast<std::size_t>(j)].first;
      const double dy =
          at[static_cast<std::size_t>(i)].second - at[static_cast<std::size_t>(j)].second;
      pairs.push_back({dx * dx + dy * dy, Edge{i, j}});
    }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> root(static_cast<std::size_t>(n));
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int v) {
    while (root[static_cast<std::size_t>(v)] != v) v = root[static_cast<std::size_t>(v)];
    return v;
  };
  std::vector<Edge> edges;
  for (const auto& [d, e] : pairs)
    if (find(e.u) != find(e.v)) {
      root[static_cast<std::size_t>(find(e.u))] = find(e.v);
      edges.push_back(e);
    }
  for (const auto& [d, e] : pairs)
    if (static_cast<int>(edges.size()) < m && !has_edge(edges, e.u, e.v)) edges.push_back(e);
  return weighted(n, std::move(edges));
}

// Both players decide every step over horizon h. `budget` B is what a window affords the
// attacker from rest: energy kappa = B + 0.5 and rho = B / h, so a window's first move can jam
// up to B + (h - 1) B / h edges normally (strong jams cost 2) and a long run B / h a step; the
// defender has half of it (recover costs 1). kappa = rho would let a window's savings make the
// move list (and the exact tree) grow as C(m, B h).
inline std::shared_ptr<const GameSpec> make_spec(Graph graph, int h, int budget) {
  auto spec = std::make_shared<GameSpec>();
  spec->link = LinkModel::binary(graph.edge_count());
  spec->graph = std::move(graph);
  spec->a = 1.0;
  spec->b = 0.0;
  spec->cost_normal = 1.0;
  spec->cost_strong = 2.0;
  spec->cost_recover = 1.0;
  const double b = budget;
  spec->players[0] = PlayerSpec{EnergyParams{b + 0.5, b / h}, DecisionSchedule::periodic(1, 0), h};
  spec->players[1] =
      PlayerSpec{EnergyParams{b / 2 + 0.5, b / (2 * h)}, DecisionSchedule::periodic(1, 0), h};
  return spec;
}

inline State random_state(int n, Stream& rng) {
  State x(n, 1);
  for (int i = 0; i < n; ++i) x(i, 0) = 10.0 * rng.unit();
  return x;
}

inline Snapshot snapshot(const std::shared_ptr<const GameSpec>& spec, Role who, Step k,
                         const State& x, std::array<double, 2> spent,
                         std::optional<Action> attacker_now = std::nullopt) {
  Snapshot s;
  s.who = who;
  s.k = k;
  s.x = x;
  s.spent = spent;
  if (who == Role::defender) s.attacker_now = attacker_now.value_or(Action{});
  s.spec = spec;
  return s;
}

}  // namespace jamsim::gap
