// `jamsim sweep`: a study from its file to its results, end to end: the same bytes for any -j and
// for shards merged, every row what `jamsim run` of its resolved scenario gives, invalid and
// failed runs as rows, a bad study file refused before anything runs, and a study killed at any
// moment completed by --resume into the file of an uninterrupted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/run/simulation.hpp"
#include "app/scenario/scenario.hpp"
#include "app/study/results_layout.hpp"
#include "app/study/run_metrics.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using ::testing::HasSubstr;

const std::string kScenarios = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A study of the paper's Case 1 over the defender's timing, with an invalid point (period 3 >
// horizon 2) and x0 drawn afresh for each of two replications: 12 runs.
std::string write_study(const TempDir& dir, const std::string& extra = "",
                        const std::string& name = "grid") {
  const std::string path = dir.file(name + ".yaml");
  std::ofstream(path) << "name: " << name << "\nscenario: " << kScenarios
                      << "paper-case-1.yaml\nset: {steps: 40}\ngrid:\n"
                         "  defender.period: [1, 2, 3]\n  defender.horizon: [2, 3]\n"
                         "replications: 2\nseed: 7\nrandom:\n  network.x0: {uniform: [0, 5]}\n"
                      << extra;
  return path;
}

struct Swept {
  int status = -1;
  std::string out, err;
};

Swept sweep(SweepCommand cmd) {
  cmd.quiet = true;
  cmd.version = "test";
  std::ostringstream out, err;
  Swept s;
  s.status = sweep_command(cmd, out, err);
  s.out = out.str();
  s.err = err.str();
  return s;
}

SweepCommand study_cmd(const std::string& study, const std::string& out, unsigned jobs = 1) {
  SweepCommand cmd;
  cmd.study = study;
  cmd.out = out;
  cmd.jobs = jobs;
  return cmd;
}

TEST(SweepCommand, ListPrintsOneLinePerRunAndRunsNothing) {
  const TempDir dir;
  SweepCommand cmd = study_cmd(write_study(dir), dir.file("r.csv"));
  cmd.list = true;
  const Swept s = sweep(cmd);
  ASSERT_EQ(s.status, kExitOk) << s.err;
  const std::vector<std::string> lines = lines_of(s.out);
  ASSERT_EQ(lines.size(), 12u);
  EXPECT_THAT(lines[0], HasSubstr("0 defender.period=1 defender.horizon=2 replication=0 seed="));
  EXPECT_THAT(lines[11], HasSubstr("11 defender.period=3 defender.horizon=3 replication=1 seed="));
  EXPECT_FALSE(fs::exists(dir.file("r.csv")));
}

TEST(SweepCommand, ResultsAreTheSameBytesForAnyNumberOfJobs) {
  const TempDir dir;
  const std::string study = write_study(dir);
  for (const unsigned jobs : {1u, 2u, 3u}) {
    const Swept s = sweep(study_cmd(study, dir.file("j" + std::to_string(jobs) + ".csv"), jobs));
    ASSERT_EQ(s.status, kExitOk) << s.err;
  }
  const std::string one = slurp(dir.file("j1.csv"));
  EXPECT_EQ(lines_of(one).size(), 13u);
  EXPECT_EQ(slurp(dir.file("j2.csv")), one);
  EXPECT_EQ(slurp(dir.file("j3.csv")), one);
  EXPECT_EQ(slurp(dir.file("j2.csv.json")), slurp(dir.file("j1.csv.json")));
}

TEST(SweepCommand, InvalidPointsAreRowsWithTheLoadersMessage) {
  const TempDir dir;
  const Swept s = sweep(study_cmd(write_study(dir), dir.file("r.csv")));
  ASSERT_EQ(s.status, kExitOk) << s.err;
  const std::vector<std::string> rows = lines_of(slurp(dir.file("r.csv")));
  // Point (period 3, horizon 2) is runs 8 and 9.
  EXPECT_THAT(rows[9], HasSubstr(",invalid,"));
  // Named by its key alone: a study that grows moves its values' lines, not its rows' text.
  EXPECT_THAT(rows[9],
              HasSubstr(",invalid,defender.period: period 3 is longer than the horizon 2"));
  EXPECT_THAT(rows[1], HasSubstr(",ok,,"));
}

TEST(SweepCommand, ShardsMergedAreTheWholeStudy) {
  const TempDir dir;
  const std::string study = write_study(dir);
  ASSERT_EQ(sweep(study_cmd(study, dir.file("whole.csv"))).status, kExitOk);
  SweepCommand merge = study_cmd(study, dir.file("merged.csv"));
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    SweepCommand cmd = study_cmd(study, dir.file(std::string("s") + shard[0] + ".csv"));
    cmd.shard = shard;
    ASSERT_EQ(sweep(cmd).status, kExitOk);
    merge.merge.push_back(cmd.out);
  }
  const Swept merged = sweep(merge);
  ASSERT_EQ(merged.status, kExitOk) << merged.err;
  EXPECT_EQ(slurp(dir.file("merged.csv")), slurp(dir.file("whole.csv")));
  merge.merge.pop_back();
  EXPECT_EQ(sweep(merge).status, kExitBadInput) << "a missing shard is a gap";
}

