// Malformed scenarios are refused with the key path, the line and a message that says what is
// wrong. Each case is a whole scenario, so the line numbers can be checked by eye.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <iostream>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

struct ErrorCase {
  std::string name;    // test name suffix
  std::string yaml;    // the whole scenario
  std::string key;     // expected key path ("" for the file as a whole)
  int line;            // expected 1-based line (0: the file as a whole)
  std::string phrase;  // expected part of the message
};

void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << c.name;
}

// Lines 1-2 and line 3 of most cases below.
const std::string kTop = "name: t\nsteps: 10\n";
const std::string kNet =
    "network: {agents: 3, edges: [[0, 1], [1, 2]], weights: 0.25, x0: [1, 2, 4]}\n";
const std::string kIdle = "attacker: {strategy: none}\ndefender: {strategy: none}\n";
// An attacker that plans, on one line, up to its planner map's value.
const std::string kPlanningAttacker =
    "attacker: {strategy: rolling-horizon, horizon: 2, energy: {kappa: 1, rho: 1}, "
    "cost: {normal: 1, strong: 2}, planner: ";

// A path over `agents` agents, for the exact planner's 64-bit mask limits.
std::string path_network(int agents) {
  std::string edges;
  std::string x0;
  for (int i = 0; i < agents; ++i) {
    if (i + 1 < agents)
      edges += (i > 0 ? ", [" : "[") + std::to_string(i) + ", " + std::to_string(i + 1) + "]";
    x0 += (i > 0 ? ", " : "") + std::to_string(i);
  }
  return "network:\n  agents: " + std::to_string(agents) + "\n  edges: [" + edges +
         "]\n  weights: 0.1\n  x0: [" + x0 + "]\n";
}

