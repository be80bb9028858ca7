// Which random keys have a list as their base value, and how long (run_plan.hpp, ListLengths):
// read from the YAML of the base scenario and the study's `set`, the later `set` entry first,
// without the scenario's grammar (a key whose value is absent or not a list draws one value).
#pragma once

#include <string>

#include "app/study/run_plan.hpp"
#include "app/study/study.hpp"

namespace jamsim::study {

// `scenario_text` is the base scenario file's text; text the YAML reader refuses gives no lengths
// from the file (the runs' loads report it).
ListLengths list_lengths(const Study& study, const std::string& scenario_text);

}  // namespace jamsim::study