// A row of a study is what `jamsim run` of the run's resolved scenario gives: the same trace
// after its header, and the same metrics.
TEST(SweepCommand, EveryRowIsWhatARunOfItsResolvedScenarioGives) {
  const TempDir dir;
  SweepCommand cmd = study_cmd(write_study(dir), dir.file("r.csv"), 2);
  cmd.traces = dir.file("traces");
  cmd.scenarios = dir.file("scenarios");
  ASSERT_EQ(sweep(cmd).status, kExitOk);
  const std::vector<std::string> rows = lines_of(slurp(cmd.out));
  const std::vector<std::string> header = *study::parse_csv_line(rows[0]);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  int compared = 0;
  for (std::size_t id = 0; id + 1 < rows.size(); ++id) {
    const std::vector<std::string> row = *study::parse_csv_line(rows[id + 1]);
    if (row[column("status")] != "ok") continue;
    const std::string resolved = cmd.scenarios + "/" + std::to_string(id) + ".yaml";
    RunCommand run;
    run.scenario = resolved;
    run.trace = dir.file("again.jsonl");
    run.verbosity = -1;
    std::ostringstream out, err;
    ASSERT_EQ(run_command(run, out, err), kExitOk) << err.str();
    const std::vector<std::string> again = lines_of(slurp(run.trace));
    const std::vector<std::string> swept =
        lines_of(slurp(cmd.traces + "/" + std::to_string(id) + ".trace.jsonl"));
    ASSERT_EQ(again.size(), swept.size());
    for (std::size_t i = 1; i < again.size(); ++i) ASSERT_EQ(again[i], swept[i]) << id << ":" << i;

    const Scenario scenario = load_scenario(resolved);
    const RunSummary summary = run_simulation(scenario, RunOptions{}, nullptr, nullptr);
    const study::RunMetrics metrics = study::metrics_of(scenario, scenario.steps, summary);
    for (const std::string& name : study::metric_names())
      EXPECT_EQ(row[column(name)], study::metric_text(metrics, name)) << id << " " << name;
    ++compared;
  }
  EXPECT_EQ(compared, 10);
}

TEST(SweepCommand, AFailedRunIsARowAndTheStudyExitsThree) {
  const TempDir dir;
  // Ten planner nodes cannot hold a decision of horizon 3.
  const std::string study = write_study(dir, "zip:\n  planner.node_limit: [10]\n");
  const Swept s = sweep(study_cmd(study, dir.file("r.csv")));
  EXPECT_EQ(s.status, kExitRunFailed) << s.err;
  const std::string rows = slurp(dir.file("r.csv"));
  EXPECT_THAT(rows, HasSubstr(",failed,"));
  EXPECT_THAT(rows, HasSubstr("node_limit"));
  EXPECT_EQ(lines_of(rows).size(), 13u) << "every run still has its row";
}

