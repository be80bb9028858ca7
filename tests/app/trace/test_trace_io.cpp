// Reading and writing a trace as files: every bad line is refused alike by `jamsim trace` and
// `jamsim analyze --trace` (exit 2, file:line and the field), nothing crashes them or takes
// unbounded memory, a trace cut short by a kill is summarised with a warning, a failed write is
// never success, and no output may overwrite the scenario or another output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include "app/analyze/analyze.hpp"
#include "app/cli/commands.hpp"
#include "app/run/simulation.hpp"
#include "app/scenario/scenario.hpp"
#include "players/search/rolling_horizon.hpp"
#include "support/commands.hpp"
#include "support/run.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScenarios = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/";
const std::string kWaste = kScenarios + "scripted-waste.yaml";

using test::Ran;
using test::run;
using test::TempDir;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

Ran trace(const std::string& file, bool summary) {
  TraceCommand cmd;
  cmd.file = file;
  cmd.summary = summary;
  return test::trace(cmd);
}

Ran analyze(const std::string& scenario, const std::string& file) {
  AnalyzeCommand cmd;
  cmd.scenario = scenario;
  cmd.trace = file;
  cmd.json = true;
  return test::analyze(cmd);
}

// The three ways a trace is read: filtered, summarised, analysed against its scenario.
std::vector<Ran> every_reader(const std::string& file, const std::string& scenario = kWaste) {
  return {trace(file, false), trace(file, true), analyze(scenario, file)};
}

// A trace of scripted-waste.yaml, as lines.
std::vector<std::string> waste_trace_lines(const TempDir& dir) {
  RunCommand cmd;
  cmd.scenario = kWaste;
  cmd.trace = dir.file("waste.trace.jsonl");
  cmd.verbosity = -1;
  EXPECT_EQ(run(cmd).status, kExitOk);
  return lines_of(read_file(cmd.trace));
}

// The index of the first line of a type, from a trace's lines.
std::size_t first_of(const std::vector<std::string>& lines, const std::string& type) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (Json::parse(lines[i])["type"] == type) return i;
  ADD_FAILURE() << "no " << type << " line";
  return 0;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << text;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// ----- bad lines

