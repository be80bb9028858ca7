// The planner's search: one worker's alpha-beta over one decision's games, with the tie rules
// kept exact (docs/planner.md has its pseudocode; players/search/baseline_planner.cpp is the
// plain specification it must match bit for bit). Internal to players/search.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "players/game/jam_game.hpp"
#include "players/game/tie_break.hpp"
#include "players/search/fast_rules.hpp"
#include "players/search/mask_tables.hpp"
#include "players/search/move_tables.hpp"
#include "players/search/parallel_rounds.hpp"
#include "players/search/planner_options.hpp"
#include "players/search/rolling_horizon.hpp"
#include "players/search/windows.hpp"

namespace jamsim::search {

// State shared by every worker of one plan(): the node counts and the limits, the thread pool.
struct Shared {
  Shared(const JamGame& g, const MoveTable& moves, Eigen::Index dims, const PlannerOptions& options,
         PlannerThreads* w, std::uint64_t held)
      : tables(g, moves, dims),
        limit(options.node_limit),
        memory_limit(options.memory_limit),
        table_bytes(held),
        sharing(options),
        workers(w) {}
  Tables tables;
  std::uint64_t limit;
  std::uint64_t memory_limit;
  std::uint64_t table_bytes;  // the move table's
  RoundSharing sharing;
  PlannerThreads* workers;
  std::uint64_t parallel_rounds = 0;  // written by the planning thread only
  std::atomic<std::uint64_t> nodes{0};
  std::atomic<std::uint64_t> created{0};  // what node_limit bounds
  std::atomic<std::uint64_t> bytes{0};    // the workers' scratch, as each last measured it
  std::atomic<bool> failed{false};
};

// What a search of a node with a window (lo, hi) found out about its value V.
enum class Bound : unsigned char { exact, at_most, at_least };
struct Result {
  Bound kind = Bound::exact;
  double value = 0.0;  // V, or the bound
  MaskAction attack;   // the moves chosen (exact results only)
  Mask recover = 0;
};

// One attacker move of a node and what its defender reply has been found to be worth.
struct AttackState {
  // Built in place: a default-built state filled in and copied cost a zeroing `rep stos`.
  AttackState(const AttackerMove* m, std::uint32_t i, const MoveLinks& l)
      : move(m), index(i), links(l) {}
  const AttackerMove* move = nullptr;
  std::uint32_t index = 0;  // ascending (mask(S), mask(N)) order, for the tie rules
  MoveLinks links;
  bool listed = false;  // replies generated
  // The defender's reply in the opponent's zero-sum game, when it is fixed there.
  bool opponent_done = false;
  Mask opponent_reply = 0;
  std::uint32_t opponent_first = 0;
  std::uint32_t opponent_last = 0;
  std::uint32_t first = 0;  // replies in this game: [first, last) of Frame::replies
  std::uint32_t last = 0;
  bool resolved = false;
  Bound kind = Bound::exact;
  double value = 0.0;
  Mask reply = 0;
};

// Attack i of the game's move list, before it is searched.
inline void push_attack_state(std::vector<AttackState>& to, const Tables& t, std::uint32_t i) {
  to.emplace_back(&t.game.all_attacker_moves()[i], i, t.links[i]);
}

// The defender's tie rules over n replies, the j-th being reply(j) of a frame's list, worth
// value(j), in ascending mask order. Returns j. A reply costs cost_recover (finite, > 0 by the
// scenario's validation) per edge, so the cost follows the count, as choose_by_count() needs.
template <class Index, class Value>
std::size_t choose_reply(std::size_t n, bool rich, const Index& reply, const Value& value,
                         const std::vector<Reply>& replies) {
  return choose_by_count(n, /*maximise=*/false, rich, value,
                         [&](std::size_t j) { return replies[reply(j)].count; });
}

// Which way a side of a node pushes its value: the attacker's side (a max node over the node's
// attacks) or the defender's (a min node over one attack's replies).
enum class Goal : unsigned char { max, min };

// One side of a node as its search goes, with the margins of windows.hpp mirrored by its goal,
// so that both players' sides apply one set of rules. The node's window is (lo, hi): a value
// below lo or at least hi is needed only as a bound (V < lo, V >= hi). The window's near end is
// the one the side must get past to matter (max: lo, min: hi), the far end the one whose crossing
// cuts the node (max: hi, min: lo). `best` is the best exact value so far (alpha for max, beta for
// min). A candidate known to fall short of running_bound() is out of the tied set; one known past
// cut_at, or whose whole tie band is past the far end, cuts the node, which is then worth at least
// (max) or at most (min) the tie band of it.
template <Goal G>
struct Side {
  static constexpr bool kMax = G == Goal::max;