std::vector<ErrorCase> cases() {
  return {
      // ----- the document
      {"SyntaxError", "name: t\nsteps: 10\n  bad: 1\n", "", 3,
       "YAML syntax error: illegal map value"},
      {"EmptyDocument", "", "", 0, "the scenario is empty"},
      {"OnlyComments", "# nothing here\n", "", 0, "the scenario is empty"},
      {"TopLevelList", "- name\n- steps\n", "", 1, "the top level must be a map"},
      {"TwoDocuments", kTop + kNet + kIdle + "---\nname: u\n", "", 7, "one YAML document"},
      {"UnknownTopKeyWithSuggestion", "nmae: t\nsteps: 10\n" + kNet + kIdle, "nmae", 1,
       "unknown key (did you mean 'name'?)"},
      {"UnknownTopKeyListsKnownKeys", kTop + kNet + kIdle + "colour: blue\n", "colour", 6,
       "unknown key (expected one of: name, description, steps"},
      {"DuplicateKey", kTop + "steps: 11\n" + kNet + kIdle, "steps", 3,
       "duplicate key (first given at line 2)"},
      {"MissingName", "steps: 10\n" + kNet + kIdle, "name", 1, "required key is missing"},
      {"MissingDefender", kTop + kNet + "attacker: {strategy: none}\n", "defender", 1,
       "required key is missing"},
      {"EmptyName", "name: \"\"\nsteps: 10\n" + kNet + kIdle, "name", 1, "must not be empty"},
      {"DescriptionIsAMap", kTop + "description: {a: 1}\n" + kNet + kIdle, "description", 3,
       "expected a string, got a map"},

      // ----- steps
      {"StepsMissing", "name: t\n" + kNet + kIdle, "steps", 1, "required key is missing"},
      {"StepsFloat", "name: t\nsteps: 1.5\n" + kNet + kIdle, "steps", 2,
       "expected an integer, got 1.5"},
      {"StepsWord", "name: t\nsteps: ten\n" + kNet + kIdle, "steps", 2,
       "expected an integer, got the string 'ten'"},
      {"StepsQuoted", "name: t\nsteps: \"10\"\n" + kNet + kIdle, "steps", 2,
       "numbers are written without quotes"},
      {"StepsZero", "name: t\nsteps: 0\n" + kNet + kIdle, "steps", 2, "must be >= 1, got 0"},
      {"StepsEmpty", "name: t\nsteps:\n" + kNet + kIdle, "steps", 2,
       "expected an integer, got nothing"},

      // ----- network: agents and edges
      {"NetworkIsAList", kTop + "network: [1, 2]\n" + kIdle, "network", 3,
       "expected a map, got a list"},
      {"NetworkMissingX0",
       kTop + "network:\n  agents: 2\n  edges: [[0, 1]]\n  weights: 0.25\n" + kIdle, "network.x0",
       3, "required key is missing"},
      {"AgentsZero", kTop + R"(network:
  agents: 0
  edges: []
  weights: 0.25
  x0: []
)" + kIdle,
       "network.agents", 4, "must be >= 1"},
      {"AgentsMap", kTop + R"(network:
  agents: {a: 1}
  edges: []
  weights: 0.25
  x0: []
)" + kIdle,
       "network.agents", 4, "expected an agent count or a list of agent names, got a map"},
      {"DuplicateAgentName", kTop + R"(network:
  agents: [a, b, a]
  edges: [[a, b], [b, c]]
  weights: 0.25
  x0: [1, 2, 3]
)" + kIdle,
       "network.agents[2]", 4, "duplicate agent name 'a' (also network.agents[0])"},
      {"IntegerAgentName", kTop + R"(network:
  agents: [a, "7"]
  edges: [[a, 1]]
  weights: 0.25
  x0: [1, 2]
)" + kIdle,
       "network.agents[1]", 4, "agent names may not be numbers"},
      {"EdgeIndexOutOfRange", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 3]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[1][1]", 5, "agent index 3 is out of range: the network has 3 agents (0..2)"},
      {"EdgeUnknownName", kTop + R"(network:
  agents: [alice, bob, carol]
  edges: [[alice, bob], [bob, carl]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[1][1]", 5, "unknown agent 'carl' (did you mean 'carol'?)"},
      {"EdgeNameWithoutNames", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, two]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[1][1]", 5, "the agents were given as a count"},
      {"EdgeQuotedIndex", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, "2"]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[1][1]", 5, "numbers are written without quotes"},
      {"EdgeFractionalIndex", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 1.5]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[1][1]", 5, "expected an agent index (an integer) or name, got 1.5"},
      {"ComplexKey", kTop + kNet + kIdle + "? [a, b]\n: 1\n", "", 6, "keys must be plain strings"},
      {"SelfLoop", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [2, 2]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[1]", 5, "self-loop: agent 2 is linked to itself"},
      {"DuplicateEdgeReversed", kTop + R"(network:
  agents: 3
  edges:
    - [0, 1]
    - [1, 2]
    - [1, 0]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[2]", 8,
       "duplicate edge: agent 1 and agent 0 are already linked by network.edges[0]"},
      {"EdgeWithThreeEnds", kTop + R"(network:
  agents: 3
  edges: [[0, 1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges[0]", 5, "an edge is a list of two agents, got 3 items"},
      {"EdgesAMap", kTop + R"(network:
  agents: 3
  edges: {0: 1}
  weights: 0.25
  x0: [1, 2, 4]
)" + kIdle,
       "network.edges", 5, "expected a list, got a map"},
      {"Disconnected", kTop + R"(network:
  agents: [a, b, c, d]
  edges: [[a, b], [b, c]]
  weights: 0.25
  x0: [1, 2, 4, 8]
)" + kIdle,
       "network.edges", 5,
       "the graph is disconnected: agent 3 (d) is unreachable from agent 0 (a)"},
      {"ExactPlannerPast64Edges",
       kTop + path_network(66) +
           "attacker:\n  strategy: rolling-horizon\n  energy: {kappa: 3, rho: 1}\n"
           "  cost: {normal: 1, strong: 2}\n  horizon: 2\ndefender: {strategy: none}\n",
       "attacker.strategy", 9,
       "planner method exact plays in 64-bit masks: at most 64 edges; this graph has 65 edges. "
       "Methods restricted and greedy plan past 64 edges"},
      {"ExactPlannerPast64EdgesAtItsMethod",
       kTop + path_network(66) +
           "attacker:\n  strategy: rolling-horizon\n  energy: {kappa: 3, rho: 1}\n"
           "  cost: {normal: 1, strong: 2}\n  horizon: 2\n  planner: {method: exact}\n"
           "defender: {strategy: none}\n",
       "attacker.planner.method", 13, "this graph has 65 edges"},
      {"ExactPlannerPast64NodesInNodeMode",
       kTop + path_network(65) +
           "attacker:\n  mode: node\n  strategy: none\ndefender:\n  strategy: rolling-horizon\n"
           "  energy: {kappa: 3, rho: 1}\n  cost: {recover: 1}\n  horizon: 2\n",
       "defender.strategy", 12,
       "planner method exact plays in 64-bit masks: in node mode at most 64 agents and 64 edges; "
       "this graph has 65 agents and 64 edges. Methods restricted and greedy plan past them"},

      // ----- network: weights and x0
      {"WeightsLength", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: [0.1, 0.2, 0.3]
  x0: [1, 2, 4]
)" + kIdle,
       "network.weights", 6, "expected one weight per edge: got 3 weights for 2 edges"},
      {"WeightsSumToOne", kTop + R"(network:
  agents: [a, b, c]
  edges: [[a, b], [b, c]]
  weights: [0.5, 0.5]
  x0: [1, 2, 4]
)" + kIdle,
       "network.weights", 6,
       "the weights at agent 1 (b) sum to 1 (each agent's weights must sum to less than 1)"},
      {"WeightNegative", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: [0.1, -0.2]
  x0: [1, 2, 4]
)" + kIdle,
       "network.weights[1]", 6, "must be > 0, got -0.2"},
      {"WeightWord", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: heavy
  x0: [1, 2, 4]
)" + kIdle,
       "network.weights", 6, "expected a number, got the string 'heavy'"},
      {"X0Length", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2]
)" + kIdle,
       "network.x0", 7, "expected one state per agent: got 2 for 3 agents"},
      {"X0Infinite", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, .inf, 2]
)" + kIdle,
       "network.x0[1]", 7, "must be a finite number, got .inf"},
      {"X0Overflow", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 1e999]
)" + kIdle,
       "network.x0[2]", 7, "is out of range"},
      {"X0RaggedRows", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0:
    - [1, 2]
    - [3, 4]
    - [5]
)" + kIdle,
       "network.x0[2]", 10, "expected 2 numbers (the dimension of network.x0[0]), got 1"},
      {"X0MixedRows", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, [2], 3]
)" + kIdle,
       "network.x0[1]", 7, "expected a number, as in network.x0[0], got a list"},
      {"X0EmptyRow", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [[], []]
)" + kIdle,
       "network.x0[0]", 7, "a state needs at least one coordinate"},

      // ----- network: link model and dynamics
      {"LinkUnknownModel", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  link: {model: wifi}
)" + kIdle,
       "network.link.model", 8, "expected one of binary, sinr, got 'wifi'"},
      {"LinkBinaryWithSinrKey", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  link:
    model: binary
    noise: 1
)" + kIdle,
       "network.link.noise", 10, "only the sinr link model takes this key"},
      {"SinrNoiseZero", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  link:
    model: sinr
    noise: 0
)" + kIdle,
       "network.link.noise", 10, "must be > 0, got 0"},
      {"SinrJamPowerNegative", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  link:
    model: sinr
    jam_normal: -1
)" + kIdle,
       "network.link.jam_normal", 10, "must be >= 0, got -1"},
      {"SinrGainsLength", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
  link:
    model: sinr
    gains: [1]
)" + kIdle,
       "network.link.gains", 10, "expected one gain per edge: got 1 for 2 edges"},
      {"SinrEdgeDownWhenQuiet", kTop + R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
  link:
    model: sinr
    threshold: 0.8
    gains: [1, 0.5]
)" + kIdle,
       "network.link", 9,
       "edge 1 (1-2) is down with no jamming and no boost: SINR 0.5 < threshold 0.8"},
      {"DynamicsExternalWithoutEndpoint", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  dynamics: external
)" + kIdle,
       "network.endpoint", 3, "required key is missing"},
      {"DynamicsExternalBadEndpoint", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  dynamics: external
  endpoint: "unix:"
)" + kIdle,
       "network.endpoint", 9, "unix: needs a socket path"},
      {"SwarmEndpointWithoutExternal", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  endpoint: "unix:/tmp/s.sock"
)" + kIdle,
       "network.endpoint", 8, "only dynamics external takes this key"},
      {"SwarmCannotFallBack", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  dynamics: external
  endpoint: "unix:/tmp/s.sock"
  fallback: none
)" + kIdle,
       "network.fallback", 10, "a swarm peer cannot fall back"},
      {"SwarmReplyTimeoutNegative", kTop + R"(network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [1, 2]
  dynamics: external
  endpoint: "tcp://127.0.0.1:6000"
  reply_timeout: -1
)" + kIdle,
       "network.reply_timeout", 10, "must be > 0, got -1"},
      {"UtilityNegative", kTop + kNet + "utility: {a: -1}\n" + kIdle, "utility.a", 4,
       "must be >= 0, got -1"},

      // ----- players
      {"AttackerKeyTypo", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizn: 2
defender: {strategy: none}
)",
       "attacker.horizn", 8, "unknown key (did you mean 'horizon'?)"},
      {"AttackerMissingStrategy", kTop + kNet + R"(attacker:
  energy: {kappa: 2, rho: 1}
defender: {strategy: none}
)",
       "attacker.strategy", 4, "required key is missing"},
      {"StrategyTypo", kTop + kNet + R"(attacker:
  strategy: rolling_horizon
defender: {strategy: none}
)",
       "attacker.strategy", 5, "(did you mean 'rolling-horizon'?)"},
      {"ModeTypo", kTop + kNet + R"(attacker:
  mode: nodes
  strategy: none
defender: {strategy: none}
)",
       "attacker.mode", 5, "expected one of edge, node, got 'nodes' (did you mean 'node'?)"},
      {"MissingEnergy", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  cost: {normal: 1, strong: 2}
  horizon: 2
defender: {strategy: none}
)",
       "attacker.energy", 4, "required key is missing (only strategy none may leave it out)"},
      {"KappaZero", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 0, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
defender: {strategy: none}
)",
       "attacker.energy.kappa", 6, "must be > 0, got 0"},
      {"CostMissingStrong", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1}
  horizon: 2
