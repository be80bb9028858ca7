#include "players/rolling_horizon.hpp"

#include <cmath>

#include "players/tie_break.hpp"

namespace jamsim {
namespace {

// One search over one decision's game. A node is (X[t], spent_A, spent_D) at stage t of a game
// that ends at `end`; `own` is the decider's game (known moves fixed, the opponent's free moves
// from its zero-sum continuation), otherwise a zero-sum continuation game where both move freely.
// Every game is zero-sum in its stage payoffs (u^D = -u^A), so a node's value is the attacker's
// payoff to the game's end: the attacker maximises it, the defender minimises it.
class Search {
 public:
  Search(const JamGame& game, std::uint64_t limit) : game_(game), limit_(limit) {}

  NodeResult solve(const State& x, double spent_a, double spent_d, Step t, Step end, bool own);
  std::uint64_t nodes() const { return nodes_; }

 private:
  struct Child {
    Mask active;
    double spent_a;
    double spent_d;
    double value;  // stage payoff + the child's value in the game being solved
  };
  // The defender's reply to `attack` in the game ending at `end` (own or not), and its value.
  std::pair<Mask, double> defender_reply(const State& x, double spent_a, double spent_d, Step t,
                                         const Action& attack, Step end, bool own,
                                         std::vector<Child>& cache);
  double child_value(const State& x, double spent_a, double spent_d, Step t, const Action& attack,
                     Mask recover, Step end, bool own, std::vector<Child>& cache);

