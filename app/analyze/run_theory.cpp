#include "app/analyze/run_theory.hpp"

#include <algorithm>
#include <stdexcept>

#include "app/analyze/paper_facts.hpp"

namespace jamsim::analysis {
namespace {

// An implication that says something about the clusters here: it applies and predicts.
bool predicts(const Implication& im) {
  return im.applies() && im.forecast.prediction != Prediction::none;
}

}  // namespace

Outcome outcome_of(const Scenario& s, const RunSummary& summary) {
  Outcome o;
  o.steps = summary.steps;
  o.clusters = summary.clusters;
  o.window_length = summary.window_length;
  o.window_spend_a = summary.window_spent_attacker;
  // As derive_outcome reads it off the trace: the supply at the next step less what was spent.
  const EnergyParams& energy = s.game->player(Role::attacker).energy;
  o.reserve_a = summary.steps > 0 ? energy.supply(summary.steps) - summary.spent[0] : energy.kappa;
  o.wasted_d = summary.wasted_defender;
  o.strong_gap = summary.strong_gap;
  return o;
}

std::optional<int> predicted_clusters_max(const std::vector<Implication>& implications) {
  std::optional<int> bound;
  for (const Implication& im : implications)
    if (predicts(im)) bound = std::min(bound.value_or(im.forecast.bound), im.forecast.bound);
  return bound;
}

std::string overall_verdict(const std::vector<Implication>& implications,
                            const std::vector<Verdict>& verdicts) {
  if (implications.size() != verdicts.size())
    throw std::invalid_argument("overall_verdict: one verdict per implication");
  bool any = false;
  bool all_hold = true;
  for (std::size_t i = 0; i < implications.size(); ++i) {
    if (verdicts[i].loud) return kInconsistent;
    if (!predicts(implications[i])) continue;
    any = true;
    all_hold = all_hold && verdicts[i].verdict == kConsistent;
  }
  return any && all_hold ? kConsistent : kNotSettled;
}

RunTheory run_theory(const Scenario& s, Step steps, const RunSummary& summary) {
  if (summary.steps > steps)
    throw std::invalid_argument("run_theory: the summary has more steps than the run");
  const Context ctx = paper_context(s);
  const std::vector<Implication> implications = evaluate_catalogue(ctx);
  const Outcome outcome = outcome_of(s, summary);
  RunTheory t;
  t.condition_a = ctx.cond.a;
  t.condition_b = ctx.cond.b;
  t.predicted_clusters_max = predicted_clusters_max(implications);
  for (const Implication& im : implications) t.verdicts.push_back(judge(im, outcome, ctx));
  t.verdict = overall_verdict(implications, t.verdicts);
  return t;
}

}  // namespace jamsim::analysis
