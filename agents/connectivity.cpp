#include "agents/connectivity.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>

namespace jamsim {
namespace {

// Unit-capacity augmenting paths, found by breadth-first search on residual arc lists. Flows
// here are at most the minimum degree, so a handful of searches per pair is all it costs.
class FlowNetwork {
 public:
  explicit FlowNetwork(int nodes) : out_(static_cast<std::size_t>(nodes)) {}

  void add_arc(int from, int to, int capacity) {
    out_[static_cast<std::size_t>(from)].push_back(static_cast<int>(arcs_.size()));
    arcs_.push_back({to, capacity});
    out_[static_cast<std::size_t>(to)].push_back(static_cast<int>(arcs_.size()));
    arcs_.push_back({from, 0});
  }

  // Max flow from source to sink, stopping early once it reaches `enough` (a cut that large
  // cannot lower the minimum being sought).
  int max_flow(int source, int sink, int enough) {
    int flow = 0;
    std::vector<int> via(out_.size());
    while (flow < enough) {
      std::fill(via.begin(), via.end(), -1);
      std::queue<int> frontier;
      frontier.push(source);
      via[static_cast<std::size_t>(source)] = -2;
      while (!frontier.empty() && via[static_cast<std::size_t>(sink)] == -1) {
        const int u = frontier.front();
        frontier.pop();
        for (const int a : out_[static_cast<std::size_t>(u)]) {
          const Arc& arc = arcs_[static_cast<std::size_t>(a)];
          if (arc.capacity > 0 && via[static_cast<std::size_t>(arc.to)] == -1) {
            via[static_cast<std::size_t>(arc.to)] = a;
            frontier.push(arc.to);
          }
        }
      }
      if (via[static_cast<std::size_t>(sink)] == -1) break;
      for (int v = sink; v != source;) {
        const int a = via[static_cast<std::size_t>(v)];
        --arcs_[static_cast<std::size_t>(a)].capacity;
        ++arcs_[static_cast<std::size_t>(a ^ 1)].capacity;
        v = arcs_[static_cast<std::size_t>(a ^ 1)].to;
      }
      ++flow;
    }
    return flow;
  }

 private:
  struct Arc {
    int to;
    int capacity;
  };
  std::vector<Arc> arcs_;  // arc a ^ 1 is the reverse of arc a
  std::vector<std::vector<int>> out_;
};

std::vector<Mask> adjacency(const Graph& graph) {
  std::vector<Mask> adj(static_cast<std::size_t>(graph.agents()), 0);
  for (const Edge& e : graph.edges()) {
    adj[static_cast<std::size_t>(e.u)] |= bit(e.v);
    adj[static_cast<std::size_t>(e.v)] |= bit(e.u);
  }
  return adj;
}

// Components of the subgraph induced by `alive` (every mask here fits in 64 bits: the callers
// bound n).
int induced_components(const std::vector<Mask>& adj, Mask alive) {
  int count = 0;
  while (alive != 0) {
    Mask reached = alive & (~alive + 1);
    Mask frontier = reached;
    while (frontier != 0) {
      Mask next = 0;
      for_each_bit(frontier, [&](int v) { next |= adj[static_cast<std::size_t>(v)]; });
      frontier = next & alive & ~reached;
      reached |= frontier;
    }
    alive &= ~reached;
    ++count;
  }
  return count;
}

}  // namespace

int edge_connectivity(const Graph& graph) {
  const int n = graph.agents();
  if (n <= 1 || !graph.connected(graph.all_edges())) return 0;
  // Every minimum cut separates agent 0 from some other agent.
  int best = std::numeric_limits<int>::max();
  for (int t = 1; t < n; ++t) {
    FlowNetwork net(n);
    for (const Edge& e : graph.edges()) {
      net.add_arc(e.u, e.v, 1);
      net.add_arc(e.v, e.u, 1);
    }
    best = std::min(best, net.max_flow(0, t, best));
  }
  return best;
}

int node_connectivity(const Graph& graph) {
  const int n = graph.agents();
  if (n <= 1 || !graph.connected(graph.all_edges())) return 0;
  std::vector<std::vector<bool>> adjacent(static_cast<std::size_t>(n),
                                          std::vector<bool>(static_cast<std::size_t>(n), false));
  for (const Edge& e : graph.edges()) {
    adjacent[static_cast<std::size_t>(e.u)][static_cast<std::size_t>(e.v)] = true;
    adjacent[static_cast<std::size_t>(e.v)][static_cast<std::size_t>(e.u)] = true;
  }
  // Menger: the fewest nodes separating s from t (not adjacent) is the most internally disjoint
  // s-t paths, a max flow once every node v is split into v_in = 2v -> v_out = 2v + 1 of capacity
  // 1. Only a complete graph has no such pair, and nothing disconnects it. Sources past the best
  // cut found are not needed (Even, 1975): a smallest cut S leaves out one of agents 0..|S|; the
  // first it leaves out, s, is separated by S from some t > s, so the pair (s, t) finds |S|. That
  // takes (kappa + 1) n flows instead of n^2 / 2 (at 1,000 agents, seconds instead of minutes).
  int best = n - 1;
  for (int s = 0; s < n && s <= best; ++s)
    for (int t = s + 1; t < n; ++t) {
      if (adjacent[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)]) continue;
      FlowNetwork net(2 * n);
      for (int v = 0; v < n; ++v) net.add_arc(2 * v, 2 * v + 1, 1);
      for (const Edge& e : graph.edges()) {
        net.add_arc(2 * e.u + 1, 2 * e.v, 1);
        net.add_arc(2 * e.v + 1, 2 * e.u, 1);
      }
      best = std::min(best, net.max_flow(2 * s + 1, 2 * t, best));
    }
  return best;
}

