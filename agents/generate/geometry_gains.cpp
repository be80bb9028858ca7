// Compiled with -ffp-contract=off (agents/CMakeLists.txt), as docs/scenario.md's formula is.
#include "agents/generate/geometry_gains.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace jamsim {
namespace {

double distance(const State& positions, int i, const std::vector<double>& point) {
  double sum = 0.0;
  for (std::size_t c = 0; c < point.size(); ++c) {
    const double d = positions(i, static_cast<Eigen::Index>(c)) - point[c];
    sum += d * d;
  }
  return std::sqrt(sum);
}

double gain(double dist, double path_loss, const std::string& what) {
  const double g = std::pow(dist, -path_loss);
  if (!(g > 0) || !std::isfinite(g))
    throw std::invalid_argument(what + " at distance " + std::to_string(dist) +
                                ": the gain distance^-path_loss is not a positive finite number");
  return g;
}

}  // namespace

GeometryGains geometry_gains(const State& positions, const std::vector<Edge>& edges,
                             double path_loss, const std::vector<double>& jammer) {
  if (static_cast<Eigen::Index>(jammer.size()) != positions.cols())
    throw std::invalid_argument("the jammer has " + std::to_string(jammer.size()) +
                                " coordinates; the agents' positions have " +
                                std::to_string(positions.cols()));
  std::vector<double> to_jammer;
  for (int i = 0; i < static_cast<int>(positions.rows()); ++i)
    to_jammer.push_back(distance(positions, i, jammer));
  GeometryGains out;
  std::vector<double> at_v(jammer.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Edge& ed = edges[e];
    for (std::size_t c = 0; c < at_v.size(); ++c)
      at_v[c] = positions(ed.v, static_cast<Eigen::Index>(c));
    out.gains.push_back(gain(distance(positions, ed.u, at_v), path_loss,
                             "edge " + std::to_string(e) + ": agents " + std::to_string(ed.u) +
                                 " and " + std::to_string(ed.v) + " are"));
    const bool u_nearer =
        to_jammer[static_cast<std::size_t>(ed.u)] <= to_jammer[static_cast<std::size_t>(ed.v)];
    const int r = u_nearer ? ed.u : ed.v;
    out.jam_gains.push_back(gain(to_jammer[static_cast<std::size_t>(r)], path_loss,
                                 "the jammer and agent " + std::to_string(r) + " are"));
  }
  return out;
}

}  // namespace jamsim