defender: {strategy: none}
)",
       "attacker.cost.strong", 7, "required key is missing"},
      {"DefenderCostWithNormal", kTop + kNet + R"(attacker: {strategy: none}
defender:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1}
  horizon: 2
)",
       "defender.cost.normal", 8, "unknown key (expected one of: recover)"},
      {"DefenderHasNoMode", kTop + kNet + R"(attacker: {strategy: none}
defender:
  mode: node
  strategy: none
)",
       "defender.mode", 6, "unknown key (expected one of: strategy, energy, cost"},
      {"MissingHorizon", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.horizon", 4, "required key is missing (strategy rolling-horizon plans over it)"},
      {"HorizonFloat", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2.0
defender: {strategy: none}
)",
       "attacker.horizon", 8, "expected an integer, got 2.0"},
      {"PeriodLongerThanHorizon", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  period: 3
defender: {strategy: none}
)",
       "attacker.period", 9, "period 3 is longer than the horizon 2"},
      {"ScheduleAndPeriod", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  period: 1
  schedule: [0, 1]
defender: {strategy: none}
)",
       "attacker.schedule", 10, "give either schedule or period/offset, not both"},
      {"ScheduleNotIncreasing", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  schedule: [0, 2, 2]
defender: {strategy: none}
)",
       "attacker.schedule[2]", 9, "decision steps must be strictly increasing: 2 comes after 2"},
      {"ScheduleNegative", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  schedule: [-1, 0]
defender: {strategy: none}
)",
       "attacker.schedule[0]", 9, "must be >= 0, got -1"},
      {"ScheduleGapLongerThanHorizon", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  schedule:
    - 0
    - 1
    - 4
defender: {strategy: none}
)",
       "attacker.schedule[2]", 12, "the gap from step 1 to step 4 is 3, longer than the horizon 2"},
      {"NoneWithPeriod", kTop + kNet + R"(attacker: {strategy: none}
defender:
  strategy: none
  period: 2
)",
       "defender.period", 7, "strategy none never decides"},

      // ----- scripts
      {"ScriptWithRollingHorizon", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  script: []
defender: {strategy: none}
)",
       "attacker.script", 9, "only strategy scripted takes a script"},
      {"ScriptedWithoutScript", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.script", 4, "required key is missing"},
      {"ScriptStepOutsideRun", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 10, normal: [0]}
defender: {strategy: none}
)",
       "attacker.script[0].k", 9, "step 10 is outside the run: k must be in 0..9"},
      {"ScriptEntryWithoutStep", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - normal: [0]
defender: {strategy: none}
)",
       "attacker.script[0].k", 9, "required key is missing"},
      {"ScriptDuplicateStep", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 3, normal: [0]}
    - {k: 3, normal: [1]}
