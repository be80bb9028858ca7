// The study file is read strictly: every rule of docs/studies.md refuses its input with the key
// path, the line and a message that says what is wrong; a good file gives the whole Study.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/study/metric_names.hpp"
#include "app/study/study_file.hpp"

namespace jamsim::study {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Lines 1-2 of most cases below.
const std::string kHead = "name: t\nscenario: s.yaml\n";

TEST(StudyFile, TheIssuesExampleGivesEveryKeyWithItsPlace) {
  const std::string text =
      "name: timing-grid\n"
      "scenario: ../scenarios/paper-case-1.yaml\n"
      "set: {steps: 300}\n"
      "grid:\n"
      "  attacker.period: [1, 2, 3]\n"
      "  defender.period: [1, 2, 3, 4]\n"
      "  defender.horizon: {range: [2, 4]}\n"
      "zip:\n"
      "  attacker.horizon: [3, 4]\n"
      "  attacker.energy.kappa: [1.5, 3.0]\n"
      "replications: 4\n"
      "seed: 2026\n"
      "random:\n"
      "  network.x0: {uniform: [0, 5]}\n"
      "  attacker.offset: {integers: [0, 2]}\n"
      "  defender.cost.recover: {choice: [0.5, 1, 2]}\n"
      "metrics: [wasted_D, clusters]\n";
  const Study s = parse_study(text, "studies/timing-grid.yaml");
  EXPECT_EQ(s.name, "timing-grid");
  EXPECT_EQ(s.scenario, "studies/../scenarios/paper-case-1.yaml");
  EXPECT_EQ(s.scenario_where.origin, "studies/timing-grid.yaml:2:11");
  ASSERT_EQ(s.set.size(), 1u);
  EXPECT_EQ(s.set[0].key, "steps");
  EXPECT_EQ(s.set[0].value.canonical, "300");
  EXPECT_EQ(s.set[0].value.where.origin, "studies/timing-grid.yaml:3:14");
  ASSERT_EQ(s.grid.size(), 3u);
  EXPECT_EQ(s.grid[0].key, "attacker.period");
  EXPECT_EQ(s.grid[0].values[2].canonical, "3");
  EXPECT_EQ(s.grid[0].values[2].where.origin, "studies/timing-grid.yaml:5:27");
  EXPECT_TRUE(s.grid[2].is_range);
  EXPECT_EQ(s.grid[2].size(), 3);
  EXPECT_EQ(s.grid[2].value(2).canonical, "4");
  EXPECT_EQ(s.grid[2].value(2).where.origin, "studies/timing-grid.yaml:7:29");
  ASSERT_EQ(s.zip.size(), 2u);
  EXPECT_EQ(s.zip[1].values[1].canonical, "3");  // 3.0 is written as 3
  EXPECT_EQ(s.replications, 4);
  EXPECT_EQ(s.seed, 2026u);
  ASSERT_EQ(s.random.size(), 3u);
  EXPECT_EQ(s.random[0].kind, Distribution::uniform);
  EXPECT_EQ(s.random[0].lo, 0.0);
  EXPECT_EQ(s.random[0].hi, 5.0);
  EXPECT_EQ(s.random[0].where.origin, "studies/timing-grid.yaml:14:25");
  EXPECT_EQ(s.random[1].kind, Distribution::integers);
  EXPECT_EQ(s.random[1].last, 2);
  EXPECT_EQ(s.random[2].kind, Distribution::choice);
  EXPECT_EQ(s.random[2].choices[0].canonical, "0.5");
  EXPECT_THAT(s.metrics, ElementsAre("clusters", "wasted_D"));  // in the results' column order
  EXPECT_EQ(s.grid_points(), 36);
  EXPECT_EQ(s.zip_points(), 2);
  EXPECT_EQ(s.run_count(), 288);
}

TEST(StudyFile, DefaultsAreOneReplicationSeedZeroAndEveryMetric) {
  const Study s = parse_study(kHead, "t.yaml");
  EXPECT_EQ(s.scenario, "s.yaml");  // a study in the working folder
  EXPECT_EQ(s.replications, 1);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.metrics, metric_names());
  EXPECT_EQ(s.run_count(), 1);
}