  // The far end of the values that tie with a best v: a choice lies in [tie_band(v), v] (max) or
  // [v, tie_band(v)] (min).
  static double tie_band(double v) { return kMax ? tie_floor(v) : tie_ceiling(v); }
  // Past this (below for max, above for min) a candidate cannot tie with any best at least as
  // good as `best`.
  static double tie_limit(double best) { return kMax ? drop_below(best) : cut_above(best); }
  static Result cut(double value) {
    Result r;
    r.kind = kMax ? Bound::at_least : Bound::at_most;
    r.value = tie_band(value);
    return r;
  }

  Side(double near_end_, double far_end_, bool prune_)
      : near_end(near_end_),
        far_end(far_end_),
        cut_at(kMax ? (far_end_ < kInf ? cut_above(far_end_) : kInf)
                    : (far_end_ > -kInf ? drop_below(far_end_) : -kInf)),
        prune(prune_) {}
  double near_end;  // -inf (max) or +inf (min) once V is wanted exactly
  double far_end;
  double cut_at;
  bool prune;
  double best = kMax ? -kInf : kInf;

  // What a candidate must be shown to reach (max: at least, min: below) to stay in the running:
  // the near end, or the tie limit of the best so far when that is tighter. Without pruning the
  // window is (-inf, inf) (solve() widens it), so the near end is infinite too.
  double running_bound() const {
    if (!prune || best == (kMax ? -kInf : kInf)) return near_end;
    return kMax ? std::max(near_end, tie_limit(best)) : std::min(near_end, tie_limit(best));
  }
  // Whether a value (or a bound on it) is past cut_at: at or above it (max), below it (min), as
  // the window's ends are: V >= hi, V < lo.
  bool cuts(double v) const { return kMax ? v >= cut_at : v < cut_at; }
  // Whether the whole tie band of v is past the window's far end.
  bool ties_past_far_end(double v) const {
    return kMax ? tie_band(v) >= far_end : tie_band(v) < far_end;
  }
  // Whether a candidate worth at most (max) or at least (min) v can no longer tie with the best.
  bool out_of_ties(double v) const { return kMax ? v < tie_limit(best) : v > tie_limit(best); }
  void improve(double v) { best = kMax ? std::max(best, v) : std::min(best, v); }
};

// The defender's side of one attack's min node (defender_choice, value_last_attack).
using MinSide = Side<Goal::min>;

// The attacker's side of a node, a max node, as its search goes: each attack, once resolved, is
// settled into its AttackState, and an exact one raises alpha (`best`). An attack cuts the node
// only when its value is exact.
struct MaxSide : Side<Goal::max> {
  using Side::cuts;
  using Side::Side;
  bool cuts(Bound kind, double value) const { return kind == Bound::exact && cuts(value); }
  template <class Progressed>
  void settle(AttackState& a, const Progressed& p) {
    a.resolved = true;
    a.kind = p.kind;
    a.value = p.value;
    a.reply = p.reply;
    if (p.kind == Bound::exact) improve(p.value);
  }
};

// A child search the node needs, with the window of w it needs decided.
struct Request {
  ChildSet* set;
  std::uint32_t child;
  double low;   // enough to know w < low
  double high;  // or w > high
  bool other;   // in the opponent's continuation game
};

// How far one attack's defender choice got: resolved, or the child search it waits for.
struct Progress {
  bool resolved;
  Bound kind;
  double value;
  Mask reply;
  Request request;
};

// Scratch space of one recursion depth.
struct Frame {
  std::vector<AttackState> attacks;
  std::vector<Reply> replies;  // ascending within an attack's range; solve_last: descending
  std::vector<std::uint32_t> reply_child;
  std::vector<double> reply_value;  // solve_last: the values of f.replies, largest first
  ChildSet own;
  ChildSet other;
  std::vector<std::uint32_t> picks;
  std::vector<Request> batch;
  std::vector<std::uint32_t> claim_order;  // a parallel round's children, largest first
  std::vector<std::pair<std::uint32_t, double>> bounded;  // solve_last: (attack, bound) pairs
  AttackerMove fixed;

