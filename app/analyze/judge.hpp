// Judging a run against an implication. The results are about infinite time; a run is finite.
// A run with more clusters than a result allows contradicts it only when the attacker holds
// them apart at a rate it can keep up forever (its spending over the summary window within its
// supply rho^A); while it spends faster it is living off its reserve, and the run is too short
// to tell ("not settled").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/analyze/implications.hpp"
#include "app/analyze/read_trace.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim::analysis {

// What a judge reads of a run: the same whether it was read back from its trace (outcome_of in
// trace_checks.hpp) or summarised in memory as it ran (run_theory.hpp).
struct Outcome {
  Step steps = 0;                          // steps completed
  std::vector<std::vector<int>> clusters;  // of the union of the window's active graphs
  Step window_length = 0;                  // the window actually covered
  double window_spend_a = 0.0;             // the attacker's spending over it
  double reserve_a = 0.0;                  // what the attacker could still spend at the next step
  double wasted_d = 0.0;                   // the defender's waste, at the last step
  std::optional<StrongGap>
      strong_gap;  // the window's first step without every edge strongly jammed

  int cluster_count() const { return static_cast<int>(clusters.size()); }
  double spend_rate_a() const { return spend_rate(window_spend_a, window_length); }
};

struct Verdict {
  std::string verdict;  // "not applicable", "no prediction", "consistent", "inconsistent",
                        // "not settled"
  std::string detail;
  bool loud = false;  // an inconsistent proven result: reported on err as well
};

Verdict judge(const Implication& im, const Outcome& run, const Context& c);
// The same on a run read back from its trace: judge(im, outcome_of(run, c.g), c).
Verdict judge(const Implication& im, const Run& run, const Context& c);

}  // namespace jamsim::analysis
