// The study-file checks that need the scenario (docs/studies.md, "Checks against the scenario"):
// a key path the scenario does not have, a value of the wrong type for its key, and a random
// distribution that does not fit its key are errors of the study file (exit 2, nothing runs).
// They are asked of the scenario loader itself, so the study keeps no copy of its schema.
#pragma once

#include <functional>
#include <vector>

#include "app/scenario/override.hpp"
#include "app/study/run_plan.hpp"
#include "app/study/study.hpp"

namespace jamsim::study {

// Loads the base scenario with these overrides applied, throwing the loader's InputError.
using ScenarioCheck = std::function<void(const std::vector<Override>&)>;

// Calls `load` with `set` alone, then with `set` and one more override for each value of each
// axis (a range's first and last value), each choice of a random key, and the draws of run 0 for
// uniform and integers keys. An InputError whose key lies within the overridden key (the key
// itself, key.sub or key[i]) and whose problem is unknown_key or wrong_type becomes an InputError
// of the study file at that value's line; any other error is left to the runs (they are invalid).
void check_study(const Study& study, const ScenarioCheck& load,
                 const ListLengths& list_lengths = {});

}  // namespace jamsim::study
