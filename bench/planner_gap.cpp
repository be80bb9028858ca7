// bench/planner_gap: how far planner.method greedy and restricted fall from exact (docs/planner.md,
// "Measured gap"). A plain program, not a Google Benchmark: it measures quality, timing beside.
//
// Per decision (a state at k = 0 of a case): the exploitability of an approximate plan, its value
// when the opponent answers with an exact best response over the same window, against the exact
// equilibrium value, as a share of it. Both players decide every step (T = 1) over the same
// horizon, so (MODEL.md section 7) the exact defender's decision at k knowing the attack is the
// zero-sum game over the window with that attack fixed: an attack a is worth -V_D(a), and a reply
// r to the exact attack a* is worth its stage payoff plus the exact attacker's value from the
// state it leads to, over the rest of the window (horizon h - 1).
//
// Per run: the attacker's total utility sum(a z_k - b c_k) over `steps` steps with one player on
// the method and the other exact, against exact against exact.
//
// Usage: planner_gap [--m=6,8,...] [--h=2,3,4] [--budgets=1,2,3] [--states=30] [--runs=3]
//                    [--steps=10] [--moves=8,32] [--node-limit=N] [--kinds=random,geometric]
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gap_cases.hpp"
#include "players/game/jam_game.hpp"
#include "players/game/tie_break.hpp"
#include "players/search/rolling_horizon.hpp"

namespace jamsim::gap {
namespace {

struct Config {
  std::vector<int> m{6, 8, 10, 12, 14, 16, 18, 20};
  std::vector<int> h{2, 3, 4};
  std::vector<int> budgets{1, 2, 3};
  std::vector<int> moves{8, 32};
  std::vector<Kind> kinds{Kind::random, Kind::geometric};
  int states = 30;
  int runs = 3;
  int steps = 10;
  std::uint64_t node_limit = 2'000'000;
};

std::vector<int> numbers(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stoi(item));
  return out;
}

Config parse(int argc, char** argv) {
  Config c;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    const std::string key = a.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (key == "--m")
      c.m = numbers(value);
    else if (key == "--h")
      c.h = numbers(value);
    else if (key == "--budgets")
      c.budgets = numbers(value);
    else if (key == "--moves")
      c.moves = numbers(value);
    else if (key == "--states")
      c.states = std::stoi(value);
    else if (key == "--runs")
      c.runs = std::stoi(value);
    else if (key == "--steps")
      c.steps = std::stoi(value);
    else if (key == "--node-limit")
      c.node_limit = std::stoull(value);
    else if (key == "--kinds") {
      c.kinds.clear();
      if (value.find("random") != std::string::npos) c.kinds.push_back(Kind::random);
      if (value.find("geometric") != std::string::npos) c.kinds.push_back(Kind::geometric);
    } else {
      std::fprintf(stderr, "planner_gap: unknown argument %s\n", a.c_str());
      std::exit(2);
    }
  }
  return c;
}

struct Method {
  std::string name;
  RollingHorizonPlanner planner;
};

PlannerOptions options(PlannerMethod method, std::uint64_t moves, std::uint64_t limit) {
  PlannerOptions o;
  o.method = method;
  o.moves = moves;
  o.node_limit = limit;
  return o;
}

