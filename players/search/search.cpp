#include "players/search/search.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <optional>

#include "players/game/tie_break.hpp"

namespace jamsim::search {

namespace {

// Scratch kept from one plan() to the next on this thread (Scratch).
thread_local std::vector<std::unique_ptr<Scratch>> spare_scratch;

}  // namespace

Search::Search(Shared& shared, int max_depth) : shared_(shared), rules_(shared.tables) {
  if (spare_scratch.empty()) {
    scratch_ = std::make_unique<Scratch>();
  } else {
    scratch_ = std::move(spare_scratch.back());
    spare_scratch.pop_back();
  }
  state_size_ = static_cast<std::size_t>(rules_.n) * static_cast<std::size_t>(rules_.d);
  scratch_->leaf_state.resize(state_size_);
  auto& frames = scratch_->frames;
  while (frames.size() < static_cast<std::size_t>(max_depth))
    frames.push_back(std::make_unique<Frame>());
  scratch_->groups.use(rules_.game.shared_spec());
  // A created node costs at most a stage's payoff, about n^2 d / 2 operations: checks come
  // every 2^22 of them at most.
  const double work =
      static_cast<double>(rules_.n) * rules_.n * static_cast<double>(rules_.d) + 64.0;
  check_every_ = std::clamp<std::uint64_t>(static_cast<std::uint64_t>(4194304.0 / work), 1, 4096);
  workers_ =
      shared.workers != nullptr ? static_cast<std::uint64_t>(shared.workers->helpers) + 1 : 1;
  check_at_ = std::clamp<std::uint64_t>(shared.limit / workers_, 1, check_every_);
}

Search::~Search() {
  if (scratch_->bytes() <= kKeptScratchBytes) spare_scratch.push_back(std::move(scratch_));
}

// The same replies appended to f.replies in JamGame::defender_moves' ascending order.
void Search::list_replies(Frame& f, const MoveLinks& links, int fit) {
  const auto first = static_cast<std::ptrdiff_t>(f.replies.size());
  for_each_reply_down(links, fit, [&](Mask r, int count) {
    create(1);
    add_reply(f, r, count);
    return true;
  });
  std::reverse(f.replies.begin() + first, f.replies.end());
}

// Writes the child's state and payoff; returns its z.
double Search::compute_stage(const Node& nd, Child& c, double* next) {
  const StagePayoff s = stage_payoff(nd.x, c.active, next);
  c.payoff = s.payoff;
  c.seen = true;
  return s.z;
}

// An upper bound on the w = fl(payoff + V) the search would find for a child whose state is x,
// whose stage payoff and z are `payoff` and `z`, with `stages` stages below it: every later payoff
// is at most a zmax + b (n^2 - n) (c >= n - n^2), and V the sum of `stages` of them; the last
// factor covers the rounding of these sums and of this bound. NaN or infinite states give inf.
double Search::ceiling(double payoff, double z, const double* x, Step stages) const {
  double m = 0.0;
  for (std::size_t i = 0; i < state_size_; ++i) {
    if (!std::isfinite(x[i])) return kInf;
    m = std::max(m, std::abs(x[i]));
  }
  const double n = rules_.n;
  const double zmax =
      disagreement_ceiling(z, m, rules_.n, static_cast<int>(rules_.d), rules_.most_degree, stages);
  const double pmax = rules_.spec.a * zmax + rules_.spec.b * (n * n - n);
  return (payoff + static_cast<double>(stages) * pmax) * (1.0 + 1e-10);
}

// Searches a child until w < r.low or w > r.high is known, or w itself.
void Search::search_child(const Node& nd, const Request& r) {
  Child& c = r.set->children[r.child];
  double* state = r.set->state(r.child);
  const Step end = r.other ? nd.opponent_end : nd.end;
  const bool own = r.other ? false : nd.own;
  if (!c.seen) {
    const double z = compute_stage(nd, c, state);
    // The value of an empty game is 0, and so is that of a game from an exact consensus when
    // only z pays: the search would value every move of the subtree at +0 and return +0. In a
    // complete graph with weights 1/n the agents agree after one step with every edge up, and
    // such subtrees are most of the last-stage nodes of small decisions.
    if (nd.t + 1 > end || (rules_.zero_at_consensus && at_consensus(state, rules_.n, rules_.d))) {
      c.exact = true;
      c.w = c.payoff + 0.0;
      return;
    }
    if (rules_.z_never_grows) {
      c.w_min = c.payoff;  // V >= 0, and fl(p + V) >= p
      c.w_max = ceiling(c.payoff, z, state, end - nd.t);
    }
  }
  if (c.exact || c.w_max < r.low || c.w_min > r.high) return;
  Window window = child_window(c.payoff, r.low, r.high);
  for (int pass = 0; pass < 2; ++pass) {
    const Result v =
        solve(state, nd.depth + 1, c.spent_a, c.spent_d, nd.t + 1, end, own, window.lo, window.hi);
    const double w = c.payoff + v.value;
    if (v.kind == Bound::exact) {
      c.exact = true;
      c.w = w;
      return;
    }
    if (v.kind == Bound::at_most) c.w_max = std::min(c.w_max, w);
    if (v.kind == Bound::at_least) c.w_min = std::max(c.w_min, w);
    if (c.w_max < r.low || c.w_min > r.high) return;
    window = {-kInf, kInf};  // a bound that rounding made too weak: search again, exactly
  }
}

// Searches a round of child requests: on this thread, or shared with the helpers when the round
// is eligible and large enough to repay waking them (parallel_rounds.hpp says which are; the
// measurements behind the rules are in docs/performance.md, item 4).
void Search::search_batch(const Node& nd, std::vector<Request>& batch) {
  const std::size_t count = batch.size();
  if (helpers_.empty() || in_parallel_ || !round_may_share(nd.depth, nd.t, nd.end, count)) {
    search_serially(nd, batch);
    return;
  }
  RoundTimer timer(*shared_.workers, nd.end - nd.t - 1);
  if (!timer.share(count, frame(nd.depth).attacks.size(), shared_.sharing)) {
    const auto start = std::chrono::steady_clock::now();
    search_serially(nd, batch);
    timer.learn(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count(),
        count);
    return;
  }
  const std::vector<std::uint32_t>& order = claim_order(nd, batch);
  const Node node = nd;
  ++shared_.parallel_rounds;
  in_parallel_ = true;
  const RoundOutcome outcome = share_round(*shared_.workers, *this, helpers_, shared_.failed, count,
                                           [&batch, &order, node](Search& search, std::size_t i) {
                                             search.search_child(node, batch[order[i]]);
                                           });
  in_parallel_ = false;
  if (outcome.error) std::rethrow_exception(outcome.error);
  timer.learn(outcome.busy_ns, count);
}

void Search::search_serially(const Node& nd, const std::vector<Request>& batch) {
  for (const Request& r : batch) search_child(nd, r);
}

// The order a shared round's children are claimed in: the largest searches first, or the last
// one claimed (often the child where the attacker saved its energy, with the most attacks left)
// keeps one thread busy while the other waits. The order changes only which thread searches a
// child, never what a search finds.
const std::vector<std::uint32_t>& Search::claim_order(const Node& nd,
                                                      const std::vector<Request>& batch) {
  const std::size_t count = batch.size();
  std::vector<std::uint32_t>& order = frame(nd.depth).claim_order;
  order.resize(count);
  std::vector<double>& size = scratch_->claim_size;
  size.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Request& r = batch[i];
    const Child& c = r.set->children[r.child];
    const Step end = r.other ? nd.opponent_end : nd.end;
    const auto affordable = rules_.by_cost.end() - rules_.first_affordable(c.spent_a, nd.t + 1);
    size[i] = static_cast<double>(affordable) * static_cast<double>(end - nd.t);
    order[i] = static_cast<std::uint32_t>(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return size[a] > size[b]; });
  return order;
}

