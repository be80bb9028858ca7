// End-of-run cluster measures (MODEL.md section 9): components of the union of the recent active
// graphs (the finite-time reading of "never reaching consensus"), and groups of agents whose final
// states coincide within a tolerance (single linkage).
#pragma once

#include <vector>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"

namespace jamsim {

// Components of (V, union of `active_sets`), each a sorted member list, ordered by first member.
std::vector<std::vector<int>> union_clusters(const Graph& graph,
                                             const std::vector<EdgeSet>& active_sets);

// Agents joined when their states lie within `tol` (Euclidean), transitively.
std::vector<std::vector<int>> state_groups(const State& x, double tol);

// Whether state_groups(x, tol) is exactly one group, in O(n log n) per coordinate where it can
// tell: a run asks this at every step, and state_groups costs O(n^2 d). Falls back to
// state_groups only in dimension d > 1 when no coordinate has a gap but the states' bounding box
// is wider than tol.
bool one_state_group(const State& x, double tol);

// 1e-6 * (1 + the largest pairwise distance in x): the default cluster tolerance.
double default_cluster_tolerance(const State& x0);

}  // namespace jamsim