TEST(SweepCommand, ABadStudyFileRunsNothingAndExitsTwo) {
  const TempDir dir;
  const std::string study = write_study(dir, "zip:\n  attacker.perod: [1]\n");
  const Swept s = sweep(study_cmd(study, dir.file("r.csv")));
  EXPECT_EQ(s.status, kExitBadInput);
  EXPECT_THAT(s.err, HasSubstr(study + ":12:"));
  EXPECT_THAT(s.err, HasSubstr("did you mean 'period'?"));
  EXPECT_FALSE(fs::exists(dir.file("r.csv")));
  EXPECT_FALSE(fs::exists(dir.file("r.csv.json")));
}

// A base scenario that is a directory, missing, or endless (/dev/zero) is the study's error,
// named at its `scenario` key, and read no further than a scenario's size bound.
TEST(SweepCommand, AnUnreadableOrEndlessScenarioIsTheStudysErrorAtItsKey) {
  const TempDir dir;
  for (const std::string& scenario :
       {std::string("/dev/zero"), dir.path(), dir.file("none.yaml")}) {
    const std::string study = dir.file("s.yaml");
    std::ofstream(study) << "name: s\nscenario: " << scenario << "\n";
    const Swept s = sweep(study_cmd(study, dir.file("r.csv")));
    EXPECT_EQ(s.status, kExitBadInput) << scenario;
    EXPECT_THAT(s.err, HasSubstr(study + ":2:11: scenario: " + scenario + ": ")) << s.err;
    EXPECT_FALSE(fs::exists(dir.file("r.csv")));
  }
}

// A grown study (one more replication, a value inserted in an axis) resumed from the old file
// runs only the new runs and ends with the file of the grown study run whole.
TEST(SweepCommand, AGrownStudyResumesFromTheOldRows) {
  const TempDir dir;
  ASSERT_EQ(sweep(study_cmd(write_study(dir), dir.file("r.csv"))).status, kExitOk);
  const std::string grown = dir.file("grown.yaml");
  std::string text = slurp(write_study(dir));
  text.replace(text.find("[1, 2, 3]"), 9, "[1, 4, 2, 3]");
  text.replace(text.find("replications: 2"), 15, "replications: 3");
  std::ofstream(grown) << text;
  SweepCommand resume = study_cmd(grown, dir.file("r.csv"));
  resume.resume = true;
  ASSERT_EQ(sweep(resume).status, kExitOk);
  ASSERT_EQ(sweep(study_cmd(grown, dir.file("fresh.csv"))).status, kExitOk);
  EXPECT_EQ(slurp(dir.file("r.csv")), slurp(dir.file("fresh.csv")));
}

// The jamsim command of this build tree.
fs::path jamsim_command() {
  const fs::path build = fs::read_symlink("/proc/self/exe").parent_path().parent_path();
  return build / "jamsim";
}

// A study killed with SIGKILL at a random moment, then resumed, ends with the bytes of a study
// that was never interrupted.
TEST(SweepKill, ResumeAfterSigkillAtARandomMomentGivesTheUninterruptedFile) {
  ASSERT_TRUE(fs::exists(jamsim_command())) << jamsim_command();
  const TempDir dir;
  const std::string study = write_study(dir, "", "kill");
  std::string text = slurp(study);
  text.replace(text.find("steps: 40"), 9, "steps: 150");  // 12 runs of some milliseconds
  std::ofstream(study) << text;
  ASSERT_EQ(sweep(study_cmd(study, dir.file("whole.csv"), 2)).status, kExitOk);
  std::mt19937 random(2026);
  int killed = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::string out = dir.file("killed" + std::to_string(attempt) + ".csv");
    const std::string binary = jamsim_command().string();
    std::vector<std::string> args{binary, "sweep", study, "--out", out, "-j", "2", "-q"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ), 0);
    std::this_thread::sleep_for(
        std::chrono::milliseconds(std::uniform_int_distribution<int>(5, 120)(random)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    killed += WIFSIGNALED(status) ? 1 : 0;
    SweepCommand resume = study_cmd(study, out, 2);
    resume.resume = true;
    const Swept s = sweep(resume);
    ASSERT_EQ(s.status, kExitOk) << s.err;
    EXPECT_EQ(slurp(out), slurp(dir.file("whole.csv"))) << "attempt " << attempt;
  }
  EXPECT_GE(killed, 1) << "no attempt was killed before the study ended";
}

}  // namespace
}  // namespace jamsim
