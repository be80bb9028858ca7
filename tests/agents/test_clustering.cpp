// The end-of-run cluster measures of agents/clustering.hpp: clusters of the active sets of the
// last window, single-linkage groups of the final states, the default tolerance.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "agents/clustering.hpp"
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
