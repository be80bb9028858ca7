// The link model (MODEL.md section 2): the paper's binary model, the SINR model, and the mask forms
// the planner uses, which must give the same answers as is_up/recoverable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <stdexcept>

#include "agents/link_model.hpp"

namespace jamsim {
namespace {

using ::testing::ElementsAre;

constexpr std::array<JamLevel, 3> kLevels = {JamLevel::none, JamLevel::normal, JamLevel::strong};

TEST(LinkModel, LevelNames) {
  EXPECT_STREQ(to_string(JamLevel::none), "none");
  EXPECT_STREQ(to_string(JamLevel::normal), "normal");
  EXPECT_STREQ(to_string(JamLevel::strong), "strong");
}

TEST(BinaryLinkModel, TruthTable) {
  const LinkModel m = LinkModel::binary(3);
  EXPECT_EQ(m.kind(), LinkModel::Kind::binary);
  EXPECT_EQ(m.edges(), 3);
  for (int e = 0; e < 3; ++e) {
    EXPECT_TRUE(m.is_up(e, JamLevel::none, false));
    EXPECT_TRUE(m.is_up(e, JamLevel::none, true));
    EXPECT_FALSE(m.is_up(e, JamLevel::normal, false));
    EXPECT_TRUE(m.is_up(e, JamLevel::normal, true));
    EXPECT_FALSE(m.is_up(e, JamLevel::strong, false));
    EXPECT_FALSE(m.is_up(e, JamLevel::strong, true));

    EXPECT_FALSE(m.recoverable(e, JamLevel::none));  // already up
    EXPECT_TRUE(m.recoverable(e, JamLevel::normal));
    EXPECT_FALSE(m.recoverable(e, JamLevel::strong));
  }
  EXPECT_EQ(m.down_when_quiet().to_mask(), Mask{0});
}

TEST(BinaryLinkModel, MaskForms) {
  const LinkModel m = LinkModel::binary(4);
  // Edge 0 normal, not boosted: down. Edge 1 normal, boosted: up. Edge 2 strong (boosted or not):
  // down. Edge 3 not jammed, boosted: up.
  EXPECT_EQ(m.active(0b0011, 0b0100, 0b1010), Mask{0b1010});
  EXPECT_EQ(m.active(0b0011, 0b0100, 0b1110), Mask{0b1010});
  // E_k = E \ (N u S) u (R n N).
  EXPECT_EQ(m.active(0, 0, 0), Mask{0b1111});
  EXPECT_EQ(m.active(0b1111, 0, 0), Mask{0});
  EXPECT_EQ(m.active(0b1111, 0, 0b0101), Mask{0b0101});
  EXPECT_EQ(m.active(0, 0b1111, 0b1111), Mask{0});
  // Boosts beyond the edges never add bits.
  EXPECT_EQ(m.active(0, 0, ~Mask{0}), Mask{0b1111});
  // Only the normally jammed edges can be recovered.
  EXPECT_EQ(m.recoverable_mask(0b0011, 0b0100), Mask{0b0011});
  EXPECT_EQ(m.recoverable_mask(0, 0b1111), Mask{0});
  EXPECT_EQ(m.recoverable_mask(0, 0), Mask{0});
}

TEST(BinaryLinkModel, NominalPowers) {
  const LinkModel m = LinkModel::binary(2);
  EXPECT_EQ(m.jam_power(JamLevel::none), 0.0);
  EXPECT_EQ(m.jam_power(JamLevel::normal), 1.0);
  EXPECT_EQ(m.jam_power(JamLevel::strong), 2.0);
  EXPECT_EQ(m.tx_power(false), 1.0);
  EXPECT_EQ(m.tx_power(true), 2.0);
  EXPECT_EQ(m.sinr_of(0, JamLevel::normal, true), 0.0);  // not defined for the binary model
}

// Every combination of levels and boosts over `edges` edges: the mask forms agree with is_up and
// recoverable edge by edge.
void expect_masks_agree(const LinkModel& m) {
  const int n = m.edges();
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    Mask normal = 0, strong = 0;
    std::vector<JamLevel> level(static_cast<std::size_t>(n));
    int code = c;
    for (int e = 0; e < n; ++e) {
      level[static_cast<std::size_t>(e)] = kLevels[static_cast<std::size_t>(code % 3)];
      code /= 3;
      if (level[static_cast<std::size_t>(e)] == JamLevel::normal) normal |= bit(e);
      if (level[static_cast<std::size_t>(e)] == JamLevel::strong) strong |= bit(e);
    }
    Mask want_recoverable = 0;
    for (int e = 0; e < n; ++e)
      if (m.recoverable(e, level[static_cast<std::size_t>(e)])) want_recoverable |= bit(e);
    EXPECT_EQ(m.recoverable_mask(normal, strong), want_recoverable) << "combo " << c;
    for (Mask boosted = 0; boosted < bit(n); ++boosted) {
      Mask want = 0;
      for (int e = 0; e < n; ++e)
        if (m.is_up(e, level[static_cast<std::size_t>(e)], (boosted & bit(e)) != 0)) want |= bit(e);
      EXPECT_EQ(m.active(normal, strong, boosted), want) << "combo " << c << " boost " << boosted;
    }
  }
}

TEST(BinaryLinkModel, MaskFormsAgreeWithIsUpEverywhere) {
  expect_masks_agree(LinkModel::binary(3));
}

TEST(SinrLinkModel, DefaultsRestoreNormalButNotStrong) {
  // noise 1, tx 1, boost 2, J normal 1, J strong 4, threshold 1.
  const LinkModel m = LinkModel::sinr(SinrParams{}, 2);
  EXPECT_EQ(m.kind(), LinkModel::Kind::sinr);
  EXPECT_DOUBLE_EQ(m.sinr_of(0, JamLevel::none, false), 1.0);    // 1 / 1
  EXPECT_DOUBLE_EQ(m.sinr_of(0, JamLevel::normal, false), 0.5);  // 1 / 2
  EXPECT_DOUBLE_EQ(m.sinr_of(0, JamLevel::normal, true), 1.0);   // 2 / 2
  EXPECT_DOUBLE_EQ(m.sinr_of(0, JamLevel::strong, false), 0.2);  // 1 / 5
  EXPECT_DOUBLE_EQ(m.sinr_of(0, JamLevel::strong, true), 0.4);   // 2 / 5
  EXPECT_TRUE(m.is_up(0, JamLevel::none, false));                // exactly at the threshold is up
  EXPECT_FALSE(m.is_up(0, JamLevel::normal, false));
  EXPECT_TRUE(m.is_up(0, JamLevel::normal, true));
  EXPECT_FALSE(m.is_up(0, JamLevel::strong, true));
  EXPECT_TRUE(m.recoverable(0, JamLevel::normal));
  EXPECT_FALSE(m.recoverable(0, JamLevel::strong));
  EXPECT_EQ(m.recoverable_mask(0b01, 0b10), Mask{0b01});
  EXPECT_EQ(m.active(0b01, 0b10, 0b11), Mask{0b01});
  EXPECT_EQ(m.down_when_quiet().to_mask(), Mask{0});
  EXPECT_EQ(m.jam_power(JamLevel::none), 0.0);
  EXPECT_EQ(m.jam_power(JamLevel::normal), 1.0);
  EXPECT_EQ(m.jam_power(JamLevel::strong), 4.0);
  EXPECT_EQ(m.tx_power(false), 1.0);
  EXPECT_EQ(m.tx_power(true), 2.0);
  expect_masks_agree(m);
}

TEST(SinrLinkModel, AStrongerBoostRestoresBoth) {
  SinrParams p;
  p.boost_power = 5.0;  // strong: 5 / 5 = 1 >= 1; normal: 5 / 2
  const LinkModel m = LinkModel::sinr(p, 3);
  EXPECT_TRUE(m.recoverable(1, JamLevel::normal));
  EXPECT_TRUE(m.recoverable(1, JamLevel::strong));
  EXPECT_TRUE(m.is_up(2, JamLevel::strong, true));
  EXPECT_FALSE(m.is_up(2, JamLevel::strong, false));
  EXPECT_EQ(m.recoverable_mask(0b001, 0b110), Mask{0b111});
  EXPECT_EQ(m.active(0b001, 0b110, 0b100), Mask{0b100});
  expect_masks_agree(m);
}

TEST(SinrLinkModel, JammingThatDoesNotTakeTheLinkDown) {
  SinrParams p;
  p.jam_normal = 0.0;  // allowed: a silent "normal" jammer
  const LinkModel m = LinkModel::sinr(p, 1);
  EXPECT_TRUE(m.is_up(0, JamLevel::normal, false));
  EXPECT_FALSE(m.recoverable(0, JamLevel::normal));  // up already: nothing to recover
  EXPECT_EQ(m.recoverable_mask(0b1, 0), Mask{0});
}

TEST(SinrLinkModel, PerEdgeGains) {
  SinrParams p;
  p.gains = {1.0, 3.0, 1.0};
  p.jam_gains = {1.0, 1.0, 0.25};
  const LinkModel m = LinkModel::sinr(p, 3);
  // Edge 1: normal 3/2 (up without a boost), strong 3/5 down, boosted 6/5 up.
  EXPECT_DOUBLE_EQ(m.sinr_of(1, JamLevel::normal, false), 1.5);
  EXPECT_DOUBLE_EQ(m.sinr_of(1, JamLevel::strong, true), 1.2);
  EXPECT_TRUE(m.is_up(1, JamLevel::normal, false));
  EXPECT_FALSE(m.recoverable(1, JamLevel::normal));
  EXPECT_TRUE(m.recoverable(1, JamLevel::strong));
  // Edge 2: jam gain 0.25: normal 1/1.25 down, boosted 2/1.25 up; strong 1/2 down, boosted 2/2 up.
  EXPECT_DOUBLE_EQ(m.sinr_of(2, JamLevel::normal, false), 0.8);
  EXPECT_DOUBLE_EQ(m.sinr_of(2, JamLevel::strong, true), 1.0);
  EXPECT_TRUE(m.recoverable(2, JamLevel::normal));
  EXPECT_TRUE(m.recoverable(2, JamLevel::strong));
  // Edge 0 is the default edge.
  EXPECT_TRUE(m.recoverable(0, JamLevel::normal));
  EXPECT_FALSE(m.recoverable(0, JamLevel::strong));
  // All strong: recoverable are edges 1 and 2.
  EXPECT_EQ(m.recoverable_mask(0, 0b111), Mask{0b110});
  // All normal: recoverable are edges 0 and 2 (1 stays up).
  EXPECT_EQ(m.recoverable_mask(0b111, 0), Mask{0b101});
  EXPECT_EQ(m.active(0b111, 0, 0), Mask{0b010});
  expect_masks_agree(m);
}

TEST(SinrLinkModel, DownWhenQuiet) {
  SinrParams p;
  p.gains = {1.0, 0.5};  // edge 1: 0.5 / 1 < 1 even with no jamming
  const LinkModel m = LinkModel::sinr(p, 2);
  EXPECT_EQ(m.down_when_quiet().to_mask(), Mask{0b10});
  EXPECT_TRUE(m.recoverable(1, JamLevel::none));  // a boost (1.0) brings it up
}

TEST(LinkModelDescribe, Binary) {
  EXPECT_THAT(LinkModel::binary(3).describe(),
              ElementsAre("none: no edge goes down", "normal: 3/3 edges down; a boost restores 3/3",
                          "strong: 3/3 edges down; a boost restores 0/3"));
}

TEST(LinkModelDescribe, SinrWithPerEdgeGains) {
  SinrParams p;
  p.gains = {1.0, 3.0};
  // normal: only edge 0 goes down (edge 1 at 1.5), and a boost restores it; strong: both down
  // (0.2, 0.6), a boost restores edge 1 only (0.4, 1.2).
  EXPECT_THAT(LinkModel::sinr(p, 2).describe(),
              ElementsAre("none: no edge goes down", "normal: 1/2 edges down; a boost restores 1/1",
                          "strong: 2/2 edges down; a boost restores 1/2"));
}

TEST(SinrLinkModel, RefusesBadParameters) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad = [](auto change, int edges = 2) {
    SinrParams p;
    change(p);
    EXPECT_THROW((void)LinkModel::sinr(p, edges), std::invalid_argument);
  };
  bad([](SinrParams& p) { p.noise = 0.0; });
  bad([](SinrParams& p) { p.noise = -1.0; });
  bad([&](SinrParams& p) { p.noise = inf; });
  bad([](SinrParams& p) { p.tx_power = 0.0; });
  bad([&](SinrParams& p) { p.boost_power = nan; });
  bad([](SinrParams& p) { p.boost_power = -2.0; });
  bad([](SinrParams& p) { p.threshold = 0.0; });
  bad([](SinrParams& p) { p.jam_normal = -0.5; });
  bad([&](SinrParams& p) { p.jam_strong = inf; });
  bad([&](SinrParams& p) { p.jam_strong = nan; });
  bad([](SinrParams& p) { p.gains = {1.0}; });                // wrong length
  bad([](SinrParams& p) { p.jam_gains = {1.0, 1.0, 1.0}; });  // wrong length
  bad([](SinrParams& p) { p.gains = {1.0, 0.0}; });
  bad([](SinrParams& p) { p.jam_gains = {-1.0, 1.0}; });
  bad([&](SinrParams& p) { p.gains = {1.0, inf}; });
  // And the valid edge cases are accepted.
  SinrParams ok;
  ok.jam_normal = 0.0;
  ok.jam_strong = 0.0;
  EXPECT_NO_THROW((void)LinkModel::sinr(ok, 2));
  ok.gains = {2.0, 3.0};
  ok.jam_gains = {0.5, 0.5};
  EXPECT_NO_THROW((void)LinkModel::sinr(ok, 2));
}

