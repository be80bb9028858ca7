// The subcommands as functions: run (trace and series files, exit codes, nothing written on bad
// input), validate, and trace (filters, --summary, malformed traces).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "support/commands.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::string kScenarios = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/";
const std::string kWaste = kScenarios + "scripted-waste.yaml";

using test::Ran;
using test::run;
using test::TempDir;
using test::trace;
using test::validate;

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

RunCommand waste_run(const TempDir& dir) {
  RunCommand cmd;
  cmd.scenario = kWaste;
  cmd.trace = dir.file("waste.trace.jsonl");
  cmd.series = dir.file("waste.csv");
  cmd.command_line = "jamsim run scripted-waste.yaml";
  return cmd;
}

TEST(RunCommand, WritesTraceAndSeries) {
  const TempDir dir;
  const RunCommand cmd = waste_run(dir);
  const Ran r = run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;

  const std::vector<std::string> lines = read_lines(cmd.trace);
  ASSERT_GE(lines.size(), 3u);
  std::vector<Json> events;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    Json j;
    ASSERT_NO_THROW(j = Json::parse(lines[i])) << "line " << i + 1 << ": " << lines[i];
    ASSERT_TRUE(j.is_object()) << lines[i];
    EXPECT_TRUE(j.contains("type") && j["type"].is_string()) << lines[i];
    EXPECT_TRUE(j.contains("k") && j["k"].is_number_integer()) << lines[i];
    events.push_back(j);
  }
  EXPECT_EQ(events.front()["type"], "header");
  EXPECT_EQ(events.front()["scenario"], "scripted-waste");
  EXPECT_EQ(events.front()["command"], "jamsim run scripted-waste.yaml");
  EXPECT_EQ(events.back()["type"], "summary");
  int steps = 0;
  for (const Json& e : events) steps += e["type"] == "step" ? 1 : 0;
  EXPECT_EQ(steps, 12);
  // The file's story: the recovery of step 3 meets a strong jam and that of step 6 an unjammed
  // edge: 2 wasted in all.
  EXPECT_DOUBLE_EQ(events.back()["wasted_D"].get<double>(), 2.0);
  for (const Json& e : events)
    if (e["type"] == "step" && e["k"] == 3) {
      EXPECT_EQ(e["strong"], Json::parse("[1]"));
      EXPECT_EQ(e["recover"], Json::parse("[1]"));
      EXPECT_DOUBLE_EQ(e["wasted_D"].get<double>(), 1.0);
    }

  const std::vector<std::string> rows = read_lines(cmd.series);
  ASSERT_EQ(rows.size(), 13u);  // header + 12 steps
  EXPECT_THAT(rows[0], StartsWith("k,normal,strong,recover,active,z,c,components"));
  EXPECT_THAT(rows[0], HasSubstr(",x0,x1,x2"));
  const auto columns = [](const std::string& row) {
    return static_cast<std::size_t>(std::count(row.begin(), row.end(), ',')) + 1;
  };
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_THAT(rows[i], StartsWith(std::to_string(i - 1) + ",")) << rows[i];
    EXPECT_EQ(columns(rows[i]), columns(rows[0])) << rows[i];
  }

  // The run's report names what it did.
  EXPECT_THAT(r.out, HasSubstr("12 steps"));
  EXPECT_THAT(r.out, HasSubstr("decisions"));
  EXPECT_THAT(r.out, HasSubstr(cmd.trace));
}

TEST(RunCommand, StepsOverride) {
  const TempDir dir;
  RunCommand cmd = waste_run(dir);
  cmd.steps = 5;
  cmd.verbosity = -1;
  const Ran r = run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_TRUE(r.out.empty());  // quiet
  EXPECT_EQ(read_lines(cmd.series).size(), 6u);
  const Json last = Json::parse(read_lines(cmd.trace).back());
  EXPECT_EQ(last["type"], "summary");
  EXPECT_EQ(last["steps"], 5);
}