TEST(StudyFile, AnAbsoluteScenarioPathIsKept) {
  EXPECT_EQ(parse_study("name: t\nscenario: /abs/s.yaml\n", "dir/t.yaml").scenario, "/abs/s.yaml");
}

TEST(StudyFile, TheSeedTakesEvery64BitValue) {
  EXPECT_EQ(parse_study(kHead + "seed: 18446744073709551615\n", "t.yaml").seed,
            18446744073709551615u);
}

TEST(StudyFile, AZipAxisMayRepeatAValueWhenItsPointsDiffer) {
  const Study s = parse_study(kHead + "zip:\n  a: [1, 1]\n  b: [2, 3]\n", "t.yaml");
  EXPECT_EQ(s.zip_points(), 2);
}

TEST(StudyFile, ARangeWithAStepStopsAtOrBelowTo) {
  const Study s = parse_study(kHead + "grid: {a: {range: [1, 10, 4]}}\n", "t.yaml");
  EXPECT_EQ(s.grid[0].size(), 3);
  EXPECT_EQ(s.grid[0].value(2).canonical, "9");
}

TEST(StudyFile, ARangeOfABillionValuesIsNotMaterialised) {
  const Study s = parse_study(kHead + "grid: {a: {range: [1, 1000000000]}}\n", "t.yaml");
  EXPECT_TRUE(s.grid[0].values.empty());
  EXPECT_EQ(s.run_count(), kMaxRuns);
  EXPECT_EQ(s.grid[0].value(kMaxRuns - 1).canonical, "1000000000");
}

TEST(StudyFile, LoadStudyReadsTheFileAndRefusesAMissingOne) {
  const std::string path = ::testing::TempDir() + "study_file_test.yaml";
  {
    std::ofstream out(path);
    out << kHead << "replications: 3\n";
  }
  EXPECT_EQ(load_study(path).replications, 3);
  std::remove(path.c_str());
  try {
    load_study(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.message(), HasSubstr("cannot read file"));
  }
}

struct ErrorCase {
  std::string name;
  std::string yaml;
  std::string key;
  int line;
  std::string phrase;
};

void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << c.name;
}

std::string nested(int depth) {
  return std::string(static_cast<std::size_t>(depth), '[') + "1" +
         std::string(static_cast<std::size_t>(depth), ']');
}