defender: {strategy: none}
)",
       "attacker.script[1].k", 10, "step 3 is already scripted by attacker.script[0]"},
      {"ScriptEdgeOutOfRange", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [2]}
defender: {strategy: none}
)",
       "attacker.script[0].normal[0]", 9,
       "edge index 2 is out of range: the network has 2 edges (0..1)"},
      {"ScriptNormalAndStrongOverlap", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [0, 1], strong: [1]}
defender: {strategy: none}
)",
       "attacker.script[0].strong[0]", 9,
       "edge 1 is also in normal (normal and strong must be disjoint)"},
      {"ScriptEdgeListedTwice", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [1, 1]}
defender: {strategy: none}
)",
       "attacker.script[0].normal[1]", 9, "edge 1 is listed twice"},
      {"AttackerScriptRecovers", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, recover: [1]}
defender: {strategy: none}
)",
       "attacker.script[0].recover", 9, "recover is a defender action"},
      {"DefenderScriptJams", kTop + kNet + R"(attacker: {strategy: none}
defender:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {recover: 1}
  script:
    - k: 0
      normal: [1]
)",
       "defender.script[0].normal", 11, "jamming is an attacker action"},
      {"DefenderScriptUnaffordable", kTop + kNet + R"(attacker: {strategy: none}
defender:
  strategy: scripted
  energy: {kappa: 1, rho: 0.5}
  cost: {recover: 1}
  script:
    - {k: 0, recover: [0]}
    - {k: 2, recover: [0]}
    - {k: 3, recover: [0, 1]}
)",
       "defender.script[2]", 12,
       "unaffordable at step 3: it costs 2, the script has spent 2 before it, and the supply is "
       "kappa + rho*k = 2.5"},
      {"ScriptUnaffordableReplayedByStep", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 1, strong: [0, 1]}
    - {k: 0, strong: [0]}
