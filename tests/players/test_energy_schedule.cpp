// Energy budgets (MODEL.md section 3) and decision schedules (section 5).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

#include "players/energy.hpp"
#include "players/schedule.hpp"

namespace jamsim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(EnergyParams, SupplyIsLinear) {
  const EnergyParams p{1.5, 0.5};
  EXPECT_DOUBLE_EQ(p.supply(0), 1.5);
  EXPECT_DOUBLE_EQ(p.supply(1), 2.0);
  EXPECT_DOUBLE_EQ(p.supply(4), 3.5);
}

TEST(EnergyParams, AffordableAtExactlyTheSupply) {
  const EnergyParams p{1.5, 0.5};
  EXPECT_TRUE(p.affordable(0.0, 0, 1.5));
  EXPECT_TRUE(p.affordable(1.0, 0, 0.5));
  EXPECT_FALSE(p.affordable(1.0, 0, 1.0));
  // At step 2 the supply is 2.5.
  EXPECT_TRUE(p.affordable(1.5, 2, 1.0));
  EXPECT_FALSE(p.affordable(1.5, 2, 1.5));
  EXPECT_TRUE(p.affordable(0.0, 0, 0.0));
}

TEST(EnergyParams, AbsoluteToleranceOf1eMinus9) {
  EXPECT_EQ(kEnergyTolerance, 1e-9);
  const EnergyParams p{1.0, 1.0};
  EXPECT_TRUE(p.affordable(0.0, 0, 1.0 + 0.5e-9));
  EXPECT_FALSE(p.affordable(0.0, 0, 1.0 + 2e-9));
  EXPECT_TRUE(p.affordable(2.0, 3, 2.0 + 0.5e-9));  // supply 4
  EXPECT_FALSE(p.affordable(2.0, 3, 2.0 + 2e-9));
  // Absolute, not relative: at a large scale a 1e-6 overdraft is refused (a relative 1e-9 would
  // accept anything up to 1e-3 here).
  const EnergyParams big{1e6, 1.0};
  EXPECT_TRUE(big.affordable(0.0, 0, 1e6));
  EXPECT_FALSE(big.affordable(0.0, 0, 1e6 + 1e-6));
  EXPECT_FALSE(big.affordable(1e6, 0, 1e-6));
}

TEST(EnergyAccount, ChargesTrackSpentAndRefuseOverdrafts) {
  EnergyAccount acc(EnergyParams{1.0, 0.5});
  EXPECT_EQ(acc.spent(), 0.0);
  EXPECT_EQ(acc.wasted(), 0.0);
  EXPECT_DOUBLE_EQ(acc.supply(2), 2.0);
  EXPECT_EQ(acc.params().kappa, 1.0);
  EXPECT_EQ(acc.params().rho, 0.5);

  acc.charge(0, 1.0);  // supply 1
  EXPECT_DOUBLE_EQ(acc.spent(), 1.0);
  EXPECT_FALSE(acc.can_afford(0, 0.5));
  EXPECT_TRUE(acc.can_afford(1, 0.5));  // supply 1.5
  EXPECT_FALSE(acc.can_afford(1, 0.6));
  acc.charge(1, 0.5);
  EXPECT_DOUBLE_EQ(acc.spent(), 1.5);
  // Step 2: supply 2, spent 1.5: 1 is too much, and a refused charge changes nothing.
  try {
    acc.charge(2, 1.0);
    FAIL() << "an unaffordable charge was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("step 2"));
  }
  EXPECT_DOUBLE_EQ(acc.spent(), 1.5);
  acc.charge(2, 0.5);
  EXPECT_DOUBLE_EQ(acc.spent(), 2.0);
  acc.charge(3, 0.0);
  EXPECT_DOUBLE_EQ(acc.spent(), 2.0);
}

TEST(EnergyAccount, ChargeWithinTheTolerance) {
  EnergyAccount acc(EnergyParams{1.0, 1.0});
  EXPECT_NO_THROW(acc.charge(0, 1.0 + 0.5e-9));
  EnergyAccount acc2(EnergyParams{1.0, 1.0});
  EXPECT_THROW(acc2.charge(0, 1.0 + 2e-9), std::logic_error);
  EXPECT_EQ(acc2.spent(), 0.0);
}

TEST(EnergyAccount, WasteAccumulatesSeparately) {
  EnergyAccount acc(EnergyParams{5.0, 1.0});
  acc.charge(0, 2.0);
  acc.add_waste(1.0);
  acc.add_waste(0.5);
  EXPECT_DOUBLE_EQ(acc.wasted(), 1.5);
  EXPECT_DOUBLE_EQ(acc.spent(), 2.0);  // waste is part of what was spent, not extra
}

