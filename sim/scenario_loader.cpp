// Loads a scenario file into a Scenario and refuses anything doubtful. Every check names the file,
// the line and column of the offending YAML node and its key path, because a scenario is written
// by hand and a run that silently used a default or a typo'd key would be worse than no run.
#include <yaml-cpp/yaml.h>

#include <algorithm>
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
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/input_error.hpp"
#include "sim/peer_link.hpp"
#include "sim/peer_token.hpp"
#include "sim/scenario.hpp"

namespace jamsim {

const char* to_string(StrategyKind kind) {
  switch (kind) {
    case StrategyKind::none:
      return "none";
    case StrategyKind::scripted:
      return "scripted";
    case StrategyKind::rolling_horizon:
      return "rolling-horizon";
    case StrategyKind::external:
      return "external";
  }
  return "?";
}

const char* to_string(ExternalPeerConfig::Fallback fallback) {
  return fallback == ExternalPeerConfig::Fallback::rolling_horizon ? "rolling-horizon" : "none";
}

namespace {

// ---------------------------------------------------------------------------------------------
// Text helpers

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string fmt(std::int64_t v) {
  return std::to_string(v);
}

// Long scalars would drown the message; the line and column already point at the full text.
std::string clip(const std::string& s) {
  constexpr std::size_t kMax = 40;
  return s.size() <= kMax ? s : s.substr(0, kMax) + "...";
}

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += sep;
    out += items[i];
  }
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// The closest candidate within edit distance 2; none when the word is so short that any
// candidate would be a guess.
std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& pool) {
  std::optional<std::string> best;
  std::size_t best_d = 3;
  for (const std::string& c : pool) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d && d < word.size()) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

bool is_int_literal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

enum class NumParse { ok, not_number, non_finite, out_of_range };

NumParse parse_double(std::string_view s, double& out) {
  std::string_view body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.remove_prefix(1);
  std::string lower(body);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // YAML's own spellings of infinity and NaN, and the C ones from_chars would take.
  if (lower == ".inf" || lower == ".nan" || lower == "inf" || lower == "nan" || lower == "infinity")
    return NumParse::non_finite;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return NumParse::not_number;
  const char* end = s.data() + s.size();
  const auto res = std::from_chars(s.data(), end, out, std::chars_format::general);
  if (res.ptr != end) return NumParse::not_number;
  if (res.ec == std::errc::result_out_of_range) return NumParse::out_of_range;
  if (res.ec != std::errc()) return NumParse::not_number;
  return std::isfinite(out) ? NumParse::ok : NumParse::non_finite;
}

// ---------------------------------------------------------------------------------------------
// A YAML node with where it came from.

struct Val {
  YAML::Node node;
  YAML::Mark mark;      // of the node itself (or of its key when the value is empty)
  YAML::Mark key_mark;  // of the key that introduced it (the node itself for list items)
  std::string path;
};

