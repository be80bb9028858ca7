// planner.node_limit and planner.memory_limit as bounds on a decision (what it creates and what
// it holds), the cheap bound that validate reports, and what a refused decision leaves on disk.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/snapshots.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using test::GameSetup;
using test::make_game;
using test::make_snapshot;
using ::testing::HasSubstr;
using Clock = std::chrono::steady_clock;

// A path of n agents, weights 0.05.
Graph path(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1});
  return Graph(n, edges, std::vector<double>(edges.size(), 0.05));
}

// Twenty agents that all agree: every child is a consensus, valued without a search, so the
// decision creates thousands of children while it searches one node (`nodes` stays tiny).
Snapshot agreeing_swarm() {
  GameSetup g;
  g.attacker = {3, 1, 3, 1};
  g.defender = {3, 1, 2, 1};
  return make_snapshot(make_game(g, path(20)), Role::attacker, 0, std::vector<double>(20, 1.0));
}

// The time from reaching the limit to the stop, as measured in an optimised build; the
// sanitizers' instrumentation makes every node some ten times dearer.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kStopWithin = 0.3;
#else
constexpr double kStopWithin = 0.03;
#endif

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(PlannerLimits, NodeLimitStopsADecisionSoonAfterItIsReached) {
  const Snapshot s = agreeing_swarm();
  const auto begin = Clock::now();
  const Plan full = RollingHorizonPlanner().plan(s, 1);
  std::printf("full decision: %.3f s, %llu created\n", seconds_since(begin),
              static_cast<unsigned long long>(full.created));
  ASSERT_LE(full.nodes, 10u);  // what `nodes` counted: the limit used to stay out of reach
  ASSERT_GT(static_cast<double>(full.created), attacker_move_count(s) + 5000);
  for (const int threads : {1, 2}) {
    PlannerOptions o;
    o.threads = threads;
    // Refused as the search starts (the move list's one node a move fills the limit), then
    // 2,000 nodes into it: the difference is the time from the limit to the stop.
    const auto moves = static_cast<std::uint64_t>(attacker_move_count(s));
    double refused[2];
    for (const std::uint64_t extra : {std::uint64_t{1}, std::uint64_t{2000}}) {
      o.node_limit = moves + extra;
      double best = 1e9;  // the least of three: this host is shared
      for (int i = 0; i < 3; ++i) {
        const auto start = Clock::now();
        EXPECT_THROW((void)RollingHorizonPlanner(o).plan(s, 1), PlannerLimitError);
        best = std::min(best, seconds_since(start));
      }
      refused[extra == 1 ? 0 : 1] = best;
    }
    std::printf("refused after %.4f s and %.4f s on %d threads\n", refused[0], refused[1], threads);
    EXPECT_LT(refused[1] - refused[0], kStopWithin) << threads << " threads";
    // Exact on both thread counts: what the decision creates is the limit that lets it through.
    o.node_limit = full.created;
    const Plan fits = RollingHorizonPlanner(o).plan(s, 1);
    EXPECT_EQ(fits.created, full.created);
    EXPECT_EQ(fits.nodes, full.nodes);
    EXPECT_EQ(fits.actions, full.actions);
    o.node_limit = full.created - 1;
    EXPECT_THROW((void)RollingHorizonPlanner(o).plan(s, 1), PlannerLimitError);
  }
}

TEST(PlannerLimits, MemoryLimitStopsADecision) {
  const Snapshot s = agreeing_swarm();
  PlannerOptions o;
  o.memory_limit = 1 << 20;
  try {
    (void)RollingHorizonPlanner(o).plan(s, 1);
    FAIL() << "expected PlannerLimitError";
  } catch (const PlannerLimitError& e) {
    EXPECT_EQ(e.key(), "planner.memory_limit");
    EXPECT_THAT(e.what(), HasSubstr("attacker decision at k=0"));
  }
  // The move list is checked before it is built.
  o.memory_limit = 1000;
  EXPECT_THROW((void)RollingHorizonPlanner(o).plan(s, 1), PlannerLimitError);
  o.memory_limit = PlannerOptions{}.memory_limit;
  EXPECT_EQ(RollingHorizonPlanner(o).plan(s, 1).actions,
            RollingHorizonPlanner().plan(s, 1).actions);
}

TEST(PlannerLimits, TheBoundCoversWhatEveryDecisionCreates) {
  for (const double kappa : {1.0, 2.0, 3.0})
    for (const int h : {1, 2, 3})
      for (const Role who : {Role::attacker, Role::defender}) {
        GameSetup g;
        g.attacker = {kappa, 1, h, 1};
        g.defender = {kappa - 0.5, 1, who == Role::attacker ? 2 : h, 2};
        const Snapshot s = make_snapshot(
            make_game(g, path(4)), who, 0, {1.0, 2.0, 4.0, 8.0}, 0, 0,
            who == Role::defender ? std::optional(test::normal(0b101)) : std::nullopt);
        const Plan p = RollingHorizonPlanner().plan(s, h);
        EXPECT_LE(static_cast<double>(p.created), tree_size_bound(s)) << kappa << " " << h;
        EXPECT_GE(p.created, p.nodes);
        EXPECT_EQ(attacker_move_count(s),
                  static_cast<double>(JamGame(s).all_attacker_moves().size()));
      }
}

