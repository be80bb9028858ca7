#include "players/search/restricted_moves.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

#include "players/search/rolling_horizon.hpp"

namespace jamsim {
namespace {

// How many moves per move of the budget the list may be drawn from, at most.
constexpr double kListedPerMove = 16.0;

double choose(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= std::min(k, n - k); ++i) c = c * (n - i + 1) / i;
  return c;
}

// Moves over `units` units of a list whose budget key is `key`, as attacker_move_count() counts.
double moves_over(const std::vector<int>& key, int units) {
  double count = 0.0;
  for (std::size_t s = 0; s < key.size() && static_cast<int>(s) <= units; ++s) {
    const int strong = static_cast<int>(s);
    const int normal = std::min(key[s], units - strong);
    for (int j = 0; j <= normal; ++j) count += choose(units, strong) * choose(units - strong, j);
  }
  return count;
}

// Whether edge e lies in a cut of at most `most` edges that the scores reward.
bool in_small_cut(const Graph& graph, const std::vector<int>& degree, int e, int most) {
  const Edge& edge = graph.edge(e);
  if (degree[static_cast<std::size_t>(edge.u)] <= most ||
      degree[static_cast<std::size_t>(edge.v)] <= most)
    return true;
  if (graph.mask_width() <= kMaxMaskBits) return !graph.connected(graph.all_edges_mask() & ~bit(e));
  EdgeSet rest = graph.all_edges();
  rest.reset(e);
  return !graph.connected(rest);
}

// The most units one move can jam within the key.
int most_units(const std::vector<int>& key) {
  int most = 0;
  for (std::size_t s = 0; s < key.size(); ++s) most = std::max(most, static_cast<int>(s) + key[s]);
  return most;
}

// The attacker's payoff of each move at the decision's stage against the defender's best reply
// there (what greedy values it at), from X[k] and both players' energy.
std::vector<double> one_stage_values(const Snapshot& snapshot, const AttackerMoveList& all) {
  const JamGame game(snapshot, std::make_shared<const AttackerMoveList>());
  const double spent_d = snapshot.spent[static_cast<std::size_t>(index(Role::defender))];
  std::vector<double> value(all.size(), 0.0);
  std::vector<Mask> replies;
  State next;
  for (std::size_t i = 0; i < all.size(); ++i) {
    game.defender_moves(snapshot.k, spent_d, all[i].action, replies);
    double worst = std::numeric_limits<double>::infinity();
    for (const Mask r : replies)
      worst = std::min(worst, game.stage(snapshot.x, all[i].action, r, next).attacker_payoff);
    value[i] = worst;
  }
  return value;
}

// The `wanted` best moves of `all` (indices, ascending): the empty move, then in turns the best
// not yet taken of each cost, cheapest cost first. A stage affords only the moves up to some
// cost, so each cost keeps its best moves whatever a stage can afford. Within a cost, moves rank
// by their one-stage value, ties to the earlier move of the list.
std::vector<std::size_t> best_moves(const Snapshot& snapshot, const AttackerMoveList& all,
                                    double wanted) {
  const std::vector<double> value = one_stage_values(snapshot, all);
  std::vector<std::size_t> by_value(all.size());
  std::iota(by_value.begin(), by_value.end(), std::size_t{0});
  std::stable_sort(by_value.begin(), by_value.end(),
                   [&](std::size_t a, std::size_t b) { return value[a] > value[b]; });
  // Each move's turn: its rank among the moves of its cost.
  std::map<double, std::size_t> taken;
  std::vector<std::pair<std::size_t, std::size_t>> turn;  // (rank in its cost, index)
  for (const std::size_t i : by_value) turn.push_back({taken[all[i].cost]++, i});
  std::stable_sort(turn.begin(), turn.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return all[a.second].cost < all[b.second].cost;
  });
  std::vector<std::size_t> pick;
  for (const auto& [rank, i] : turn) {
    if (static_cast<double>(pick.size()) >= wanted) break;
    pick.push_back(i);
  }
  // The empty move (first in the list, the only one of cost 0) is taken in the first turn.
  std::sort(pick.begin(), pick.end());
  return pick;
}

}  // namespace

