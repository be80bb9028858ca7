// Initial states drawn uniformly (network.x0: {uniform: [lo, hi], seed: s, dim: d}).
#pragma once

#include <cstdint>

#include "agents/consensus.hpp"

namespace jamsim {

// n x dim states, agent by agent and within an agent coordinate by coordinate, each
// uniform_in(g, lo, hi) of one SplitMix64 stream seeded with `seed` (agents/random.hpp).
State uniform_states(int n, int dim, double lo, double hi, std::uint64_t seed);

}  // namespace jamsim