std::string child_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::string item_path(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") return "the quoted string \"" + clip(n.Scalar()) + "\"";
      return "'" + clip(n.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing (an empty value)";
}

class Fields;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Mark& m, const std::string& path,
                         const std::string& message) const {
    const bool known = !m.is_null() && m.line >= 0;
    throw InputError(file_, known ? m.line + 1 : 0, known ? m.column + 1 : 0, path, message);
  }
  [[noreturn]] void fail(const Val& v, const std::string& message) const {
    fail(v.mark, v.path, message);
  }
  [[noreturn]] void missing(const Val& parent, const std::string& key,
                            const std::string& why = "") const {
    fail(parent.key_mark, child_path(parent.path, key),
         "required key is missing" + (why.empty() ? "" : " (" + why + ")"));
  }

  Fields fields(const Val& v, std::initializer_list<const char*> known) const;

  std::vector<Val> items(const Val& v, const char* what = "a list") const {
    if (!v.node.IsSequence())
      fail(v, std::string("expected ") + what + ", got " + describe(v.node));
    std::vector<Val> out;
    std::size_t i = 0;
    for (const YAML::Node& item : v.node) {
      const YAML::Mark m = item.IsNull() ? v.mark : item.Mark();
      out.push_back(Val{item, m, m, item_path(v.path, i)});
      ++i;
    }
    return out;
  }

  std::string text(const Val& v) const {
    if (!v.node.IsScalar()) fail(v, "expected a string, got " + describe(v.node));
    return v.node.Scalar();
  }

  // One of a fixed set of words, with a suggestion for a near miss.
  std::string word(const Val& v, const std::vector<std::string>& options) const {
    const std::string s = text(v);
    if (std::find(options.begin(), options.end(), s) != options.end()) return s;
    std::string msg = "expected one of " + join(options) + ", got '" + clip(s) + "'";
    if (const auto near = closest(s, options)) msg += " (did you mean '" + *near + "'?)";
    fail(v, msg);
  }

  double number(const Val& v) const {
    if (!v.node.IsScalar()) fail(v, "expected a number, got " + describe(v.node));
    const std::string& s = v.node.Scalar();
    double out = 0.0;
    const NumParse r = parse_double(s, out);
    if (v.node.Tag() == "!")
      fail(v, "expected a number, got " + describe(v.node) +
                  (r == NumParse::not_number ? "" : " (numbers are written without quotes)"));
    switch (r) {
      case NumParse::ok:
        return out;
      case NumParse::non_finite:
        fail(v, "must be a finite number, got " + clip(s));
      case NumParse::out_of_range:
        fail(v, "number " + clip(s) + " is out of range (must be a finite double)");
      case NumParse::not_number:
        break;
    }
    fail(v, "expected a number, got the string '" + clip(s) + "'");
  }

  std::int64_t integer(const Val& v) const {
    if (!v.node.IsScalar()) fail(v, "expected an integer, got " + describe(v.node));
    const std::string& s = v.node.Scalar();
    if (v.node.Tag() == "!")
      fail(v, "expected an integer, got " + describe(v.node) +
                  (is_int_literal(s) ? " (numbers are written without quotes)" : ""));
    if (is_int_literal(s)) {
      std::string_view body = s;
      if (body[0] == '+') body.remove_prefix(1);
      std::int64_t out = 0;
      const auto res = std::from_chars(body.data(), body.data() + body.size(), out);
      if (res.ec != std::errc() || res.ptr != body.data() + body.size())
        fail(v, "integer " + clip(s) + " is out of range");
      return out;
    }
    double ignored = 0.0;
    if (parse_double(s, ignored) != NumParse::not_number)
      fail(v, "expected an integer, got " + clip(s));
    fail(v, "expected an integer, got the string '" + clip(s) + "'");
  }

  double positive(const Val& v) const {
    const double x = number(v);
    if (!(x > 0.0)) fail(v, "must be > 0, got " + fmt(x));
    return x;
  }
  double non_negative(const Val& v) const {
    const double x = number(v);
    if (!(x >= 0.0)) fail(v, "must be >= 0, got " + fmt(x));
    return x;
  }
  std::int64_t at_least(const Val& v, std::int64_t lo) const {
    const std::int64_t x = integer(v);
    if (x < lo) fail(v, "must be >= " + fmt(lo) + ", got " + fmt(x));
    return x;
  }
  std::int64_t in_range(const Val& v, std::int64_t lo, std::int64_t hi) const {
    const std::int64_t x = integer(v);
    if (x < lo || x > hi) fail(v, "must be in " + fmt(lo) + ".." + fmt(hi) + ", got " + fmt(x));
    return x;
  }
  int small_int(const Val& v, int lo) const {
    const std::int64_t x = at_least(v, lo);
    if (x > INT_MAX) fail(v, "must be at most " + fmt(std::int64_t{INT_MAX}) + ", got " + fmt(x));
    return static_cast<int>(x);
  }

 private:
  std::string file_;
};

// The keys of one YAML map, checked against the keys this level knows.
class Fields {
 public:
  Fields(const Reader& r, Val self, std::initializer_list<const char*> known)
      : reader_(&r), self_(std::move(self)) {
    if (!self_.node.IsMap()) r.fail(self_, "expected a map, got " + describe(self_.node));
    std::vector<std::string> known_keys(known.begin(), known.end());
    // Copies: yaml-cpp's iterators hand out proxies, so references into them would dangle.
    for (const auto& kv : self_.node) {
      const YAML::Node key = kv.first;
      const YAML::Node value = kv.second;
      if (!key.IsScalar()) r.fail(key.Mark(), self_.path, "keys must be plain strings");
      const std::string name = key.Scalar();
      const std::string path = child_path(self_.path, name);
      for (const Val& prior : entries_)
        if (prior.path == path)
          r.fail(key.Mark(), path,
                 "duplicate key (first given at line " + std::to_string(prior.key_mark.line + 1) +
                     ")");
      if (std::find(known_keys.begin(), known_keys.end(), name) == known_keys.end()) {
        std::string msg = "unknown key";
        if (const auto near = closest(name, known_keys))
          msg += " (did you mean '" + *near + "'?)";
        else
          msg += " (expected one of: " + join(known_keys) + ")";
        r.fail(key.Mark(), child_path(self_.path, clip(name)), msg);
      }
      entries_.push_back(Val{value, value.IsNull() ? key.Mark() : value.Mark(), key.Mark(), path});
      names_.push_back(name);
    }
  }

  std::optional<Val> get(std::string_view key) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == key) return entries_[i];
    return std::nullopt;
  }
  bool has(std::string_view key) const { return get(key).has_value(); }
  Val require(const std::string& key, const std::string& why = "") const {
    if (auto v = get(key)) return *v;
    reader_->missing(self_, key, why);
  }
  const Val& self() const { return self_; }
  const std::vector<Val>& entries() const { return entries_; }
  const std::vector<std::string>& names() const { return names_; }

 private:
  const Reader* reader_;
  Val self_;
  std::vector<Val> entries_;
  std::vector<std::string> names_;
};

