// The checks every run satisfies (app/analyze/trace_checks.hpp), one named check at a time, and
// the verdicts of app/analyze/judge.hpp, on hand-made runs of Paper Case 1's path of three agents
// (edge 0 joins agents 0-1, edge 1 joins 1-2; rho^A = 1.5, beta = 1, betabar = 2).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/analyze/judge.hpp"
#include "app/analyze/trace_checks.hpp"

namespace jamsim::analysis {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;

const std::filesystem::path kRoot = JAMSIM_SOURCE_DIR;

class HandMadeRun : public ::testing::Test {
 protected:
  Scenario s = load_scenario((kRoot / "scenarios" / "paper-case-1.yaml").string());
  const GameSpec& g = *s.game;
  Context c = paper_context(s);
  analysis::Run run;  // qualified: a fixture inherits ::testing::Test::Run

  // A step as the recorder writes it: edges not jammed are up, costs accumulate.
  void add_step(Mask normal, Mask strong = 0) {
    StepRow r;
    r.k = static_cast<Step>(run.steps.size());
    const int m = g.graph.edge_count();
    r.attack.normal = EdgeSet::from_mask(normal, m);
    r.attack.strong = EdgeSet::from_mask(strong, m);
    r.active = EdgeSet::from_mask(g.graph.all_edges_mask() & ~(normal | strong), m);
    r.components = g.graph.component_count(r.active);
    const double before = run.steps.empty() ? 0.0 : run.steps.back().spent_a;
    r.spent_a = before + g.attacker_cost(r.attack);
    r.supply_a = g.player(Role::attacker).energy.supply(r.k);
    r.supply_d = g.player(Role::defender).energy.supply(r.k);
    run.steps.push_back(r);
  }
  void jam_edge_one_for(int steps) {
    for (int i = 0; i < steps; ++i) add_step(bit(1));
    derive_outcome(run, s);
  }
  Verdict verdict_of(ImplicationId which) {
    for (const CatalogueEntry& e : catalogue())
      if (e.which == which) return judge(evaluate(e, c), run, c);
    throw std::runtime_error("not in the catalogue");
  }
};

TEST_F(HandMadeRun, AConsistentRunPassesEveryCheck) {
  jam_edge_one_for(5);
  for (const TraceCheck& check : trace_checks(run, g, c.facts))
    EXPECT_TRUE(check.passed) << check.id << ": " << check.detail;
}

TEST_F(HandMadeRun, OutcomeIsTheUnionOfTheWindowsActiveGraphs) {
  jam_edge_one_for(30);  // the summary window of Case 1 is 10 steps
  EXPECT_EQ(run.window_length, 10);
  EXPECT_EQ(run.cluster_count(), 2);
  EXPECT_EQ(run.disconnected_steps, 30);
  EXPECT_DOUBLE_EQ(run.spend_rate_a(), 1.0);
  EXPECT_DOUBLE_EQ(run.reserve_a, 1.5 + 1.5 * 30 - 30);
}

TEST_F(HandMadeRun, SpendingAboveTheSupplyBreaksTheEnergyCheck) {
  jam_edge_one_for(3);
  run.steps[1].spent_a = 100.0;
  const TraceCheck check = check_energy(run, g, Role::attacker);
  EXPECT_EQ(check.id, "energy.attacker");
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.detail, HasSubstr("step 1: spent 100 > supply"));
  EXPECT_TRUE(check_energy(run, g, Role::defender).passed);
}

TEST_F(HandMadeRun, AnIncrementThatIsNotTheActionsCostBreaksTheCostCheck) {
  jam_edge_one_for(3);
  run.steps[2].spent_a += 0.5;
  const TraceCheck check = check_costs(run, g);
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.detail, HasSubstr("step 2: increments attacker 1.5"));
}

TEST_F(HandMadeRun, AnEdgeDownThatNobodyJammedBreaksTheLinkCheck) {
  jam_edge_one_for(3);
  run.steps[0].active = EdgeSet::from_mask(0, kMaxMaskBits);
  const TraceCheck check = check_links_jammed(run, g);
  EXPECT_FALSE(check.passed);
  EXPECT_EQ(check.detail, "step 0: edges [0] down but not jammed");
}

