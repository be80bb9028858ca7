#include "agents/consensus.hpp"

namespace jamsim {

void consensus_step(const Graph& graph, Mask active, const State& current, State& next) {
  next = current;
  const Eigen::Index d = current.cols();
  for_each_bit(active, [&](int e) {
    const Edge& ed = graph.edge(e);
    const double a = graph.weight(e);
    for (Eigen::Index c = 0; c < d; ++c) {
      const double diff = current(ed.v, c) - current(ed.u, c);
      next(ed.u, c) += a * diff;
      next(ed.v, c) -= a * diff;
    }
  });
}

double disagreement(const State& x) {
  const Eigen::Index n = x.rows();
  const Eigen::Index d = x.cols();
  double z = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j)
      for (Eigen::Index c = 0; c < d; ++c) {
        const double diff = x(i, c) - x(j, c);
        z += diff * diff;
      }
  return z;
}

}  // namespace jamsim