  std::size_t bytes() const {
    return sizeof(Frame) + attacks.capacity() * sizeof(AttackState) +
           replies.capacity() * sizeof(Reply) + reply_child.capacity() * sizeof(std::uint32_t) +
           reply_value.capacity() * sizeof(double) + own.bytes() + other.bytes() +
           picks.capacity() * sizeof(std::uint32_t) + batch.capacity() * sizeof(Request) +
           claim_order.capacity() * sizeof(std::uint32_t) +
           bounded.capacity() * sizeof(std::pair<std::uint32_t, double>);
  }
};

// What a Search keeps from one plan() to the next on the same thread: its frames (megabytes on
// the larger trees, whose pages would otherwise be faulted in afresh), its other scratch and the
// c cache (building and freeing them each plan was costly). Every
// Search of a plan() is built and destroyed on the planning thread, helpers' included.
struct Scratch {
  std::vector<std::unique_ptr<Frame>> frames;
  GroupIndexCache groups;
  MaskValues leaves;               // of the node solve_last is valuing
  std::vector<double> leaf_state;  // a leaf's X[t+1], never read
  std::vector<double> claim_size;  // of search_batch

  std::size_t bytes() const {
    std::size_t b = groups.bytes() + leaves.bytes() +
                    (leaf_state.capacity() + claim_size.capacity()) * sizeof(double);
    for (const auto& f : frames) b += f->bytes();
    return b;
  }
};
// Scratch past this size is freed after its plan rather than kept: one huge decision should not
// hold its memory for the rest of a run.
inline constexpr std::size_t kKeptScratchBytes = std::size_t{256} << 20;

// One worker's search over one decision's game. A node is (X[t], spent_A, spent_D) at stage t of
// a game that ends at `end`; `own` is the decider's game (known moves fixed, the opponent's free
// moves from its zero-sum continuation), otherwise a zero-sum continuation game where both move
// freely. Every game is zero-sum in its stage payoffs (u^D = -u^A), so a node's value is the
// attacker's payoff to the game's end: the attacker maximises it, the defender minimises it.
//
// The search is alpha-beta with the tie rules kept exact: a move is dropped only when its value
// is provably outside the tied set of the best (the margins above); every move that could tie is
// valued exactly and the tie rules choose among them in the rules' own order. Nodes at depth 0
// and 1 search in rounds (each round asks every open attack for one more child, and the children
// of a round are searched together, on several threads when there are several), deeper nodes
// one child at a time. Which children are searched with which windows does not depend on the
// number of threads, so neither does anything in the result, `nodes` included.
class Search {
 public:
  Search(Shared& shared, int max_depth);
  Search(const Search&) = delete;
  Search& operator=(const Search&) = delete;
  ~Search();