// ----- the commands

using test::TempDir;

// A scenario of n agents on a path plus chords (m edges), both players planning.
std::string scenario(int n, int m, bool agree, const std::string& planner, double kappa = 1) {
  std::ostringstream s;
  s << "name: limits\nsteps: 6\nnetwork:\n  agents: " << n << "\n  edges: [";
  int count = 0;
  for (int i = 0; i + 1 < n && count < m; ++i, ++count)
    s << (count ? ", " : "") << "[" << i << ", " << i + 1 << "]";
  for (int gap = 2; count < m; ++gap)
    for (int i = 0; i + gap < n && count < m; ++i, ++count)
      s << ", [" << i << ", " << i + gap << "]";
  s << "]\n  weights: 0.005\n  x0: [";
  for (int i = 0; i < n; ++i) s << (i ? ", " : "") << (agree ? 1 : i);
  s << "]\n  link: {model: binary}\nutility: {a: 1, b: 0}\n"
    << "attacker:\n  strategy: rolling-horizon\n  energy: {kappa: " << kappa
    << ", rho: 1}\n  cost: {normal: 1, strong: 2}\n  horizon: 3\n  period: 1\n"
    << "defender:\n  strategy: rolling-horizon\n  energy: {kappa: 1, rho: 1}\n"
    << "  cost: {recover: 1}\n  horizon: 2\n  period: 1\nplanner: {" << planner << "}\n";
  return s.str();
}

std::string write(const TempDir& dir, const std::string& text) {
  const std::string path = dir.file("limits.yaml");
  std::ofstream(path) << text;
  return path;
}

struct Ran {
  int status;
  std::string out;
  std::string err;
};

Ran run_in(const TempDir& dir, const std::string& scenario_path) {
  RunCommand cmd;
  cmd.scenario = scenario_path;
  cmd.trace = dir.file("limits.trace.jsonl");
  cmd.series = dir.file("limits.csv");
  std::ostringstream out, err;
  const int status = run_command(cmd, out, err);
  return {status, out.str(), err.str()};
}

TEST(PlannerLimitCommands, ValidateNeverSearches) {
  const TempDir dir;
  for (const std::string planner : {"node_limit: 1", "node_limit: 1000000000000"}) {
    const std::string path = write(dir, scenario(64, 64, false, planner, 3));
    std::ostringstream out, err;
    const auto start = Clock::now();
    const int status = validate_command(path, out, err);
    EXPECT_LT(seconds_since(start), 0.5) << planner;
    if (planner == "node_limit: 1") {
      EXPECT_EQ(status, 2);
      EXPECT_THAT(err.str(), HasSubstr("attacker moves are more than planner.node_limit = 1"));
    } else {
      EXPECT_EQ(status, 0) << err.str();
      EXPECT_THAT(out.str(), HasSubstr("first attacker decision (k=0): at most"));
      EXPECT_THAT(out.str(), HasSubstr("may be refused when it is made"));
    }
  }
}

TEST(PlannerLimitCommands, RestrictedPlannerIsNotRefusedForTheExactMoveListsSize) {
  const TempDir dir;
  // 64 edges and a window that affords three jams: the exact list alone passes the limit.
  const std::string exact = write(dir, scenario(64, 64, false, "node_limit: 100000", 3));
  std::ostringstream out, err;
  EXPECT_EQ(validate_command(exact, out, err), 2);
  EXPECT_THAT(err.str(), HasSubstr("attacker moves are more than planner.node_limit"));
  const std::string restricted =
      write(dir, scenario(64, 64, false, "node_limit: 100000, method: restricted, moves: 8", 3));
  const Ran r = run_in(dir, restricted);
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(PlannerLimitCommands, RefusalBeforeTheRunWritesNothing) {
  const TempDir dir;
  // Known before the run (the move list alone), and found at the first decision's search.
  for (const std::string planner : {"node_limit: 10", "node_limit: 300"}) {
    const std::string path = write(dir, scenario(5, 4, false, planner, 2));
    const Ran r = run_in(dir, path);
    EXPECT_EQ(r.status, 2) << planner << r.err;
    EXPECT_THAT(r.err, HasSubstr("planner.node_limit"));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"limits.yaml"}) << planner;
  }
}

TEST(PlannerLimitCommands, RefusalInMidRunKeepsTheTraceAndIsAnAbortedRun) {
  const TempDir dir;
  // The first decisions fit; the attacker's budget grows until its move list does not.
  const std::string path = write(dir, scenario(30, 29, true, "node_limit: 200000"));
  const Ran r = run_in(dir, path);
  EXPECT_EQ(r.status, kExitRunFailed) << r.err;
  EXPECT_THAT(r.err, HasSubstr("decision at k=2"));
  std::ifstream in(dir.file("limits.trace.jsonl"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_THAT(lines[lines.size() - 2], HasSubstr("\"type\":\"error\""));
  EXPECT_THAT(lines.back(), HasSubstr("\"type\":\"summary\""));
  EXPECT_TRUE(fs::exists(dir.file("limits.csv")));
  EXPECT_EQ(dir.entries().size(), 3u);  // no temporary file left beside them
}

}  // namespace
}  // namespace jamsim
