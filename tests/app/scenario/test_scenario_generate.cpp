// network.generate, weights by rule, x0 drawn and SINR gains from geometry, as the loader reads
// them: the graph it builds, each refusal located at its file, line and key, and --set on the new
// keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario.hpp"

namespace jamsim {
namespace {

using ::testing::DoubleEq;
using ::testing::Each;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const std::string kTop = "name: t\nsteps: 10\n";
const std::string kIdle = "attacker: {strategy: none}\ndefender: {strategy: none}\n";

std::string with_network(const std::string& network) {
  return kTop + "network:\n" + network + kIdle;
}

// Seed 7 of a geometric graph of 5 agents, radius 0.5, is disconnected (agent 1 alone); resample
// keeps seed 11 (tests/agents/generate/test_generate_network.cpp).
const std::string kGeometric =
    "  generate: {kind: geometric, agents: 5, radius: 0.5, seed: 7}\n"  // line 4
    "  weights: metropolis\n"                                           // line 5
    "  x0: {uniform: [0, 10], seed: 3}\n";                              // line 6

Scenario parse(const std::string& text, const std::vector<std::string>& sets = {}) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_set_argument(s));
  return parse_scenario(text, "g.yaml", overrides);
}

InputError refusal(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without an error";
  return InputError("", 0, 0, "", "");
}

TEST(ScenarioGenerate, GeometricNetworkIsBuiltFromTheGenerator) {
  const Scenario s = parse(with_network(kGeometric));
  const Graph& g = s.game->graph;
  EXPECT_EQ(g.agents(), 5);
  EXPECT_EQ(g.edge_count(), 6);
  ASSERT_TRUE(s.generated.has_value());
  EXPECT_EQ(s.generated->seed, 11U);
  EXPECT_EQ(s.generated->tries, 5);
  EXPECT_EQ(s.generated->kind, "geometric");
  EXPECT_EQ(s.generated->positions.rows(), 5);
  // Degrees 2, 2, 4, 2, 2: metropolis gives 1/5 on the edges at agent 2 and 1/3 elsewhere.
  EXPECT_THAT(g.weights(), ElementsAre(DoubleEq(1.0 / 3), DoubleEq(0.2), DoubleEq(0.2),
                                       DoubleEq(0.2), DoubleEq(0.2), DoubleEq(1.0 / 3)));
  EXPECT_DOUBLE_EQ(s.x0(0, 0), 1.1345034205715454);
  EXPECT_DOUBLE_EQ(s.x0(4, 0), 2.164391087814849);
}

TEST(ScenarioGenerate, DeterministicKindTakesAListedX0AndANumberWeight) {
  const Scenario s = parse(with_network(
      "  generate: {kind: grid, rows: 2, cols: 3}\n  weights: 0.2\n  x0: [1, 2, 3, 4, 5, 6]\n"));
  EXPECT_EQ(s.game->graph.edge_count(), 7);
  EXPECT_THAT(s.game->graph.weights(), Each(0.2));
  EXPECT_EQ(s.generated->positions.rows(), 0);
  EXPECT_EQ(s.generated->connect, "");
}

TEST(ScenarioGenerate, MaxDegreeWeightsWorkOnListedEdgesToo) {
  const Scenario s = parse(with_network(
      "  agents: 3\n  edges: [[0, 1], [1, 2]]\n  weights: max-degree\n  x0: [1, 2, 4]\n"));
  EXPECT_THAT(s.game->graph.weights(), Each(DoubleEq(1.0 / 3)));
  EXPECT_FALSE(s.generated.has_value());
}

TEST(ScenarioGenerate, LargestRenumbersTheKeptAgents) {
  const Scenario s = parse(with_network(
      "  generate: {kind: geometric, agents: 5, radius: 0.5, seed: 7, connect: largest}\n"
      "  weights: 0.2\n  x0: {uniform: [0, 1], seed: 1, dim: 2}\n"));
  EXPECT_EQ(s.game->graph.agents(), 4);
  EXPECT_EQ(s.generated->drawn_agents, 5);
  EXPECT_EQ(s.x0.cols(), 2);
}

TEST(ScenarioGenerate, SetOverridesTheGeneratorsSeed) {
  const Scenario s = parse(with_network(kGeometric), {"network.generate.seed=11"});
  EXPECT_EQ(s.generated->seed, 11U);
  EXPECT_EQ(s.generated->tries, 1);
  const Scenario grown =
      parse(with_network(kGeometric), {"network.generate.agents=8", "network.generate.radius=0.6"});
  EXPECT_EQ(grown.game->graph.agents(), 8);
}

TEST(ScenarioGenerate, BadSetValueIsLocatedAtTheOverride) {
  try {
    (void)parse(with_network(kGeometric), {"network.generate.radius=-1"});
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "network.generate.radius");
    EXPECT_THAT(e.what(), HasSubstr("--set"));
  }
}

struct Refused {
  std::string network;
  std::string key;
  int line;
  std::string phrase;
};

