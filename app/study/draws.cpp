// Compiled with -ffp-contract=off (app/CMakeLists.txt): a fused multiply-add would round once
// where the documented formula rounds twice, and change draws on machines that have one. The
// uniform draw is the model layer's (agents/random.cpp, compiled the same way), shared with the
// generated networks.
#include "app/study/draws.hpp"

#include <cmath>

#include "app/study/canonical.hpp"

namespace jamsim::study {

double draw_uniform(SplitMix64& g, double lo, double hi) {
  return uniform_in(g, lo, hi);
}

std::int64_t draw_integer(SplitMix64& g, std::int64_t lo, std::int64_t hi) {
  const std::uint64_t n = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
  if (n == 0) return static_cast<std::int64_t>(g.next());  // the whole 64-bit range
  // [2^64 mod n, 2^64) holds a whole number of each residue, so u mod n is uniform there.
  const std::uint64_t threshold = (0 - n) % n;
  for (;;) {
    const std::uint64_t u = g.next();
    if (u >= threshold) return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + u % n);
  }
}

namespace {

std::string one(const RandomKey& key, SplitMix64& g) {
  switch (key.kind) {
    case Distribution::uniform:
      return canonical_number(draw_uniform(g, key.lo, key.hi));
    case Distribution::integers:
      return canonical_integer(draw_integer(g, key.first, key.last));
    case Distribution::choice:
      break;
  }
  const auto last = static_cast<std::int64_t>(key.choices.size()) - 1;
  return key.choices[static_cast<std::size_t>(draw_integer(g, 0, last))].canonical;
}

}  // namespace

std::string draw(const RandomKey& key, std::uint64_t run_seed,
                 std::optional<std::size_t> list_length) {
  SplitMix64 g(stream_seed(run_seed, key.key));
  if (!list_length || key.kind == Distribution::choice) return one(key, g);
  std::string out = "[";
  for (std::size_t i = 0; i < *list_length; ++i) {
    if (i > 0) out += ',';
    out += one(key, g);
  }
  return out + "]";
}

}  // namespace jamsim::study