TEST(TraceReading, TraceNumbersOutOfRangeAreBadInputWithTheirLine) {
  TempDir dir;
  const std::vector<std::string> lines = waste_trace_lines(dir);
  const std::size_t jam = first_of(lines, "jam");
  const std::size_t step = first_of(lines, "step");
  struct Case {
    std::size_t index;
    std::string from, to, field;
  };
  const std::vector<Case> cases{
      {jam, "\"power\":1.0", "\"power\":1e400", "power"},
      {step, "\"z\":", "\"z\":-1e400,\"zz\":", "z"},
      {step, "\"k\":0", "\"k\":99999999999999999999", "k"},
      {jam, "\"edge\":1", "\"edge\":18446744073709551615", "edge"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> edited = lines;
    edited[c.index] = replaced(edited[c.index], c.from, c.to);
    const std::string file = write_file(dir.file("bad.jsonl"), joined(edited));
    const std::string where = file + ":" + std::to_string(c.index + 1) + ": " + c.field + ": ";
    for (const Ran& r : every_reader(file)) {
      EXPECT_EQ(r.status, kExitBadInput) << c.to << "\n" << r.err;
      EXPECT_THAT(r.err, HasSubstr(where)) << c.to;
    }
  }
}

TEST(TraceReading, TraceFieldsOfTheWrongTypeAreBadInputInEveryCommand) {
  TempDir dir;
  const std::vector<std::string> lines = waste_trace_lines(dir);
  const std::size_t decision = first_of(lines, "decision");
  const std::size_t step = first_of(lines, "step");
  struct Case {
    std::size_t index;
    std::string from, to, field;
  };
  const std::vector<Case> cases{
      {decision, "\"player\":\"attacker\"", "\"player\":5", "player"},
      {decision, "\"player\":\"attacker\"", "\"player\":\"attacker\",\"nodes\":\"x\"", "nodes"},
      {step, "\"spent_A\":", "\"spent_A\":\"1\",\"was\":", "spent_A"},
      {step, "\"active\":[", "\"active\":[0.5,", "active"},
      {0, "\"agents\":3", "\"agents\":[3]", "agents"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> edited = lines;
    edited[c.index] = replaced(edited[c.index], c.from, c.to);
    const std::string file = write_file(dir.file("bad.jsonl"), joined(edited));
    const std::vector<Ran> ran = every_reader(file);
    for (const Ran& r : ran) {
      EXPECT_EQ(r.status, kExitBadInput) << c.to << "\n" << r.err;
      EXPECT_THAT(r.err, HasSubstr(file + ":" + std::to_string(c.index + 1) + ": " + c.field))
          << c.to;
      // The same words from every command: one reader checks the line.
      EXPECT_EQ(r.err, ran.front().err) << c.to;
    }
  }
}

TEST(TraceReading, DeeplyNestedTraceValueIsRefusedNotACrash) {
  TempDir dir;
  std::vector<std::string> lines = waste_trace_lines(dir);
  constexpr std::size_t kDepth = 1'000'000;
  lines[0] = replaced(lines[0], "\"x0\":[1.0,2.0,4.0]",
                      "\"x0\":" + std::string(kDepth, '[') + std::string(kDepth, ']'));
  const std::string file = write_file(dir.file("deep.jsonl"), joined(lines));
  for (const Ran& r : every_reader(file)) {
    EXPECT_EQ(r.status, kExitBadInput) << r.err;
    EXPECT_THAT(r.err, HasSubstr(file + ":1: x0: values nest deeper than"));
  }
  // Brackets inside a string (a command line, say) are not nesting.
  lines = waste_trace_lines(dir);
  lines[0] = replaced(lines[0], "\"command\":\"", "\"command\":\"\\\"" + std::string(100, '['));
  write_file(file, joined(lines));
  for (const Ran& r : every_reader(file)) EXPECT_EQ(r.status, kExitOk) << r.err;
}

TEST(TraceReading, OverlongLineIsRefusedBeforeItIsRead) {
  TempDir dir;
  std::vector<std::string> lines = waste_trace_lines(dir);
  lines.insert(lines.begin() + 1,
               "{\"type\":\"note\",\"text\":\"" + std::string(std::size_t{9} << 20, 'a') + "\"}");
  const std::string file = write_file(dir.file("long.jsonl"), joined(lines));
  for (const Ran& r : every_reader(file)) {
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr(file + ":2: the line is longer than 8 MiB"));
  }
}

TEST(TraceReading, NonTraceFilesAreRefused) {
  TempDir dir;
  const std::vector<std::string> files{dir.path(), "/dev/null",
                                       write_file(dir.file("empty.jsonl"), ""),
                                       write_file(dir.file("blank.jsonl"), "\n\n"), kWaste};
  for (const std::string& file : files)
    for (const Ran& r : every_reader(file)) {
      EXPECT_EQ(r.status, kExitBadInput) << file;
      EXPECT_THAT(r.err, HasSubstr(file + ":")) << file;
      EXPECT_THAT(r.err, HasSubstr("not a jamsim trace")) << file << ": " << r.err;
      EXPECT_EQ(r.out, "") << file;
    }
}

TEST(TraceReading, NewerTraceFormatIsRefused) {
  TempDir dir;
  std::vector<std::string> lines = waste_trace_lines(dir);
  lines[0] = replaced(lines[0], "{\"type\":\"header\",", "{\"type\":\"header\",\"format\":2,");
  const std::string file = write_file(dir.file("newer.jsonl"), joined(lines));
  for (const Ran& r : every_reader(file)) {
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr(file + ":1: format: the trace is in format 2, newer than"));
  }
  // Format 1, said or not, is what this jamsim writes.
  lines[0] = replaced(lines[0], "\"format\":2,", "\"format\":1,");
  write_file(file, joined(lines));
  for (const Ran& r : every_reader(file)) EXPECT_EQ(r.status, kExitOk) << r.err;
}

