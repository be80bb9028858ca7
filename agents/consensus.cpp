#include "agents/consensus.hpp"

namespace jamsim {

namespace {

template <class EachEdge>
void step_over(const Graph& graph, EachEdge&& each_edge, const State& current, State& next) {
  next = current;
  const Eigen::Index d = current.cols();
  each_edge([&](int e) {
    const Edge& ed = graph.edge(e);
    const double a = graph.weight(e);
    for (Eigen::Index c = 0; c < d; ++c) {
      const double diff = current(ed.v, c) - current(ed.u, c);
      next(ed.u, c) += a * diff;
      next(ed.v, c) -= a * diff;
    }
  });
}

}  // namespace

void consensus_step(const Graph& graph, Mask active, const State& current, State& next) {
  step_over(
      graph, [&](auto&& f) { for_each_bit(active, f); }, current, next);
}

void consensus_step(const Graph& graph, const EdgeSet& active, const State& current, State& next) {
  step_over(
      graph, [&](auto&& f) { active.for_each(f); }, current, next);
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
