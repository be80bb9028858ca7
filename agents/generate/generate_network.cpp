// Compiled with -ffp-contract=off (agents/CMakeLists.txt): the distances of a geometric graph
// are computed as docs/scenario.md writes them, each operation rounded.
#include "agents/generate/generate_network.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "agents/random.hpp"

namespace jamsim {
namespace {

std::int64_t pair_count(int n) {
  return static_cast<std::int64_t>(n) * (n - 1) / 2;
}

void add_edge(std::vector<Edge>& edges, int u, int v, const char* key) {
  if (static_cast<std::int64_t>(edges.size()) >= kMaxGeneratedEdges)
    throw GenerateError(key, "the generated graph has more than " +
                                 std::to_string(kMaxGeneratedEdges) + " edges (at most " +
                                 std::to_string(kMaxGeneratedEdges) + ")");
  edges.push_back(Edge{u, v});
}

void check_spec(const GenerateSpec& s) {
  if (s.kind == NetworkKind::grid) {
    if (s.rows < 1 || s.cols < 1) throw GenerateError("rows", "rows and cols must be at least 1");
    const std::int64_t n = static_cast<std::int64_t>(s.rows) * s.cols;
    if (n < 2) throw GenerateError("rows", "a grid needs at least 2 agents (rows * cols >= 2)");
    if (n > kMaxGeneratedAgents)
      throw GenerateError("rows", "rows * cols is " + std::to_string(n) + " agents (at most " +
                                      std::to_string(kMaxGeneratedAgents) + ")");
    return;
  }
  const int lo = s.kind == NetworkKind::ring ? 3 : 2;
  const int hi = is_random(s.kind) ? kMaxRandomAgents : kMaxGeneratedAgents;
  if (s.agents < lo || s.agents > hi)
    throw GenerateError("agents", std::string("a ") + to_string(s.kind) + " graph takes " +
                                      std::to_string(lo) + ".." + std::to_string(hi) +
                                      " agents, got " + std::to_string(s.agents));
  if (s.kind == NetworkKind::complete && pair_count(s.agents) > kMaxGeneratedEdges)
    throw GenerateError("agents", "a complete graph of " + std::to_string(s.agents) +
                                      " agents has " + std::to_string(pair_count(s.agents)) +
                                      " edges (at most " + std::to_string(kMaxGeneratedEdges) +
                                      ")");
  if (s.kind == NetworkKind::geometric) {
    if (s.dim != 2 && s.dim != 3) throw GenerateError("dim", "dim must be 2 or 3");
    if (!(s.radius > 0) || !std::isfinite(s.radius))
      throw GenerateError("radius", "the radius must be positive and finite");
  }
  if (s.kind == NetworkKind::erdos_renyi && !(s.p > 0 && s.p <= 1))
    throw GenerateError("p", "p must be in (0, 1]");
}

GeneratedNetwork draw_geometric(const GenerateSpec& s, std::uint64_t seed) {
  GeneratedNetwork g;
  g.agents = s.agents;
  g.positions.resize(s.agents, s.dim);
  SplitMix64 rng(seed);
  for (int i = 0; i < s.agents; ++i)
    for (int c = 0; c < s.dim; ++c) g.positions(i, c) = unit_double(rng.next());
  for (int u = 0; u < s.agents; ++u)
    for (int v = u + 1; v < s.agents; ++v) {
      double sum = 0.0;
      for (int c = 0; c < s.dim; ++c) {
        const double d = g.positions(u, c) - g.positions(v, c);
        sum += d * d;
      }
      if (std::sqrt(sum) <= s.radius) add_edge(g.edges, u, v, "radius");
    }
  return g;
}

GeneratedNetwork draw_erdos_renyi(const GenerateSpec& s, std::uint64_t seed) {
  GeneratedNetwork g;
  g.agents = s.agents;
  SplitMix64 rng(seed);
  for (int u = 0; u < s.agents; ++u)
    for (int v = u + 1; v < s.agents; ++v)
      if (unit_double(rng.next()) < s.p) add_edge(g.edges, u, v, "p");
  return g;
}

GeneratedNetwork draw_fixed(const GenerateSpec& s) {
  GeneratedNetwork g;
  const int n = s.kind == NetworkKind::grid ? s.rows * s.cols : s.agents;
  g.agents = n;
  switch (s.kind) {
    case NetworkKind::grid:  // agent r * cols + c; right neighbour, then the one below
      for (int u = 0; u < n; ++u) {
        if (u % s.cols + 1 < s.cols) g.edges.push_back({u, u + 1});
        if (u / s.cols + 1 < s.rows) g.edges.push_back({u, u + s.cols});
      }
      break;
    case NetworkKind::ring:
    case NetworkKind::path:
      for (int u = 0; u + 1 < n; ++u) g.edges.push_back({u, u + 1});
      if (s.kind == NetworkKind::ring) g.edges.push_back({0, n - 1});
      break;
    case NetworkKind::star:
      for (int v = 1; v < n; ++v) g.edges.push_back({0, v});
      break;
    default:  // complete
      g.edges.reserve(static_cast<std::size_t>(pair_count(n)));
      for (int u = 0; u < n; ++u)
        for (int v = u + 1; v < n; ++v) g.edges.push_back({u, v});
      break;
  }
  std::sort(g.edges.begin(), g.edges.end(),
            [](const Edge& a, const Edge& b) { return std::pair(a.u, a.v) < std::pair(b.u, b.v); });
  return g;
}

// Each agent's component, by the smallest agent in it (union by smaller root).
std::vector<int> component_roots(int n, const std::vector<Edge>& edges) {
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const Edge& e : edges) {
    const int a = find(e.u);
    const int b = find(e.v);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = find(i);
  return parent;
}

// The largest component (the one with the smallest agent on a tie), renumbered in increasing
// order of the drawn indices; edges keep their order, which stays lexicographic.
GeneratedNetwork keep_largest(GeneratedNetwork g, const std::vector<int>& root) {
  std::vector<int> size(root.size(), 0);
  for (const int r : root) ++size[static_cast<std::size_t>(r)];
  const int best = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  if (size[static_cast<std::size_t>(best)] < 2)
    throw GenerateError("connect",
                        "the generated graph has no edges: its largest component is "
                        "one agent");
  std::vector<int> renumber(root.size(), -1);
  std::vector<int> kept;
  for (std::size_t i = 0; i < root.size(); ++i)
    if (root[i] == best) {
      renumber[i] = static_cast<int>(kept.size());
      kept.push_back(static_cast<int>(i));
    }
  std::vector<Edge> edges;
  for (const Edge& e : g.edges)
    if (root[static_cast<std::size_t>(e.u)] == best)
      edges.push_back(
          {renumber[static_cast<std::size_t>(e.u)], renumber[static_cast<std::size_t>(e.v)]});
  if (g.positions.rows() > 0) {
    State positions(static_cast<Eigen::Index>(kept.size()), g.positions.cols());
    for (std::size_t i = 0; i < kept.size(); ++i)
      positions.row(static_cast<Eigen::Index>(i)) = g.positions.row(kept[i]);
    g.positions = std::move(positions);
  }
  g.agents = static_cast<int>(kept.size());
  g.edges = std::move(edges);
  g.drawn_index = std::move(kept);
  return g;
}

int component_count(const std::vector<int>& root) {
  int count = 0;
  for (std::size_t i = 0; i < root.size(); ++i) count += root[i] == static_cast<int>(i) ? 1 : 0;
  return count;
}

const char* density_key(NetworkKind kind) {
  return kind == NetworkKind::geometric ? "radius" : "p";
}

}  // namespace

const char* to_string(NetworkKind kind) {
  switch (kind) {
    case NetworkKind::geometric:
      return "geometric";
    case NetworkKind::erdos_renyi:
      return "erdos-renyi";
    case NetworkKind::grid:
      return "grid";
    case NetworkKind::ring:
      return "ring";
    case NetworkKind::path:
      return "path";
    case NetworkKind::star:
      return "star";
    case NetworkKind::complete:
      break;
  }
  return "complete";
}

const char* to_string(ConnectRule rule) {
  switch (rule) {
    case ConnectRule::resample:
      return "resample";
    case ConnectRule::largest:
      return "largest";
    case ConnectRule::error:
      break;
  }
  return "error";
}

bool is_random(NetworkKind kind) {
  return kind == NetworkKind::geometric || kind == NetworkKind::erdos_renyi;
}

GeneratedNetwork draw_network(const GenerateSpec& spec, std::uint64_t seed) {
  GeneratedNetwork g = spec.kind == NetworkKind::geometric     ? draw_geometric(spec, seed)
                       : spec.kind == NetworkKind::erdos_renyi ? draw_erdos_renyi(spec, seed)
                                                               : draw_fixed(spec);
  g.seed = seed;
  g.drawn_index.resize(static_cast<std::size_t>(g.agents));
  std::iota(g.drawn_index.begin(), g.drawn_index.end(), 0);
  return g;
}

int resample_tries(int agents) {
  const std::int64_t pairs = std::max<std::int64_t>(pair_count(agents), 1);
  return static_cast<int>(std::clamp<std::int64_t>(kMaxPairTests / pairs, 1, kMaxResampleTries));
}

GeneratedNetwork generate_network(const GenerateSpec& spec) {
  check_spec(spec);
  if (!is_random(spec.kind)) return draw_network(spec, spec.seed);
  const int tries = spec.connect != ConnectRule::resample ? 1 : resample_tries(spec.agents);
  for (int t = 0; t < tries; ++t) {
    GeneratedNetwork g = draw_network(spec, spec.seed + static_cast<std::uint64_t>(t));
    g.tries = t + 1;
    const std::vector<int> root = component_roots(g.agents, g.edges);
    const int parts = component_count(root);
    if (parts == 1) return g;
    if (spec.connect == ConnectRule::largest) return keep_largest(std::move(g), root);
    if (spec.connect == ConnectRule::error)
      throw GenerateError("connect", "the generated graph is disconnected (" +
                                         std::to_string(parts) +
                                         " components): use connect: "
                                         "resample or largest, or a larger " +
                                         density_key(spec.kind));
  }
  throw GenerateError("connect",
                      "no connected graph in " + std::to_string(tries) + " tries (seeds " +
                          std::to_string(spec.seed) + ".." +
                          std::to_string(spec.seed + static_cast<std::uint64_t>(tries) - 1) +
                          "): make the " + density_key(spec.kind) + " larger");
}

}  // namespace jamsim
