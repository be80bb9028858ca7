// The SINR model's gains from the agents' positions (network.link: {model: sinr, path_loss,
// jammer}). Edge e = (u, v) carries two directions, u -> v received at v and v -> u received at u,
// and is up iff both are. Both directions have the same distance |p_u - p_v|, so one signal gain
// g_e = |p_u - p_v|^-alpha serves both; the jammer's gain at a receiver r is |j - p_r|^-alpha.
// With the same signal and noise, the direction whose receiver hears the jammer louder is the
// weaker one, so "both directions up" is exactly "that direction up": the per-edge jam gain is
// max(|j - p_u|^-alpha, |j - p_v|^-alpha), i.e. from the receiver nearer the jammer. That maps the
// geometry onto SinrParams' per-edge gains and jam_gains with no change to the model.
#pragma once

#include <stdexcept>
#include <vector>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"

namespace jamsim {

struct GeometryGains {
  std::vector<double> gains;      // per edge: |p_u - p_v|^-alpha
  std::vector<double> jam_gains;  // per edge: min(|j - p_u|, |j - p_v|)^-alpha
};

// `positions` is n x dim, `jammer` has dim coordinates, alpha > 0 finite. Throws
// std::invalid_argument when a gain is not finite and positive (two agents, or the jammer and an
// agent, at the same place; or a distance so small or large that the power overflows).
GeometryGains geometry_gains(const State& positions, const std::vector<Edge>& edges,
                             double path_loss, const std::vector<double>& jammer);

}  // namespace jamsim
