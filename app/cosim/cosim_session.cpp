#include "app/cosim/cosim_session.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "players/codec/json_codec.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::ordered_json;

using codec::state_json;

// The link model as the planner uses it: for each edge and jamming level, whether the edge is
// up without and with a boost (MODEL.md section 2), and for sinr the model's own parameters.
void add_link_model(Json& j, const LinkModel& link) {
  Json table = Json::array();
  for (int e = 0; e < link.edges(); ++e) {
    Json row = Json::object();
    for (const JamLevel level : {JamLevel::none, JamLevel::normal, JamLevel::strong})
      row[to_string(level)] = {link.is_up(e, level, false), link.is_up(e, level, true)};
    table.push_back(row);
  }
  j["link_table"] = table;
  if (link.kind() != LinkModel::Kind::sinr) return;
  const SinrParams& p = link.sinr_params();
  auto per_edge = [&](const std::vector<double>& v) {
    return v.empty() ? std::vector<double>(static_cast<std::size_t>(link.edges()), 1.0) : v;
  };
  j["sinr"] = {{"noise", p.noise},
               {"tx_power", p.tx_power},
               {"boost_power", p.boost_power},
               {"jam_normal", p.jam_normal},
               {"jam_strong", p.jam_strong},
               {"threshold", p.threshold},
               {"gains", per_edge(p.gains)},
               {"jam_gains", per_edge(p.jam_gains)}};
}

// What every peer learns once, when the run starts: the scenario's fixed parts.
std::string welcome_line(const Scenario& s, Step steps, const std::string& role,
                         const ExternalPeerConfig& peer) {
  const GameSpec& g = *s.game;
  Json j;
  j["type"] = "welcome";
  j["protocol"] = kProtocolVersion;
  j["role"] = role;
  j["scenario"] = s.name;
  // Players do not know when the run ends (MODEL.md section 5); the swarm may.
  if (role == "swarm") j["steps"] = steps;
  j["agents"] = g.graph.agents();
  if (!s.agent_names.empty()) j["agent_names"] = s.agent_names;
  j["edges"] = Json::array();
  for (const Edge& e : g.graph.edges()) j["edges"].push_back({e.u, e.v});
  j["weights"] = g.graph.weights();
  j["dim"] = s.x0.cols();
  j["x0"] = state_json(s.x0);
  j["mode"] = to_string(g.mode);
  j["link"] = to_string(g.link.kind());
  add_link_model(j, g.link);
  j["reply_timeout"] = peer.reply_timeout;
  return j.dump();
}

}  // namespace

bool CosimSession::needed(const Scenario& s) {
  return s.attacker.strategy->traits.takes_peer || s.defender.strategy->traits.takes_peer ||
         s.dynamics == Scenario::Dynamics::external;
}

CosimSession::CosimSession(const Scenario& s, Step steps) {
  auto expect = [&](const std::string& role, const ExternalPeerConfig& cfg, bool abort) {
    Peer p;
    p.role = role;
    p.endpoint = cfg.endpoint;
    p.token = !cfg.token.empty();
    p.abort = abort;
    p.fallback = cfg.fallback == ExternalPeerConfig::Fallback::rolling_horizon
                     ? PeerEvent::Fallback::rolling_horizon
                     : PeerEvent::Fallback::none;
    p.channel = &hub_.expect(role, cfg.endpoint, cfg.join_timeout, cfg.reply_timeout, abort,
                             welcome_line(s, steps, role, cfg), cfg.token);
    peers_.push_back(p);
  };
  for (const Role r : {Role::attacker, Role::defender}) {
    const PlayerConfig& pc = s.player(r);
    if (!pc.strategy->traits.takes_peer) continue;
    expect(to_string(r), pc.external, pc.external.on_error == ExternalPeerConfig::OnError::abort);
  }
  if (s.dynamics == Scenario::Dynamics::external) expect("swarm", s.swarm_peer, true);
}

void CosimSession::attach(Kernel& kernel) {
  kernel_ = &kernel;
  id_ = kernel.add(*this);
}

void CosimSession::start(Kernel& kernel) {
  kernel.send(id_, id_, 0, Phase::join, JoinDue{});
}

void CosimSession::handle(const Event& event, Kernel& kernel) {
  if (event.as<JoinDue>() == nullptr) return;
  hub_.join();
  for (const Peer& p : peers_) {
    const PeerJoin& r = hub_.result(p.role);
    if (!r.joined && p.abort) throw PeerError(r.reason, true);
  }
  for (const Peer& p : peers_) {
    const PeerJoin& r = hub_.result(p.role);
    PeerEvent ev;
    ev.peer = p.role;
    if (r.joined) {
      ev.kind = PeerEvent::Kind::joined;
      ev.name = r.name;
      ev.endpoint = p.endpoint;
      ev.token = p.token;
    } else {
      ev.kind = PeerEvent::Kind::fallback;
      ev.fallback = p.fallback;
      ev.reason = r.reason;
    }
    kernel.publish(id_, event.key.step, event.key.phase, std::move(ev));
  }
}

void CosimSession::finish(Kernel& kernel) {
  Json j;
  if (kernel.failure().empty()) {
    j["type"] = "bye";
    j["steps"] = kernel.end_step();
  } else {
    j["type"] = "error";
    j["message"] = kernel.failure();
    j["fatal"] = true;
  }
  std::string line;
  try {
    line = j.dump();
  } catch (const std::exception&) {
    // A failure text that is not UTF-8 (it never quotes a peer unescaped, but a planner error
    // might) still ends the streams.
    line = R"({"type":"error","message":"the run failed","fatal":true})";
  }
  hub_.shutdown(line);
}

PeerChannel& CosimSession::channel(const std::string& role) {
  for (const Peer& p : peers_)
    if (p.role == role) return *p.channel;
  throw std::logic_error("no " + role + " peer in this run");
}

void CosimSession::notice(const FallbackNotice& fallback) {
  PeerEvent event;
  event.kind = PeerEvent::Kind::fallback;
  event.peer = fallback.peer;
  event.fallback =
      fallback.rolling_horizon ? PeerEvent::Fallback::rolling_horizon : PeerEvent::Fallback::none;
  event.reason = fallback.reason;
  if (kernel_ == nullptr) return;
  kernel_->publish(id_, kernel_->now(), kernel_->phase(), std::move(event));
}

}  // namespace jamsim
