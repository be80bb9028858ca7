#include "app/analyze/implications.hpp"

#include "app/analyze/implication_rules.hpp"

namespace jamsim::analysis {

const std::vector<CatalogueEntry>& catalogue() {
  using namespace rules;
  constexpr AttackMode edge = AttackMode::edge;
  constexpr AttackMode node = AttackMode::node;
  static const std::vector<CatalogueEntry> entries = {
      {ImplicationId::lem3_4,
       "lem3.4",
       "lem3.4",
       "Proposition lem3.4",
       true,
       edge,
       "A necessary condition for consensus not to occur is rho^A/beta^A >= lambda (lambda the "
       "edge connectivity of G): without recovery the attacker must jam at least lambda edges at "
       "every step to keep the graph disconnected, and it can afford that forever only if "
       "rho^A >= lambda beta^A.",
       {strong_jam_dearer},
       ratio_at_least_lambda,
       lem3_4_prediction},
      {ImplicationId::lem3,
       "lem3",
       "lem3",
       "Proposition lem3",
       true,
       edge,
       "If (a) b = 0, h^D >= h^A and lcm(T^A, T^D) = T^A, or (b) b = 0 and T^D = 1, a necessary "
       "condition for consensus not to occur is rho^A/betabar^A >= lambda: the defender then "
       "wastes no energy and recovers normal jams, so only strong jamming of a cut (lambda edges "
       "at every step) keeps the agents apart.",
       {condition_a_or_b, paper_players, strong_jam_dearer},
       strong_ratio_at_least_lambda,
       lem3_prediction},
      {ImplicationId::lem3_5,
       "lem3.5",
       "lem3.5",
       "Proposition lem3.5",
       true,
       edge,
       "A sufficient condition for all agents not to achieve consensus is rho^A/betabar^A >= "
       "|E|: the attacker can then strongly jam every edge at every step, which maximises its "
       "utility and leaves the defender nothing to recover, so the agents form n clusters.",
       {paper_attacker},
       strong_ratio_at_least_edges,
       lem3_5_prediction},
      {ImplicationId::lem6,
       "lem6",
       "lem6",
       "Proposition lem6",
       true,
       edge,
       "When rho^A/betabar^A < |E|, the number of clusters at infinite time is at most "
       "Theta_floor(rho^A/betabar^A) under condition (a) or (b), and "
       "Theta_min(|E|, floor(rho^A/beta^A)) otherwise, where Theta_i is the most components "
       "(V, E \\ E') has over |E'| = i, and Theta_0 = 1: only edges jammed at every step keep "
       "clusters apart, and only that many can be.",
       {not_every_edge_affordable, strong_jam_dearer, theta_computed},
       lem6_condition,
       lem6_prediction},
      {ImplicationId::rem2_necessary,
       "rem2.necessary",
       "rem2",
       "Remark rem2",
       false,
       edge,
       "If unsuccessful recoveries cost the defender nothing, the necessary condition to prevent "
       "consensus is rho^A/betabar^A >= lambda when b = 0, whatever the horizons and periods, and "
       "rho^A/beta^A >= lambda otherwise.",
       {futile_recoveries_free},
       rem2_condition,
       rem2_necessary_prediction},
      {ImplicationId::rem2_sufficient,
       "rem2.sufficient",
       "rem2",
       "Remark rem2",
       false,
       edge,
       "If unsuccessful recoveries cost the defender nothing, rho^A/betabar^A >= |E| is "
       "still sufficient for the agents to form n clusters.",
       {futile_recoveries_free},
       strong_ratio_at_least_edges,
       rem2_sufficient_prediction},
      {ImplicationId::node_lem3_4,
       "node.lem3.4",
       "",
       "Remark after Remark rem2 (node attack)",
       false,
       node,
       "With node attacks (Remark rem1), the necessary condition of Proposition "
       "lem3.4 becomes rho^A/beta^A_V >= 1: isolating one agent at every step is "
       "enough to prevent consensus.",
       {strong_jam_dearer},
       ratio_at_least_one,
       node_lem3_4_prediction},
      {ImplicationId::node_lem3,
       "node.lem3",
       "",
       "Remark after Remark rem2 (node attack)",
       false,
       node,
       "With node attacks, the necessary condition of Proposition lem3, under "
       "condition (a) or (b), becomes rho^A/betabar^A_V >= 1.",
       {condition_a_or_b, paper_players, strong_jam_dearer},
       strong_ratio_at_least_one,
       node_lem3_prediction},
      {ImplicationId::node_lem6,
       "node.lem6",
       "",
       "Remark after Proposition lem6 (node attack)",
       false,
       node,
       "With node attacks and rho^A/betabar^A_V < |V|, the cluster bounds of Proposition lem6 "
       "become Theta_V,floor(rho^A/betabar^A_V) under condition (a) or (b) and "
       "Theta_V,floor(rho^A/beta^A_V) otherwise, where Theta_V,i is the most components left "
       "after deleting i nodes and their edges. Theta_V does not count the attacked agents; "
       "isolated, each is a cluster of its own in jamsim's count, which can reach "
       "Theta_V,i + i.",
       {not_every_node_affordable, strong_jam_dearer, theta_nodes_computed},
       node_lem6_condition,
       node_lem6_prediction},
  };
  return entries;
}

std::string why_not(const CatalogueEntry& entry, const Context& c) {
  if (entry.mode != c.g.mode)
    return c.node_mode() ? "the attacker jams nodes (node mode): see the node-attack remarks"
                         : "the attacker jams edges (edge mode)";
  for (const Premise premise : entry.premises)
    if (std::string reason = premise(c); !reason.empty()) return reason;
  return "";
}

Implication evaluate(const CatalogueEntry& entry, const Context& c) {
  return Implication{&entry, why_not(entry, c), entry.condition(c), entry.prediction(c)};
}

std::vector<Implication> evaluate_catalogue(const Context& c) {
  std::vector<Implication> out;
  for (const CatalogueEntry& entry : catalogue()) out.push_back(evaluate(entry, c));
  return out;
}

}  // namespace jamsim::analysis
