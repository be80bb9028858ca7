// Valid scenarios load to exactly the values they spell out, and to the documented defaults where
// they are silent (docs/scenario.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"

namespace jamsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

const char* const kPaperCase1 = R"(name: paper-case-1
description: "three agents on a path"
steps: 150
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
  link: {model: binary}
  dynamics: consensus
utility: {a: 1, b: 0.5}
attacker:
  mode: edge
  strategy: rolling-horizon
  energy: {kappa: 1.5, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 3
  period: 1
  offset: 0
defender:
  strategy: rolling-horizon
  energy: {kappa: 0.5, rho: 0.5}
  cost: {recover: 1}
  horizon: 2
  period: 2
planner: {node_limit: 1000, threads: 2}
summary: {window: 12, cluster_tol: 1e-6}
)";

TEST(ScenarioLoader, PaperCase1) {
  const Scenario s = parse_scenario(kPaperCase1, "test.yaml");
  EXPECT_EQ(s.name, "paper-case-1");
  EXPECT_EQ(s.description, "three agents on a path");
  EXPECT_EQ(s.path, "test.yaml");
  EXPECT_EQ(s.text, kPaperCase1);
  EXPECT_EQ(s.steps, 150);
  EXPECT_THAT(s.agent_names, IsEmpty());
  ASSERT_EQ(s.x0.rows(), 3);
  ASSERT_EQ(s.x0.cols(), 1);
  EXPECT_EQ(s.x0(0, 0), 1.0);
  EXPECT_EQ(s.x0(1, 0), 2.0);
  EXPECT_EQ(s.x0(2, 0), 4.0);

  ASSERT_NE(s.game, nullptr);
  const GameSpec& g = *s.game;
  EXPECT_EQ(g.graph.agents(), 3);
  ASSERT_EQ(g.graph.edge_count(), 2);
  EXPECT_EQ(g.graph.edge(0).u, 0);
  EXPECT_EQ(g.graph.edge(0).v, 1);
  EXPECT_EQ(g.graph.edge(1).u, 1);
  EXPECT_EQ(g.graph.edge(1).v, 2);
  EXPECT_THAT(g.graph.weights(), ElementsAre(0.25, 0.25));
  EXPECT_EQ(g.link.kind(), LinkModel::Kind::binary);
  EXPECT_EQ(g.link.edges(), 2);
  EXPECT_EQ(g.a, 1.0);
  EXPECT_EQ(g.b, 0.5);
  EXPECT_EQ(g.mode, AttackMode::edge);
  EXPECT_EQ(g.cost_normal, 1.0);
  EXPECT_EQ(g.cost_strong, 2.0);
  EXPECT_EQ(g.cost_recover, 1.0);

  const PlayerSpec& a = g.player(Role::attacker);
  EXPECT_EQ(a.energy.kappa, 1.5);
  EXPECT_EQ(a.energy.rho, 1.5);
  EXPECT_EQ(a.horizon, 3);
  EXPECT_EQ(a.schedule.kind(), DecisionSchedule::Kind::periodic);
  EXPECT_EQ(a.schedule.period(), 1);
  EXPECT_EQ(a.schedule.offset(), 0);
  const PlayerSpec& d = g.player(Role::defender);
  EXPECT_EQ(d.energy.kappa, 0.5);
  EXPECT_EQ(d.energy.rho, 0.5);
  EXPECT_EQ(d.horizon, 2);
  EXPECT_EQ(d.schedule.period(), 2);
  EXPECT_TRUE(d.schedule.due(4));
  EXPECT_FALSE(d.schedule.due(3));

  EXPECT_EQ(s.attacker.strategy, strategies().find("rolling-horizon"));
  EXPECT_EQ(s.defender.strategy, strategies().find("rolling-horizon"));
  EXPECT_THAT(s.attacker.script, IsEmpty());
  EXPECT_EQ(s.planner.node_limit, 1000u);
  EXPECT_EQ(s.planner.threads, 2);
  EXPECT_EQ(s.summary.window, 12);
  EXPECT_EQ(s.summary.cluster_tol, 1e-6);
  EXPECT_THAT(s.warnings, IsEmpty());
}