Fields Reader::fields(const Val& v, std::initializer_list<const char*> known) const {
  return Fields(*this, v, known);
}

// ---------------------------------------------------------------------------------------------
// The scenario, section by section.

struct ScriptEntry {
  Step k = 0;
  Action action;
  Val entry;
  Val k_val;
};

class ScenarioParser {
 public:
  ScenarioParser(const std::string& text, const std::string& path) : r_(path) {
    out_.path = path;
    out_.text = text;
  }

  Scenario parse() {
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
    if (const auto p = top.get("planner")) parse_planner(*p);
    if (const auto s = top.get("summary")) parse_summary(*s);

    out_.game = std::make_shared<const GameSpec>(std::move(spec_));
    return std::move(out_);
  }

 private:
  Val load_root() {
    std::vector<YAML::Node> docs;
    try {
      docs = YAML::LoadAll(out_.text);
    } catch (const YAML::ParserException& e) {
      r_.fail(e.mark, "", "YAML syntax error: " + e.msg);
    } catch (const YAML::Exception& e) {
      r_.fail(e.mark, "", "YAML error: " + e.msg);
    }
    if (docs.empty() || docs[0].IsNull())
      throw InputError(out_.path, 0, 0, "",
                       "the scenario is empty: expected a map with name, steps, network, attacker "
                       "and defender");
    if (docs.size() > 1)
      r_.fail(
          docs[1].Mark(), "",
          "a scenario file holds one YAML document, this one has " + std::to_string(docs.size()));
    const YAML::Mark m = docs[0].Mark();
    const Val root{docs[0], m, m, ""};
    if (!root.node.IsMap())
      r_.fail(root, "the top level must be a map of keys (name, steps, network, ...), got " +
                        describe(root.node));
    return root;
  }

  // ----- network

  int n() const { return agents_; }
  int m() const { return static_cast<int>(edges_.size()); }

  std::string agent_label(int i) const {
    std::string s = "agent " + std::to_string(i);
    if (!out_.agent_names.empty()) s += " (" + out_.agent_names[static_cast<std::size_t>(i)] + ")";
    return s;
  }
  std::string edge_label(int e) const {
    const Edge& ed = edges_[static_cast<std::size_t>(e)];
    auto who = [&](int i) {
      return out_.agent_names.empty() ? std::to_string(i)
                                      : out_.agent_names[static_cast<std::size_t>(i)];
    };
    return "edge " + std::to_string(e) + " (" + who(ed.u) + "-" + who(ed.v) + ")";
  }

  // An agent by index, or by name when the agents were named.
  int agent_ref(const Val& v) const {
    if (!v.node.IsScalar()) r_.fail(v, "expected an agent index or name, got " + describe(v.node));
    const std::string& s = v.node.Scalar();
    // Names are never numbers (parse_agents), so anything numeric here is meant as an index and
    // integer() explains what is wrong with it (quotes, a fraction).
    double ignored = 0.0;
    if (parse_double(s, ignored) != NumParse::not_number) {
      if (!is_int_literal(s) && v.node.Tag() != "!")
        r_.fail(v, "expected an agent index (an integer) or name, got " + clip(s));
      const std::int64_t i = r_.integer(v);
      if (i < 0 || i >= n())
        r_.fail(v, "agent index " + fmt(i) + " is out of range: the network has " +
                       std::to_string(n()) + " agents (0.." + std::to_string(n() - 1) + ")");
      return static_cast<int>(i);
    }
    if (out_.agent_names.empty())
      r_.fail(v, "unknown agent '" + clip(s) +
                     "': the agents were given as a count, so they are named by index 0.." +
                     std::to_string(n() - 1));
    const auto it = std::find(out_.agent_names.begin(), out_.agent_names.end(), s);
    if (it == out_.agent_names.end()) {
      std::string msg = "unknown agent '" + clip(s) + "'";
      if (const auto near = closest(s, out_.agent_names)) msg += " (did you mean '" + *near + "'?)";
      r_.fail(v, msg);
    }
    return static_cast<int>(it - out_.agent_names.begin());
  }

  int edge_ref(const Val& v) const {
    const std::int64_t e = r_.integer(v);
    if (e < 0 || e >= m())
      r_.fail(v, "edge index " + fmt(e) + " is out of range: the network has " +
                     std::to_string(m()) + " edges" +
                     (m() > 0 ? " (0.." + std::to_string(m() - 1) + ")" : ""));
    return static_cast<int>(e);
  }

