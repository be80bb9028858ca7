// The radio graph: n agents, m undirected edges kept in scenario order, one weight per edge.
// Connectivity questions are asked of a subset of the edges (an EdgeSet; a Mask in the exact
// planner, whose graphs have at most 64 edges), because the active graph G^D_k = (V, E_k) changes
// every step while the vertex set does not.
#pragma once

#include <string>
#include <vector>

#include "agents/edge_set.hpp"

namespace jamsim {

struct Edge {
  int u = 0;
  int v = 0;
};

// The largest number of edges at any of `agents` agents (before a Graph exists: equal weights
// that keep every agent's sum below 1 are chosen from it).
int max_degree(int agents, const std::vector<Edge>& edges);

class Graph {
 public:
  Graph() = default;
  // Throws std::invalid_argument on a self-loop, a duplicate edge, a node out of range, a
  // non-positive weight. Connectivity is the loader's to check.
  Graph(int agents, std::vector<Edge> edges, std::vector<double> weights);

  int agents() const { return n_; }
  int edge_count() const { return static_cast<int>(edges_.size()); }
  const Edge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  const std::vector<Edge>& edges() const { return edges_; }
  double weight(int e) const { return weights_[static_cast<std::size_t>(e)]; }
  const std::vector<double>& weights() const { return weights_; }
  EdgeSet all_edges() const { return EdgeSet::all(edge_count()); }
  // The edges a Mask names: bit e is edge e below mask_width(), and every edge from mask_width()
  // on is present in each Mask form below. It is the whole graph unless narrowed: a planner's
  // local view of a larger graph (players/search/local_game.hpp) puts the edges it acts on
  // first and holds the rest up, so that its masks stay 64 bits wide.
  int mask_width() const { return mask_width_ < 0 ? edge_count() : mask_width_; }
  // Precondition: 0 <= width <= min(edge_count(), 64).
  void narrow_masks(int width) { mask_width_ = width; }
  // The agents a node mask names (node attacks: agents 0 .. node_mask_width() - 1), the whole graph
  // unless a local view narrows it to the agents it may attack.
  int node_mask_width() const { return node_mask_width_ < 0 ? n_ : node_mask_width_; }
  // Precondition: 0 <= width <= min(agents(), 64).
  void narrow_node_masks(int width) { node_mask_width_ = width; }
  // The planner's form (precondition: mask_width() at most 64).
  Mask all_edges_mask() const { return low_bits(mask_width()); }
  // Edges adjacent to a node (the set a node attack jams).
  const EdgeSet& incident(int node) const { return incident_[static_cast<std::size_t>(node)]; }
  // The planner's form (precondition: at most 64 edges).
  Mask incident_mask(int node) const { return incident_mask_[static_cast<std::size_t>(node)]; }

  // Label of each agent's component in (V, active): the smallest agent index in it. Every
  // question below has a Mask form for the exact planner's graphs (a mask_width() of at most 64;
  // the held edges past it count as active).
  std::vector<int> component_labels(const EdgeSet& active) const;
  std::vector<int> component_labels(Mask active) const;
  // Components as sorted member lists, ordered by their smallest member.
  std::vector<std::vector<int>> components(const EdgeSet& active) const {
    return components_of(component_labels(active));
  }
  std::vector<std::vector<int>> components(Mask active) const {
    return components_of(component_labels(active));
  }
  int component_count(const EdgeSet& active) const { return count_of(component_labels(active)); }
  int component_count(Mask active) const { return count_of(component_labels(active)); }
  // The agent-group index c(G') = sum_p |V_p|^2 - n^2 (MODEL.md section 1); 0 when connected.
  double group_index(const EdgeSet& active) const {
    return group_index_of(component_labels(active));
  }
  double group_index(Mask active) const { return group_index_of(component_labels(active)); }
  bool connected(const EdgeSet& active) const { return component_count(active) == 1; }
  bool connected(Mask active) const { return component_count(active) == 1; }
  // Sum of weights at each agent (must stay below 1 for the update to be a convex combination).
  std::vector<double> weight_sums() const;

 private:
  int n_ = 0;
  int mask_width_ = -1;       // the whole graph
  int node_mask_width_ = -1;  // every agent
  std::vector<Edge> edges_;
  std::vector<double> weights_;
  template <class EachEdge>
  std::vector<int> labels(EachEdge&& each_edge) const;
  std::vector<std::vector<int>> components_of(const std::vector<int>& label) const;
  int count_of(const std::vector<int>& label) const;
  double group_index_of(const std::vector<int>& label) const;

  std::vector<EdgeSet> incident_;
  std::vector<Mask> incident_mask_;  // bits past 64 dropped: the planner refuses such graphs
};

}  // namespace jamsim