// ----- traces a run did not finish

TEST(TraceReading, IncompleteTraceIsSummarisedWithAWarning) {
  TempDir dir;
  std::vector<std::string> lines = waste_trace_lines(dir);
  // Cut after the step record of k = 4.
  std::size_t last = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Json j = Json::parse(lines[i]);
    if (j["type"] == "step" && j["k"] == 4) last = i;
  }
  lines.resize(last + 1);
  const std::string file = write_file(dir.file("cut.jsonl"), joined(lines));
  const std::string warning = file + ": warning: the trace is incomplete (no summary line): it " +
                              "ends at line " + std::to_string(last + 1) + ", after step 4";
  for (const Ran& r : every_reader(file)) {
    EXPECT_EQ(r.status, kExitOk) << r.err;
    EXPECT_THAT(r.err, HasSubstr(warning));
  }
  const Ran summary = trace(file, true);
  EXPECT_THAT(summary.out, HasSubstr("steps recorded: 5"));
  EXPECT_THAT(summary.out, HasSubstr("no summary event: the run did not finish"));
  EXPECT_THAT(analyze(kWaste, file).out, HasSubstr("\"steps\""));
}

TEST(TraceReading, TornLastLineIsReportedWithItsLineAndTheRestSummarised) {
  TempDir dir;
  std::vector<std::string> lines = waste_trace_lines(dir);
  lines.resize(first_of(lines, "summary"));
  std::string text = joined(lines);
  text.resize(text.size() - 20);  // the last step record loses its end and its newline
  const std::string file = write_file(dir.file("torn.jsonl"), text);
  for (const Ran& r : every_reader(file)) {
    EXPECT_EQ(r.status, kExitOk) << r.err;
    EXPECT_THAT(
        r.err, HasSubstr(file + ": warning: line " + std::to_string(lines.size()) + " is cut off"));
    EXPECT_THAT(r.err, HasSubstr("incomplete"));
  }
  EXPECT_THAT(trace(file, true).out, HasSubstr("steps recorded: 11"));
  // The same cut with its newline is not what a kill leaves: bad input.
  write_file(file, text + "\n");
  for (const Ran& r : every_reader(file)) {
    EXPECT_EQ(r.status, kExitBadInput);
    EXPECT_THAT(r.err, HasSubstr(file + ":" + std::to_string(lines.size()) + ": "));
  }
}

