// A validated, immutable description of one run, loaded once from YAML (docs/scenario.md).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agents/consensus.hpp"
#include "app/scenario/override.hpp"
#include "app/scenario/strategies.hpp"
#include "players/game_spec.hpp"
#include "players/search/planner_options.hpp"

namespace jamsim {

// Where an external process connects and how long jamsim waits for it (docs/protocol.md).
struct ExternalPeerConfig {
  std::string endpoint;        // "tcp://HOST:PORT" or "unix:PATH"; jamsim listens there
  double join_timeout = 10.0;  // seconds from the start of the run to the peer's hello
  double reply_timeout = 5.0;  // seconds for each reply (and each write) during the run
  enum class OnError { abort, fallback };
  // abort: the first peer error ends the run; fallback: the player goes on with `fallback`.
  OnError on_error = OnError::abort;
  enum class Fallback { none, rolling_horizon };
  Fallback fallback = Fallback::none;
  // The secret the peer's hello must carry (empty: none). Read at load time from the scenario,
  // a file or an environment variable; never written to a trace.
  std::string token;
};

const char* to_string(ExternalPeerConfig::Fallback fallback);

struct PlayerConfig {
  const StrategyEntry* strategy = no_strategy();  // an entry of strategies(), never null
  ExternalPeerConfig external;                    // a strategy that takes a peer only
  // Scripted actions as edge sets (node mode: node sets with the edges they jam filled in),
  // ascending by step, at most one per step; unlisted steps do nothing.
  std::vector<std::pair<Step, Action>> script;
  // The top-level planner with this player's own `planner` keys over it (docs/scenario.md).
  PlannerOptions planner;
};

using PlannerConfig = PlannerOptions;

struct SummaryConfig {
  Step window = 0;          // 0: max(lcm(T^A, T^D), 10) (MODEL.md section 9)
  double cluster_tol = -1;  // < 0: 1e-6 * (1 + largest pairwise distance in X[0])
};

// How network.generate made the graph (docs/scenario.md, "Generated networks"); written to the
// trace header so a trace is checkable without the generator.
struct GeneratedNetworkInfo {
  std::string kind;        // as written: geometric, erdos-renyi, grid, ...
  std::string connect;     // resample, largest or error; empty for a kind that draws nothing
  std::uint64_t seed = 0;  // of the graph kept
  int tries = 1;           // graphs drawn
  int drawn_agents = 0;    // before connect: largest kept only a component
  State positions;         // geometric: n x dim; else 0 x 0
};

struct Scenario {
  std::string name;
  std::string description;
  std::string path;  // as given on the command line
  std::string text;  // the file's bytes, hashed into the trace header
  Step steps = 0;
  std::vector<std::string> agent_names;  // empty when agents were given as a count
  State x0;
  std::optional<GeneratedNetworkInfo> generated;  // network.generate only
  // Graph, link model, utility, mode, costs, energies, schedules and horizons.
  std::shared_ptr<const GameSpec> game;
  enum class Dynamics { consensus, external };
  Dynamics dynamics = Dynamics::consensus;
  ExternalPeerConfig swarm_peer;  // dynamics external only; on_error is always abort
  PlayerConfig attacker;
  PlayerConfig defender;
  PlannerConfig planner;
  SummaryConfig summary;
  std::vector<std::string> warnings;  // e.g. kappa < rho, strong cost <= normal cost
  // Applied to the file's YAML before it was read, in order (docs/scenario.md, "Overrides");
  // `text` stays the file's own bytes.
  std::vector<Override> overrides;

  const PlayerConfig& player(Role r) const { return r == Role::attacker ? attacker : defender; }
};

// Both throw InputError (file, line, column, key) on any problem; nothing is half-loaded. With
// overrides, an error about a value an override gave is located at the override's origin.
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& text, const std::string& path);
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides);
Scenario parse_scenario(const std::string& text, const std::string& path,
                        const std::vector<Override>& overrides);

}  // namespace jamsim