namespace {

// A resolved choice from the bound a cut gives.
Progress settled(const Result& cut) {
  return {true, cut.kind, cut.value, 0, {}};
}

}  // namespace

// The defender's choice among the replies [first, last) of one attack (a min node): resolved
// when its value is known to be below lo_a, at least hi_a, or exactly (tie rules applied); else
// the child search it needs next. Replies are tried largest mask first.
Progress Search::defender_choice(const Node& nd, Frame& f, ChildSet& set, const AttackerMove& mv,
                                 const MoveLinks& links, bool key_energies, std::uint32_t first,
                                 std::uint32_t last, double lo_a, double hi_a, bool other) const {
  // A reply's child is looked up only when the scan reaches it: most scans stop at the first.
  auto child_of = [&](std::uint32_t i) {
    if (f.reply_child[i] == kUnlisted) {
      const Reply r = f.replies[i];
      f.reply_child[i] =
          set.find_or_add(links.active(r.mask), nd.spent_a + mv.cost,
                          nd.spent_d + rules_.spec.cost_recover * r.count, key_energies);
    }
    return f.reply_child[i];
  };
  MinSide side(hi_a, lo_a, rules_.prune);
  const double low = side.cut_at;
  double least = kInf;
  bool all_high = true;
  for (std::uint32_t i = last; i-- > first;) {
    Child& c = set.children[child_of(i)];
    const double high = side.running_bound();
    if (!c.seen || !(c.exact || side.cuts(c.w_max) || c.w_min > high))
      return {false, Bound::exact, 0.0, 0, {&set, f.reply_child[i], low, high, other}};
    if (c.exact) {
      if (side.ties_past_far_end(c.w)) return settled(MinSide::cut(c.w));
      side.improve(c.w);
      least = std::min(least, c.w);
      if (c.w < hi_a) all_high = false;
    } else if (side.cuts(c.w_max)) {
      return settled(MinSide::cut(c.w_max));
    } else {
      least = std::min(least, c.w_min);
      if (c.w_min < hi_a) all_high = false;
    }
  }
  if (all_high && hi_a < kInf) return {true, Bound::at_least, least, 0, {}};
  // The tied set is among the exact replies once every other lies clearly above the best.
  for (std::uint32_t i = last; i-- > first;) {
    const Child& c = set.children[f.reply_child[i]];
    if (!c.exact && !side.out_of_ties(c.w_min))
      return {false,
              Bound::exact,
              0.0,
              0,
              {&set, f.reply_child[i], low, MinSide::tie_limit(side.best), other}};
  }
  f.picks.clear();
  for (std::uint32_t i = first; i < last; ++i)
    if (set.children[f.reply_child[i]].exact) f.picks.push_back(i);
  const std::uint32_t pick = f.picks[choose_reply(
      f.picks.size(), nd.defender_rich, [&](std::size_t j) { return f.picks[j]; },
      [&](std::size_t j) { return set.children[f.reply_child[f.picks[j]]].w; }, f.replies)];
  return {true, Bound::exact, set.children[f.reply_child[pick]].w, f.replies[pick].mask, {}};
}

