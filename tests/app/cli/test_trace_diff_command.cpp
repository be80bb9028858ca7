// `jamsim trace diff A B` on real runs: two runs of a shipped scenario agree whatever their command
// lines and --timings (exit 0), a --set that changes a decision is named with its inputs (exit 1),
// and a file that is not a readable trace is bad input (exit 2, file and line).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/commands.hpp"
#include "app/scenario/overrides.hpp"
#include "support/commands.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;

const std::string kCase1 = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/paper-case-1.yaml";

test::Ran diff(const std::string& a, const std::string& b, bool json = false) {
  TraceDiffCommand cmd{a, b, json};
  return test::captured(
      [&](std::ostream& out, std::ostream& err) { return trace_diff_command(cmd, out, err); });
}

class TraceDiffCommandTest : public ::testing::Test {
 protected:
  std::string run(const std::string& name, const std::string& command_line, bool timings,
                  const std::vector<std::string>& sets = {}) {
    RunCommand cmd;
    cmd.scenario = kCase1;
    cmd.trace = dir_.file(name);
    cmd.verbosity = -1;
    cmd.timings = timings;
    cmd.command_line = command_line;
    for (const std::string& s : sets) cmd.overrides.push_back(parse_set_argument(s));
    const test::Ran ran = test::run(cmd);
    EXPECT_EQ(ran.status, 0) << ran.err;
    return cmd.trace;
  }
  test::TempDir dir_;
};

TEST_F(TraceDiffCommandTest, TwoRunsWithDifferentCommandLinesAndTimingsAgree) {
  const std::string a = run("a.jsonl", "jamsim run scenarios/paper-case-1.yaml", false);
  const std::string b = run("b.jsonl", "./jamsim run --timings paper-case-1.yaml", true);
  const test::Ran ran = diff(a, b);
  EXPECT_EQ(ran.status, 0) << ran.out;
  EXPECT_THAT(ran.out, HasSubstr("the traces agree"));
  EXPECT_EQ(ran.err, "");
}

TEST_F(TraceDiffCommandTest, ASetThatChangesADecisionIsNamedWithItsInputs) {
  const std::string a = run("a.jsonl", "jamsim run", false);
  const std::string b = run("b.jsonl", "jamsim run", false, {"defender.energy.kappa=1.5"});
  const test::Ran ran = diff(a, b);
  EXPECT_EQ(ran.status, 1);
  EXPECT_THAT(ran.out, HasSubstr("the traces differ at line 1, the header"));
  EXPECT_THAT(ran.out, HasSubstr("defender.kappa: A 0.5, B 1.5"));
  EXPECT_THAT(ran.out,
              HasSubstr("the divergence is in a decision itself: the attacker's decision"));
  EXPECT_THAT(ran.out, HasSubstr("<- the earliest differing input"));

  const test::Ran json = diff(a, b, true);
  EXPECT_EQ(json.status, 1);
  const auto doc = nlohmann::json::parse(json.out);
  EXPECT_EQ(doc["same"], false);
  EXPECT_EQ(doc["header"][0]["field"], "defender.kappa");
  const auto& cause = doc["divergence"]["causes"][0];
  EXPECT_EQ(cause["kind"], "decision");
  EXPECT_EQ(cause["player"], "attacker");
  EXPECT_EQ(cause["earliest_differing_input"], 0);
  EXPECT_EQ(cause["inputs"][0]["what"], "parameters");
  EXPECT_EQ(cause["inputs"][0]["differs"], true);
}

TEST_F(TraceDiffCommandTest, AJsonResultOfAgreeingTracesSaysSame) {
  const std::string a = run("a.jsonl", "jamsim run", false);
  const test::Ran json = diff(a, a, true);
  EXPECT_EQ(json.status, 0);
  const auto doc = nlohmann::json::parse(json.out);
  EXPECT_EQ(doc["same"], true);
  EXPECT_TRUE(doc["divergence"].is_null());
}

TEST_F(TraceDiffCommandTest, BadInputExitsTwoNamingTheFileAndTheLine) {
  const std::string a = run("a.jsonl", "jamsim run", false);
  const std::string bad = dir_.file("bad.jsonl");
  {
    std::ifstream in(a);
    std::ofstream out(bad);
    std::string line;
    for (int i = 0; std::getline(in, line); ++i) out << (i == 3 ? "{\"type\": 3}" : line) << "\n";
  }
  const test::Ran ran = diff(a, bad);
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.err, HasSubstr(bad + ":4:"));
  EXPECT_EQ(ran.out, "");
  const test::Ran missing = diff(dir_.file("none.jsonl"), a);
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.jsonl: cannot read file"));
  const test::Ran directory = diff(a, dir_.path());
  EXPECT_EQ(directory.status, 2);
  EXPECT_THAT(directory.err, HasSubstr("is a directory"));
}

// The exit status of the jamsim executable given these arguments, its output discarded.
int jamsim_exit(const std::string& args) {
  const int status =
      std::system((std::string(JAMSIM_COMMAND) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(TraceDiffCommandTest, TheCommandLineReachesDiffAndStillTakesATraceFile) {
  const std::string a = run("a.jsonl", "jamsim run", false);
  const std::string b = run("b.jsonl", "jamsim run", false, {"steps=5"});
  EXPECT_EQ(jamsim_exit("trace diff " + a + " " + a), 0);
  EXPECT_EQ(jamsim_exit("trace diff --json " + a + " " + b), 1);
  EXPECT_EQ(jamsim_exit("trace diff " + a), 2);
  EXPECT_EQ(jamsim_exit("trace " + a + " --summary"), 0);
  EXPECT_EQ(jamsim_exit("trace"), 2);
}

}  // namespace
}  // namespace jamsim
