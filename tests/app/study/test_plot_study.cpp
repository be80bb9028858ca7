// tools/plot_study.py draws a study's results file, one this test writes itself, as a heatmap over
// two axes and as a line over one: every cell annotated with its value and run count, the theory's
// marks in place, the same bytes from run to run, and bad input refused with exit status 2. Python
// is run the way users run it, /usr/bin/python3; the tests skip (saying why) only when that
// interpreter lacks pandas or matplotlib.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>

namespace jamsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kRoot = JAMSIM_SOURCE_DIR;
const char* const kPython = "/usr/bin/python3";

// Appended piece by piece: `"'" + p.string() + "'"` trips GCC 12's false -Wrestrict (GCC bug
// 105329).
std::string quoted(const fs::path& p) {
  std::string text(1, '\'');
  text += p.string();
  text += '\'';
  return text;
}

// Exit status of a shell command (-1 when it did not exit normally).
int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

bool have_libraries() {
  return fs::exists(kPython) &&
         run(std::string(kPython) + " -c 'import pandas, matplotlib' >/dev/null 2>&1") == 0;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A study of attacker.period x defender.period x attacker.horizon, 3 replications each, a random
// network.x0 (a JSON list, quoted), with: point (3, 4) invalid in every run; one failed run at
// (2, 2); an inconsistent verdict at (2, 1); condition (a) for attacker period 1; condition (b)
// only at (1, 4); consensus in replications 0 and 1 at attacker period 1 and nowhere else.
// wasted_D is 10 T^A + T^D + replication, so a cell's mean is 10 T^A + T^D + 1.
std::string study_results() {
  std::ostringstream out;
  out << "run,replication,seed,attacker.period,defender.period,attacker.horizon,network.x0,status,"
         "error,steps,clusters,state_groups,consensus_step,z_final,spent_A,spent_D,wasted_D,"
         "utility_A,decisions_A,decisions_D,nodes_A,nodes_D,condition_a,condition_b,"
         "predicted_clusters_max,verdict\n";
  int id = 0;
  for (const int ta : {1, 2, 3})
    for (const int td : {1, 2, 4})
      for (const int h : {3, 4})
        for (int rep = 0; rep < 3; ++rep, ++id) {
          out << id << ',' << rep << ',' << 7000 + id << ',' << ta << ',' << td << ',' << h
              << ",\"[" << rep << ", " << ta << ", " << td << "]\",";
          if (ta == 3 && td == 4) {
            out << "invalid,\"attacker.period: 3 exceeds the horizon\"" << std::string(17, ',')
                << '\n';
            continue;
          }
          if (ta == 2 && td == 2 && h == 3 && rep == 2) {
            out << "failed,planner node limit" << std::string(17, ',') << '\n';
            continue;
          }
          const bool consensus = ta == 1 && rep < 2;
          out << "ok,,300," << (consensus ? 1 : 2) << ',' << (consensus ? 1 : 2) << ','
              << (consensus ? "40" : "") << ",0.5,9,11," << 10 * ta + td + rep << ",2.5,100,75,"
              << "4000,3000," << (ta == 1 ? "true" : "false") << ','
              << (ta == 1 && td == 4 ? "true" : "false") << ',' << (ta == 1 ? "2" : "") << ','
              << (ta == 2 && td == 1 && rep == 0 ? "inconsistent" : "consistent") << '\n';
        }
  return out.str();
}

// Runs the script on `results` with `arguments`; its stderr goes to *errors.
int plot(const fs::path& results, const std::string& arguments, std::string* errors = nullptr) {
  const fs::path log = results.parent_path() / "plot.err";
  const int status = run(std::string(kPython) + " " + quoted(kRoot / "tools" / "plot_study.py") +
                         " " + quoted(results) + " " + arguments + " >/dev/null 2>" + quoted(log));
  if (errors != nullptr) *errors = slurp(log);
  return status;
}

const char* const kHeatmap =
    "--x attacker.period --y defender.period --metric wasted_D --name heat --out ";
const char* const kLine = "--x attacker.period --metric wasted_D --name line --out ";

const char* const kConditionB =
    "--x attacker.period --y defender.period --metric wasted_D --condition b --name heat --out ";
const char* const kFrac = "--x attacker.period --agg frac-consensus --name frac --out ";

// Each figure is drawn at most once per process (importing matplotlib takes seconds), when a test
// first asks for it.
class PlotStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("jamsim-plot-study-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    results_ = dir_ / "grid.results.csv";
    std::ofstream(results_) << study_results();
  }
  static void TearDownTestSuite() {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  void SetUp() override {
    static const bool usable = have_libraries();
    if (!usable)
      GTEST_SKIP() << kPython
                   << " cannot import pandas and matplotlib (Debian: apt install python3-pandas "
                      "python3-matplotlib)";
  }

  // The SVG of the figure `arguments` draw into dir_/out, after checking that it and its PNG
  // were written whole.
  static std::string figure(const std::string& out, const std::string& stem,
                            const std::string& arguments) {
    const fs::path png = dir_ / out / (stem + ".png");
    const fs::path svg = dir_ / out / (stem + ".svg");
    if (!fs::exists(svg)) {
      std::string errors;
      EXPECT_EQ(plot(results_, arguments + quoted(dir_ / out), &errors), 0) << errors;
    }
    EXPECT_TRUE(fs::exists(png)) << png;
    EXPECT_TRUE(fs::exists(svg)) << svg;
    EXPECT_EQ(slurp(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_FALSE(fs::exists(dir_ / out / (stem + ".png.partial")));
    return slurp(svg);
  }

  static fs::path dir_;
  static fs::path results_;
};

fs::path PlotStudy::dir_;
fs::path PlotStudy::results_;

TEST_F(PlotStudy, HeatmapAnnotatesEachCellWithItsValueAndRunCount) {
  const std::string svg = figure("first", "heat", kHeatmap);
  EXPECT_THAT(svg, HasSubstr(">12<"));    // (1, 1): 6 runs of 11, 12, 13
  EXPECT_THAT(svg, HasSubstr(">n=6<"));   // 2 horizons x 3 replications
  EXPECT_THAT(svg, HasSubstr(">22.8<"));  // (2, 2): the failed run's value left out
  EXPECT_THAT(svg, HasSubstr(">n=5<"));
  EXPECT_THAT(svg, HasSubstr(">+1 failed<"));
  // The title names what a cell aggregates over (wrapped to the figure's width).
  EXPECT_THAT(svg, HasSubstr("mean of wasted_D, over 3 replications, attacker.horizon (2"));
  EXPECT_THAT(svg, HasSubstr("random network.x0"));
  EXPECT_THAT(svg, HasSubstr("54 runs: 47 ok, 6 invalid, 1 failed"));
}

TEST_F(PlotStudy, HeatmapMarksConditionInconsistentAndInvalidCells) {
  const std::string svg = figure("first", "heat", kHeatmap);
  // Cells are numbered by the sorted axis values: (i, j) = (T^A index, T^D index).
  for (const char* cell : {"condition-a-0-0", "condition-a-0-1", "condition-a-0-2"})
    EXPECT_THAT(svg, HasSubstr(std::string("id=\"") + cell + "\"")) << cell;
  EXPECT_THAT(svg, Not(HasSubstr("id=\"condition-a-1-")));
  EXPECT_THAT(svg, HasSubstr("id=\"inconsistent-1-0-0\""));
  EXPECT_THAT(svg, Not(HasSubstr("id=\"inconsistent-0-")));
  EXPECT_THAT(svg, HasSubstr(">!<"));
  EXPECT_THAT(svg, HasSubstr("id=\"cell-2-2-invalid\""));
  EXPECT_THAT(svg, HasSubstr(">invalid<"));
  EXPECT_THAT(svg, Not(HasSubstr("id=\"cell-2-1-invalid\"")));

  const std::string b = figure("b", "heat", kConditionB);
  EXPECT_THAT(b, HasSubstr("id=\"condition-b-0-2\""));
  EXPECT_THAT(b, Not(HasSubstr("id=\"condition-b-0-0\"")));
  EXPECT_THAT(b, Not(HasSubstr("id=\"condition-a-")));
}

TEST_F(PlotStudy, LinePlotShowsTheSpreadOverReplicationsAndTheMarks) {
  const std::string svg = figure("first", "line", kLine);
  EXPECT_THAT(svg, HasSubstr("min-max over the runs"));
  EXPECT_THAT(svg, HasSubstr(">n=18<"));  // attacker period 1: 3 x 2 x 3 ok runs
  EXPECT_THAT(svg, HasSubstr(">n=17<"));  // period 2: one failed
  EXPECT_THAT(svg, HasSubstr(">+1 failed<"));
  EXPECT_THAT(svg, HasSubstr(">+6 invalid<"));
  EXPECT_THAT(svg, HasSubstr(">13.3<"));  // period 1: the mean of 10 + T^D + replication
  EXPECT_THAT(svg, HasSubstr("id=\"condition-a-0\""));
  EXPECT_THAT(svg, HasSubstr("id=\"inconsistent-1-0\""));
  EXPECT_THAT(svg, HasSubstr("defender.period (3 values)"));
}

TEST_F(PlotStudy, FracConsensusIsTheShareOfOkRunsWithAConsensusStep) {
  const std::string svg = figure("f", "frac", kFrac);
  EXPECT_THAT(svg, HasSubstr(">0.67<"));  // 12 of the 18 ok runs at attacker period 1
  EXPECT_THAT(svg, HasSubstr(">0.00<"));
  EXPECT_THAT(svg, HasSubstr("fraction of ok runs reaching consensus"));
}

TEST_F(PlotStudy, FiguresAreByteIdenticalFromRunToRun) {
  for (const auto& [stem, arguments] : {std::pair{"heat", kHeatmap}, std::pair{"line", kLine}}) {
    SCOPED_TRACE(stem);
    EXPECT_TRUE(figure("first", stem, arguments) == figure("second", stem, arguments));
    for (const char* kind : {".png", ".svg"}) {
      const std::string first = slurp(dir_ / "first" / (std::string(stem) + kind));
      EXPECT_GT(first.size(), 5u * 1024u);
      EXPECT_TRUE(first == slurp(dir_ / "second" / (std::string(stem) + kind))) << kind;
    }
  }
}

class PlotStudyInput : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kPython)) GTEST_SKIP() << "no " << kPython;
    dir_ = fs::temp_directory_path() / ("jamsim-plot-study-input-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(PlotStudyInput, BadResultsAreRefusedNamingTheFileAndColumn) {
  const fs::path results = dir_ / "grid.results.csv";
  std::ofstream(results) << study_results();
  const fs::path out = dir_ / "out";
  std::string errors;
  EXPECT_EQ(plot(dir_ / "missing.csv", kHeatmap + quoted(out), &errors), 2);
  EXPECT_THAT(errors, HasSubstr("missing.csv: cannot read file"));

  const fs::path empty = dir_ / "empty.csv";
  std::ofstream{empty};
  EXPECT_EQ(plot(empty, kHeatmap + quoted(out), &errors), 2);
  EXPECT_THAT(errors, HasSubstr("empty.csv: empty results file"));

  const std::string text = study_results();
  const std::string header = text.substr(0, text.find('\n') + 1);
  const fs::path bare = dir_ / "bare.csv";
  std::ofstream(bare) << header;
  EXPECT_EQ(plot(bare, kHeatmap + quoted(out), &errors), 2);
  EXPECT_THAT(errors, HasSubstr("bare.csv: no runs"));

  EXPECT_EQ(plot(results, kHeatmap + quoted(out) + " --metric energy", &errors), 2);
  EXPECT_THAT(errors, HasSubstr("unknown metric 'energy'"));

  EXPECT_EQ(plot(results,
                 "--x attacker.offset --y defender.period --metric wasted_D --out " + quoted(out),
                 &errors),
            2);
  EXPECT_THAT(errors, HasSubstr("grid.results.csv: no column 'attacker.offset' for --x"));

  // A study whose metrics leave wasted_D out (another column in its place, taken for an axis).
  std::string renamed = text;
  renamed.replace(renamed.find(",wasted_D,"), 10, ",wasted_E,");
  const fs::path narrow = dir_ / "narrow.csv";
  std::ofstream(narrow) << renamed;
  EXPECT_EQ(plot(narrow, kHeatmap + quoted(out), &errors), 2);
  EXPECT_THAT(errors, HasSubstr("narrow.csv: no column 'wasted_D'"));

  const fs::path status = dir_ / "status.csv";
  std::string wrong = text;
  wrong.replace(wrong.find(",ok,"), 4, ",done,");
  std::ofstream(status) << wrong;
  EXPECT_EQ(plot(status, kHeatmap + quoted(out), &errors), 2);
  EXPECT_THAT(errors, HasSubstr("status.csv:2: column 'status': 'done'"));

  // A manifest beside the results names the axes; one the header lacks is bad input.
  std::ofstream(dir_ / "grid.results.csv.json")
      << R"({"axes": ["attacker.period", "attacker.offset"], "random": ["network.x0"]})";
  EXPECT_EQ(plot(results, kHeatmap + quoted(out), &errors), 2);
  EXPECT_THAT(errors, HasSubstr("grid.results.csv: no column 'attacker.offset', which "));
  EXPECT_THAT(errors, HasSubstr("grid.results.csv.json lists"));

  EXPECT_FALSE(fs::exists(out));  // nothing written on bad input
}

}  // namespace
}  // namespace jamsim