std::vector<ErrorCase> cases() {
  const std::string g = kHead + "grid:\n";  // axes from line 4
  const std::string r = kHead + "random:\n";
  return {
      {"Empty", "", "", 0, "the study file is empty"},
      {"SyntaxError", kHead + "  bad: 1\n", "", 3, "YAML syntax error"},
      {"TopLevelList", "- name\n", "", 1, "the top level must be a map"},
      {"UnknownTopKey", kHead + "replication: 2\n", "replication", 3,
       "unknown key (did you mean 'replications'?)"},
      {"MissingName", "scenario: s.yaml\n", "name", 1, "required key is missing"},
      {"MissingScenario", "name: t\n", "scenario", 1, "required key is missing"},
      {"NameThatIsNoFileName", "name: a/b\nscenario: s.yaml\n", "name", 1,
       "the name names the results file"},
      {"EmptyScenarioPath", "name: t\nscenario: ''\n", "scenario", 2,
       "expected the path of a scenario file"},
      {"SetNotAMap", kHead + "set: [1]\n", "set", 3, "expected a map of key paths, got a list"},
      {"EmptySection", g, "grid", 3, "expected a map of key paths, got nothing"},
      {"MalformedKeyPath", g + "  attacker..period: [1]\n", "grid.attacker..period", 4,
       "a key path is names"},
      {"DuplicateAxis", g + "  a.b: [1]\n  a.b: [2]\n", "grid.a.b", 5,
       "duplicate key (first given at line 4)"},
      {"EmptyAxis", g + "  attacker.period: []\n", "grid.attacker.period", 4,
       "an axis needs at least one value"},
      {"AxisOfOneScalar", g + "  attacker.period: 3\n", "grid.attacker.period", 4,
       "an axis is a list of values or {range: [from, to]}, got '3'"},
      {"GridValueGivenTwice", g + "  a: [1, 2,\n    1.0]\n", "grid.a[2]", 5,
       "the value 1 is already on this axis (line 4)"},
      {"EmptyRange", g + "  a: {range: [4, 2]}\n", "grid.a.range", 4,
       "the range is empty: from 4 is above to 2"},
      {"RangeStepZero", g + "  a: {range: [1, 4, 0]}\n", "grid.a.range[2]", 4,
       "the step must be > 0, got 0"},
      {"RangeOfOneNumber", g + "  a: {range: [1]}\n", "grid.a.range", 4,
       "expected [from, to] or [from, to, step], got a list of 1 values"},
      {"RangeOfNonIntegers", g + "  a: {range: [1, 2.5]}\n", "grid.a.range[1]", 4,
       "expected an integer, got 2.5"},
      {"RangeMisspelt", g + "  a: {rang: [1, 2]}\n", "grid.a.rang", 4,
       "unknown key (did you mean 'range'?)"},
      {"HugeRange", g + "  a: {range: [0, 2000000000]}\n", "grid.a.range", 4,
       "the range has more than 1000000000 values"},
      {"HugeNegativeRange", g + "  a: {range: [-9223372036854775808, 9223372036854775807]}\n",
       "grid.a.range", 4, "the range has more than 1000000000 values"},
      {"TooManyRuns", g + "  a: {range: [1, 100000]}\n  b: {range: [1, 100000]}\n", "grid.b", 5,
       "the study has more than 1000000000 runs"},
      {"TooManyReplications", kHead + "replications: 4000000000\n", "replications", 3,
       "the study has more than 1000000000 runs"},
      {"ZipAxesOfDifferentLengths", kHead + "zip:\n  a: [1, 2]\n  b: [1, 2, 3]\n", "zip.b", 5,
       "zip axes vary together, so they have one length: b has 3 values, a has 2"},
      {"ZipPointGivenTwice", kHead + "zip:\n  a: [1, 2, 1]\n  b: [5, 6, 5]\n", "zip.a", 4,
       "zip point 2 is the same point as zip point 0"},
      {"KeyInGridAndZip", g + "  a.b: [1]\nzip:\n  a.b: [2]\n", "zip.a.b", 6,
       "the key already varies as a.b (grid, line 4)"},
      {"KeyInGridAndRandom", g + "  a.b: [1]\nrandom:\n  a.b: {integers: [0, 1]}\n", "random.a.b",
       6, "the key already varies as a.b (grid, line 4)"},
      {"KeyWithinAnAxis", g + "  network: [1]\nrandom:\n  network.x0: {uniform: [0, 1]}\n",
       "random.network.x0", 6, "the key lies within network (grid, line 4)"},
      {"KeyHoldingAnAxis", g + "  network.x0: [1]\nzip:\n  network: [2]\n", "zip.network", 6,
       "the key holds network.x0 (grid, line 4)"},
      {"KeyInSetAndGrid", kHead + "set: {a.b: 1}\ngrid:\n  a.b: [2]\n", "grid.a.b", 5,
       "the key is also in set (line 3)"},
      {"ReplicationsZero", kHead + "replications: 0\n", "replications", 3, "must be >= 1, got 0"},
      {"ReplicationsFraction", kHead + "replications: 1.5\n", "replications", 3,
       "expected an integer, got 1.5"},
      {"SeedNegative", kHead + "seed: -1\n", "seed", 3,
       "must be an integer in 0..18446744073709551615, got '-1'"},
      {"SeedAbove64Bits", kHead + "seed: 18446744073709551616\n", "seed", 3,
       "must be an integer in 0..18446744073709551615"},
      {"SeedQuoted", kHead + "seed: '5'\n", "seed", 3,
       "must be an integer in 0..18446744073709551615, got the quoted string \"5\""},
      {"DistributionNotAMap", r + "  a: 3\n", "random.a", 4, "a distribution is {uniform"},
      {"TwoDistributions", r + "  a: {uniform: [0, 1], integers: [0, 1]}\n", "random.a", 4,
       "give one distribution: uniform, integers or choice (got 2)"},
      {"UnknownDistribution", r + "  a: {normal: [0, 1]}\n", "random.a.normal", 4,
       "unknown key (expected one of: uniform, integers, choice)"},
      {"UniformLoNotBelowHi", r + "  a: {uniform: [5, 5]}\n", "random.a.uniform", 4,
       "lo must be below hi, got [5, 5]"},
      {"IntegersLoAboveHi", r + "  a: {integers: [3, 1]}\n", "random.a.integers", 4,
       "lo must be below hi, got [3, 1]"},
      {"UniformOfThreeNumbers", r + "  a: {uniform: [0, 1, 2]}\n", "random.a.uniform", 4,
       "expected [lo, hi], got a list of 3 values"},
      {"UniformOfInfiniteWidth", r + "  a: {uniform: [-1e308, 1e308]}\n", "random.a.uniform", 4,
       "hi - lo must be a finite number"},
      {"IntegersOfFractions", r + "  a: {integers: [0, 1.5]}\n", "random.a.integers[1]", 4,
       "expected an integer, got 1.5"},
      {"EmptyChoice", r + "  a: {choice: []}\n", "random.a.choice", 4,
       "choice needs at least one value"},
      {"UnknownMetric", kHead + "metrics: [cluster]\n", "metrics[0]", 3,
       "(did you mean 'clusters'?)"},
      {"MetricTwice", kHead + "metrics: [steps, steps]\n", "metrics[1]", 3,
       "the metric steps is already listed (line 3)"},
      {"NoMetrics", kHead + "metrics: []\n", "metrics", 3, "name at least one metric"},
      {"InfiniteValue", g + "  a: [.inf]\n", "grid.a[0]", 4, "must be a finite number"},
      {"NumberOutOfRange", g + "  a: [1e999]\n", "grid.a[0]", 4, "is out of range"},
      {"TaggedValue", g + "  a: [!!str 3]\n", "grid.a[0]", 4, "explicit YAML tags"},
      {"DeeplyNestedValue", g + "  a: [" + nested(40) + "]\n", "", 4,
       "nested more than 32 levels deep"},
      {"SelfReferringAlias", g + "  a: [&x [*x]]\n", "", 4, "nested more than 32 levels deep"},
      {"DuplicateKeyInAValue", g + "  a: [{p: 1, p: 2}]\n", "grid.a[0].p", 4, "duplicate key"},
      {"NonUtf8Value", g + "  a: [\"\xff\"]\n", "grid.a[0]", 4, "is not valid UTF-8"},
      {"TooLarge", kHead + "# " + std::string(1 << 20, 'x') + "\n", "", 0,
       "the file is larger than the 1048576 bytes"},
  };
}

class StudyErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(StudyErrors, ReportsKeyLineAndMessage) {
  const ErrorCase& c = GetParam();
  try {
    parse_study(c.yaml, "study.yaml");
    FAIL() << "no error for " << c.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "study.yaml");
    if (c.name != "DeeplyNestedValue" && c.name != "SelfReferringAlias") {
      EXPECT_EQ(e.key(), c.key);
    }
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(c.phrase)) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, StudyErrors, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<ErrorCase>& p) { return p.param.name; });

}  // namespace
}  // namespace jamsim::study
