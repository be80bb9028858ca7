// The catalogue of implications (app/analyze/implications.hpp), entry by entry, on hand-made
// contexts: the shipped paper cases' facts with one premise or ratio changed at a time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "app/analyze/implications.hpp"

namespace jamsim::analysis {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

const std::filesystem::path kRoot = JAMSIM_SOURCE_DIR;

Scenario shipped(const std::string& name) {
  return load_scenario((kRoot / "scenarios" / (name + ".yaml")).string());
}

const CatalogueEntry& entry(ImplicationId which) {
  for (const CatalogueEntry& e : catalogue())
    if (e.which == which) return e;
  throw std::runtime_error("not in the catalogue");
}

// Paper Case 1: a path of three agents, lambda = 1, Theta = [2, 3]; rho^A = 1.5, beta = 1,
// betabar = 2; neither (a) nor (b); both players rolling-horizon.
class EdgeCatalogue : public ::testing::Test {
 protected:
  Scenario s = shipped("paper-case-1");
  Context c = paper_context(s);
};

// The Fig. 2 graph in node mode: Theta_V = [2, 2, 1, 0]; rho^A = 2, beta_V = 1, betabar_V = 2.5.
class NodeCatalogue : public ::testing::Test {
 protected:
  Scenario s = shipped("node-attack-fig2");
  Context c = paper_context(s);
};

TEST(Catalogue, ListsEachResultOnceInReportOrder) {
  std::vector<std::string> ids;
  std::set<ImplicationId> kinds;
  for (const CatalogueEntry& e : catalogue()) {
    ids.emplace_back(e.id);
    kinds.insert(e.which);
  }
  EXPECT_THAT(ids,
              ::testing::ElementsAre("lem3.4", "lem3", "lem3.5", "lem6", "rem2.necessary",
                                     "rem2.sufficient", "node.lem3.4", "node.lem3", "node.lem6"));
  EXPECT_EQ(kinds.size(), ids.size());
}

TEST_F(EdgeCatalogue, NodeRemarksDoNotApplyToAnEdgeAttack) {
  for (ImplicationId which :
       {ImplicationId::node_lem3_4, ImplicationId::node_lem3, ImplicationId::node_lem6})
    EXPECT_EQ(why_not(entry(which), c), "the attacker jams edges (edge mode)");
}

TEST_F(NodeCatalogue, EdgeResultsDoNotApplyToANodeAttack) {
  for (ImplicationId which : {ImplicationId::lem3_4, ImplicationId::lem3, ImplicationId::lem3_5,
                              ImplicationId::lem6, ImplicationId::rem2_necessary})
    EXPECT_THAT(why_not(entry(which), c), HasSubstr("the attacker jams nodes (node mode)"));
}

TEST_F(EdgeCatalogue, Lem3_4ImpliesConsensusOnlyWhenAMinimumCutIsUnaffordable) {
  const CatalogueEntry& e = entry(ImplicationId::lem3_4);
  EXPECT_THAT(why_not(e, c), IsEmpty());
  EXPECT_EQ(e.condition(c), "rho^A/beta^A = 1.5/1 = 1.5 >= lambda = 1");
  EXPECT_EQ(e.prediction(c).condition_holds, true);
  EXPECT_EQ(e.prediction(c).prediction, Prediction::none);
  c.ratio = 0.5;
  EXPECT_EQ(e.prediction(c).prediction, Prediction::consensus);
  EXPECT_EQ(e.prediction(c).bound, 1);
}

TEST_F(EdgeCatalogue, Lem3_4AssumesStrongJamsCostMore) {
  c.beta_bar = c.beta;
  EXPECT_THAT(why_not(entry(ImplicationId::lem3_4), c), HasSubstr("betabar^A > beta^A"));
}

TEST_F(EdgeCatalogue, Lem3NeedsConditionAOrBThenThePapersPlayers) {
  const CatalogueEntry& e = entry(ImplicationId::lem3);
  EXPECT_EQ(why_not(e, c), "neither condition (a) nor (b) holds");
  c.cond.a = true;
  EXPECT_THAT(why_not(e, c), IsEmpty());
  EXPECT_EQ(e.prediction(c).prediction, Prediction::consensus);  // 0.75 < lambda = 1
  EXPECT_EQ(e.prediction(c).here, "with condition (a), the agents reach consensus.");
  c.def.paper_player = false;
  c.def.strategy = "scripted";
  EXPECT_EQ(why_not(e, c), "the defender is scripted, not rolling-horizon");
}

TEST_F(EdgeCatalogue, Lem3_5PredictsAllApartWhenTheAttackerCanStronglyJamEveryEdge) {
  const CatalogueEntry& e = entry(ImplicationId::lem3_5);
  EXPECT_EQ(e.prediction(c).prediction, Prediction::none);  // 0.75 < |E| = 2
  c.ratio_bar = 2.0;
  const Forecast f = e.prediction(c);
  EXPECT_EQ(f.prediction, Prediction::all_apart);
  EXPECT_EQ(f.bound, 3);
  // Only the attacker need be the paper's.
  c.def.paper_player = false;
  EXPECT_THAT(why_not(e, c), IsEmpty());
  c.att.paper_player = false;
  c.att.strategy = "scripted";
  EXPECT_EQ(why_not(e, c), "the attacker is scripted, not rolling-horizon");
}

TEST_F(EdgeCatalogue, Lem6TakesTheStrongRatioOnlyUnderConditionAOrB) {
  const CatalogueEntry& e = entry(ImplicationId::lem6);
  EXPECT_THAT(why_not(e, c), IsEmpty());
  EXPECT_EQ(e.prediction(c).bound, 2);  // Theta_min(2, floor(1.5)) = Theta_1
  EXPECT_FALSE(e.prediction(c).condition_holds.has_value());
  c.cond.b = true;
  EXPECT_EQ(e.prediction(c).bound, 1);  // Theta_floor(0.75) = Theta_0
  EXPECT_THAT(e.condition(c), HasSubstr("condition (b) holds: Theta_floor(0.75) = Theta_0 = 1"));
}

TEST_F(EdgeCatalogue, Lem6LeavesTheCaseOfEveryEdgeToLem3_5AndNeedsTheta) {
  const CatalogueEntry& e = entry(ImplicationId::lem6);
  c.facts.theta.reset();
  EXPECT_THAT(why_not(e, c), HasSubstr("Theta was not computed"));
  EXPECT_EQ(e.prediction(c).implies, "not computed");
  c.ratio_bar = 2.0;
  EXPECT_THAT(why_not(e, c), HasSubstr("Proposition lem3.5 covers this case"));
}

TEST_F(EdgeCatalogue, Rem2NeverAppliesBecauseFutileRecoveriesCost) {
  for (ImplicationId which : {ImplicationId::rem2_necessary, ImplicationId::rem2_sufficient})
    EXPECT_THAT(why_not(entry(which), c), HasSubstr("jamsim charges the defender"));
}

TEST_F(EdgeCatalogue, Rem2NecessaryTakesTheStrongRatioWhenBIsZero) {
  const CatalogueEntry& e = entry(ImplicationId::rem2_necessary);
  EXPECT_EQ(e.condition(c), "b = 0: rho^A/betabar^A = 1.5/2 = 0.75 >= lambda = 1");
  EXPECT_EQ(e.prediction(c).prediction, Prediction::consensus);
  c.cond.b_zero = false;
  EXPECT_EQ(e.condition(c), "b != 0: rho^A/beta^A = 1.5/1 = 1.5 >= lambda = 1");
  EXPECT_EQ(e.prediction(c).prediction, Prediction::none);
}

TEST_F(NodeCatalogue, NodeLem3_4ImpliesConsensusWhenNoAgentCanBeIsolatedForever) {
  const CatalogueEntry& e = entry(ImplicationId::node_lem3_4);
  EXPECT_THAT(why_not(e, c), IsEmpty());
  EXPECT_EQ(e.condition(c), "rho^A/beta^A_V = 2/1 = 2 >= 1");
  EXPECT_EQ(e.prediction(c).prediction, Prediction::none);
  c.ratio = 0.5;
  EXPECT_EQ(e.prediction(c).prediction, Prediction::consensus);
}

TEST_F(NodeCatalogue, NodeLem3SharesLem3sPremises) {
  const CatalogueEntry& e = entry(ImplicationId::node_lem3);
  EXPECT_EQ(why_not(e, c), "neither condition (a) nor (b) holds");
  c.cond.a = true;
  c.paper_link = false;
  EXPECT_THAT(why_not(e, c), HasSubstr("the link model does not behave like the paper's"));
}

TEST_F(NodeCatalogue, NodeLem6CountsTheAttackedAgentsSeparately) {
  const CatalogueEntry& e = entry(ImplicationId::node_lem6);
  EXPECT_THAT(why_not(e, c), IsEmpty());
  const Forecast f = e.prediction(c);  // Theta_V,min(4, floor(2)) = Theta_V,2 = 2
  EXPECT_EQ(f.prediction, Prediction::at_most);
  EXPECT_EQ(f.bound, 2);
  EXPECT_EQ(f.counted_bound, 4);  // 2 + the 2 attacked agents
  c.ratio_bar = 4.0;
  EXPECT_THAT(why_not(e, c), HasSubstr("rho^A/betabar^A_V >= |V|"));
}

TEST_F(EdgeCatalogue, EvaluatingAnEntryKeepsItsReasonConditionAndForecast) {
  const Implication im = evaluate(entry(ImplicationId::lem3), c);
  EXPECT_FALSE(im.applies());
  EXPECT_EQ(im.why_not, "neither condition (a) nor (b) holds");
  EXPECT_EQ(im.condition, "rho^A/betabar^A = 1.5/2 = 0.75 >= lambda = 1");
  EXPECT_EQ(im.forecast.prediction, Prediction::consensus);
  EXPECT_EQ(evaluate_catalogue(c).size(), catalogue().size());
}

}  // namespace
}  // namespace jamsim::analysis
