// A run's seed and its random keys' streams (docs/studies.md, "Seeds"): functions of what
// identifies the run (the study's seed, its point's canonical values, its replication), never of
// its position, so a grown study keeps every old run's seed, and a run is the same on any machine.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "agents/random.hpp"
#include "app/study/run_point.hpp"

namespace jamsim::study {

// The first 8 bytes of the SHA-1 digest (FIPS 180-4) of `bytes`, read as a big-endian integer.
std::uint64_t sha1_prefix64(std::string_view bytes);

// The canonical JSON text the run seed hashes: [seed,{"key":value,...},replication] with the
// point's keys sorted by bytes, no spaces, values as their canonical text.
std::string seed_message(std::uint64_t study_seed, const std::vector<KeyValue>& point,
                         std::int64_t replication);
std::uint64_t run_seed(std::uint64_t study_seed, const std::vector<KeyValue>& point,
                       std::int64_t replication);

// The start of a random key's stream: sha1_prefix64 of [run_seed,"key"]. Each key has its own,
// so adding a random key changes no other key's draws.
std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view key);

// SplitMix64 lives in the model layer (agents/random.hpp), where generated networks draw from it.
using jamsim::SplitMix64;

}  // namespace jamsim::study
