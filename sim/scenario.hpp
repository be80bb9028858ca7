// A validated, immutable description of one run, loaded once from YAML (docs/scenario.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "players/game_spec.hpp"
#include "players/planner_options.hpp"

namespace jamsim {

enum class StrategyKind { none, scripted, rolling_horizon, external };

const char* to_string(StrategyKind kind);

struct PlayerConfig {
  StrategyKind strategy = StrategyKind::none;
  // Scripted actions as edge masks (node mode: node masks with the edges they jam filled in),
  // ascending by step, at most one per step; unlisted steps do nothing.
  std::vector<std::pair<Step, Action>> script;
};

using PlannerConfig = PlannerOptions;

struct SummaryConfig {
  Step window = 0;           // 0: max(lcm(T^A, T^D), 10) (MODEL.md section 9)
  double cluster_tol = -1;   // < 0: 1e-6 * (1 + largest pairwise distance in X[0])
};

struct Scenario {
  std::string name;
  std::string description;
  std::string path;  // as given on the command line
  std::string text;  // the file's bytes, hashed into the trace header
  Step steps = 0;
  std::vector<std::string> agent_names;  // empty when agents were given as a count
  State x0;
  // Graph, link model, utility, mode, costs, energies, schedules and horizons.
  std::shared_ptr<const GameSpec> game;
  PlayerConfig attacker;
  PlayerConfig defender;
  PlannerConfig planner;
  SummaryConfig summary;
  std::vector<std::string> warnings;  // e.g. kappa < rho, strong cost <= normal cost

  const PlayerConfig& player(Role r) const { return r == Role::attacker ? attacker : defender; }
};

// Both throw InputError (file, line, column, key) on any problem; nothing is half-loaded.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& text, const std::string& path);

}  // namespace jamsim
