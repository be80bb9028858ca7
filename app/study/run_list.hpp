// `jamsim sweep STUDY --list`: one line per run, nothing run (docs/studies.md, "Listing runs").
#pragma once

#include <ostream>
#include <string>

#include "app/study/run_plan.hpp"

namespace jamsim::study {

// "<id> <key>=<value> ... replication=<r> seed=<seed>": the point's axes in the study's order,
// values in canonical JSON, the seed in decimal.
std::string run_list_line(const RunPoint& point);
// Every run in id order, one line each; throws std::ios_base::failure when a write fails.
void write_run_list(std::ostream& out, const RunPlan& plan);

}  // namespace jamsim::study
