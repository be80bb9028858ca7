#include "app/analyze/implication_rules.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "agents/connectivity.hpp"

namespace jamsim::analysis {
namespace {

// The paper's rational players (both, or the attacker alone) and its link semantics.
std::string paper_setting_gap(const Context& c, bool need_defender) {
  std::vector<std::string> gaps;
  if (!c.att.paper_player)
    gaps.push_back("the attacker is " + c.att.strategy + ", not rolling-horizon");
  if (need_defender && !c.def.paper_player)
    gaps.push_back("the defender is " + c.def.strategy + ", not rolling-horizon");
  if (!c.paper_link)
    gaps.push_back(
        "the link model does not behave like the paper's (normal jams recoverable, "
        "strong jams not)");
  return fmt::format("{}", fmt::join(gaps, "; "));
}

std::string theta_text(const Context& c, int i, bool nodes) {
  const std::optional<int> v = nodes ? c.facts.theta_nodes_at(i) : c.facts.theta_at(i);
  const std::string name = nodes ? fmt::format("Theta_V,{}", i) : fmt::format("Theta_{}", i);
  return v ? fmt::format("{} = {}", name, *v) : name + " (not computed: n is past the limit)";
}

Forecast nothing(bool holds, std::string here) {
  return Forecast{holds, Prediction::none, 0, std::nullopt, "nothing", std::move(here)};
}

Forecast consensus(bool holds, std::string here) {
  return Forecast{holds, Prediction::consensus, 1, std::nullopt, "consensus", std::move(here)};
}

Forecast all_apart(const Context& c, std::string here) {
  return Forecast{true,
                  Prediction::all_apart,
                  c.facts.n,
                  std::nullopt,
                  fmt::format("n = {} clusters", c.facts.n),
                  std::move(here)};
}

// A necessary condition for consensus not to occur: when it fails, consensus is implied; when it
// holds, nothing is (`holds_text` says why, in the scenario's terms).
Forecast necessary_for_no_consensus(bool holds, std::string holds_text) {
  return holds ? nothing(true, std::move(holds_text))
               : consensus(false, "the agents reach consensus.");
}

// lem6 and its node remark take the strong ratio only under (a)/(b) with the paper's setting.
bool strong_branch(const Context& c) {
  return c.cond.any() && c.att.paper_player && c.def.paper_player && c.paper_link;
}

int theta_index(const Context& c, int limit) {
  return strong_branch(c) ? floor_ratio(c.ratio_bar) : std::min(limit, floor_ratio(c.ratio));
}

const char* condition_name(const Context& c) {
  return c.cond.a ? "(a)" : "(b)";
}

}  // namespace

namespace rules {

// ---------------------------------------------------------------------------------------------
// Premises: each gives why a result does not apply, or "" when the premise holds.

std::string paper_players(const Context& c) {
  return paper_setting_gap(c, true);
}

std::string paper_attacker(const Context& c) {
  return paper_setting_gap(c, false);
}

std::string strong_jam_dearer(const Context& c) {
  if (c.beta_bar > c.beta) return "";
  return fmt::format("the paper assumes betabar^A > beta^A; here {} <= {}", num(c.beta_bar),
                     num(c.beta));
}

std::string condition_a_or_b(const Context& c) {
  return c.cond.any() ? "" : "neither condition (a) nor (b) holds";
}

std::string futile_recoveries_free(const Context&) {
  return "jamsim charges the defender for every recovery, futile or not (MODEL.md "
         "section 2), the energy constraint (en.d) this remark replaces";
}

std::string not_every_edge_affordable(const Context& c) {
  return at_least(c.ratio_bar, c.facts.m)
             ? "rho^A/betabar^A >= |E|: Proposition lem3.5 covers this case (n clusters)"
             : "";
}

std::string not_every_node_affordable(const Context& c) {
  return at_least(c.ratio_bar, c.facts.n)
             ? "rho^A/betabar^A_V >= |V|: the remark assumes otherwise (the attacker can "
               "strongly jam every node)"
             : "";
}

std::string theta_computed(const Context& c) {
  return c.facts.theta
             ? ""
             : fmt::format("Theta was not computed (n = {} > {})", c.facts.n, kMaxThetaAgents);
}

std::string theta_nodes_computed(const Context& c) {
  return c.facts.theta_nodes ? ""
                             : fmt::format("Theta_V was not computed (n = {} > {})", c.facts.n,
                                           kMaxThetaNodesAgents);
}

// ---------------------------------------------------------------------------------------------
// Conditions and predictions.

std::string ratio_at_least_lambda(const Context& c) {
  return fmt::format("{} >= lambda = {}", ratio_text(c, false), c.facts.lambda);
}

std::string strong_ratio_at_least_lambda(const Context& c) {
  return fmt::format("{} >= lambda = {}", ratio_text(c, true), c.facts.lambda);
}

std::string strong_ratio_at_least_edges(const Context& c) {
  return fmt::format("{} >= |E| = {}", ratio_text(c, true), c.facts.m);
}

std::string ratio_at_least_one(const Context& c) {
  return fmt::format("{} >= 1", ratio_text(c, false));
}

std::string strong_ratio_at_least_one(const Context& c) {
  return fmt::format("{} >= 1", ratio_text(c, true));
}

std::string rem2_condition(const Context& c) {
  const bool b_zero = c.cond.b_zero;
  return fmt::format("b {} 0: {} >= lambda = {}", b_zero ? "=" : "!=", ratio_text(c, b_zero),
                     c.facts.lambda);
}

std::string lem6_condition(const Context& c) {
  const int index = theta_index(c, c.facts.m);
  if (strong_branch(c))
    return fmt::format("condition {} holds: Theta_floor({}) = {}", condition_name(c),
                       num(c.ratio_bar), theta_text(c, index, false));
  return fmt::format("{}: Theta_min(|E|, floor({})) = {}",
                     c.cond.any() ? "(a)/(b) hold but the players or links are not the "
                                    "paper's, so the general bound"
                                  : "neither (a) nor (b) holds",
                     num(c.ratio), theta_text(c, index, false));
}

std::string node_lem6_condition(const Context& c) {
  return fmt::format("{}: {}",
                     strong_branch(c) ? "condition (a) or (b) holds" : "(a)/(b) do not apply",
                     theta_text(c, theta_index(c, c.facts.n), true));
}

Forecast lem3_4_prediction(const Context& c) {
  return necessary_for_no_consensus(
      at_least(c.ratio, c.facts.lambda),
      "the attacker can afford to keep a minimum cut jammed forever, so consensus may or may "
      "not be prevented: nothing is implied.");
}

Forecast lem3_prediction(const Context& c) {
  if (at_least(c.ratio_bar, c.facts.lambda)) return nothing(true, "nothing is implied.");
  return consensus(
      false, c.cond.any()
                 ? fmt::format("with condition {}, the agents reach consensus.", condition_name(c))
                 : "were (a) or (b) to hold, the agents would reach consensus.");
}

Forecast lem3_5_prediction(const Context& c) {
  if (!at_least(c.ratio_bar, c.facts.m)) return nothing(false, "nothing is implied.");
  return all_apart(c, fmt::format("the attacker strongly jams all {} edges at every step and the "
                                  "{} agents stay apart.",
                                  c.facts.m, c.facts.n));
}

Forecast lem6_prediction(const Context& c) {
  const std::optional<int> b = c.facts.theta_at(theta_index(c, c.facts.m));
  if (!b)
    return {std::nullopt, Prediction::none, 0,
            std::nullopt, "not computed",   "the bound needs Theta, which was not computed."};
  return {std::nullopt,
          Prediction::at_most,
          *b,
          std::nullopt,
          fmt::format("<= {} cluster{}", *b, *b == 1 ? "" : "s"),
          *b == 1 ? "at most one cluster: the agents reach consensus."
                  : fmt::format("at most {} clusters at infinite time.", *b)};
}

Forecast rem2_necessary_prediction(const Context& c) {
  if (at_least(c.cond.b_zero ? c.ratio_bar : c.ratio, c.facts.lambda))
    return nothing(true, "nothing would be implied.");
  return consensus(false, "without waste, the agents would reach consensus.");
}

Forecast rem2_sufficient_prediction(const Context& c) {
  if (!at_least(c.ratio_bar, c.facts.m)) return nothing(false, "nothing would be implied.");
  return all_apart(c, "the agents would stay apart.");
}

Forecast node_lem3_4_prediction(const Context& c) {
  return necessary_for_no_consensus(at_least(c.ratio, 1.0), "nothing is implied.");
}

Forecast node_lem3_prediction(const Context& c) {
  return necessary_for_no_consensus(at_least(c.ratio_bar, 1.0), "nothing is implied.");
}

Forecast node_lem6_prediction(const Context& c) {
  const int index = theta_index(c, c.facts.n);
  const std::optional<int> b = c.facts.theta_nodes_at(index);
  if (!b)
    return {std::nullopt, Prediction::none, 0,
            std::nullopt, "not computed",   "the bound needs Theta_V, which was not computed."};
  const int bound = std::max(*b, 1);
  const int counted = std::min(c.facts.n, *b + index);
  return {std::nullopt,
          Prediction::at_most,
          bound,
          counted,
          fmt::format("<= {} cluster{}", bound, bound == 1 ? "" : "s"),
          fmt::format("at most {} clusters at infinite time, as the remark states "
                      "(counting the {} attacked agents as clusters: at most {}).",
                      bound, index, counted)};
}

}  // namespace rules
}  // namespace jamsim::analysis
