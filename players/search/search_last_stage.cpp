#include <algorithm>
#include <cstring>
#include <optional>

#include "players/search/search.hpp"

namespace jamsim::search {

// The game's last stage: every child is a leaf worth its stage payoff, a function of the active
// set alone, so the node is valued in passes over its (attack, reply) pairs, without the child
// requests of the general search, which cost most of a small tree's time here. The windows and
// margins are the general search's: an attack is dropped once one reply holds it below
// max(lo, drop_below(alpha)), and an exact attack at or above cut_above(hi) cuts the node.
Result Search::solve_last(const Node& nd, Frame& f, bool attacker_chooses,
                          std::vector<std::uint32_t>::const_iterator next_attack, double lo,
                          double hi) {
  const double hi_a = hi < kInf ? cut_above(hi) : kInf;
  double alpha = -kInf;
  // A leaf's value is a function of the node's state and the leaf's active set alone, so the
  // table stays valid while consecutive last-stage nodes have the same state: siblings that
  // differ only in energy (a quarter of the last-stage nodes of the small defender decisions).
  if (leaves_x_.empty() || std::memcmp(leaves_x_.data(), nd.x, sizeof(double) * state_size_) != 0) {
    scratch_->leaves.reset(rules_.spec.graph.edge_count());
    leaves_x_.assign(nd.x, nd.x + state_size_);
  }
  // Values one attack into a: exact (tie rules applied), or at_most a bound below `floor`.
  // Replies are valued largest mask first, as the general search tries them: the strongest
  // recovery is the likeliest to prove an attack out.
  struct Valued {
    Bound kind;
    double value;
    Mask reply;
  };
  auto evaluate = [&](const MoveLinks& links, double floor) {
    // Replies are generated as they are valued: most attacks are out after the first.
    f.replies.clear();
    f.reply_value.clear();
    Valued a{Bound::exact, 0.0, 0};
    bool out = false;
    auto value = [&](Mask r, int count) {
      create(1);
      const double w = leaf_value(nd, links.active(r));
      if (tie_ceiling(w) < floor) {
        a.kind = Bound::at_most;
        a.value = tie_ceiling(w);
        out = true;
        return false;
      }
      add_reply(f, r, count);
      f.reply_value.push_back(w);
      return true;
    };
    if (nd.defender_chooses)
      for_each_reply_down(links, nd.reply_edges, value);
    else
      value(nd.known_recover, popcount(nd.known_recover));
    if (out) return a;
    // The replies are held largest first: the j-th in ascending order is at n - 1 - j.
    const std::size_t n = f.replies.size();
    const std::size_t pick =
        n - 1 -
        (n == 1 ? 0
                : choose_reply(
                      n, nd.defender_rich, [n](std::size_t j) { return n - 1 - j; },
                      [&](std::size_t j) { return f.reply_value[n - 1 - j]; }, f.replies));
    a.value = f.reply_value[pick];
    a.reply = f.replies[pick].mask;
    alpha = std::max(alpha, a.value);
    return a;
  };
  auto floor_now = [&] {
    return rules_.prune && alpha > -kInf ? std::max(lo, drop_below(alpha)) : lo;
  };
  auto cuts = [&](const Valued& a) { return a.kind == Bound::exact && a.value >= hi_a; };
  auto cut = [&](const Valued& a) {
    Result r;
    r.kind = Bound::at_least;
    r.value = tie_floor(a.value);
    return r;
  };
  auto settle = [](AttackState& s, const Valued& a) {
    s.kind = a.kind;
    s.value = a.value;
    s.reply = a.reply;
  };
  double top = -kInf;
  if (!attacker_chooses) {
    const Valued a = evaluate(f.attacks.front().links, floor_now());
    if (cuts(a)) return cut(a);
    settle(f.attacks.front(), a);
    top = a.value;
  }
  // Most attacks end bounded, and conclude() needs them only when the node turns out exact and
  // the bound reaches drop_below(alpha): until then they are an index and a bound, not an
  // AttackState. An attack bounded below drop_below(alpha) never will (alpha only grows).
  f.bounded.clear();
  // The reply valued first (the largest the defender can afford) settles most attacks: it is
  // tried here before the general loop, with the same bound.
  auto first_reply = [&](const MoveLinks& links) {
    return nd.defender_chooses ? largest_reply(links, nd.reply_edges) : nd.known_recover;
  };
  for (; next_attack != rules_.by_cost.end(); ++next_attack) {
    create(2);  // the attack and the leaf of its first reply
    const MoveLinks& links = rules_.links[*next_attack];
    const double floor = floor_now();
    const double first = tie_ceiling(leaf_value(nd, links.active(first_reply(links))));
    if (first < floor) {
      top = std::max(top, first);
      if (!(first < drop_below(alpha))) f.bounded.emplace_back(*next_attack, first);
      continue;
    }
    const double before = alpha;
    const Valued a = evaluate(links, floor);
    if (cuts(a)) return cut(a);
    top = std::max(top, a.value);
    if (a.kind == Bound::exact) {
      push_attack_state(f.attacks, rules_, *next_attack);
      settle(f.attacks.back(), a);
    } else if (!(a.value < drop_below(before))) {
      f.bounded.emplace_back(*next_attack, a.value);
    }
  }
  // Revalued in search order among themselves, as conclude() would: the first to cut decides
  // the bound returned. Exact attacks are never revalued, so their place does not matter.
  if (!(top < lo))
    for (const auto& [i, bound] : f.bounded) {
      if (bound < drop_below(alpha)) continue;
      push_attack_state(f.attacks, rules_, i);
      settle(f.attacks.back(), {Bound::at_most, bound, 0});
    }
  return conclude(f, nd, attacker_chooses, lo, alpha, top,
                  [&](AttackState& s) -> std::optional<Result> {
                    const Valued a = evaluate(s.links, floor_now());
                    if (cuts(a)) return cut(a);
                    settle(s, a);
                    return std::nullopt;
                  });
}

}  // namespace jamsim::search