  void parse_network(const Val& v) {
    const Fields net =
        r_.fields(v, {"agents", "edges", "weights", "x0", "link", "dynamics", "endpoint",
                      "join_timeout", "reply_timeout", "on_error", "fallback", "token"});
    parse_agents(net.require("agents"));
    const Val edges_val = net.require("edges");
    parse_edges(edges_val);
    const Val weights_val = net.require("weights");
    std::vector<double> weights = parse_weights(weights_val);
    // x0 before the graph is built: its length bounds n by the file's size, so a huge agent
    // count fails here instead of allocating.
    parse_x0(net.require("x0"));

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
                                 fmt(sums[static_cast<std::size_t>(i)]) +
                                 " (each agent's weights must sum to less than 1)");

    if (const auto link = net.get("link"))
      parse_link(*link);
    else
      spec_.link = LinkModel::binary(m());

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
  ExternalPeerConfig parse_peer(const Fields& f, bool may_fall_back) {
    ExternalPeerConfig peer;
    const Val endpoint = f.require("endpoint");
    check_endpoint(endpoint);
    peer.endpoint = r_.text(endpoint);
    if (const auto t = f.get("join_timeout")) peer.join_timeout = r_.positive(*t);
    if (const auto t = f.get("reply_timeout")) peer.reply_timeout = r_.positive(*t);
    if (const auto t = f.get("token")) peer.token = parse_token(*t);
    PeerEndpoint ep;
    try {
      ep = PeerEndpoint::parse(peer.endpoint);
    } catch (const std::invalid_argument& e) {
      r_.fail(endpoint, e.what());  // should the two parsers ever differ: still an input error
    }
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

  // A peer's token: a literal string, {env: NAME} or {file: PATH} (relative to the scenario's
  // directory). No message quotes it.
  std::string parse_token(const Val& v) const {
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
        if (value == nullptr)
          r_.fail(*env, "the environment variable " + clip(name) + " is not set");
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

  void parse_agents(const Val& v) {
    if (v.node.IsScalar()) {
      agents_ = r_.small_int(v, 1);
      return;
    }
    if (!v.node.IsSequence())
      r_.fail(v, "expected an agent count or a list of agent names, got " + describe(v.node));
    const std::vector<Val> names = r_.items(v);
    if (names.empty()) r_.fail(v, "the list of agent names is empty (at least one agent)");
    for (const Val& item : names) {
      const std::string name = r_.text(item);
      if (name.empty()) r_.fail(item, "agent names must not be empty");
      double ignored = 0.0;
      if (parse_double(name, ignored) != NumParse::not_number)
        r_.fail(item, "agent names may not be numbers ('" + clip(name) +
                          "' would read as an agent index in edges and scripts)");
      for (std::size_t j = 0; j < out_.agent_names.size(); ++j)
        if (out_.agent_names[j] == name)
          r_.fail(item,
                  "duplicate agent name '" + clip(name) + "' (also " + item_path(v.path, j) + ")");
      out_.agent_names.push_back(name);
    }
    agents_ = static_cast<int>(out_.agent_names.size());
  }

  void parse_edges(const Val& v) {
    const std::vector<Val> items = r_.items(v);
    if (items.size() > static_cast<std::size_t>(kMaxMaskBits))
      r_.fail(v, "jamsim keeps edge sets in 64-bit masks; this graph has " +
                     std::to_string(items.size()) + " edges (at most 64)");
    std::map<std::pair<int, int>, std::size_t> seen;
    for (std::size_t e = 0; e < items.size(); ++e) {
      const Val& item = items[e];
      if (!item.node.IsSequence())
        r_.fail(item, "an edge is a list of two agents, got " + describe(item.node));
      const std::vector<Val> ends = r_.items(item);
      if (ends.size() != 2)
        r_.fail(item,
                "an edge is a list of two agents, got " + std::to_string(ends.size()) + " items");
      const int u = agent_ref(ends[0]);
      const int w = agent_ref(ends[1]);
      if (u == w) r_.fail(item, "self-loop: " + agent_label(u) + " is linked to itself");
      const auto key = std::minmax(u, w);
      if (const auto it = seen.find(key); it != seen.end())
        r_.fail(item, "duplicate edge: " + agent_label(u) + " and " + agent_label(w) +
                          " are already linked by " + item_path(v.path, it->second));
      seen.emplace(key, e);
      edges_.push_back(Edge{u, w});
    }
  }

  std::vector<double> parse_weights(const Val& v) const {
    if (v.node.IsScalar())
      return std::vector<double>(static_cast<std::size_t>(m()), r_.positive(v));
    if (!v.node.IsSequence())
      r_.fail(v, "expected a number or a list of one number per edge, got " + describe(v.node));
    const std::vector<Val> items = r_.items(v);
    if (items.size() != static_cast<std::size_t>(m()))
      r_.fail(v, "expected one weight per edge: got " + std::to_string(items.size()) +
                     " weights for " + std::to_string(m()) + " edges");
    std::vector<double> out;
    for (const Val& item : items) out.push_back(r_.positive(item));
    return out;
  }

  void parse_x0(const Val& v) {
    const std::vector<Val> rows = r_.items(v);
    if (rows.size() != static_cast<std::size_t>(n()))
      r_.fail(v, "expected one state per agent: got " + std::to_string(rows.size()) + " for " +
                     std::to_string(n()) + " agents");
    const Val& first = rows[0];
    if (first.node.IsScalar()) {
      out_.x0.resize(n(), 1);
      for (int i = 0; i < n(); ++i) {
        const Val& row = rows[static_cast<std::size_t>(i)];
        if (!row.node.IsScalar())
          r_.fail(row, "expected a number, as in " + first.path + ", got " + describe(row.node));
        out_.x0(i, 0) = r_.number(row);
      }
      return;
    }
    if (!first.node.IsSequence())
      r_.fail(first, "expected a number or a list of numbers, got " + describe(first.node));
    const std::size_t d = first.node.size();
    if (d == 0) r_.fail(first, "a state needs at least one coordinate");
    out_.x0.resize(n(), static_cast<Eigen::Index>(d));
    for (int i = 0; i < n(); ++i) {
      const Val& row = rows[static_cast<std::size_t>(i)];
      if (!row.node.IsSequence())
        r_.fail(row, "expected a list of " + std::to_string(d) + " numbers, as in " + first.path +
                         ", got " + describe(row.node));
      const std::vector<Val> coords = r_.items(row);
      if (coords.size() != d)
        r_.fail(row, "expected " + std::to_string(d) + " numbers (the dimension of " + first.path +
                         "), got " + std::to_string(coords.size()));
      for (std::size_t c = 0; c < d; ++c)
        out_.x0(i, static_cast<Eigen::Index>(c)) = r_.number(coords[c]);
    }
  }

  void check_connected(const Val& edges_val) const {
    const std::vector<int> label = spec_.graph.component_labels(spec_.graph.all_edges());
    std::vector<std::string> lost;
    int count = 0;
    for (int i = 0; i < n(); ++i) {
      if (label[static_cast<std::size_t>(i)] == 0) continue;
      ++count;
      constexpr int kListed = 10;
      if (count <= kListed) {
        lost.push_back(std::to_string(i) +
                       (out_.agent_names.empty()
                            ? ""
                            : " (" + out_.agent_names[static_cast<std::size_t>(i)] + ")"));
      }
    }
    if (count == 0) return;
    std::string who = join(lost);
    if (count > static_cast<int>(lost.size()))
      who += " and " + std::to_string(count - static_cast<int>(lost.size())) + " more";
    r_.fail(edges_val,
            "the graph is disconnected: " + std::string(count == 1 ? "agent " : "agents ") + who +
                (count == 1 ? " is" : " are") + " unreachable from " + agent_label(0));
  }

  void parse_link(const Val& v) {
    const Fields lf = r_.fields(v, {"model", "noise", "tx_power", "boost_power", "jam_normal",
                                    "jam_strong", "threshold", "gains", "jam_gains"});
    const std::string model = r_.word(lf.require("model"), {"binary", "sinr"});
    if (model == "binary") {
      for (std::size_t i = 0; i < lf.names().size(); ++i)
        if (lf.names()[i] != "model")
          r_.fail(lf.entries()[i].key_mark, lf.entries()[i].path,
                  "only the sinr link model takes this key (this one is binary)");
      spec_.link = LinkModel::binary(m());
      return;
    }
    SinrParams p;
    auto read = [&](const char* key, double& into, bool may_be_zero) {
      if (const auto x = lf.get(key)) into = may_be_zero ? r_.non_negative(*x) : r_.positive(*x);
    };
    read("noise", p.noise, false);
    read("tx_power", p.tx_power, false);
    read("boost_power", p.boost_power, false);
    read("jam_normal", p.jam_normal, true);
    read("jam_strong", p.jam_strong, true);
    read("threshold", p.threshold, false);
    auto per_edge = [&](const char* key, std::vector<double>& into) {
      const auto x = lf.get(key);
      if (!x) return;
      const std::vector<Val> items = r_.items(*x);
      if (items.size() != static_cast<std::size_t>(m()))
        r_.fail(*x, "expected one gain per edge: got " + std::to_string(items.size()) + " for " +
                        std::to_string(m()) + " edges");
      for (const Val& item : items) into.push_back(r_.positive(item));
    };
    per_edge("gains", p.gains);
    per_edge("jam_gains", p.jam_gains);
    try {
      spec_.link = LinkModel::sinr(p, m());
    } catch (const std::invalid_argument& e) {
      r_.fail(v, e.what());
    }
    const Mask quiet_down = spec_.link.down_when_quiet();
    if (quiet_down != 0) {
      const int e = std::countr_zero(quiet_down);
      r_.fail(v, edge_label(e) + " is down with no jamming and no boost: SINR " +
                     fmt(spec_.link.sinr_of(e, JamLevel::none, false)) + " < threshold " +
                     fmt(p.threshold));
    }
  }

  void parse_utility(const Val& v) {
    const Fields u = r_.fields(v, {"a", "b"});
    if (const auto a = u.get("a")) spec_.a = r_.non_negative(*a);
    if (const auto b = u.get("b")) spec_.b = r_.non_negative(*b);
  }

  // ----- players

  PlayerConfig parse_player(Role role, const Val& v) {
    const bool attacker = role == Role::attacker;
    const std::string who = to_string(role);
    const Fields pf =
        attacker ? r_.fields(v, {"mode", "strategy", "energy", "cost", "horizon", "period",
                                 "offset", "schedule", "script", "endpoint", "join_timeout",
                                 "reply_timeout", "on_error", "fallback", "token"})
                 : r_.fields(v, {"strategy", "energy", "cost", "horizon", "period", "offset",
                                 "schedule", "script", "endpoint", "join_timeout", "reply_timeout",
                                 "on_error", "fallback", "token"});
    PlayerConfig config;
    PlayerSpec ps;

    if (attacker) {
      if (const auto mode = pf.get("mode")) {
        if (r_.word(*mode, {"edge", "node"}) == "node") {
          spec_.mode = AttackMode::node;
          if (n() > kMaxMaskBits)
            r_.fail(*mode, "jamsim keeps node sets in 64-bit masks; this graph has " +
                               std::to_string(n()) + " agents (at most 64 in node mode)");
        }
      }
    }

    const Val strategy_val = pf.require("strategy");
    const std::string strategy =
        r_.word(strategy_val, {"rolling-horizon", "scripted", "none", "external"});
    config.strategy = strategy == "rolling-horizon" ? StrategyKind::rolling_horizon
                      : strategy == "scripted"      ? StrategyKind::scripted
                      : strategy == "external"      ? StrategyKind::external
                                                    : StrategyKind::none;
    const bool none = config.strategy == StrategyKind::none;
    const std::string only_none = "only strategy none may leave it out";

    // Energy and cost.
    if (const auto e = pf.get("energy")) {
      const Fields ef = r_.fields(*e, {"kappa", "rho"});
      ps.energy.kappa = r_.positive(ef.require("kappa"));
      ps.energy.rho = r_.positive(ef.require("rho"));
      if (ps.energy.kappa < ps.energy.rho)
        out_.warnings.push_back(who + ".energy: kappa < rho (the paper asks kappa >= rho)");
    } else if (none) {
      ps.energy = EnergyParams{1.0, 1.0};
    } else {
      r_.missing(v, "energy", only_none);
    }
    if (const auto c = pf.get("cost")) {
      if (attacker) {
        const Fields cf = r_.fields(*c, {"normal", "strong"});
        spec_.cost_normal = r_.positive(cf.require("normal"));
        spec_.cost_strong = r_.positive(cf.require("strong"));
        if (spec_.cost_strong <= spec_.cost_normal)
          out_.warnings.push_back(
              "attacker.cost: strong <= normal (the paper has strong jamming cost more than "
              "normal jamming)");
      } else {
        const Fields cf = r_.fields(*c, {"recover"});
        spec_.cost_recover = r_.positive(cf.require("recover"));
      }
    } else if (!none) {
      r_.missing(v, "cost", only_none);
    }

    // External peer keys: only strategy external takes them.
    bool fallback_rh = false;
    for (const char* key :
         {"endpoint", "join_timeout", "reply_timeout", "on_error", "fallback", "token"}) {
      const auto x = pf.get(key);
      if (x && config.strategy != StrategyKind::external)
        r_.fail(
            x->key_mark, x->path,
            "only strategy external takes this key (this player's strategy is " + strategy + ")");
    }
    if (config.strategy == StrategyKind::external) {
      config.external = parse_peer(pf, true);
      fallback_rh = config.external.fallback == ExternalPeerConfig::Fallback::rolling_horizon;
    }

    // Horizon and schedule.
    const auto horizon_val = pf.get("horizon");
    if (horizon_val)
      ps.horizon = r_.small_int(*horizon_val, 1);
    else if (config.strategy == StrategyKind::rolling_horizon)
      r_.missing(v, "horizon", "strategy rolling-horizon plans over it");
    else if (fallback_rh)
      r_.missing(v, "horizon", "the rolling-horizon fallback plans over it");
    ps.schedule = parse_schedule(pf, none, ps.horizon, horizon_val.has_value(), strategy);

    // Script.
    const auto script_val = pf.get("script");
    if (script_val && config.strategy != StrategyKind::scripted)
      r_.fail(script_val->key_mark, script_val->path,
              "only strategy scripted takes a script (this player's strategy is " + strategy + ")");
    if (config.strategy == StrategyKind::scripted) {
      if (!script_val) r_.missing(v, "script", "strategy scripted plays it");
      config.script = parse_script(role, *script_val, ps);
    }

    spec_.players[static_cast<std::size_t>(index(role))] = ps;
    return config;
  }

  void check_endpoint(const Val& v) const {
    const std::string s = r_.text(v);
    const std::string tcp = "tcp://";
    const std::string unix_prefix = "unix:";
    if (s.rfind(tcp, 0) == 0) {
      const std::string rest = s.substr(tcp.size());
      const std::size_t colon = rest.rfind(':');
      if (colon == std::string::npos || colon == 0)
        r_.fail(v, "expected tcp://HOST:PORT, got '" + clip(s) + "'");
      const std::string port = rest.substr(colon + 1);
      std::int64_t p = 0;
      const bool digits = !port.empty() && is_int_literal(port) && port[0] != '-' &&
                          port[0] != '+' && port.size() <= 5;
      if (digits) std::from_chars(port.data(), port.data() + port.size(), p);
      if (!digits || p < 1 || p > 65535)
        r_.fail(v, "the port of '" + clip(s) + "' must be an integer in 1..65535");
      return;
    }
    if (s.rfind(unix_prefix, 0) == 0) {
      if (s.size() == unix_prefix.size())
        r_.fail(v, "unix: needs a socket path, as in unix:/tmp/x");
      return;
    }
    r_.fail(v, "expected \"tcp://127.0.0.1:PORT\" or \"unix:PATH\", got '" + clip(s) + "'");
  }

  DecisionSchedule parse_schedule(const Fields& pf, bool none, int horizon, bool horizon_given,
                                  const std::string& strategy) const {
    const auto period_val = pf.get("period");
    const auto offset_val = pf.get("offset");
    const auto list_val = pf.get("schedule");
    if (none) {
      for (const auto& x : {period_val, offset_val, list_val})
        if (x)
          r_.fail(x->key_mark, x->path, "strategy none never decides, so it takes no schedule");
      return DecisionSchedule::never();
    }
    const std::string h = std::to_string(horizon) + (horizon_given ? "" : " (the default)");
    if (list_val) {
      if (period_val || offset_val)
        r_.fail(list_val->key_mark, list_val->path,
                "give either schedule or period/offset, not both");
      const std::vector<Val> items = r_.items(*list_val);
      if (items.empty())
        r_.fail(*list_val, "an explicit schedule needs at least one decision step (strategy " +
                               strategy + " must decide)");
      std::vector<Step> steps;
      for (const Val& item : items) {
        const Step k = r_.at_least(item, 0);
        if (!steps.empty()) {
          const Step prev = steps.back();
          if (k <= prev)
            r_.fail(item, "decision steps must be strictly increasing: " + fmt(k) +
                              " comes after " + fmt(prev));
          if (k - prev > horizon)
            r_.fail(item, "the gap from step " + fmt(prev) + " to step " + fmt(k) + " is " +
                              fmt(k - prev) + ", longer than the horizon " + h +
                              " (the plan of step " + fmt(prev) + " runs out before step " +
                              fmt(k) + ")");
        }
        steps.push_back(k);
      }
      return DecisionSchedule::explicit_steps(std::move(steps));
    }
    Step period = 1;
    Step offset = 0;
    if (period_val) {
      period = r_.at_least(*period_val, 1);
      if (period > horizon)
        r_.fail(*period_val, "period " + fmt(period) + " is longer than the horizon " + h +
                                 " (a plan must not run out before the next decision)");
    }
    if (offset_val) offset = r_.at_least(*offset_val, 0);
    return DecisionSchedule::periodic(period, offset);
  }

  std::vector<std::pair<Step, Action>> parse_script(Role role, const Val& v,
                                                    const PlayerSpec& ps) const {
    const bool attacker = role == Role::attacker;
    const bool node_mode = attacker && spec_.mode == AttackMode::node;
    const std::string who = to_string(role);
    const std::vector<Val> items = r_.items(v);
    std::vector<ScriptEntry> entries;
    std::map<Step, std::string> by_step;

    for (const Val& item : items) {
      const Fields ef = r_.fields(item, {"k", "normal", "strong", "recover"});
      const Val k_val = ef.require("k");
      const Step k = r_.integer(k_val);
      if (k < 0 || k >= out_.steps)
        r_.fail(k_val,
                "step " + fmt(k) + " is outside the run: k must be in 0.." + fmt(out_.steps - 1));
      if (const auto it = by_step.find(k); it != by_step.end())
        r_.fail(k_val, "step " + fmt(k) + " is already scripted by " + it->second);
      by_step.emplace(k, item.path);

      for (std::size_t i = 0; i < ef.names().size(); ++i) {
        const std::string& key = ef.names()[i];
        const Val& x = ef.entries()[i];
        if (attacker && key == "recover")
          r_.fail(x.key_mark, x.path,
                  "recover is a defender action; attacker script entries take normal and strong");
        if (!attacker && (key == "normal" || key == "strong"))
          r_.fail(x.key_mark, x.path,
                  "jamming is an attacker action; defender script entries take recover");
      }

      // A list of edges (or agents, in node mode), each at most once.
      auto read_set = [&](const char* key, bool nodes, Mask other, const char* other_key) {
        std::vector<int> list;
        const auto x = ef.get(key);
        if (!x) return list;
        const std::vector<Val> members = r_.items(*x);
        for (const Val& mv : members) {
          const int id = nodes ? agent_ref(mv) : edge_ref(mv);
          const std::string what = nodes ? agent_label(id) : "edge " + std::to_string(id);
          if (std::find(list.begin(), list.end(), id) != list.end())
            r_.fail(mv, what + " is listed twice");
          if ((other & bit(id)) != 0)
            r_.fail(mv,
                    what + " is also in " + other_key + " (normal and strong must be disjoint)");
          list.push_back(id);
        }
        return list;
      };

      Action act;
      if (attacker) {
        const std::vector<int> normal = read_set("normal", node_mode, 0, "");
        const std::vector<int> strong =
            read_set("strong", node_mode, list_to_mask(normal), "normal");
        if (node_mode) {
          act = spec_.node_attack(list_to_mask(normal), list_to_mask(strong));
        } else {
          act.normal = list_to_mask(normal);
          act.strong = list_to_mask(strong);
        }
      } else {
        act.recover = list_to_mask(read_set("recover", false, 0, ""));
      }
      entries.push_back(ScriptEntry{k, act, item, k_val});
    }

    // An entry outside every commitment would be silently dropped by the runner.
    const std::optional<Step> first = ps.schedule.first_at_or_after(0);
    std::optional<Step> last_end;
    Step last = 0;
    if (ps.schedule.kind() == DecisionSchedule::Kind::explicit_steps) {
      last = ps.schedule.steps().back();
      last_end = ps.schedule.commitment_end(last, ps.horizon);
    }
    for (const ScriptEntry& se : entries) {
      if (first && se.k < *first)
        r_.fail(se.k_val, "step " + fmt(se.k) + " is never applied: the " + who +
                              "'s first decision is at step " + fmt(*first));
      if (last_end && se.k > *last_end)
        r_.fail(se.k_val, "step " + fmt(se.k) + " is never applied: the " + who +
                              "'s last decision, at step " + fmt(last) +
                              ", commits it only up to step " + fmt(*last_end));
    }

    std::stable_sort(entries.begin(), entries.end(),
                     [](const ScriptEntry& x, const ScriptEntry& y) { return x.k < y.k; });
    double spent = 0.0;
    std::vector<std::pair<Step, Action>> script;
    for (const ScriptEntry& se : entries) {
      const double cost = spec_.cost(role, se.action);
      if (!ps.energy.affordable(spent, se.k, cost))
        r_.fail(se.entry,
                "unaffordable at step " + fmt(se.k) + ": it costs " + fmt(cost) +
                    ", the script has spent " + fmt(spent) +
                    " before it, and the supply is kappa + rho*k = " + fmt(ps.energy.supply(se.k)));
      spent += cost;
      script.emplace_back(se.k, se.action);
    }
    return script;
  }

  // ----- planner and summary

  void parse_planner(const Val& v) {
    const Fields pf = r_.fields(v, {"node_limit", "threads"});
    if (const auto x = pf.get("node_limit"))
      out_.planner.node_limit = static_cast<std::uint64_t>(r_.at_least(*x, 1));
    if (const auto x = pf.get("threads"))
      out_.planner.threads = static_cast<int>(r_.in_range(*x, 1, 64));
  }

  void parse_summary(const Val& v) {
    const Fields sf = r_.fields(v, {"window", "cluster_tol"});
    if (const auto x = sf.get("window")) out_.summary.window = r_.at_least(*x, 1);
    if (const auto x = sf.get("cluster_tol")) out_.summary.cluster_tol = r_.positive(*x);
  }

  Reader r_;
  Scenario out_;
  GameSpec spec_;
  int agents_ = 0;
  std::vector<Edge> edges_;
};

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& path) {
  return ScenarioParser(text, path).parse();
}

Scenario load_scenario(const std::string& path) {
  auto unreadable = [&](const char* fallback) {
    const int err = errno;
    return InputError(
        path, 0, 0, "",
        std::string("cannot read file: ") + (err != 0 ? std::strerror(err) : fallback));
  };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, 0, "", "cannot read file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw unreadable("it could not be opened");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw unreadable("a read failed");
  return parse_scenario(text, path);
}

}  // namespace jamsim
