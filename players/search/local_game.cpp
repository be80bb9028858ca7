#include "players/search/local_game.hpp"

#include <memory>
#include <numeric>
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

Action renamed(const Action& a, const std::vector<int>& edges, const std::vector<int>& agents) {
  return {renamed(a.normal, edges), renamed(a.strong, edges), renamed(a.recover, edges),
          renamed(a.normal_nodes, agents), renamed(a.strong_nodes, agents)};
}

// What the view must hold: the units it masks, as the decision's edges and agents.
struct Masked {
  EdgeSet edges;
  EdgeSet agents;
};

[[noreturn]] void too_many(const Snapshot& s, int count, const char* what) {
  throw Error(std::string(to_string(s.who)) + " decision at k=" + std::to_string(s.k) +
                  ": the opponent's known moves use " + std::to_string(count) + " " + what +
                  ", more than the 64 a local view of the graph can mask",
              ErrorKind::run_failed);
}

// The opponent's known moves (edges, and in node mode their agents and every edge at them), then
// the units in their order while they fit.
Masked masked_units(const Snapshot& s, const std::vector<int>& units) {
  const Graph& graph = s.spec->graph;
  const bool nodes = s.spec->mode == AttackMode::node;
  Masked in{EdgeSet(graph.edge_count()), EdgeSet(graph.agents())};
  auto add_agent = [&](int v) {
    in.agents.set(v);
    in.edges |= graph.incident(v);
  };
  auto add_known = [&](const Action& a) {
    in.edges |= a.normal;
    in.edges |= a.strong;
    in.edges |= a.recover;
    if (nodes) {
      a.normal_nodes.for_each(add_agent);
      a.strong_nodes.for_each(add_agent);
    }
  };
  for (const auto& [k, a] : s.opponent_commitments) add_known(a);
  if (s.attacker_now) add_known(*s.attacker_now);
  if (in.edges.count() > kMaxMaskBits) too_many(s, in.edges.count(), "edges");
  if (in.agents.count() > kMaxMaskBits) too_many(s, in.agents.count(), "agents");
  for (const int u : units) {
    if (!nodes) {
      if (in.edges.count() >= kMaxMaskBits) break;
      in.edges.set(u);
    } else if (in.agents.count() < kMaxMaskBits &&
               (in.edges | graph.incident(u)).count() <= kMaxMaskBits) {
      add_agent(u);
    }
  }
  return in;
}

// The view's order of `size` units: the members of `first` ascending, then the rest ascending.
std::vector<int> order_of(const EdgeSet& first, int size) {
  std::vector<int> order = first.to_list();
  for (int i = 0; i < size; ++i)
    if (!first.test(i)) order.push_back(i);
  return order;
}

std::vector<int> inverse(const std::vector<int>& order) {
  std::vector<int> out(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    out[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
  return out;
}

}  // namespace

LocalView local_view(const Snapshot& s, const std::vector<int>& units) {
  const GameSpec& g = *s.spec;
  const bool nodes = g.mode == AttackMode::node;
  const Masked in = masked_units(s, units);
  LocalView view;
  view.global = order_of(in.edges, g.graph.edge_count());
  view.global_agent.resize(static_cast<std::size_t>(g.graph.agents()));
  if (nodes)
    view.global_agent = order_of(in.agents, g.graph.agents());
  else
    std::iota(view.global_agent.begin(), view.global_agent.end(), 0);
  const std::vector<int> local = inverse(view.global);
  const std::vector<int> local_agent = inverse(view.global_agent);
  std::vector<Edge> edges;
  std::vector<double> weights;
  for (const int e : view.global) {
    const Edge& edge = g.graph.edge(e);
    edges.push_back({local_agent[static_cast<std::size_t>(edge.u)],
                     local_agent[static_cast<std::size_t>(edge.v)]});
    weights.push_back(g.graph.weight(e));
  }
  auto spec = std::make_shared<GameSpec>(g);
  spec->graph = Graph(g.graph.agents(), std::move(edges), std::move(weights));
  spec->graph.narrow_masks(in.edges.count());
  if (nodes) spec->graph.narrow_node_masks(in.agents.count());
  // The link model's masks hold the masked edges only, each with its own edge's physics.
  spec->link =
      LinkModel::tabulated(g.link.kind(), in.edges.count(), [&](int e, JamLevel level, bool boost) {
        return g.link.is_up(view.global[static_cast<std::size_t>(e)], level, boost);
      });
  view.snapshot = s;
  view.snapshot.spec = std::move(spec);
  if (nodes)
    for (std::size_t i = 0; i < view.global_agent.size(); ++i)
      view.snapshot.x.row(static_cast<Eigen::Index>(i)) =
          s.x.row(static_cast<Eigen::Index>(view.global_agent[i]));
  for (auto& [k, a] : view.snapshot.opponent_commitments) a = renamed(a, local, local_agent);
  if (view.snapshot.attacker_now)
    view.snapshot.attacker_now = renamed(*s.attacker_now, local, local_agent);
  return view;
}

Plan to_decision_edges(Plan plan, const LocalView& view) {
  for (Action& a : plan.actions) a = renamed(a, view.global, view.global_agent);
  for (Action& a : plan.expected_opponent) a = renamed(a, view.global, view.global_agent);
  return plan;
}

}  // namespace jamsim