  const JamGame& game_;
  std::uint64_t limit_;
  std::uint64_t nodes_ = 0;
};

double Search::child_value(const State& x, double spent_a, double spent_d, Step t,
                           const Action& attack, Mask recover, Step end, bool own,
                           std::vector<Child>& cache) {
  const double next_a = spent_a + game_.attacker_cost(attack);
  const double next_d = spent_d + game_.defender_cost(recover);
  const Mask active = game_.spec().link.active(attack.normal, attack.strong, recover);
  // Children with the same active set and energies have the same state and the same subtree.
  for (const Child& c : cache)
    if (c.active == active && c.spent_a == next_a && c.spent_d == next_d) return c.value;
  State next;
  const StageOutcome out = game_.stage(x, attack, recover, next);
  const double value = out.attacker_payoff + solve(next, next_a, next_d, t + 1, end, own).value;
  cache.push_back({active, next_a, next_d, value});
  return value;
}

std::pair<Mask, double> Search::defender_reply(const State& x, double spent_a, double spent_d,
                                               Step t, const Action& attack, Step end, bool own,
                                               std::vector<Child>& cache) {
  std::vector<Mask> moves;
  game_.defender_moves(t, spent_d, attack, moves);
  std::vector<Candidate> candidates;
  candidates.reserve(moves.size());
  for (const Mask r : moves)
    candidates.push_back({child_value(x, spent_a, spent_d, t, attack, r, end, own, cache),
                          popcount(r), game_.defender_cost(r)});
  const std::size_t pick =
      choose(candidates, /*maximise=*/false, game_.rich(Role::defender, t, spent_d));
  return {moves[pick], candidates[pick].value};
}

NodeResult Search::solve(const State& x, double spent_a, double spent_d, Step t, Step end,
                         bool own) {
  if (t > end) return {};
  if (++nodes_ > limit_)
    throw PlannerLimitError("the exact tree exceeds planner.node_limit = " + std::to_string(limit_) +
                            " nodes");
  const Role decider = game_.deciding();
  // The opponent's free move is fixed by a different game when its horizon ends before ours.
  const Step q_end = game_.opponent_game_end(t);
  const bool q_elsewhere = own && q_end != end;

  std::vector<AttackerMove> attacks;
  bool attacker_chooses = true;
  if (own) {
    if (auto known = game_.known_move(Role::attacker, t)) {
      attacks.push_back({*known, 0, game_.attacker_cost(*known)});
      attacker_chooses = false;
    } else if (decider == Role::defender && q_elsewhere) {
      const NodeResult q = solve(x, spent_a, spent_d, t, q_end, false);
      attacks.push_back({q.attack, 0, game_.attacker_cost(q.attack)});
      attacker_chooses = false;
    }
  }
  if (attacker_chooses) game_.attacker_moves(t, spent_a, attacks);

  const std::optional<Action> known_defence =
      own ? game_.known_move(Role::defender, t) : std::nullopt;
  const bool defender_elsewhere = decider == Role::attacker && q_elsewhere && !known_defence;

  std::vector<Child> cache;        // children in this game
  std::vector<Child> other_cache;  // children in the opponent's zero-sum game
  std::vector<Candidate> candidates;
  std::vector<Mask> replies;
  candidates.reserve(attacks.size());
  replies.reserve(attacks.size());
  for (const AttackerMove& a : attacks) {
    Mask reply = 0;
    double value = 0.0;
    if (known_defence) {
      reply = known_defence->recover;
      value = child_value(x, spent_a, spent_d, t, a.action, reply, end, own, cache);
    } else if (defender_elsewhere) {
      reply = defender_reply(x, spent_a, spent_d, t, a.action, q_end, false, other_cache).first;
      value = child_value(x, spent_a, spent_d, t, a.action, reply, end, own, cache);
    } else {
      std::tie(reply, value) = defender_reply(x, spent_a, spent_d, t, a.action, end, own, cache);
    }
    candidates.push_back({value, a.count, a.cost});
    replies.push_back(reply);
  }
  const std::size_t pick =
      attacker_chooses
          ? choose(candidates, /*maximise=*/true, game_.rich(Role::attacker, t, spent_a))
          : 0;
  return {candidates[pick].value, attacks[pick].action, replies[pick]};
}

}  // namespace

Plan RollingHorizonPlanner::plan(const Snapshot& snapshot, int steps) const {
  const JamGame game(snapshot);
  Search search(game, options_.node_limit);
  Plan plan;
  State x = snapshot.x;
  double spent_a = snapshot.spent[static_cast<std::size_t>(index(Role::attacker))];
  double spent_d = snapshot.spent[static_cast<std::size_t>(index(Role::defender))];
  const bool attacker = snapshot.who == Role::attacker;
  for (int i = 0; i < steps; ++i) {
    const Step t = snapshot.k + i;
    NodeResult r;
    try {
      r = search.solve(x, spent_a, spent_d, t, game.window_end(), true);
    } catch (const PlannerLimitError& e) {
      throw PlannerLimitError(std::string(to_string(snapshot.who)) + " decision at k=" +
                              std::to_string(snapshot.k) + ": " + e.what() +
                              "; shorten the horizon, lower the energy budget (fewer simultaneous "
                              "actions) or raise planner.node_limit");
    }
    if (i == 0) {
      plan.has_value = true;
      plan.value = attacker ? r.value : -r.value;
    }
    Action own;
    if (attacker)
      own = r.attack;
    else
      own.recover = r.recover;
    plan.actions.push_back(own);
    Action other;
    if (attacker)
      other.recover = r.recover;
    else
      other = r.attack;
    plan.expected_opponent.push_back(other);
    // Follow the equilibrium path: the decider's move, the opponent's modelled reply, the state.
    State next;
    game.stage(x, r.attack, r.recover, next);
    x = std::move(next);
    spent_a += game.attacker_cost(r.attack);
    spent_d += game.defender_cost(r.recover);
  }
  plan.nodes = search.nodes();
  return plan;
}

double tree_size_bound(const Snapshot& snapshot) {
  const JamGame game(snapshot);
  std::vector<AttackerMove> moves;
  game.attacker_moves(game.window_end(), snapshot.spent[0], moves);
  const GameSpec& g = game.spec();
  const double budget_d = g.player(Role::defender).energy.supply(game.window_end()) - snapshot.spent[1];
  const int fit = static_cast<int>((budget_d + kEnergyTolerance) / g.cost_recover);
  const double defender = std::pow(2.0, std::min(g.graph.edge_count(), std::max(fit, 0)));
  const double branching = static_cast<double>(moves.size()) * defender;
  const auto h = static_cast<double>(game.window_end() - game.root() + 1);
  // Each own-game node may also solve the opponent's continuation game from itself.
  double total = 0.0;
  for (double depth = 1; depth <= h; ++depth) total += std::pow(branching, depth);
  return total * (h + 1);
}

}  // namespace jamsim