namespace {

constexpr std::uint8_t kNoPartition =
    std::numeric_limits<std::uint8_t>::max();  // n <= 16: m <= 120 < 255

// Per vertex subset s: the edges with both ends in s, and whether s induces a connected graph.
struct SubsetTables {
  std::vector<std::uint8_t> inside;
  std::vector<bool> connected;
};

SubsetTables subset_tables(const std::vector<Mask>& adj, std::size_t subsets) {
  SubsetTables t{std::vector<std::uint8_t>(subsets, 0), std::vector<bool>(subsets, false)};
  for (std::size_t s = 1; s < subsets; ++s) {
    const auto low = static_cast<int>(std::countr_zero(s));
    const Mask rest = static_cast<Mask>(s) & ~bit(low);
    t.inside[s] = static_cast<std::uint8_t>(t.inside[rest] +
                                            popcount(adj[static_cast<std::size_t>(low)] & rest));
    t.connected[s] = induced_components(adj, static_cast<Mask>(s)) == 1;
  }
  return t;
}

// best[s * (n + 1) + p]: the fewest edges between parts over partitions of s into p connected
// parts (kNoPartition where there is none). The first part always holds the lowest agent of s, so
// each partition is met once.
std::vector<std::uint8_t> partition_cuts(const SubsetTables& t, int n, std::size_t subsets) {
  const auto width = static_cast<std::size_t>(n + 1);
  std::vector<std::uint8_t> best(subsets * width, kNoPartition);
  for (std::size_t s = 1; s < subsets; ++s) {
    const Mask set = static_cast<Mask>(s);
    const Mask low = set & (~set + 1);
    const Mask rest = set & ~low;
    std::uint8_t* row = &best[s * width];
    for (Mask sub = rest;; sub = (sub - 1) & rest) {
      const Mask first = sub | low;
      if (t.connected[first]) {
        const Mask others = set & ~first;
        if (others == 0) {
          row[1] = 0;
        } else {
          const std::uint8_t* sub_row = &best[others * width];
          const auto between =
              static_cast<std::uint8_t>(t.inside[s] - t.inside[first] - t.inside[others]);
          const int most = popcount(others);
          for (int p = 1; p <= most; ++p) {
            if (sub_row[p] == kNoPartition) continue;
            const auto c = static_cast<std::uint8_t>(sub_row[p] + between);
            if (c < row[p + 1]) row[p + 1] = c;
          }
        }
      }
      if (sub == 0) break;
    }
  }
  return best;
}

}  // namespace

std::optional<std::vector<int>> edge_theta(const Graph& graph, int max_agents) {
  const int n = graph.agents();
  const int m = graph.edge_count();
  if (n > std::min(max_agents, kMaxThetaAgents)) return std::nullopt;
  const std::size_t subsets = std::size_t{1} << n;

  // The components left by removing E' partition V, and removing exactly the edges between the
  // parts leaves at least as many; so Theta_i is the most parts of a partition with at most i
  // edges between parts. Parts may be taken connected: splitting a disconnected part adds parts
  // at no cost, and merging two adjacent connected parts undoes one part at no extra cost. This
  // is the pruning: only connected first parts are enumerated.
  const std::vector<std::uint8_t> best =
      partition_cuts(subset_tables(adjacency(graph), subsets), n, subsets);
  const std::uint8_t* full = &best[(subsets - 1) * static_cast<std::size_t>(n + 1)];
  std::vector<int> theta(static_cast<std::size_t>(m), 0);
  for (int i = 1; i <= m; ++i) {
    int parts = 0;
    for (int p = n; p >= 1; --p)
      if (full[p] != kNoPartition && full[p] <= i) {
        parts = p;
        break;
      }
    theta[static_cast<std::size_t>(i - 1)] = parts;
  }
  return theta;
}

std::optional<std::vector<int>> node_theta(const Graph& graph, int max_agents) {
  const int n = graph.agents();
  if (n > std::min(max_agents, kMaxThetaNodesAgents)) return std::nullopt;
  const std::vector<Mask> adj = adjacency(graph);
  const Mask all = low_bits(n);
  std::vector<int> theta(static_cast<std::size_t>(n), 0);
  for (Mask deleted = 1; deleted <= all; ++deleted) {
    const auto i = static_cast<std::size_t>(popcount(deleted) - 1);
    theta[i] = std::max(theta[i], induced_components(adj, all & ~deleted));
  }
  return theta;
}

}  // namespace jamsim