  Result solve(const double* x, int depth, double spent_a, double spent_d, Step t, Step end,
               bool own, double lo, double hi);
  // Moves this worker's uncounted nodes into the shared counts; throws past a limit.
  void flush() {
    shared_.nodes.fetch_add(pending_, std::memory_order_relaxed);
    pending_ = 0;
    const std::uint64_t total =
        shared_.created.fetch_add(created_, std::memory_order_relaxed) + created_;
    created_ = 0;
    if (total > shared_.limit)
      throw PlannerLimitError("the decision creates more than planner.node_limit = " +
                              std::to_string(shared_.limit) + " nodes");
    const std::size_t now = held_bytes();
    const std::uint64_t bytes =
        shared_.bytes.fetch_add(now - published_, std::memory_order_relaxed) + (now - published_) +
        shared_.table_bytes;
    published_ = now;
    if (bytes > shared_.memory_limit)
      throw PlannerLimitError(
          "the decision holds " + std::to_string(bytes) +
              " bytes, more than planner.memory_limit = " + std::to_string(shared_.memory_limit),
          "planner.memory_limit");
    // The next check comes at the limit, or sooner when other workers share what is left.
    const std::uint64_t left = total < shared_.limit ? shared_.limit - total : 0;
    check_at_ = std::clamp<std::uint64_t>(left / workers_, 1, check_every_);
  }
  void set_helpers(std::vector<Search*> helpers) { helpers_ = std::move(helpers); }

 private:
  static constexpr std::uint32_t kUnlisted = ~std::uint32_t{0};

  // Everything a node's helpers need to know about the node being solved.
  struct Node {
    const double* x;
    int depth;
    double spent_a;
    double spent_d;
    Step t;
    Step end;
    Step opponent_end;
    bool own;
    bool defender_chooses;  // free in this game; else known, or fixed in the q-game
    bool defender_elsewhere;
    Mask known_recover;
    bool defender_rich;
    int reply_edges;  // most edges a reply may recover (JamGame's fits(), in 0..64)
    bool last;        // t == end: children are leaves
    // The opponent's free move is fixed by its own game, which ends before this one.
    bool opponent_elsewhere() const { return own && opponent_end != end; }
  };

  void count_node() {
    ++pending_;
    create(1);
  }
  // Counts k created nodes. The counter is all the hot path pays: the limits are checked once
  // check_at_ nodes have been created since the last check (at most check_every_, whose work
  // takes a millisecond or two).
  void create(std::uint64_t k) {
    created_ += k;
    if (created_ >= check_at_) [[unlikely]]
      check();
  }
  [[gnu::noinline]] void check() {
    if (shared_.failed.load(std::memory_order_relaxed)) throw Abandoned{};
    flush();
  }
  std::size_t held_bytes() const {
    return scratch_->bytes() + leaves_x_.capacity() * sizeof(double);
  }
  Frame& frame(int depth) { return *scratch_->frames[static_cast<std::size_t>(depth)]; }
  // The steps marked always_inline were lambdas or code inside their one caller before the
  // split; inlined, they cost what they did then. Each is defined in the one file that calls it.
  void list_replies(Frame& f, const MoveLinks& links, int fit);
  static void add_reply(Frame& f, Mask r, int count) { f.replies.push_back({r, count}); }
  Progress defender_choice(const Node& nd, Frame& f, ChildSet& set, const AttackerMove& mv,
                           const MoveLinks& links, bool key_energies, std::uint32_t first,
                           std::uint32_t last, double lo_a, double hi_a, bool other) const;
  Progress advance(const Node& nd, Frame& f, AttackState& a, double lo_a, double hi_a);
  using AttackIter = std::vector<std::uint32_t>::const_iterator;
  // A last-stage attack, valued.
  struct Valued {
    Bound kind;
    double value;
    Mask reply;
  };
  Result solve_last(const Node& nd, Frame& f, bool attacker_chooses, AttackIter next_attack,
                    double lo, double hi);
  [[gnu::always_inline]] inline void use_leaves_of(const Node& nd);
  std::optional<Result> scan_last_attacks(const Node& nd, Frame& f, MaxSide& side,
                                          AttackIter next_attack, double& top);
  Valued value_last_attack(const Node& nd, Frame& f, const MoveLinks& links, double floor);
  template <class Revalue>
  Result conclude(Frame& f, const Node& nd, bool attacker_chooses, MaxSide& side, double top,
                  Revalue&& revalue);
  [[gnu::always_inline]] inline Node make_node(const double* x, int depth, double spent_a,
                                               double spent_d, Step t, Step end, bool own) const;
  bool fix_attacker_move(const Node& nd, Frame& f);
  [[gnu::always_inline]] inline void push_attack(Frame& f, AttackIter& next_attack);
  [[gnu::always_inline]] inline void drive(const Node& nd, Frame& f, MaxSide& side, AttackState& a);
  std::optional<Result> one_attack_at_a_time(const Node& nd, Frame& f, MaxSide& side,
                                             AttackIter next_attack);
  std::optional<Result> in_rounds(const Node& nd, Frame& f, MaxSide& side, AttackIter next_attack);
  std::optional<Result> ask_round(const Node& nd, Frame& f, MaxSide& side);
  Result choose_attack(Frame& f, bool attacker_chooses, const Node& nd) const;
  void search_child(const Node& nd, const Request& r);
  void search_batch(const Node& nd, std::vector<Request>& batch);
  void search_serially(const Node& nd, const std::vector<Request>& batch);
  const std::vector<std::uint32_t>& claim_order(const Node& nd, const std::vector<Request>& batch);
  [[gnu::always_inline]] inline double compute_stage(const Node& nd, Child& c, double* state);
  // X[t+1], z and the stage payoff of `active` from x (fast_rules.hpp), c from this thread's
  // cache. Inline, as is group_index(): both are on the path to every leaf.
  StagePayoff stage_payoff(const double* x, Mask active, double* next) {
    return search::stage_payoff(rules_, x, active, next, [&](Mask a) { return group_index(a); });
  }
  [[gnu::always_inline]] inline double leaf_value(const Node& nd, Mask active);
  [[gnu::always_inline]] inline double ceiling(double payoff, double z, const double* x,
                                               Step stages) const;
  double group_index(Mask active) {
    return scratch_->groups.get(active, [&](Mask a) { return rules_.spec.graph.group_index(a); });
  }

