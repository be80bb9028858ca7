#include "players/search/rolling_horizon.hpp"

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "players/game/disagreement_bound.hpp"
#include "players/game/equilibrium_path.hpp"
#include "players/game/tie_break.hpp"

namespace jamsim {

// Worker threads for the root's branches; the calling thread is always one of the workers.
class PlannerThreads {
 public:
  explicit PlannerThreads(int threads)
      : pool(static_cast<std::size_t>(threads - 1)), helpers(threads - 1) {}
  boost::asio::thread_pool pool;
  int helpers;
  // Running means of the time one child of a round takes to search, in ns (0: none timed yet),
  // over this planner's rounds, by the stages below the children (0: last-stage children; the
  // last entry holds every deeper level). Only which thread searches a child depends on them.
  static constexpr std::size_t kLevels = 4;
  std::array<std::atomic<double>, kLevels> child_ns{};
};

// A defender reply and its number of edges, which the tie rules ask for in every pass.
struct Reply {
  Mask mask;
  int count;
};

// The links one attacker move leaves up. Each edge's state depends on its own jamming level and
// boost alone, so under a reply r the active set is (plain & ~r) | (boosted & r), for any r:
// four operations where the link model's general form takes twenty.
struct MoveLinks {
  Mask down = 0;     // what a boost brings up
  Mask plain = 0;    // active with no boost
  Mask boosted = 0;  // active with every edge boosted
  int down_count = 0;

  static MoveLinks of(const LinkModel& link, const Action& a) {
    const Mask down = link.recoverable_mask(a.normal, a.strong);
    return {down, link.active(a.normal, a.strong, 0), link.active(a.normal, a.strong, ~Mask{0}),
            popcount(down)};
  }
  Mask active(Mask r) const { return (plain & ~r) | (boosted & r); }
};

// What the search needs of one attacker move list: the list, the links of each move, and the
// search order.
struct MoveTable {
  std::shared_ptr<const AttackerMoveList> moves;
  std::vector<MoveLinks> links;        // per move
  std::vector<std::uint32_t> by_cost;  // move indices, dearest first, larger masks first
};

// The move tables of one planner's recent decisions, by the key of their budget. The lists are
// pure functions of (scenario, key), so reusing one cannot change a plan.
class MoveTables {
 public:
  std::shared_ptr<const MoveTable> get(const std::shared_ptr<const GameSpec>& spec, double budget) {
    std::vector<int> key = attacker_move_key(*spec, budget);
    const std::lock_guard<std::mutex> hold(lock_);
    if (spec != spec_) {
      entries_.clear();
      spec_ = spec;
    }
    for (const auto& [k, table] : entries_)
      if (k == key) return table;
    auto table = std::make_shared<MoveTable>();
    table->moves = build_attacker_moves(*spec, key);
    const AttackerMoveList& all = *table->moves;
    for (const AttackerMove& mv : all) table->links.push_back(MoveLinks::of(spec->link, mv.action));
    // Strongest first (dearest, then largest masks): a good attack found early prunes the rest.
    table->by_cost.resize(all.size());
    for (std::size_t i = 0; i < all.size(); ++i)
      table->by_cost[i] = static_cast<std::uint32_t>(all.size() - 1 - i);
    std::stable_sort(table->by_cost.begin(), table->by_cost.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return all[a].cost > all[b].cost; });
    // A run meets few keys (the budget cycles with the attacker's spending); a bound keeps an
    // unusual one from growing without limit.
    // So does a cap on the moves kept: a decision's list is bounded by planner.node_limit, and
    // sixteen of the largest kept would hold many times what one decision may.
    while (!entries_.empty() &&
           (entries_.size() >= kMaxEntries || kept_moves() + all.size() > kMaxKeptMoves))
      entries_.erase(entries_.begin());
    entries_.emplace_back(std::move(key), table);
    return table;
  }

 private:
  std::size_t kept_moves() const {
    std::size_t n = 0;
    for (const auto& entry : entries_) n += entry.second->moves->size();
    return n;
  }
  static constexpr std::size_t kMaxEntries = 16;
  static constexpr std::size_t kMaxKeptMoves = std::size_t{1} << 20;
  std::mutex lock_;
  std::shared_ptr<const GameSpec> spec_;  // held, so that its address cannot be reused
  std::vector<std::pair<std::vector<int>, std::shared_ptr<const MoveTable>>> entries_;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Pruning margins. Every value in these games is >= 0 (z >= 0, c <= 0, a, b >= 0), and two values
// tie when they are within kTieTolerance = 1e-9 of the larger. A choice picks a value tied with
// the best, so a max node's value lies in [down(best), best] and a min node's in [best, up(best)].
// A candidate below below(alpha) cannot tie with any best >= alpha, one above above(beta) with any
// best <= beta. The margins are 20-30 times the tolerance, so rounding in these products cannot
// matter; bounds are always re-checked where they are used, never assumed.
double up(double v) {
  return v * (1.0 + 2e-8);
}
double down(double v) {
  return v * (1.0 - 2e-8);
}
double below(double alpha) {
  return alpha * (1.0 - 3e-8);
}
double above(double beta) {
  return beta * (1.0 + 3e-8);
}

// The spacing of doubles at the largest of three magnitudes (at least the smallest normal). The
// next double above a positive m is the one whose bits are one more (inf after the largest), as
// std::nextafter(m, inf) gives it, without a call into libm: 1% of a small decision.
double ulp_of(double a, double b, double c) {
  const double m =
      std::max({std::abs(a), std::abs(b), std::abs(c), std::numeric_limits<double>::min()});
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(m) + 1) - m;
}

// Bits set in each byte value.
constexpr std::array<std::uint8_t, 256> kSmallCounts = [] {
  std::array<std::uint8_t, 256> c{};
  for (std::size_t i = 1; i < c.size(); ++i) c[i] = static_cast<std::uint8_t>(c[i / 2] + (i & 1));
  return c;
}();

// Thrown inside a worker when another worker has failed: the search is being abandoned.
struct Abandoned {};

// Energies are merged on equality, as doubles; +0.0 folds -0.0 so that equal means equal bits.
std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v + 0.0);
}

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

// State shared by every worker of one plan(): the node counts and the limits, the thread pool.
struct Shared {
  Shared(const JamGame& g, const MoveTable& moves, Eigen::Index dims, const PlannerOptions& options,
         PlannerThreads* w, std::uint64_t held)
      : tables(g, moves, dims),
        limit(options.node_limit),
        memory_limit(options.memory_limit),
        table_bytes(held),
        parallel_min_work(options.parallel_min_work),
        parallel_min_ns(options.parallel_min_ns),
        parallel_min_ns_subtrees(options.parallel_min_ns_subtrees),
        workers(w) {}
  Tables tables;
  std::uint64_t limit;
  std::uint64_t memory_limit;
  std::uint64_t table_bytes;  // the move table's
  std::size_t parallel_min_work;
  double parallel_min_ns;
  double parallel_min_ns_subtrees;
  PlannerThreads* workers;
  std::uint64_t parallel_rounds = 0;  // written by the planning thread only
  std::atomic<std::uint64_t> nodes{0};
  std::atomic<std::uint64_t> created{0};  // what node_limit bounds
  std::atomic<std::uint64_t> bytes{0};    // the workers' scratch, as each last measured it
  std::atomic<bool> failed{false};
};