TEST_F(HandMadeRun, TheFirstFailureIsTheOneReported) {
  jam_edge_one_for(3);
  run.steps[1].active = EdgeSet::from_mask(0, kMaxMaskBits);
  run.steps[2].active = EdgeSet::from_mask(0, kMaxMaskBits);
  EXPECT_THAT(check_links_jammed(run, g).detail, HasSubstr("step 1:"));
}

TEST_F(HandMadeRun, ADisconnectedGraphWithFewerThanLambdaEdgesDownBreaksTheCutCheck) {
  jam_edge_one_for(3);
  EXPECT_TRUE(check_cut(run, g, c.facts).passed);
  GraphFacts stronger = c.facts;
  stronger.lambda = 2;
  const TraceCheck check = check_cut(run, g, stronger);
  EXPECT_FALSE(check.passed);
  EXPECT_EQ(check.detail, "step 0: 2 components with 1 edges down");
}

TEST_F(HandMadeRun, ARecordedComponentCountOrSummaryThatDisagreesBreaksTheSummaryCheck) {
  jam_edge_one_for(3);
  run.summary_clusters = 3;
  EXPECT_THAT(check_summary(run, g).detail, HasSubstr("the summary gives 3 clusters"));
  run.steps[0].components = 1;
  EXPECT_THAT(check_summary(run, g).detail, HasSubstr("step 0: recorded 1 components"));
}

// Case 1 allows at most Theta_1 = 2 clusters (lem6); one edge jammed keeps 2: consistent.
TEST_F(HandMadeRun, ClustersWithinTheBoundAreConsistent) {
  jam_edge_one_for(20);
  const Verdict v = verdict_of(ImplicationId::lem6);
  EXPECT_EQ(v.verdict, "consistent");
  EXPECT_FALSE(v.loud);
}

// Under (b) the bound is one cluster; jamming one edge for 1 per step is within rho^A = 1.5.
TEST_F(HandMadeRun, ClustersKeptApartWithinTheSupplyContradictAProvenBound) {
  jam_edge_one_for(20);
  c.cond.b = true;
  const Verdict v = verdict_of(ImplicationId::lem6);
  EXPECT_EQ(v.verdict, "inconsistent");
  EXPECT_TRUE(v.loud);
  EXPECT_THAT(v.detail, HasSubstr("keep up forever"));
}

// Both edges jammed: 3 clusters, 2 per step above rho^A = 1.5: the reserve runs out.
TEST_F(HandMadeRun, ClustersKeptApartOnTheReserveAreNotSettled) {
  for (int i = 0; i < 12; ++i) add_step(bit(0) | bit(1));
  derive_outcome(run, s);
  const Verdict v = verdict_of(ImplicationId::lem6);
  EXPECT_EQ(v.verdict, "not settled");
  EXPECT_FALSE(v.loud);
  EXPECT_THAT(v.detail, HasSubstr("a longer run must merge clusters"));
}

TEST_F(HandMadeRun, ARemarkThatDoesNotApplyIsStillComparedWithTheRun) {
  jam_edge_one_for(20);
  c.ratio_bar = 0.5;  // rem2.necessary would imply consensus
  const Verdict v = verdict_of(ImplicationId::rem2_necessary);
  EXPECT_EQ(v.verdict, "not applicable");
  EXPECT_THAT(v.detail, HasSubstr("For comparison: it would imply consensus; the run has 2"));
  EXPECT_THAT(verdict_of(ImplicationId::lem3).detail, IsEmpty());  // not applicable either
}

TEST_F(HandMadeRun, AllApartNeedsEveryEdgeStronglyJammed) {
  jam_edge_one_for(20);
  c.ratio_bar = 2.0;  // lem3.5: n = 3 clusters
  const Verdict v = verdict_of(ImplicationId::lem3_5);
  EXPECT_EQ(v.verdict, "inconsistent");
  EXPECT_THAT(v.detail, HasSubstr("the attacker strongly jammed only []"));
}

TEST_F(HandMadeRun, Lem3NotesADefenderThatWastedEnergy) {
  jam_edge_one_for(20);
  c.cond.a = true;
  run.steps.back().wasted_d = 2.0;
  EXPECT_THAT(verdict_of(ImplicationId::lem3).detail, HasSubstr("this defender wasted 2"));
}

}  // namespace
}  // namespace jamsim::analysis