// Runs scripted-waste for `steps` steps in a child process writing `trace_path`, and kills it
// with SIGKILL once `delay` has passed and the trace holds `bytes` (or when the run ends). True
// when the kill came before the run ended.
bool kill_a_run(const std::string& trace_path, Step steps, std::chrono::microseconds delay,
                std::uintmax_t bytes) {
  const pid_t child = fork();
  if (child == 0) {
    RunCommand cmd;
    cmd.scenario = kWaste;
    cmd.trace = trace_path;
    cmd.steps = steps;
    cmd.verbosity = -1;
    std::ostringstream out, err;
    _exit(run_command(cmd, out, err));
  }
  std::this_thread::sleep_for(delay);
  int status = 0;
  std::error_code ec;
  while (bytes > 0 && waitpid(child, &status, WNOHANG) == 0) {
    if (fs::exists(trace_path, ec) && fs::file_size(trace_path, ec) >= bytes) break;
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  return WIFSIGNALED(status);
}

// Every line of a killed run's trace is whole, and both readers summarise it. Linux may stop a
// write(2) that crosses a page boundary when the writer is killed, so the text after the last
// newline may be the start of one more line: the readers must name it.
void expect_readable_after_a_kill(const std::string& file, bool killed, int& killed_mid_run) {
  if (!fs::exists(file)) return;  // killed before it was opened
  const std::string text = read_file(file);
  const std::size_t end = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  const std::vector<std::string> whole = lines_of(text.substr(0, end));
  for (const std::string& line : whole) {
    const Json j = Json::parse(line, nullptr, /*allow_exceptions=*/false);
    EXPECT_TRUE(j.is_object()) << line;
  }
  const Ran summary = trace(file, true);
  if (whole.empty()) {
    EXPECT_EQ(summary.status, kExitBadInput);
    EXPECT_THAT(summary.err, HasSubstr("not a jamsim trace"));
    return;
  }
  EXPECT_EQ(summary.status, kExitOk) << summary.err;
  EXPECT_EQ(analyze(kWaste, file).status, kExitOk);
  if (end < text.size()) {
    EXPECT_THAT(summary.err,
                HasSubstr("warning: line " + std::to_string(whole.size() + 1) + " is cut off"));
  }
  if (text.find("\"type\":\"summary\"") != std::string::npos) return;
  EXPECT_TRUE(killed);
  EXPECT_THAT(summary.err, HasSubstr("warning: the trace is incomplete"));
  ++killed_mid_run;
}

TEST(TraceWriting, KilledRunLeavesOnlyCompleteLines) {
  TempDir dir;
  std::mt19937 random(20261217);
  // 2000 steps write about 1 MB. The first kills come after a short time (before the trace
  // exists, or in its header), the others once the trace has grown to a random size.
  std::uniform_int_distribution<int> delay_us(0, 3000);
  std::uniform_int_distribution<std::uintmax_t> size(1, 950'000);
  int killed_mid_run = 0;
  for (int i = 0; i < 8; ++i) {
    const std::string file = dir.file("killed-" + std::to_string(i) + ".jsonl");
    const auto delay = std::chrono::microseconds(i < 2 ? delay_us(random) : 0);
    const std::uintmax_t bytes = i < 2 ? 0 : size(random);
    SCOPED_TRACE("killed after " + std::to_string(delay.count()) + " us, at " +
                 std::to_string(bytes) + " bytes");
    const bool killed = kill_a_run(file, 2000, delay, bytes);
    expect_readable_after_a_kill(file, killed, killed_mid_run);
  }
  EXPECT_GT(killed_mid_run, 0) << "no kill landed in mid-run: the test proves nothing";
}

// ----- writing

TEST(TraceWriting, WriteFailureIsNeverSuccess) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TempDir dir;
  RunCommand cmd;
  cmd.scenario = kWaste;
  cmd.trace = "/dev/full";
  Ran r = run(cmd);
  EXPECT_EQ(r.status, kExitInternal);
  EXPECT_THAT(r.err, HasSubstr("/dev/full: cannot write: No space left on device"));
  EXPECT_THAT(r.out, Not(HasSubstr("trace:")));

  cmd.trace = dir.file("t.jsonl");
  cmd.series = "/dev/full";
  r = run(cmd);
  EXPECT_EQ(r.status, kExitInternal);
  EXPECT_THAT(r.err, HasSubstr("/dev/full: cannot write"));

  cmd.series.clear();
  cmd.trace = "/proc/self/mem";
  r = run(cmd);
  EXPECT_EQ(r.status, kExitInternal);
  EXPECT_THAT(r.err, HasSubstr("/proc/self/mem: cannot write"));
}

// A stream whose every write fails, like standard output on a full disk.
class FullBuffer final : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

TEST(TraceWriting, StandardOutputThatCannotBeWrittenIsNeverSuccess) {
  TempDir dir;
  RunCommand cmd;
  cmd.scenario = kWaste;
  cmd.trace = dir.file("t.jsonl");
  FullBuffer full;
  std::ostream out(&full);
  std::ostringstream err;
  EXPECT_EQ(run_command(cmd, out, err), kExitInternal);
  EXPECT_THAT(err.str(), HasSubstr("standard output: cannot write"));

  // The trace on standard output, and standard output a full device.
  if (!fs::exists("/dev/full")) return;
  const pid_t child = fork();
  if (child == 0) {
    if (freopen("/dev/full", "w", stdout) == nullptr) _exit(100);
    cmd.trace = "-";
    std::ostringstream child_err;
    _exit(run_command(cmd, std::cout, child_err));
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), kExitInternal);
}