defender: {strategy: none}
)",
       "attacker.script[0]", 9, "unaffordable at step 1: it costs 4, the script has spent 2"},
      {"NodeScriptUnknownAgent", kTop + R"(network:
  agents: [a, b, c]
  edges: [[a, b], [b, c]]
  weights: 0.25
  x0: [1, 2, 4]
attacker:
  mode: node
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [a, zed]}
defender: {strategy: none}
)",
       "attacker.script[0].normal[1]", 14, "unknown agent 'zed'"},
      {"ScriptBeforeFirstDecision", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {normal: 1, strong: 2}
  offset: 3
  script:
    - {k: 1, normal: [0]}
defender: {strategy: none}
)",
       "attacker.script[0].k", 10,
       "step 1 is never applied: the attacker's first decision is at step 3"},
      {"ScriptAfterLastCommitment", kTop + kNet + R"(attacker: {strategy: none}
defender:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {recover: 1}
  horizon: 2
  schedule: [0, 2]
  script:
    - {k: 3, recover: [0]}
    - {k: 4, recover: [0]}
)",
       "defender.script[1].k", 13,
       "step 4 is never applied: the defender's last decision, at step 2, commits it only up to "
       "step 3"},

      // ----- external strategy
      {"ExternalWithoutEndpoint", kTop + kNet + R"(attacker:
  strategy: external
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.endpoint", 4, "required key is missing"},
      {"ExternalBadEndpoint", kTop + kNet + R"(attacker:
  strategy: external
  endpoint: "http://localhost:80"
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.endpoint", 6, "expected \"tcp://127.0.0.1:PORT\" or \"unix:PATH\""},
      {"ExternalBadPort", kTop + kNet + R"(attacker:
  strategy: external
  endpoint: "tcp://127.0.0.1:99999"
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.endpoint", 6, "must be an integer in 1..65535"},
      {"EndpointWithoutExternal", kTop + kNet + R"(attacker:
  strategy: rolling-horizon
  endpoint: "tcp://127.0.0.1:5000"
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
defender: {strategy: none}
)",
       "attacker.endpoint", 6, "only strategy external takes this key"},
      {"ExternalReplyTimeoutZero", kTop + kNet + R"(attacker:
  strategy: external
  endpoint: "unix:/tmp/a.sock"
  reply_timeout: 0
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.reply_timeout", 7, "must be > 0, got 0"},
      {"ExternalOnErrorRetry", kTop + kNet + R"(attacker:
  strategy: external
  endpoint: "unix:/tmp/a.sock"
  on_error: retry
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.on_error", 7, "expected one of abort, got 'retry'"},
      {"ExternalFallbackNeedsHorizon", kTop + kNet + R"(attacker:
  strategy: external
  endpoint: "unix:/tmp/a.sock"
  fallback: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
defender: {strategy: none}
)",
       "attacker.horizon", 4,
       "required key is missing (the rolling-horizon fallback plans over it)"},

      // ----- planner and summary
      {"PlannerThreads", kTop + kNet + kIdle + "planner: {threads: 65}\n", "planner.threads", 6,
       "must be in 1..64, got 65"},
      {"PlannerNodeLimitZero", kTop + kNet + kIdle + "planner: {node_limit: 0}\n",
       "planner.node_limit", 6, "must be >= 1, got 0"},
      {"PlayerPlannerMethodUnknown",
       kTop + kNet + kPlanningAttacker + "{method: fast}}\ndefender: {strategy: none}\n",
       "attacker.planner.method", 4, "expected one of exact"},
      {"PlayerPlannerMovesZero",
       kTop + kNet + kPlanningAttacker + "{method: restricted, moves: 0}}\n" +
           "defender: {strategy: none}\n",
       "attacker.planner.moves", 4, "must be >= 1, got 0"},
      {"PlayerPlannerMovesBesideAnotherMethod",
       kTop + kNet + kPlanningAttacker + "{method: greedy, moves: 3}}\n" +
           "defender: {strategy: none}\n",
       "attacker.planner.moves", 4,
       "only method restricted takes moves (this player's method is greedy)"},
      {"PlayerPlannerKeyTypo",
       kTop + kNet + kPlanningAttacker + "{mothod: greedy}}\ndefender: {strategy: none}\n",
       "attacker.planner.mothod", 4, "unknown key (did you mean 'method'?)"},
      {"PlannerOnAPlayerThatNeverPlans",
       kTop + kNet + "attacker: {strategy: none}\ndefender: {strategy: none, planner: {}}\n",
       "defender.planner", 5, "only a player that plans takes a planner"},
      {"TopLevelMovesWithoutARestrictedPlayer", kTop + kNet + kIdle + "planner: {moves: 4}\n",
       "planner.moves", 6, "only method restricted takes moves (no player that plans uses it)"},
      {"SummaryClusterTolZero", kTop + kNet + kIdle + "summary: {cluster_tol: 0}\n",
       "summary.cluster_tol", 6, "must be > 0, got 0"},
      {"SummaryWindowFloat", kTop + kNet + kIdle + "summary: {window: 1.5}\n", "summary.window", 6,
       "expected an integer, got 1.5"},
      {"SummaryKeyTypo", kTop + kNet + kIdle + "summary: {windw: 3}\n", "summary.windw", 6,
       "unknown key (did you mean 'window'?)"},

      // ----- strings that are not UTF-8, anywhere the reader returns a string
      {"NonUtf8Name", "name: \"t\xff\"\nsteps: 10\n" + kNet + kIdle, "name", 1,
       "the value is not valid UTF-8 (byte 0xff at byte 2"},
      {"NonUtf8Key", kTop + kNet + kIdle + "colo\xc0\xafr: 1\n", "colo\\xc0\\xafr", 6,
       "the key is not valid UTF-8"},
      {"SurrogateInDescription", kTop + "description: \"\xed\xa0\x80\"\n" + kNet + kIdle,
       "description", 3, "not valid UTF-8 (byte 0xed at byte 1"},
      {"CodePointAboveTheRangeInAgentName",
       kTop +
           "network: {agents: [a, \"\xf4\x90\x80\x80\"], edges: [[a, b]], weights: 0.25, "
           "x0: [1, 2]}\n" +
           kIdle,
       "network.agents[1]", 3, "not valid UTF-8"},
      {"NonUtf8AgentReference",
       kTop + "network: {agents: [a, b], edges: [[a, \"b\x80\"]], weights: 0.25, x0: [1, 2]}\n" +
           kIdle,
       "network.edges[0][1]", 3, "not valid UTF-8"},
      {"NonUtf8Endpoint",
       kTop + kNet + R"(attacker:
  strategy: external
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
)" + std::string("  endpoint: \"unix:/tmp/a\xfe\"\n") +
           "defender: {strategy: none}\n",
       "attacker.endpoint", 8, "not valid UTF-8"},

      // An alias repeated for every agent once made x0 allocate agents x coordinates doubles.
      {"AliasesThatRepeatTheStatesBeyondTheFileSize",
       kTop + "network: {agents: 2000, edges: [[0, 1]], weights: 0.25, x0: [&r [" +
           [] {
             std::string zeros = "0";
             for (int i = 1; i < 2000; ++i) zeros += ", 0";
             std::string rows;
             for (int i = 1; i < 2000; ++i) rows += ", *r";
             return zeros + "]" + rows;
           }() +
           "]}\n" + kIdle,
       "network.x0", 3, "through aliases"},

      // ----- inputs whose run would compute numbers no double holds (docs/scenario.md)
      {"StatesWhoseDifferenceOverflows",
       kTop + "network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [1e308, -1e308]}\n" + kIdle,
       "network.x0", 3, "coordinate 0 of the states spans more than a double holds"},
      {"StatesWhoseDisagreementOverflows",
       kTop + "network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [1e200, -1e200]}\n" + kIdle,
       "network.x0", 3, "the disagreement z overflows"},
      {"UtilityWeightThatOverflowsOverAHorizon", kTop + kNet + kIdle + "utility: {a: 1e307}\n",
       "utility.a", 6, "a * z summed over a horizon can overflow"},
      {"SupplyRateThatOverflows", kTop + kNet + R"(attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1e308}
  cost: {normal: 1, strong: 2}
  script: []
defender: {strategy: none}
)",
       "attacker.energy.rho", 6, "the supply kappa + rho*k overflows"},
      {"CostThatOverflows", kTop + kNet + R"(attacker: {strategy: none}
defender:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {recover: 1e307}
  script: []
)",
       "defender.cost.recover", 8, "the cost of jamming or recovering 64 edges overflows"},
  };
}

class ScenarioErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ScenarioErrors, ReportsKeyLineAndMessage) {
  const ErrorCase& c = GetParam();
  try {
    parse_scenario(c.yaml, "test.yaml");
    FAIL() << "expected an InputError for:\n" << c.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.phrase));
    if (c.line > 0) {
      EXPECT_THAT(e.what(), StartsWith("test.yaml:" + std::to_string(c.line) + ":"));
      EXPECT_GT(e.column(), 0);
    } else {
      EXPECT_THAT(e.what(), StartsWith("test.yaml: "));
    }
    if (!c.key.empty()) {
      EXPECT_THAT(e.what(), HasSubstr(": " + c.key + ": "));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, ScenarioErrors, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<ErrorCase>& param_info) {
                           return param_info.param.name;
                         });

TEST(ScenarioErrorsColumns, PointAtTheOffendingNode) {
  // Column of the value, not of the key: "  weights: [0.1, -0.2]" has -0.2 at column 18.
  try {
    parse_scenario(kTop +
                       "network:\n  agents: 3\n  edges: [[0, 1], [1, 2]]\n  weights: [0.1, -0.2]\n "
                       " x0: [1, 2, 4]\n" +
                       kIdle,
                   "test.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.column(), 18);
    EXPECT_THAT(e.what(), StartsWith("test.yaml:6:18: network.weights[1]: must be > 0"));
  }
}

// yaml-cpp 0.7's LoadAll loops forever, growing memory, on these (jbeder/yaml-cpp#1040). The load
// runs on another thread so that a regression fails here instead of hanging the suite; the bound
// is generous for ASan on a loaded machine.
TEST(ScenarioBoundary, ScenarioOfOnlyFlowSeparatorsIsRefusedQuickly) {
  for (const std::string& text :
       std::vector<std::string>{",", ", a", ",,", ",\n,\n", kTop + ",\n"}) {
    auto refused = std::async(std::launch::async, [text] {
      try {
        (void)parse_scenario(text, "test.yaml");
      } catch (const InputError& e) {
        return std::string(e.what());
      }
      return std::string("accepted");
    });
    if (refused.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
      std::cerr << "parse_scenario did not return within 20 s on '" << text << "'\n";
      std::_Exit(1);  // the looping thread cannot be stopped
    }
    EXPECT_THAT(refused.get(), StartsWith("test.yaml:")) << text;
  }
  try {
    parse_scenario(", a", "test.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 1);
    EXPECT_THAT(e.what(), HasSubstr("YAML syntax error: unexpected ','"));
  }
}

TEST(ScenarioBoundary, NonUtf8StringIsRefusedWithItsKeyAndLine) {
  try {
    parse_scenario(kTop + "description: \"caf\xc3\xa9 \xe9t\xe9\"\n" + kNet + kIdle, "test.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "description");
    // The valid "é" stays as it is, the Latin-1 bytes are escaped: the message is UTF-8 too.
    EXPECT_THAT(e.what(), StartsWith("test.yaml:3:14: description: the value is not valid UTF-8 "
                                     "(byte 0xe9 at byte 7 of \"caf\xc3\xa9 \\xe9t\\xe9\")"));
  }
}

}  // namespace
}  // namespace jamsim
