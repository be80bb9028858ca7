// A study as its file describes it (docs/studies.md): the base scenario, the overrides every run
// gets, the axes whose product makes the points, the replications, the seed and the random keys.
// load_study (study_file.hpp) builds it; RunPlan (run_plan.hpp) numbers its runs. Every value is
// kept as canonical JSON text with where it was written, so a run's Override names the line.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jamsim::study {

// The most runs a study may have: a bound on the product, checked as the file is read, so the
// run ids, their arithmetic and a `--list` of them stay well inside 64 bits.
inline constexpr std::int64_t kMaxRuns = 1'000'000'000;

// Where something was written: "file:line:column" (the origin of an Override, error locations),
// and the 1-based line and column alone (0 when unknown).
struct Where {
  std::string origin;
  int line = 0;
  int column = 0;
};

// A value of the study file: canonical JSON (canonical.hpp) and where its text is.
struct Value {
  std::string canonical;
  Where where;
};

// A key path and the value every run gives it (`set`).
struct Setting {
  std::string key;
  Value value;
};

// One axis: its values listed, or an integer range kept as its bounds (never materialised).
struct Axis {
  std::string key;
  Where where;                // of the key
  std::vector<Value> values;  // a listed axis
  bool is_range = false;
  std::int64_t from = 0, to = 0, step = 1;  // a range: from, from+step, ... <= to
  Where range_where;                        // of the range's list

  std::int64_t size() const;
  // The i-th value, 0 <= i < size().
  Value value(std::int64_t i) const;
};

enum class Distribution { uniform, integers, choice };

// One `random` key: drawn afresh for each run from the run's seed (docs/studies.md, "Draws").
struct RandomKey {
  std::string key;
  Where where;  // of the distribution's bounds or choices
  Distribution kind = Distribution::uniform;
  double lo = 0.0, hi = 1.0;         // uniform: [lo, hi)
  std::int64_t first = 0, last = 1;  // integers: [first, last]
  std::vector<Value> choices;        // choice
};

struct Study {
  std::string path;  // the study file as given
  std::string name;
  std::string scenario;  // the base scenario's path, resolved against the study's folder
  Where scenario_where;
  std::vector<Setting> set;  // in file order
  std::vector<Axis> grid;    // in file order (the last varies fastest)
  std::vector<Axis> zip;     // in file order, all of one length
  std::int64_t replications = 1;
  std::uint64_t seed = 0;
  std::vector<RandomKey> random;     // in file order
  std::vector<std::string> metrics;  // in metric_names() order; all of them by default

  // Points of the grid (1 without axes), of the zip (1 without axes), and runs in all.
  std::int64_t grid_points() const;
  std::int64_t zip_points() const;
  std::int64_t run_count() const;
};

}  // namespace jamsim::study
