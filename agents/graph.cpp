#include "agents/graph.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>

namespace jamsim {

Graph::Graph(int agents, std::vector<Edge> edges, std::vector<double> weights)
    : n_(agents), edges_(std::move(edges)), weights_(std::move(weights)) {
  if (n_ < 1) throw std::invalid_argument("a graph needs at least one agent");
  if (weights_.size() != edges_.size())
    throw std::invalid_argument("one weight per edge is required");
  incident_.assign(static_cast<std::size_t>(n_), EdgeSet(edge_count()));
  incident_mask_.assign(static_cast<std::size_t>(n_), 0);
  std::set<std::pair<int, int>> seen;
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const Edge& ed = edges_[e];
    if (ed.u < 0 || ed.u >= n_ || ed.v < 0 || ed.v >= n_)
      throw std::invalid_argument("edge " + std::to_string(e) + " names an agent out of range");
    if (ed.u == ed.v) throw std::invalid_argument("edge " + std::to_string(e) + " is a self-loop");
    const auto key = std::minmax(ed.u, ed.v);
    if (!seen.insert(key).second)
      throw std::invalid_argument("edge " + std::to_string(e) + " duplicates an earlier edge");
    if (!(weights_[e] > 0.0))
      throw std::invalid_argument("edge " + std::to_string(e) + " has a non-positive weight");
    incident_[static_cast<std::size_t>(ed.u)].set(static_cast<int>(e));
    incident_[static_cast<std::size_t>(ed.v)].set(static_cast<int>(e));
    if (e < static_cast<std::size_t>(kMaxMaskBits)) {
      incident_mask_[static_cast<std::size_t>(ed.u)] |= bit(static_cast<int>(e));
      incident_mask_[static_cast<std::size_t>(ed.v)] |= bit(static_cast<int>(e));
    }
  }
}

std::vector<int> Graph::component_labels(const EdgeSet& active) const {
  return labels([&](auto&& f) { active.for_each(f); });
}

std::vector<int> Graph::component_labels(Mask active) const {
  return labels([&](auto&& f) {
    for_each_bit(active, f);
    for (int e = mask_width(); e < edge_count(); ++e) f(e);
  });
}

template <class EachEdge>
std::vector<int> Graph::labels(EachEdge&& each_edge) const {
  // Union-find with the smaller root kept, so every label is its component's smallest agent.
  std::vector<int> parent(static_cast<std::size_t>(n_));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  each_edge([&](int e) {
    const int a = find(edges_[static_cast<std::size_t>(e)].u);
    const int b = find(edges_[static_cast<std::size_t>(e)].v);
    if (a < b) parent[static_cast<std::size_t>(b)] = a;
    if (b < a) parent[static_cast<std::size_t>(a)] = b;
  });
  std::vector<int> label(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) label[static_cast<std::size_t>(i)] = find(i);
  return label;
}

std::vector<std::vector<int>> Graph::components_of(const std::vector<int>& label) const {
  std::vector<std::vector<int>> out;
  std::vector<int> slot(static_cast<std::size_t>(n_), -1);
  for (int i = 0; i < n_; ++i) {
    const int root = label[static_cast<std::size_t>(i)];
    if (slot[static_cast<std::size_t>(root)] < 0) {
      slot[static_cast<std::size_t>(root)] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<std::size_t>(slot[static_cast<std::size_t>(root)])].push_back(i);
  }
  return out;
}

int Graph::count_of(const std::vector<int>& label) const {
  int count = 0;
  for (int i = 0; i < n_; ++i) count += label[static_cast<std::size_t>(i)] == i ? 1 : 0;
  return count;
}

double Graph::group_index_of(const std::vector<int>& label) const {
  std::vector<long long> size(static_cast<std::size_t>(n_), 0);
  for (int i = 0; i < n_; ++i) ++size[static_cast<std::size_t>(label[static_cast<std::size_t>(i)])];
  long long sum = 0;
  for (const long long s : size) sum += s * s;
  return static_cast<double>(sum - static_cast<long long>(n_) * n_);
}

int max_degree(int agents, const std::vector<Edge>& edges) {
  std::vector<int> degree(static_cast<std::size_t>(std::max(agents, 0)), 0);
  for (const Edge& e : edges) {
    ++degree[static_cast<std::size_t>(e.u)];
    ++degree[static_cast<std::size_t>(e.v)];
  }
  return degree.empty() ? 0 : *std::max_element(degree.begin(), degree.end());
}

std::vector<double> Graph::weight_sums() const {
  std::vector<double> sums(static_cast<std::size_t>(n_), 0.0);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    sums[static_cast<std::size_t>(edges_[e].u)] += weights_[e];
    sums[static_cast<std::size_t>(edges_[e].v)] += weights_[e];
  }
  return sums;
}

}  // namespace jamsim