  Shared& shared_;
  const Tables& rules_;
  std::size_t state_size_ = 0;
  std::unique_ptr<Scratch> scratch_;
  // The state scratch_->leaves holds the values of (empty: none yet). A Search lives for one
  // plan, so the table is never reused across plans, whose rules differ.
  std::vector<double> leaves_x_;
  std::uint64_t pending_ = 0;
  std::uint64_t created_ = 0;   // created since the last flush
  std::uint64_t check_at_ = 1;  // check the limits when created_ reaches it
  std::uint64_t check_every_ = 4096;
  std::uint64_t workers_ = 1;
  std::size_t published_ = 0;  // held_bytes() as last added to shared_.bytes
  bool in_parallel_ = false;
  std::vector<Search*> helpers_;  // other workers' searches, used from depth 0 and 1 only
};

// The end of a node's search, once every attack is settled against the window: a bound when no
// attack reaches side.near_end, else the exact value. Attacks bounded only against lo, or against a
// smaller alpha, may still tie with the best: `revalue` settles each against alpha alone (which can
// raise alpha, so repeat until nothing moves), or returns the cut an attack makes. Then the tie
// rules choose. `top` is the largest value or bound of the attacks not kept in f.attacks.
template <class Revalue>
Result Search::conclude(Frame& f, const Node& nd, bool attacker_chooses, MaxSide& side, double top,
                        Revalue&& revalue) {
  for (const AttackState& a : f.attacks) top = std::max(top, a.value);
  if (top < side.near_end) {
    Result r;
    r.kind = Bound::at_most;
    r.value = top;
    return r;
  }
  side.near_end = -kInf;  // V is wanted exactly now
  for (bool again = true; again;) {
    again = false;
    for (AttackState& a : f.attacks) {
      // side.best may grow in revalue(), which is why this loops until nothing moves.
      if (a.kind != Bound::at_most || side.out_of_ties(a.value)) continue;
      if (std::optional<Result> cut = revalue(a)) return *cut;
      again = true;
    }
  }
  return choose_attack(f, attacker_chooses, nd);
}

}  // namespace jamsim::search
