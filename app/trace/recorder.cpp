#include "app/trace/recorder.hpp"

#include <fmt/format.h>
#include <boost/uuid/detail/sha1.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>

#include "agents/clustering.hpp"
#include "app/text/text.hpp"
#include "app/version.hpp"
#include "players/codec/json_codec.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::ordered_json;

using codec::action_json;
using codec::schedule_json;
using codec::state_json;

std::string csv_list(const EdgeSet& m) {
  std::string out;
  m.for_each([&](int e) {
    if (!out.empty()) out += ';';
    out += std::to_string(e);
  });
  return out;
}

// What the generator made, so the trace is checkable without it (docs/trace.md, "Header").
void write_generated(Json& j, const Scenario& scenario) {
  const GeneratedNetworkInfo& info = *scenario.generated;
  j["weights"] = scenario.game->graph.weights();
  if (info.positions.rows() > 0) j["positions"] = state_json(info.positions);
  Json g = {{"kind", info.kind}};
  if (!info.connect.empty()) {  // a random kind
    g["connect"] = info.connect;
    g["seed"] = info.seed;
    g["tries"] = info.tries;
    g["drawn_agents"] = info.drawn_agents;
  }
  j["generated"] = g;
}

}  // namespace

std::string sha1_hex(const std::string& text) {
  boost::uuids::detail::sha1 hash;
  hash.process_bytes(text.data(), text.size());
  boost::uuids::detail::sha1::digest_type digest;
  hash.get_digest(digest);
  std::string out;
  for (const unsigned int word : digest) out += fmt::format("{:08x}", word);
  return out;
}

Step summary_window(const Scenario& scenario) {
  if (scenario.summary.window > 0) return scenario.summary.window;
  auto period = [&](Role r) {
    const DecisionSchedule& s = scenario.game->player(r).schedule;
    return s.kind() == DecisionSchedule::Kind::periodic ? s.period() : Step{1};
  };
  return std::max<Step>(std::lcm(period(Role::attacker), period(Role::defender)), 10);
}

Recorder::Recorder(const Scenario& scenario, Step steps, TraceHeader header, LineWriter* trace,
                   LineWriter* series)
    : scenario_(scenario),
      steps_(steps),
      header_(std::move(header)),
      trace_(trace),
      series_(series),
      x_(scenario.x0),
      window_(summary_window(scenario)),
      cluster_tol_(scenario.summary.cluster_tol > 0 ? scenario.summary.cluster_tol
                                                    : default_cluster_tolerance(scenario.x0)) {}

void Recorder::attach(Kernel& kernel) {
  id_ = kernel.add(*this);
  kernel.subscribe<JamChanged>(id_);
  kernel.subscribe<RecoveryChanged>(id_);
  kernel.subscribe<ActionTaken>(id_);
  kernel.subscribe<DecisionMade>(id_);
  kernel.subscribe<LinksSettled>(id_);
  kernel.subscribe<SwarmUpdated>(id_);
  kernel.subscribe<PeerEvent>(id_);
}

void Recorder::write(const std::string& line) {
  if (trace_ != nullptr) trace_->write_line(line);
}

void Recorder::write_header() {
  const GameSpec& g = *scenario_.game;
  Json j;
  j["type"] = "header";
  j["k"] = 0;
  j["jamsim"] = kVersion;
  j["scenario"] = scenario_.name;
  // A path may hold any bytes on Linux; the trace is JSON, so UTF-8 (docs/trace.md).
  j["scenario_path"] = escape_invalid_utf8(scenario_.path);
  j["scenario_sha1"] = sha1_hex(scenario_.text);
  j["command"] = escape_invalid_utf8(header_.command);
  // Only when there are some, so that a trace of the file alone is what it always was.
  if (!scenario_.overrides.empty()) {
    Json list = Json::array();
    for (const Override& o : scenario_.overrides)
      list.push_back(
          {{"key", escape_invalid_utf8(o.key)}, {"value", escape_invalid_utf8(o.value)}});
    j["overrides"] = list;
  }
  j["steps"] = steps_;
  j["agents"] = g.graph.agents();
  j["edges"] = Json::array();
  for (const Edge& e : g.graph.edges()) j["edges"].push_back({e.u, e.v});
  j["dim"] = scenario_.x0.cols();
  j["x0"] = state_json(scenario_.x0);  // X[0]: step records carry X[k+1] only
  // Only for a generated network, so that every other trace is what it always was.
  if (scenario_.generated) write_generated(j, scenario_);
  j["mode"] = to_string(g.mode);
  j["link"] = to_string(g.link.kind());
  for (const Role r : {Role::attacker, Role::defender}) {
    Json p;
    p["strategy"] = to_string(scenario_.player(r).strategy);
    p["horizon"] = g.player(r).horizon;
    p["schedule"] = schedule_json(g.player(r).schedule);
    p["kappa"] = g.player(r).energy.kappa;
    p["rho"] = g.player(r).energy.rho;
    j[to_string(r)] = p;
  }
  write(j.dump());
  if (series_ != nullptr) {
    std::string head =
        "k,normal,strong,recover,active,z,c,components,spent_A,spent_D,supply_A,supply_D,wasted_D";
    for (Eigen::Index i = 0; i < scenario_.x0.rows(); ++i)
      for (Eigen::Index c = 0; c < scenario_.x0.cols(); ++c)
        head += scenario_.x0.cols() == 1 ? fmt::format(",x{}", i) : fmt::format(",x{}_{}", i, c);
    series_->write_line(head);
  }
}

