// `jamsim analyze`: relates a scenario (and, given one, a run's trace) to the paper's theory,
// sections IV-V (docs/analysis.md). It states the graph facts the results are phrased in (lambda,
// node connectivity, Theta, Theta_V), the attacker's energy ratios, conditions (a)/(b) of
// Propositions lem3 and lem6 for the scenario's horizons and periods, and what each result
// implies here; with a trace, the observed outcome and whether the run is consistent with each
// implication. A run inconsistent with a proven implication, or a trace that breaks a fact every
// run must satisfy, is reported loudly (an INCONSISTENT line on `err` as well as in the report);
// the exit status stays 0, because the analysis itself succeeded.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "app/scenario/override.hpp"

namespace jamsim {

struct AnalyzeCommand {
  std::string scenario;
  std::string trace;  // empty: analyse the scenario alone
  bool json = false;  // a stable JSON document (docs/analysis.md) instead of the human report
  std::vector<Override> overrides;  // --set, applied to the scenario as `jamsim run` does
};

// 0 ok; 2 bad input (the scenario does not load, the trace is unreadable, malformed or was
// written for another graph); 1 internal error.
int analyze_command(const AnalyzeCommand& cmd, std::ostream& out, std::ostream& err);

}  // namespace jamsim
