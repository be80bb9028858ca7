#include "app/study/results_layout.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace jamsim::study {
namespace {

ResultsLayout layout() {
  return {{"attacker.period", "attacker.strategy"}, {"network.x0"}, {"clusters", "z_final"}, false};
}

RunPoint point() {
  RunPoint p;
  p.id = 7;
  p.replication = 1;
  p.seed = 42;
  p.axes = {{"attacker.period", "2"}, {"attacker.strategy", "\"greedy\""}};
  p.drawn = {{"network.x0", "[1,3.5,4]"}};
  return p;
}

TEST(ResultsLayout, HeaderListsRunColumnsAxesRandomKeysStatusErrorMetricsThenTimings) {
  ResultsLayout l = layout();
  EXPECT_EQ(header_line(l),
            "run,replication,seed,attacker.period,attacker.strategy,network.x0,status,error,"
            "clusters,z_final\n");
  l.timings = true;
  EXPECT_EQ(header_line(l),
            "run,replication,seed,attacker.period,attacker.strategy,network.x0,status,error,"
            "clusters,z_final,wall_seconds\n");
}

TEST(ResultsLayout, RowQuotesCommasAndQuotesAsRfc4180) {
  const RunResult r{RunStatus::ok, "", {"3", "0.25"}, std::nullopt};
  EXPECT_EQ(format_row(layout(), point(), r),
            "7,1,42,2,\"\"\"greedy\"\"\",\"[1,3.5,4]\",ok,,3,0.25\n");
}

TEST(ResultsLayout, ErrorTextWithLineBreaksStaysOnOneLine) {
  const RunResult r{RunStatus::invalid, "line one\nline two\r\nline three\rend", {}, std::nullopt};
  const std::string row = format_row(layout(), point(), r);
  EXPECT_EQ(row.find('\n'), row.size() - 1);
  EXPECT_EQ(row.find('\r'), std::string::npos);
  EXPECT_NE(row.find(",invalid,line one line two line three end,"), std::string::npos) << row;
}

TEST(ResultsLayout, MissingMetricsAreEmptyFieldsAndWallSecondsHasItsColumn) {
  ResultsLayout l = layout();
  l.timings = true;
  const RunResult r{RunStatus::failed, "node limit", {"2"}, 1.5};
  EXPECT_EQ(format_row(l, point(), r),
            "7,1,42,2,\"\"\"greedy\"\"\",\"[1,3.5,4]\",failed,node limit,2,,1.500\n");
  const RunResult none{RunStatus::failed, "x", {}, std::nullopt};
  const std::string row = format_row(l, point(), none);
  EXPECT_TRUE(row.ends_with(",failed,x,,,\n")) << row;
}

TEST(ResultsLayout, ParsingARowGivesBackTheFieldsItWasWrittenFrom) {
  const RunResult r{RunStatus::invalid, "a \"quoted\", comma", {"", "1"}, std::nullopt};
  std::string row = format_row(layout(), point(), r);
  row.pop_back();
  const auto fields = parse_csv_line(row);
  ASSERT_TRUE(fields);
  EXPECT_EQ(*fields, (std::vector<std::string>{"7", "1", "42", "2", "\"greedy\"", "[1,3.5,4]",
                                               "invalid", "a \"quoted\", comma", "", "1"}));
}

TEST(ResultsLayout, ParsingRefusesLinesThatAreNotCsv) {
  EXPECT_FALSE(parse_csv_line("a,\"unterminated"));
  EXPECT_FALSE(parse_csv_line("a,\"x\"y,b"));
  EXPECT_FALSE(parse_csv_line("a,b\"c"));
  EXPECT_EQ(parse_csv_line(",,")->size(), 3u);
  EXPECT_EQ(*parse_csv_line("\"\""), std::vector<std::string>{""});
}

TEST(ResultsLayout, APointThatDoesNotFitTheLayoutIsAProgrammingError) {
  RunPoint p = point();
  p.axes.pop_back();
  EXPECT_THROW(format_row(layout(), p, RunResult{}), std::logic_error);
  const RunResult many{RunStatus::ok, "", {"1", "2", "3"}, std::nullopt};
  EXPECT_THROW(format_row(layout(), point(), many), std::logic_error);
}

TEST(ResultsLayout, StatusNamesReadBack) {
  for (const RunStatus s : {RunStatus::ok, RunStatus::invalid, RunStatus::failed})
    EXPECT_EQ(parse_status(status_name(s)), s);
  EXPECT_FALSE(parse_status("done"));
}

}  // namespace
}  // namespace jamsim::study
