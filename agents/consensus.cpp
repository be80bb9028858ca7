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

// Centred on agent 0 first: agents that agree exactly then give exactly 0, as the pairs do (the
// planner's shortcut at consensus relies on it), and the shift keeps the sums small.
double centred_disagreement(const double* x, std::size_t n, Eigen::Index d) {
  double z = 0.0;
  for (Eigen::Index c = 0; c < d; ++c) {
    const double* xc = x + static_cast<std::size_t>(c) * n;
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += xc[i] - xc[0];
    const double mean = sum / static_cast<double>(n);
    double spread = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double dev = (xc[i] - xc[0]) - mean;
      spread += dev * dev;
    }
    z += static_cast<double>(n) * spread;
  }
  return z;
}

}  // namespace

void consensus_step(const Graph& graph, Mask active, const State& current, State& next) {
  step_over(
      graph,
      [&](auto&& f) {
        for_each_bit(active, f);
        for (int e = graph.mask_width(); e < graph.edge_count(); ++e) f(e);
      },
      current, next);
}

void consensus_step(const Graph& graph, const EdgeSet& active, const State& current, State& next) {
  step_over(
      graph, [&](auto&& f) { active.for_each(f); }, current, next);
}

double disagreement(const State& x) {
  return disagreement(x.data(), static_cast<std::size_t>(x.rows()), x.cols());
}

// In the order i, j > i, column, on the column-major data, the sum kept in a register (Eigen's
// accessors made every addition wait for a store). The planner's fast stage calls this same
// function, so both give the same double.
double disagreement(const double* data, std::size_t n, Eigen::Index d) {
  if (n > static_cast<std::size_t>(kPairwiseDisagreementAgents))
    return centred_disagreement(data, n, d);
  double z = 0.0;
  if (d == 1) {
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = data[i];
      for (std::size_t j = i + 1; j < n; ++j) {
        const double diff = xi - data[j];
        z += diff * diff;
      }
    }
    return z;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (Eigen::Index c = 0; c < d; ++c) {
        const std::size_t base = static_cast<std::size_t>(c) * n;
        const double diff = data[base + i] - data[base + j];
        z += diff * diff;
      }
  return z;
}

}  // namespace jamsim