TEST(ScenarioLoader, EachPlayersPlannerOverridesTheTopLevelOne) {
  const Scenario s = parse_scenario(R"(name: approximate
steps: 5
network: {agents: 3, edges: [[0, 1], [1, 2]], weights: 0.25, x0: [1, 2, 4]}
attacker:
  strategy: rolling-horizon
  horizon: 3
  energy: {kappa: 1, rho: 1}
  cost: {normal: 1, strong: 2}
  planner: {method: restricted, moves: 16}
defender:
  strategy: rolling-horizon
  horizon: 2
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  planner: {method: greedy, node_limit: 500}
planner: {node_limit: 1000, threads: 2}
)",
                                    "test.yaml");
  EXPECT_EQ(s.attacker.planner.method, PlannerMethod::restricted);
  EXPECT_EQ(s.attacker.planner.moves, 16u);
  EXPECT_EQ(s.attacker.planner.node_limit, 1000u);
  EXPECT_EQ(s.attacker.planner.threads, 2);
  EXPECT_EQ(s.defender.planner.method, PlannerMethod::greedy);
  EXPECT_EQ(s.defender.planner.node_limit, 500u);
  EXPECT_EQ(s.planner.method, PlannerMethod::exact);
}

TEST(ScenarioLoader, TopLevelMovesServeAnExternalPlayersFallbackPlanner) {
  const Scenario s = parse_scenario(R"(name: fallback
steps: 5
network: {agents: 3, edges: [[0, 1], [1, 2]], weights: 0.25, x0: [1, 2, 4]}
attacker:
  strategy: external
  endpoint: "unix:/tmp/a.sock"
  fallback: rolling-horizon
  horizon: 2
  energy: {kappa: 1, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
planner: {method: restricted, moves: 4}
)",
                                    "test.yaml");
  EXPECT_EQ(s.attacker.planner.method, PlannerMethod::restricted);
  EXPECT_EQ(s.attacker.planner.moves, 4u);
}

TEST(ScenarioLoader, DefaultsWhereSilent) {
  const Scenario s = parse_scenario(R"(name: quiet
steps: 5
network:
  agents: 2
  edges: [[0, 1]]
  weights: [0.5e-1]
  x0: [0, 1]
attacker: {strategy: none}
defender: {strategy: none}
)",
                                    "test.yaml");
  EXPECT_EQ(s.description, "");
  const GameSpec& g = *s.game;
  EXPECT_EQ(g.link.kind(), LinkModel::Kind::binary);
  EXPECT_THAT(g.graph.weights(), ElementsAre(0.05));
  EXPECT_EQ(g.a, 1.0);
  EXPECT_EQ(g.b, 0.0);
  EXPECT_EQ(g.mode, AttackMode::edge);
  EXPECT_EQ(g.cost_normal, 1.0);
  EXPECT_EQ(g.cost_strong, 2.0);
  EXPECT_EQ(g.cost_recover, 1.0);
  for (const Role r : {Role::attacker, Role::defender}) {
    EXPECT_EQ(g.player(r).energy.kappa, 1.0);
    EXPECT_EQ(g.player(r).energy.rho, 1.0);
    EXPECT_EQ(g.player(r).horizon, 1);
    EXPECT_EQ(g.player(r).schedule.kind(), DecisionSchedule::Kind::never);
    EXPECT_EQ(s.player(r).strategy, strategies().find("none"));
  }
  EXPECT_EQ(s.planner.node_limit, 20'000'000u);
  EXPECT_EQ(s.planner.threads, 1);
  EXPECT_EQ(s.planner.method, PlannerMethod::exact);
  EXPECT_EQ(s.attacker.planner.method, PlannerMethod::exact);
  EXPECT_EQ(s.summary.window, 0);
  EXPECT_LT(s.summary.cluster_tol, 0.0);
  EXPECT_THAT(s.warnings, IsEmpty());
}

TEST(ScenarioLoader, NamedAgentsAndPerEdgeWeights) {
  const Scenario s = parse_scenario(R"(name: named
steps: 3
network:
  agents: [alpha, beta, gamma, delta]
  edges: [[alpha, beta], [gamma, beta], [3, alpha]]
  weights: [0.1, 0.2, 0.3]
  x0: [1, 2, 3, 4]
attacker: {strategy: none}
defender: {strategy: none}
)",
                                    "test.yaml");
  EXPECT_THAT(s.agent_names, ElementsAre("alpha", "beta", "gamma", "delta"));
  const Graph& g = s.game->graph;
  ASSERT_EQ(g.edge_count(), 3);
  EXPECT_EQ(g.edge(0).u, 0);
  EXPECT_EQ(g.edge(0).v, 1);
  EXPECT_EQ(g.edge(1).u, 2);
  EXPECT_EQ(g.edge(1).v, 1);
  EXPECT_EQ(g.edge(2).u, 3);
  EXPECT_EQ(g.edge(2).v, 0);
  EXPECT_THAT(g.weights(), ElementsAre(0.1, 0.2, 0.3));
}