TEST(RunCommand, NoTraceWritesNoTrace) {
  const TempDir dir;
  RunCommand cmd = waste_run(dir);
  cmd.no_trace = true;
  cmd.series.clear();
  const Ran r = run(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_FALSE(fs::exists(cmd.trace));
}

TEST(RunCommand, BadScenarioReturns2NamesFileAndLineAndWritesNothing) {
  const TempDir dir;
  const std::string bad = dir.file("bad.yaml");
  write_file(bad, R"(name: bad
steps: 5
colour: red
network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [0, 1]
attacker: {strategy: none}
defender: {strategy: none}
)");
  RunCommand cmd;
  cmd.scenario = bad;
  cmd.trace = dir.file("bad.trace.jsonl");
  cmd.series = dir.file("bad.csv");
  const Ran r = run(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr(bad + ":3:"));
  EXPECT_THAT(r.err, HasSubstr("colour"));
  EXPECT_FALSE(fs::exists(cmd.trace));
  EXPECT_FALSE(fs::exists(cmd.series));
}

TEST(RunCommand, MissingScenarioReturns2) {
  const TempDir dir;
  RunCommand cmd;
  cmd.scenario = dir.file("nope.yaml");
  cmd.trace = dir.file("nope.trace.jsonl");
  const Ran r = run(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr(cmd.scenario));
  EXPECT_FALSE(fs::exists(cmd.trace));
}

TEST(RunCommand, ZeroStepsReturns2AndWritesNothing) {
  const TempDir dir;
  RunCommand cmd = waste_run(dir);
  cmd.steps = 0;
  const Ran r = run(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--steps"));
  EXPECT_FALSE(fs::exists(cmd.trace));
  EXPECT_FALSE(fs::exists(cmd.series));
  cmd.steps = -3;
  EXPECT_EQ(run(cmd).status, kExitBadInput);
}

TEST(ValidateCommand, OkAndBad) {
  const Ran ok = validate(kWaste);
  EXPECT_EQ(ok.status, kExitOk) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr(kWaste + ": ok: 3 agents, 2 edges"));
  EXPECT_THAT(ok.out, HasSubstr("12 steps"));
  EXPECT_THAT(ok.out, HasSubstr("attacker: scripted"));
  EXPECT_THAT(ok.out, HasSubstr("link model: binary"));
  EXPECT_THAT(ok.out, HasSubstr("normal: 2/2 edges down; a boost restores 2/2"));

  const TempDir dir;
  const std::string bad = dir.file("bad.yaml");
  write_file(bad, R"(name: bad
steps: 5
network:
  agents: 2
  edges: [[0, 1]]
  weights: 0.25
  x0: [0, 1]
attacker: {strategy: none}
defender: {strategy: none, colour: red}
)");
  const Ran r = validate(bad);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr(bad + ":9:"));
  EXPECT_THAT(r.out, Not(HasSubstr("ok")));
}

// A trace of scripted-waste.yaml in a temp dir, for the trace command.
class TraceCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    RunCommand cmd = waste_run(dir_);
    cmd.series.clear();
    cmd.verbosity = -1;
    ASSERT_EQ(run(cmd).status, kExitOk);
    path_ = cmd.trace;
  }
  TempDir dir_;
  std::string path_;
};

std::vector<Json> parse_all(const std::string& text) {
  std::vector<Json> out;
  for (const std::string& line : split_lines(text)) out.push_back(Json::parse(line));
  return out;
}

TEST_F(TraceCommandTest, NoFilterPrintsEveryLine) {
  TraceCommand cmd;
  cmd.file = path_;
  const Ran r = trace(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_EQ(split_lines(r.out), read_lines(path_));
}

TEST_F(TraceCommandTest, FilterByType) {
  TraceCommand cmd;
  cmd.file = path_;
  cmd.types = {"step"};
  const Ran r = trace(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const std::vector<Json> events = parse_all(r.out);
  ASSERT_EQ(events.size(), 12u);
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i]["type"], "step");
    EXPECT_EQ(events[i]["k"], static_cast<Step>(i));
  }
  cmd.types = {"jam", "recover"};
  const std::vector<Json> both = parse_all(trace(cmd).out);
  ASSERT_FALSE(both.empty());
  bool saw_jam = false, saw_recover = false;
  for (const Json& e : both) {
    EXPECT_TRUE(e["type"] == "jam" || e["type"] == "recover") << e.dump();
    saw_jam = saw_jam || e["type"] == "jam";
    saw_recover = saw_recover || e["type"] == "recover";
  }
  EXPECT_TRUE(saw_jam);
  EXPECT_TRUE(saw_recover);
}

