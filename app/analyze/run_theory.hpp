// The theory's side of one run, in memory: what `jamsim analyze --trace` would say of the run's
// trace, computed from the scenario and the run's summary alone (no trace is written or read).
// The implications and their judge are analyze's own (implications.hpp, judge.hpp); this adds
// the run's overall verdict and the tightest cluster bound (docs/analysis.md, "One run's
// verdict").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/analyze/implications.hpp"
#include "app/analyze/judge.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim::analysis {

inline constexpr const char* kConsistent = "consistent";
inline constexpr const char* kInconsistent = "inconsistent";
inline constexpr const char* kNotSettled = "not settled";

struct RunTheory {
  bool condition_a = false;
  bool condition_b = false;
  std::optional<int> predicted_clusters_max;  // empty: no applicable implication bounds them
  std::string verdict;                        // kConsistent, kInconsistent or kNotSettled
  std::vector<Verdict> verdicts;              // one per catalogue entry, as analyze gives them
};

// What the judge reads of a run, from its summary (equal to outcome_of its trace).
Outcome outcome_of(const Scenario& s, const RunSummary& summary);

// The tightest bound on the clusters that an applicable implication predicts.
std::optional<int> predicted_clusters_max(const std::vector<Implication>& implications);

// The run's verdict from its implications' verdicts (in catalogue order): inconsistent when it
// contradicts a proven result; consistent when at least one implication predicts something and
// every such prediction holds; not settled otherwise.
std::string overall_verdict(const std::vector<Implication>& implications,
                            const std::vector<Verdict>& verdicts);

// `steps` is the length the run was asked for; a summary of more steps is refused
// (std::invalid_argument): it belongs to another run.
RunTheory run_theory(const Scenario& s, Step steps, const RunSummary& summary);

}  // namespace jamsim::analysis
