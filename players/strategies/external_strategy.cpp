#include "players/strategies/external_strategy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "players/action_check.hpp"
#include "players/codec/json_codec.hpp"
#include "players/search/rolling_horizon.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::ordered_json;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

using codec::action_json;
using codec::schedule_json;
using codec::state_json;

std::string describe(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case Json::value_t::string:
      return "the string \"" + printable(j.get<std::string>(), 40) + "\"";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "the number " + printable(j.dump(), 40);
    case Json::value_t::array:
      return "a list";
    case Json::value_t::object:
      return "an object";
    default:
      break;
  }
  return "a value of another kind";
}

// Validation of one reply: every failure names the peer and the field's path.
class ReplyReader {
 public:
  explicit ReplyReader(std::string peer) : peer_(std::move(peer)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw PeerError(peer_ + ": " + path + ": " + message, false);
  }

  void only_keys(const Json& obj, const std::string& path,
                 std::initializer_list<const char*> known) const {
    for (const auto& item : obj.items()) {
      const bool ok =
          std::any_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; });
      if (!ok) {
        std::string list;
        for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
        fail(path + "." + printable(item.key(), 40), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const Json& require(const Json& obj, const std::string& path, const char* key) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(path + "." + key, "required key is missing");
    return *it;
  }

  std::int64_t integer(const Json& j, const std::string& path) const {
    if (j.is_number_integer()) {
      if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
        fail(path, "integer out of range");
      return j.get<std::int64_t>();
    }
    fail(path, "expected an integer, got " + describe(j));
  }

  // A list of distinct indices in 0..count-1, as a set.
  EdgeSet index_set(const Json& j, const std::string& path, int count, const char* what) const {
    if (!j.is_array())
      fail(path, "expected a list of " + std::string(what) + " indices, got " + describe(j));
    EdgeSet m(count);
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      const std::int64_t v = integer(j[i], item);
      if (v < 0 || v >= count)
        fail(item, std::string(what) + " index " + std::to_string(v) +
                       " is out of range: the network has " + std::to_string(count) + " " + what +
                       "s" + (count > 0 ? " (0.." + std::to_string(count - 1) + ")" : ""));
      if (m.test(static_cast<int>(v)))
        fail(item, std::string(what) + " " + std::to_string(v) + " is listed twice");
      m.set(static_cast<int>(v));
    }
    return m;
  }

 private:
  std::string peer_;
};

// What check_action found in a parsed action, at its JSON path. The reader has already kept
// indices in range and roles apart, so only overlaps and the budget remain to be said.
[[noreturn]] void fail_action(const ReplyReader& r, const std::string& path, const ActionProblem& p,
                              Role who, Step t) {
  switch (p.kind) {
    case ActionProblem::Kind::not_disjoint: {
      const std::string what = p.nodes ? "node" : "edge";
      const std::string sk = p.nodes ? "strong_nodes" : "strong";
      const std::string nk = p.nodes ? "normal_nodes" : "normal";
      r.fail(path + "." + sk, what + " " + std::to_string(p.first) + " is also in " + nk +
                                  " (normal and strong must be disjoint)");
    }
    case ActionProblem::Kind::unaffordable:
      r.fail(path, "unaffordable at step " + std::to_string(t) + ": it costs " + num(p.cost) +
                       ", the " + to_string(who) + " has spent " + num(p.spent) +
                       " before it, and the supply is kappa + rho*k = " + num(p.supply));
    default:
      r.fail(path, "not an action the " + std::string(to_string(who)) + " may take");
  }
}

// Printable ASCII kept, any other byte as \xNN, a backslash as \\ when `escape_backslash`; at
// most `max` bytes, then "..." when text was left out. An escape is kept whole or not at all, so
// the bound holds even when it would fall inside one (a reader never sees a cut escape either).
std::string ascii_only(const std::string& text, std::size_t max, bool escape_backslash) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    char piece[8] = {ch, '\0'};
    if (ch == '\\' && escape_backslash)
      std::snprintf(piece, sizeof piece, "\\\\");
    else if (c < 0x20 || c >= 0x7f)
      std::snprintf(piece, sizeof piece, "\\x%02x", static_cast<unsigned int>(c));
    const std::size_t n = std::strlen(piece);
    if (out.size() + n > max) {
      out += "...";
      break;
    }
    out.append(piece, n);
  }
  return out;
}

}  // namespace

std::string printable(const std::string& text, std::size_t max) {
  return ascii_only(text, max, true);
}

std::string clip_message(const std::string& text, std::size_t max) {
  return ascii_only(text, max, false);
}