template <class F>
double timed_ms(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// What one row of the tables gathers.
struct Row {
  std::vector<double> attacker_share, defender_share, ms, exact_ms;
  std::vector<double> attacker_run, defender_run;  // utility against exact-vs-exact
  int decisions = 0;  // states measured (a state is two decisions, one per player)
  int skipped = 0;
};

int inconsistent = 0;  // states where the exact values disagree with the derivation

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// Both planners of one case: exact, and exact over the rest of a window from k = 1.
struct Exact {
  const RollingHorizonPlanner& planner;
  const RollingHorizonPlanner& rest_planner;  // its own, so each keeps its move tables
  std::shared_ptr<const GameSpec> spec;
  std::shared_ptr<const GameSpec> rest;  // the attacker's horizon h - 1 (null when h = 1)
  // The attacker's payoff when the defender answers `reply` to `attack` from (x, k = 0) and both
  // then play the exact zero-sum game to the window's end.
  double reply_value(const State& x, const Action& attack, Mask reply) const {
    const JamGame game(snapshot(spec, Role::attacker, 0, x, {0, 0}),
                       std::make_shared<const AttackerMoveList>());  // no list needed
    State next;
    const double stage = game.stage(x, attack, reply, next).attacker_payoff;
    if (!rest) return stage;
    const std::array<double, 2> spent{game.attacker_cost(attack), game.defender_cost(reply)};
    return stage + rest_planner.plan(snapshot(rest, Role::attacker, 1, next, spent), 1).value;
  }
  double attack_value(const State& x, const Action& attack) const {
    return -planner.plan(snapshot(spec, Role::defender, 0, x, {0, 0}, attack), 1).value;
  }
};

// One state of a case: the exact decisions, then each method's gap against them.
void measure_state(const Exact& ex, const State& x, std::vector<Method>& methods,
                   std::vector<Row*>& rows) {
  Plan att;
  const double exact_a_ms = timed_ms([&] {
    att = ex.planner.plan(snapshot(ex.spec, Role::attacker, 0, x, {0, 0}), 1);
  });
  const Action best = att.actions[0];
  const Snapshot def = snapshot(ex.spec, Role::defender, 0, x, {0, 0}, best);
  Plan rep;
  const double exact_d_ms = timed_ms([&] { rep = ex.planner.plan(def, 1); });
  const double v_star = att.value;
  const double w_star = -rep.value;
  // The derivation above, checked on every state: the exact attack is worth V* to the defender's
  // exact decision, and the exact reply W* through the rest of the window.
  if (!ties(ex.attack_value(x, best), v_star) ||
      !ties(ex.reply_value(x, best, rep.actions[0].recover), w_star))
    ++inconsistent;
  // Every method measured before any row is written: a refused decision skips the whole state.
  std::vector<std::array<double, 4>> got;
  for (Method& mt : methods) {
    Plan a;
    Plan d;
    const double a_ms = timed_ms([&] {
      a = mt.planner.plan(snapshot(ex.spec, Role::attacker, 0, x, {0, 0}), 1);
    });
    const double d_ms = timed_ms([&] { d = mt.planner.plan(def, 1); });
    const double v = ex.attack_value(x, a.actions[0]);
    const double w = ex.reply_value(x, best, d.actions[0].recover);
    // A share of an exact value of 0 has no meaning: such decisions count as NaN, left out.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    got.push_back({v_star > 0.0 ? (v_star - v) / v_star : nan,
                   w_star > 0.0 ? (w - w_star) / w_star : nan, a_ms, d_ms});
  }
  for (std::size_t i = 0; i < methods.size(); ++i) {
    Row& row = *rows[i];
    ++row.decisions;
    if (!std::isnan(got[i][0])) row.attacker_share.push_back(got[i][0]);
    if (!std::isnan(got[i][1])) row.defender_share.push_back(got[i][1]);
    row.ms.push_back(got[i][2]);
    row.ms.push_back(got[i][3]);
    row.exact_ms.push_back(exact_a_ms);
    row.exact_ms.push_back(exact_d_ms);
  }
}

// The attacker's utility over a run from x0, each player on its planner.
double run(const RollingHorizonPlanner& attacker, const RollingHorizonPlanner& defender,
           const std::shared_ptr<const GameSpec>& spec, State x, int steps) {
  std::array<double, 2> spent{0, 0};
  double utility = 0.0;
  for (Step k = 0; k < steps; ++k) {
    const Snapshot sa = snapshot(spec, Role::attacker, k, x, spent);
    const Action a = attacker.plan(sa, 1).actions[0];
    const Mask r =
        defender.plan(snapshot(spec, Role::defender, k, x, spent, a), 1).actions[0].recover;
    const JamGame game(sa);
    State next;
    utility += game.stage(x, a, r, next).attacker_payoff;
    spent[0] += game.attacker_cost(a);
    spent[1] += game.defender_cost(r);
    x = std::move(next);
  }
  return utility;
}

void measure_runs(const Config& c, const Exact& ex, Stream& rng, std::vector<Method>& methods,
                  std::vector<Row*>& rows) {
  for (int r = 0; r < c.runs; ++r) {
    const State x0 = random_state(ex.spec->graph.agents(), rng);
    const double base = run(ex.planner, ex.planner, ex.spec, x0, c.steps);
    if (!(base > 0.0)) continue;  // nothing to keep or give away
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const double as_attacker = run(methods[i].planner, ex.planner, ex.spec, x0, c.steps);
      const double as_defender = run(ex.planner, methods[i].planner, ex.spec, x0, c.steps);
      rows[i]->attacker_run.push_back(as_attacker / base);
      rows[i]->defender_run.push_back(as_defender / base);
    }
  }
}

std::vector<Method> make_methods(const Config& c) {
  std::vector<Method> out;
  out.push_back({"greedy", RollingHorizonPlanner(options(PlannerMethod::greedy, 0, c.node_limit))});
  for (const int k : c.moves)
    out.push_back({"restricted " + std::to_string(k),
                   RollingHorizonPlanner(options(PlannerMethod::restricted,
                                                 static_cast<std::uint64_t>(k), c.node_limit))});
  return out;
}

