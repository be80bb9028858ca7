// One run of a study: what identifies it (its point and its replication), the seed derived from
// them, and the values drawn from that seed for the study's `random` keys (docs/studies.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jamsim::study {

// A key path and its value as canonical JSON text (docs/studies.md), which is also YAML: the
// value of the run's override for that key, and the text of its column in the results file.
struct KeyValue {
  std::string key;
  std::string value;

  friend bool operator==(const KeyValue&, const KeyValue&) = default;
};

struct RunPoint {
  std::int64_t id = 0;         // 0 .. N-1: grid (last axis fastest) x zip x replication (innermost)
  std::vector<KeyValue> axes;  // grid axes in file order, then zip axes in file order
  std::int64_t replication = 0;  // 0-based
  std::uint64_t seed = 0;       // a function of the study's seed, the axes and the replication only
  std::vector<KeyValue> drawn;  // the random keys in file order, with their drawn values
};

}  // namespace jamsim::study
