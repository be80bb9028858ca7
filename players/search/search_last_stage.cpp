#include <algorithm>
#include <cstring>
#include <optional>

#include "players/search/search.hpp"

namespace jamsim::search {

// The game's last stage: every child is a leaf worth its stage payoff, a function of the active
// set alone, so the node is valued in passes over its (attack, reply) pairs, without the child
// requests of the general search, which cost most of a small tree's time here. The windows and
// margins are the general search's (Side in search.hpp): an attack is dropped once one reply
// holds it below side.running_bound(), and an exact attack at or above side.cut_at cuts the node.
Result Search::solve_last(const Node& nd, Frame& f, bool attacker_chooses, AttackIter next_attack,
                          double lo, double hi) {
  MaxSide side(lo, hi, rules_.prune);
  use_leaves_of(nd);
  double top = -kInf;
  if (!attacker_chooses) {
    const Valued a = value_last_attack(nd, f, f.attacks.front().links, side.running_bound());
    if (side.cuts(a.kind, a.value)) return MaxSide::cut(a.value);
    side.settle(f.attacks.front(), a);
    top = a.value;
  }
  if (std::optional<Result> cut = scan_last_attacks(nd, f, side, next_attack, top)) return *cut;
  // Revalued in search order among themselves, as conclude() would: the first to cut decides
  // the bound returned. Exact attacks are never revalued, so their place does not matter.
  if (!(top < side.near_end))
    for (const auto& [i, bound] : f.bounded) {
      if (side.out_of_ties(bound)) continue;
      push_attack_state(f.attacks, rules_, i);
      side.settle(f.attacks.back(), Valued{Bound::at_most, bound, 0});
    }
  return conclude(f, nd, attacker_chooses, side, top, [&](AttackState& s) -> std::optional<Result> {
    const Valued a = value_last_attack(nd, f, s.links, side.running_bound());
    if (side.cuts(a.kind, a.value)) return MaxSide::cut(a.value);
    side.settle(s, a);
    return std::nullopt;
  });
}

// A leaf of the last stage is worth its stage payoff (the value of an empty game is 0).
double Search::leaf_value(const Node& nd, Mask active) {
  return scratch_->leaves.get(active, [&](Mask a) {
    return stage_payoff(nd.x, a, scratch_->leaf_state.data()).payoff + 0.0;
  });
}

// A leaf's value is a function of the node's state and the leaf's active set alone, so the
// table stays valid while consecutive last-stage nodes have the same state: siblings that differ
// only in energy.
void Search::use_leaves_of(const Node& nd) {
  if (leaves_x_.empty() || std::memcmp(leaves_x_.data(), nd.x, sizeof(double) * state_size_) != 0) {
    scratch_->leaves.reset(rules_.spec.graph.mask_width());
    leaves_x_.assign(nd.x, nd.x + state_size_);
  }
}

// Values the attacker's moves from next_attack on, raising `top` to the largest value or bound
// among them. Most attacks end bounded, and conclude() needs them only when the node turns out
// exact and the bound is not out of ties with alpha: until then they are an index and a bound in
// f.bounded, not an AttackState. An attack bounded out of ties with alpha stays so (alpha only
// grows). Returns the cut, if an attack makes one.
std::optional<Result> Search::scan_last_attacks(const Node& nd, Frame& f, MaxSide& side,
                                                AttackIter next_attack, double& top) {
  f.bounded.clear();
  for (; next_attack != rules_.by_cost.end(); ++next_attack) {
    create(2);  // the attack and the leaf of its first reply
    const MoveLinks& links = rules_.links[*next_attack];
    const double floor = side.running_bound();
    const MinSide replies(kInf, floor, rules_.prune);
    // The reply valued first (the largest the defender can afford) settles most attacks: it is
    // tried here before the general loop, with the same bound.
    const Mask first_reply =
        nd.defender_chooses ? largest_reply(links, nd.reply_edges) : nd.known_recover;
    const double first_value = leaf_value(nd, links.active(first_reply));
    if (replies.ties_past_far_end(first_value)) {
      const double first = MinSide::cut(first_value).value;
      top = std::max(top, first);
      if (!side.out_of_ties(first)) f.bounded.emplace_back(*next_attack, first);
      continue;
    }
    const double before = side.best;
    const Valued a = value_last_attack(nd, f, links, floor);
    if (side.cuts(a.kind, a.value)) return MaxSide::cut(a.value);
    top = std::max(top, a.value);
    if (a.kind == Bound::exact) {
      push_attack_state(f.attacks, rules_, *next_attack);
      side.settle(f.attacks.back(), a);
    } else if (!(a.value < MaxSide::tie_limit(before))) {
      f.bounded.emplace_back(*next_attack, a.value);
    }
  }
  return std::nullopt;
}

// One attack of a last-stage node, valued: exact (the defender's tie rules applied), or at_most
// a bound below `floor`. Replies are generated as they are valued, largest mask first, as the
// general search tries them: the strongest recovery is the likeliest to prove an attack out.
Search::Valued Search::value_last_attack(const Node& nd, Frame& f, const MoveLinks& links,
                                         double floor) {
  f.replies.clear();
  f.reply_value.clear();
  // The attack's min node: its window's low end is `floor`, and no reply is wanted as a bound
  // from above, so its high end is open.
  const MinSide replies(kInf, floor, rules_.prune);
  Valued a{Bound::exact, 0.0, 0};
  bool out = false;
  auto value = [&](Mask r, int count) {
    create(1);
    const double w = leaf_value(nd, links.active(r));
    if (replies.ties_past_far_end(w)) {
      const Result cut = MinSide::cut(w);
      a.kind = cut.kind;
      a.value = cut.value;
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
  return a;
}

}  // namespace jamsim::search
