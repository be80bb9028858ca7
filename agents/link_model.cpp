#include "agents/link_model.hpp"

#include <cmath>
#include <stdexcept>

namespace jamsim {

const char* to_string(JamLevel level) {
  switch (level) {
    case JamLevel::none:
      return "none";
    case JamLevel::normal:
      return "normal";
    case JamLevel::strong:
      return "strong";
  }
  return "?";
}

const LinkModel::Kind LinkModel::Kind::binary{"binary"};
const LinkModel::Kind LinkModel::Kind::sinr{"sinr"};

LinkModel::LinkModel(Kind kind, Physics physics, int edges, SinrParams params)
    : kind_(kind), physics_(physics), edges_(edges), params_(std::move(params)) {
  if (physics_ != Physics::table)
    tabulate([this](int e, JamLevel level, bool boosted) { return is_up(e, level, boosted); });
}

LinkModel LinkModel::binary(int edges) {
  return LinkModel(Kind::binary, Physics::nominal, edges, SinrParams{});
}

LinkModel LinkModel::tabulated(Kind kind, int edges, const UpRule& up) {
  LinkModel model(kind, Physics::table, edges, SinrParams{});
  model.tabulate(up);
  return model;
}

LinkModel LinkModel::sinr(const SinrParams& params, int edges) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(params.noise) || !positive(params.tx_power) || !positive(params.boost_power) ||
      !positive(params.threshold) || !std::isfinite(params.jam_normal) ||
      !std::isfinite(params.jam_strong) || params.jam_normal < 0.0 || params.jam_strong < 0.0)
    throw std::invalid_argument(
        "SINR parameters must be finite, powers non-negative, noise and threshold positive");
  for (const auto* list : {&params.gains, &params.jam_gains}) {
    if (!list->empty() && list->size() != static_cast<std::size_t>(edges))
      throw std::invalid_argument("per-edge gains need one value per edge");
    for (double g : *list)
      if (!positive(g)) throw std::invalid_argument("gains must be positive and finite");
  }
  return LinkModel(Kind::sinr, Physics::sinr, edges, params);
}

double LinkModel::jam_power(JamLevel level) const {
  if (physics_ != Physics::sinr) return static_cast<double>(level);  // nominal units: 0, 1, 2
  switch (level) {
    case JamLevel::none:
      return 0.0;
    case JamLevel::normal:
      return params_.jam_normal;
    case JamLevel::strong:
      return params_.jam_strong;
  }
  return 0.0;
}

double LinkModel::tx_power(bool boosted) const {
  if (physics_ != Physics::sinr) return boosted ? 2.0 : 1.0;  // nominal units
  return boosted ? params_.boost_power : params_.tx_power;
}

double LinkModel::sinr_of(int edge, JamLevel level, bool boosted) const {
  if (physics_ != Physics::sinr) return 0.0;
  const auto e = static_cast<std::size_t>(edge);
  const double g = params_.gains.empty() ? 1.0 : params_.gains[e];
  const double gj = params_.jam_gains.empty() ? 1.0 : params_.jam_gains[e];
  return g * tx_power(boosted) / (params_.noise + gj * jam_power(level));
}

bool LinkModel::is_up(int edge, JamLevel level, bool boosted) const {
  if (physics_ == Physics::nominal) {
    return level == JamLevel::none || (level == JamLevel::normal && boosted);
  }
  if (physics_ == Physics::table)
    return ((table_[static_cast<std::size_t>(edge)] >>
             (2 * static_cast<int>(level) + (boosted ? 1 : 0))) &
            1) != 0;
  return sinr_of(edge, level, boosted) >= params_.threshold;
}

void LinkModel::tabulate(const UpRule& up_at) {
  table_.assign(static_cast<std::size_t>(edges_), 0);
  for (int level = 0; level < 3; ++level) {
    for (int b = 0; b < 2; ++b) {
      Mask up = 0;
      for (int e = 0; e < edges_; ++e)
        if (up_at(e, static_cast<JamLevel>(level), b == 1)) {
          table_[static_cast<std::size_t>(e)] |= static_cast<std::uint8_t>(1U << (2 * level + b));
          if (e < kMaxMaskBits) up |= bit(e);
        }
      up_[static_cast<std::size_t>(level)][static_cast<std::size_t>(b)] = up;
    }
    recoverable_[static_cast<std::size_t>(level)] = ~up_[static_cast<std::size_t>(level)][0] &
                                                    up_[static_cast<std::size_t>(level)][1] &
                                                    low_bits(edges_);
  }
}

EdgeSet LinkModel::active(const EdgeSet& normal, const EdgeSet& strong,
                          const EdgeSet& boosted) const {
  EdgeSet out(edges_);
  for (int e = 0; e < edges_; ++e)
    if (is_up(e, level_of(normal, strong, e), boosted.test(e))) out.set(e);
  return out;
}

EdgeSet LinkModel::recoverable_edges(const EdgeSet& normal, const EdgeSet& strong) const {
  EdgeSet out(edges_);
  for (int e = 0; e < edges_; ++e)
    if (recoverable(e, level_of(normal, strong, e))) out.set(e);
  return out;
}

EdgeSet LinkModel::down_when_quiet() const {
  EdgeSet out(edges_);
  for (int e = 0; e < edges_; ++e)
    if (!is_up(e, JamLevel::none, false)) out.set(e);
  return out;
}

std::vector<std::string> LinkModel::describe() const {
  std::vector<std::string> lines;
  for (int level = 0; level < 3; ++level) {
    int down = 0;
    int restored = 0;
    for (int e = 0; e < edges_; ++e) {
      down += is_up(e, static_cast<JamLevel>(level), false) ? 0 : 1;
      restored += recoverable(e, static_cast<JamLevel>(level)) ? 1 : 0;
    }
    std::string line = std::string(to_string(static_cast<JamLevel>(level))) + ": ";
    if (down == 0) {
      line += "no edge goes down";
    } else {
      line += std::to_string(down) + "/" + std::to_string(edges_) +
              " edges down; a boost restores " + std::to_string(restored) + "/" +
              std::to_string(down);
    }
    lines.push_back(line);
  }
  return lines;
}

}  // namespace jamsim
