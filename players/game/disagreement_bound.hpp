// How large z can become in later stages, for a planner that bounds a subtree before searching it
// (docs/performance.md, item 11). Exactly, z never grows when every weight is positive and every
// agent's weights sum below 1: X[t+1] = W X[t] with W symmetric, stochastic and of eigenvalues in
// (-1, 1], and r(X) = sqrt(z(X)) is a seminorm that W does not increase (W commutes with
// centring). Computed in doubles it can grow by rounding, and this bound allows for that.
#pragma once

#include <algorithm>
#include <cmath>

namespace jamsim {

// An upper bound on the computed z of every state reached from a state of computed disagreement
// `z` within `stages` updates (consensus_step's and disagreement's own operations), where `m`
// bounds |x| over that state, the graph has `agents` agents in `dims` columns, and no agent has
// more than `most_degree` edges. Each update moves each coordinate by at most 5 deg u M from the
// exact W X, with M = 2 m bounding every |x| to come (states stay in the hull of the first), so r
// grows by at most 2 n sqrt(d) of that a stage; a computed z is within (N + 3) u of the exact one
// for N pairs times columns. Infinite when m or z is not finite.
inline double disagreement_ceiling(double z, double m, int agents, int dims, int most_degree,
                                   long long stages) {
  if (!std::isfinite(z) || !std::isfinite(m)) return INFINITY;
  constexpr double u = 0x1p-53;
  const double n = agents;
  const double d = dims;
  const double pairs = n * (n - 1.0) / 2.0 * d;
  const double step_error = 16.0 * (most_degree + 1.0) * u * (2.0 * m);
  const double growth = 2.0 * n * std::sqrt(d) * step_error;
  const double eta = 2.0 * (pairs + 3.0) * u;
  const double r = std::sqrt(std::max(z, 0.0) * (1.0 + eta)) + static_cast<double>(stages) * growth;
  return r * r * (1.0 + eta) * (1.0 + 1e-12);
}

}  // namespace jamsim
