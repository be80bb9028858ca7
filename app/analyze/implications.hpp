// The paper's results as a catalogue of implications for a scenario: each entry states a result
// (a proposition with its proof, or a remark without one), the premises under which it applies,
// its condition in the scenario's terms and what it then predicts about the clusters.
// The order of the catalogue is the order of the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/analyze/paper_facts.hpp"

namespace jamsim::analysis {

enum class ImplicationId {
  lem3_4,           // Proposition lem3.4: rho^A/beta^A >= lambda is necessary to prevent consensus
  lem3,             // Proposition lem3: the same with betabar^A under condition (a) or (b)
  lem3_5,           // Proposition lem3.5: rho^A/betabar^A >= |E| keeps all agents apart
  lem6,             // Proposition lem6: the bound on the clusters at infinite time
  rem2_necessary,   // Remark rem2: lem3.4/lem3 if futile recoveries were free
  rem2_sufficient,  // Remark rem2: lem3.5 if futile recoveries were free
  node_lem3_4,      // the node-attack remarks: lem3.4, lem3 and lem6 with nodes for edges
  node_lem3,
  node_lem6,
};

enum class Prediction { none, consensus, at_most, all_apart };

// What a result says for one scenario once its condition is evaluated.
struct Forecast {
  std::optional<bool> condition_holds;  // empty: the result has no yes/no condition (lem6)
  Prediction prediction = Prediction::none;
  int bound = 0;  // the clusters at most (at_most, consensus: 1) or exactly (all_apart: n)
  // node.lem6 only: the bound when the attacked agents count as clusters, as jamsim counts them.
  std::optional<int> counted_bound;
  std::string implies;  // short, for the table
  std::string here;     // what it says for this scenario, in words
};

// A premise of a result: why it does not apply to the scenario, or empty when it holds.
using Premise = std::string (*)(const Context&);

struct CatalogueEntry {
  ImplicationId which;
  const char* id;
  const char* label;  // \label in the paper's source; empty for an unlabelled remark
  const char* source;
  bool proven;      // a proposition (with a proof) rather than a remark
  AttackMode mode;  // the attack the result is about: it never applies in the other mode
  const char* statement;
  std::vector<Premise> premises;  // beyond the attack mode; the first that fails is reported
  std::string (*condition)(const Context&);
  Forecast (*prediction)(const Context&);
};

const std::vector<CatalogueEntry>& catalogue();

// Why the entry does not apply to the scenario (its attack mode, then its premises in order);
// empty when it applies.
std::string why_not(const CatalogueEntry& entry, const Context& c);

// An entry evaluated for one scenario.
struct Implication {
  const CatalogueEntry* entry = nullptr;
  std::string why_not;  // empty when it applies
  std::string condition;
  Forecast forecast;

  bool applies() const { return why_not.empty(); }
  // Counted in attacked nodes rather than edges down.
  bool node_units() const { return entry->mode == AttackMode::node; }
};

Implication evaluate(const CatalogueEntry& entry, const Context& c);
std::vector<Implication> evaluate_catalogue(const Context& c);

}  // namespace jamsim::analysis
