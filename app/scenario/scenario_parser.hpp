// The scenario grammar's parser, shared by the files that hold its sections: scenario_loader.cpp
// (the top level, players, external peers, planner and summary), scenario_network.cpp (agents,
// edges, weights, x0, the link model, and the bounds that keep a run's numbers finite) and
// scenario_script.cpp (decision schedules and scripts). Internal to them: the public entry points
// are load_scenario and parse_scenario in scenario.hpp.
#pragma once

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agents/generate/generate_network.hpp"
#include "app/scenario/endpoint.hpp"
#include "app/scenario/override.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/yaml_reader.hpp"
#include "players/action_check.hpp"

namespace jamsim::scenario_detail {

using yaml::child_path;
using yaml::clip;
using yaml::closest;
using yaml::describe;
using yaml::Fields;
using yaml::format_number;
using yaml::is_int_literal;
using yaml::item_path;
using yaml::join;
using yaml::NumParse;
using yaml::parse_double;
using yaml::Reader;
using yaml::Val;

// ---------------------------------------------------------------------------------------------
// The scenario, section by section.

struct ScriptEntry {
  Step k = 0;
  Action action;
  Val entry;
  Val k_val;
};

// The keys the overflow bounds name, kept as they are read.
struct EnergyVals {
  Val kappa;
  Val rho;
};
struct OverflowKeys {
  std::optional<Val> x0;
  std::optional<Val> a;
  std::optional<Val> b;
  std::array<std::optional<EnergyVals>, 2> energy;
  std::vector<Val> costs;
};

// The root of a scenario file: its one document, a map; the overrides applied to it
// (scenario_overrides.cpp), each attributed in `r` to its origin.
Val scenario_root(const Reader& r, const std::string& text);
YAML::Node apply_overrides(Reader& r, const Val& root, const std::vector<Override>& overrides);

class ScenarioParser {
 public:
  ScenarioParser(const std::string& text, const std::string& path,
                 const std::vector<Override>& overrides = {});

  Scenario parse();

 private:
  // scenario_loader.cpp: the document, the network's keys, players and external peers.
  Val load_root();
  void parse_network(const Val& v);
  void parse_swarm_dynamics(const Fields& net);
  ExternalPeerConfig parse_peer(const Fields& f, bool may_fall_back);
  void parse_utility(const Val& v);
  PlayerConfig parse_player(Role role, const Val& v);
  void parse_mode(const Val& mode);
  void parse_energy_and_cost(Role role, const Fields& pf, bool none, PlayerSpec& ps);
  void parse_horizon_and_schedule(const Fields& pf, const StrategyTraits& traits, bool fallback_rh,
                                  const std::string& strategy, PlayerSpec& ps) const;
  void parse_player_script(Role role, const Fields& pf, PlayerConfig& config,
                           const std::string& strategy, const PlayerSpec& ps) const;
  PeerEndpoint check_endpoint(const Val& v) const;
  std::string parse_token(const Val& v) const;
  void parse_planner(const Val& v, PlannerOptions& into) const;
  void parse_player_planners(const std::optional<Val>& top);
  void refuse_unplayable_graph(Role role, PlannerMethod method, const std::optional<Val>& planner);
  void parse_summary(const Val& v);

  // scenario_network.cpp: agents, edges, weights, x0, the link model, and the overflow bounds.
  int n() const { return agents_; }
  int m() const { return static_cast<int>(edges_.size()); }
  std::string agent_label(int i) const;
  std::string edge_label(int e) const;
  int agent_ref(const Val& v) const;
  int edge_ref(const Val& v) const;
  void parse_agents(const Val& v);
  void parse_edges(const Val& v);
  std::vector<double> parse_weights(const Val& v) const;
  void parse_x0(const Val& v);
  void check_connected(const Val& edges_val) const;
  void parse_link(const Val& v);
  void check_no_overflow() const;

  // scenario_generate.cpp: network.generate, weights by a rule, x0 drawn uniformly.
  void parse_generate(const Val& v);
  void read_generate_sizes(const Fields& gf, GenerateSpec& spec) const;
  std::vector<double> rule_weights(const Val& v) const;
  void parse_x0_uniform(const Val& v);
  void check_drawn_size(const Val& v, const std::string& what) const;
  static constexpr int kMaxDrawnDim = 16;  // x0: {uniform}: at most n * 16 numbers
  long double check_state_span() const;

  // scenario_script.cpp: decision schedules and scripts.
  DecisionSchedule parse_schedule(const Fields& pf, bool none, int horizon, bool horizon_given,
                                  const std::string& strategy) const;
  std::vector<std::pair<Step, Action>> parse_script(Role role, const Val& v,
                                                    const PlayerSpec& ps) const;
  ScriptEntry parse_script_entry(Role role, const Val& item,
                                 std::map<Step, std::string>& by_step) const;
  std::vector<int> read_set(const Fields& ef, const char* key, bool nodes) const;
  [[noreturn]] void fail_action_sets(const ActionProblem& problem, const Fields& ef,
                                     const Val& item, bool nodes) const;
  void check_script_applied(Role role, const std::vector<ScriptEntry>& entries,
                            const PlayerSpec& ps) const;
  std::vector<std::pair<Step, Action>> affordable_script(Role role,
                                                         const std::vector<ScriptEntry>& entries,
                                                         const PlayerSpec& ps) const;

  // The bounds of docs/scenario.md, "Number range": runs up to the longest --steps allows.
  static constexpr Step kLongestRun = std::numeric_limits<Step>::max();
  static constexpr long double kHalfMax = std::numeric_limits<double>::max() / 2;

  Reader r_;
  Scenario out_;
  OverflowKeys overflow_;
  GameSpec spec_;
  int agents_ = 0;
  std::vector<Edge> edges_;
  std::array<std::optional<Val>, 2> player_planner_;  // each player's own planner map, by index
  // Each planning player's `strategy` value, where a planner that cannot play the graph is refused.
  std::array<std::optional<Val>, 2> planning_strategy_;
};

}  // namespace jamsim::scenario_detail