std::string decide_message(const Snapshot& s, int steps) {
  const GameSpec& g = s.game();
  Json j;
  j["type"] = "decide";
  j["k"] = s.k;
  j["role"] = to_string(s.who);
  j["steps"] = steps;
  j["window"] = {s.k, s.k + g.player(s.who).horizon - 1};
  j["commit"] = {s.k, s.k + steps - 1};
  j["x"] = state_json(s.x);
  j["mode"] = to_string(g.mode);
  j["utility"] = {{"a", g.a}, {"b", g.b}};
  Json players = Json::object();
  for (const Role r : {Role::attacker, Role::defender}) {
    const PlayerSpec& p = g.player(r);
    Json pj;
    pj["spent"] = s.spent[static_cast<std::size_t>(index(r))];
    pj["kappa"] = p.energy.kappa;
    pj["rho"] = p.energy.rho;
    pj["supply"] = p.energy.supply(s.k);
    pj["horizon"] = p.horizon;
    pj["schedule"] = schedule_json(p.schedule);
    if (r == Role::attacker)
      pj["cost"] = {{"normal", g.cost_normal}, {"strong", g.cost_strong}};
    else
      pj["cost"] = {{"recover", g.cost_recover}};
    players[to_string(r)] = pj;
  }
  j["players"] = players;
  Json known = Json::array();
  for (const auto& [k, action] : s.opponent_commitments)
    known.push_back(action_json(opponent(s.who), k, action, g.mode));
  j["opponent_commitments"] = known;
  if (s.who == Role::defender)
    j["attacker_now"] = action_json(Role::attacker, s.k, s.attacker_now.value_or(Action{}), g.mode);
  return j.dump();
}

namespace {

// The reply's keys for the deciding side: jamming keys only for the attacker (node keys in node
// mode), recover only for the defender.
void check_action_keys(const ReplyReader& r, const Json& a, const std::string& path, bool attacker,
                       bool node_mode) {
  if (!a.is_object()) r.fail(path, "expected an action object, got " + describe(a));
  if (node_mode && (a.contains("normal") || a.contains("strong")))
    r.fail(path + (a.contains("normal") ? ".normal" : ".strong"),
           "in node mode the attacker names nodes: use normal_nodes and strong_nodes");
  if (!attacker && (a.contains("normal") || a.contains("strong") || a.contains("normal_nodes") ||
                    a.contains("strong_nodes")))
    r.fail(path, "jamming is an attacker action; a defender action takes recover");
  if (attacker && a.contains("recover"))
    r.fail(path + ".recover",
           "recover is a defender action; an attacker action takes " +
               std::string(node_mode ? "normal_nodes and strong_nodes" : "normal and strong"));
  if (node_mode)
    r.only_keys(a, path, {"k", "normal_nodes", "strong_nodes"});
  else if (attacker)
    r.only_keys(a, path, {"k", "normal", "strong"});
  else
    r.only_keys(a, path, {"k", "recover"});
}

// Action `i` of a plan made at s.k, for step t: its sets, the node attack's edges in node mode.
Action read_plan_action(const ReplyReader& r, const Json& a, const std::string& path,
                        const Snapshot& s, Step t, std::size_t i) {
  const GameSpec& g = s.game();
  const bool attacker = s.who == Role::attacker;
  const bool node_mode = attacker && g.mode == AttackMode::node;
  check_action_keys(r, a, path, attacker, node_mode);
  if (const auto kk = a.find("k"); kk != a.end()) {
    const std::int64_t at = r.integer(*kk, path + ".k");
    if (at != t)
      r.fail(path + ".k", "expected " + std::to_string(t) + " (action " + std::to_string(i) +
                              " of a plan made at step " + std::to_string(s.k) + "), got " +
                              std::to_string(at));
  }
  auto set = [&](const char* key, int count, const char* what) -> EdgeSet {
    const auto it = a.find(key);
    return it == a.end() ? EdgeSet(count) : r.index_set(*it, path + "." + key, count, what);
  };
  Action act;
  if (!attacker) {
    act.recover = set("recover", g.graph.edge_count(), "edge");
    return act;
  }
  const int count = node_mode ? g.graph.agents() : g.graph.edge_count();
  const char* what = node_mode ? "node" : "edge";
  const EdgeSet normal = set(node_mode ? "normal_nodes" : "normal", count, what);
  const EdgeSet strong = set(node_mode ? "strong_nodes" : "strong", count, what);
  if (node_mode) return g.node_attack(normal, strong);
  act.normal = normal;
  act.strong = strong;
  return act;
}

// The reply's envelope: its JSON, an error the peer reported, its type and its keys.
Json read_plan_envelope(const ReplyReader& r, const std::string& line, const std::string& peer) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::exception& e) {
    throw PeerError(peer + ": plan: malformed JSON (" + printable(e.what(), 120) +
                        ") in the line \"" + printable(line, 80) + "\"",
                    false);
  }
  if (!j.is_object()) r.fail("plan", "expected a JSON object, got " + describe(j));
  const Json& type = r.require(j, "plan", "type");
  if (type == "error") {
    const auto msg = j.find("message");
    throw PeerError(
        peer + ": reported an error instead of a plan: " +
            (msg != j.end() && msg->is_string() ? printable(msg->get<std::string>(), 300)
                                                : std::string("(no message)")),
        false);
  }
  if (type != "plan")
    r.fail("plan.type", "expected \"plan\" (the reply to decide), got " + describe(type));
  r.only_keys(j, "plan", {"type", "k", "actions"});
  return j;
}

}  // namespace

