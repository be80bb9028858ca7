// The values of a study's random keys (docs/studies.md, "Draws"), written out by hand from
// SplitMix64 so they are the same with every standard library (std::uniform_*_distribution is not
// specified exactly), and recomputable from the documentation alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "app/study/run_seed.hpp"
#include "app/study/study.hpp"

namespace jamsim::study {

// lo + (hi - lo) * ((u >> 11) * 2^-53) in IEEE double, each operation rounded (no fused
// multiply-add), drawn again until it is below hi (rounding may reach hi). lo < hi, finite.
double draw_uniform(SplitMix64& g, double lo, double hi);
// Uniform in [lo, hi] without bias: with n = hi - lo + 1 (mod 2^64), draw u until
// u >= 2^64 mod n, then lo + u mod n. lo <= hi.
std::int64_t draw_integer(SplitMix64& g, std::int64_t lo, std::int64_t hi);

// The canonical JSON of `key`'s value for the run with seed `run_seed`, from its own stream
// (stream_seed). With `list_length` (the key's base value is a list that long), uniform and
// integers draw each entry in turn from that stream; choice always picks one of its values.
std::string draw(const RandomKey& key, std::uint64_t run_seed,
                 std::optional<std::size_t> list_length);

}  // namespace jamsim::study
