// The one random number generator of the model's inputs (generated networks, drawn states) and of
// a study's draws: SplitMix64 and a documented double built from it, written out by hand so the
// values are the same with every standard library (std::uniform_real_distribution and the other
// std distributions are not specified exactly) and recomputable from docs/scenario.md alone.
#pragma once

#include <cstdint>

namespace jamsim {

// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014; the reference code is Vigna's splitmix64.c):
// 64-bit state, each call adds the golden gamma and mixes.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

// (u >> 11) * 2^-53: the 53 high bits of one draw, exactly, in [0, 1).
inline double unit_double(std::uint64_t u) {
  return static_cast<double>(u >> 11) * 0x1p-53;
}

// lo + (hi - lo) * unit_double(g.next()) in IEEE double, each operation rounded (no fused
// multiply-add), drawn again until it is below hi (rounding may reach hi). lo < hi, finite.
double uniform_in(SplitMix64& g, double lo, double hi);

}  // namespace jamsim