TEST_F(TraceCommandTest, FilterByPlayer) {
  TraceCommand cmd;
  cmd.file = path_;
  cmd.player = "defender";
  const Ran r = trace(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const std::vector<Json> events = parse_all(r.out);
  int decisions = 0, recoveries = 0;
  for (const Json& e : events) {
    if (e["type"] == "decision") {
      EXPECT_EQ(e["player"], "defender");
      ++decisions;
    } else {
      EXPECT_EQ(e["type"], "recover") << e.dump();
      ++recoveries;
    }
  }
  // Period 2 over 12 steps: decisions at 0, 2, ..., 10.
  EXPECT_EQ(decisions, 6);
  EXPECT_GT(recoveries, 0);
  // And combined with a type filter.
  cmd.types = {"decision"};
  EXPECT_EQ(parse_all(trace(cmd).out).size(), 6u);
}

TEST_F(TraceCommandTest, FilterByStepRange) {
  TraceCommand cmd;
  cmd.file = path_;
  cmd.from = 2;
  cmd.to = 3;
  const Ran r = trace(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  const std::vector<Json> events = parse_all(r.out);
  ASSERT_FALSE(events.empty());
  int steps = 0;
  for (const Json& e : events) {
    EXPECT_GE(e["k"].get<Step>(), 2) << e.dump();
    EXPECT_LE(e["k"].get<Step>(), 3) << e.dump();
    steps += e["type"] == "step" ? 1 : 0;
  }
  EXPECT_EQ(steps, 2);
  // --from alone.
  TraceCommand from;
  from.file = path_;
  from.from = 10;
  from.types = {"step"};
  const std::vector<Json> tail = parse_all(trace(from).out);
  ASSERT_EQ(tail.size(), 2u);
  EXPECT_EQ(tail[0]["k"], 10);
  EXPECT_EQ(tail[1]["k"], 11);
}

TEST_F(TraceCommandTest, Summary) {
  TraceCommand cmd;
  cmd.file = path_;
  cmd.summary = true;
  const Ran r = trace(cmd);
  ASSERT_EQ(r.status, kExitOk) << r.err;
  EXPECT_THAT(r.out, HasSubstr("scripted-waste"));
  EXPECT_THAT(r.out, HasSubstr("attacker: 12 decisions"));
  EXPECT_THAT(r.out, HasSubstr("defender: 6 decisions"));
  EXPECT_THAT(r.out, HasSubstr("wasted 2"));
  EXPECT_THAT(r.out, HasSubstr("steps recorded: 12"));
  EXPECT_THAT(r.out, HasSubstr("clusters:"));
}

TEST_F(TraceCommandTest, MalformedLineReturns2NamingFileAndLine) {
  std::vector<std::string> lines = read_lines(path_);
  ASSERT_GE(lines.size(), 4u);
  lines[2] = "{\"type\": \"step\", \"k\": ";  // line 3 cut short
  const std::string broken = dir_.file("broken.jsonl");
  {
    std::ofstream out(broken);
    for (const std::string& l : lines) out << l << "\n";
  }
  for (const bool summary : {false, true}) {
    TraceCommand cmd;
    cmd.file = broken;
    cmd.summary = summary;
    const Ran r = trace(cmd);
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr(broken + ":3:"));
  }
  // A JSON value that is not an event.
  lines[2] = "[1, 2, 3]";
  {
    std::ofstream out(broken);
    for (const std::string& l : lines) out << l << "\n";
  }
  TraceCommand cmd;
  cmd.file = broken;
  const Ran r = trace(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr(broken + ":3:"));
}

TEST(TraceCommand, MissingFileReturns2) {
  TraceCommand cmd;
  cmd.file = (fs::temp_directory_path() / "jamsim-no-such-trace.jsonl").string();
  const Ran r = trace(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr(cmd.file));
}

}  // namespace
}  // namespace jamsim
