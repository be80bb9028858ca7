// Judging a run against an implication. The results are about infinite time; a run is finite.
// A run with more clusters than a result allows contradicts it only when the attacker holds
// them apart at a rate it can keep up forever (its spending over the summary window within its
// supply rho^A); while it spends faster it is living off its reserve, and the run is too short
// to tell ("not settled").
#pragma once

#include <string>

#include "app/analyze/implications.hpp"
#include "app/analyze/read_trace.hpp"

namespace jamsim::analysis {

struct Verdict {
  std::string verdict;  // "not applicable", "no prediction", "consistent", "inconsistent",
                        // "not settled"
  std::string detail;
  bool loud = false;  // an inconsistent proven result: reported on err as well
};

Verdict judge(const Implication& im, const Run& run, const Context& c);

}  // namespace jamsim::analysis