// One step of one attack: list its replies (and settle the opponent's choice of reply when that
// is made in the opponent's game), then the defender's choice in this game.
Progress Search::advance(const Node& nd, Frame& f, AttackState& a, double lo_a, double hi_a) {
  const AttackerMove& mv = *a.move;
  if (nd.defender_elsewhere && !a.opponent_done) {
    if (!a.listed) {
      a.opponent_first = static_cast<std::uint32_t>(f.replies.size());
      list_replies(f, a.links, nd.reply_edges);
      a.opponent_last = static_cast<std::uint32_t>(f.replies.size());
      f.reply_child.resize(f.replies.size(), kUnlisted);
      a.listed = true;
    }
    // The opponent's reply is its exact choice in its own game: no window.
    const Progress q = defender_choice(nd, f, f.other, mv, a.links, nd.opponent_end != nd.t,
                                       a.opponent_first, a.opponent_last, -kInf, kInf, true);
    if (!q.resolved) return q;
    a.opponent_done = true;
    a.opponent_reply = q.reply;
    a.first = static_cast<std::uint32_t>(f.replies.size());
    create(1);
    add_reply(f, q.reply, popcount(q.reply));
    f.reply_child.push_back(kUnlisted);
    a.last = a.first + 1;
  }
  if (!a.listed) {
    a.first = static_cast<std::uint32_t>(f.replies.size());
    if (nd.defender_chooses) {
      list_replies(f, a.links, nd.reply_edges);
    } else {
      create(1);
      add_reply(f, nd.known_recover, popcount(nd.known_recover));
    }
    a.last = static_cast<std::uint32_t>(f.replies.size());
    f.reply_child.resize(f.replies.size(), kUnlisted);
    a.listed = true;
  }
  return defender_choice(nd, f, f.own, mv, a.links, !nd.last, a.first, a.last, lo_a, hi_a, false);
}

