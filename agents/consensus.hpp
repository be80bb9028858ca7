// The consensus dynamics of MODEL.md section 1: X[k+1] = (I - L_a(E_k)) X[k], and the
// disagreement z_k = sum_{i<j} ||x_i[k+1] - x_j[k+1]||^2 measured on the updated state.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "agents/graph.hpp"

namespace jamsim {

// Row i is agent i's state; d columns (d = 1 in the paper).
using State = Eigen::MatrixXd;

// Writes X[k+1] into `next` (resized as needed). Only `current` is read, so every edge sees the
// states of step k, as the synchronous update requires.
void consensus_step(const Graph& graph, const EdgeSet& active, const State& current, State& next);
// The exact planner's form: the edges of `active`, then those held past graph.mask_width().
void consensus_step(const Graph& graph, Mask active, const State& current, State& next);

// sum over i<j of the squared Euclidean distance between rows i and j. Up to
// kPairwiseDisagreementAgents agents it is summed pair by pair, in the order every result up to
// now was computed in; past them as n sum_i ||x_i - mean||^2 (the same number, two passes, O(n d)
// where the pairs are O(n^2 d): at 100 agents the pairs were three quarters of a planner's time).
double disagreement(const State& x);
inline constexpr int kPairwiseDisagreementAgents = 64;
// Both forms on column-major data (n rows, d columns): the planner's stage has no State.
double disagreement(const double* x, std::size_t n, Eigen::Index d);

}  // namespace jamsim
