#include "app/analyze/paper_facts.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "agents/connectivity.hpp"

namespace jamsim::analysis {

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

std::optional<int> GraphFacts::theta_at(int i) const {
  if (i <= 0) return 1;
  if (!theta || m == 0) return std::nullopt;
  return (*theta)[static_cast<std::size_t>(std::min(i, m) - 1)];
}

std::optional<int> GraphFacts::theta_nodes_at(int i) const {
  if (i <= 0) return 1;
  if (!theta_nodes) return std::nullopt;
  return (*theta_nodes)[static_cast<std::size_t>(std::min(i, n) - 1)];
}

int GraphFacts::edges_for(int clusters) const {
  if (clusters <= 1) return 0;
  if (theta)
    for (int i = 1; i <= m; ++i)
      if ((*theta)[static_cast<std::size_t>(i - 1)] >= clusters) return i;
  return std::max(lambda, 1);
}

int GraphFacts::nodes_for(int clusters) const {
  if (clusters <= 1) return 0;
  if (theta_nodes)
    for (int i = 1; i <= n; ++i)
      if ((*theta_nodes)[static_cast<std::size_t>(i - 1)] + i >= clusters) return i;
  return 1;
}

GraphFacts graph_facts(const Graph& graph) {
  GraphFacts facts;
  facts.n = graph.agents();
  facts.m = graph.edge_count();
  facts.lambda = edge_connectivity(graph);
  facts.kappa = node_connectivity(graph);
  facts.theta = edge_theta(graph);
  facts.theta_nodes = node_theta(graph);
  return facts;
}

PlayerFacts player_facts(const Scenario& s, Role r) {
  const PlayerSpec& p = s.game->player(r);
  PlayerFacts f;
  f.strategy = to_string(s.player(r).strategy);
  f.paper_player = s.player(r).strategy == strategies().find("rolling-horizon");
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

namespace {

const char* yes_no(bool v) {
  return v ? "yes" : "no";
}

}  // namespace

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

bool paper_link(const GameSpec& g) {
  for (int e = 0; e < g.graph.edge_count(); ++e)
    if (!g.link.is_up(e, JamLevel::none, false) || !g.link.recoverable(e, JamLevel::normal) ||
        g.link.is_up(e, JamLevel::strong, true))
      return false;
  return true;
}

Context paper_context(const Scenario& s) {
  const GameSpec& g = *s.game;
  PlayerFacts att = player_facts(s, Role::attacker);
  PlayerFacts def = player_facts(s, Role::defender);
  Conditions cond = evaluate_conditions(g.b, att, def);
  const double rho = att.rho;
  return Context{g,
                 graph_facts(g.graph),
                 std::move(att),
                 std::move(def),
                 std::move(cond),
                 paper_link(g),
                 g.cost_normal,
                 g.cost_strong,
                 rho / g.cost_normal,
                 rho / g.cost_strong};
}

std::string ratio_text(const Context& c, bool strong) {
  const char* sym = c.g.mode == AttackMode::node ? (strong ? "betabar^A_V" : "beta^A_V")
                                                 : (strong ? "betabar^A" : "beta^A");
  return fmt::format("rho^A/{} = {}/{} = {}", sym, num(c.att.rho),
                     num(strong ? c.beta_bar : c.beta), num(strong ? c.ratio_bar : c.ratio));
}

}  // namespace jamsim::analysis
