// The two forms of `jamsim trace diff`'s result (docs/trace.md, "Comparing two traces"): a text
// report for a person and a JSON document for a program (the same facts).
#pragma once

#include <ostream>

#include "app/trace/trace_diff.hpp"

namespace jamsim {

void print_trace_diff(const TraceDiff& diff, std::ostream& out);
TraceRecord::Json trace_diff_json(const TraceDiff& diff);

}  // namespace jamsim
