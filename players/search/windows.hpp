// Tie-safe window arithmetic of the planner's alpha-beta search (players/search/search.hpp):
// the margins that decide when a value can no longer tie with the best, and the mapping of a
// window on a child's w = fl(payoff + V) to a window on V.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace jamsim::search {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Pruning margins. Every value in these games is >= 0 (z >= 0, c <= 0, a, b >= 0), and two values
// tie when they are within kTieTolerance = 1e-9 of the larger. A choice picks a value tied with
// the best, so a max node's value lies in [tie_floor(best), best] and a min node's in
// [best, tie_ceiling(best)]. A candidate below drop_below(alpha) cannot tie with any best >=
// alpha, one above cut_above(beta) with any best <= beta. The margins are 20-30 times the
// tolerance, so rounding in these products cannot matter; bounds are always re-checked where
// they are used, never assumed.
inline double tie_ceiling(double v) {
  return v * (1.0 + 2e-8);
}
inline double tie_floor(double v) {
  return v * (1.0 - 2e-8);
}
inline double drop_below(double alpha) {
  return alpha * (1.0 - 3e-8);
}
inline double cut_above(double beta) {
  return beta * (1.0 + 3e-8);
}

// The spacing of doubles at the largest of three magnitudes (at least the smallest normal). The
// next double above a positive m is the one whose bits are one more (inf after the largest), as
// std::nextafter(m, inf) gives it, without a call into libm (docs/performance.md).
inline double ulp_of(double a, double b, double c) {
  const double m =
      std::max({std::abs(a), std::abs(b), std::abs(c), std::numeric_limits<double>::min()});
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(m) + 1) - m;
}

// A window (lo, hi) on a child's value V.
struct Window {
  double lo;
  double hi;
};

// The window on w = fl(p + V) as a window on V, so that V < lo implies w < low and V > hi
// implies w > high: fl(p + V) is monotone in V, so each bound of V is stepped out (doubling the
// step) until the rounded sum is on the right side. An infinite bound stays infinite.
inline Window child_window(double p, double low, double high) {
  double lo = -kInf;
  if (low > -kInf) {
    lo = low - p;
    for (double step = ulp_of(p, low, lo); p + lo >= low; step *= 2) lo -= step;
  }
  double hi = kInf;
  if (high < kInf) {
    hi = high - p;
    for (double step = ulp_of(p, high, hi); p + hi <= high; step *= 2) hi += step;
  }
  return {lo, hi};
}

}  // namespace jamsim::search
