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

TEST(JsonCodec, SetIsItsMembersAscending) {
  EXPECT_EQ(codec::set_json(EdgeSet::from_mask(0b1001, 4)).dump(), "[0,3]");
  EXPECT_EQ(codec::set_json(EdgeSet(4)).dump(), "[]");
  EXPECT_EQ(codec::set_json(EdgeSet::from_list({130, 2, 64}, 131)).dump(), "[2,64,130]");
}

TEST(JsonCodec, AttackerActionNamesNodesOnlyInNodeMode) {
  Action a;
  a.normal = EdgeSet::from_mask(0b01, kMaxMaskBits);
  a.strong = EdgeSet::from_mask(0b10, kMaxMaskBits);
  a.normal_nodes = EdgeSet::from_mask(0b100, kMaxMaskBits);
  EXPECT_EQ(codec::action_json(Role::attacker, 4, a, AttackMode::edge).dump(),
            R"({"k":4,"normal":[0],"strong":[1]})");
  EXPECT_EQ(codec::action_json(Role::attacker, 4, a, AttackMode::node).dump(),
            R"({"k":4,"normal":[0],"strong":[1],"normal_nodes":[2],"strong_nodes":[]})");
}

TEST(JsonCodec, DefenderActionIsItsRecoveries) {
  Action a;
  a.recover = EdgeSet::from_mask(0b110, kMaxMaskBits);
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
