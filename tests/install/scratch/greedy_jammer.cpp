// A custom strategy written outside jamsim: jam every edge it can afford, strongly where it can.
// It is checked against jamsim's own rolling-horizon planner on the same snapshot, to show that the
// installed model, game and planner are all usable from a project of one's own.
#include <cstdio>
#include <memory>

#include "players/search/rolling_horizon.hpp"
#include "players/snapshot.hpp"

namespace {

class GreedyJammer final : public jamsim::Strategy {
 public:
  const char* name() const override { return "greedy"; }
  jamsim::Plan decide(const jamsim::Snapshot& s, int steps) override {
    jamsim::Plan plan;
    const jamsim::GameSpec& g = s.game();
    double spent = s.spent[0];
    for (int i = 0; i < steps; ++i) {
      jamsim::Action a;
      const jamsim::Step k = s.k + i;
      for (int e = 0; e < g.graph.edge_count(); ++e) {
        jamsim::Action more = a;
        more.normal.set(e);
        if (g.player(jamsim::Role::attacker)
                .energy.affordable(spent, k, g.cost(jamsim::Role::attacker, more)))
          a = more;
      }
      spent += g.cost(jamsim::Role::attacker, a);
      plan.actions.push_back(a);
    }
    return plan;
  }
};

}  // namespace

int main() {
  auto spec = std::make_shared<jamsim::GameSpec>();
  spec->graph = jamsim::Graph(3, {{0, 1}, {1, 2}}, {0.25, 0.25});
  spec->link = jamsim::LinkModel::binary(spec->graph.edge_count());
  for (auto& p : spec->players)
    p = jamsim::PlayerSpec{jamsim::EnergyParams{2.0, 1.0}, jamsim::DecisionSchedule::periodic(1, 0),
                           2};
  jamsim::Snapshot s;
  s.who = jamsim::Role::attacker;
  s.x = jamsim::State(3, 1);
  s.x << 0.0, 1.0, 4.0;
  s.spec = spec;
  GreedyJammer greedy;
  const jamsim::Plan mine = greedy.decide(s, 1);
  const jamsim::Plan exact = jamsim::RollingHorizonPlanner(jamsim::PlannerOptions{}).plan(s, 1);
  std::printf("greedy jams %d edges; the planner's plan has %zu action(s) from %llu nodes\n",
              mine.actions.at(0).normal.count(), exact.actions.size(),
              static_cast<unsigned long long>(exact.nodes));
  return mine.actions.at(0).normal.none() || exact.actions.size() != 1 ? 1 : 0;
}
