// The decision schedules and scripts of a scenario's players.

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario_parser.hpp"

namespace jamsim::scenario_detail {

DecisionSchedule ScenarioParser::parse_schedule(const Fields& pf, bool none, int horizon,
                                                bool horizon_given,
                                                const std::string& strategy) const {
  const auto period_val = pf.get("period");
  const auto offset_val = pf.get("offset");
  const auto list_val = pf.get("schedule");
  if (none) {
    for (const auto& x : {period_val, offset_val, list_val})
      if (x) r_.fail(x->key_mark, x->path, "strategy none never decides, so it takes no schedule");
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
          r_.fail(item, "decision steps must be strictly increasing: " + format_number(k) +
                            " comes after " + format_number(prev));
        if (k - prev > horizon)
          r_.fail(item, "the gap from step " + format_number(prev) + " to step " +
                            format_number(k) + " is " + format_number(k - prev) +
                            ", longer than the horizon " + h + " (the plan of step " +
                            format_number(prev) + " runs out before step " + format_number(k) +
                            ")");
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
      r_.fail(*period_val, "period " + format_number(period) + " is longer than the horizon " + h +
                               " (a plan must not run out before the next decision)");
  }
  if (offset_val) offset = r_.at_least(*offset_val, 0);
  return DecisionSchedule::periodic(period, offset);
}

std::vector<std::pair<Step, Action>> ScenarioParser::parse_script(Role role, const Val& v,
                                                                  const PlayerSpec& ps) const {
  std::vector<ScriptEntry> entries;
  std::map<Step, std::string> by_step;
  for (const Val& item : r_.items(v)) entries.push_back(parse_script_entry(role, item, by_step));
  check_script_applied(role, entries, ps);
  std::stable_sort(entries.begin(), entries.end(),
                   [](const ScriptEntry& x, const ScriptEntry& y) { return x.k < y.k; });
  return affordable_script(role, entries, ps);
}

ScriptEntry ScenarioParser::parse_script_entry(Role role, const Val& item,
                                               std::map<Step, std::string>& by_step) const {
  const bool attacker = role == Role::attacker;
  const bool node_mode = attacker && spec_.mode == AttackMode::node;
  const Fields ef = r_.fields(item, {"k", "normal", "strong", "recover"});
  const Val k_val = ef.require("k");
  const Step k = r_.integer(k_val);
  if (k < 0 || k >= out_.steps)
    r_.fail(k_val, "step " + format_number(k) + " is outside the run: k must be in 0.." +
                       format_number(out_.steps - 1));
  if (const auto it = by_step.find(k); it != by_step.end())
    r_.fail(k_val, "step " + format_number(k) + " is already scripted by " + it->second);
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

  Action act;
  if (attacker) {
    const std::vector<int> normal = read_set(ef, "normal", node_mode);
    const std::vector<int> strong = read_set(ef, "strong", node_mode);
    if (node_mode) {
      act = spec_.node_attack(EdgeSet::from_list(normal, n()), EdgeSet::from_list(strong, n()));
    } else {
      act.normal = EdgeSet::from_list(normal, spec_.graph.edge_count());
      act.strong = EdgeSet::from_list(strong, spec_.graph.edge_count());
    }
  } else {
    act.recover = EdgeSet::from_list(read_set(ef, "recover", false), spec_.graph.edge_count());
  }
  if (const auto problem = check_action_sets(spec_, role, act))
    fail_action_sets(*problem, ef, item, node_mode);
  return ScriptEntry{k, act, item, k_val};
}

// What check_action_sets found, at the line that says it. The keys and the references have
// already kept roles apart and indices in range, so an overlap is what remains: it is named at
// the first strong member (in the file's order) that is also normal.
void ScenarioParser::fail_action_sets(const ActionProblem& problem, const Fields& ef,
                                      const Val& item, bool nodes) const {
  if (problem.kind == ActionProblem::Kind::not_disjoint)
    if (const auto x = ef.get("strong"))
      for (const Val& mv : r_.items(*x)) {
        const int id = nodes ? agent_ref(mv) : edge_ref(mv);
        if (!problem.which.test(id)) continue;
        const std::string what = nodes ? agent_label(id) : "edge " + std::to_string(id);
        r_.fail(mv, what + " is also in normal (normal and strong must be disjoint)");
      }
  r_.fail(item, "not an action this player may take");
}

// A list of edges (or agents, in node mode), each at most once.
std::vector<int> ScenarioParser::read_set(const Fields& ef, const char* key, bool nodes) const {
  std::vector<int> list;
  const auto x = ef.get(key);
  if (!x) return list;
  const std::vector<Val> members = r_.items(*x);
  for (const Val& mv : members) {
    const int id = nodes ? agent_ref(mv) : edge_ref(mv);
    const std::string what = nodes ? agent_label(id) : "edge " + std::to_string(id);
    if (std::find(list.begin(), list.end(), id) != list.end())
      r_.fail(mv, what + " is listed twice");
    list.push_back(id);
  }
  return list;
}

// An entry outside every commitment would be silently dropped by the runner.
void ScenarioParser::check_script_applied(Role role, const std::vector<ScriptEntry>& entries,
                                          const PlayerSpec& ps) const {
  const std::string who = to_string(role);
  const std::optional<Step> first = ps.schedule.first_at_or_after(0);
  std::optional<Step> last_end;
  Step last = 0;
  if (ps.schedule.kind() == DecisionSchedule::Kind::explicit_steps) {
    last = ps.schedule.steps().back();
    last_end = ps.schedule.commitment_end(last, ps.horizon);
  }
  for (const ScriptEntry& se : entries) {
    if (first && se.k < *first)
      r_.fail(se.k_val, "step " + format_number(se.k) + " is never applied: the " + who +
                            "'s first decision is at step " + format_number(*first));
    if (last_end && se.k > *last_end)
      r_.fail(se.k_val, "step " + format_number(se.k) + " is never applied: the " + who +
                            "'s last decision, at step " + format_number(last) +
                            ", commits it only up to step " + format_number(*last_end));
  }
}

// The entries in step order, each affordable after those before it.
std::vector<std::pair<Step, Action>> ScenarioParser::affordable_script(
    Role role, const std::vector<ScriptEntry>& entries, const PlayerSpec& ps) const {
  double spent = 0.0;
  std::vector<std::pair<Step, Action>> script;
  for (const ScriptEntry& se : entries) {
    if (const auto problem = check_affordable(ps.energy, spec_.cost(role, se.action), spent, se.k))
      r_.fail(se.entry, "unaffordable at step " + format_number(se.k) + ": it costs " +
                            format_number(problem->cost) + ", the script has spent " +
                            format_number(problem->spent) +
                            " before it, and the supply is kappa + rho*k = " +
                            format_number(problem->supply));
    spent += spec_.cost(role, se.action);
    script.emplace_back(se.k, se.action);
  }
  return script;
}

}  // namespace jamsim::scenario_detail
