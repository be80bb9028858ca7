// The pieces the catalogue of implications (implications.cpp) is made of: premises, conditions
// and predictions, each a function of the scenario's Context. Shared by several entries where the
// paper's results share them (the edge results and their node-attack remarks).
#pragma once

#include <string>

#include "app/analyze/implications.hpp"

namespace jamsim::analysis::rules {

// Premises: why a result does not apply, or "" when the premise holds.
std::string paper_players(const Context& c);      // both players rolling-horizon, the paper's links
std::string paper_attacker(const Context& c);     // the attacker rolling-horizon, the paper's links
std::string strong_jam_dearer(const Context& c);  // betabar^A > beta^A
std::string condition_a_or_b(const Context& c);
std::string futile_recoveries_free(const Context& c);     // never holds in jamsim (MODEL.md 2)
std::string not_every_edge_affordable(const Context& c);  // rho^A/betabar^A < |E|
std::string not_every_node_affordable(const Context& c);  // rho^A/betabar^A_V < |V|
std::string theta_computed(const Context& c);
std::string theta_nodes_computed(const Context& c);

// Conditions, in the scenario's numbers.
std::string ratio_at_least_lambda(const Context& c);
std::string strong_ratio_at_least_lambda(const Context& c);
std::string strong_ratio_at_least_edges(const Context& c);
std::string ratio_at_least_one(const Context& c);
std::string strong_ratio_at_least_one(const Context& c);
std::string rem2_condition(const Context& c);
std::string lem6_condition(const Context& c);
std::string node_lem6_condition(const Context& c);

// Predictions.
Forecast lem3_4_prediction(const Context& c);
Forecast lem3_prediction(const Context& c);
Forecast lem3_5_prediction(const Context& c);
Forecast lem6_prediction(const Context& c);
Forecast rem2_necessary_prediction(const Context& c);
Forecast rem2_sufficient_prediction(const Context& c);
Forecast node_lem3_4_prediction(const Context& c);
Forecast node_lem3_prediction(const Context& c);
Forecast node_lem6_prediction(const Context& c);

}  // namespace jamsim::analysis::rules