// A node's search: fix the attacker's move if this game does not let it choose, describe the
// node, then value it: the last stage by passes over its leaves (solve_last), otherwise by
// driving its attacks one at a time or, near the root, in rounds; then conclude.
Result Search::solve(const double* x, int depth, double spent_a, double spent_d, Step t, Step end,
                     bool own, double lo, double hi) {
  if (t > end) return {};
  count_node();
  if (!rules_.prune || lo < 0.0) lo = -kInf;  // no value is below 0
  if (!rules_.prune) hi = kInf;
  Frame& f = frame(depth);
  f.attacks.clear();
  f.replies.clear();
  f.reply_child.clear();
  f.own.reset(state_size_);
  f.other.reset(state_size_);
  const Node nd = make_node(x, depth, spent_a, spent_d, t, end, own);
  const bool attacker_chooses = !fix_attacker_move(nd, f);
  AttackIter next_attack = rules_.by_cost.end();
  if (attacker_chooses) {
    next_attack = rules_.first_affordable(spent_a, t);
  } else {
    create(1);
    f.attacks.emplace_back(&f.fixed, 0, MoveLinks::of(rules_.spec.link, f.fixed.action));
  }
  if (nd.last && !nd.opponent_elsewhere())
    return solve_last(nd, f, attacker_chooses, next_attack, lo, hi);

  MaxSide side(lo, hi, rules_.prune);
  const bool rounds = depth <= 2 && (attacker_chooses ? rules_.by_cost.end() - next_attack : 1) > 1;
  const std::optional<Result> cut =
      rounds ? in_rounds(nd, f, side, next_attack) : one_attack_at_a_time(nd, f, side, next_attack);
  if (cut) return *cut;
  return conclude(f, nd, attacker_chooses, side, -kInf,
                  [&](AttackState& a) -> std::optional<Result> {
                    a.resolved = false;
                    drive(nd, f, side, a);
                    if (a.kind == Bound::at_least) return MaxSide::cut(a.value);
                    return std::nullopt;
                  });
}

// Everything about the node that its helpers read, from the game's rules.
Search::Node Search::make_node(const double* x, int depth, double spent_a, double spent_d, Step t,
                               Step end, bool own) const {
  const JamGame& game = rules_.game;
  Node nd{};
  nd.x = x;
  nd.depth = depth;
  nd.spent_a = spent_a;
  nd.spent_d = spent_d;
  nd.t = t;
  nd.end = end;
  // The opponent's free move is fixed by a different game when its horizon ends before ours.
  nd.opponent_end = game.opponent_game_end(t);
  nd.own = own;
  bool known_defence = false;
  if (own)
    if (const std::optional<MaskAction> known = game.known_move(Role::defender, t)) {
      known_defence = true;
      nd.known_recover = known->recover;
    }
  nd.defender_elsewhere =
      game.deciding() == Role::attacker && nd.opponent_elsewhere() && !known_defence;
  nd.defender_chooses = !known_defence && !nd.defender_elsewhere;
  nd.defender_rich = game.rich(Role::defender, t, spent_d);
  const double budget_d = rules_.spec.player(Role::defender).energy.supply(t) - spent_d;
  nd.reply_edges = reply_edges_that_fit(budget_d, rules_.spec.cost_recover);
  nd.last = t == end;
  return nd;
}

// In the decider's game the attacker's move is fixed when the decider knows it, or, for a
// defender whose opponent's game ends first, by the attacker's choice in that game. Writes it to
// f.fixed and returns true then.
bool Search::fix_attacker_move(const Node& nd, Frame& f) {
  if (!nd.own) return false;
  const JamGame& game = rules_.game;
  if (auto known = game.known_move(Role::attacker, nd.t)) {
    f.fixed = {*known, 0, game.attacker_cost(*known)};
    return true;
  }
  if (game.deciding() == Role::defender && nd.opponent_elsewhere()) {
    const Result q = solve(nd.x, nd.depth + 1, nd.spent_a, nd.spent_d, nd.t, nd.opponent_end, false,
                           -kInf, kInf);
    f.fixed = {q.attack, 0, game.attacker_cost(q.attack)};
    return true;
  }
  return false;
}

void Search::push_attack(Frame& f, AttackIter& next_attack) {
  create(1);
  push_attack_state(f.attacks, rules_, *next_attack++);
}