TEST(LinkModel, TabulatedModelAnswersFromItsRuleUnderItsOwnName) {
  // Edge 0 is up unless strongly jammed; edge 1 only when boosted.
  const LinkModel m = LinkModel::tabulated(LinkModel::Kind("test-rule"), 2,
                                           [](int e, JamLevel level, bool boosted) {
                                             return e == 0 ? level != JamLevel::strong : boosted;
                                           });
  EXPECT_STREQ(to_string(m.kind()), "test-rule");
  EXPECT_FALSE(m.kind() == LinkModel::Kind::binary);
  for (const JamLevel level : {JamLevel::none, JamLevel::normal, JamLevel::strong})
    for (const bool boosted : {false, true}) {
      EXPECT_EQ(m.is_up(0, level, boosted), level != JamLevel::strong);
      EXPECT_EQ(m.is_up(1, level, boosted), boosted);
    }
  EXPECT_EQ(m.down_when_quiet().to_mask(), Mask{0b10});
  EXPECT_EQ(m.recoverable_mask(Mask{0}, Mask{0}), Mask{0b10});
  EXPECT_EQ(m.jam_power(JamLevel::strong), 2.0);  // the binary model's nominal units
  // Past 64 edges the table holds every edge: the set forms and is_up agree on edge 99.
  const LinkModel big =
      LinkModel::tabulated(LinkModel::Kind("big"), 100, [](int e, JamLevel level, bool boosted) {
        return e != 99 || level == JamLevel::none || boosted;
      });
  EXPECT_FALSE(big.is_up(99, JamLevel::normal, false));
  EXPECT_TRUE(big.is_up(98, JamLevel::normal, false));
  const EdgeSet jammed = EdgeSet::from_list({70, 99}, 100);
  EXPECT_EQ((EdgeSet::all(100) - big.active(jammed, EdgeSet(100), EdgeSet(100))).to_list(),
            std::vector<int>{99});
  EXPECT_EQ(big.recoverable_edges(jammed, EdgeSet(100)).to_list(), std::vector<int>{99});
  EXPECT_TRUE(big.active(jammed, EdgeSet(100), EdgeSet::from_list({99}, 100)).test(99));
}

}  // namespace
}  // namespace jamsim