TEST(TraceWriting, OutputThatIsTheInputIsRefused) {
  TempDir dir;
  const std::string scenario = dir.file("s.yaml");
  fs::copy_file(kWaste, scenario);
  const std::string text = read_file(scenario);
  const std::string link = dir.file("link.yaml");
  fs::create_hard_link(scenario, link);
  const std::string other = dir.file("out.jsonl");
  struct Case {
    std::string trace, series, words;
  };
  const std::vector<Case> cases{
      {scenario, "", "--trace " + scenario + ": is the scenario file"},
      {dir.path() + "/./s.yaml", "", "is the scenario file"},
      {link, "", "--trace " + link + ": is the scenario file"},
      {other, scenario, "--series " + scenario + ": is the scenario file"},
  };
  for (const Case& c : cases) {
    RunCommand cmd;
    cmd.scenario = scenario;
    cmd.trace = c.trace;
    cmd.series = c.series;
    const Ran r = run(cmd);
    EXPECT_EQ(r.status, kExitBadInput) << c.trace << " " << c.series;
    EXPECT_THAT(r.err, HasSubstr(c.words));
    EXPECT_EQ(read_file(scenario), text) << "the scenario was written";
    EXPECT_FALSE(fs::exists(other)) << "an output was written before the refusal";
  }
  // Two outputs in one file, new (and spelt two ways) or not.
  RunCommand cmd;
  cmd.scenario = scenario;
  cmd.trace = other;
  cmd.series = dir.path() + "/./out.jsonl";
  Ran r = run(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--series " + cmd.series + ": is the same file as the trace"));
  EXPECT_FALSE(fs::exists(other)) << "the output made for the comparison is left behind";
  write_file(other, "keep");
  cmd.series = other;
  r = run(cmd);
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_THAT(r.err, HasSubstr("--series " + other + ": is the same file as the trace"));
  EXPECT_EQ(read_file(other), "keep");
  // A device may take both.
  cmd.trace = "/dev/null";
  cmd.series = "/dev/null";
  EXPECT_EQ(run(cmd).status, kExitOk);
}

// ----- the summary

TEST(TraceWriting, SummaryAfterNoStepsHasSingletons) {
  // A planner limit at the very first decision, at step 0 (check_runnable is what refuses this
  // before a run; the run itself is called here to stop it before any step completes).
  std::string yaml = read_file(kScenarios + "paper-case-1.yaml");
  yaml += "planner: {node_limit: 1}\n";
  const Scenario s = parse_scenario(yaml, "limited.yaml");
  MemoryLineWriter lines;
  EXPECT_THROW((void)run_simulation(s, RunOptions{}, &lines, nullptr), PlannerLimitError);
  ASSERT_FALSE(lines.lines.empty());
  const Json summary = Json::parse(lines.lines.back());
  ASSERT_EQ(summary["type"], "summary");
  EXPECT_EQ(summary["steps"], 0);
  EXPECT_EQ(summary["clusters"], 3);
  EXPECT_EQ(summary["cluster_members"], Json::parse("[[0],[1],[2]]"));

  // analyze agrees with the recorder on such a trace.
  TempDir dir;
  const std::string scenario = write_file(dir.file("limited.yaml"), yaml);
  const std::string file = write_file(dir.file("limited.jsonl"), joined(lines.lines));
  const Ran r = analyze(scenario, file);
  EXPECT_EQ(r.status, kExitOk) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("INCONSISTENT")));
}

}  // namespace
}  // namespace jamsim
