// The metrics a study's results file may hold, in the order of its columns (docs/studies.md):
// the one list that `metrics:` is checked against and the results file writes, read off the
// table of formats in run_metrics.cpp so a metric cannot be named without being computed.
#pragma once

#include <string>
#include <vector>

namespace jamsim::study {

const std::vector<std::string>& metric_names();

}  // namespace jamsim::study
