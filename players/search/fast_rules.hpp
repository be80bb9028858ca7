// The game's rules in the flat form the planner's hot loop wants: the same moves, stages and
// payoffs as JamGame (players/game/jam_game.hpp), computed in the same order of operations so
// that every value is the same double (tests/players/search/test_fast_rules.cpp checks it bit
// for bit). JamGame stays the specification; these are its fast forms.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "players/game/disagreement_bound.hpp"
#include "players/game/jam_game.hpp"
#include "players/search/move_tables.hpp"

namespace jamsim::search {

// A defender reply and its number of edges, which the tie rules ask for in every pass.
struct Reply {
  Mask mask;
  int count;
};

// Bits set in each byte value.
inline constexpr std::array<std::uint8_t, 256> kSmallCounts = [] {
  std::array<std::uint8_t, 256> c{};
  for (std::size_t i = 1; i < c.size(); ++i) c[i] = static_cast<std::uint8_t>(c[i / 2] + (i & 1));
  return c;
}();

// The rules of one decision in the flat form the hot loop wants, gathered once per plan().
struct Tables {
  Tables(const JamGame& g, const MoveTable& moves, Eigen::Index dims)
      : game(g),
        spec(g.spec()),
        d(dims),
        edges(spec.graph.edges()),
        weight(spec.graph.weights()),
        links(moves.links),
        by_cost(moves.by_cost) {
    n = spec.graph.agents();
    held_from = static_cast<std::size_t>(spec.graph.mask_width());
    state_size = static_cast<std::size_t>(n) * static_cast<std::size_t>(d);
    // c only enters the payoff through b c; with b = 0 (and a not -0.0) it cannot change a bit.
    needs_group_index = spec.b != 0.0 || std::signbit(spec.a);
    prune = spec.a >= 0.0 && spec.b >= 0.0 && std::isfinite(spec.a) && std::isfinite(spec.b);
    zero_at_consensus = prune && !needs_group_index;
    // X[t+1] = W X[t] with W symmetric, stochastic and of eigenvalues in (-1, 1] when every
    // weight is positive and every agent's sum is below 1 (the scenario loader's rule).
    z_never_grows = prune && n > 0;
    for (const double w : weight) z_never_grows = z_never_grows && w > 0.0 && std::isfinite(w);
    for (const double sum : spec.graph.weight_sums()) z_never_grows = z_never_grows && sum < 1.0;
    most_degree = max_degree(n, edges);
  }
  const JamGame& game;
  const GameSpec& spec;
  Eigen::Index d;
  int n = 0;
  std::size_t held_from = 0;       // edges from here on are up at every stage (a local view)
  std::size_t state_size = 0;      // n d doubles, column by column
  const std::vector<Edge>& edges;  // the graph's own: copies cost three mallocs a plan
  const std::vector<double>& weight;
  const std::vector<MoveLinks>& links;        // per move of game.all_attacker_moves()
  const std::vector<std::uint32_t>& by_cost;  // move indices, dearest first, larger masks first
  bool needs_group_index = true;
  bool prune = true;  // values are never negative, so the margins above hold
  // With b = 0 and a finite a >= 0, a state whose agents agree exactly is worth exactly +0: every
  // update keeps it (x_i + a_e (x_j - x_i) = x_i), so every later z is 0 and every payoff a 0.
  bool zero_at_consensus = false;
  // z never grows from one stage to the next (docs/performance.md, item 11), so a child's w has
  // a ceiling before any search: see Search::ceiling().
  bool z_never_grows = false;
  int most_degree = 0;

