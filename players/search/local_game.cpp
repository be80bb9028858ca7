#include "players/search/local_game.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <utility>

#include "players/error.hpp"

namespace jamsim {
namespace {

// The set `from` renamed by `to` (to[e] is e's new index), in a set of the same size.
EdgeSet renamed(const EdgeSet& from, const std::vector<int>& to) {
  EdgeSet out(from.size());
  from.for_each([&](int e) { out.set(to[static_cast<std::size_t>(e)]); });
  return out;
}

Action renamed(const Action& a, const std::vector<int>& to) {
  return {renamed(a.normal, to), renamed(a.strong, to), renamed(a.recover, to), a.normal_nodes,
          a.strong_nodes};
}

// The decision's edges the view must mask: those of the opponent's known moves.
EdgeSet known_edges(const Snapshot& s) {
  EdgeSet known(s.spec->graph.edge_count());
  auto add = [&](const Action& a) {
    known |= a.normal;
    known |= a.strong;
    known |= a.recover;
  };
  for (const auto& [k, a] : s.opponent_commitments) add(a);
  if (s.attacker_now) add(*s.attacker_now);
  return known;
}

// The view's order of the decision's edges: the masked ones ascending, then the held ones
// ascending; `masked` is how many come first.
std::vector<int> view_order(const Snapshot& s, const std::vector<int>& units, int& masked) {
  const int m = s.spec->graph.edge_count();
  EdgeSet in_view = known_edges(s);
  if (in_view.count() > kMaxMaskBits)
    throw Error(std::string(to_string(s.who)) + " decision at k=" + std::to_string(s.k) +
                    ": the opponent's known moves use " + std::to_string(in_view.count()) +
                    " edges, more than the 64 a local view of the graph can mask",
                ErrorKind::run_failed);
  for (const int e : units) {
    if (in_view.count() >= kMaxMaskBits) break;
    in_view.set(e);
  }
  masked = in_view.count();
  std::vector<int> order = in_view.to_list();
  for (int e = 0; e < m; ++e)
    if (!in_view.test(e)) order.push_back(e);
  return order;
}

}  // namespace

LocalView local_view(const Snapshot& s, const std::vector<int>& units) {
  const GameSpec& g = *s.spec;
  int masked = 0;
  LocalView view;
  view.global = view_order(s, units, masked);
  std::vector<int> local(view.global.size());
  std::vector<Edge> edges;
  std::vector<double> weights;
  for (std::size_t i = 0; i < view.global.size(); ++i) {
    const int e = view.global[i];
    local[static_cast<std::size_t>(e)] = static_cast<int>(i);
    edges.push_back(g.graph.edge(e));
    weights.push_back(g.graph.weight(e));
  }
  auto spec = std::make_shared<GameSpec>(g);
  spec->graph = Graph(g.graph.agents(), std::move(edges), std::move(weights));
  spec->graph.narrow_masks(masked);
  // The link model's masks hold the masked edges only, each with its own edge's physics.
  spec->link = LinkModel::tabulated(g.link.kind(), masked, [&](int e, JamLevel level, bool boost) {
    return g.link.is_up(view.global[static_cast<std::size_t>(e)], level, boost);
  });
  view.snapshot = s;
  view.snapshot.spec = std::move(spec);
  for (auto& [k, a] : view.snapshot.opponent_commitments) a = renamed(a, local);
  if (view.snapshot.attacker_now) view.snapshot.attacker_now = renamed(*s.attacker_now, local);
  return view;
}

Plan to_decision_edges(Plan plan, const LocalView& view) {
  for (Action& a : plan.actions) a = renamed(a, view.global);
  for (Action& a : plan.expected_opponent) a = renamed(a, view.global);
  return plan;
}

}  // namespace jamsim
