// Loads a scenario file into a Scenario and refuses anything doubtful. Every check names the file,
// the line and column of the offending YAML node and its key path, because a scenario is written
// by hand and a run that silently used a default or a typo'd key would be worse than no run.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/endpoint.hpp"
#include "app/scenario/peer_token.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/scenario/strategies.hpp"
#include "app/scenario/yaml_reader.hpp"
#include "players/search/rolling_horizon.hpp"

namespace jamsim {

const char* to_string(ExternalPeerConfig::Fallback fallback) {
  return fallback == ExternalPeerConfig::Fallback::rolling_horizon ? "rolling-horizon" : "none";
}
namespace scenario_detail {

ScenarioParser::ScenarioParser(const std::string& text, const std::string& path,
                               const std::vector<Override>& overrides)
    : r_(path) {
  out_.path = path;
  out_.text = text;
  out_.overrides = overrides;
}

Scenario ScenarioParser::parse() {
  const Val root = load_root();
  const Fields top = r_.fields(root, {"name", "description", "steps", "network", "utility",
                                      "attacker", "defender", "planner", "summary"});
  const Val name = top.require("name");
  out_.name = r_.text(name);
  if (out_.name.empty()) r_.fail(name, "must not be empty");
  if (const auto d = top.get("description")) out_.description = r_.text(*d);
  out_.steps = r_.at_least(top.require("steps"), 1);

  parse_network(top.require("network"));
  if (const auto u = top.get("utility")) parse_utility(*u);
  out_.attacker = parse_player(Role::attacker, top.require("attacker"));
  out_.defender = parse_player(Role::defender, top.require("defender"));
  std::optional<Val> top_planner = top.get("planner");
  if (top_planner) parse_planner(*top_planner, out_.planner);
  parse_player_planners(top_planner);
  if (const auto s = top.get("summary")) parse_summary(*s);
  check_no_overflow();

  out_.game = std::make_shared<const GameSpec>(std::move(spec_));
  return std::move(out_);
}

Val scenario_root(const Reader& r, const std::string& text) {
  const std::optional<Val> doc = r.document(text, "a scenario file");
  if (!doc)
    r.fail(YAML::Mark::null_mark(), "",
           "the scenario is empty: expected a map with name, steps, network, attacker and "
           "defender");
  const Val& root = *doc;
  if (!root.node.IsMap())
    r.fail(root,
           "the top level must be a map of keys (name, steps, network, ...), got " +
               describe(root.node),
           InputProblem::wrong_type);
  return root;
}

Val ScenarioParser::load_root() {
  Val root = scenario_root(r_, out_.text);
  if (!out_.overrides.empty()) root.node = apply_overrides(r_, root, out_.overrides);
  return root;
}

// ----- network

void ScenarioParser::parse_network(const Val& v) {
  const Fields net =
      r_.fields(v, {"agents", "edges", "generate", "weights", "x0", "link", "dynamics", "endpoint",
                    "join_timeout", "reply_timeout", "on_error", "fallback", "token"});
  const auto generate = net.get("generate");
  if (generate) {
    for (const char* key : {"agents", "edges"})
      if (const auto x = net.get(key))
        r_.fail(x->key_mark, x->path,
                "network.generate makes the agents and edges: give either generate or agents "
                "and edges");
    parse_generate(*generate);
  } else {
    parse_agents(net.require("agents"));
    parse_edges(net.require("edges"));
  }
  const Val edges_val = generate ? *generate : net.require("edges");
  const Val weights_val = net.require("weights");
  std::vector<double> weights = parse_weights(weights_val);
  // x0 before the graph is built: its length bounds n by the file's size, so a huge agent
  // count fails here instead of allocating (a generated n is bounded by the generator).
  const Val x0_val = net.require("x0");
  if (x0_val.node.IsMap())
    parse_x0_uniform(x0_val);
  else
    parse_x0(x0_val);
  overflow_.x0 = x0_val;

  try {
    spec_.graph = Graph(n(), edges_, std::move(weights));
  } catch (const std::invalid_argument& e) {
    r_.fail(edges_val, e.what());
  }
  check_connected(edges_val);
  const std::vector<double> sums = spec_.graph.weight_sums();
  for (int i = 0; i < n(); ++i)
    if (!(sums[static_cast<std::size_t>(i)] < 1.0))
      r_.fail(weights_val, "the weights at " + agent_label(i) + " sum to " +
                               format_number(sums[static_cast<std::size_t>(i)]) +
                               " (each agent's weights must sum to less than 1)");

  if (const auto link = net.get("link"))
    parse_link(*link);
  else
    spec_.link = LinkModel::binary(m());

  parse_swarm_dynamics(net);
}

// network.dynamics and, for an external swarm, its peer's keys (none of them otherwise).
void ScenarioParser::parse_swarm_dynamics(const Fields& net) {
  if (const auto dyn = net.get("dynamics"))
    if (r_.word(*dyn, {"consensus", "external"}) == "external")
      out_.dynamics = Scenario::Dynamics::external;
  const bool external = out_.dynamics == Scenario::Dynamics::external;
  for (const char* key :
       {"endpoint", "join_timeout", "reply_timeout", "on_error", "fallback", "token"}) {
    const auto x = net.get(key);
    if (x && !external)
      r_.fail(x->key_mark, x->path,
              "only dynamics external takes this key (the swarm here runs consensus)");
  }
  if (external) {
    // The run cannot go on without X[k+1], so a swarm peer has no fallback: errors abort.
    if (const auto fb = net.get("fallback"))
      r_.fail(fb->key_mark, fb->path,
              "a swarm peer cannot fall back (every step needs X[k+1] from it); its errors "
              "always abort the run");
    out_.swarm_peer = parse_peer(net, false);
  }
}

// The keys of an external peer (a player's strategy external, or network.dynamics external).
ExternalPeerConfig ScenarioParser::parse_peer(const Fields& f, bool may_fall_back) {
  ExternalPeerConfig peer;
  const Val endpoint = f.require("endpoint");
  const PeerEndpoint ep = check_endpoint(endpoint);
  peer.endpoint = r_.text(endpoint);
  if (const auto t = f.get("join_timeout")) peer.join_timeout = r_.positive(*t);
  if (const auto t = f.get("reply_timeout")) peer.reply_timeout = r_.positive(*t);
  if (const auto t = f.get("token")) peer.token = parse_token(*t);
  if (ep.kind == PeerEndpoint::Kind::tcp && !is_loopback_host(ep.host) && peer.token.empty())
    r_.fail(endpoint, "a TCP endpoint on an address that is not loopback (" + clip(ep.host) +
                          ") needs a token, or anyone who can reach the port could steer the "
                          "run: add token: {env: NAME} or token: {file: PATH}");
  const auto on_error = f.get("on_error");
  if (on_error) r_.word(*on_error, {"abort"});
  if (!may_fall_back) return peer;
  if (const auto fb = f.get("fallback")) {
    if (r_.word(*fb, {"none", "rolling-horizon"}) == "rolling-horizon")
      peer.fallback = ExternalPeerConfig::Fallback::rolling_horizon;
    // An explicit on_error: abort is the safer reading of a contradiction: the run stops.
    if (on_error)
      out_.warnings.push_back(fb->path +
                              ": ignored: on_error: abort ends the run at the first peer "
                              "error (leave on_error out to fall back)");
    else
      peer.on_error = ExternalPeerConfig::OnError::fallback;
  }
  return peer;
}

void ScenarioParser::parse_utility(const Val& v) {
  const Fields u = r_.fields(v, {"a", "b"});
  if (const auto a = u.get("a")) spec_.a = r_.non_negative(*a);
  if (const auto b = u.get("b")) spec_.b = r_.non_negative(*b);
  overflow_.a = u.get("a");
  overflow_.b = u.get("b");
}

// ----- players
PlayerConfig ScenarioParser::parse_player(Role role, const Val& v) {
  const bool attacker = role == Role::attacker;
  const Fields pf =
      attacker ? r_.fields(v, {"mode", "strategy", "energy", "cost", "horizon", "period", "offset",
                               "schedule", "script", "endpoint", "join_timeout", "reply_timeout",
                               "on_error", "fallback", "token", "planner"})
               : r_.fields(v, {"strategy", "energy", "cost", "horizon", "period", "offset",
                               "schedule", "script", "endpoint", "join_timeout", "reply_timeout",
                               "on_error", "fallback", "token", "planner"});
  PlayerConfig config;
  PlayerSpec ps;

  if (attacker)
    if (const auto mode = pf.get("mode")) parse_mode(*mode);

  const Val strategy_val = pf.require("strategy");
  const std::string strategy = r_.word(strategy_val, strategies().names());
  config.strategy = strategies().find(strategy);
  const StrategyTraits& traits = config.strategy->traits;
  parse_energy_and_cost(role, pf, traits.idle, ps);

  // External peer keys: only a strategy played by a peer takes them.
  bool fallback_rh = false;
  for (const char* key :
       {"endpoint", "join_timeout", "reply_timeout", "on_error", "fallback", "token"}) {
    const auto x = pf.get(key);
    if (x && !traits.takes_peer)
      r_.fail(x->key_mark, x->path,
              "only strategy " + strategies().names_with(&StrategyTraits::takes_peer) +
                  " takes this key (this player's strategy is " + strategy + ")");
  }
  if (traits.takes_peer) {
    config.external = parse_peer(pf, true);
    fallback_rh = config.external.fallback == ExternalPeerConfig::Fallback::rolling_horizon;
  }

  // Whether its planner can play this graph is known once its method is (parse_player_planners).
  if (traits.needs_horizon || fallback_rh)
    planning_strategy_[static_cast<std::size_t>(index(role))] = strategy_val;
  parse_horizon_and_schedule(pf, traits, fallback_rh, strategy, ps);
  parse_player_script(role, pf, config, strategy, ps);
  // Read once the top-level planner is known (parse_player_planners), which it overrides.
  if (const auto planner = pf.get("planner")) {
    if (!traits.needs_horizon && !fallback_rh)
      r_.fail(planner->key_mark, planner->path,
              "only a player that plans takes a planner (strategy rolling-horizon, or external "
              "with fallback: rolling-horizon; this player's strategy is " +
                  strategy + ")");
    player_planner_[static_cast<std::size_t>(index(role))] = *planner;
  }
  spec_.players[static_cast<std::size_t>(index(role))] = ps;
  return config;
}

void ScenarioParser::parse_mode(const Val& mode) {
  if (r_.word(mode, {"edge", "node"}) != "node") return;
  spec_.mode = AttackMode::node;
}

void ScenarioParser::parse_energy_and_cost(Role role, const Fields& pf, bool none, PlayerSpec& ps) {
  const bool attacker = role == Role::attacker;
  const std::string who = to_string(role);
  const std::string only_none =
      "only strategy " + strategies().names_with(&StrategyTraits::idle) + " may leave it out";
  if (const auto e = pf.get("energy")) {
    const Fields ef = r_.fields(*e, {"kappa", "rho"});
    ps.energy.kappa = r_.positive(ef.require("kappa"));
    ps.energy.rho = r_.positive(ef.require("rho"));
    if (ps.energy.kappa < ps.energy.rho)
      out_.warnings.push_back(who + ".energy: kappa < rho (the paper asks kappa >= rho)");
    overflow_.energy[static_cast<std::size_t>(index(role))] =
        EnergyVals{ef.require("kappa"), ef.require("rho")};
  } else if (none) {
    ps.energy = EnergyParams{1.0, 1.0};
  } else {
    r_.missing(pf.self(), "energy", only_none);
  }
  const auto c = pf.get("cost");
  if (!c) {
    if (!none) r_.missing(pf.self(), "cost", only_none);
    return;
  }
  if (attacker) {
    const Fields cf = r_.fields(*c, {"normal", "strong"});
    spec_.cost_normal = r_.positive(cf.require("normal"));
    spec_.cost_strong = r_.positive(cf.require("strong"));
    if (spec_.cost_strong <= spec_.cost_normal)
      out_.warnings.push_back(
          "attacker.cost: strong <= normal (the paper has strong jamming cost more than "
          "normal jamming)");
    overflow_.costs.push_back(cf.require("normal"));
    overflow_.costs.push_back(cf.require("strong"));
  } else {
    const Fields cf = r_.fields(*c, {"recover"});
    spec_.cost_recover = r_.positive(cf.require("recover"));
    overflow_.costs.push_back(cf.require("recover"));
  }
}

void ScenarioParser::parse_horizon_and_schedule(const Fields& pf, const StrategyTraits& traits,
                                                bool fallback_rh, const std::string& strategy,
                                                PlayerSpec& ps) const {
  const auto horizon_val = pf.get("horizon");
  if (horizon_val)
    ps.horizon = r_.small_int(*horizon_val, 1);
  else if (traits.needs_horizon)
    r_.missing(pf.self(), "horizon", "strategy " + strategy + " plans over it");
  else if (fallback_rh)
    r_.missing(pf.self(), "horizon", "the rolling-horizon fallback plans over it");
  ps.schedule = parse_schedule(pf, traits.idle, ps.horizon, horizon_val.has_value(), strategy);
}

void ScenarioParser::parse_player_script(Role role, const Fields& pf, PlayerConfig& config,
                                         const std::string& strategy, const PlayerSpec& ps) const {
  const auto script_val = pf.get("script");
  const bool takes_script = config.strategy->traits.takes_script;
  if (script_val && !takes_script)
    r_.fail(script_val->key_mark, script_val->path,
            "only strategy " + strategies().names_with(&StrategyTraits::takes_script) +
                " takes a script (this player's strategy is " + strategy + ")");
  if (!takes_script) return;
  if (!script_val) r_.missing(pf.self(), "script", "strategy " + strategy + " plays it");
  config.script = parse_script(role, *script_val, ps);
}

// One grammar for the loader and the transport (app/scenario/endpoint.hpp).
PeerEndpoint ScenarioParser::check_endpoint(const Val& v) const {
  try {
    return PeerEndpoint::parse(r_.text(v));
  } catch (const std::invalid_argument& e) {
    r_.fail(v, e.what());
  }
}

// A peer's token: a literal string, {env: NAME} or {file: PATH} (relative to the scenario's
// directory). No message quotes it.
std::string ScenarioParser::parse_token(const Val& v) const {
  std::string token;
  if (v.node.IsMap()) {
    const Fields tf = r_.fields(v, {"env", "file"});
    const auto env = tf.get("env");
    const auto file = tf.get("file");
    if (env.has_value() == file.has_value())
      r_.fail(v, "expected exactly one of env (a variable's name) and file (a path)");
    if (env) {
      const std::string name = r_.text(*env);
      const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
      if (value == nullptr) r_.fail(*env, "the environment variable " + clip(name) + " is not set");
      token = value;
    } else {
      std::filesystem::path where = r_.text(*file);
      if (where.is_relative()) where = std::filesystem::path(out_.path).parent_path() / where;
      try {
        token = read_token_file(where.string());
      } catch (const std::runtime_error& e) {
        r_.fail(*file, e.what());
      }
    }
  } else {
    token = r_.text(v);
  }
  if (const std::string why = token_problem(token); !why.empty()) r_.fail(v, why);
  return token;
}

// ----- planner and summary
void ScenarioParser::parse_planner(const Val& v, PlannerOptions& into) const {
  const Fields pf = r_.fields(v, {"method", "moves", "node_limit", "memory_limit", "threads"});
  if (const auto x = pf.get("method")) {
    const std::string method = r_.word(*x, {"exact", "greedy", "restricted"});
    into.method = method == "greedy"       ? PlannerMethod::greedy
                  : method == "restricted" ? PlannerMethod::restricted
                                           : PlannerMethod::exact;
  }
  if (const auto x = pf.get("moves")) into.moves = static_cast<std::uint64_t>(r_.at_least(*x, 1));
  if (const auto x = pf.get("node_limit"))
    into.node_limit = static_cast<std::uint64_t>(r_.at_least(*x, 1));
  if (const auto x = pf.get("memory_limit"))
    into.memory_limit = static_cast<std::uint64_t>(r_.at_least(*x, 1));
  if (const auto x = pf.get("threads")) into.threads = static_cast<int>(r_.in_range(*x, 1, 64));
}

// Each player's planner: the top-level one, with the keys of its own `planner` map over it.
// `moves` is the budget of method restricted: given where no player's method is restricted, it
// would be silently ignored, so it is refused.
void ScenarioParser::parse_player_planners(const std::optional<Val>& top) {
  bool restricted = false;
  for (const Role role : {Role::attacker, Role::defender}) {
    PlayerConfig& player = role == Role::attacker ? out_.attacker : out_.defender;
    player.planner = out_.planner;
    const std::optional<Val>& own = player_planner_[static_cast<std::size_t>(index(role))];
    if (own) {
      parse_planner(*own, player.planner);
      if (own->node.IsMap() && own->node["moves"] &&
          player.planner.method != PlannerMethod::restricted)
        r_.fail(r_.fields(*own, {"method", "moves", "node_limit", "memory_limit", "threads"})
                    .require("moves"),
                std::string("only method restricted takes moves (this player's method is ") +
                    to_string(player.planner.method) + ")");
    }
    const bool plans = player.strategy->traits.needs_horizon ||
                       player.external.fallback == ExternalPeerConfig::Fallback::rolling_horizon;
    restricted = restricted || (plans && player.planner.method == PlannerMethod::restricted);
    const auto names_method = [](const std::optional<Val>& v) {
      return v && v->node.IsMap() && v->node["method"];
    };
    refuse_unplayable_graph(role, player.planner.method,
                            names_method(own) ? own : (names_method(top) ? top : std::nullopt));
  }
  if (top && top->node.IsMap() && top->node["moves"] && !restricted)
    r_.fail(r_.fields(*top, {"method", "moves", "node_limit", "memory_limit", "threads"})
                .require("moves"),
            "only method restricted takes moves (no player that plans uses it)");
}

// A player that plans (or falls back to planning) with a method that cannot play the graph is
// refused here, at the `method` it took (`planner`, when it is written), else at its strategy,
// rather than at its first decision.
void ScenarioParser::refuse_unplayable_graph(Role role, PlannerMethod method,
                                             const std::optional<Val>& planner) {
  const std::optional<Val>& strategy = planning_strategy_[static_cast<std::size_t>(index(role))];
  if (!strategy) return;
  const std::optional<std::string> why = planner_refusal(spec_, method);
  if (!why) return;
  if (planner)
    r_.fail(r_.fields(*planner, {"method", "moves", "node_limit", "memory_limit", "threads"})
                .require("method"),
            *why);
  r_.fail(*strategy, *why);
}

void ScenarioParser::parse_summary(const Val& v) {
  const Fields sf = r_.fields(v, {"window", "cluster_tol"});
  if (const auto x = sf.get("window")) out_.summary.window = r_.at_least(*x, 1);
  if (const auto x = sf.get("cluster_tol")) out_.summary.cluster_tol = r_.positive(*x);
}

}  // namespace scenario_detail

Scenario parse_scenario(const std::string& text, const std::string& path) {
  return scenario_detail::ScenarioParser(text, path).parse();
}

Scenario parse_scenario(const std::string& text, const std::string& path,
                        const std::vector<Override>& overrides) {
  return scenario_detail::ScenarioParser(text, path, overrides).parse();
}

Scenario load_scenario(const std::string& path) {
  return load_scenario(path, {});
}

Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides) {
  const std::string text = yaml::read_document_file(path);
  return parse_scenario(text, path, overrides);
}

}  // namespace jamsim
