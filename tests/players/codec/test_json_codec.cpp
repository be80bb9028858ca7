#include <gtest/gtest.h>

#include "players/codec/json_codec.hpp"

namespace jamsim {
namespace {

TEST(JsonCodec, OneDimensionalStateIsOneNumberPerAgent) {
  State x(3, 1);
  x << 0.5, -1.0, 2.0;
  EXPECT_EQ(codec::state_json(x).dump(), "[0.5,-1.0,2.0]");
}

TEST(JsonCodec, MultiDimensionalStateIsOneListPerAgent) {
  State x(2, 2);
  x << 1.0, 2.0, 3.0, 4.0;
  EXPECT_EQ(codec::state_json(x).dump(), "[[1.0,2.0],[3.0,4.0]]");
}

TEST(JsonCodec, MaskIsItsSetBitsAscending) {
  EXPECT_EQ(codec::mask_json(0b1001).dump(), "[0,3]");
  EXPECT_EQ(codec::mask_json(0).dump(), "[]");
}

TEST(JsonCodec, AttackerActionNamesNodesOnlyInNodeMode) {
  Action a;
  a.normal = 0b01;
  a.strong = 0b10;
  a.normal_nodes = 0b100;
  EXPECT_EQ(codec::action_json(Role::attacker, 4, a, AttackMode::edge).dump(),
            R"({"k":4,"normal":[0],"strong":[1]})");
  EXPECT_EQ(codec::action_json(Role::attacker, 4, a, AttackMode::node).dump(),
            R"({"k":4,"normal":[0],"strong":[1],"normal_nodes":[2],"strong_nodes":[]})");
}

TEST(JsonCodec, DefenderActionIsItsRecoveries) {
  Action a;
  a.recover = 0b110;
  EXPECT_EQ(codec::action_json(Role::defender, 0, a, AttackMode::node).dump(),
            R"({"k":0,"recover":[1,2]})");
}

TEST(JsonCodec, EachScheduleKindHasItsOwnShape) {
  EXPECT_EQ(codec::schedule_json(DecisionSchedule::periodic(3, 1)).dump(),
            R"({"period":3,"offset":1})");
  EXPECT_EQ(codec::schedule_json(DecisionSchedule::explicit_steps({0, 5})).dump(),
            R"({"steps":[0,5]})");
  EXPECT_EQ(codec::schedule_json(DecisionSchedule::never()).dump(), R"({"never":true})");
}

TEST(JsonCodec, ModeAndLinkNamesAreTheScenarioWords) {
  EXPECT_STREQ(to_string(AttackMode::edge), "edge");
  EXPECT_STREQ(to_string(AttackMode::node), "node");
  EXPECT_STREQ(to_string(LinkModel::Kind::binary), "binary");
  EXPECT_STREQ(to_string(LinkModel::Kind::sinr), "sinr");
}

}  // namespace
}  // namespace jamsim
