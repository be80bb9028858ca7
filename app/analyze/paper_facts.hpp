// The scenario in the paper's terms (sections IV-V): the graph facts its results are phrased in,
// each player's timing and energy, conditions (a)/(b) of Propositions lem3 and lem6, and the
// attacker's energy ratios; together, the Context every implication is evaluated in.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"

namespace jamsim::analysis {

// Ratios are compared with an absolute slack so that 0.3 / 0.1 counts as 3 (floating division
// gives 2.9999999999999996), the same slack as the energy test of MODEL.md section 3.
inline constexpr double kSlack = 1e-9;
// Cumulative energies in a trace are sums of many costs; their increments are compared loosely.
inline constexpr double kEnergySlack = 1e-6;

bool at_least(double x, double y);
int floor_ratio(double x);
std::string num(double x);  // as the report prints numbers
std::string group_text(const std::vector<std::vector<int>>& groups);  // "{0,1} {2}"

struct GraphFacts {
  int n = 0;
  int m = 0;
  int lambda = 0;
  int kappa = 0;
  std::optional<std::vector<int>> theta;
  std::optional<std::vector<int>> theta_nodes;

  // Theta_i, with Theta_0 = 1 (the graph is connected) and i past m read as m.
  std::optional<int> theta_at(int i) const;
  std::optional<int> theta_nodes_at(int i) const;
  // The fewest edges that, down at every step of a window, leave `clusters` components there.
  // Without Theta, lambda bounds it from below (enough for the energy arguments it serves).
  int edges_for(int clusters) const;
  // The same in attacked nodes. An attacked node is isolated, so i attacked nodes leave at most
  // Theta_V,i + i components of (V, E_k).
  int nodes_for(int clusters) const;
};

GraphFacts graph_facts(const Graph& graph);

struct PlayerFacts {
  std::string strategy;
  bool paper_player = false;  // rolling-horizon: the paper's player
  bool periodic = false;
  Step period = 0;
  Step offset = 0;
  int horizon = 1;
  double kappa = 0.0;
  double rho = 0.0;
};

PlayerFacts player_facts(const Scenario& s, Role r);
std::string schedule_text(const PlayerFacts& p, const char* tag);

// Conditions (a) and (b) of Propositions lem3 and lem6. The paper's players start together at
// k = 0; with offsets, (a) also asks that the defender decides whenever the attacker does
// (phi^D = phi^A mod T^D), which is what lcm(T^A, T^D) = T^A stands for in its proof.
struct Conditions {
  bool b_zero = false;
  bool periodic = false;
  bool horizon_ok = false;
  Step lcm = 0;
  bool lcm_ok = false;
  bool offsets_ok = false;
  bool defender_periodic = false;
  bool td_one = false;
  bool a = false;
  bool b = false;
  std::string a_text;
  std::string b_text;
  bool any() const { return a || b; }
};

Conditions evaluate_conditions(double b_weight, const PlayerFacts& att, const PlayerFacts& def);

// The paper's link semantics: an unjammed edge is up, a normally jammed edge is down and a boost
// restores it, a strongly jammed edge is down whatever the defender does. The binary model is
// this by definition; an SINR model may or may not be.
bool paper_link(const GameSpec& g);

// Everything an implication is evaluated on. The game is borrowed from the scenario.
struct Context {
  const GameSpec& g;
  GraphFacts facts;
  PlayerFacts att;
  PlayerFacts def;
  Conditions cond;
  bool paper_link = true;
  double beta = 1.0;      // beta^A (beta^A_V in node mode)
  double beta_bar = 1.0;  // betabar^A (betabar^A_V)
  double ratio = 1.0;     // rho^A / beta
  double ratio_bar = 1.0;

  bool node_mode() const { return g.mode == AttackMode::node; }
};

Context paper_context(const Scenario& s);

// "rho^A/beta^A = 1.5/1 = 1.5" (the strong ratio with `strong`; the node symbols in node mode).
std::string ratio_text(const Context& c, bool strong);

}  // namespace jamsim::analysis
