#include "app/analyze/trace_checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "agents/clustering.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim::analysis {
namespace {

// The first failure says the most: later ones only clear `passed`.
void fail(TraceCheck& c, const std::string& what) {
  if (c.passed) c.detail = what;
  c.passed = false;
}

bool close(double x, double y) {
  return std::abs(x - y) <= kEnergySlack * (1.0 + std::max(std::abs(x), std::abs(y)));
}

EdgeSet jammed_edges(const StepRow& r) {
  return r.attack.normal | r.attack.strong;
}

}  // namespace

void derive_outcome(Run& run, const Scenario& s) {
  const GameSpec& g = *s.game;
  if (run.window <= 0) run.window = summary_window(s);
  const auto total = static_cast<Step>(run.steps.size());
  run.window_length = std::min(run.window, total);
  const auto from = static_cast<std::size_t>(total - run.window_length);
  std::vector<EdgeSet> recent;
  for (std::size_t i = from; i < run.steps.size(); ++i) recent.push_back(run.steps[i].active);
  // No step: the union of no graphs has no edge, so every agent is its own cluster (MODEL.md 9).
  run.clusters = union_clusters(g.graph, recent);
  for (const StepRow& r : run.steps)
    if (!g.graph.connected(r.active)) ++run.disconnected_steps;
  if (const StepRow* last = run.last()) {
    const double before = from > 0 ? run.steps[from - 1].spent_a : 0.0;
    run.window_spend_a = last->spent_a - before;
    run.reserve_a = g.player(Role::attacker).energy.supply(total) - last->spent_a;
  } else {
    run.reserve_a = g.player(Role::attacker).energy.kappa;
  }
}

Outcome outcome_of(const Run& run, const GameSpec& g) {
  Outcome o;
  o.steps = static_cast<Step>(run.steps.size());
  o.clusters = run.clusters;
  o.window_length = run.window_length;
  o.window_spend_a = run.window_spend_a;
  o.reserve_a = run.reserve_a;
  if (const StepRow* last = run.last()) o.wasted_d = last->wasted_d;
  const EdgeSet all = g.graph.all_edges();
  for (auto i = static_cast<std::size_t>(o.steps - o.window_length); i < run.steps.size(); ++i)
    if (run.steps[i].attack.strong != all) {
      o.strong_gap = StrongGap{run.steps[i].k, run.steps[i].attack.strong};
      break;
    }
  return o;
}

TraceCheck check_energy(const Run& run, const GameSpec& g, Role role) {
  const bool attacker = role == Role::attacker;
  TraceCheck c{attacker ? "energy.attacker" : "energy.defender",
               attacker ? "constraint (a)" : "constraint (en.d)",
               attacker ? "the attacker's cumulative spending never exceeds kappa^A + rho^A k"
                        : "the defender's cumulative spending never exceeds kappa^D + rho^D k",
               true, ""};
  const EnergyParams& energy = g.player(role).energy;
  for (const StepRow& r : run.steps) {
    const double spent = attacker ? r.spent_a : r.spent_d;
    if (spent > energy.supply(r.k) + kEnergySlack)
      fail(c,
           fmt::format("step {}: spent {} > supply {}", r.k, num(spent), num(energy.supply(r.k))));
  }
  return c;
}

TraceCheck check_costs(const Run& run, const GameSpec& g) {
  TraceCheck c{"costs", "section II",
               "each step's spending increments are the costs of that step's actions "
               "(and the defender's waste grows by the cost of its futile recoveries)",
               true, ""};
  double spent_a = 0.0;
  double spent_d = 0.0;
  double wasted = 0.0;
  for (const StepRow& r : run.steps) {
    Action defence;
    defence.recover = r.recover;
    const double cost_a = g.attacker_cost(r.attack);
    const double cost_d = g.defender_cost(defence);
    const double waste =
        g.cost_recover *
        (r.recover - g.link.recoverable_edges(r.attack.normal, r.attack.strong)).count();
    if (!close(r.spent_a - spent_a, cost_a) || !close(r.spent_d - spent_d, cost_d) ||
        !close(r.wasted_d - wasted, waste))
      fail(c, fmt::format("step {}: increments attacker {}, defender {}, waste {}; the "
                          "actions cost {}, {}, {}",
                          r.k, num(r.spent_a - spent_a), num(r.spent_d - spent_d),
                          num(r.wasted_d - wasted), num(cost_a), num(cost_d), num(waste)));
    spent_a = r.spent_a;
    spent_d = r.spent_d;
    wasted = r.wasted_d;
  }
  return c;
}

TraceCheck check_links_jammed(const Run& run, const GameSpec& g) {
  TraceCheck c{"links", "section II-A", "every edge that is down was jammed at that step", true,
               ""};
  for (const StepRow& r : run.steps) {
    const EdgeSet unexplained = g.graph.all_edges() - r.active - jammed_edges(r);
    if (unexplained.any())
      fail(c, fmt::format("step {}: edges [{}] down but not jammed", r.k,
                          fmt::join(unexplained.to_list(), ", ")));
  }
  return c;
}

TraceCheck check_cut(const Run& run, const GameSpec& g, const GraphFacts& facts) {
  const bool node_mode = g.mode == AttackMode::node;
  TraceCheck c{"cut", "proof of Proposition lem3.4",
               node_mode ? "every step with a disconnected graph has at least one attacked node"
                         : fmt::format("every step with a disconnected graph has at least "
                                       "lambda = {} edges down",
                                       facts.lambda),
               true, ""};
  for (const StepRow& r : run.steps) {
    const EdgeSet down = g.graph.all_edges() - r.active;
    const int components = g.graph.component_count(r.active);
    if (components <= 1) continue;
    if (node_mode ? (r.attack.normal_nodes | r.attack.strong_nodes).none()
                  : down.count() < facts.lambda)
      fail(c,
           fmt::format("step {}: {} components with {} edges down", r.k, components, down.count()));
  }
  return c;
}

TraceCheck check_summary(const Run& run, const GameSpec& g) {
  TraceCheck c{"summary", "MODEL.md section 9",
               "the summary's clusters and each step's component count match the "
               "active edge sets",
               true, ""};
  for (const StepRow& r : run.steps) {
    const int components = g.graph.component_count(r.active);
    if (components != r.components)
      fail(c, fmt::format("step {}: recorded {} components, the active edges give {}", r.k,
                          r.components, components));
  }
  if (run.summary_clusters && *run.summary_clusters != run.cluster_count())
    fail(c, fmt::format("the summary gives {} clusters, the last {} steps' active edges {}",
                        *run.summary_clusters, run.window_length, run.cluster_count()));
  return c;
}

std::vector<TraceCheck> trace_checks(const Run& run, const GameSpec& g, const GraphFacts& facts) {
  return {check_energy(run, g, Role::attacker),
          check_energy(run, g, Role::defender),
          check_costs(run, g),
          check_links_jammed(run, g),
          check_cut(run, g, facts),
          check_summary(run, g)};
}

}  // namespace jamsim::analysis
