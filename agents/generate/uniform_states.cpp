#include "agents/generate/uniform_states.hpp"

#include "agents/random.hpp"

namespace jamsim {

State uniform_states(int n, int dim, double lo, double hi, std::uint64_t seed) {
  State x(n, dim);
  SplitMix64 g(seed);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < dim; ++c) x(i, c) = uniform_in(g, lo, hi);
  return x;
}

}  // namespace jamsim