void Recorder::start(Kernel& kernel) {
  write_header();
  kernel.send(id_, id_, 0, Phase::measure, MeasureDue{});
}

void Recorder::handle(const Event& event, Kernel& kernel) {
  dispatch<JamChanged, RecoveryChanged, DecisionMade, ActionTaken, LinksSettled, SwarmUpdated,
           PeerEvent, MeasureDue>(event, [&](const auto& p) {
    using T = std::decay_t<decltype(p)>;
    if constexpr (std::is_same_v<T, JamChanged>) {
      Json j;
      j["type"] = "jam";
      j["k"] = event.key.step;
      j["edge"] = p.edge;
      j["level"] = to_string(p.level);
      j["power"] = p.power;
      write(j.dump());
    } else if constexpr (std::is_same_v<T, RecoveryChanged>) {
      Json j;
      j["type"] = "recover";
      j["k"] = event.key.step;
      j["edge"] = p.edge;
      j["boost"] = p.boosted;
      j["power"] = p.power;
      write(j.dump());
    } else if constexpr (std::is_same_v<T, DecisionMade>) {
      write_decision(p);
    } else if constexpr (std::is_same_v<T, ActionTaken>) {
      const auto i = static_cast<std::size_t>(index(p.who));
      (p.who == Role::attacker ? current_.attack : current_.defence) = p.action;
      spent_[i] = p.spent;
      supply_[i] = p.supply;
      if (p.who == Role::defender) wasted_ = p.wasted;
    } else if constexpr (std::is_same_v<T, LinksSettled>) {
      current_.active = p.active;
    } else if constexpr (std::is_same_v<T, SwarmUpdated>) {
      x_ = p.x_next;
      current_.z = p.z;
      current_.c = p.c;
      current_.components = p.components;
    } else if constexpr (std::is_same_v<T, PeerEvent>) {
      write_peer(event.key.step, p);
    } else if constexpr (std::is_same_v<T, MeasureDue>) {
      write_step(event.key.step);
      kernel.send(id_, id_, event.key.step + 1, Phase::measure, MeasureDue{});
    }
  });
}

void Recorder::write_decision(const DecisionMade& p) {
  ++summary_.decisions[static_cast<std::size_t>(index(p.who))];
  if (p.has_value) summary_.nodes[static_cast<std::size_t>(index(p.who))] += p.nodes;
  Json j;
  j["type"] = "decision";
  j["k"] = p.k;
  j["player"] = to_string(p.who);
  j["strategy"] = p.strategy;
  j["window"] = {p.k, p.window_end};
  j["commit"] = {p.k, p.commit_end};
  Json plan = Json::array();
  for (std::size_t i = 0; i < p.plan.size(); ++i)
    plan.push_back(action_json(p.who, p.k + static_cast<Step>(i), p.plan[i], scenario_.game->mode));
  j["plan"] = plan;
  if (!p.expected_opponent.empty()) {
    Json expected = Json::array();
    for (std::size_t i = 0; i < p.expected_opponent.size(); ++i)
      expected.push_back(action_json(opponent(p.who), p.k + static_cast<Step>(i),
                                     p.expected_opponent[i], scenario_.game->mode));
    j["expected"] = expected;
  }
  if (p.has_value) {
    j["value"] = p.value;
    j["nodes"] = p.nodes;
    // Only an approximate planner says so: exact traces stay as they were.
    const PlannerOptions& planner = scenario_.player(p.who).planner;
    if (planner.method != PlannerMethod::exact && p.strategy == "rolling-horizon") {
      j["method"] = to_string(planner.method);
      if (planner.method == PlannerMethod::restricted) j["moves"] = planner.moves;
    }
  }
  if (p.elapsed_ms >= 0.0) j["elapsed_ms"] = p.elapsed_ms;
  write(j.dump());
}

void Recorder::write_peer(Step k, const PeerEvent& p) {
  Json j;
  j["type"] = "peer";
  j["k"] = k;
  j["peer"] = p.peer;
  j["event"] = to_string(p.kind);
  if (p.kind == PeerEvent::Kind::joined) {
    j["name"] = p.name;
    j["endpoint"] = p.endpoint;
    if (p.token) j["token"] = true;  // that the peer proved a token, never the token
  } else {
    j["fallback"] = to_string(p.fallback);
    j["reason"] = p.reason;
  }
  write(j.dump());
}

