// The consensus update X[k+1] = (I - L_a(E_k)) X[k] and the disagreement z, on hand examples.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "agents/consensus.hpp"
#include "support/graphs.hpp"

namespace jamsim {
namespace {

using test::column;
using test::path3;

void expect_column(const State& x, std::vector<double> want) {
  ASSERT_EQ(x.rows(), static_cast<Eigen::Index>(want.size()));
  ASSERT_EQ(x.cols(), 1);
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_DOUBLE_EQ(x(static_cast<Eigen::Index>(i), 0), want[i]) << "agent " << i;
}

TEST(Consensus, PathOneEdgeActive) {
  const Graph g = path3();
  State next;
  consensus_step(g, 0b01, column({1, 2, 4}), next);
  // x0 = 1 + 0.25 (2 - 1), x1 = 2 + 0.25 (1 - 2), x2 untouched.
  expect_column(next, {1.25, 1.75, 4.0});
}

TEST(Consensus, PathOtherEdgeActive) {
  const Graph g = path3();
  State next;
  consensus_step(g, 0b10, column({1, 2, 4}), next);
  expect_column(next, {1.0, 2.5, 3.5});
}

TEST(Consensus, PathBothEdgesUseTheStatesOfStepK) {
  const Graph g = path3();
  State next;
  consensus_step(g, 0b11, column({1, 2, 4}), next);
  // x1 = 2 + 0.25 (1 - 2) + 0.25 (4 - 2): both differences read X[k], not a half-updated state.
  expect_column(next, {1.25, 2.25, 3.5});
}

TEST(Consensus, NoActiveEdgeLeavesTheStateAlone) {
  const Graph g = path3();
  State next = column({9, 9, 9});  // overwritten, whatever it held
  consensus_step(g, 0, column({1, 2, 4}), next);
  expect_column(next, {1, 2, 4});
}

TEST(Consensus, PerEdgeWeights) {
  const Graph g(3, {{0, 1}, {1, 2}}, {0.5, 0.1});
  State next;
  consensus_step(g, 0b11, column({0, 2, 12}), next);
  // x0 = 0 + 0.5 * 2 = 1; x1 = 2 - 0.5 * 2 + 0.1 * 10 = 2; x2 = 12 - 0.1 * 10 = 11.
  expect_column(next, {1, 2, 11});
}

TEST(Consensus, EdgeDirectionDoesNotMatter) {
  const Graph a(3, {{0, 1}, {1, 2}}, {0.25, 0.25});
  const Graph b(3, {{1, 0}, {2, 1}}, {0.25, 0.25});
  State na, nb;
  consensus_step(a, 0b11, column({1, 2, 4}), na);
  consensus_step(b, 0b11, column({1, 2, 4}), nb);
  EXPECT_EQ(na, nb);
}

TEST(Consensus, TwoDimensionalStatesUpdateEachCoordinate) {
  const Graph g = path3();
  State x(3, 2);
  x << 0, 0,  //
      4, 2,   //
      8, -4;
  State next;
  consensus_step(g, 0b01, x, next);
  ASSERT_EQ(next.rows(), 3);
  ASSERT_EQ(next.cols(), 2);
  EXPECT_DOUBLE_EQ(next(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(next(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(next(1, 0), 3.0);
  EXPECT_DOUBLE_EQ(next(1, 1), 1.5);
  EXPECT_DOUBLE_EQ(next(2, 0), 8.0);
  EXPECT_DOUBLE_EQ(next(2, 1), -4.0);
  consensus_step(g, 0b11, x, next);
  // x1 = (4, 2) + 0.25 ((0,0) - (4,2)) + 0.25 ((8,-4) - (4,2)) = (4, 0).
  EXPECT_DOUBLE_EQ(next(1, 0), 4.0);
  EXPECT_DOUBLE_EQ(next(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(next(2, 0), 7.0);
  EXPECT_DOUBLE_EQ(next(2, 1), -2.5);
}

TEST(Consensus, AverageIsConservedOnAnyActiveSet) {
  // Fig. 2 graph with unequal weights, d = 2.
  const Graph g(4, {{0, 1}, {1, 2}, {2, 3}, {1, 3}}, {0.3, 0.2, 0.15, 0.1});
  State x(4, 2);
  x << 0, 1,  //
      2, -3,  //
      5, 7,   //
      9, 0.5;
  const Eigen::RowVectorXd mean = x.colwise().mean();
  for (Mask active = 0; active < 16; ++active) {
    State cur = x;
    State next;
    for (int step = 0; step < 5; ++step) {
      consensus_step(g, active, cur, next);
      cur = next;
    }
    const Eigen::RowVectorXd after = cur.colwise().mean();
    EXPECT_NEAR(after(0), mean(0), 1e-12) << "active " << active;
    EXPECT_NEAR(after(1), mean(1), 1e-12) << "active " << active;
  }
}

TEST(Consensus, RepeatedStepsOnAConnectedGraphApproachTheAverage) {
  const Graph g = path3();
  State cur = column({1, 2, 4});
  State next;
  for (int k = 0; k < 200; ++k) {
    consensus_step(g, 0b11, cur, next);
    cur = next;
  }
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(cur(i, 0), 7.0 / 3.0, 1e-12);
}

TEST(Disagreement, ByHand) {
  // (1-2)^2 + (1-4)^2 + (2-4)^2 = 1 + 9 + 4.
  EXPECT_DOUBLE_EQ(disagreement(column({1, 2, 4})), 14.0);
  // 1^2 + 2.25^2 + 1.25^2 = 1 + 5.0625 + 1.5625.
  EXPECT_DOUBLE_EQ(disagreement(column({1.25, 2.25, 3.5})), 7.625);
  EXPECT_DOUBLE_EQ(disagreement(column({3, 3, 3})), 0.0);
  EXPECT_DOUBLE_EQ(disagreement(column({5})), 0.0);
}

TEST(Disagreement, TwoDimensionalIsSquaredEuclidean) {
  State x(3, 2);
  x << 0, 0,  //
      3, 4,   //
      0, 4;
  // |x0-x1|^2 = 25, |x0-x2|^2 = 16, |x1-x2|^2 = 9.
  EXPECT_DOUBLE_EQ(disagreement(x), 50.0);
}

TEST(Disagreement, EqualsTraceOfCompleteGraphLaplacianForm) {
  State x(4, 2);
  x << 0, 1,  //
      2, -3,  //
      5, 7,   //
      9, 0.5;
  const Eigen::Index n = x.rows();
  const Eigen::MatrixXd lc =
      static_cast<double>(n) * Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Ones(n, n);
  EXPECT_NEAR(disagreement(x), (x.transpose() * lc * x).trace(), 1e-9);
}

TEST(Disagreement, ShrinksAfterAStepOnTheHandExample) {
  const Graph g = path3();
  State next;
  consensus_step(g, 0b11, column({1, 2, 4}), next);
  // z_k is measured on X[k+1].
  EXPECT_DOUBLE_EQ(disagreement(next), 7.625);
  consensus_step(g, 0b01, column({1, 2, 4}), next);
  // [1.25, 1.75, 4]: 0.25 + 7.5625 + 5.0625.
  EXPECT_DOUBLE_EQ(disagreement(next), 12.875);
}

// Past kPairwiseDisagreementAgents agents z is n sum ||x_i - mean||^2: the same number as the
// pairs (to rounding), exactly 0 when every agent agrees (the planner relies on it at consensus),
// and the pairs' own double up to the bound (every result so far was computed that way).
TEST(Disagreement, PastThePairwiseBoundItIsTheSameNumberAndExactlyZeroAtConsensus) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  auto pairs = [](const State& x) {
    double z = 0.0;
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      for (Eigen::Index j = i + 1; j < x.rows(); ++j)
        for (Eigen::Index c = 0; c < x.cols(); ++c) z += (x(i, c) - x(j, c)) * (x(i, c) - x(j, c));
    return z;
  };
  for (const Eigen::Index n :
       {Eigen::Index{2}, Eigen::Index{64}, Eigen::Index{65}, Eigen::Index{300}})
    for (const Eigen::Index d : {Eigen::Index{1}, Eigen::Index{3}}) {
      State x(n, d);
      for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = u(rng);
      if (n <= kPairwiseDisagreementAgents)
        EXPECT_EQ(disagreement(x), pairs(x)) << n;
      else
        EXPECT_NEAR(disagreement(x), pairs(x), 1e-12 * pairs(x)) << n;
      x.setConstant(0.1);
      EXPECT_EQ(disagreement(x), 0.0) << n;
    }
}

}  // namespace
}  // namespace jamsim
