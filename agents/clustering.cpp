#include "agents/clustering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace jamsim {

std::vector<std::vector<int>> union_clusters(const Graph& graph,
                                             const std::vector<EdgeSet>& active_sets) {
  EdgeSet all(graph.edge_count());
  for (const EdgeSet& m : active_sets) all |= m;
  return graph.components(all);
}

std::vector<std::vector<int>> state_groups(const State& x, double tol) {
  const auto n = static_cast<int>(x.rows());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
    return i;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((x.row(i) - x.row(j)).norm() <= tol) {
        const int a = find(i);
        const int b = find(j);
        parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
  std::vector<std::vector<int>> groups;
  std::vector<int> slot(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    const int root = find(i);
    if (slot[static_cast<std::size_t>(root)] < 0) {
      slot[static_cast<std::size_t>(root)] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])].push_back(i);
  }
  return groups;
}

double default_cluster_tolerance(const State& x0) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < x0.rows(); ++i)
    for (Eigen::Index j = i + 1; j < x0.rows(); ++j)
      largest = std::max(largest, (x0.row(i) - x0.row(j)).norm());
  return 1e-6 * (1.0 + largest);
}

}  // namespace jamsim
