// The runs of a study as the results code sees them: how many there are and the point of each
// id, computed on demand so that no list of runs is ever held in memory (the study's plan gives
// the function; tests give fakes).
#pragma once

#include <cstdint>
#include <functional>

#include "app/study/run_point.hpp"

namespace jamsim::study {

struct RunSource {
  std::int64_t count = 0;                       // N: the ids are 0 .. N-1
  std::function<RunPoint(std::int64_t id)> at;  // the run with that id, 0 <= id < count
};

}  // namespace jamsim::study
