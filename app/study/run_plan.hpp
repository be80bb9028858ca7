// The runs of a study, numbered (docs/studies.md, "Runs and run ids"): run ids 0 .. N-1 go
// through the grid's product (file order, the last axis fastest), then the zip's points (grid
// outer, zip inner), then the replications (innermost). A run is computed from its id alone in
// O(axes), so a study of any size holds nothing per run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "app/scenario/override.hpp"
#include "app/study/run_point.hpp"
#include "app/study/study.hpp"

namespace jamsim::study {

// For random keys whose base value (the base scenario with `set` applied) is a list: its length,
// so uniform and integers draw every entry (list_lengths.hpp finds them). Other keys draw one
// value.
using ListLengths = std::map<std::string, std::size_t>;

class RunPlan {
 public:
  explicit RunPlan(Study study, ListLengths list_lengths = {});

  const Study& study() const { return study_; }
  std::int64_t run_count() const { return count_; }
  // Throws std::out_of_range unless 0 <= id < run_count().
  RunPoint run(std::int64_t id) const;
  // What the run changes in the base scenario, in the order the loader applies them: `set`,
  // then the axes (grid, then zip), then the drawn values; each with where the study wrote it.
  // The point is one this plan returned (its id finds the values' lines).
  std::vector<Override> overrides(const RunPoint& point) const;

 private:
  // The index of each axis's value (grid axes, then zip axes) at point `id / replications`.
  std::vector<std::int64_t> indices(std::int64_t id) const;
  const Axis& axis(std::size_t i) const;

  Study study_;
  ListLengths list_lengths_;
  std::int64_t count_;
};

}  // namespace jamsim::study
