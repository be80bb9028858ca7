// Compiled with -ffp-contract=off (agents/CMakeLists.txt): a fused multiply-add would round once
// where the documented formula rounds twice, and change draws on machines that have one.
#include "agents/random.hpp"

namespace jamsim {

double uniform_in(SplitMix64& g, double lo, double hi) {
  const double width = hi - lo;
  for (;;) {
    const double x = lo + width * unit_double(g.next());
    if (x < hi) return x;
  }
}

}  // namespace jamsim
