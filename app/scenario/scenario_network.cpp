// The network section of a scenario: agents, edges, weights, x0 and the link model, and the
// bounds on the inputs that keep every number a run computes finite.

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/link_models.hpp"
#include "app/scenario/scenario_parser.hpp"

namespace jamsim::scenario_detail {

std::string ScenarioParser::agent_label(int i) const {
  std::string s = "agent " + std::to_string(i);
  if (!out_.agent_names.empty()) s += " (" + out_.agent_names[static_cast<std::size_t>(i)] + ")";
  return s;
}

std::string ScenarioParser::edge_label(int e) const {
  const Edge& ed = edges_[static_cast<std::size_t>(e)];
  auto who = [&](int i) {
    return out_.agent_names.empty() ? std::to_string(i)
                                    : out_.agent_names[static_cast<std::size_t>(i)];
  };
  return "edge " + std::to_string(e) + " (" + who(ed.u) + "-" + who(ed.v) + ")";
}

// An agent by index, or by name when the agents were named.
int ScenarioParser::agent_ref(const Val& v) const {
  if (!v.node.IsScalar())
    r_.fail(v, "expected an agent index or name, got " + describe(v.node),
            InputProblem::wrong_type);
  const std::string& s = r_.scalar(v);
  // Names are never numbers (parse_agents), so anything numeric here is meant as an index and
  // integer() explains what is wrong with it (quotes, a fraction).
  double ignored = 0.0;
  if (parse_double(s, ignored) != NumParse::not_number) {
    if (!is_int_literal(s) && v.node.Tag() != "!")
      r_.fail(v, "expected an agent index (an integer) or name, got " + clip(s),
              InputProblem::wrong_type);
    const std::int64_t i = r_.integer(v);
    if (i < 0 || i >= n())
      r_.fail(v, "agent index " + format_number(i) + " is out of range: the network has " +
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

int ScenarioParser::edge_ref(const Val& v) const {
  const std::int64_t e = r_.integer(v);
  if (e < 0 || e >= m())
    r_.fail(v, "edge index " + format_number(e) + " is out of range: the network has " +
                   std::to_string(m()) + " edges" +
                   (m() > 0 ? " (0.." + std::to_string(m() - 1) + ")" : ""));
  return static_cast<int>(e);
}

void ScenarioParser::parse_agents(const Val& v) {
  if (v.node.IsScalar()) {
    agents_ = r_.small_int(v, 1);
    return;
  }
  if (!v.node.IsSequence())
    r_.fail(v, "expected an agent count or a list of agent names, got " + describe(v.node),
            InputProblem::wrong_type);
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

void ScenarioParser::parse_edges(const Val& v) {
  const std::vector<Val> items = r_.items(v);
  std::map<std::pair<int, int>, std::size_t> seen;
  for (std::size_t e = 0; e < items.size(); ++e) {
    const Val& item = items[e];
    if (!item.node.IsSequence())
      r_.fail(item, "an edge is a list of two agents, got " + describe(item.node),
              InputProblem::wrong_type);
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

std::vector<double> ScenarioParser::parse_weights(const Val& v) const {
  // A rule's name, or a near miss of one (suggested); any other word is a number mistyped.
  double ignored = 0.0;
  if (v.node.IsScalar() && parse_double(r_.scalar(v), ignored) == NumParse::not_number &&
      closest(r_.scalar(v), {"metropolis", "max-degree"}))
    return rule_weights(v);
  if (v.node.IsScalar()) return std::vector<double>(static_cast<std::size_t>(m()), r_.positive(v));
  if (!v.node.IsSequence())
    r_.fail(v, "expected a number or a list of one number per edge, got " + describe(v.node),
            InputProblem::wrong_type);
  const std::vector<Val> items = r_.items(v);
  if (items.size() != static_cast<std::size_t>(m()))
    r_.fail(v, "expected one weight per edge: got " + std::to_string(items.size()) +
                   " weights for " + std::to_string(m()) + " edges");
  std::vector<double> out;
  for (const Val& item : items) out.push_back(r_.positive(item));
  return out;
}

void ScenarioParser::parse_x0(const Val& v) {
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
        r_.fail(row, "expected a number, as in " + first.path + ", got " + describe(row.node),
                InputProblem::wrong_type);
      out_.x0(i, 0) = r_.number(row);
    }
    return;
  }
  if (!first.node.IsSequence())
    r_.fail(first, "expected a number or a list of numbers, got " + describe(first.node),
            InputProblem::wrong_type);
  const std::size_t d = first.node.size();
  if (d == 0) r_.fail(first, "a state needs at least one coordinate");
  r_.charge(v,
            static_cast<std::size_t>(n()) * d);  // before the allocation: aliases can repeat rows
  out_.x0.resize(n(), static_cast<Eigen::Index>(d));
  for (int i = 0; i < n(); ++i) {
    const Val& row = rows[static_cast<std::size_t>(i)];
    if (!row.node.IsSequence())
      r_.fail(row,
              "expected a list of " + std::to_string(d) + " numbers, as in " + first.path +
                  ", got " + describe(row.node),
              InputProblem::wrong_type);
    const std::vector<Val> coords = r_.items(row);
    if (coords.size() != d)
      r_.fail(row, "expected " + std::to_string(d) + " numbers (the dimension of " + first.path +
                       "), got " + std::to_string(coords.size()));
    for (std::size_t c = 0; c < d; ++c)
      out_.x0(i, static_cast<Eigen::Index>(c)) = r_.number(coords[c]);
  }
}

void ScenarioParser::check_connected(const Val& edges_val) const {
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

// The named model's parser, from the registry (app/scenario/link_models.hpp).
void ScenarioParser::parse_link(const Val& v) {
  const Fields lf = link_fields(r_, v);
  const std::string model = r_.word(lf.require("model"), link_models().names());
  const LinkModelEntry& entry = *link_models().find(model);
  for (std::size_t i = 0; i < lf.names().size(); ++i)
    if (lf.names()[i] != "model" && !entry.takes(lf.names()[i]))
      r_.fail(lf.entries()[i].key_mark, lf.entries()[i].path,
              "only the " + link_models().takers(lf.names()[i]) +
                  " link model takes this key (this one is " + model + ")");
  const State* positions =
      out_.generated && out_.generated->positions.rows() > 0 ? &out_.generated->positions : nullptr;
  spec_.link = entry.parse(
      LinkModelInput{r_, v, lf, m(), [this](int e) { return edge_label(e); }, edges_, positions});
}

// ----- bounds that keep every computed number finite (docs/scenario.md, "Number range")
void ScenarioParser::check_no_overflow() const {
  const long double zmax = check_state_span();
  // c(G) is at most n^2 in magnitude; a stage payoff a z - b c is summed over at most a window
  // of the longer horizon (a decision's value, the planner's tree).
  const long double window = std::max(spec_.players[0].horizon, spec_.players[1].horizon);
  const long double steps = static_cast<long double>(kLongestRun);
  const long double n2 = static_cast<long double>(n()) * n();
  if (static_cast<long double>(spec_.a) * zmax * window > kHalfMax)
    r_.fail(overflow_.a ? *overflow_.a : *overflow_.x0,
            "a * z summed over a horizon can overflow a double (z can reach " +
                format_number(static_cast<double>(zmax)) + "); make a or the spread of x0 smaller");
  if (static_cast<long double>(spec_.b) * n2 * window > kHalfMax)
    r_.fail(overflow_.b ? *overflow_.b : *overflow_.x0,
            "b * c(G) summed over a horizon can overflow a double");
  for (const auto& energy : overflow_.energy) {
    if (!energy) continue;
    const long double kappa = r_.number(energy->kappa);
    const long double rho = r_.number(energy->rho);
    if (kappa > kHalfMax) r_.fail(energy->kappa, "too large: the supply kappa + rho*k overflows");
    if (rho * steps > kHalfMax)
      r_.fail(energy->rho, "too large: the supply kappa + rho*k overflows a double within " +
                               std::to_string(kLongestRun) + " steps");
  }
  // The most elements one action can hold (at least 64, the bound of the exact planner's masks).
  const int most = std::max({kMaxMaskBits, spec_.graph.edge_count(), n()});
  for (const Val& cost : overflow_.costs)
    if (static_cast<long double>(r_.number(cost)) * most > kHalfMax)
      r_.fail(cost, "too large: the cost of jamming or recovering " + std::to_string(most) +
                        " edges overflows a double");
}

// Consensus keeps every coordinate within the range of x0 (each state is a convex combination),
// so the differences it computes and the disagreement z stay finite when these bounds hold.
// Returns the largest z.
long double ScenarioParser::check_state_span() const {
  long double zmax = 0.0L;
  const Eigen::Index d = out_.x0.cols();
  for (Eigen::Index c = 0; c < d; ++c) {
    const double span = out_.x0.col(c).maxCoeff() - out_.x0.col(c).minCoeff();
    if (!std::isfinite(span))
      r_.fail(*overflow_.x0, "coordinate " + std::to_string(c) +
                                 " of the states spans more than a double holds (the "
                                 "difference of two states overflows)");
    zmax += static_cast<long double>(span) * span;
  }
  const long double pairs = static_cast<long double>(n()) * (n() - 1) / 2;
  zmax *= pairs;
  if (zmax > kHalfMax)
    r_.fail(*overflow_.x0,
            "the states are so far apart that the disagreement z overflows a "
            "double (the sum over pairs of squared distances)");
  return zmax;
}

}  // namespace jamsim::scenario_detail
