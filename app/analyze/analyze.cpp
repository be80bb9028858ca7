#include "app/analyze/analyze.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "agents/clustering.hpp"
#include "agents/connectivity.hpp"
#include "app/errors/exit_status.hpp"
#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"
#include "app/text/text.hpp"
#include "app/trace/recorder.hpp"
#include "app/trace/trace_record.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::ordered_json;

// Ratios are compared with an absolute slack so that 0.3 / 0.1 counts as 3 (floating division
// gives 2.9999999999999996), the same slack as the energy test of MODEL.md section 3.
constexpr double kSlack = 1e-9;
// Cumulative energies in a trace are sums of many costs; their increments are compared loosely.
constexpr double kEnergySlack = 1e-6;

bool at_least(double x, double y) {
  return x >= y - kSlack;
}
int floor_ratio(double x) {
  return static_cast<int>(std::floor(x + kSlack));
}
std::string num(double x) {
  return fmt::format("{:g}", x);
}

std::string group_text(const std::vector<std::vector<int>>& groups) {
  std::vector<std::string> parts;
  for (const auto& g : groups) parts.push_back(fmt::format("{{{}}}", fmt::join(g, ",")));
  return fmt::format("{}", fmt::join(parts, " "));
}

std::string list_text(const std::optional<std::vector<int>>& v) {
  return v ? fmt::format("[{}]", fmt::join(*v, ", ")) : std::string("not computed");
}

// Bad trace input, reported like a scenario error (exit status 2): the shared reader's error, so
// `analyze --trace` and `jamsim trace` refuse a line alike.
using TraceError = TraceInputError;

// ---------------------------------------------------------------------------------------------
// What the scenario is, in the paper's terms.

struct GraphFacts {
  int n = 0;
  int m = 0;
  int lambda = 0;
  int kappa = 0;
  std::optional<std::vector<int>> theta;
  std::optional<std::vector<int>> theta_nodes;

  // Theta_i, with Theta_0 = 1 (the graph is connected) and i past m read as m.
  std::optional<int> theta_at(int i) const {
    if (i <= 0) return 1;
    if (!theta || m == 0) return std::nullopt;
    return (*theta)[static_cast<std::size_t>(std::min(i, m) - 1)];
  }
  std::optional<int> theta_nodes_at(int i) const {
    if (i <= 0) return 1;
    if (!theta_nodes) return std::nullopt;
    return (*theta_nodes)[static_cast<std::size_t>(std::min(i, n) - 1)];
  }
  // The fewest edges that, down at every step of a window, leave `clusters` components there.
  // Without Theta, lambda bounds it from below (enough for the energy arguments it serves).
  int edges_for(int clusters) const {
    if (clusters <= 1) return 0;
    if (theta)
      for (int i = 1; i <= m; ++i)
        if ((*theta)[static_cast<std::size_t>(i - 1)] >= clusters) return i;
    return std::max(lambda, 1);
  }
  // The same in attacked nodes. An attacked node is isolated, so i attacked nodes leave at most
  // Theta_V,i + i components of (V, E_k).
  int nodes_for(int clusters) const {
    if (clusters <= 1) return 0;
    if (theta_nodes)
      for (int i = 1; i <= n; ++i)
        if ((*theta_nodes)[static_cast<std::size_t>(i - 1)] + i >= clusters) return i;
    return 1;
  }
};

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

PlayerFacts player_facts(const Scenario& s, Role r) {
  const PlayerSpec& p = s.game->player(r);
  PlayerFacts f;
  f.strategy = to_string(s.player(r).strategy);
  f.paper_player = s.player(r).strategy == StrategyKind::rolling_horizon;
  f.periodic = p.schedule.kind() == DecisionSchedule::Kind::periodic;
  f.period = f.periodic ? p.schedule.period() : 0;
  f.offset = f.periodic ? p.schedule.offset() : 0;
  f.horizon = p.horizon;
  f.kappa = p.energy.kappa;
  f.rho = p.energy.rho;
  return f;
}

std::string schedule_text(const PlayerFacts& p, const char* tag) {
  if (!p.periodic) return fmt::format("h^{} = {}, not periodic", tag, p.horizon);
  std::string out = fmt::format("h^{} = {}, T^{} = {}", tag, p.horizon, tag, p.period);
  if (p.offset != 0) out += fmt::format(" (offset {})", p.offset);
  return out;
}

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

const char* yes_no(bool v) {
  return v ? "yes" : "no";
}

Conditions evaluate_conditions(double b_weight, const PlayerFacts& att, const PlayerFacts& def) {
  Conditions c;
  c.b_zero = b_weight == 0.0;
  c.horizon_ok = def.horizon >= att.horizon;
  c.periodic = att.periodic && def.periodic;
  c.defender_periodic = def.periodic;
  const std::string b_part = fmt::format("b = 0: {}", yes_no(c.b_zero));
  const std::string h_part =
      fmt::format("h^D >= h^A: {} >= {}: {}", def.horizon, att.horizon, yes_no(c.horizon_ok));
  if (c.periodic) {
    c.lcm = std::lcm(att.period, def.period);
    c.lcm_ok = c.lcm == att.period;
    c.offsets_ok = (att.offset - def.offset) % def.period == 0;
    c.a = c.b_zero && c.horizon_ok && c.lcm_ok && c.offsets_ok;
    c.a_text = fmt::format("{}; {}; lcm(T^A, T^D) = T^A: lcm({}, {}) = {}, T^A = {}: {}", b_part,
                           h_part, att.period, def.period, c.lcm, att.period, yes_no(c.lcm_ok));
    if (att.offset != 0 || def.offset != 0)
      c.a_text +=
          fmt::format("; the defender decides whenever the attacker does (offsets {}, {}): {}",
                      att.offset, def.offset, yes_no(c.offsets_ok));
  } else {
    c.a_text = fmt::format("{}; {}; lcm(T^A, T^D) = T^A: not defined ({} not periodic): no", b_part,
                           h_part, att.periodic ? "the defender is" : "the attacker is");
  }
  if (def.periodic) {
    c.td_one = def.period == 1;
    c.b = c.b_zero && c.td_one;
    c.b_text = fmt::format("{}; T^D = 1: T^D = {}: {}", b_part, def.period, yes_no(c.td_one));
  } else {
    c.b_text = fmt::format("{}; T^D = 1: the defender is not periodic: no", b_part);
  }
  return c;
}

