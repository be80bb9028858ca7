// The rules of the game as JamGame states them (MODEL.md sections 4 to 6): the attacker's and
// the defender's move lists, their order and affordability, node-mode moves, the budget key of
// the shared move tables, and which opponent moves a decision knows.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "players/game/jam_game.hpp"
#include "support/snapshots.hpp"

namespace jamsim {
namespace {

using test::GameSetup;
using test::make_game;
using test::make_snapshot;

const std::vector<double> kX0{1, 2, 4};

TEST(JamGameRules, AttackerMovesAscendByStrongThenNormalMask) {
  GameSetup g;
  g.attacker = {10, 10, 1, 1};
  const JamGame game(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  std::vector<AttackerMove> moves;
  game.attacker_moves(0, 0.0, moves);
  ASSERT_EQ(moves.size(), 9u);  // 3^m disjoint pairs, all affordable
  for (std::size_t i = 1; i < moves.size(); ++i) {
    const auto prev = std::make_pair(moves[i - 1].action.strong, moves[i - 1].action.normal);
    const auto cur = std::make_pair(moves[i].action.strong, moves[i].action.normal);
    EXPECT_LT(prev, cur);
    EXPECT_EQ(moves[i].action.strong & moves[i].action.normal, 0u);
  }
  EXPECT_EQ(moves.front().action, MaskAction{});
  // With 8 of the 10 spent, a budget of 2 leaves out what costs more.
  game.attacker_moves(0, 8.0, moves);
  EXPECT_EQ(moves.size(), 6u);  // empty, N{0}, N{1}, N{0,1}, S{0}, S{1}
  EXPECT_TRUE(
      std::all_of(moves.begin(), moves.end(), [](const AttackerMove& m) { return m.cost <= 2.0; }));
}

TEST(JamGameRules, TheBudgetKeyDecidesTheMoveList) {
  GameSetup g;
  const auto spec = make_game(g, Graph(4, {{0, 1}, {1, 2}, {2, 3}, {0, 3}}, {0.2, 0.2, 0.2, 0.2}));
  // Normal 1, strong 2: budgets 3 and 3.5 afford the same (|S|, |N|) pairs, 4 affords more.
  EXPECT_EQ(attacker_move_key(*spec, 3.0), (std::vector<int>{3, 1}));
  EXPECT_EQ(attacker_move_key(*spec, 3.5), attacker_move_key(*spec, 3.0));
  EXPECT_EQ(attacker_move_key(*spec, 4.0), (std::vector<int>{4, 2, 0}));
  EXPECT_TRUE(attacker_move_key(*spec, -1.0).empty());
  for (const double budget : {0.0, 1.0, 2.5, 3.0, 4.0, 9.0}) {
    Snapshot s = make_snapshot(spec, Role::attacker, 0, {1, 2, 4, 8});
    s.spent[0] = 1.0 - budget;  // supply at k = 0 is kappa = 1
    const JamGame game(s);
    const auto list = build_attacker_moves(*spec, attacker_move_key(*spec, budget));
    ASSERT_EQ(list->size(), game.all_attacker_moves().size()) << "budget " << budget;
    for (std::size_t i = 0; i < list->size(); ++i) {
      EXPECT_EQ((*list)[i].action, game.all_attacker_moves()[i].action);
      EXPECT_LE((*list)[i].cost, budget + 1e-9);
    }
  }
}

TEST(JamGameRules, NodeModeMovesAreNodePairsWithTheirEdges) {
  GameSetup g;
  g.mode = AttackMode::node;
  g.attacker = {1, 1, 1, 1};
  const JamGame game(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  std::vector<AttackerMove> moves;
  game.attacker_moves(0, 0.0, moves);
  ASSERT_EQ(moves.size(), 4u);  // empty, or one node normally jammed
  EXPECT_EQ(moves[2].action.normal_nodes, 0b010u);
  EXPECT_EQ(moves[2].action.normal, 0b11u);  // node 1 touches both edges
  EXPECT_EQ(moves[2].count, 1);
}

TEST(JamGameRules, DefenderMovesAreAffordableSubsetsOfRecoverableEdges) {
  GameSetup g;
  g.defender = {1, 1, 1, 1};
  const JamGame game(make_snapshot(make_game(g), Role::defender, 0, kX0, 0, 0, Action{}));
  std::vector<Mask> moves;
  MaskAction attack;
  attack.normal = 0b01;
  attack.strong = 0b10;
  game.defender_moves(0, 0.0, attack, moves);
  EXPECT_EQ(moves, (std::vector<Mask>{0, 0b01}));
  game.defender_moves(0, 0.0, to_mask_action(test::normal(0b11)), moves);
  EXPECT_EQ(moves, (std::vector<Mask>{0, 0b01, 0b10}));  // budget 1: one edge at most
  game.defender_moves(1, 0.0, to_mask_action(test::normal(0b11)), moves);
  EXPECT_EQ(moves, (std::vector<Mask>{0, 0b01, 0b10, 0b11}));
}

TEST(JamGameRules, KnownMovesFollowSectionSix) {
  // Case 1 timing: attacker h=3, T=1; defender h=2, T=2.
  GameSetup g;
  g.attacker = {1.5, 1.5, 3, 1};
  g.defender = {0.5, 0.5, 2, 2};
  const auto spec = make_game(g);
  // The attacker at k=0: the defender decides at 0 too, so nothing of it is known.
  const JamGame a0(make_snapshot(spec, Role::attacker, 0, kX0));
  EXPECT_EQ(a0.opponent_free_from(), Step{0});
  EXPECT_EQ(a0.opponent_horizon_end(), 1);
  EXPECT_FALSE(a0.known_move(Role::defender, 0).has_value());
  EXPECT_EQ(a0.opponent_game_end(1), 1);
  EXPECT_EQ(a0.opponent_game_end(2), 2);
  // At k=1 the defender's decision of step 0 covers step 1; its next is at 2.
  Snapshot s1 = make_snapshot(spec, Role::attacker, 1, kX0);
  s1.opponent_commitments = {{1, test::recover(0b01)}};
  const JamGame a1(s1);
  EXPECT_EQ(a1.known_move(Role::defender, 1), to_mask_action(test::recover(0b01)));
  EXPECT_FALSE(a1.known_move(Role::defender, 2).has_value());
  EXPECT_EQ(a1.opponent_horizon_end(), 3);
  // The defender at k=0 sees the attacker's move of step 0 and nothing after it.
  const JamGame d0(make_snapshot(spec, Role::defender, 0, kX0, 0, 0, test::normal(0b10)));
  EXPECT_EQ(d0.known_move(Role::attacker, 0), to_mask_action(test::normal(0b10)));
  EXPECT_FALSE(d0.known_move(Role::attacker, 1).has_value());
  EXPECT_FALSE(d0.known_move(Role::defender, 0).has_value());  // its own moves are free
}

TEST(JamGameRules, AnOpponentWithoutDecisionsIsKnownToDoNothing) {
  GameSetup g;
  g.attacker = {1, 1, 3, 1};
  g.defender.period = std::nullopt;
  const JamGame game(make_snapshot(make_game(g), Role::attacker, 0, kX0));
  EXPECT_FALSE(game.opponent_free_from().has_value());
  for (Step t = 0; t < 3; ++t) EXPECT_EQ(game.known_move(Role::defender, t), MaskAction{});
}

}  // namespace
}  // namespace jamsim
