// Which runs of a study this invocation runs (docs/studies.md, "Selections"): `--runs 3,5-9`,
// `--shard I/N` (the ids congruent to I-1 modulo N), both (their intersection) or all. Kept as
// ranges and a stride, never as a list of ids, so a selection of a huge study stays small.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jamsim::study {

class Selection {
 public:
  Selection() = default;  // every run
  // Throws InputError (its file being the option's name) for an empty item, a range whose end
  // is before its start, or an id outside 0 .. count-1.
  static Selection runs(std::string_view text, std::int64_t count);
  static Selection shard(std::string_view text);
  // The runs in both.
  Selection operator&(const Selection& other) const;

  bool contains(std::int64_t id) const;
  // The smallest selected id >= from and < count, if any.
  std::optional<std::int64_t> next(std::int64_t from, std::int64_t count) const;
  // How many ids of 0 .. count-1 are selected.
  std::int64_t size(std::int64_t count) const;
  // "all", "runs 3,5-9", "shard 1/4" or "runs 3,5-9, shard 1/4": recorded in the manifest.
  std::string describe() const;
  bool all() const { return ranges_.empty() && shards_ == 1; }

 private:
  std::vector<std::pair<std::int64_t, std::int64_t>> ranges_;  // sorted, disjoint, inclusive;
                                                               // empty: every id
  std::int64_t shard_ = 0;                                     // 0-based residue
  std::int64_t shards_ = 1;                                    // modulus
};

}  // namespace jamsim::study
