#include "players/search/rolling_horizon.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "players/game/equilibrium_path.hpp"
#include "players/search/fast_rules.hpp"
#include "players/search/greedy_planner.hpp"
#include "players/search/local_game.hpp"
#include "players/search/move_tables.hpp"
#include "players/search/parallel_rounds.hpp"
#include "players/search/restricted_moves.hpp"
#include "players/search/search.hpp"
#include "players/search/windows.hpp"

namespace jamsim {

using search::kInf;
using search::Result;
using search::Search;
using search::Shared;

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

std::optional<std::string> planner_refusal(const GameSpec& g, PlannerMethod method) {
  if (g.fits_masks() || method != PlannerMethod::exact) return std::nullopt;
  const bool nodes = g.mode == AttackMode::node;
  const std::string others =
      std::string("Methods restricted and greedy plan past ") + (nodes ? "them" : "64 edges") +
      ", on a local view of the units their moves use (docs/planner.md, \"Past 64 edges\"): "
      "give this player planner: {method: restricted}";
  if (nodes)
    return "planner method exact plays in 64-bit masks: in node mode at most 64 agents and 64 "
           "edges; this graph has " +
           std::to_string(g.graph.agents()) + " agents and " +
           std::to_string(g.graph.edge_count()) + " edges. " + others;
  return "planner method exact plays in 64-bit masks: at most 64 edges; this graph has " +
         std::to_string(g.graph.edge_count()) + " edges. " + others;
}

Plan RollingHorizonPlanner::plan(const Snapshot& snapshot, int steps) const {
  // Before any move list is built: its masks hold 64 edges (the loader refuses such scenarios).
  if (const std::optional<std::string> why = planner_refusal(*snapshot.spec, options_.method))
    throw std::invalid_argument(*why);
  // Past 64 edges: the same method on the view of the edges its moves may use.
  if (!snapshot.spec->fits_masks()) {
    const LocalView view = local_view(snapshot, best_attack_units(snapshot, options_.moves));
    return to_decision_edges(plan(view.snapshot, steps), view);
  }
  if (options_.method == PlannerMethod::greedy) {
    check_move_list(snapshot, options_);  // greedy builds the whole list
    return greedy_plan(snapshot, steps);
  }
  std::shared_ptr<const MoveTable> moves;
  // A restricted list is the state's own, so it is built afresh rather than kept.
  if (options_.method == PlannerMethod::restricted)
    if (auto list = restricted_attacker_moves(snapshot, options_.moves))
      moves = make_move_table(snapshot.spec->link, std::move(list));
  if (!moves) {
    check_move_list(snapshot, options_);
    moves = moves_->get(snapshot.spec, JamGame::attacker_budget(snapshot));
  }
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
double tree_size_bound_with(const Snapshot& snapshot, double moves) {
  const GameSpec& g = *snapshot.spec;
  const Step end = snapshot.k + g.player(snapshot.who).horizon - 1;
  const double budget_d = g.player(Role::defender).energy.supply(end) -
                          snapshot.spent[static_cast<std::size_t>(index(Role::defender))];
  const int m = g.graph.mask_width();
  const double replies =
      subsets_up_to(m, std::min(search::reply_edges_that_fit(budget_d, g.cost_recover), m));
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

}  // namespace

double attacker_move_count(const Snapshot& snapshot) {
  const GameSpec& g = *snapshot.spec;
  const std::vector<int> key = attacker_move_key(g, JamGame::attacker_budget(snapshot));
  const int units = g.attack_units();
  double count = 0.0;
  for (std::size_t s = 0; s < key.size(); ++s) {
    const int strong = static_cast<int>(s);
    count += choose(units, strong) * subsets_up_to(units - strong, key[s]);
  }
  return count;
}

double tree_size_bound(const Snapshot& snapshot) {
  return tree_size_bound_with(snapshot, attacker_move_count(snapshot));
}

DecisionBound decision_bound(const Snapshot& snapshot, const PlannerOptions& options) {
  if (!snapshot.spec->fits_masks() && !planner_refusal(*snapshot.spec, options.method)) {
    const LocalView view = local_view(snapshot, best_attack_units(snapshot, options.moves));
    return decision_bound(view.snapshot, options);
  }
  DecisionBound b;
  b.moves = attacker_move_count(snapshot);
  if (options.method == PlannerMethod::restricted)
    b.moves = std::min(b.moves, static_cast<double>(std::max<std::uint64_t>(options.moves, 1)));
  b.nodes = tree_size_bound_with(snapshot, b.moves);
  return b;
}

}  // namespace jamsim
