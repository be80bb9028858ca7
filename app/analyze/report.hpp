// The two renderings of an analysis: a stable JSON document (docs/analysis.md) and the human
// report. Both read the same Analysis and write nothing else.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/analyze/implications.hpp"
#include "app/analyze/judge.hpp"
#include "app/analyze/read_trace.hpp"

namespace jamsim::analysis {

struct Analysis {
  const Scenario& scenario;
  const Context& context;
  std::vector<Implication> implications;
  std::optional<Run> run;
  std::vector<Verdict> verdicts;  // with a run: one per implication, in the same order
  // Ids of the proven implications the run contradicts, then "trace.<check>" for failed checks.
  std::vector<std::string> inconsistent;
};

void write_json_report(const Analysis& a, std::ostream& out);
void write_text_report(const Analysis& a, std::ostream& out);

}  // namespace jamsim::analysis