TEST(ScenarioLoader, TwoDimensionalStates) {
  const Scenario s = parse_scenario(R"(name: plane
steps: 3
network:
  agents: 3
  edges: [[0, 1], [1, 2], [2, 0]]
  weights: 0.2
  x0:
    - [0, 0]
    - [1.5, -2]
    - [3, 1e2]
attacker: {strategy: none}
defender: {strategy: none}
)",
                                    "test.yaml");
  ASSERT_EQ(s.x0.rows(), 3);
  ASSERT_EQ(s.x0.cols(), 2);
  EXPECT_EQ(s.x0(1, 0), 1.5);
  EXPECT_EQ(s.x0(1, 1), -2.0);
  EXPECT_EQ(s.x0(2, 1), 100.0);
}

TEST(ScenarioLoader, EdgeModeScriptSortedByStep) {
  const Scenario s = parse_scenario(R"(name: scripted
steps: 10
network: {agents: 3, edges: [[0, 1], [1, 2]], weights: 0.25, x0: [1, 2, 4]}
attacker:
  strategy: scripted
  energy: {kappa: 3, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 5, normal: [1]}
    - {k: 2, normal: [0], strong: [1]}
defender:
  strategy: scripted
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  script:
    - {k: 2, recover: [0]}
    - {k: 3}
)",
                                    "test.yaml");
  EXPECT_EQ(s.attacker.strategy, strategies().find("scripted"));
  ASSERT_EQ(s.attacker.script.size(), 2u);
  EXPECT_EQ(s.attacker.script[0].first, 2);
  EXPECT_EQ(s.attacker.script[0].second.normal.to_mask(), Mask{0b01});
  EXPECT_EQ(s.attacker.script[0].second.strong.to_mask(), Mask{0b10});
  EXPECT_EQ(s.attacker.script[1].first, 5);
  EXPECT_EQ(s.attacker.script[1].second.normal.to_mask(), Mask{0b10});
  EXPECT_EQ(s.attacker.script[1].second.strong.to_mask(), Mask{0});
  ASSERT_EQ(s.defender.script.size(), 2u);
  EXPECT_EQ(s.defender.script[0].second.recover.to_mask(), Mask{0b01});
  EXPECT_TRUE(s.defender.script[1].second.empty());
  // Scripted players decide every step with a one-step horizon unless told otherwise.
  const PlayerSpec& a = s.game->player(Role::attacker);
  EXPECT_EQ(a.horizon, 1);
  EXPECT_EQ(a.schedule.kind(), DecisionSchedule::Kind::periodic);
  EXPECT_EQ(a.schedule.period(), 1);
}

TEST(ScenarioLoader, NodeModeScript) {
  const Scenario s = parse_scenario(R"(name: nodes
steps: 10
network:
  agents: [a, b, c, d]
  edges: [[a, b], [b, c], [c, d], [d, a]]
  weights: 0.1
  x0: [1, 2, 3, 4]
attacker:
  mode: node
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 3}
  script:
    - {k: 0, normal: [a], strong: [2]}
defender: {strategy: none}
)",
                                    "test.yaml");
  EXPECT_EQ(s.game->mode, AttackMode::node);
  ASSERT_EQ(s.attacker.script.size(), 1u);
  const Action& act = s.attacker.script[0].second;
  EXPECT_EQ(act.normal_nodes.to_mask(), Mask{0b0001});
  EXPECT_EQ(act.strong_nodes.to_mask(), Mask{0b0100});
  // Node c (2) jams edges 1 (b-c) and 2 (c-d) strongly; node a (0) the rest of its edges: 0, 3.
  EXPECT_EQ(act.strong.to_mask(), Mask{0b0110});
  EXPECT_EQ(act.normal.to_mask(), Mask{0b1001});
  EXPECT_EQ(s.game->attacker_cost(act), 4.0);
}