// The paper's link semantics: an unjammed edge is up, a normally jammed edge is down and a boost
// restores it, a strongly jammed edge is down whatever the defender does. The binary model is
// this by definition; an SINR model may or may not be.
bool paper_link(const GameSpec& g) {
  for (int e = 0; e < g.graph.edge_count(); ++e)
    if (!g.link.is_up(e, JamLevel::none, false) || !g.link.recoverable(e, JamLevel::normal) ||
        g.link.is_up(e, JamLevel::strong, true))
      return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// A run, read back from its trace.

struct StepRow {
  Step k = 0;
  Action attack;
  Mask recover = 0;
  Mask active = 0;
  int components = 0;
  double spent_a = 0.0;
  double spent_d = 0.0;
  double supply_a = 0.0;
  double supply_d = 0.0;
  double wasted_d = 0.0;
};

struct TraceCheck {
  std::string id;
  std::string source;
  std::string fact;
  bool passed = true;
  std::string detail;
};

struct Run {
  std::string file;
  std::string scenario_sha1;
  bool sha1_matches = true;
  std::vector<StepRow> steps;
  bool has_summary = false;
  bool complete = false;
  Step window = 0;
  std::optional<int> summary_clusters;
  Json state_group_members;
  std::optional<int> state_groups;
  Json x_final;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;  // how an unfinished trace ends (the reader's)

  // Derived from the step records.
  std::vector<std::vector<int>> clusters;
  int disconnected_steps = 0;
  Step window_length = 0;  // the window actually covered (shorter runs: all steps)
  double window_spend_a = 0.0;
  double reserve_a = 0.0;  // what the attacker could still spend at the next step
  std::vector<TraceCheck> checks;

  int cluster_count() const { return static_cast<int>(clusters.size()); }
  bool consensus() const { return clusters.size() == 1; }
  double spend_rate_a() const {
    return window_length > 0 ? window_spend_a / static_cast<double>(window_length) : 0.0;
  }
  const StepRow* last() const { return steps.empty() ? nullptr : &steps.back(); }
};

Mask mask_of(const Json& list, int limit, const std::string& where) {
  if (!list.is_array()) throw TraceError(where + ": expected a list of indices");
  Mask m = 0;
  for (const Json& item : list) {
    if (!item.is_number_integer()) throw TraceError(where + ": expected integer indices");
    const auto i = item.get<std::int64_t>();
    if (i < 0 || i >= limit)
      throw TraceError(where + ": index " + std::to_string(i) + " out of range");
    m |= bit(static_cast<int>(i));
  }
  return m;
}

// A count read as an int: a value that does not fit is bad input; one that fits but is wrong is
// left to the trace checks, which report it loudly.
int int_field(const TraceRecord& r, const std::string& field) {
  const std::int64_t v = r.integer(field);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    r.fail(field, "out of range");
  return static_cast<int>(v);
}

StepRow parse_step(const TraceRecord& r, const GameSpec& g, const std::string& where) {
  StepRow row;
  const int m = g.graph.edge_count();
  const int n = g.graph.agents();
  row.k = r.integer("k");
  row.attack.normal = mask_of(r.at("normal"), m, where + ": normal");
  row.attack.strong = mask_of(r.at("strong"), m, where + ": strong");
  if (g.mode == AttackMode::node) {
    row.attack.normal_nodes = mask_of(r.at("normal_nodes"), n, where + ": normal_nodes");
    row.attack.strong_nodes = mask_of(r.at("strong_nodes"), n, where + ": strong_nodes");
  }
  row.recover = mask_of(r.at("recover"), m, where + ": recover");
  row.active = mask_of(r.at("active"), m, where + ": active");
  row.components = int_field(r, "components");
  row.spent_a = r.number("spent_A");
  row.spent_d = r.number("spent_D");
  row.supply_a = r.number("supply_A");
  row.supply_d = r.number("supply_D");
  row.wasted_d = r.number("wasted_D");
  return row;
}

std::optional<int> summary_count(const TraceRecord& r, const std::string& field) {
  if (!r.has(field)) return std::nullopt;
  return int_field(r, field);
}

void read_record(const TraceRecord& r, const Scenario& s, Run& run) {
  const GameSpec& g = *s.game;
  const std::string where = fmt::format("{}:{}", run.file, r.line());
  const std::string& type = r.type();
  if (type == "header") {
    Json edges = Json::array();
    for (const Edge& e : g.graph.edges()) edges.push_back({e.u, e.v});
    const std::string mode = g.mode == AttackMode::node ? "node" : "edge";
    if (r.integer("agents") != g.graph.agents() || r.at("edges") != edges ||
        r.string_or("mode", "edge") != mode)
      throw TraceError(where + ": the trace was written for another graph or attack mode than " +
                       s.path);
    run.scenario_sha1 = r.string_or("scenario_sha1", "");
    run.sha1_matches = run.scenario_sha1 == sha1_hex(s.text);
  } else if (type == "step") {
    StepRow row = parse_step(r, g, where);
    if (row.k != static_cast<Step>(run.steps.size()))
      throw TraceError(
          fmt::format("{}: step {} where step {} was expected", where, row.k, run.steps.size()));
    run.steps.push_back(row);
  } else if (type == "summary") {
    run.has_summary = true;
    run.complete = r.boolean_or("complete", false);
    run.window = r.integer_or("window", 0);
    run.summary_clusters = summary_count(r, "clusters");
    run.state_groups = summary_count(r, "state_groups");
    if (r.has("state_group_members")) run.state_group_members = r.at("state_group_members");
    if (r.has("x_final")) run.x_final = r.at("x_final");
  } else if (type == "error") {
    run.errors.push_back(r.string_or("message", ""));
  }
}

// Reads a trace and checks that it belongs to the scenario's graph. Throws TraceError.
Run read_trace(const std::string& path, const Scenario& s) {
  Run run;
  run.file = path;
  TraceReader reader(path);
  while (const auto r = reader.next()) read_record(*r, s, run);
  run.warnings = reader.warnings();
  return run;
}

void derive(Run& run, const Scenario& s, const GraphFacts& facts) {
  const GameSpec& g = *s.game;
  if (run.window <= 0) run.window = summary_window(s);
  const auto total = static_cast<Step>(run.steps.size());
  run.window_length = std::min(run.window, total);
  const auto from = static_cast<std::size_t>(total - run.window_length);
  std::vector<Mask> recent;
  for (std::size_t i = from; i < run.steps.size(); ++i) recent.push_back(run.steps[i].active);
  // No step: the union of no graphs has no edge, so every agent is its own cluster (MODEL.md 9).
  run.clusters = union_clusters(g.graph, recent);
  for (const StepRow& r : run.steps)
    if (!g.graph.connected(r.active)) ++run.disconnected_steps;
  if (const StepRow* last = run.last()) {
    const double before = from > 0 ? run.steps[from - 1].spent_a : 0.0;
    run.window_spend_a = last->spent_a - before;
    run.reserve_a = g.player(Role::attacker).energy.supply(total) - last->spent_a;
  } else {
    run.reserve_a = g.player(Role::attacker).energy.kappa;
  }

  // Facts every run satisfies, whatever the players do: a failure means a corrupt trace or a bug.
  // Checks are named by index: references into run.checks would dangle as it grows.
  auto add = [&](std::string id, std::string source, std::string fact) {
    run.checks.push_back({std::move(id), std::move(source), std::move(fact), true, ""});
    return run.checks.size() - 1;
  };
  auto fail = [&](std::size_t i, const std::string& what) {
    TraceCheck& c = run.checks[i];
    if (c.passed) c.detail = what;  // the first failure says the most
    c.passed = false;
  };
  const std::size_t energy_a =
      add("energy.attacker", "constraint (a)",
          "the attacker's cumulative spending never exceeds kappa^A + rho^A k");
  const std::size_t energy_d =
      add("energy.defender", "constraint (en.d)",
          "the defender's cumulative spending never exceeds kappa^D + rho^D k");
  const std::size_t costs =
      add("costs", "section II",
          "each step's spending increments are the costs of that step's actions "
          "(and the defender's waste grows by the cost of its futile recoveries)");
  const std::size_t jammed =
      add("links", "section II-A", "every edge that is down was jammed at that step");
  const std::size_t cut =
      add("cut", "proof of Proposition lem3.4",
          g.mode == AttackMode::node
              ? "every step with a disconnected graph has at least one attacked node"
              : fmt::format("every step with a disconnected graph has at least "
                            "lambda = {} edges down",
                            facts.lambda));
  const std::size_t summary =
      add("summary", "MODEL.md section 9",
          "the summary's clusters and each step's component count match the "
          "active edge sets");
  const EnergyParams& ea = g.player(Role::attacker).energy;
  const EnergyParams& ed = g.player(Role::defender).energy;
  double spent_a = 0.0;
  double spent_d = 0.0;
  double wasted = 0.0;
  auto close = [](double x, double y) {
    return std::abs(x - y) <= kEnergySlack * (1.0 + std::max(std::abs(x), std::abs(y)));
  };
  for (const StepRow& r : run.steps) {
    if (r.spent_a > ea.supply(r.k) + kEnergySlack)
      fail(energy_a,
           fmt::format("step {}: spent {} > supply {}", r.k, num(r.spent_a), num(ea.supply(r.k))));
    if (r.spent_d > ed.supply(r.k) + kEnergySlack)
      fail(energy_d,
           fmt::format("step {}: spent {} > supply {}", r.k, num(r.spent_d), num(ed.supply(r.k))));
    Action defence;
    defence.recover = r.recover;
    const double cost_a = g.attacker_cost(r.attack);
    const double cost_d = g.defender_cost(defence);
    const double waste =
        g.cost_recover *
        popcount(r.recover & ~g.link.recoverable_mask(r.attack.normal, r.attack.strong));
    if (!close(r.spent_a - spent_a, cost_a) || !close(r.spent_d - spent_d, cost_d) ||
        !close(r.wasted_d - wasted, waste))
      fail(costs, fmt::format("step {}: increments attacker {}, defender {}, waste {}; the "
                              "actions cost {}, {}, {}",
                              r.k, num(r.spent_a - spent_a), num(r.spent_d - spent_d),
                              num(r.wasted_d - wasted), num(cost_a), num(cost_d), num(waste)));
    spent_a = r.spent_a;
    spent_d = r.spent_d;
    wasted = r.wasted_d;
    const Mask down = g.graph.all_edges() & ~r.active;
    if ((down & ~(r.attack.normal | r.attack.strong)) != 0)
      fail(jammed,
           fmt::format("step {}: edges [{}] down but not jammed", r.k,
                       fmt::join(mask_to_list(down & ~(r.attack.normal | r.attack.strong)), ", ")));
    const int components = g.graph.component_count(r.active);
    if (components > 1) {
      if (g.mode == AttackMode::node ? (r.attack.normal_nodes | r.attack.strong_nodes) == 0
                                     : popcount(down) < facts.lambda)
        fail(cut, fmt::format("step {}: {} components with {} edges down", r.k, components,
                              popcount(down)));
    }
    if (components != r.components)
      fail(summary, fmt::format("step {}: recorded {} components, the active edges give {}", r.k,
                                r.components, components));
  }
  if (run.summary_clusters && *run.summary_clusters != run.cluster_count())
    fail(summary, fmt::format("the summary gives {} clusters, the last {} steps' active edges {}",
                              *run.summary_clusters, run.window_length, run.cluster_count()));
}

// ---------------------------------------------------------------------------------------------
// The paper's results, as implications for this scenario.

enum class Prediction { none, consensus, at_most, all_apart };

struct Implication {
  std::string id;
  std::string label;  // \label in the paper's source; empty for an unlabelled remark
  std::string source;
  bool proven = true;  // a proposition (with a proof) rather than a remark
  std::string statement;
  bool applies = true;
  std::string why_not;
  std::string condition;
  std::optional<bool> condition_holds;
  std::string implies;  // short, for the table
  std::string here;     // what it says for this scenario, in words
  Prediction prediction = Prediction::none;
  int bound = 0;
  // node.lem6 only: the bound when the attacked agents count as clusters, as jamsim counts them.
  std::optional<int> counted_bound;
  // How a run is checked: clusters > bound need this many edges (nodes) down at every step,
  // each costing at least `unit_cost` to the attacker.
  bool node_units = false;
  double unit_cost = 0.0;
  // Filled from a trace.
  std::string verdict;
  std::string detail;
  bool loud = false;
};

struct Context {
  const Scenario& s;
  const GameSpec& g;
  const GraphFacts& facts;
  const PlayerFacts& att;
  const PlayerFacts& def;
  const Conditions& cond;
  bool paper_link;
  double beta;      // beta^A (beta^A_V in node mode)
  double beta_bar;  // betabar^A (betabar^A_V)
  double ratio;     // rho^A / beta
  double ratio_bar;
};

std::string ratio_text(const Context& c, bool strong) {
  const char* sym = c.g.mode == AttackMode::node ? (strong ? "betabar^A_V" : "beta^A_V")
                                                 : (strong ? "betabar^A" : "beta^A");
  return fmt::format("rho^A/{} = {}/{} = {}", sym, num(c.att.rho),
                     num(strong ? c.beta_bar : c.beta), num(strong ? c.ratio_bar : c.ratio));
}

std::string theta_text(const Context& c, int i, bool nodes) {
  const std::optional<int> v = nodes ? c.facts.theta_nodes_at(i) : c.facts.theta_at(i);
  const std::string name = nodes ? fmt::format("Theta_V,{}", i) : fmt::format("Theta_{}", i);
  return v ? fmt::format("{} = {}", name, *v) : name + " (not computed: n is past the limit)";
}

// Premises every result but lem3.4 shares: the paper's rational players and its link semantics.
std::string paper_setting_gap(const Context& c, bool need_defender) {
  std::vector<std::string> gaps;
  if (!c.att.paper_player)
    gaps.push_back("the attacker is " + c.att.strategy + ", not rolling-horizon");
  if (need_defender && !c.def.paper_player)
    gaps.push_back("the defender is " + c.def.strategy + ", not rolling-horizon");
  if (!c.paper_link)
    gaps.push_back(
        "the link model does not behave like the paper's (normal jams recoverable, "
        "strong jams not)");
  return fmt::format("{}", fmt::join(gaps, "; "));
}

std::string strong_gap(const Context& c) {
  if (c.beta_bar > c.beta) return "";
  return fmt::format("the paper assumes betabar^A > beta^A; here {} <= {}", num(c.beta_bar),
                     num(c.beta));
}

// The outcome of a necessary condition for consensus not to occur: when it fails, consensus is
// implied; when it holds, nothing is (`holds_text` says why, in the scenario's terms).
void necessary_for_no_consensus(Implication& im, bool holds, const std::string& holds_text) {
  im.condition_holds = holds;
  if (holds) {
    im.implies = "nothing";
    im.here = holds_text;
  } else {
    im.prediction = Prediction::consensus;
    im.bound = 1;
    im.implies = "consensus";
    im.here = "the agents reach consensus.";
  }
}

std::vector<Implication> edge_implications(const Context& c) {
  std::vector<Implication> out;
  const bool edge_mode = c.g.mode == AttackMode::edge;
  const std::string node_mode_note =
      "the attacker jams nodes (node mode): see the node-attack remarks";
  const double unit = std::min(c.beta, c.beta_bar);
  const std::string cheap_gap = strong_gap(c);

  {
    Implication im;
    im.id = im.label = "lem3.4";
    im.source = "Proposition lem3.4";
    im.statement =
        "A necessary condition for consensus not to occur is rho^A/beta^A >= lambda (lambda the "
        "edge connectivity of G): without recovery the attacker must jam at least lambda edges at "
        "every step to keep the graph disconnected, and it can afford that forever only if "
        "rho^A >= lambda beta^A.";
    im.condition = fmt::format("{} >= lambda = {}", ratio_text(c, false), c.facts.lambda);
    if (!edge_mode) {
      im.applies = false;
      im.why_not = node_mode_note;
    } else if (!cheap_gap.empty()) {
      im.applies = false;
      im.why_not = cheap_gap;
    }
    necessary_for_no_consensus(
        im, at_least(c.ratio, c.facts.lambda),
        "the attacker can afford to keep a minimum cut jammed forever, so consensus may or may "
        "not be prevented: nothing is implied.");
    im.unit_cost = unit;
    out.push_back(im);
  }
  {
    Implication im;
    im.id = im.label = "lem3";
    im.source = "Proposition lem3";
    im.statement =
        "If (a) b = 0, h^D >= h^A and lcm(T^A, T^D) = T^A, or (b) b = 0 and T^D = 1, a necessary "
        "condition for consensus not to occur is rho^A/betabar^A >= lambda: the defender then "
        "wastes no energy and recovers normal jams, so only strong jamming of a cut (lambda edges "
        "at every step) keeps the agents apart.";
    im.condition = fmt::format("{} >= lambda = {}", ratio_text(c, true), c.facts.lambda);
    const std::string gap = paper_setting_gap(c, true);
    if (!edge_mode) {
      im.applies = false;
      im.why_not = node_mode_note;
    } else if (!c.cond.any()) {
      im.applies = false;
      im.why_not = "neither condition (a) nor (b) holds";
    } else if (!gap.empty()) {
      im.applies = false;
      im.why_not = gap;
    } else if (!cheap_gap.empty()) {
      im.applies = false;
      im.why_not = cheap_gap;
    }
    im.condition_holds = at_least(c.ratio_bar, c.facts.lambda);
    if (*im.condition_holds) {
      im.implies = "nothing";
      im.here = "nothing is implied.";
    } else {
      im.prediction = Prediction::consensus;
      im.bound = 1;
      im.implies = "consensus";
      im.here = c.cond.any() ? fmt::format("with condition {}, the agents reach consensus.",
                                           c.cond.a ? "(a)" : "(b)")
                             : "were (a) or (b) to hold, the agents would reach consensus.";
    }
    im.unit_cost = unit;
    out.push_back(im);
  }
  {
    Implication im;
    im.id = im.label = "lem3.5";
    im.source = "Proposition lem3.5";
    im.statement =
        "A sufficient condition for all agents not to achieve consensus is rho^A/betabar^A >= "
        "|E|: the attacker can then strongly jam every edge at every step, which maximises its "
        "utility and leaves the defender nothing to recover, so the agents form n clusters.";
    im.condition = fmt::format("{} >= |E| = {}", ratio_text(c, true), c.facts.m);
    const std::string gap = paper_setting_gap(c, false);
    if (!edge_mode) {
      im.applies = false;
      im.why_not = node_mode_note;
    } else if (!gap.empty()) {
      im.applies = false;
      im.why_not = gap;
    }
    im.condition_holds = at_least(c.ratio_bar, c.facts.m);
    if (*im.condition_holds) {
      im.prediction = Prediction::all_apart;
      im.bound = c.facts.n;
      im.implies = fmt::format("n = {} clusters", c.facts.n);
      im.here = fmt::format(
          "the attacker strongly jams all {} edges at every step and the {} "
          "agents stay apart.",
          c.facts.m, c.facts.n);
    } else {
      im.implies = "nothing";
      im.here = "nothing is implied.";
    }
    out.push_back(im);
  }
  {
    Implication im;
    im.id = im.label = "lem6";
    im.source = "Proposition lem6";
    im.statement =
        "When rho^A/betabar^A < |E|, the number of clusters at infinite time is at most "
        "Theta_floor(rho^A/betabar^A) under condition (a) or (b), and "
        "Theta_min(|E|, floor(rho^A/beta^A)) otherwise, where Theta_i is the most components "
        "(V, E \\ E') has over |E'| = i, and Theta_0 = 1: only edges jammed at every step keep "
        "clusters apart, and only that many can be.";
    const bool strong_branch =
        c.cond.any() && c.att.paper_player && c.def.paper_player && c.paper_link;
    const int index =
        strong_branch ? floor_ratio(c.ratio_bar) : std::min(c.facts.m, floor_ratio(c.ratio));
    im.condition =
        strong_branch
            ? fmt::format("condition {} holds: Theta_floor({}) = {}", c.cond.a ? "(a)" : "(b)",
                          num(c.ratio_bar), theta_text(c, index, false))
            : fmt::format("{}: Theta_min(|E|, floor({})) = {}",
                          c.cond.any() ? "(a)/(b) hold but the players or links are not the "
                                         "paper's, so the general bound"
                                       : "neither (a) nor (b) holds",
                          num(c.ratio), theta_text(c, index, false));
    if (!edge_mode) {
      im.applies = false;
      im.why_not = node_mode_note;
    } else if (at_least(c.ratio_bar, c.facts.m)) {
      im.applies = false;
      im.why_not = "rho^A/betabar^A >= |E|: Proposition lem3.5 covers this case (n clusters)";
    } else if (!cheap_gap.empty()) {
      im.applies = false;
      im.why_not = cheap_gap;
    } else if (!c.facts.theta) {
      im.applies = false;
      im.why_not = fmt::format("Theta was not computed (n = {} > {})", c.facts.n, kMaxThetaAgents);
    }
    if (const std::optional<int> b = c.facts.theta_at(index)) {
      im.prediction = Prediction::at_most;
      im.bound = *b;
      im.implies = fmt::format("<= {} cluster{}", *b, *b == 1 ? "" : "s");
      im.here = *b == 1 ? "at most one cluster: the agents reach consensus."
                        : fmt::format("at most {} clusters at infinite time.", *b);
    } else {
      im.implies = "not computed";
      im.here = "the bound needs Theta, which was not computed.";
    }
    im.unit_cost = unit;
    out.push_back(im);
  }
  {
    Implication im;
    im.id = "rem2.necessary";
    im.label = "rem2";
    im.source = "Remark rem2";
    im.proven = false;
    im.statement =
        "If unsuccessful recoveries cost the defender nothing, the necessary condition to prevent "
        "consensus is rho^A/betabar^A >= lambda when b = 0, whatever the horizons and periods, and "
        "rho^A/beta^A >= lambda otherwise.";
    const bool b_zero = c.cond.b_zero;
    im.condition = fmt::format("b {} 0: {} >= lambda = {}",
                               b_zero ? "=" : "!=", ratio_text(c, b_zero), c.facts.lambda);
    im.applies = false;
    im.why_not =
        "jamsim charges the defender for every recovery, futile or not (MODEL.md "
        "section 2), the energy constraint (en.d) this remark replaces";
    if (!edge_mode) im.why_not = node_mode_note;
    im.condition_holds = at_least(b_zero ? c.ratio_bar : c.ratio, c.facts.lambda);
    if (*im.condition_holds) {
      im.implies = "nothing";
      im.here = "nothing would be implied.";
    } else {
      im.prediction = Prediction::consensus;
      im.bound = 1;
      im.implies = "consensus";
      im.here = "without waste, the agents would reach consensus.";
    }
    im.unit_cost = unit;
    out.push_back(im);
  }
  {
    Implication im;
    im.id = "rem2.sufficient";
    im.label = "rem2";
    im.source = "Remark rem2";
    im.proven = false;
    im.statement =
        "If unsuccessful recoveries cost the defender nothing, rho^A/betabar^A >= |E| is "
        "still sufficient for the agents to form n clusters.";
    im.condition = fmt::format("{} >= |E| = {}", ratio_text(c, true), c.facts.m);
    im.applies = false;
    im.why_not = out.back().why_not;
    im.condition_holds = at_least(c.ratio_bar, c.facts.m);
    if (*im.condition_holds) {
      im.prediction = Prediction::all_apart;
      im.bound = c.facts.n;
      im.implies = fmt::format("n = {} clusters", c.facts.n);
      im.here = "the agents would stay apart.";
    } else {
      im.implies = "nothing";
      im.here = "nothing would be implied.";
    }
    out.push_back(im);
  }
  return out;
}

std::vector<Implication> node_implications(const Context& c) {
  std::vector<Implication> out;
  const bool node_mode = c.g.mode == AttackMode::node;
  const std::string edge_mode_note = "the attacker jams edges (edge mode)";
  const double unit = std::min(c.beta, c.beta_bar);
  const std::string cheap_gap = strong_gap(c);
  const std::string remark = "Remark after Remark rem2 (node attack)";
  {
    Implication im;
    im.id = "node.lem3.4";
    im.source = remark;
    im.proven = false;
    im.statement =
        "With node attacks (Remark rem1), the necessary condition of Proposition "
        "lem3.4 becomes rho^A/beta^A_V >= 1: isolating one agent at every step is "
        "enough to prevent consensus.";
    im.condition = fmt::format("{} >= 1", ratio_text(c, false));
    if (!node_mode) {
      im.applies = false;
      im.why_not = edge_mode_note;
    } else if (!cheap_gap.empty()) {
      im.applies = false;
      im.why_not = cheap_gap;
    }
    necessary_for_no_consensus(im, at_least(c.ratio, 1.0), "nothing is implied.");
    im.node_units = true;
    im.unit_cost = unit;
    out.push_back(im);
  }
  {
    Implication im;
    im.id = "node.lem3";
    im.source = remark;
    im.proven = false;
    im.statement =
        "With node attacks, the necessary condition of Proposition lem3, under "
        "condition (a) or (b), becomes rho^A/betabar^A_V >= 1.";
    im.condition = fmt::format("{} >= 1", ratio_text(c, true));
    const std::string gap = paper_setting_gap(c, true);
    if (!node_mode) {
      im.applies = false;
      im.why_not = edge_mode_note;
    } else if (!c.cond.any()) {
      im.applies = false;
      im.why_not = "neither condition (a) nor (b) holds";
    } else if (!gap.empty()) {
      im.applies = false;
      im.why_not = gap;
    } else if (!cheap_gap.empty()) {
      im.applies = false;
      im.why_not = cheap_gap;
    }
    necessary_for_no_consensus(im, at_least(c.ratio_bar, 1.0), "nothing is implied.");
    im.node_units = true;
    im.unit_cost = unit;
    out.push_back(im);
  }
  {
    Implication im;
    im.id = "node.lem6";
    im.source = "Remark after Proposition lem6 (node attack)";
    im.proven = false;
    im.statement =
        "With node attacks and rho^A/betabar^A_V < |V|, the cluster bounds of Proposition lem6 "
        "become Theta_V,floor(rho^A/betabar^A_V) under condition (a) or (b) and "
        "Theta_V,floor(rho^A/beta^A_V) otherwise, where Theta_V,i is the most components left "
        "after deleting i nodes and their edges. Theta_V does not count the attacked agents; "
        "isolated, each is a cluster of its own in jamsim's count, which can reach "
        "Theta_V,i + i.";
    const bool strong_branch =
        c.cond.any() && c.att.paper_player && c.def.paper_player && c.paper_link;
    const int index =
        strong_branch ? floor_ratio(c.ratio_bar) : std::min(c.facts.n, floor_ratio(c.ratio));
    im.condition =
        fmt::format("{}: {}", strong_branch ? "condition (a) or (b) holds" : "(a)/(b) do not apply",
                    theta_text(c, index, true));
    if (!node_mode) {
      im.applies = false;
      im.why_not = edge_mode_note;
    } else if (at_least(c.ratio_bar, c.facts.n)) {
      im.applies = false;
      im.why_not =
          "rho^A/betabar^A_V >= |V|: the remark assumes otherwise (the attacker can "
          "strongly jam every node)";
    } else if (!cheap_gap.empty()) {
      im.applies = false;
      im.why_not = cheap_gap;
    } else if (!c.facts.theta_nodes) {
      im.applies = false;
      im.why_not =
          fmt::format("Theta_V was not computed (n = {} > {})", c.facts.n, kMaxThetaNodesAgents);
    }
    if (const std::optional<int> b = c.facts.theta_nodes_at(index)) {
      im.prediction = Prediction::at_most;
      im.bound = std::max(*b, 1);
      im.counted_bound = std::min(c.facts.n, *b + index);
      im.implies = fmt::format("<= {} cluster{}", im.bound, im.bound == 1 ? "" : "s");
      im.here = fmt::format(
          "at most {} clusters at infinite time, as the remark states "
          "(counting the {} attacked agents as clusters: at most {}).",
          im.bound, index, std::min(c.facts.n, *b + index));
    } else {
      im.implies = "not computed";
      im.here = "the bound needs Theta_V, which was not computed.";
    }
    im.node_units = true;
    im.unit_cost = unit;
    out.push_back(im);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Judging a run against an implication. The results are about infinite time; a run is finite.
// A run with more clusters than a result allows contradicts it only when the attacker holds
// them apart at a rate it can keep up forever (its spending over the summary window within its
// supply rho^A); while it spends faster it is living off its reserve, and the run is too short
// to tell ("not settled").

void judge(Implication& im, const Run& run, const Context& c) {
  const int clusters = run.cluster_count();
  const std::string observed =
      fmt::format("{} cluster{} {}", clusters, clusters == 1 ? "" : "s", group_text(run.clusters));
  if (!im.applies) {
    im.verdict = "not applicable";
    im.detail.clear();
    if (im.prediction != Prediction::none && im.id.rfind("rem2", 0) == 0)
      im.detail =
          fmt::format("For comparison: it would imply {}; the run has {}.", im.implies, observed);
    return;
  }
  if (im.prediction == Prediction::none) {
    im.verdict = "no prediction";
    im.detail = "The result implies nothing here; the run has " + observed + ".";
    return;
  }
  if (run.steps.empty()) {
    // Every agent is its own cluster after no step (MODEL.md section 9): nothing was observed.
    im.verdict = "not settled";
    im.detail = "The run completed no step: run it to tell.";
    return;
  }
  if (im.prediction == Prediction::all_apart) {
    if (clusters == c.facts.n) {
      im.verdict = "consistent";
      im.detail = fmt::format("All {} agents stay apart.", c.facts.n);
      return;
    }
    // The proof says the attacker strongly jams every edge at every step.
    std::string when;
    for (std::size_t i = run.steps.size() - static_cast<std::size_t>(run.window_length);
         i < run.steps.size(); ++i)
      if (run.steps[i].attack.strong != c.g.graph.all_edges()) {
        when = fmt::format(" At step {} the attacker strongly jammed only [{}].", run.steps[i].k,
                           fmt::join(mask_to_list(run.steps[i].attack.strong), ", "));
        break;
      }
    im.verdict = "inconsistent";
    im.loud = im.proven;
    im.detail = fmt::format("The run has {}, fewer than n = {}.{}", observed, c.facts.n, when);
    return;
  }
  if (clusters <= im.bound) {
    im.verdict = "consistent";
    im.detail = im.prediction == Prediction::consensus
                    ? "The agents are in one cluster (the union of the last " +
                          std::to_string(run.window_length) + " active graphs is connected)."
                    : fmt::format("The run has {} <= {}.", observed, im.bound);
    return;
  }
  const double rho = c.att.rho;
  const double rate = run.spend_rate_a();
  const int units = im.node_units ? c.facts.nodes_for(clusters) : c.facts.edges_for(clusters);
  const double c_min = units * im.unit_cost;
  const char* what = im.node_units ? (units == 1 ? "attacked node" : "attacked nodes")
                                   : (units == 1 ? "edge down" : "edges down");
  const std::string counting =
      im.counted_bound && clusters <= *im.counted_bound
          ? fmt::format(
                " Counted as jamsim counts clusters, with each attacked agent a cluster of "
                "its own, the bound is {}, which the run respects: the remark's Theta_V "
                "leaves the attacked agents out.",
                *im.counted_bound)
          : std::string();
  const std::string base = fmt::format(
      "The run has {}, more than the {} allowed. Over the last {} steps the attacker "
      "spent {} per step (rho^A = {}); keeping {} clusters apart takes at least {} {} "
      "at every step, at least {} per step.",
      observed, im.bound, run.window_length, num(rate), num(rho), clusters, units, what,
      num(c_min));
  if (rate <= rho + kSlack) {
    im.verdict = "inconsistent";
    im.loud = im.proven;
    im.detail =
        base + " That is a rate it can keep up forever, so the clusters need not merge." + counting;
    return;
  }
  im.verdict = "not settled";
  const double reserve = std::max(run.reserve_a, 0.0);
  if (c_min > rho + kSlack) {
    im.detail = base +
                fmt::format(
                    " That is more than its supply: its reserve ({}) lasts at most {} more "
                    "steps of it, so a longer run must merge clusters.",
                    num(reserve), std::floor(reserve / (c_min - rho))) +
                counting;
  } else {
    im.detail = base +
                fmt::format(
                    " It draws on its reserve ({}, about {} more steps at this rate); a "
                    "cheaper attack could be sustained, and whether the defender then "
                    "reunites the agents is what the result claims: run longer to tell.",
                    num(reserve), std::floor(reserve / (rate - rho))) +
                counting;
  }
}

// The proof of Proposition lem3 says the defender wastes nothing under (a) or (b).
void note_waste(Implication& im, const Run& run) {
  if (im.id != "lem3" || !im.applies || run.steps.empty()) return;
  const double wasted = run.last()->wasted_d;
  if (wasted > kEnergySlack)
    im.detail += fmt::format(
        " Note: its proof says the defender wastes no energy under (a) or "
        "(b); this defender wasted {}.",
        num(wasted));
}

// ---------------------------------------------------------------------------------------------
// Output.

Json implication_json(const Implication& im, bool with_run) {
  Json j;
  j["id"] = im.id;
  j["label"] = im.label.empty() ? Json(nullptr) : Json(im.label);
  j["source"] = im.source;
  j["proven"] = im.proven;
  j["statement"] = im.statement;
  j["applies"] = im.applies;
  j["why_not"] = im.applies ? Json(nullptr) : Json(im.why_not);
  j["condition"] = im.condition;
  j["condition_holds"] = im.condition_holds ? Json(*im.condition_holds) : Json(nullptr);
  j["implies"] = im.implies;
  j["here"] = im.here;
  Json p;
  switch (im.prediction) {
    case Prediction::none:
      p["kind"] = "none";
      break;
    case Prediction::consensus:
      p["kind"] = "consensus";
      p["clusters_at_most"] = 1;
      break;
    case Prediction::at_most:
      p["kind"] = "clusters_at_most";
      p["clusters_at_most"] = im.bound;
      if (im.counted_bound) p["clusters_at_most_counting_attacked"] = *im.counted_bound;
      break;
    case Prediction::all_apart:
      p["kind"] = "all_apart";
      p["clusters"] = im.bound;
      break;
  }
  j["prediction"] = p;
  if (with_run) {
    j["verdict"] = im.verdict;
    j["detail"] = im.detail;
  }
  return j;
}

// The first words of a reason, for a table cell (the full reason is in the block above it).
std::string shortened(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  const std::size_t cut = text.rfind(' ', width - 3);
  return text.substr(0, cut == std::string::npos ? width - 3 : cut) + "...";
}

// Numbers of a JSON value to 6 significant digits, for the report (the JSON keeps them all).
std::string numbers_text(const Json& j) {
  if (j.is_number()) return fmt::format("{:.6g}", j.get<double>());
  if (!j.is_array()) return j.dump();
  std::vector<std::string> parts;
  for (const Json& item : j) parts.push_back(numbers_text(item));
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word;
  std::string line;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void print_wrapped(std::ostream& out, const std::string& indent, const std::string& text) {
  for (const std::string& l : wrap(text, 100 - indent.size())) out << indent << l << "\n";
}

int analyze(const AnalyzeCommand& cmd, std::ostream& out, std::ostream& err) {
  Scenario s;
  try {
    s = load_scenario(cmd.scenario);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  }
  const GameSpec& g = *s.game;

  GraphFacts facts;
  facts.n = g.graph.agents();
  facts.m = g.graph.edge_count();
  facts.lambda = edge_connectivity(g.graph);
  facts.kappa = node_connectivity(g.graph);
  facts.theta = edge_theta(g.graph);
  facts.theta_nodes = node_theta(g.graph);

  const PlayerFacts att = player_facts(s, Role::attacker);
  const PlayerFacts def = player_facts(s, Role::defender);
  const Conditions cond = evaluate_conditions(g.b, att, def);
  const Context ctx{s,
                    g,
                    facts,
                    att,
                    def,
                    cond,
                    paper_link(g),
                    g.cost_normal,
                    g.cost_strong,
                    att.rho / g.cost_normal,
                    att.rho / g.cost_strong};

  std::vector<Implication> implications = edge_implications(ctx);
  for (Implication& im : node_implications(ctx)) implications.push_back(std::move(im));

  std::optional<Run> run;
  if (!cmd.trace.empty()) {
    try {
      run = read_trace(cmd.trace, s);
    } catch (const TraceError& e) {
      err << e.what() << "\n";
      return kExitBadInput;
    }
    for (const std::string& w : run->warnings) err << w << "\n";
    derive(*run, s, facts);
    for (Implication& im : implications) {
      judge(im, *run, ctx);
      note_waste(im, *run);
    }
  }

  std::vector<std::string> inconsistent;
  for (const Implication& im : implications)
    if (im.loud) inconsistent.push_back(im.id);
  if (run)
    for (const TraceCheck& c : run->checks)
      if (!c.passed) inconsistent.push_back("trace." + c.id);

  const bool node_mode = g.mode == AttackMode::node;
  if (cmd.json) {
    Json j;
    j["scenario"] = s.name;
    j["scenario_path"] = escape_invalid_utf8(s.path);
    j["mode"] = node_mode ? "node" : "edge";
    j["agents"] = facts.n;
    j["edges"] = facts.m;
    j["edge_connectivity"] = facts.lambda;
    j["node_connectivity"] = facts.kappa;
    j["theta"] = facts.theta ? Json(*facts.theta) : Json(nullptr);
    j["theta_nodes"] = facts.theta_nodes ? Json(*facts.theta_nodes) : Json(nullptr);
    j["limits"] = {{"theta_max_agents", kMaxThetaAgents},
                   {"theta_nodes_max_agents", kMaxThetaNodesAgents}};
    Json params;
    params["a"] = g.a;
    params["b"] = g.b;
    params["link"] = g.link.kind() == LinkModel::Kind::sinr ? "sinr" : "binary";
    params["paper_link_semantics"] = ctx.paper_link;
    for (const auto& [who, p] : {std::pair{"attacker", &att}, std::pair{"defender", &def}}) {
      Json q;
      q["strategy"] = p->strategy;
      q["horizon"] = p->horizon;
      q["period"] = p->periodic ? Json(p->period) : Json(nullptr);
      q["offset"] = p->periodic ? Json(p->offset) : Json(nullptr);
      q["kappa"] = p->kappa;
      q["rho"] = p->rho;
      params[who] = q;
    }
    params["attacker"]["cost_normal"] = g.cost_normal;
    params["attacker"]["cost_strong"] = g.cost_strong;
    params["defender"]["cost_recover"] = g.cost_recover;
    j["parameters"] = params;
    j["ratios"] = {{"per", node_mode ? "node" : "edge"},
                   {"rho_over_beta", ctx.ratio},
                   {"rho_over_beta_strong", ctx.ratio_bar},
                   {"floor_rho_over_beta", floor_ratio(ctx.ratio)},
                   {"floor_rho_over_beta_strong", floor_ratio(ctx.ratio_bar)}};
    Json conds;
    conds["a"] = {{"b_zero", cond.b_zero},
                  {"horizon_ok", cond.horizon_ok},
                  {"lcm", cond.periodic ? Json(cond.lcm) : Json(nullptr)},
                  {"lcm_is_attacker_period", cond.lcm_ok},
                  {"offsets_aligned", cond.periodic ? Json(cond.offsets_ok) : Json(nullptr)},
                  {"holds", cond.a},
                  {"text", cond.a_text}};
    conds["b"] = {{"b_zero", cond.b_zero},
                  {"defender_period_one", cond.td_one},
                  {"holds", cond.b},
                  {"text", cond.b_text}};
    conds["a_or_b"] = cond.any();
    j["conditions"] = conds;
    Json list = Json::array();
    for (const Implication& im : implications)
      list.push_back(implication_json(im, run.has_value()));
    j["implications"] = list;
    if (run) {
      Json r;
      r["file"] = run->file;
      r["scenario_matches"] = run->sha1_matches;
      r["steps"] = run->steps.size();
      r["complete"] = run->complete;
      r["errors"] = run->errors;
      r["window"] = run->window_length;
      r["clusters"] = run->cluster_count();
      r["cluster_members"] = run->clusters;
      r["consensus"] = run->consensus();
      r["state_groups"] = run->state_groups ? Json(*run->state_groups) : Json(nullptr);
      r["state_group_members"] = run->state_group_members;
      r["x_final"] = run->x_final;
      r["disconnected_steps"] = run->disconnected_steps;
      const StepRow* last = run->last();
      r["spent_A"] = last ? last->spent_a : 0.0;
      r["spent_D"] = last ? last->spent_d : 0.0;
      r["wasted_D"] = last ? last->wasted_d : 0.0;
      r["attacker_window_rate"] = run->spend_rate_a();
      r["attacker_reserve"] = run->reserve_a;
      Json checks = Json::array();
      for (const TraceCheck& c : run->checks)
        checks.push_back({{"id", c.id},
                          {"source", c.source},
                          {"fact", c.fact},
                          {"passed", c.passed},
                          {"detail", c.passed ? Json(nullptr) : Json(c.detail)}});
      r["checks"] = checks;
      j["run"] = r;
    } else {
      j["run"] = nullptr;
    }
    j["inconsistent"] = inconsistent;
    out << j.dump(2) << "\n";
  } else {
    out << fmt::format("jamsim analyze: {} ({})\n\n", s.name, s.path);
    out << "Graph\n";
    out << fmt::format(
        "  n = {} agents, m = {} edges; edge connectivity lambda = {}, node "
        "connectivity = {}\n",
        facts.n, facts.m, facts.lambda, facts.kappa);
    out << fmt::format("  Theta   (i = 1..m) = {}   (Theta_0 = 1)\n", list_text(facts.theta));
    out << fmt::format("  Theta_V (i = 1..n) = {}\n", list_text(facts.theta_nodes));
    if (!facts.theta)
      out << fmt::format("  Theta is computed for n <= {} only (the enumeration grows as 3^n)\n",
                         kMaxThetaAgents);
    if (!facts.theta_nodes)
      out << fmt::format("  Theta_V is computed for n <= {} only (the enumeration grows as 2^n)\n",
                         kMaxThetaNodesAgents);
    out << fmt::format("\nAttacker energy ({} mode, costs per {})\n", node_mode ? "node" : "edge",
                       node_mode ? "node" : "edge");
    out << fmt::format("  {}   (floor {})\n", ratio_text(ctx, false), floor_ratio(ctx.ratio));
    out << fmt::format("  {}   (floor {})\n", ratio_text(ctx, true), floor_ratio(ctx.ratio_bar));
    out << fmt::format("\nConditions (a) and (b) of Propositions lem3 and lem6 ({}; {})\n",
                       schedule_text(att, "A"), schedule_text(def, "D"));
    print_wrapped(out, "  ",
                  fmt::format("(a) {} => {}", cond.a_text, cond.a ? "holds" : "does not hold"));
    print_wrapped(out, "  ",
                  fmt::format("(b) {} => {}", cond.b_text, cond.b ? "holds" : "does not hold"));
    if (!ctx.paper_link)
      out << "  the link model does not behave like the paper's: results that rely on it do not "
             "apply\n";

    out << "\nWhat the paper's results imply for this scenario\n";
    for (const Implication& im : implications) {
      if (!im.applies && (node_mode ? im.id.rfind("node.", 0) != 0 : im.id.rfind("node.", 0) == 0))
        continue;  // the other attack mode's results: listed in the table only
      out << fmt::format("\n  [{}] {}{}\n", im.id, im.source, im.proven ? "" : " (no proof given)");
      print_wrapped(out, "    ", im.statement);
      const std::string evaluated =
          im.condition +
          (im.condition_holds ? (*im.condition_holds ? ": holds" : ": fails") : std::string()) +
          "; " + im.here;
      print_wrapped(out, "    ",
                    im.applies ? "Here: " + evaluated
                               : "Not applicable: " + im.why_not + ". (" + evaluated + ")");
      if (run)
        print_wrapped(
            out, "    ",
            fmt::format("Run: {}{}. {}", im.loud ? "INCONSISTENT, " : "", im.verdict, im.detail));
    }

    if (run) {
      out << fmt::format("\nRun ({}): {} steps{}\n", run->file, run->steps.size(),
                         run->complete ? ", complete" : ", INCOMPLETE");
      if (!run->sha1_matches)
        out << "  warning: the scenario file has changed since this trace was written (sha1 "
               "differs)\n";
      for (const std::string& e : run->errors) out << "  error event: " << e << "\n";
      out << fmt::format("  clusters (union of the active graphs over the last {} steps): {} {}\n",
                         run->window_length, run->cluster_count(), group_text(run->clusters));
      out << fmt::format("  consensus: {}", run->consensus() ? "yes" : "no");
      if (run->state_groups) out << fmt::format("; state groups: {}", *run->state_groups);
      if (!run->x_final.is_null()) out << "; final states " << numbers_text(run->x_final);
      out << "\n";
      out << fmt::format("  graph disconnected at {} of {} steps\n", run->disconnected_steps,
                         run->steps.size());
      if (const StepRow* last = run->last()) {
        out << fmt::format(
            "  attacker: spent {} (supply {}); last {} steps: {} per step, rho^A = "
            "{}; reserve {}\n",
            num(last->spent_a), num(last->supply_a), run->window_length, num(run->spend_rate_a()),
            num(att.rho), num(run->reserve_a));
        out << fmt::format("  defender: spent {} (supply {}), wasted {}\n", num(last->spent_d),
                           num(last->supply_d), num(last->wasted_d));
      }
      int failed = 0;
      for (const TraceCheck& c : run->checks)
        if (!c.passed) {
          ++failed;
          out << fmt::format("  INCONSISTENT trace: {} ({}): {}\n", c.fact, c.source, c.detail);
        }
      if (failed == 0)
        out << fmt::format("  trace checks: all {} facts every run satisfies hold\n",
                           run->checks.size());
    }

    out << "\nSummary\n";
    std::size_t id_width = 6;
    std::size_t implies_width = 7;
    for (const Implication& im : implications) {
      id_width = std::max(id_width, im.id.size());
      implies_width = std::max(implies_width, im.implies.size() + (im.applies ? 0 : 2));
    }
    out << fmt::format("  {:<{}}  {:<11}  {:<5}  {:<{}}  {}\n", "result", id_width, "kind", "holds",
                       "implies", implies_width, run ? "run" : "applies");
    for (const Implication& im : implications) {
      const std::string holds = im.condition_holds ? (*im.condition_holds ? "yes" : "no") : "-";
      std::string last =
          run ? im.verdict : (im.applies ? "yes" : "no: " + shortened(im.why_not, 60));
      if (im.loud) last = "INCONSISTENT (proven result)";
      out << fmt::format("  {:<{}}  {:<11}  {:<5}  {:<{}}  {}\n", im.id, id_width,
                         im.proven ? "proposition" : "remark", holds,
                         im.applies ? im.implies : "(" + im.implies + ")", implies_width, last);
    }
  }

  for (const std::string& id : inconsistent)
    err << fmt::format(
        "jamsim analyze: INCONSISTENT: {} ({}): the run contradicts {}\n", id, cmd.trace,
        id.rfind("trace.", 0) == 0 ? "a fact every run satisfies" : "a proven result of the paper");
  return kExitOk;
}

}  // namespace

int analyze_command(const AnalyzeCommand& cmd, std::ostream& out, std::ostream& err) {
  try {
    return analyze(cmd, out, err);
  } catch (const std::exception& e) {
    err << cmd.scenario << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace jamsim