TEST(DecisionSchedule, PeriodicWithOffset) {
  const DecisionSchedule s = DecisionSchedule::periodic(3, 1);
  EXPECT_EQ(s.kind(), DecisionSchedule::Kind::periodic);
  EXPECT_EQ(s.period(), 3);
  EXPECT_EQ(s.offset(), 1);
  EXPECT_FALSE(s.due(0));
  EXPECT_TRUE(s.due(1));
  EXPECT_FALSE(s.due(2));
  EXPECT_FALSE(s.due(3));
  EXPECT_TRUE(s.due(4));
  EXPECT_TRUE(s.due(7));
  EXPECT_FALSE(s.due(8));

  EXPECT_EQ(s.first_at_or_after(0), std::optional<Step>(1));
  EXPECT_EQ(s.first_at_or_after(1), std::optional<Step>(1));
  EXPECT_EQ(s.first_at_or_after(2), std::optional<Step>(4));
  EXPECT_EQ(s.first_at_or_after(4), std::optional<Step>(4));
  EXPECT_EQ(s.first_at_or_after(5), std::optional<Step>(7));
  EXPECT_EQ(s.next_after(0), std::optional<Step>(1));
  EXPECT_EQ(s.next_after(1), std::optional<Step>(4));
  EXPECT_EQ(s.next_after(4), std::optional<Step>(7));

  // A decision commits up to the step before the next one.
  EXPECT_EQ(s.commitment_end(1, 4), 3);
  EXPECT_EQ(s.commitment_end(4, 4), 6);
  EXPECT_EQ(s.commitment_end(4, 3), 6);
}

TEST(DecisionSchedule, PeriodOneDecidesEveryStep) {
  const DecisionSchedule s = DecisionSchedule::periodic(1, 0);
  for (Step k = 0; k < 5; ++k) {
    EXPECT_TRUE(s.due(k));
    EXPECT_EQ(s.first_at_or_after(k), std::optional<Step>(k));
    EXPECT_EQ(s.next_after(k), std::optional<Step>(k + 1));
    EXPECT_EQ(s.commitment_end(k, 3), k);
  }
}

TEST(DecisionSchedule, PeriodicRefusesBadArguments) {
  EXPECT_THROW((void)DecisionSchedule::periodic(0, 0), std::invalid_argument);
  EXPECT_THROW((void)DecisionSchedule::periodic(2, -1), std::invalid_argument);
}

TEST(DecisionSchedule, ExplicitSteps) {
  const DecisionSchedule s = DecisionSchedule::explicit_steps({0, 1, 4, 6, 9});
  EXPECT_EQ(s.kind(), DecisionSchedule::Kind::explicit_steps);
  EXPECT_THAT(s.steps(), ElementsAre(0, 1, 4, 6, 9));
  EXPECT_TRUE(s.due(0));
  EXPECT_TRUE(s.due(4));
  EXPECT_FALSE(s.due(5));
  EXPECT_FALSE(s.due(10));
  EXPECT_EQ(s.first_at_or_after(2), std::optional<Step>(4));
  EXPECT_EQ(s.first_at_or_after(9), std::optional<Step>(9));
  EXPECT_EQ(s.first_at_or_after(10), std::nullopt);
  EXPECT_EQ(s.next_after(6), std::optional<Step>(9));
  EXPECT_EQ(s.next_after(9), std::nullopt);
  // Up to the next decision; after the last one, to the end of that decision's window.
  EXPECT_EQ(s.commitment_end(0, 3), 0);
  EXPECT_EQ(s.commitment_end(1, 3), 3);
  EXPECT_EQ(s.commitment_end(4, 3), 5);
  EXPECT_EQ(s.commitment_end(6, 3), 8);
  EXPECT_EQ(s.commitment_end(9, 3), 11);  // k + h - 1
  EXPECT_EQ(s.commitment_end(9, 1), 9);
}

TEST(DecisionSchedule, ExplicitStepsStartingLate) {
  const DecisionSchedule s = DecisionSchedule::explicit_steps({3, 5});
  EXPECT_EQ(s.first_at_or_after(0), std::optional<Step>(3));
  EXPECT_FALSE(s.due(0));
  EXPECT_EQ(s.commitment_end(3, 4), 4);
  EXPECT_EQ(s.commitment_end(5, 4), 8);
}

TEST(DecisionSchedule, ExplicitRefusesBadLists) {
  EXPECT_THROW((void)DecisionSchedule::explicit_steps({0, 2, 2}), std::invalid_argument);
  EXPECT_THROW((void)DecisionSchedule::explicit_steps({3, 1}), std::invalid_argument);
  EXPECT_THROW((void)DecisionSchedule::explicit_steps({-1, 2}), std::invalid_argument);
}

TEST(DecisionSchedule, Never) {
  const DecisionSchedule s = DecisionSchedule::never();
  EXPECT_EQ(s.kind(), DecisionSchedule::Kind::never);
  for (Step k = 0; k < 4; ++k) EXPECT_FALSE(s.due(k));
  EXPECT_EQ(s.first_at_or_after(0), std::nullopt);
  EXPECT_EQ(s.next_after(0), std::nullopt);
}

}  // namespace
}  // namespace jamsim
