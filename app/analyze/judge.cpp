#include "app/analyze/judge.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "app/analyze/trace_checks.hpp"

namespace jamsim::analysis {
namespace {

std::string observed_text(const Outcome& run) {
  const int clusters = run.cluster_count();
  return fmt::format("{} cluster{} {}", clusters, clusters == 1 ? "" : "s",
                     group_text(run.clusters));
}

bool is_remark_rem2(const Implication& im) {
  return im.entry->which == ImplicationId::rem2_necessary ||
         im.entry->which == ImplicationId::rem2_sufficient;
}

Verdict not_applicable(const Implication& im, const Outcome& run) {
  Verdict v{"not applicable", "", false};
  // Remark rem2 never applies in jamsim; what it would say is still worth comparing.
  if (im.forecast.prediction != Prediction::none && is_remark_rem2(im))
    v.detail = fmt::format("For comparison: it would imply {}; the run has {}.",
                           im.forecast.implies, observed_text(run));
  return v;
}

// The proof of Proposition lem3.5 says the attacker strongly jams every edge at every step.
Verdict judge_all_apart(const Implication& im, const Outcome& run, const Context& c) {
  if (run.cluster_count() == c.facts.n)
    return {"consistent", fmt::format("All {} agents stay apart.", c.facts.n), false};
  std::string when;
  if (run.strong_gap)
    when = fmt::format(" At step {} the attacker strongly jammed only [{}].", run.strong_gap->k,
                       fmt::join(run.strong_gap->strong.to_list(), ", "));
  return {"inconsistent",
          fmt::format("The run has {}, fewer than n = {}.{}", observed_text(run), c.facts.n, when),
          im.entry->proven};
}

// node.lem6: the run may exceed the remark's bound and still respect the one that counts each
// attacked agent as a cluster of its own.
std::string counting_note(const Implication& im, int clusters) {
  if (!im.forecast.counted_bound || clusters > *im.forecast.counted_bound) return "";
  return fmt::format(
      " Counted as jamsim counts clusters, with each attacked agent a cluster of "
      "its own, the bound is {}, which the run respects: the remark's Theta_V "
      "leaves the attacked agents out.",
      *im.forecast.counted_bound);
}

// More clusters than the bound: sustainable (inconsistent) or on the reserve (not settled).
Verdict judge_over_bound(const Implication& im, const Outcome& run, const Context& c) {
  const int clusters = run.cluster_count();
  const double rho = c.att.rho;
  const double rate = run.spend_rate_a();
  const int units = im.node_units() ? c.facts.nodes_for(clusters) : c.facts.edges_for(clusters);
  const double c_min = units * std::min(c.beta, c.beta_bar);
  const char* what = im.node_units() ? (units == 1 ? "attacked node" : "attacked nodes")
                                     : (units == 1 ? "edge down" : "edges down");
  const std::string counting = counting_note(im, clusters);
  const std::string base = fmt::format(
      "The run has {}, more than the {} allowed. Over the last {} steps the attacker "
      "spent {} per step (rho^A = {}); keeping {} clusters apart takes at least {} {} "
      "at every step, at least {} per step.",
      observed_text(run), im.forecast.bound, run.window_length, num(rate), num(rho), clusters,
      units, what, num(c_min));
  if (rate <= rho + kSlack)
    return {
        "inconsistent",
        base + " That is a rate it can keep up forever, so the clusters need not merge." + counting,
        im.entry->proven};
  const double reserve = std::max(run.reserve_a, 0.0);
  if (c_min > rho + kSlack)
    return {"not settled",
            base +
                fmt::format(" That is more than its supply: its reserve ({}) lasts at most {} more "
                            "steps of it, so a longer run must merge clusters.",
                            num(reserve), std::floor(reserve / (c_min - rho))) +
                counting,
            false};
  return {"not settled",
          base +
              fmt::format(" It draws on its reserve ({}, about {} more steps at this rate); a "
                          "cheaper attack could be sustained, and whether the defender then "
                          "reunites the agents is what the result claims: run longer to tell.",
                          num(reserve), std::floor(reserve / (rate - rho))) +
              counting,
          false};
}

// The proof of Proposition lem3 says the defender wastes nothing under (a) or (b).
void note_waste(const Implication& im, const Outcome& run, Verdict& v) {
  if (im.entry->which != ImplicationId::lem3 || !im.applies() || run.steps == 0) return;
  const double wasted = run.wasted_d;
  if (wasted > kEnergySlack)
    v.detail += fmt::format(
        " Note: its proof says the defender wastes no energy under (a) or "
        "(b); this defender wasted {}.",
        num(wasted));
}

Verdict judge_prediction(const Implication& im, const Outcome& run, const Context& c) {
  if (!im.applies()) return not_applicable(im, run);
  switch (im.forecast.prediction) {
    case Prediction::none:
      return {"no prediction",
              "The result implies nothing here; the run has " + observed_text(run) + ".", false};
    case Prediction::all_apart:
    case Prediction::consensus:
    case Prediction::at_most:
      break;
  }
  // Every agent is its own cluster after no step (MODEL.md section 9): nothing was observed.
  if (run.steps == 0) return {"not settled", "The run completed no step: run it to tell.", false};
  if (im.forecast.prediction == Prediction::all_apart) return judge_all_apart(im, run, c);
  if (run.cluster_count() > im.forecast.bound) return judge_over_bound(im, run, c);
  return {"consistent",
          im.forecast.prediction == Prediction::consensus
              ? "The agents are in one cluster (the union of the last " +
                    std::to_string(run.window_length) + " active graphs is connected)."
              : fmt::format("The run has {} <= {}.", observed_text(run), im.forecast.bound),
          false};
}

}  // namespace

Verdict judge(const Implication& im, const Outcome& run, const Context& c) {
  Verdict v = judge_prediction(im, run, c);
  note_waste(im, run, v);
  return v;
}

Verdict judge(const Implication& im, const Run& run, const Context& c) {
  return judge(im, outcome_of(run, c.g), c);
}

}  // namespace jamsim::analysis
