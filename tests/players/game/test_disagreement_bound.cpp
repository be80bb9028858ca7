// The planner's ceiling on later z (players/game/disagreement_bound.hpp), against consensus_step
// and disagreement themselves: along random runs of active sets it must hold for every state
// reached, near agreement at a large magnitude too, where each update rounds the differences; and
// it must stay close to z itself, or the planner's pruning on it would quietly stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "agents/consensus.hpp"
#include "players/game/disagreement_bound.hpp"
#include "support/random_game.hpp"

namespace jamsim {
namespace {

using test::pick;
using test::uniform;

TEST(DisagreementCeiling, HoldsAlongRandomRunsAndStaysCloseToZ) {
  std::mt19937 rng(20261219);
  for (int run = 0; run < 3000; ++run) {
    const int n = pick(rng, 2, 8);
    const int d = pick(rng, 1, 2);
    const Graph g = test::random_graph(rng, n, n * (n - 1) / 2);  // weights sum below 1
    State x(n, d);
    const bool near = run % 2 == 0;
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < d; ++c)
        x(i, c) = near ? 0x1p20 + pick(rng, 0, 6) * 0x1p-32 : uniform(rng, -8.0, 8.0);
    const double z0 = disagreement(x);
    const double m = x.cwiseAbs().maxCoeff();
    const int most = max_degree(n, g.edges());
    const int stages = pick(rng, 1, 6);
    if (!near) {
      EXPECT_LE(disagreement_ceiling(z0, m, n, d, most, stages), z0 * (1.0 + 1e-9));
    }
    State next;
    for (int s = 1; s <= stages; ++s) {
      const auto active = static_cast<Mask>(pick(rng, 0, 1 << std::min(g.edge_count(), 20)));
      consensus_step(g, active & g.all_edges_mask(), x, next);
      x = next;
      ASSERT_LE(disagreement(x), disagreement_ceiling(z0, m, n, d, most, s))
          << "run " << run << ", stage " << s;
    }
  }
}

TEST(DisagreementCeiling, IsInfiniteForStatesThatAreNotFinite) {
  EXPECT_TRUE(std::isinf(disagreement_ceiling(1.0, INFINITY, 3, 1, 2, 1)));
  EXPECT_TRUE(std::isinf(disagreement_ceiling(NAN, 1.0, 3, 1, 2, 1)));
  EXPECT_EQ(disagreement_ceiling(0.0, 0.0, 3, 1, 2, 4), 0.0);
}

}  // namespace
}  // namespace jamsim
