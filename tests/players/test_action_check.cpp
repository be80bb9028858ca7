// The one rule of what a player may do at a step: the sets of an action and its budget.
#include <gtest/gtest.h>

#include <optional>

#include "players/action_check.hpp"

namespace jamsim {
namespace {

using Kind = ActionProblem::Kind;

// A path 0-1-2 (edges 0 = {0,1}, 1 = {1,2}); each player has 3 to spend at step 0, +1 a step.
GameSpec path_game(AttackMode mode) {
  GameSpec g;
  g.graph = Graph(3, {{0, 1}, {1, 2}}, {0.3, 0.3});
  g.link = LinkModel::binary(2);
  g.mode = mode;
  for (PlayerSpec& p : g.players) p.energy = EnergyParams{3.0, 1.0};
  return g;
}

Action attack(Mask normal, Mask strong) {
  Action a;
  a.normal = EdgeSet::from_mask(normal, kMaxMaskBits);
  a.strong = EdgeSet::from_mask(strong, kMaxMaskBits);
  return a;
}

TEST(ActionCheck, ALegalAffordableActionHasNoProblem) {
  const GameSpec g = path_game(AttackMode::edge);
  EXPECT_EQ(check_action(g, Role::attacker, attack(0b01, 0b10), 0.0, 0), std::nullopt);
  Action recover;
  recover.recover = EdgeSet::from_mask(0b11, kMaxMaskBits);
  EXPECT_EQ(check_action(g, Role::defender, recover, 0.0, 0), std::nullopt);
}

TEST(ActionCheck, AnEdgeBothNormalAndStrongIsNotDisjoint) {
  const auto p = check_action_sets(path_game(AttackMode::edge), Role::attacker, attack(0b11, 0b10));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, Kind::not_disjoint);
  EXPECT_EQ(p->which.to_mask(), Mask{0b10});
  EXPECT_EQ(p->first, 1);
  EXPECT_FALSE(p->nodes);
}

TEST(ActionCheck, AnEdgeTheNetworkLacksIsOutOfRange) {
  const GameSpec g = path_game(AttackMode::edge);
  const auto p = check_action_sets(g, Role::attacker, attack(0b100, 0));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, Kind::out_of_range);
  EXPECT_EQ(p->first, 2);
  Action recover;
  recover.recover = EdgeSet::from_mask(0b1000, kMaxMaskBits);
  EXPECT_EQ(check_action_sets(g, Role::defender, recover)->kind, Kind::out_of_range);
}

TEST(ActionCheck, EachRoleTakesOnlyItsOwnSets) {
  const GameSpec g = path_game(AttackMode::edge);
  Action recover;
  recover.recover = EdgeSet::from_mask(0b01, kMaxMaskBits);
  EXPECT_EQ(check_action_sets(g, Role::attacker, recover)->kind, Kind::wrong_role);
  EXPECT_EQ(check_action_sets(g, Role::defender, attack(0b01, 0))->kind, Kind::wrong_role);
}

EdgeSet nodes(Mask m) {
  return EdgeSet::from_mask(m, 3);
}

TEST(ActionCheck, NodeModeEdgeSetsMustBeWhatTheNodesJam) {
  const GameSpec g = path_game(AttackMode::node);
  EXPECT_EQ(check_action_sets(g, Role::attacker, g.node_attack(nodes(0b001), nodes(0b100))),
            std::nullopt);
  Action forged = g.node_attack(EdgeSet::from_mask(0b001, 3), EdgeSet(3));
  forged.strong = EdgeSet::from_mask(0b10, kMaxMaskBits);
  EXPECT_EQ(check_action_sets(g, Role::attacker, forged)->kind, Kind::node_mismatch);
  // Edge mode takes no node sets.
  EXPECT_EQ(check_action_sets(path_game(AttackMode::edge), Role::attacker,
                              g.node_attack(nodes(0b1), nodes(0)))
                ->kind,
            Kind::node_mismatch);
}

TEST(ActionCheck, ANodeBothNormalAndStrongIsNotDisjoint) {
  const GameSpec g = path_game(AttackMode::node);
  const auto p = check_action_sets(g, Role::attacker, g.node_attack(nodes(0b011), nodes(0b010)));
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, Kind::not_disjoint);
  EXPECT_TRUE(p->nodes);
  EXPECT_EQ(p->first, 1);
  Action outside;
  outside.normal_nodes = EdgeSet::from_mask(0b1000, kMaxMaskBits);
  EXPECT_EQ(check_action_sets(g, Role::attacker, outside)->kind, Kind::out_of_range);
}

TEST(ActionCheck, UnaffordableCarriesCostSpentAndSupply) {
  const GameSpec g = path_game(AttackMode::edge);
  // Two strong edges cost 4; at step 1 the supply is 4, 1 already spent.
  const auto p = check_action(g, Role::attacker, attack(0, 0b11), 1.0, 1);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, Kind::unaffordable);
  EXPECT_DOUBLE_EQ(p->cost, 4.0);
  EXPECT_DOUBLE_EQ(p->spent, 1.0);
  EXPECT_DOUBLE_EQ(p->supply, 4.0);
  EXPECT_EQ(check_action(g, Role::attacker, attack(0, 0b11), 0.0, 1), std::nullopt);
}

TEST(ActionCheck, TheSetsAreJudgedBeforeTheBudget) {
  const auto p =
      check_action(path_game(AttackMode::edge), Role::attacker, attack(0b11, 0b11), 100.0, 0);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->kind, Kind::not_disjoint);
}

}  // namespace
}  // namespace jamsim
