// tools/plot_trace.py renders every figure of a trace this test writes itself, as non-trivial
// PNG and SVG files, and refuses bad input with exit status 2. Python is run the way users run it,
// /usr/bin/python3; the tests skip (saying why) only when that interpreter lacks matplotlib.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/run/simulation.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/line_writer.hpp"
#include "support/param_names.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kRoot = JAMSIM_SOURCE_DIR;
const char* const kPython = "/usr/bin/python3";
const char* const kFigures[] = {"states", "energy", "timeline", "clusters"};

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// Exit status of a shell command (-1 when it did not exit normally).
int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

bool have_matplotlib() {
  return fs::exists(kPython) &&
         run(std::string(kPython) + " -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class PlotTrace : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!have_matplotlib())
      GTEST_SKIP() << kPython
                   << " cannot import matplotlib (Debian: apt install python3-matplotlib)";
    std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    for (char& c : test)
      if (c == '/') c = '_';
    dir_ = fs::temp_directory_path() / ("jamsim-plots-" + std::to_string(::getpid()) + "-" + test);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Runs a shipped scenario for `steps` steps into a trace file, as `jamsim run` would.
  fs::path write_trace(const std::string& name, Step steps) {
    const Scenario s = load_scenario((kRoot / "scenarios" / (name + ".yaml")).string());
    const fs::path trace = dir_ / (name + ".trace.jsonl");
    FileLineWriter writer(trace.string());
    RunOptions options;
    options.steps = steps;
    options.command = "test_plots";
    run_simulation(s, options, &writer, nullptr);
    return trace;
  }

  int plot(const fs::path& trace, const fs::path& out, std::string* errors = nullptr) {
    const fs::path log = dir_ / "plot.err";
    const int status =
        run(std::string(kPython) + " " + quoted(kRoot / "tools" / "plot_trace.py") + " " +
            quoted(trace) + " --out " + quoted(out) + " >/dev/null 2>" + quoted(log));
    if (errors != nullptr) *errors = slurp(log);
    return status;
  }

  fs::path dir_;
};

TEST_P(PlotTrace, WritesEveryFigure) {
  // Case 1 cut to 30 steps keeps the test quick; scripted-waste (12 steps) shows wasted recovery.
  const std::string& name = GetParam();
  const fs::path trace = write_trace(name, name == "paper-case-1" ? 30 : 12);
  const fs::path out = dir_ / "figures";
  std::string errors;
  ASSERT_EQ(plot(trace, out, &errors), 0) << errors;
  for (const char* figure : kFigures) {
    SCOPED_TRACE(figure);
    const fs::path png = out / (std::string(figure) + ".png");
    const fs::path svg = out / (std::string(figure) + ".svg");
    ASSERT_TRUE(fs::exists(png));
    ASSERT_TRUE(fs::exists(svg));
    EXPECT_GT(fs::file_size(png), 5u * 1024u);
    EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string text = slurp(svg);
    EXPECT_GT(text.size(), 5u * 1024u);
    EXPECT_THAT(text, HasSubstr("<svg"));
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, PlotTrace, ::testing::Values("paper-case-1", "scripted-waste"),
                         test::ParamName());

class PlotTraceInput : public PlotTrace {};

TEST_F(PlotTraceInput, RefusesBadTraces) {
  std::string errors;
  EXPECT_EQ(plot(dir_ / "missing.jsonl", dir_ / "out", &errors), 2);
  EXPECT_THAT(errors, HasSubstr("cannot read file"));

  const fs::path junk = dir_ / "junk.jsonl";
  std::ofstream(junk) << "{\"type\": \"header\"\n";
  EXPECT_EQ(plot(junk, dir_ / "out", &errors), 2);
  EXPECT_THAT(errors, HasSubstr("junk.jsonl:1"));

  const fs::path empty = dir_ / "empty.jsonl";
  std::ofstream(empty) << "{\"type\": \"header\", \"k\": 0, \"agents\": 2, \"edges\": [[0, 1]]}\n";
  EXPECT_EQ(plot(empty, dir_ / "out", &errors), 2);
  EXPECT_THAT(errors, HasSubstr("no step records"));
}

}  // namespace
}  // namespace jamsim