std::vector<double> attack_unit_scores(const Snapshot& snapshot) {
  const GameSpec& g = *snapshot.spec;
  const Graph& graph = g.graph;
  const int most = most_units(attacker_move_key(g, JamGame::attacker_budget(snapshot)));
  std::vector<int> degree(static_cast<std::size_t>(graph.agents()), 0);
  for (const Edge& e : graph.edges()) {
    ++degree[static_cast<std::size_t>(e.u)];
    ++degree[static_cast<std::size_t>(e.v)];
  }
  // A local view's held edges are no one's to jam: only the masked ones are units.
  std::vector<double> edge_score(static_cast<std::size_t>(graph.mask_width()), 0.0);
  for (int e = 0; e < graph.mask_width(); ++e) {
    const Edge& edge = graph.edge(e);
    const double spread = (snapshot.x.row(edge.u) - snapshot.x.row(edge.v)).squaredNorm();
    const double cut = in_small_cut(graph, degree, e, most) ? 2.0 : 1.0;
    edge_score[static_cast<std::size_t>(e)] = graph.weight(e) * spread * cut;
  }
  if (g.mode == AttackMode::edge) return edge_score;
  // A local view masks every edge at the agents it may attack, and numbers those agents first.
  std::vector<double> agent_score(static_cast<std::size_t>(graph.agents()), 0.0);
  for (std::size_t e = 0; e < edge_score.size(); ++e) {
    agent_score[static_cast<std::size_t>(graph.edge(static_cast<int>(e)).u)] += edge_score[e];
    agent_score[static_cast<std::size_t>(graph.edge(static_cast<int>(e)).v)] += edge_score[e];
  }
  agent_score.resize(static_cast<std::size_t>(graph.node_mask_width()));
  return agent_score;
}

std::vector<int> best_attack_units(const Snapshot& snapshot, std::uint64_t moves) {
  const double wanted = static_cast<double>(std::max<std::uint64_t>(moves, 1));
  const std::vector<int> key =
      attacker_move_key(*snapshot.spec, JamGame::attacker_budget(snapshot));
  const std::vector<double> score = attack_unit_scores(snapshot);
  const int units = static_cast<int>(score.size());
  // The best-scoring units first, ties by index.
  std::vector<int> order(static_cast<std::size_t>(units));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return score[static_cast<std::size_t>(a)] > score[static_cast<std::size_t>(b)];
  });
  // Up to `moves` units (each may be the best move of its cost alone), fewer when the moves
  // over them would be many times the budget.
  int used = 0;
  while (used < units && used < static_cast<int>(std::min(wanted, 1e9)) &&
         moves_over(key, used + 1) <= kListedPerMove * wanted)
    ++used;
  used = std::max(used, std::min(units, 1));
  order.resize(static_cast<std::size_t>(used));
  return order;
}

std::shared_ptr<const AttackerMoveList> restricted_attacker_moves(const Snapshot& snapshot,
                                                                  std::uint64_t moves,
                                                                  bool always) {
  const double wanted = static_cast<double>(std::max<std::uint64_t>(moves, 1));
  if (!always && attacker_move_count(snapshot) <= wanted) return nullptr;
  const GameSpec& g = *snapshot.spec;
  const std::vector<int> key = attacker_move_key(g, JamGame::attacker_budget(snapshot));
  Mask universe = 0;
  for (const int unit : best_attack_units(snapshot, moves)) universe |= bit(unit);
  const AttackerMoveList all = attacker_moves_within(g, key, universe);
  const std::vector<std::size_t> pick = best_moves(snapshot, all, wanted);
  auto out = std::make_shared<AttackerMoveList>();
  for (const std::size_t i : pick) out->push_back(all[i]);
  return out;
}

}  // namespace jamsim
