// What a run shows (its clusters, the attacker's spending) and the facts every run satisfies,
// whatever the players do, checked step by step: a failure means a corrupt trace or a bug.
#pragma once

#include <vector>

#include "app/analyze/judge.hpp"
#include "app/analyze/paper_facts.hpp"
#include "app/analyze/read_trace.hpp"

namespace jamsim::analysis {

// Fills the derived part of `run`: the summary window (the scenario's when the trace has none),
// the clusters over it, the disconnected steps and the attacker's spending rate and reserve.
void derive_outcome(Run& run, const Scenario& s);
// What the judge reads of a run whose outcome is derived.
Outcome outcome_of(const Run& run, const GameSpec& g);

// One function per named check, in the order the report lists them.
TraceCheck check_energy(const Run& run, const GameSpec& g, Role role);
TraceCheck check_costs(const Run& run, const GameSpec& g);
TraceCheck check_links_jammed(const Run& run, const GameSpec& g);
TraceCheck check_cut(const Run& run, const GameSpec& g, const GraphFacts& facts);
TraceCheck check_summary(const Run& run, const GameSpec& g);

std::vector<TraceCheck> trace_checks(const Run& run, const GameSpec& g, const GraphFacts& facts);

}  // namespace jamsim::analysis
