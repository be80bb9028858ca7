// The link model answers one question: is edge e up, given its jamming level and whether its
// transmitter is boosted? The simulation's link layer and the planner both ask it, so what a
// player plans and what the swarm experiences can never disagree (MODEL.md section 2).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/edge_set.hpp"

namespace jamsim {

enum class JamLevel : unsigned char { none = 0, normal = 1, strong = 2 };

const char* to_string(JamLevel level);

// Parameters of the SINR model: edge e is up iff
//   gain_e * P_tx / (noise + gain_jam_e * J_level) >= threshold,
// with P_tx = boost_power when boosted, else tx_power; J_none = 0.
struct SinrParams {
  double noise = 1.0;
  double tx_power = 1.0;
  double boost_power = 2.0;
  double jam_normal = 1.0;
  double jam_strong = 4.0;
  double threshold = 1.0;
  std::vector<double> gains;      // per edge, empty = all 1
  std::vector<double> jam_gains;  // per edge, empty = all 1
};

class LinkModel {
 public:
  // Which model, by the name scenarios, traces and the protocol use. binary and sinr are built
  // in; a model added elsewhere (app/scenario/link_models.hpp) names itself. The name is not
  // copied: it must outlive every model of that kind (a literal, or a registry's entry).
  class Kind {
   public:
    constexpr explicit Kind(const char* name) : name_(name) {}
    static const Kind binary;
    static const Kind sinr;
    friend const char* to_string(Kind kind) { return kind.name_; }
    friend bool operator==(Kind a, Kind b) { return std::string_view(a.name_) == b.name_; }

   private:
    const char* name_;
  };
  // Whether edge e is up at a jamming level, boosted or not: what a model added elsewhere gives.
  using UpRule = std::function<bool(int edge, JamLevel level, bool boosted)>;

  // The paper's model: up iff not jammed, or normally jammed and boosted.
  static LinkModel binary(int edges);
  // Throws std::invalid_argument when the parameters are not positive and finite.
  static LinkModel sinr(const SinrParams& params, int edges);
  // Any other model, tabulated once from its rule; its powers are the binary model's nominal
  // units.
  static LinkModel tabulated(Kind kind, int edges, const UpRule& up);

  Kind kind() const { return kind_; }
  int edges() const { return edges_; }
  bool is_up(int edge, JamLevel level, bool boosted) const;
  // Down at this level without a boost, up with one: what a recovery can fix.
  bool recoverable(int edge, JamLevel level) const {
    return !is_up(edge, level, false) && is_up(edge, level, true);
  }

  // Set forms of the same question, for the link layer and the checks: `normal` and `strong` are
  // disjoint; every other edge is unjammed.
  EdgeSet active(const EdgeSet& normal, const EdgeSet& strong, const EdgeSet& boosted) const;
  EdgeSet recoverable_edges(const EdgeSet& normal, const EdgeSet& strong) const;
  // Edges that are down with no jamming and no boost: a valid scenario has none.
  EdgeSet down_when_quiet() const;

  // Mask forms, for the exact planner's hot loop (precondition: at most 64 edges).
  Mask active(Mask normal, Mask strong, Mask boosted) const {
    const Mask none = ~(normal | strong);
    auto level_up = [&](int level, Mask members) {
      return members & ((boosted & up_[static_cast<std::size_t>(level)][1]) |
                        (~boosted & up_[static_cast<std::size_t>(level)][0]));
    };
    return (level_up(0, none) | level_up(1, normal) | level_up(2, strong)) & low_bits(edges_);
  }
  Mask recoverable_mask(Mask normal, Mask strong) const {
    const Mask none = ~(normal | strong) & low_bits(edges_);
    return (none & recoverable_[0]) | (normal & recoverable_[1]) | (strong & recoverable_[2]);
  }

  // Signal-to-interference-plus-noise ratio of the SINR model (infinite noise-free links are
  // impossible: noise > 0 is required). For the binary model this is not defined and returns 0.
  double sinr_of(int edge, JamLevel level, bool boosted) const;
  double jam_power(JamLevel level) const;
  double tx_power(bool boosted) const;

  // One line per jamming level saying whether it takes links down and whether a boost restores
  // them, e.g. "normal: 3/3 edges down; a boost restores 3/3".
  std::vector<std::string> describe() const;
  const SinrParams& sinr_params() const { return params_; }

 private:
  // How is_up and the powers are computed: the paper's rule, the SINR formula, or the tables.
  enum class Physics : unsigned char { nominal, sinr, table };

  LinkModel(Kind kind, Physics physics, int edges, SinrParams params);
  void tabulate(const UpRule& up);

  Kind kind_;
  Physics physics_ = Physics::nominal;
  int edges_ = 0;
  SinrParams params_;
  JamLevel level_of(const EdgeSet& normal, const EdgeSet& strong, int edge) const {
    return strong.test(edge) ? JamLevel::strong
                             : (normal.test(edge) ? JamLevel::normal : JamLevel::none);
  }

  // up_[level][boosted]: the edges that are up at that level and boost (the first 64: the Mask
  // forms' tables); table_[e] bit 2 * level + boosted: the whole table, for is_up.
  std::array<std::array<Mask, 2>, 3> up_{};
  std::vector<std::uint8_t> table_;
  std::array<Mask, 3> recoverable_{};
};

}  // namespace jamsim