// One case (kind, m, h, budget): its states and its runs, into the rows of (method, m, h).
void measure_case(const Config& c, Kind kind, int m, int h, int budget,
                  const RollingHorizonPlanner& exact, const RollingHorizonPlanner& rest_exact,
                  std::vector<Method>& methods, std::map<std::string, Row>& table) {
  const std::uint64_t seed =
      std::uint64_t{0x5EED} * 1000003 + std::uint64_t{kind == Kind::random ? 0u : 1u} * 7919 +
      static_cast<std::uint64_t>(m) * 131 + static_cast<std::uint64_t>(h) * 17 +
      static_cast<std::uint64_t>(budget);
  Stream rng(seed);
  Graph graph = kind == Kind::random ? random_graph(m, rng) : geometric_graph(m, rng);
  const Graph copy = graph;
  Exact ex{exact, rest_exact, make_spec(std::move(graph), h, budget), nullptr};
  if (h > 1) {
    auto rest = std::make_shared<GameSpec>(*ex.spec);
    rest->players[0].horizon = h - 1;
    ex.rest = rest;
  }
  std::vector<Row*> rows;
  for (const Method& mt : methods) {
    char key[96];
    std::snprintf(key, sizeof key, "%s|%02d|%d", mt.name.c_str(), m, h);
    rows.push_back(&table[key]);
  }
  for (int s = 0; s < c.states; ++s) {
    try {
      measure_state(ex, random_state(copy.agents(), rng), methods, rows);
    } catch (const PlannerLimitError& e) {
      if (std::getenv("PLANNER_GAP_VERBOSE")) std::fprintf(stderr, "  skipped: %s\n", e.what());
      for (Row* r : rows) ++r->skipped;
    }
  }
  try {
    measure_runs(c, ex, rng, methods, rows);
  } catch (const PlannerLimitError&) {
  }
}

// Every row of one method merged: the figures over the whole ladder.
std::map<std::string, Row> by_method(const std::map<std::string, Row>& table) {
  std::map<std::string, Row> out;
  for (const auto& [key, r] : table) {
    Row& all = out[key.substr(0, key.find('|')) + "|00|all"];
    for (auto [to, from] :
         {std::pair{&all.attacker_share, &r.attacker_share},
          std::pair{&all.defender_share, &r.defender_share}, std::pair{&all.ms, &r.ms},
          std::pair{&all.exact_ms, &r.exact_ms}, std::pair{&all.attacker_run, &r.attacker_run},
          std::pair{&all.defender_run, &r.defender_run}})
      to->insert(to->end(), from->begin(), from->end());
    all.skipped += r.skipped;
    all.decisions += r.decisions;
  }
  return out;
}

void print(const std::map<std::string, Row>& table) {
  std::printf(
      "| method | m | h | states (skipped) | attacker exploitability median / p95 / max | "
      "defender exploitability median / p95 / max | attacker keeps (runs, median) | defender "
      "gives (runs, median) | ms per decision: method / exact (median) |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [key, r] : table) {
    const std::size_t a = key.find('|');
    const std::size_t b = key.find('|', a + 1);
    std::printf(
        "| %s | %s | %s | %d (%d) | %.1f%% / %.1f%% / %.1f%% | %.1f%% / %.1f%% / %.1f%% | "
        "%.1f%% (%zu) | %.1f%% (%zu) | %.3g / %.3g |\n",
        key.substr(0, a).c_str(),
        key.substr(b + 1) == "all"
            ? "all"
            : std::to_string(std::stoi(key.substr(a + 1, b - a - 1))).c_str(),
        key.substr(b + 1).c_str(), r.decisions, r.skipped, 100 * quantile(r.attacker_share, 0.5),
        100 * quantile(r.attacker_share, 0.95), 100 * quantile(r.attacker_share, 1.0),
        100 * quantile(r.defender_share, 0.5), 100 * quantile(r.defender_share, 0.95),
        100 * quantile(r.defender_share, 1.0), 100 * quantile(r.attacker_run, 0.5),
        r.attacker_run.size(), 100 * quantile(r.defender_run, 0.5), r.defender_run.size(),
        quantile(r.ms, 0.5), quantile(r.exact_ms, 0.5));
  }
}

}  // namespace
}  // namespace jamsim::gap

int main(int argc, char** argv) {
  using namespace jamsim;
  using namespace jamsim::gap;
  const Config c = parse(argc, argv);
  const RollingHorizonPlanner exact(options(PlannerMethod::exact, 0, c.node_limit));
  const RollingHorizonPlanner rest_exact(options(PlannerMethod::exact, 0, c.node_limit));
  std::vector<Method> methods = make_methods(c);
  std::map<std::string, Row> table;
  for (const Kind kind : c.kinds)
    for (const int m : c.m)
      for (const int h : c.h)
        for (const int budget : c.budgets) {
          std::fprintf(stderr, "%s m=%d h=%d budget=%d\n", to_string(kind), m, h, budget);
          measure_case(c, kind, m, h, budget, exact, rest_exact, methods, table);
        }
  print(table);
  std::printf("\n");
  print(by_method(table));
  std::fprintf(stderr, "states whose exact values disagree with the derivation: %d\n",
               inconsistent);
  return inconsistent == 0 ? 0 : 1;
}