TEST(ScenarioLoader, SinrLinkModel) {
  const Scenario s = parse_scenario(R"(name: radio
steps: 4
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [0, 1, 2]
  link:
    model: sinr
    noise: 1
    tx_power: 1
    boost_power: 4
    jam_normal: 2
    jam_strong: 10
    threshold: 0.3
    gains: [1, 2]
    jam_gains: [1, 0.5]
attacker: {strategy: none}
defender: {strategy: none}
)",
                                    "test.yaml");
  const LinkModel& link = s.game->link;
  EXPECT_EQ(link.kind(), LinkModel::Kind::sinr);
  EXPECT_EQ(link.edges(), 2);
  const SinrParams& p = link.sinr_params();
  EXPECT_EQ(p.noise, 1.0);
  EXPECT_EQ(p.tx_power, 1.0);
  EXPECT_EQ(p.boost_power, 4.0);
  EXPECT_EQ(p.jam_normal, 2.0);
  EXPECT_EQ(p.jam_strong, 10.0);
  EXPECT_EQ(p.threshold, 0.3);
  EXPECT_THAT(p.gains, ElementsAre(1.0, 2.0));
  EXPECT_THAT(p.jam_gains, ElementsAre(1.0, 0.5));
  // Edge 0 normally jammed: 1 / (1 + 2) = 0.33 >= 0.3, so still up.
  EXPECT_TRUE(link.is_up(0, JamLevel::normal, false));
  EXPECT_FALSE(link.is_up(0, JamLevel::strong, false));
}

TEST(ScenarioLoader, SinrDefaultsAreSinrParamsDefaults) {
  const Scenario s = parse_scenario(R"(name: radio
steps: 4
network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [0, 1], link: {model: sinr}}
attacker: {strategy: none}
defender: {strategy: none}
)",
                                    "test.yaml");
  const SinrParams& p = s.game->link.sinr_params();
  const SinrParams defaults;
  EXPECT_EQ(p.noise, defaults.noise);
  EXPECT_EQ(p.boost_power, defaults.boost_power);
  EXPECT_EQ(p.jam_strong, defaults.jam_strong);
  EXPECT_EQ(p.threshold, defaults.threshold);
  EXPECT_THAT(p.gains, IsEmpty());
}

TEST(ScenarioLoader, ExplicitScheduleAndOffset) {
  const Scenario s = parse_scenario(R"(name: sched
steps: 20
network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [0, 1]}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 3
  schedule: [0, 2, 5, 6]
defender:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {recover: 1}
  horizon: 2
  period: 2
  offset: 1
)",
                                    "test.yaml");
  const PlayerSpec& a = s.game->player(Role::attacker);
  EXPECT_EQ(a.schedule.kind(), DecisionSchedule::Kind::explicit_steps);
  EXPECT_THAT(a.schedule.steps(), ElementsAre(0, 2, 5, 6));
  EXPECT_EQ(a.horizon, 3);
  const PlayerSpec& d = s.game->player(Role::defender);
  EXPECT_EQ(d.schedule.period(), 2);
  EXPECT_EQ(d.schedule.offset(), 1);
  EXPECT_FALSE(d.schedule.due(0));
  EXPECT_TRUE(d.schedule.due(3));
}

TEST(ScenarioLoader, ScriptWithinExplicitSchedule) {
  // The last decision at 4 with horizon 2 commits steps 4 and 5; step 5 is still applied.
  const Scenario s = parse_scenario(R"(name: sched
steps: 20
network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [0, 1]}
attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  schedule: [2, 4]
  script:
    - {k: 2, normal: [0]}
    - {k: 5, strong: [0]}
defender: {strategy: none}
)",
                                    "test.yaml");
  ASSERT_EQ(s.attacker.script.size(), 2u);
  EXPECT_EQ(s.attacker.script[1].first, 5);
}

TEST(ScenarioLoader, Warnings) {
  const Scenario s = parse_scenario(R"(name: odd
steps: 5
network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [0, 1]}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 0.5, rho: 1}
  cost: {normal: 2, strong: 2}
  horizon: 1
defender:
  strategy: rolling-horizon
  energy: {kappa: 0.2, rho: 0.3}
  cost: {recover: 1}
  horizon: 1
)",
                                    "test.yaml");
  EXPECT_THAT(s.warnings,
              ElementsAre("attacker.energy: kappa < rho (the paper asks kappa >= rho)",
                          HasSubstr("attacker.cost: strong <= normal"),
                          "defender.energy: kappa < rho (the paper asks kappa >= rho)"));
}

