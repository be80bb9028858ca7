#include "agents/generate/network_weights.hpp"

#include <algorithm>

namespace jamsim {

std::vector<int> degrees(int n, const std::vector<Edge>& edges) {
  std::vector<int> d(static_cast<std::size_t>(n), 0);
  for (const Edge& e : edges) {
    ++d[static_cast<std::size_t>(e.u)];
    ++d[static_cast<std::size_t>(e.v)];
  }
  return d;
}

std::vector<double> metropolis_weights(int n, const std::vector<Edge>& edges) {
  const std::vector<int> d = degrees(n, edges);
  std::vector<double> w;
  w.reserve(edges.size());
  for (const Edge& e : edges)
    w.push_back(
        1.0 / (1.0 + std::max(d[static_cast<std::size_t>(e.u)], d[static_cast<std::size_t>(e.v)])));
  return w;
}

std::vector<double> max_degree_weights(int n, const std::vector<Edge>& edges) {
  const std::vector<int> d = degrees(n, edges);
  const int top = d.empty() ? 0 : *std::max_element(d.begin(), d.end());
  return std::vector<double>(edges.size(), 1.0 / (1.0 + top));
}

}  // namespace jamsim
