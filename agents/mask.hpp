// 64-bit sets of edges or nodes: the exact planner's form (the model's sets are EdgeSets,
// agents/edge_set.hpp). Bit e stands for edge e (node e in node mode), so sets have a total order
// (their integer value) that the planner's tie rules use, and iteration is always ascending.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace jamsim {

using Mask = std::uint64_t;

// Masks are 64-bit words: the exact planner refuses graphs with more edges (or nodes, in node
// mode) at load.
inline constexpr int kMaxMaskBits = 64;

// Without a popcnt instruction in the target (the x86-64 baseline has none), std::popcount is a
// call into libgcc that loops over a byte table; the planner counts bits in its innermost loops,
// where that call was 9% of a decision. The inline bit-parallel count is a few instructions.
inline int popcount(Mask m) {
#if defined(__POPCNT__) || !(defined(__x86_64__) || defined(__i386__))
  return std::popcount(m);
#else
  m = m - ((m >> 1) & 0x5555555555555555ull);
  m = (m & 0x3333333333333333ull) + ((m >> 2) & 0x3333333333333333ull);
  m = (m + (m >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return static_cast<int>((m * 0x0101010101010101ull) >> 56);
#endif
}

inline Mask bit(int i) {
  return Mask{1} << i;
}

inline Mask low_bits(int count) {
  return count >= 64 ? ~Mask{0} : (Mask{1} << count) - 1;
}

template <class F>
void for_each_bit(Mask m, F&& f) {
  while (m != 0) {
    f(std::countr_zero(m));
    m &= m - 1;
  }
}

inline std::vector<int> mask_to_list(Mask m) {
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(popcount(m)));
  for_each_bit(m, [&](int i) { out.push_back(i); });
  return out;
}

inline Mask list_to_mask(const std::vector<int>& items) {
  Mask m = 0;
  for (const int i : items) m |= bit(i);
  return m;
}

}  // namespace jamsim
