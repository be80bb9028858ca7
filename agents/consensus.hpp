// The consensus dynamics of MODEL.md section 1: X[k+1] = (I - L_a(E_k)) X[k], and the
// disagreement z_k = sum_{i<j} ||x_i[k+1] - x_j[k+1]||^2 measured on the updated state.
#pragma once

#include <Eigen/Core>

#include "agents/graph.hpp"

namespace jamsim {

// Row i is agent i's state; d columns (d = 1 in the paper).
using State = Eigen::MatrixXd;

// Writes X[k+1] into `next` (resized as needed). Only `current` is read, so every edge sees the
// states of step k, as the synchronous update requires.
void consensus_step(const Graph& graph, const EdgeSet& active, const State& current, State& next);
// The exact planner's form (at most 64 edges).
void consensus_step(const Graph& graph, Mask active, const State& current, State& next);

// sum over i<j of the squared Euclidean distance between rows i and j.
double disagreement(const State& x);

}  // namespace jamsim
