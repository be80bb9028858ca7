// `--set KEY=VALUE` on run, validate and analyze: the overrides reach the scenario, and a bad one
// is refused with status 2 before anything is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/analyze/analyze.hpp"
#include "app/cli/commands.hpp"
#include "app/scenario/overrides.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using ::testing::HasSubstr;

const std::string kCase1 = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/paper-case-1.yaml";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SetOption, RunWithAnOverrideRecordsItInTheTrace) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario = kCase1;
  cmd.trace = dir.file("t.jsonl");
  cmd.verbosity = -1;
  cmd.overrides = {parse_set_argument("steps=5")};
  std::ostringstream out, err;
  ASSERT_EQ(run_command(cmd, out, err), kExitOk) << err.str();
  const std::string trace = slurp(cmd.trace);
  EXPECT_THAT(trace, HasSubstr(R"("overrides":[{"key":"steps","value":"5"}])"));
  EXPECT_THAT(trace, HasSubstr(R"("steps":5)"));
}

TEST(SetOption, RunWithABadOverrideWritesNothingAndExitsTwo) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario = kCase1;
  cmd.trace = dir.file("t.jsonl");
  cmd.series = dir.file("s.csv");
  cmd.overrides = {parse_set_argument("attacker.period=0")};
  std::ostringstream out, err;
  EXPECT_EQ(run_command(cmd, out, err), kExitBadInput);
  EXPECT_EQ(err.str(), "--set attacker.period=0: attacker.period: must be >= 1, got 0\n");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(SetOption, ValidateAppliesTheOverrides) {
  std::ostringstream out, err;
  EXPECT_EQ(validate_command(kCase1, {parse_set_argument("steps=7")}, out, err), kExitOk);
  EXPECT_THAT(out.str(), HasSubstr("7 steps"));
  std::ostringstream out2, err2;
  EXPECT_EQ(validate_command(kCase1, {parse_set_argument("attacker.perod=1")}, out2, err2),
            kExitBadInput);
  EXPECT_EQ(err2.str(),
            "--set attacker.perod=1: attacker.perod: unknown key (did you mean 'period'?)\n");
}

TEST(SetOption, AnalyzeAppliesTheOverrides) {
  AnalyzeCommand cmd;
  cmd.scenario = kCase1;
  cmd.json = true;
  std::ostringstream plain, err;
  ASSERT_EQ(analyze_command(cmd, plain, err), kExitOk) << err.str();
  cmd.overrides = {parse_set_argument("defender.period=1")};
  std::ostringstream changed;
  ASSERT_EQ(analyze_command(cmd, changed, err), kExitOk) << err.str();
  EXPECT_NE(plain.str(), changed.str());
  cmd.overrides = {parse_set_argument("defender.period=x")};
  std::ostringstream bad, bad_err;
  EXPECT_EQ(analyze_command(cmd, bad, bad_err), kExitBadInput);
  EXPECT_THAT(bad_err.str(), HasSubstr("--set defender.period=x: defender.period: expected an "
                                       "integer"));
}

// The jamsim command beside this test binary's build tree.
fs::path jamsim_command() {
  const fs::path build = fs::read_symlink("/proc/self/exe").parent_path().parent_path();
  for (const auto& entry : fs::recursive_directory_iterator(build))
    if (entry.is_regular_file() && entry.path().filename() == "jamsim") return entry.path();
  return {};
}

int run_jamsim(const TempDir& dir, const std::string& args, std::string& err) {
  std::string command = "cd '";
  command += dir.path();
  command += "' && '";
  command += jamsim_command().string();
  command += "' ";
  command += args;
  command += " >/dev/null 2>'";
  command += dir.file("err.txt");
  command += "'";
  const int raw = std::system(command.c_str());
  err = slurp(dir.file("err.txt"));
  fs::remove(dir.file("err.txt"));
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(SetOption, CommandLineTakesRepeatedSetsAndRefusesAMalformedOne) {
  ASSERT_FALSE(jamsim_command().empty());
  const TempDir dir;
  std::string err;
  EXPECT_EQ(
      run_jamsim(dir, "run '" + kCase1 + "' -q --set steps=4 --set 'network.x0=[1, 3, 4]'", err),
      kExitOk)
      << err;
  EXPECT_THAT(
      slurp(dir.file("paper-case-1.trace.jsonl")),
      HasSubstr(
          R"("overrides":[{"key":"steps","value":"4"},{"key":"network.x0","value":"[1, 3, 4]"}])"));
  fs::remove(dir.file("paper-case-1.trace.jsonl"));
  EXPECT_EQ(run_jamsim(dir, "run '" + kCase1 + "' -q --set steps", err), kExitBadInput);
  EXPECT_THAT(err, HasSubstr("--set steps: expected KEY=VALUE"));
  EXPECT_EQ(run_jamsim(dir, "validate '" + kCase1 + "' --set steps.x=1", err), kExitBadInput);
  EXPECT_THAT(err, HasSubstr("--set steps.x=1: steps.x: steps is '150'"));
  EXPECT_EQ(run_jamsim(dir, "analyze '" + kCase1 + "' --set attacker.period=0", err),
            kExitBadInput);
  EXPECT_THAT(err, HasSubstr("--set attacker.period=0: attacker.period: must be >= 1"));
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace jamsim