void Recorder::write_step(Step k) {
  const AttackMode mode = scenario_.game->mode;
  Json j;
  j["type"] = "step";
  j["k"] = k;
  j["normal"] = codec::set_json(current_.attack.normal);
  j["strong"] = codec::set_json(current_.attack.strong);
  if (mode == AttackMode::node) {
    j["normal_nodes"] = codec::set_json(current_.attack.normal_nodes);
    j["strong_nodes"] = codec::set_json(current_.attack.strong_nodes);
  }
  j["recover"] = codec::set_json(current_.defence.recover);
  // Past 64 edges a step lists the edges that are down, not the (mostly full) active set
  // (docs/trace.md, "Step records"); up to 64 it stays as it always was.
  const Graph& graph = scenario_.game->graph;
  if (graph.edge_count() <= kMaxMaskBits)
    j["active"] = codec::set_json(current_.active);
  else
    j["down"] = codec::set_json(graph.all_edges() - current_.active);
  j["x"] = state_json(x_);
  j["z"] = current_.z;
  j["c"] = current_.c;
  j["components"] = current_.components;
  j["spent_A"] = spent_[0];
  j["spent_D"] = spent_[1];
  j["supply_A"] = supply_[0];
  j["supply_D"] = supply_[1];
  j["wasted_D"] = wasted_;
  write(j.dump());
  if (series_ != nullptr) {
    std::string row =
        fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}", k, csv_list(current_.attack.normal),
                    csv_list(current_.attack.strong), csv_list(current_.defence.recover),
                    csv_list(current_.active), current_.z, current_.c, current_.components,
                    spent_[0], spent_[1], supply_[0], supply_[1], wasted_);
    for (Eigen::Index i = 0; i < x_.rows(); ++i)
      for (Eigen::Index c = 0; c < x_.cols(); ++c) row += fmt::format(",{}", x_(i, c));
    series_->write_line(row);
  }
  active_history_.push_back(current_.active);
  if (active_history_.size() > static_cast<std::size_t>(window_)) active_history_.pop_front();
  track_step(k);
  completed_ = k + 1;
  current_ = StepRecord{};
}

// The summary's running parts, from the same values the step record holds.
void Recorder::track_step(Step k) {
  summary_.z_final = current_.z;
  summary_.utility_attacker += scenario_.game->attacker_payoff(current_.z, current_.c);
  if (!one_state_group(x_, cluster_tol_))
    summary_.consensus_step.reset();
  else if (!summary_.consensus_step)
    summary_.consensus_step = k;
  recent_.push_back(RecentStep{k, spent_[0], current_.attack.strong});
  if (recent_.size() > static_cast<std::size_t>(window_) + 1) recent_.pop_front();
}

// The window's spending (from the step before it, as `jamsim analyze` reads the trace) and its
// first step without every edge strongly jammed.
void Recorder::summarise_window() {
  const Step length = std::min(window_, completed_);
  summary_.window_length = length;
  if (length == 0) return;
  const auto first = recent_.size() - static_cast<std::size_t>(length);
  const double before = first > 0 ? recent_[first - 1].spent_attacker : 0.0;
  summary_.window_spent_attacker = recent_.back().spent_attacker - before;
  const EdgeSet all = scenario_.game->graph.all_edges();
  for (std::size_t i = first; i < recent_.size(); ++i)
    if (recent_[i].strong != all) {
      summary_.strong_gap = StrongGap{recent_[i].k, recent_[i].strong};
      break;
    }
}

void Recorder::finish(Kernel& kernel) {
  const Graph& graph = scenario_.game->graph;
  summary_.steps = completed_;
  summary_.error = kernel.failure();
  summarise_window();
  const auto window = static_cast<std::size_t>(window_);
  // After no step the union has no edge: every agent is its own cluster (MODEL.md section 9).
  summary_.clusters =
      union_clusters(graph, std::vector<EdgeSet>(active_history_.begin(), active_history_.end()));
  const double tol = cluster_tol_;
  summary_.cluster_tol = tol;
  summary_.state_groups = state_groups(x_, tol);
  summary_.x_final = x_;
  summary_.spent = spent_;
  summary_.wasted_defender = wasted_;

  if (!summary_.error.empty()) {
    Json e;
    e["type"] = "error";
    e["k"] = completed_;
    e["message"] = summary_.error;
    write(e.dump());
  }
  Json j;
  j["type"] = "summary";
  j["k"] = completed_;
  j["steps"] = completed_;
  j["complete"] = summary_.error.empty();
  j["window"] = window;
  j["clusters"] = summary_.clusters.size();
  j["cluster_members"] = summary_.clusters;
  j["state_groups"] = summary_.state_groups.size();
  j["state_group_members"] = summary_.state_groups;
  j["cluster_tol"] = tol;
  j["x_final"] = state_json(x_);
  j["spent_A"] = spent_[0];
  j["spent_D"] = spent_[1];
  j["wasted_D"] = wasted_;
  j["decisions"] = {{"attacker", summary_.decisions[0]}, {"defender", summary_.decisions[1]}};
  write(j.dump());
}

}  // namespace jamsim
