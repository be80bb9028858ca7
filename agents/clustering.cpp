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

// Exact, not approximate, in floating point: when the states are one group, every gap between
// consecutive sorted values of a coordinate is spanned by a linked pair, whose computed distance
// is at least its computed coordinate difference (rounding is monotone, and sqrt(RN(a^2)) = |a|),
// which is at least the computed gap; so a gap above tol means several groups. In d = 1 the
// converse holds too (consecutive sorted agents are then linked). In d > 1 a bounding box whose
// diagonal is within tol (with a margin far above the norm's rounding) links every pair.
bool one_state_group(const State& x, double tol) {
  const Eigen::Index n = x.rows();
  if (n <= 1) return n == 1;
  std::vector<double> column(static_cast<std::size_t>(n));
  double diagonal_squared = 0.0;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (Eigen::Index i = 0; i < n; ++i) column[static_cast<std::size_t>(i)] = x(i, c);
    std::sort(column.begin(), column.end());
    for (std::size_t i = 1; i < column.size(); ++i)
      if (column[i] - column[i - 1] > tol) return false;
    const double span = column.back() - column.front();
    diagonal_squared += span * span;
  }
  if (x.cols() == 1) return true;
  if (std::sqrt(diagonal_squared) * (1.0 + 1e-12) <= tol) return true;
  return state_groups(x, tol).size() == 1;
}

double default_cluster_tolerance(const State& x0) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < x0.rows(); ++i)
    for (Eigen::Index j = i + 1; j < x0.rows(); ++j)
      largest = std::max(largest, (x0.row(i) - x0.row(j)).norm());
  return 1e-6 * (1.0 + largest);
}

}  // namespace jamsim