  // The attacks affordable at stage t after `spent`: by_cost is dearest first, so they are the
  // suffix of it that starts here.
  std::vector<std::uint32_t>::const_iterator first_affordable(double spent, Step t) const {
    const EnergyParams& e = spec.player(Role::attacker).energy;
    const std::vector<AttackerMove>& all = game.all_attacker_moves();
    return std::partition_point(by_cost.begin(), by_cost.end(), [&](std::uint32_t i) {
      return !e.affordable(spent, t, all[i].cost);
    });
  }
};

// JamGame's fits(budget, cost_recover), the most edges an affordable reply may recover, clamped
// to 0 .. 64 (no reply holds more): computed as a double first, so that no budget overflows it.
inline int reply_edges_that_fit(double budget, double cost_recover) {
  const double limit =
      budget + kEnergyTolerance < 0.0 ? -1.0 : (budget + kEnergyTolerance) / cost_recover;
  return limit < 1.0 ? 0 : limit >= 64.0 ? 64 : static_cast<int>(limit);
}

// The submasks of m with at most `left` edges, each with `high` added, in descending order, as
// visit(r, count) while it returns true; false once it has returned false. Those with m's top
// edge come first (they are all larger), so each call visits at least one: 2 calls a visit.
template <class Visit>
bool visit_small_submasks(Mask m, int left, Mask high, int count, Visit& visit) {
  if (m == 0 || left == 0) return visit(high, count);
  const Mask top = bit(63 - std::countl_zero(m));
  if (!visit_small_submasks(m & ~top, left - 1, high | top, count + 1, visit)) return false;
  return visit_small_submasks(m & ~top, left, high, count, visit);
}

// The defender's free moves, exactly as JamGame::defender_moves lists them but largest mask
// first: the subsets of `down` it can afford; the empty move when it can afford nothing. Each is
// passed to visit(r, count) until visit returns false. Every submask of `down` is walked only in
// the general case: a defender that can afford one recovery against a jam of k edges would
// otherwise walk 2^k submasks to keep k + 1 of them.
template <class Visit>
void for_each_reply_down(const MoveLinks& links, int fit, Visit&& visit) {
  if (fit == 0) {  // nothing affordable, or nothing but the empty move
    visit(Mask{0}, 0);
    return;
  }
  const Mask down = links.down;
  if (fit == 1) {
    for (Mask m = down; m != 0;) {
      const Mask top = bit(63 - std::countl_zero(m));
      if (!visit(top, 1)) return;
      m &= ~top;
    }
    visit(Mask{0}, 0);
    return;
  }
  // Many edges down and few affordable (a node attack on a hub): walking every submask would take
  // 2^down steps for far fewer replies, so only those with at most `fit` edges are built.
  if (links.down_count > 16 && fit < links.down_count) {
    (void)visit_small_submasks(down, fit, 0, 0, visit);
    return;
  }
  // Submasks descending. The i-th in ascending order has as many bits as i: below 2^8 submasks a
  // table counts them, where the target's popcount is a dozen instructions (agents/mask.hpp).
  const bool small = links.down_count <= 8;
  std::size_t i = small ? (std::size_t{1} << links.down_count) - 1 : 0;
  for (Mask r = down;; r = (r - 1) & down, --i) {
    const int k = small ? kSmallCounts[i] : popcount(r);
    if (k <= fit && !visit(r, k)) return;
    if (r == 0) return;
  }
}

// The first reply for_each_reply_down() visits: the largest, `down`'s `fit` highest edges.
inline Mask largest_reply(const MoveLinks& links, int fit) {
  Mask r = links.down;
  for (int k = links.down_count; k > fit; --k) r &= r - 1;  // drop the lowest edge
  return r;
}

// Every agent's state equal, column by column, and finite (inf - inf would make z a NaN).
inline bool at_consensus(const double* x, int n, Eigen::Index d) {
  const auto rows = static_cast<std::size_t>(n);
  for (Eigen::Index col = 0; col < d; ++col) {
    const double* xc = x + static_cast<std::size_t>(col) * rows;
    if (!std::isfinite(xc[0])) return false;
    for (std::size_t i = 1; i < rows; ++i)
      if (xc[i] != xc[0]) return false;
  }
  return true;
}

// One edge's update of one column: nc += a_e (x_v - x_u) at u, its negative at v.
inline void update_edge(const Tables& rules, std::size_t e, const double* xc, double* nc) {
  const auto u = static_cast<std::size_t>(rules.edges[e].u);
  const auto v = static_cast<std::size_t>(rules.edges[e].v);
  const double a = rules.weight[e];
  const double diff = xc[v] - xc[u];
  nc[u] += a * diff;
  nc[v] -= a * diff;
}

// The edges a local view holds up (players/search/local_game.hpp), one column: apart from the
// masked edges' loop, which a graph of at most 64 edges runs alone.
[[gnu::noinline]] inline void apply_held_edges(const Tables& rules, const double* xc, double* nc) {
  for (std::size_t e = rules.held_from; e < rules.edges.size(); ++e) update_edge(rules, e, xc, nc);
}

struct StagePayoff {
  double payoff;
  double z;
};

// X[t+1] = (I - L_a(E_t)) X[t], z and the stage payoff, in consensus_step's and disagreement's
// own order of operations, so that every value is the same double the rules compute. c comes
// from group_index(active), asked only when the payoff depends on it.
template <class GroupIndex>
StagePayoff stage_payoff(const Tables& rules, const double* x, Mask active, double* next,
                         GroupIndex&& group_index) {
  const int n = rules.n;
  const auto rows = static_cast<std::size_t>(n);
  std::memcpy(next, x, sizeof(double) * rules.state_size);
  for (Eigen::Index col = 0; col < rules.d; ++col) {
    const double* xc = x + static_cast<std::size_t>(col) * rows;
    double* nc = next + static_cast<std::size_t>(col) * rows;
    for_each_bit(active, [&](int e) { update_edge(rules, static_cast<std::size_t>(e), xc, nc); });
    // A local view's held edges, after the masked ones as consensus_step's Mask form has them.
    if (rules.held_from < rules.edges.size()) [[unlikely]]
      apply_held_edges(rules, xc, nc);
  }
  const double z = disagreement(next, rows, rules.d);  // out of line: the sum stays in a register
  const double cg = rules.needs_group_index ? group_index(active) : 0.0;
  return {rules.spec.attacker_payoff(z, cg), z};
}

}  // namespace jamsim::search
