// The boundary between the outside world and a run, as a user meets it: a path that is not UTF-8
// reaches the trace escaped, numbers that would overflow a run are refused before anything is
// written, a scenario file has a size bound, and integer flags beyond 64 bits are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli/commands.hpp"
#include "app/text/text.hpp"
#include "support/commands.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;

const std::string kWaste = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/scripted-waste.yaml";

using test::Ran;
using test::run;
using test::TempDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

TEST(InputBoundary, NonUtf8ScenarioPathIsEscapedInTheTrace) {
  const TempDir dir;
  const std::string scenario = dir.file("odd-\xff-name.yaml");
  write_file(scenario, slurp(kWaste));
  RunCommand cmd;
  cmd.scenario = scenario;
  cmd.trace = dir.file("t.jsonl");
  cmd.command_line = "jamsim run " + scenario;
  cmd.verbosity = -1;
  const Ran r = run(cmd);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(cmd.trace);
  std::string first;
  ASSERT_TRUE(std::getline(in, first));
  const Json header = Json::parse(first);
  EXPECT_EQ(header.at("scenario_path"), escape_invalid_utf8(scenario));
  EXPECT_THAT(header.at("scenario_path").get<std::string>(), HasSubstr("odd-\\xff-name.yaml"));
  EXPECT_THAT(header.at("command").get<std::string>(), HasSubstr("odd-\\xff-name.yaml"));
}

TEST(InputBoundary, NumbersThatOverflowARunAreRefused) {
  // Each was accepted and made a run exit 0 with null in the trace, -nan on stdout and inf in
  // the CSV.
  const std::string text = slurp(kWaste);
  for (const auto& [from, to, key] :
       {std::tuple<std::string, std::string, std::string>{"x0: [1, 2, 4]", "x0: [1e308, -1e308, 0]",
                                                          "network.x0"},
        {"{kappa: 2, rho: 1}", "{kappa: 2, rho: 1e308}", "attacker.energy.rho"}}) {
    const TempDir dir;
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    write_file(dir.file("s.yaml"), changed);
    RunCommand cmd;
    cmd.scenario = dir.file("s.yaml");
    cmd.trace = dir.file("t.jsonl");
    cmd.series = dir.file("s.csv");
    const Ran r = run(cmd);
    EXPECT_EQ(r.status, kExitBadInput) << key;
    EXPECT_THAT(r.err, HasSubstr(": " + key + ": ")) << r.err;
    EXPECT_FALSE(fs::exists(cmd.trace)) << key;
    EXPECT_FALSE(fs::exists(cmd.series)) << key;
  }
}

TEST(InputBoundary, ScenarioFileOverTheSizeBoundIsRefused) {
  const TempDir dir;
  // A valid scenario padded with a comment to just over 1 MiB.
  write_file(dir.file("big.yaml"), slurp(kWaste) + "# " + std::string(std::size_t{1} << 20, 'x'));
  RunCommand cmd;
  cmd.scenario = dir.file("big.yaml");
  cmd.no_trace = true;
  const Ran r = run(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("larger than the 1048576 bytes (1 MiB)"));
}

// The jamsim command beside this test binary's build tree (found by name, so it does not depend
// on the folder the command is built in).
fs::path jamsim_command() {
  const fs::path build = fs::read_symlink("/proc/self/exe").parent_path().parent_path();
  for (const auto& entry : fs::recursive_directory_iterator(build))
    if (entry.is_regular_file() && entry.path().filename() == "jamsim") return entry.path();
  return {};
}

// Runs the command with the arguments, stderr captured; returns the exit status.
int run_jamsim(const std::string& args, std::string& err) {
  const TempDir dir;
  const std::string err_file = dir.file("err.txt");
  // Appends rather than "..." + std::string&&, which trips GCC 12's bogus -Wrestrict.
  std::string command = "'";
  command += jamsim_command().string();
  command += "' ";
  command += args;
  command += " >/dev/null 2>'";
  command += err_file;
  command += "'";
  const int raw = std::system(command.c_str());
  err = slurp(err_file);
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(InputBoundary, StepsBeyondSixtyFourBitsAreRefused) {
  ASSERT_FALSE(jamsim_command().empty());
  std::string err;
  // A scenario that does not exist: were a flag clamped, the command would get as far as loading
  // it and fail without naming the flag, instead of starting a run of 2^63 - 1 steps.
  const std::string missing = "run /nonexistent-jamsim-dir/s.yaml --no-trace -q";
  for (const std::string steps :
       {"99999999999999999999", "9223372036854775808", "0x1ffffffffffffffff"}) {
    EXPECT_EQ(run_jamsim(missing + " --steps " + steps, err), kExitBadInput) << steps;
    EXPECT_THAT(err, HasSubstr("--steps")) << err;
    EXPECT_THAT(err, HasSubstr("is out of range (a 64-bit integer")) << err;
  }
  EXPECT_EQ(run_jamsim(missing + " --steps 9223372036854775807x", err), kExitBadInput);
  for (const std::string flag : {"--from", "--to"}) {
    EXPECT_EQ(run_jamsim("trace /dev/null " + flag + " -99999999999999999999", err), kExitBadInput)
        << flag;
    EXPECT_THAT(err, HasSubstr(flag)) << err;
    EXPECT_THAT(err, HasSubstr("is out of range")) << err;
  }
  // In range, the flags still work.
  EXPECT_EQ(run_jamsim("run '" + kWaste + "' --no-trace -q --steps 3", err), 0) << err;
}

}  // namespace
}  // namespace jamsim