// Drives one attack to a resolution, one child at a time.
void Search::drive(const Node& nd, Frame& f, MaxSide& side, AttackState& a) {
  for (;;) {
    const Progress p = advance(nd, f, a, side.running_bound(), side.cut_at);
    if (p.resolved) {
      side.settle(a, p);
      return;
    }
    search_child(nd, p.request);
  }
}

// Attacks are listed as they are reached: most nodes are cut after a few of them. Returns the
// cut, if an attack makes one.
std::optional<Result> Search::one_attack_at_a_time(const Node& nd, Frame& f, MaxSide& side,
                                                   AttackIter next_attack) {
  if (!f.attacks.empty()) {  // the fixed attack
    drive(nd, f, side, f.attacks.front());
    if (f.attacks.front().kind == Bound::at_least) return MaxSide::cut(f.attacks.front().value);
  }
  while (next_attack != rules_.by_cost.end()) {
    push_attack(f, next_attack);
    AttackState& a = f.attacks.back();
    drive(nd, f, side, a);
    if (a.kind == Bound::at_least) return MaxSide::cut(a.value);
  }
  return std::nullopt;
}

// The first attack alone sets alpha; then every open attack asks for one child per round, and
// the round's children are searched together (search_batch). Returns the cut, if an attack
// makes one.
std::optional<Result> Search::in_rounds(const Node& nd, Frame& f, MaxSide& side,
                                        AttackIter next_attack) {
  while (next_attack != rules_.by_cost.end()) push_attack(f, next_attack);
  drive(nd, f, side, f.attacks.front());
  if (f.attacks.front().kind == Bound::at_least) return MaxSide::cut(f.attacks.front().value);
  for (;;) {
    if (std::optional<Result> cut = ask_round(nd, f, side)) return cut;
    if (f.batch.empty()) return std::nullopt;
    for (const Request& r : f.batch) r.set->children[r.child].batch = 0;
    search_batch(nd, f.batch);
  }
}

// Asks every open attack after the first for its next child, into f.batch: one search per child
// and round, with the widest window any attack asked for. Returns the cut, if an attack makes one.
std::optional<Result> Search::ask_round(const Node& nd, Frame& f, MaxSide& side) {
  f.batch.clear();
  for (std::size_t i = 1; i < f.attacks.size(); ++i) {
    AttackState& a = f.attacks[i];
    if (a.resolved) continue;
    const Progress p = advance(nd, f, a, side.running_bound(), side.cut_at);
    if (p.resolved) {
      side.settle(a, p);
      if (a.kind == Bound::at_least) {
        for (Child& c : f.own.children) c.batch = 0;
        for (Child& c : f.other.children) c.batch = 0;
        return MaxSide::cut(a.value);
      }
      continue;
    }
    Child& c = p.request.set->children[p.request.child];
    if (c.batch == 0) {
      f.batch.push_back(p.request);
      c.batch = static_cast<std::uint32_t>(f.batch.size());
    } else {
      Request& r = f.batch[c.batch - 1];
      r.low = std::min(r.low, p.request.low);
      r.high = std::max(r.high, p.request.high);
    }
  }
  return std::nullopt;
}

// The tie rules over the exact attacks, ranked in ascending (mask(S), mask(N)) order: the
// attacks are held in search order, and choose_ranked() needs no sorted list.
Result Search::choose_attack(Frame& f, bool attacker_chooses, const Node& nd) const {
  f.picks.clear();
  for (std::uint32_t i = 0; i < f.attacks.size(); ++i)
    if (f.attacks[i].kind == Bound::exact) f.picks.push_back(i);
  // A known or fixed attack is the node's only one.
  const std::size_t pick =
      attacker_chooses ? choose_ranked(
                             f.picks.size(), /*maximise=*/true,
                             rules_.game.rich(Role::attacker, nd.t, nd.spent_a),
                             [&](std::size_t j) { return f.attacks[f.picks[j]].value; },
                             [&](std::size_t j) { return f.attacks[f.picks[j]].move->count; },
                             [&](std::size_t j) { return f.attacks[f.picks[j]].move->cost; },
                             [&](std::size_t j) { return f.attacks[f.picks[j]].index; })
                       : 0;
  const AttackState& chosen = f.attacks[f.picks[pick]];
  Result r;
  r.kind = Bound::exact;
  r.value = chosen.value;
  r.attack = chosen.move->action;
  r.recover = chosen.reply;
  return r;
}

}  // namespace jamsim::search
