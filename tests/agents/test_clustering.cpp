// The end-of-run cluster measures of agents/clustering.hpp: clusters of the active sets of the
// last window, single-linkage groups of the final states, the default tolerance.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "agents/clustering.hpp"
#include "agents/random.hpp"
#include "support/graphs.hpp"

namespace jamsim {
namespace {

using test::column;
using ::testing::ElementsAre;

TEST(Clustering, UnionClusters) {
  // 0 - 1 - 2 - 3.
  const Graph g(4, {{0, 1}, {1, 2}, {2, 3}}, {0.2, 0.2, 0.2});
  auto sets = [](std::vector<Mask> masks) {
    std::vector<EdgeSet> out;
    for (const Mask m : masks) out.push_back(EdgeSet::from_mask(m, 3));
    return out;
  };
  EXPECT_THAT(union_clusters(g, sets({0b001, 0b100})),
              ElementsAre(ElementsAre(0, 1), ElementsAre(2, 3)));
  EXPECT_THAT(union_clusters(g, sets({0b001, 0b100, 0b010})), ElementsAre(ElementsAre(0, 1, 2, 3)));
  // The same set twice is the same set once.
  EXPECT_THAT(union_clusters(g, sets({0b010, 0b010})),
              ElementsAre(ElementsAre(0), ElementsAre(1, 2), ElementsAre(3)));
  // No active set: singletons.
  EXPECT_THAT(union_clusters(g, {}),
              ElementsAre(ElementsAre(0), ElementsAre(1), ElementsAre(2), ElementsAre(3)));
}

TEST(Clustering, StateGroupsSingleLinkageChain) {
  // 0 and 2 are 1.0 apart (more than tol) but joined through 1; 3 is far.
  const State x = column({0.0, 0.5, 1.0, 3.0});
  EXPECT_THAT(state_groups(x, 0.6), ElementsAre(ElementsAre(0, 1, 2), ElementsAre(3)));
  // With a smaller tolerance, nobody is joined.
  EXPECT_THAT(state_groups(x, 0.4),
              ElementsAre(ElementsAre(0), ElementsAre(1), ElementsAre(2), ElementsAre(3)));
  // Exactly the distance joins (<=).
  EXPECT_THAT(state_groups(x, 0.5), ElementsAre(ElementsAre(0, 1, 2), ElementsAre(3)));
  // Large enough: one group.
  EXPECT_THAT(state_groups(x, 2.0), ElementsAre(ElementsAre(0, 1, 2, 3)));
}

TEST(Clustering, StateGroupsAreOrderedByFirstMember) {
  const State x = column({5.0, 0.0, 5.0, 0.0, 7.0});
  EXPECT_THAT(state_groups(x, 0.1),
              ElementsAre(ElementsAre(0, 2), ElementsAre(1, 3), ElementsAre(4)));
  // A chain discovered out of order: 3 links 0 and 4 only through itself.
  const State y = column({0.0, 10.0, 20.0, 0.5, 1.0});
  EXPECT_THAT(state_groups(y, 0.5),
              ElementsAre(ElementsAre(0, 3, 4), ElementsAre(1), ElementsAre(2)));
}

TEST(Clustering, StateGroupsUseTheEuclideanNorm) {
  State x(3, 2);
  x << 0, 0,  //
      3, 4,   //
      3, 4.5;
  // |x0 - x1| = 5 exactly; |x1 - x2| = 0.5; |x0 - x2| > 5.
  EXPECT_THAT(state_groups(x, 5.0), ElementsAre(ElementsAre(0, 1, 2)));
  EXPECT_THAT(state_groups(x, 4.99), ElementsAre(ElementsAre(0), ElementsAre(1, 2)));
  // Not the sum of coordinate distances (7) nor the largest coordinate distance (4).
  EXPECT_THAT(state_groups(x, 4.2), ElementsAre(ElementsAre(0), ElementsAre(1, 2)));
}

// one_state_group is what a run asks at every step instead of state_groups(...).size() == 1:
// it must give the same answer on every input, ties at exactly tol included.
TEST(Clustering, OneStateGroupAgreesWithStateGroups) {
  SplitMix64 rng(11);
  for (int trial = 0; trial < 400; ++trial) {
    const auto n = static_cast<Eigen::Index>(1 + rng.next() % 12);
    const auto d = static_cast<Eigen::Index>(1 + rng.next() % 3);
    State x(n, d);
    // Values on a coarse grid (so that distances of exactly tol happen), some spread wide.
    const double scale = trial % 4 == 0 ? 10.0 : 1.0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index c = 0; c < d; ++c)
        x(i, c) = scale * static_cast<double>(rng.next() % 9) / 4.0;
    for (const double tol : {0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 3.0, 100.0})
      EXPECT_EQ(one_state_group(x, tol), state_groups(x, tol).size() == 1)
          << "trial " << trial << " tol " << tol << "\n"
          << x;
  }
}

TEST(Clustering, OneStateGroupOnHandCases) {
  // A chain: each link within tol, the ends not.
  EXPECT_TRUE(one_state_group(column({0.0, 0.5, 1.0}), 0.5));
  EXPECT_FALSE(one_state_group(column({0.0, 0.5, 1.0, 3.0}), 0.6));
  EXPECT_TRUE(one_state_group(column({7.0}), 0.0));
  EXPECT_FALSE(one_state_group(State(0, 1), 1.0));  // no agent: no group, as state_groups says
  // d = 2, no coordinate gap, box diagonal above tol: the pairs decide. (0,0)-(1,1) is sqrt(2)
  // apart, (0,1) links both at distance 1.
  State x(3, 2);
  x << 0, 0,  //
      1, 1,   //
      0, 1;
  EXPECT_TRUE(one_state_group(x, 1.0));
  State y(2, 2);
  y << 0, 0,  //
      1, 1;
  EXPECT_FALSE(one_state_group(y, 1.0));
}

TEST(Clustering, DefaultClusterTolerance) {
  EXPECT_DOUBLE_EQ(default_cluster_tolerance(column({1, 2, 4})), 4e-6);
  State x(3, 2);
  x << 0, 0,  //
      3, 4,   //
      1, 1;
  EXPECT_DOUBLE_EQ(default_cluster_tolerance(x), 6e-6);
  EXPECT_DOUBLE_EQ(default_cluster_tolerance(column({7})), 1e-6);
  EXPECT_DOUBLE_EQ(default_cluster_tolerance(column({2, 2, 2})), 1e-6);
}

}  // namespace
}  // namespace jamsim