std::optional<Plan> parse_plan_reply(const std::string& line, const Snapshot& s, int steps,
                                     const std::string& peer) {
  const ReplyReader r(peer);
  const Json j = read_plan_envelope(r, line, peer);
  const std::int64_t k = r.integer(r.require(j, "plan", "k"), "plan.k");
  // A plan for an earlier decision arrived after that decision timed out: the stream is still
  // in step, the plan is just late.
  if (k < s.k) return std::nullopt;
  if (k != s.k)
    r.fail("plan.k",
           "expected " + std::to_string(s.k) + " (the decision step), got " + std::to_string(k));
  const Json& actions = r.require(j, "plan", "actions");
  if (!actions.is_array())
    r.fail("plan.actions", "expected a list of actions, got " + describe(actions));
  if (actions.size() != static_cast<std::size_t>(steps))
    r.fail("plan.actions", "expected " + std::to_string(steps) +
                               " actions (one per committed step " + std::to_string(s.k) + ".." +
                               std::to_string(s.k + steps - 1) + "), got " +
                               std::to_string(actions.size()));
  const GameSpec& g = s.game();
  double spent = s.spent[static_cast<std::size_t>(index(s.who))];
  Plan plan;
  plan.actions.reserve(actions.size());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string path = "plan.actions[" + std::to_string(i) + "]";
    const Step t = s.k + static_cast<Step>(i);
    const Action act = read_plan_action(r, actions[i], path, s, t, i);
    if (const auto problem = check_action(g, s.who, act, spent, t))
      fail_action(r, path, *problem, s.who, t);
    spent += g.cost(s.who, act);
    plan.actions.push_back(act);
  }
  return plan;
}

ExternalStrategy::ExternalStrategy(PeerChannel& channel, ExternalStrategyOptions options,
                                   std::function<void(FallbackNotice)> notice)
    : channel_(channel), options_(options), notice_(std::move(notice)) {}

ExternalStrategy::~ExternalStrategy() = default;

Plan ExternalStrategy::decide(const Snapshot& snapshot, int steps) {
  name_ = "external";
  if (!channel_.open()) {
    // Under abort a peer that never joined has already ended the run; this is the fallback.
    if (options_.abort_on_error) throw PeerError(channel_.closed_reason(), true);
    return fall_back(snapshot, steps, "the peer is gone: " + channel_.closed_reason());
  }
  try {
    return ask_peer(snapshot, steps);
  } catch (const PeerError& e) {
    if (options_.abort_on_error) throw;
    if (channel_.open()) {
      // The stream is still in step: tell the peer its reply was refused, then go on.
      Json j;
      j["type"] = "error";
      j["k"] = snapshot.k;
      j["message"] = e.what();
      j["fatal"] = false;
      try {
        channel_.send_line(j.dump(), deadline_after(options_.reply_timeout));
      } catch (const PeerError&) {
        // Recorded through the fallback below; the channel closed itself.
      }
    }
    return fall_back(snapshot, steps, e.what());
  }
}

Plan ExternalStrategy::ask_peer(const Snapshot& snapshot, int steps) {
  const auto deadline = deadline_after(options_.reply_timeout);
  const std::string peer = peer_label(channel_.role());
  channel_.send_line(decide_message(snapshot, steps), deadline);
  for (;;) {
    std::string line;
    try {
      line = channel_.receive_line(deadline);
    } catch (const PeerError& e) {
      throw PeerError(std::string(e.what()) + " (waiting for the plan of step " +
                          std::to_string(snapshot.k) + ")",
                      e.fatal());
    }
    if (auto plan = parse_plan_reply(line, snapshot, steps, peer)) return std::move(*plan);
  }
}

Plan ExternalStrategy::fall_back(const Snapshot& snapshot, int steps, const std::string& reason) {
  const bool rh = options_.fallback_rolling_horizon;
  name_ = rh ? "fallback:rolling-horizon" : "fallback:none";
  // The reason quotes the peer already (printable); only clip it, so its escapes stay single.
  if (notice_) notice_(FallbackNotice{channel_.role(), rh, clip_message(reason, 500)});
  if (rh) return RollingHorizonPlanner(options_.planner).plan(snapshot, steps);
  Plan plan;
  plan.actions.resize(static_cast<std::size_t>(steps));
  return plan;
}

}  // namespace jamsim