TEST(ScenarioGenerate, BadKeysAndValuesNameTheFileLineAndKey) {
  const std::vector<Refused> cases{
      {"  generate: {kind: lattice, agents: 5}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.kind", 4, "expected one of"},
      {"  generate: {kind: grid, rows: 2, cols: 2, radius: 1}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.radius", 4, "only kind geometric takes this key (this one is grid)"},
      {"  generate: {kind: ring, agents: 5, seed: 1}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.seed", 4, "only kind geometric or erdos-renyi takes this key"},
      {"  generate: {kind: geometric, agents: 5, radius: 0.5}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.seed", 4, "the graph is drawn from it"},
      {"  generate: {kind: erdos-renyi, agents: 5, p: 1.5, seed: 1}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.p", 4, "at most 1"},
      {"  generate: {kind: geometric, agents: 5, radius: 0.5, seed: 7, connect: error}\n"
       "  weights: 0.1\n  x0: [1]\n",
       "network.generate.connect", 4, "disconnected (2 components)"},
      {"  generate: {kind: complete, agents: 100000}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.agents", 4, "edges (at most 1000000)"},
      {"  generate: {kind: geometric, agents: 5001, radius: 0.1, seed: 1}\n  weights: 0.1\n"
       "  x0: [1]\n",
       "network.generate.agents", 4, "must be in 2..5000"},
      {"  generate: {kind: path, agents: 3}\n  edges: [[0, 1]]\n  weights: 0.1\n  x0: [1]\n",
       "network.edges", 5, "give either generate or agents and edges"},
      {"  generate: {kind: path, agents: 3, conect: 1}\n  weights: 0.1\n  x0: [1]\n",
       "network.generate.conect", 4, "did you mean 'connect'"},
      {"  generate: {kind: path, agents: 3}\n  weights: metropolys\n  x0: [1, 2, 3]\n",
       "network.weights", 5, "did you mean 'metropolis'"},
      {"  generate: {kind: path, agents: 3}\n  weights: 0.2\n  x0: {uniform: [2, 1], seed: 1}\n",
       "network.x0.uniform", 6, "expected lo < hi"},
      {"  generate: {kind: path, agents: 3}\n  weights: 0.2\n  x0: {uniform: [0, 1]}\n",
       "network.x0.seed", 6, "the states are drawn from it"},
      {"  generate: {kind: path, agents: 3}\n  weights: 0.2\n  x0: [1, 2]\n", "network.x0", 6,
       "expected one state per agent: got 2 for 3 agents"},
      {"  generate: {kind: path, agents: 3}\n  weights: 0.2\n  x0: [1, 2, 3]\n"
       "  link: {model: sinr, path_loss: 2, jammer: [0.5, 0.5]}\n",
       "network.link.path_loss", 7, "this network has none"},
      {kGeometric + "  link: {model: sinr, path_loss: 2}\n", "network.link.jammer", 7,
       "path_loss takes the jammer's gains from it"},
      {kGeometric + "  link: {model: sinr, path_loss: 2, jammer: [0.5]}\n", "network.link.jammer",
       7, "expected the jammer's position as 2 numbers"},
      {kGeometric + "  link: {model: sinr, path_loss: 2, jammer: [0.5, 0.5], gains: [1]}\n",
       "network.link.gains", 7, "give either path_loss and jammer, or gains"},
      {kGeometric + "  link: {model: binary, path_loss: 2}\n", "network.link.path_loss", 7,
       "only the sinr link model takes this key"},
      {"  agents: 2000000000\n  edges: []\n  weights: metropolis\n  x0: [1]\n", "network.weights",
       6, "weights by rule takes at most 100000 agents"},
      {"  agents: 2000000000\n  edges: []\n  weights: 0.1\n  x0: {uniform: [0, 1], seed: 1}\n",
       "network.x0", 7, "a drawn x0 takes at most 100000 agents"},
  };
  for (const Refused& c : cases) {
    const InputError e = refusal(with_network(c.network));
    EXPECT_EQ(e.file(), "g.yaml");
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_GT(e.column(), 0) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(c.phrase));
  }
}

TEST(ScenarioGenerate, SinrGainsComeFromThePositions) {
  const Scenario s = parse(with_network(
      kGeometric + "  link: {model: sinr, path_loss: 2, jammer: [0.9, 0.1], threshold: 0.5}\n"));
  const SinrParams& p = s.game->link.sinr_params();
  const State& at = s.generated->positions;
  ASSERT_EQ(p.gains.size(), 6U);
  const Edge& e = s.game->graph.edge(0);
  const double d = std::hypot(at(e.u, 0) - at(e.v, 0), at(e.u, 1) - at(e.v, 1));
  EXPECT_DOUBLE_EQ(p.gains[0], 1 / (d * d));
  const double ju = std::hypot(at(e.u, 0) - 0.9, at(e.u, 1) - 0.1);
  const double jv = std::hypot(at(e.v, 0) - 0.9, at(e.v, 1) - 0.1);
  EXPECT_DOUBLE_EQ(p.jam_gains[0], 1 / (std::min(ju, jv) * std::min(ju, jv)));
}

}  // namespace
}  // namespace jamsim