TEST(ScenarioLoader, ExternalStrategyIsAccepted) {
  const Scenario s = parse_scenario(R"(name: remote
steps: 5
network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [0, 1]}
attacker:
  strategy: external
  endpoint: "tcp://127.0.0.1:5555"
  join_timeout: 10
  reply_timeout: 2.5
  on_error: abort
  fallback: rolling-horizon
  horizon: 2
  energy: {kappa: 1, rho: 1}
  cost: {normal: 1, strong: 2}
defender:
  strategy: external
  endpoint: "unix:/tmp/defender.sock"
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
)",
                                    "test.yaml");
  EXPECT_EQ(s.attacker.strategy, strategies().find("external"));
  EXPECT_EQ(s.defender.strategy, strategies().find("external"));
  EXPECT_EQ(s.game->player(Role::attacker).horizon, 2);
  EXPECT_EQ(s.game->player(Role::defender).horizon, 1);
}

TEST(ScenarioLoader, ExternalPeerSettingsAreStored) {
  const Scenario s = parse_scenario(R"(name: remote
steps: 5
network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [0, 1]
  dynamics: external
  endpoint: "tcp://127.0.0.1:7000"
  join_timeout: 3
  reply_timeout: 0.5
  on_error: abort
attacker:
  strategy: external
  endpoint: "unix:/tmp/attacker.sock"
  join_timeout: 4
  reply_timeout: 1.5
  fallback: rolling-horizon
  horizon: 2
  energy: {kappa: 1, rho: 1}
  cost: {normal: 1, strong: 2}
defender:
  strategy: external
  endpoint: "tcp://127.0.0.1:7000"
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
)",
                                    "test.yaml");
  EXPECT_EQ(s.dynamics, Scenario::Dynamics::external);
  EXPECT_EQ(s.swarm_peer.endpoint, "tcp://127.0.0.1:7000");
  EXPECT_EQ(s.swarm_peer.join_timeout, 3.0);
  EXPECT_EQ(s.swarm_peer.reply_timeout, 0.5);
  EXPECT_EQ(s.swarm_peer.on_error, ExternalPeerConfig::OnError::abort);
  EXPECT_EQ(s.attacker.external.endpoint, "unix:/tmp/attacker.sock");
  EXPECT_EQ(s.attacker.external.join_timeout, 4.0);
  EXPECT_EQ(s.attacker.external.reply_timeout, 1.5);
  EXPECT_EQ(s.attacker.external.on_error, ExternalPeerConfig::OnError::fallback)
      << "a fallback without on_error is the fallback policy";
  EXPECT_EQ(s.attacker.external.fallback, ExternalPeerConfig::Fallback::rolling_horizon);
  // The defaults.
  EXPECT_EQ(s.defender.external.join_timeout, 10.0);
  EXPECT_EQ(s.defender.external.reply_timeout, 5.0);
  EXPECT_EQ(s.defender.external.on_error, ExternalPeerConfig::OnError::abort);
  EXPECT_EQ(s.defender.external.fallback, ExternalPeerConfig::Fallback::none);
  EXPECT_THAT(s.warnings, IsEmpty());
}

TEST(ScenarioLoader, ExplicitAbortWinsOverAFallbackWithAWarning) {
  const Scenario s = parse_scenario(R"(name: remote
steps: 5
network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [0, 1]}
attacker:
  strategy: external
  endpoint: "unix:/tmp/a.sock"
  on_error: abort
  fallback: none
  energy: {kappa: 1, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
                                    "test.yaml");
  EXPECT_EQ(s.attacker.external.on_error, ExternalPeerConfig::OnError::abort);
  EXPECT_THAT(s.warnings, ElementsAre(HasSubstr("attacker.fallback: ignored: on_error: abort")));
  EXPECT_EQ(s.dynamics, Scenario::Dynamics::consensus);
}

TEST(ScenarioLoader, LoadsFromFile) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "jamsim_test_scenario_loader.yaml";
  {
    std::ofstream out(file, std::ios::binary);
    out << kPaperCase1;
  }
  const Scenario s = load_scenario(file.string());
  EXPECT_EQ(s.name, "paper-case-1");
  EXPECT_EQ(s.path, file.string());
  EXPECT_EQ(s.text, kPaperCase1);
  std::filesystem::remove(file);
}

TEST(ScenarioLoader, UnreadableFile) {
  try {
    load_scenario("/nonexistent/dir/scenario.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/scenario.yaml");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key(), "");
    EXPECT_THAT(e.what(), HasSubstr("cannot read file: "));
  }
}

}  // namespace
}  // namespace jamsim