// What a search of a node with a window (lo, hi) found out about its value V.
enum class Kind : unsigned char { exact, at_most, at_least };
struct Result {
  Kind kind = Kind::exact;
  double value = 0.0;  // V, or the bound
  Action attack;       // the moves chosen (exact results only)
  Mask recover = 0;
};

// A child of a node: the state an (attacker, defender) pair leads to. Pairs reaching the same
// (active set, spent_A, spent_D) reach the same state, so they share one child and one subtree;
// at the window's last stage only the active set matters. What is known of its value w (stage
// payoff plus the child's value) grows as searches with different windows need more.
struct Child {
  Mask active = 0;
  double spent_a = 0.0;
  double spent_d = 0.0;
  double payoff = 0.0;
  bool seen = false;   // state and payoff computed
  bool exact = false;  // w known
  double w = 0.0;
  double w_max = kInf;      // w <= w_max
  double w_min = -kInf;     // w >= w_min
  std::uint32_t batch = 0;  // request slot in the current round, + 1
};

// Children of one node in one game, with an index by key and their states. Slots are stamped
// instead of cleared, so reusing the set for the next node costs nothing.
class ChildSet {
 public:
  void reset(std::size_t state_size) {
    children.clear();
    state_size_ = state_size;
    if (slots_.empty()) slots_.assign(64, Slot{});
    if (++stamp_ == 0) {
      std::fill(slots_.begin(), slots_.end(), Slot{});
      stamp_ = 1;
    }
    mask_ = slots_.size() - 1;
  }
  std::uint32_t find_or_add(Mask active, double spent_a, double spent_d, bool key_energies) {
    const std::uint64_t a = key_energies ? bits(spent_a) : 0;
    const std::uint64_t d = key_energies ? bits(spent_d) : 0;
    const std::uint64_t h = hash(active, a, d);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.stamp != stamp_) {
        s = {active, a, d, stamp_, static_cast<std::uint32_t>(children.size())};
        Child c;
        c.active = active;
        c.spent_a = spent_a;
        c.spent_d = spent_d;
        children.push_back(c);
        if (states_.size() < children.size() * state_size_)
          states_.resize(2 * children.size() * state_size_);
        if (2 * children.size() > slots_.size()) grow();
        return static_cast<std::uint32_t>(children.size() - 1);
      }
      if (s.active == active && s.a == a && s.d == d) return s.index;
    }
  }
  double* state(std::uint32_t child) { return states_.data() + child * state_size_; }
  std::size_t bytes() const {
    return children.capacity() * sizeof(Child) + slots_.capacity() * sizeof(Slot) +
           states_.capacity() * sizeof(double);
  }
  std::vector<Child> children;

 private:
  struct Slot {
    Mask active = 0;
    std::uint64_t a = 0;
    std::uint64_t d = 0;
    std::uint32_t stamp = 0;
    std::uint32_t index = 0;
  };
  static std::uint64_t hash(Mask active, std::uint64_t a, std::uint64_t d) {
    std::uint64_t h = active * 0x9E3779B97F4A7C15ull ^
                      (a + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^
                      (d + 0x165667B19E3779F9ull) * 0xD6E8FEB86659FD93ull;
    return h ^ (h >> 29);
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(old.size() * 2, Slot{});
    mask_ = slots_.size() - 1;
    for (const Slot& s : old) {
      if (s.stamp != stamp_) continue;
      std::size_t i = hash(s.active, s.a, s.d) & mask_;
      while (slots_[i].stamp == stamp_) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  std::vector<Slot> slots_;
  std::vector<double> states_;
  std::size_t state_size_ = 0;
  std::uint32_t stamp_ = 0;
  std::size_t mask_ = 0;
};

// A value per active set, computed the first time it is asked for: the leaves of one last-stage
// node (a leaf is worth its stage payoff, which depends on the active set alone) and the c of
// every active set met. Stamped slots, so that starting afresh costs nothing. On up to 10 edges
// a slot per mask (16 KiB): the lookup is one load, where hashing and probing were on the path
// to every attack's first bound (the largest share of a small decision's time); on more edges,
// open addressing.
class MaskValues {
 public:
  void reset(int edges) {
    direct_ = edges <= kDirectBits;
    if (direct_ && table_.empty()) table_.assign(std::size_t{1} << kDirectBits, Direct{});
    if (!direct_ && slots_.empty()) resize(64);
    if (++stamp_ == 0) {
      std::fill(slots_.begin(), slots_.end(), Slot{});
      std::fill(table_.begin(), table_.end(), Direct{});
      stamp_ = 1;
    }
    count_ = 0;
  }
  std::size_t size() const { return count_; }
  std::size_t bytes() const {
    return table_.capacity() * sizeof(Direct) + slots_.capacity() * sizeof(Slot);
  }
  // The value of `active`, computed by `value(active)` the first time it is asked for.
  template <class F>
  double get(Mask active, F&& value) {
    if (direct_) {
      Direct& d = table_[static_cast<std::size_t>(active)];
      if (d.stamp == stamp_) return d.value;
      d = {value(active), stamp_};
      ++count_;
      return d.value;
    }
    for (std::size_t i = home(active);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.stamp != stamp_) break;
      if (s.active == active) return s.value;
    }
    const double v = value(active);
    if (2 * (count_ + 1) > slots_.size()) resize(2 * slots_.size());
    std::size_t i = home(active);
    while (slots_[i].stamp == stamp_) i = (i + 1) & mask_;
    slots_[i] = {active, v, stamp_};
    ++count_;
    return v;
  }

 private:
  static constexpr int kDirectBits = 10;
  struct Direct {
    double value = 0.0;
    std::uint32_t stamp = 0;
  };
  struct Slot {
    Mask active = 0;
    double value = 0.0;
    std::uint32_t stamp = 0;
  };
  std::size_t home(Mask active) const {
    return static_cast<std::size_t>((active * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void resize(std::size_t size) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(size, Slot{});
    mask_ = size - 1;
    shift_ = 64 - std::countr_zero(size);
    for (const Slot& s : old) {
      if (s.stamp != stamp_) continue;
      std::size_t i = home(s.active);
      while (slots_[i].stamp == stamp_) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  bool direct_ = false;
  std::vector<Direct> table_;  // by mask, on up to kDirectBits edges
  std::vector<Slot> slots_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t count_ = 0;
  std::uint32_t stamp_ = 0;
};

// One attacker move of a node and what its defender reply has been found to be worth.
struct AttackState {
  // Built in place: a default-built state filled in and copied cost a zeroing `rep stos`, 5% of
  // a small decision's time.
  AttackState(const AttackerMove* m, std::uint32_t i, const MoveLinks& l)
      : move(m), index(i), links(l) {}
  const AttackerMove* move = nullptr;
  std::uint32_t index = 0;  // ascending (mask(S), mask(N)) order, for the tie rules
  MoveLinks links;
  bool listed = false;  // replies generated
  // The defender's reply in the opponent's zero-sum game, when it is fixed there.
  bool q_done = false;
  Mask q_reply = 0;
  std::uint32_t q_first = 0;
  std::uint32_t q_last = 0;
  std::uint32_t first = 0;  // replies in this game: [first, last) of Frame::replies
  std::uint32_t last = 0;
  bool resolved = false;
  Kind kind = Kind::exact;
  double value = 0.0;
  Mask reply = 0;
};

// Attack i of the game's move list, before it is searched.
void push_attack_state(std::vector<AttackState>& to, const Tables& t, std::uint32_t i) {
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
  Kind kind;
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

// c of each active set met, by open addressing. c depends on the graph and the active set
// alone, so the values stay true from one decision to the next while the scenario is the same:
// a run meets the same active sets decision after decision (Graph::group_index was 9% of a
// one-node decision's instructions).
class GroupIndexCache {
 public:
  // Keeps what is cached when `spec` is the scenario it was computed for; holding the pointer
  // keeps that scenario alive, so a new one can never reuse its address. A long run on a large
  // graph starts afresh past 2^18 entries rather than growing without end.
  void use(const std::shared_ptr<const GameSpec>& spec) {
    if (spec == spec_ && values_.size() < (std::size_t{1} << 18)) return;
    spec_ = spec;
    values_.reset(spec->graph.edge_count());
  }
  template <class F>
  double get(Mask active, F&& compute) {
    return values_.get(active, std::forward<F>(compute));
  }
  std::size_t bytes() const { return values_.bytes(); }

 private:
  std::shared_ptr<const GameSpec> spec_;
  MaskValues values_;
};

// What a Search keeps from one plan() to the next on the same thread: its frames (megabytes on
// the larger trees, whose pages would otherwise be faulted in afresh), its other scratch and the
// c cache. Building and freeing them was a third of a one-node decision's instructions. Every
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
constexpr std::size_t kKeptScratchBytes = std::size_t{256} << 20;
thread_local std::vector<std::unique_ptr<Scratch>> spare_scratch;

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
  Search(Shared& shared, int max_depth) : s_(shared), t_(shared.tables) {
    if (spare_scratch.empty()) {
      scratch_ = std::make_unique<Scratch>();
    } else {
      scratch_ = std::move(spare_scratch.back());
      spare_scratch.pop_back();
    }
    state_size_ = static_cast<std::size_t>(t_.n) * static_cast<std::size_t>(t_.d);
    scratch_->leaf_state.resize(state_size_);
    auto& frames = scratch_->frames;
    while (frames.size() < static_cast<std::size_t>(max_depth))
      frames.push_back(std::make_unique<Frame>());
    scratch_->groups.use(t_.game.shared_spec());
    // A created node costs at most a stage's payoff, about n^2 d / 2 operations: checks come
    // every 2^22 of them at most.
    const double work = static_cast<double>(t_.n) * t_.n * static_cast<double>(t_.d) + 64.0;
    check_every_ = std::clamp<std::uint64_t>(static_cast<std::uint64_t>(4194304.0 / work), 1, 4096);
    workers_ =
        shared.workers != nullptr ? static_cast<std::uint64_t>(shared.workers->helpers) + 1 : 1;
    check_at_ = std::clamp<std::uint64_t>(shared.limit / workers_, 1, check_every_);
  }
  Search(const Search&) = delete;
  Search& operator=(const Search&) = delete;
  ~Search() {
    if (scratch_->bytes() <= kKeptScratchBytes) spare_scratch.push_back(std::move(scratch_));
  }

  Result solve(const double* x, int depth, double spent_a, double spent_d, Step t, Step end,
               bool own, double lo, double hi);
  // Moves this worker's uncounted nodes into the shared counts; throws past a limit.
  void flush() {
    s_.nodes.fetch_add(pending_, std::memory_order_relaxed);
    pending_ = 0;
    const std::uint64_t total =
        s_.created.fetch_add(created_, std::memory_order_relaxed) + created_;
    created_ = 0;
    if (total > s_.limit)
      throw PlannerLimitError("the decision creates more than planner.node_limit = " +
                              std::to_string(s_.limit) + " nodes");
    const std::size_t now = held_bytes();
    const std::uint64_t bytes = s_.bytes.fetch_add(now - published_, std::memory_order_relaxed) +
                                (now - published_) + s_.table_bytes;
    published_ = now;
    if (bytes > s_.memory_limit)
      throw PlannerLimitError(
          "the decision holds " + std::to_string(bytes) +
              " bytes, more than planner.memory_limit = " + std::to_string(s_.memory_limit),
          "planner.memory_limit");
    // The next check comes at the limit, or sooner when other workers share what is left.
    const std::uint64_t left = total < s_.limit ? s_.limit - total : 0;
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
    Step q_end;
    bool own;
    bool defender_chooses;  // free in this game; else known, or fixed in the q-game
    bool defender_elsewhere;
    Mask known_recover;
    bool rich_d;
    int fit_d;  // most edges a reply may recover (JamGame's fits(), in 0..64)
    bool last;  // t == end: children are leaves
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
    if (s_.failed.load(std::memory_order_relaxed)) throw Abandoned{};
    flush();
  }
  std::size_t held_bytes() const {
    return scratch_->bytes() + leaves_x_.capacity() * sizeof(double);
  }
  Frame& frame(int depth) { return *scratch_->frames[static_cast<std::size_t>(depth)]; }
  void list_replies(Frame& f, const MoveLinks& links, int fit);
  static void add_reply(Frame& f, Mask r, int count) { f.replies.push_back({r, count}); }
  Progress defender_choice(const Node& nd, Frame& f, ChildSet& set, const AttackerMove& mv,
                           const MoveLinks& links, bool key_energies, std::uint32_t first,
                           std::uint32_t last, double lo_a, double hi_a, bool other) const;
  Progress advance(const Node& nd, Frame& f, AttackState& a, double lo_a, double hi_a);
  Result solve_last(const Node& nd, Frame& f, bool attacker_chooses,
                    std::vector<std::uint32_t>::const_iterator next_attack, double lo, double hi);
  template <class Revalue>
  Result conclude(Frame& f, const Node& nd, bool attacker_chooses, double& lo, const double& alpha,
                  double top, Revalue&& revalue);
  Result choose_attack(Frame& f, bool attacker_chooses, const Node& nd) const;
  void search_child(const Node& nd, const Request& r);
  void search_batch(const Node& nd, std::vector<Request>& batch);
  double see(const Node& nd, Child& c, double* state);
  struct Stage {
    double payoff;
    double z;
  };
  Stage stage_payoff(const double* x, Mask active, double* next);
  double leaf_value(const Node& nd, Mask active);
  double ceiling(double payoff, double z, const double* x, Step stages) const;
  double group_index(Mask active);

  Shared& s_;
  const Tables& t_;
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
  std::size_t published_ = 0;  // held_bytes() as last added to s_.bytes
  bool in_parallel_ = false;
  std::vector<Search*> helpers_;  // other workers' searches, used from depth 0 and 1 only
};

double Search::group_index(Mask active) {
  return scratch_->groups.get(active, [&](Mask a) { return t_.spec.graph.group_index(a); });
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
// otherwise walk 2^k submasks to keep k + 1 of them (a third of a 10-agent run's time).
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

// The first reply for_each_reply_down() visits: the largest, `down`'s `fit` highest edges.
Mask largest_reply(const MoveLinks& links, int fit) {
  Mask r = links.down;
  for (int k = links.down_count; k > fit; --k) r &= r - 1;  // drop the lowest edge
  return r;
}

// z = sum over i < j of ||x_i - x_j||^2 in disagreement()'s order of operations, so the same
// double. A function of its own, never inlined, so that the sum stays in a register: inlined
// into stage_payoff() it was kept on the stack, and every addition waited for the store of the
// one before (10-30% of a decision's time). d = 1 skips the inner loop: 3-5% of a decision's
// instructions.
[[gnu::noinline]] double disagreement_of(const double* x, int n, Eigen::Index d) {
  const auto rows = static_cast<std::size_t>(n);
  double z = 0.0;
  if (d == 1) {
    for (std::size_t i = 0; i < rows; ++i) {
      const double xi = x[i];
      for (std::size_t j = i + 1; j < rows; ++j) {
        const double diff = xi - x[j];
        z += diff * diff;
      }
    }
    return z;
  }
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = i + 1; j < rows; ++j)
      for (Eigen::Index col = 0; col < d; ++col) {
        const std::size_t base = static_cast<std::size_t>(col) * rows;
        const double diff = x[base + i] - x[base + j];
        z += diff * diff;
      }
  return z;
}

// Every agent's state equal, column by column, and finite (inf - inf would make z a NaN).
bool at_consensus(const double* x, int n, Eigen::Index d) {
  const auto rows = static_cast<std::size_t>(n);
  for (Eigen::Index col = 0; col < d; ++col) {
    const double* xc = x + static_cast<std::size_t>(col) * rows;
    if (!std::isfinite(xc[0])) return false;
    for (std::size_t i = 1; i < rows; ++i)
      if (xc[i] != xc[0]) return false;
  }
  return true;
}

// X[t+1] = (I - L_a(E_t)) X[t], z and the stage payoff, in consensus_step's and disagreement's
// own order of operations, so that every value is the same double the rules compute.
Search::Stage Search::stage_payoff(const double* x, Mask active, double* next) {
  const int n = t_.n;
  const auto rows = static_cast<std::size_t>(n);
  std::memcpy(next, x, sizeof(double) * state_size_);
  for (Eigen::Index col = 0; col < t_.d; ++col) {
    const double* xc = x + static_cast<std::size_t>(col) * rows;
    double* nc = next + static_cast<std::size_t>(col) * rows;
    for_each_bit(active, [&](int e) {
      const auto ei = static_cast<std::size_t>(e);
      const auto u = static_cast<std::size_t>(t_.edges[ei].u);
      const auto v = static_cast<std::size_t>(t_.edges[ei].v);
      const double a = t_.weight[ei];
      const double diff = xc[v] - xc[u];
      nc[u] += a * diff;
      nc[v] -= a * diff;
    });
  }
  const double z = disagreement_of(next, n, t_.d);
  const double cg = t_.needs_group_index ? group_index(active) : 0.0;
  return {t_.spec.attacker_payoff(z, cg), z};
}

// Writes the child's state and payoff; returns its z.
double Search::see(const Node& nd, Child& c, double* next) {
  const Stage s = stage_payoff(nd.x, c.active, next);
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
  const double n = t_.n;
  const double zmax =
      disagreement_ceiling(z, m, t_.n, static_cast<int>(t_.d), t_.most_degree, stages);
  const double pmax = t_.spec.a * zmax + t_.spec.b * (n * n - n);
  return (payoff + static_cast<double>(stages) * pmax) * (1.0 + 1e-10);
}

// A leaf of the last stage is worth its stage payoff (the value of an empty game is 0).
double Search::leaf_value(const Node& nd, Mask active) {
  return scratch_->leaves.get(active, [&](Mask a) {
    return stage_payoff(nd.x, a, scratch_->leaf_state.data()).payoff + 0.0;
  });
}

// Searches a child until w < r.low or w > r.high is known, or w itself.
void Search::search_child(const Node& nd, const Request& r) {
  Child& c = r.set->children[r.child];
  double* state = r.set->state(r.child);
  const Step end = r.other ? nd.q_end : nd.end;
  const bool own = r.other ? false : nd.own;
  if (!c.seen) {
    const double z = see(nd, c, state);
    // The value of an empty game is 0, and so is that of a game from an exact consensus when
    // only z pays: the search would value every move of the subtree at +0 and return +0. In a
    // complete graph with weights 1/n the agents agree after one step with every edge up, and
    // such subtrees were 95% of the last-stage nodes of the four-agent benchmark decisions.
    if (nd.t + 1 > end || (t_.zero_at_consensus && at_consensus(state, t_.n, t_.d))) {
      c.exact = true;
      c.w = c.payoff + 0.0;
      return;
    }
    if (t_.z_never_grows) {
      c.w_min = c.payoff;  // V >= 0, and fl(p + V) >= p
      c.w_max = ceiling(c.payoff, z, state, end - nd.t);
    }
  }
  if (c.exact || c.w_max < r.low || c.w_min > r.high) return;
  // The window on w as a window on the child's value V: fl(payoff + V) is monotone in V, so
  // step V's bound out (doubling the step) until the rounded sum is on the right side.
  const double p = c.payoff;
  double lo = -kInf;
  if (r.low > -kInf) {
    lo = r.low - p;
    for (double step = ulp_of(p, r.low, lo); p + lo >= r.low; step *= 2) lo -= step;
  }
  double hi = kInf;
  if (r.high < kInf) {
    hi = r.high - p;
    for (double step = ulp_of(p, r.high, hi); p + hi <= r.high; step *= 2) hi += step;
  }
  for (int pass = 0; pass < 2; ++pass) {
    const Result v = solve(state, nd.depth + 1, c.spent_a, c.spent_d, nd.t + 1, end, own, lo, hi);
    const double w = c.payoff + v.value;
    if (v.kind == Kind::exact) {
      c.exact = true;
      c.w = w;
      return;
    }
    if (v.kind == Kind::at_most) c.w_max = std::min(c.w_max, w);
    if (v.kind == Kind::at_least) c.w_min = std::max(c.w_min, w);
    if (c.w_max < r.low || c.w_min > r.high) return;
    lo = -kInf;  // a bound that rounding made too weak: search again for the exact value
    hi = kInf;
  }
}

// One parallel loop over a round's children. It lives on the heap: a helper that the pool starts
// only after the loop is over finds nothing left to claim and touches nothing else.
struct Region {
  std::atomic<std::size_t> next{0};
  std::size_t count = 0;
  std::size_t done = 0;  // under `lock`
  std::mutex lock;
  std::condition_variable all_done;
  std::exception_ptr error;          // the first failure, under `lock`
  std::atomic<double> busy_ns{0.0};  // the workers' time in the loop, summed
};

void Search::search_batch(const Node& nd, std::vector<Request>& batch) {
  const std::size_t count = batch.size();
  // Parallel at depths 1 and 2, where a round holds many children, and at the root when its
  // children have at most one stage below them. A root round with deeper children holds few of
  // very different sizes (an attacker that saves its energy has a far larger subtree than one
  // that spends it): sharing it would make the depth-1 rounds below it serial, and random
  // m = 12, h = 4 lost 1.78x -> 1.61x (B = 2) and 1.99x -> 1.69x (B = 3) that way. At h = 3 the
  // root round is the only one whose children have subtrees, and sharing it took the m = 15
  // attacker decision from 1.14x to 1.77x. A round too small to repay waking a thread stays on
  // this one. No count predicts a child's cost (16 last-stage children took 75 us in one tree and
  // 350 us in another: it depends on how soon their attacks are bounded out), so the planner times
  // its rounds, by the stages below their children, and predicts a round from its level's mean:
  // last-stage rounds under about 100 us gained nothing from a second thread here. Rounds of
  // children with subtrees repay it sooner (random m = 10, h = 4, B = 2: 1.14x with 200 us for
  // them, 1.32x with 50 us; the m = 5, h = 4, B = 2 one lost 8% at 50 us, 25% at 10 us). Until a
  // level is timed, such rounds go to both threads (on random m = 12, h = 4, B = 2 they held a
  // third of the two-thread time when serial); they used to go always, and the 30 us random
  // m = 6, h = 4, B = 2 attacker decision took 100 us on two threads that way.
  const bool eligible = !helpers_.empty() && !in_parallel_ && nd.t < nd.end && count >= 2 &&
                        (nd.depth == 1 || nd.depth == 2 || (nd.depth == 0 && nd.end - nd.t <= 2));
  if (!eligible) {
    for (const Request& r : batch) search_child(nd, r);
    return;
  }
  const bool leaves = nd.t + 1 == nd.end;
  const auto below = static_cast<std::size_t>(nd.end - nd.t - 1);
  std::atomic<double>* child_ns =
      &s_.workers->child_ns[std::min(below, PlannerThreads::kLevels - 1)];
  const double per_child = child_ns->load(std::memory_order_relaxed);
  const double min_ns = leaves ? s_.parallel_min_ns : s_.parallel_min_ns_subtrees;
  // Not timed yet: a round of children with subtrees goes (they usually repay it), one of
  // last-stage children by its count of attacks. parallel_min_work = 0 sends every round (tests).
  const bool parallel =
      s_.parallel_min_work == 0 ||
      (per_child > 0.0 ? static_cast<double>(count) * per_child >= min_ns
                       : !leaves || count * frame(nd.depth).attacks.size() >= s_.parallel_min_work);
  const auto start = std::chrono::steady_clock::now();
  // A round's time on one thread: its wall time when serial, the workers' busy time when not.
  auto learn = [&](double ns) {
    const double sample = ns / static_cast<double>(count);
    const double old = child_ns->load(std::memory_order_relaxed);
    child_ns->store(old > 0.0 ? 0.8 * old + 0.2 * sample : sample, std::memory_order_relaxed);
  };
  if (!parallel) {
    for (const Request& r : batch) search_child(nd, r);
    learn(
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
    return;
  }
  // Claim the largest searches first, or the last one claimed (often the child where the
  // attacker saved its energy, with the most attacks left) keeps one thread busy while the other
  // waits. The order changes only which thread searches a child, never what a search finds.
  std::vector<std::uint32_t>& order = frame(nd.depth).claim_order;
  order.resize(count);
  {
    std::vector<double>& size = scratch_->claim_size;
    size.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const Request& r = batch[i];
      const Child& c = r.set->children[r.child];
      const Step end = r.other ? nd.q_end : nd.end;
      const auto affordable = t_.by_cost.end() - t_.first_affordable(c.spent_a, nd.t + 1);
      size[i] = static_cast<double>(affordable) * static_cast<double>(end - nd.t);
      order[i] = static_cast<std::uint32_t>(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return size[a] > size[b]; });
  }
  auto region = std::make_shared<Region>();
  region->count = count;
  const Node node = nd;
  auto work = [region, &batch, &order, node](Search& search) {
    auto mark = std::chrono::steady_clock::now();
    for (;;) {
      const std::size_t i = region->next.fetch_add(1, std::memory_order_relaxed);
      if (i >= region->count) return;
      std::exception_ptr failure;
      try {
        if (!search.s_.failed.load(std::memory_order_relaxed))
          search.search_child(node, batch[order[i]]);
      } catch (const Abandoned&) {
        // Another worker failed first and holds the error.
      } catch (...) {
        search.s_.failed.store(true, std::memory_order_relaxed);
        failure = std::current_exception();
      }
      {  // counted before `done`, so that the waiting thread sees every child's time
        const auto now = std::chrono::steady_clock::now();
        region->busy_ns.fetch_add(std::chrono::duration<double, std::nano>(now - mark).count(),
                                  std::memory_order_relaxed);
        mark = now;
      }
      const std::lock_guard<std::mutex> hold(region->lock);
      if (failure && !region->error) region->error = failure;
      if (++region->done == region->count) region->all_done.notify_all();
    }
  };
  for (Search* helper : helpers_)
    boost::asio::post(s_.workers->pool, [work, helper] { work(*helper); });
  ++s_.parallel_rounds;
  in_parallel_ = true;
  work(*this);
  in_parallel_ = false;
  std::unique_lock<std::mutex> hold(region->lock);
  region->all_done.wait(hold, [&] { return region->done == region->count; });
  if (region->error) std::rethrow_exception(region->error);
  learn(region->busy_ns.load(std::memory_order_relaxed));
}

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
      f.reply_child[i] = set.find_or_add(links.active(r.mask), nd.spent_a + mv.cost,
                                         nd.spent_d + t_.spec.cost_recover * r.count, key_energies);
    }
    return f.reply_child[i];
  };
  const bool prune = t_.prune;
  const double low = lo_a > -kInf ? below(lo_a) : -kInf;
  double beta = kInf;
  double least = kInf;
  bool all_high = true;
  for (std::uint32_t i = last; i-- > first;) {
    Child& c = set.children[child_of(i)];
    const double high = prune ? std::min(hi_a, above(beta)) : kInf;
    if (!c.seen || !(c.exact || c.w_max < low || c.w_min > high))
      return {false, Kind::exact, 0.0, 0, {&set, f.reply_child[i], low, high, other}};
    if (c.exact) {
      if (up(c.w) < lo_a) return {true, Kind::at_most, up(c.w), 0, {}};
      beta = std::min(beta, c.w);
      least = std::min(least, c.w);
      if (c.w < hi_a) all_high = false;
    } else if (c.w_max < low) {
      return {true, Kind::at_most, up(c.w_max), 0, {}};
    } else {
      least = std::min(least, c.w_min);
      if (c.w_min < hi_a) all_high = false;
    }
  }
  if (all_high && hi_a < kInf) return {true, Kind::at_least, least, 0, {}};
  // The tied set is among the exact replies once every other lies clearly above the best.
  for (std::uint32_t i = last; i-- > first;) {
    const Child& c = set.children[f.reply_child[i]];
    if (!c.exact && !(c.w_min > above(beta)))
      return {false, Kind::exact, 0.0, 0, {&set, f.reply_child[i], low, above(beta), other}};
  }
  f.picks.clear();
  for (std::uint32_t i = first; i < last; ++i)
    if (set.children[f.reply_child[i]].exact) f.picks.push_back(i);
  const std::uint32_t pick = f.picks[choose_reply(
      f.picks.size(), nd.rich_d, [&](std::size_t j) { return f.picks[j]; },
      [&](std::size_t j) { return set.children[f.reply_child[f.picks[j]]].w; }, f.replies)];
  return {true, Kind::exact, set.children[f.reply_child[pick]].w, f.replies[pick].mask, {}};
}

// One step of one attack: list its replies (and settle the opponent's choice of reply when that
// is made in the opponent's game), then the defender's choice in this game.
Progress Search::advance(const Node& nd, Frame& f, AttackState& a, double lo_a, double hi_a) {
  const AttackerMove& mv = *a.move;
  if (nd.defender_elsewhere && !a.q_done) {
    if (!a.listed) {
      a.q_first = static_cast<std::uint32_t>(f.replies.size());
      list_replies(f, a.links, nd.fit_d);
      a.q_last = static_cast<std::uint32_t>(f.replies.size());
      f.reply_child.resize(f.replies.size(), kUnlisted);
      a.listed = true;
    }
    // The opponent's reply is its exact choice in its own game: no window.
    const Progress q = defender_choice(nd, f, f.other, mv, a.links, nd.q_end != nd.t, a.q_first,
                                       a.q_last, -kInf, kInf, true);
    if (!q.resolved) return q;
    a.q_done = true;
    a.q_reply = q.reply;
    a.first = static_cast<std::uint32_t>(f.replies.size());
    create(1);
    add_reply(f, q.reply, popcount(q.reply));
    f.reply_child.push_back(kUnlisted);
    a.last = a.first + 1;
  }
  if (!a.listed) {
    a.first = static_cast<std::uint32_t>(f.replies.size());
    if (nd.defender_chooses) {
      list_replies(f, a.links, nd.fit_d);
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

// The game's last stage: every child is a leaf worth its stage payoff, a function of the active
// set alone, so the node is valued in passes over its (attack, reply) pairs, without the child
// requests of the general search, which cost most of a small tree's time here. The windows and
// margins are the general search's: an attack is dropped once one reply holds it below
// max(lo, below(alpha)), and an exact attack at or above above(hi) cuts the node.
Result Search::solve_last(const Node& nd, Frame& f, bool attacker_chooses,
                          std::vector<std::uint32_t>::const_iterator next_attack, double lo,
                          double hi) {
  const double hi_a = hi < kInf ? above(hi) : kInf;
  double alpha = -kInf;
  // A leaf's value is a function of the node's state and the leaf's active set alone, so the
  // table stays valid while consecutive last-stage nodes have the same state: siblings that
  // differ only in energy (a quarter of the last-stage nodes of the small defender decisions).
  if (leaves_x_.empty() || std::memcmp(leaves_x_.data(), nd.x, sizeof(double) * state_size_) != 0) {
    scratch_->leaves.reset(t_.spec.graph.edge_count());
    leaves_x_.assign(nd.x, nd.x + state_size_);
  }
  // Values one attack into a: exact (tie rules applied), or at_most a bound below `floor`.
  // Replies are valued largest mask first, as the general search tries them: the strongest
  // recovery is the likeliest to prove an attack out.
  struct Valued {
    Kind kind;
    double value;
    Mask reply;
  };
  auto evaluate = [&](const MoveLinks& links, double floor) {
    // Replies are generated as they are valued: most attacks are out after the first.
    f.replies.clear();
    f.reply_value.clear();
    Valued a{Kind::exact, 0.0, 0};
    bool out = false;
    auto value = [&](Mask r, int count) {
      create(1);
      const double w = leaf_value(nd, links.active(r));
      if (up(w) < floor) {
        a.kind = Kind::at_most;
        a.value = up(w);
        out = true;
        return false;
      }
      add_reply(f, r, count);
      f.reply_value.push_back(w);
      return true;
    };
    if (nd.defender_chooses)
      for_each_reply_down(links, nd.fit_d, value);
    else
      value(nd.known_recover, popcount(nd.known_recover));
    if (out) return a;
    // The replies are held largest first: the j-th in ascending order is at n - 1 - j.
    const std::size_t n = f.replies.size();
    const std::size_t pick =
        n - 1 -
        (n == 1 ? 0
                : choose_reply(
                      n, nd.rich_d, [n](std::size_t j) { return n - 1 - j; },
                      [&](std::size_t j) { return f.reply_value[n - 1 - j]; }, f.replies));
    a.value = f.reply_value[pick];
    a.reply = f.replies[pick].mask;
    alpha = std::max(alpha, a.value);
    return a;
  };
  auto floor_now = [&] { return t_.prune && alpha > -kInf ? std::max(lo, below(alpha)) : lo; };
  auto cuts = [&](const Valued& a) { return a.kind == Kind::exact && a.value >= hi_a; };
  auto cut = [&](const Valued& a) {
    Result r;
    r.kind = Kind::at_least;
    r.value = down(a.value);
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
  // the bound reaches below(alpha): until then they are an index and a bound, not an
  // AttackState. An attack bounded below below(alpha) never will (alpha only grows).
  f.bounded.clear();
  // The reply valued first (the largest the defender can afford) settles most attacks: it is
  // tried here before the general loop, with the same bound.
  auto first_reply = [&](const MoveLinks& links) {
    return nd.defender_chooses ? largest_reply(links, nd.fit_d) : nd.known_recover;
  };
  for (; next_attack != t_.by_cost.end(); ++next_attack) {
    create(2);  // the attack and the leaf of its first reply
    const MoveLinks& links = t_.links[*next_attack];
    const double floor = floor_now();
    const double first = up(leaf_value(nd, links.active(first_reply(links))));
    if (first < floor) {
      top = std::max(top, first);
      if (!(first < below(alpha))) f.bounded.emplace_back(*next_attack, first);
      continue;
    }
    const double before = alpha;
    const Valued a = evaluate(links, floor);
    if (cuts(a)) return cut(a);
    top = std::max(top, a.value);
    if (a.kind == Kind::exact) {
      push_attack_state(f.attacks, t_, *next_attack);
      settle(f.attacks.back(), a);
    } else if (!(a.value < below(before))) {
      f.bounded.emplace_back(*next_attack, a.value);
    }
  }
  // Revalued in search order among themselves, as conclude() would: the first to cut decides
  // the bound returned. Exact attacks are never revalued, so their place does not matter.
  if (!(top < lo))
    for (const auto& [i, bound] : f.bounded) {
      if (bound < below(alpha)) continue;
      push_attack_state(f.attacks, t_, i);
      settle(f.attacks.back(), {Kind::at_most, bound, 0});
    }
  return conclude(f, nd, attacker_chooses, lo, alpha, top,
                  [&](AttackState& s) -> std::optional<Result> {
                    const Valued a = evaluate(s.links, floor_now());
                    if (cuts(a)) return cut(a);
                    settle(s, a);
                    return std::nullopt;
                  });
}

Result Search::solve(const double* x, int depth, double spent_a, double spent_d, Step t, Step end,
                     bool own, double lo, double hi) {
  if (t > end) return {};
  count_node();
  const JamGame& game = t_.game;
  const Role decider = game.deciding();
  if (!t_.prune || lo < 0.0) lo = -kInf;  // no value is below 0
  if (!t_.prune) hi = kInf;
  // The opponent's free move is fixed by a different game when its horizon ends before ours.
  const Step q_end = game.opponent_game_end(t);
  const bool q_elsewhere = own && q_end != end;
  Frame& f = frame(depth);

  f.attacks.clear();
  f.replies.clear();
  f.reply_child.clear();
  f.own.reset(state_size_);
  f.other.reset(state_size_);
  bool attacker_chooses = true;
  if (own) {
    if (auto known = game.known_move(Role::attacker, t)) {
      f.fixed = {*known, 0, game.attacker_cost(*known)};
      attacker_chooses = false;
    } else if (decider == Role::defender && q_elsewhere) {
      const Result q = solve(x, depth + 1, spent_a, spent_d, t, q_end, false, -kInf, kInf);
      f.fixed = {q.attack, 0, game.attacker_cost(q.attack)};
      attacker_chooses = false;
    }
  }
  auto next_attack = t_.by_cost.end();
  auto push_attack = [&] {
    create(1);
    push_attack_state(f.attacks, t_, *next_attack++);
  };
  if (attacker_chooses) {
    next_attack = t_.first_affordable(spent_a, t);
  } else {
    create(1);
    f.attacks.emplace_back(&f.fixed, 0, MoveLinks::of(t_.spec.link, f.fixed.action));
  }

  Node nd{};
  nd.x = x;
  nd.depth = depth;
  nd.spent_a = spent_a;
  nd.spent_d = spent_d;
  nd.t = t;
  nd.end = end;
  nd.q_end = q_end;
  nd.own = own;
  bool known_defence = false;
  if (own)
    if (const std::optional<Action> known = game.known_move(Role::defender, t)) {
      known_defence = true;
      nd.known_recover = known->recover;
    }
  nd.defender_elsewhere = decider == Role::attacker && q_elsewhere && !known_defence;
  nd.defender_chooses = !known_defence && !nd.defender_elsewhere;
  nd.rich_d = game.rich(Role::defender, t, spent_d);
  const double budget_d = t_.spec.player(Role::defender).energy.supply(t) - spent_d;
  const double limit_d = budget_d + kEnergyTolerance < 0.0
                             ? -1.0
                             : (budget_d + kEnergyTolerance) / t_.spec.cost_recover;
  nd.fit_d = limit_d < 1.0 ? 0 : limit_d >= 64.0 ? 64 : static_cast<int>(limit_d);
  nd.last = t == end;

  if (nd.last && !q_elsewhere) return solve_last(nd, f, attacker_chooses, next_attack, lo, hi);

  // The attacker's side: alpha is the best exact value so far; an attack known to be below
  // below(alpha) is out of the tied set, one known to reach hi_a cuts the node (V >= hi).
  const double hi_a = hi < kInf ? above(hi) : kInf;
  double alpha = -kInf;
  auto lo_for = [&] { return t_.prune && alpha > -kInf ? std::max(lo, below(alpha)) : lo; };
  auto settle = [&](AttackState& a, const Progress& p) {
    a.resolved = true;
    a.kind = p.kind;
    a.value = p.value;
    a.reply = p.reply;
    if (p.kind == Kind::exact) alpha = std::max(alpha, p.value);
  };
  auto cut = [&](const AttackState& a) {
    Result r;
    r.kind = Kind::at_least;
    r.value = down(a.value);
    return r;
  };
  // Drives one attack to a resolution, one child at a time.
  auto drive = [&](AttackState& a) {
    for (;;) {
      const Progress p = advance(nd, f, a, lo_for(), hi_a);
      if (p.resolved) {
        settle(a, p);
        return;
      }
      search_child(nd, p.request);
    }
  };

  const bool rounds = depth <= 2 && (attacker_chooses ? t_.by_cost.end() - next_attack : 1) > 1;
  if (!rounds) {
    // Attacks are listed as they are reached: most nodes are cut after a few of them.
    if (!attacker_chooses) {
      drive(f.attacks.front());
      if (f.attacks.front().kind == Kind::at_least) return cut(f.attacks.front());
    }
    while (next_attack != t_.by_cost.end()) {
      push_attack();
      AttackState& a = f.attacks.back();
      drive(a);
      if (a.kind == Kind::at_least) return cut(a);
    }
  } else {
    while (next_attack != t_.by_cost.end()) push_attack();
    // The first attack alone sets alpha; then every open attack asks for one child per round.
    drive(f.attacks.front());
    if (f.attacks.front().kind == Kind::at_least) return cut(f.attacks.front());
    for (;;) {
      f.batch.clear();
      for (std::size_t i = 1; i < f.attacks.size(); ++i) {
        AttackState& a = f.attacks[i];
        if (a.resolved) continue;
        const Progress p = advance(nd, f, a, lo_for(), hi_a);
        if (p.resolved) {
          settle(a, p);
          if (a.kind == Kind::at_least) {
            for (Child& c : f.own.children) c.batch = 0;
            for (Child& c : f.other.children) c.batch = 0;
            return cut(a);
          }
          continue;
        }
        // One search per child and round, with the widest window any attack asked for.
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
      if (f.batch.empty()) break;
      for (const Request& r : f.batch) r.set->children[r.child].batch = 0;
      search_batch(nd, f.batch);
    }
  }

  return conclude(f, nd, attacker_chooses, lo, alpha, -kInf,
                  [&](AttackState& a) -> std::optional<Result> {
                    a.resolved = false;
                    drive(a);
                    if (a.kind == Kind::at_least) return cut(a);
                    return std::nullopt;
                  });
}

// The end of a node's search, once every attack is settled against the window: a bound when no
// attack reaches lo, else the exact value. Attacks bounded only against lo, or against a smaller
// alpha, may still tie with the best: `revalue` settles each against alpha alone (which can
// raise alpha, so repeat until nothing moves), or returns the cut an attack makes. Then the tie
// rules choose. `top` is the largest value or bound of the attacks not kept in f.attacks.
template <class Revalue>
Result Search::conclude(Frame& f, const Node& nd, bool attacker_chooses, double& lo,
                        const double& alpha, double top, Revalue&& revalue) {
  for (const AttackState& a : f.attacks) top = std::max(top, a.value);
  if (top < lo) {
    Result r;
    r.kind = Kind::at_most;
    r.value = top;
    return r;
  }
  lo = -kInf;  // V is wanted exactly now
  for (bool again = true; again;) {
    again = false;
    for (AttackState& a : f.attacks) {
      if (a.kind != Kind::at_most || a.value < below(alpha)) continue;
      if (std::optional<Result> cut = revalue(a)) return *cut;
      again = true;
    }
  }
  return choose_attack(f, attacker_chooses, nd);
}

// The tie rules over the exact attacks, ranked in ascending (mask(S), mask(N)) order: the
// attacks are held in search order, and choose_ranked() needs no sorted list.
Result Search::choose_attack(Frame& f, bool attacker_chooses, const Node& nd) const {
  f.picks.clear();
  for (std::uint32_t i = 0; i < f.attacks.size(); ++i)
    if (f.attacks[i].kind == Kind::exact) f.picks.push_back(i);
  // A known or fixed attack is the node's only one.
  const std::size_t pick =
      attacker_chooses
          ? choose_ranked(
                f.picks.size(), /*maximise=*/true, t_.game.rich(Role::attacker, nd.t, nd.spent_a),
                [&](std::size_t j) { return f.attacks[f.picks[j]].value; },
                [&](std::size_t j) { return f.attacks[f.picks[j]].move->count; },
                [&](std::size_t j) { return f.attacks[f.picks[j]].move->cost; },
                [&](std::size_t j) { return f.attacks[f.picks[j]].index; })
          : 0;
  const AttackState& chosen = f.attacks[f.picks[pick]];
  Result r;
  r.kind = Kind::exact;
  r.value = chosen.value;
  r.attack = chosen.move->action;
  r.recover = chosen.reply;
  return r;
}

}  // namespace

RollingHorizonPlanner::RollingHorizonPlanner(PlannerOptions options)
    : options_(options), moves_(std::make_shared<MoveTables>()) {
  if (options_.threads > 1) threads_ = std::make_shared<PlannerThreads>(options_.threads);
}

namespace {

std::string fmt_count(double count) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.4g", count);
  return text.data();
}

// What one attacker move costs in a MoveTable (the move, its links, its place in the order) and
// while the list is built (the normal sets of one strong set, at most the list's size).
constexpr double kBytesPerMove = kPlannerBytesPerMove;
static_assert(sizeof(AttackerMove) + sizeof(MoveLinks) + sizeof(std::uint32_t) + sizeof(Mask) <=
              kBytesPerMove);

std::string refusal(const Snapshot& snapshot, const PlannerLimitError& e) {
  return std::string(to_string(snapshot.who)) + " decision at k=" + std::to_string(snapshot.k) +
         ": " + e.what() +
         "; shorten the horizon, lower the energy budget (fewer simultaneous actions) or raise " +
         e.key();
}

// Refuses a decision whose move list alone passes a limit, before the list is built.
void check_move_list(const Snapshot& snapshot, const PlannerOptions& options) {
  const double count = attacker_move_count(snapshot);
  if (count > static_cast<double>(options.node_limit))
    throw PlannerLimitError(
        refusal(snapshot, PlannerLimitError(fmt_count(count) +
                                            " attacker moves are more than "
                                            "planner.node_limit = " +
                                            std::to_string(options.node_limit))));
  if (count * kBytesPerMove > static_cast<double>(options.memory_limit))
    throw PlannerLimitError(
        refusal(snapshot, PlannerLimitError(fmt_count(count) +
                                                " attacker moves would need more than "
                                                "planner.memory_limit = " +
                                                std::to_string(options.memory_limit) + " bytes",
                                            "planner.memory_limit")),
        "planner.memory_limit");
}

}  // namespace

Plan RollingHorizonPlanner::plan(const Snapshot& snapshot, int steps) const {
  check_move_list(snapshot, options_);
  const std::shared_ptr<const MoveTable> moves =
      moves_->get(snapshot.spec, JamGame::attacker_budget(snapshot));
  const JamGame game(snapshot, moves->moves);
  const auto table_bytes =
      static_cast<std::uint64_t>(static_cast<double>(moves->moves->size()) * kBytesPerMove);
  Shared shared(game, *moves, snapshot.x.cols(), options_, threads_.get(), table_bytes);
  // The move list counts a node a move, so that the limit also bounds what building it takes.
  shared.created.store(moves->moves->size(), std::memory_order_relaxed);
  // One frame per stage of the window, twice over for the continuation games, plus the leaves.
  const int max_depth = 2 * static_cast<int>(game.window_end() - game.root() + 2) + 2;
  Search search(shared, max_depth);
  std::vector<std::unique_ptr<Search>> helpers;
  if (threads_) {
    std::vector<Search*> others;
    for (int i = 0; i < threads_->helpers; ++i) {
      helpers.push_back(std::make_unique<Search>(shared, max_depth));
      others.push_back(helpers.back().get());
    }
    search.set_helpers(std::move(others));
  }
  Plan plan = follow_equilibrium_path(
      game, snapshot, steps, [&](const State& x, double spent_a, double spent_d, Step t) {
        try {
          const Result r =
              search.solve(x.data(), 0, spent_a, spent_d, t, game.window_end(), true, -kInf, kInf);
          search.flush();
          for (auto& h : helpers) h->flush();
          return r;
        } catch (const PlannerLimitError& e) {
          throw PlannerLimitError(refusal(snapshot, e), e.key());
        }
      });
  plan.nodes = shared.nodes.load();
  plan.created = shared.created.load();
  plan.parallel_rounds = shared.parallel_rounds;
  return plan;
}

namespace {

// C(n, k) as a double (inf past its range).
double choose(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= std::min(k, n - k); ++i) c = c * (n - i + 1) / i;
  return c;
}

// Subsets of at most k of n things.
double subsets_up_to(int n, int k) {
  double total = 0.0;
  for (int j = 0; j <= std::min(k, n); ++j) total += choose(n, j);
  return total;
}

}  // namespace

double attacker_move_count(const Snapshot& snapshot) {
  const GameSpec& g = *snapshot.spec;
  const std::vector<int> key = attacker_move_key(g, JamGame::attacker_budget(snapshot));
  const int units = g.mode == AttackMode::node ? g.graph.agents() : g.graph.edge_count();
  double count = 0.0;
  for (std::size_t s = 0; s < key.size(); ++s) {
    const int strong = static_cast<int>(s);
    count += choose(units, strong) * subsets_up_to(units - strong, key[s]);
  }
  return count;
}

// The search's own accounting (Search::create), stage by stage, after the move list's one node a
// move. At a node: itself, at most A + 1
// attacks, and per attack at most R + 1 pairs listed in each of its two games (the reply fixed by
// the opponent's game is one more), or, at the last stage, 2 + R leaves valued in each of two
// passes; so at most 3 + 4 A (R + 1). Its children are searched again only when a window
// widens: an (attack, child) pair asks at most twice in each of the node's two phases (before
// and after its value is wanted exactly), each search is at most two solves, and a child of the
// opponent's game is solved once, exactly: at most 9 A (R + 1) solves below a node. A defender's
// node may also solve the opponent's game from itself, and a plan solves again from each
// committed step.
double tree_size_bound(const Snapshot& snapshot) {
  const GameSpec& g = *snapshot.spec;
  const double moves = attacker_move_count(snapshot);
  const Step end = snapshot.k + g.player(snapshot.who).horizon - 1;
  const double budget_d = g.player(Role::defender).energy.supply(end) -
                          snapshot.spent[static_cast<std::size_t>(index(Role::defender))];
  const double fit = (budget_d + kEnergyTolerance) / g.cost_recover;
  const int m = g.graph.edge_count();
  const double replies = fit < 0.0 ? 1.0 : subsets_up_to(m, fit >= m ? m : static_cast<int>(fit));
  const double per_node = 3.0 + 4.0 * moves * (replies + 1.0);
  const double branching = 9.0 * moves * (replies + 1.0);
  const auto h = static_cast<int>(end - snapshot.k + 1);
  // solves[D]: a game of D stages from one node, its own; other[D]: the opponent's game.
  std::vector<double> solves(static_cast<std::size_t>(h) + 1, 0.0);
  std::vector<double> other(static_cast<std::size_t>(h) + 1, 0.0);
  for (std::size_t d = 1; d <= static_cast<std::size_t>(h); ++d) {
    other[d] = 1.0 + branching * other[d - 1];
    solves[d] = 1.0 + other[d] + branching * solves[d - 1];
  }
  double total = 0.0;
  for (std::size_t d = 1; d <= static_cast<std::size_t>(h); ++d) total += solves[d];
  return moves + total * per_node;
}

}  // namespace jamsim
