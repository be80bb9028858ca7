// The divergence finder of `jamsim trace diff` (app/trace/trace_diff) on hand-edited copies of a
// golden trace: it names the first record that differs, the fields, and the decision behind it
// with what that decision read, and refuses what is not a trace with the file and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/trace/trace_diff.hpp"
#include "app/trace/trace_diff_report.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;

// scripted-waste: line 8 is the step of k=1; 9 the attacker's decision at 2, 10 its jam, 11 the
// defender's decision at 2 (commit [2, 3]), 12 its recovery, 13 the step of k=2.
const std::string kGolden =
    std::string(JAMSIM_SOURCE_DIR) + "/tests/golden/traces/scripted-waste.trace.jsonl";

std::vector<std::string> golden_lines() {
  std::ifstream in(kGolden);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string replaced(std::string line, const std::string& from, const std::string& to) {
  const auto at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << line;
  if (at != std::string::npos) line.replace(at, from.size(), to);
  return line;
}

class TraceDiffTest : public ::testing::Test {
 protected:
  // Writes the lines as a trace file and returns its path.
  std::string write(const std::string& name, const std::vector<std::string>& lines) {
    const std::string path = dir_.file(name);
    std::ofstream out(path);
    for (const std::string& l : lines) out << l << "\n";
    return path;
  }
  // The golden trace with line `number` (1-based) changed from `from` to `to`.
  std::string edited(int number, const std::string& from, const std::string& to) {
    auto lines = golden_lines();
    auto& line = lines[static_cast<std::size_t>(number - 1)];
    line = replaced(line, from, to);
    return write("edited.jsonl", lines);
  }
  TraceDiff against_golden(const std::string& b) { return diff_traces(kGolden, b); }

  test::TempDir dir_;
};

const FieldDifference* field(const Divergence& d, const std::string& name) {
  for (const FieldDifference& f : d.fields)
    if (f.field == name) return &f;
  return nullptr;
}

TEST_F(TraceDiffTest, IdenticalTracesAgree) {
  const TraceDiff d = against_golden(write("copy.jsonl", golden_lines()));
  EXPECT_TRUE(d.same());
  EXPECT_EQ(d.records, static_cast<int>(golden_lines().size()) - 1);
}

TEST_F(TraceDiffTest, CommandLineScenarioPathVersionAndWallTimeAreNotCompared) {
  auto lines = golden_lines();
  lines[0] = replaced(lines[0], R"("command":"jamsim run )", R"("command":"./jamsim run -q )");
  lines[0] = replaced(lines[0], R"("scenario_path":"scenarios/)", R"("scenario_path":"/tmp/)");
  lines[0] = replaced(lines[0], R"("jamsim":"0.1.0")", R"("jamsim":"0.2.0")");
  lines[1] =
      replaced(lines[1], R"("strategy":"scripted")", R"("strategy":"scripted","elapsed_ms":3.5)");
  const TraceDiff d = against_golden(write("b.jsonl", lines));
  EXPECT_TRUE(d.same());
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_THAT(d.notes[0], HasSubstr("jamsim 0.2.0"));
}

TEST_F(TraceDiffTest, AChangedActiveSetIsAnOutcomeWithTheEdgesOnlyInOneTrace) {
  const TraceDiff d = against_golden(edited(8, R"("active":[0,1])", R"("active":[1])"));
  ASSERT_TRUE(d.first);
  EXPECT_EQ(d.first->kind, Divergence::Kind::fields);
  EXPECT_EQ(d.first->lines.a, 8);
  EXPECT_EQ(d.first->a->k, 1);
  const FieldDifference* active = field(*d.first, "active");
  ASSERT_NE(active, nullptr);
  EXPECT_TRUE(active->is_set);
  EXPECT_EQ(active->only_a, std::vector<TraceRecord::Json>{0});
  EXPECT_TRUE(active->only_b.empty());
  ASSERT_EQ(d.first->causes.size(), 1u);
  const Cause& c = d.first->causes[0];
  EXPECT_EQ(c.kind, Cause::Kind::outcome);
  // The step read X[1] from the step record of k=0 (line 5) and the attacker's decision at 1.
  ASSERT_GE(c.inputs.size(), 3u);
  EXPECT_EQ(c.inputs[1].record.type, "step");
  EXPECT_EQ(c.inputs[1].record.lines.a, 5);
  EXPECT_EQ(c.inputs[2].record.lines.a, 6);
  EXPECT_FALSE(c.earliest_differing_input);
}

TEST_F(TraceDiffTest, AChangedStateNamesTheAgent) {
  const TraceDiff d = against_golden(edited(8, R"("x":[1.375,)", R"("x":[1.5,)"));
  ASSERT_TRUE(d.first);
  const FieldDifference* x = field(*d.first, "x[0]");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(*x->a, 1.375);
  EXPECT_EQ(*x->b, 1.5);
}

TEST_F(TraceDiffTest, AChangedRecoveryNamesTheDecisionThatCommittedItAndWhatItRead) {
  const TraceDiff d = against_golden(edited(13, R"("recover":[1])", R"("recover":[0])"));
  ASSERT_TRUE(d.first);
  ASSERT_EQ(d.first->causes.size(), 1u);
  const Cause& c = d.first->causes[0];
  EXPECT_EQ(c.kind, Cause::Kind::action);
  EXPECT_EQ(c.player, "defender");
  ASSERT_TRUE(c.decision);
  EXPECT_EQ(c.decision->k, 2);
  EXPECT_EQ(c.decision->lines.a, 11);
  EXPECT_EQ(c.decision->lines.b, 11);
  ASSERT_TRUE(c.decision->planned);
  EXPECT_EQ((*c.decision->planned)["recover"], TraceRecord::Json::array({1}));
  // The defender at 2 read X[2] (step 1, line 8), the attacker's move (line 9) and its jam (10).
  std::vector<int> lines;
  for (const DecisionInput& in : c.inputs) lines.push_back(in.record.lines.a);
  EXPECT_THAT(lines, ::testing::ElementsAre(1, 8, 0, 9, 10));
}

TEST_F(TraceDiffTest, AChangedPlanIsADecisionWhoseInputsAgree) {
  const TraceDiff d =
      against_golden(edited(11, R"({"k":3,"recover":[1]})", R"({"k":3,"recover":[]})"));
  ASSERT_TRUE(d.first);
  EXPECT_EQ(d.first->lines.a, 11);
  const FieldDifference* plan = field(*d.first, "plan[1].recover");
  ASSERT_NE(plan, nullptr);
  EXPECT_EQ(plan->only_a, std::vector<TraceRecord::Json>{1});
  ASSERT_EQ(d.first->causes.size(), 1u);
  const Cause& c = d.first->causes[0];
  EXPECT_EQ(c.kind, Cause::Kind::decision);
  EXPECT_EQ(c.player, "defender");
  EXPECT_FALSE(c.earliest_differing_input);
}

TEST_F(TraceDiffTest, ADifferentScenarioFactIsADivergenceAtTheHeaderEvenWhenEveryRecordAgrees) {
  const TraceDiff d = against_golden(edited(1, R"("kappa":2.0)", R"("kappa":2.5)"));
  ASSERT_EQ(d.header.size(), 1u);
  EXPECT_EQ(d.header[0].field, "attacker.kappa");
  EXPECT_FALSE(d.first);
  EXPECT_FALSE(d.same());
}

TEST_F(TraceDiffTest, AMissingRecordIsNamedWithTheTraceThatLacksIt) {
  auto lines = golden_lines();
  lines.erase(lines.begin() + 11);  // the recovery of k=2
  const TraceDiff d = against_golden(write("b.jsonl", lines));
  ASSERT_TRUE(d.first);
  EXPECT_EQ(d.first->kind, Divergence::Kind::missing);
  EXPECT_EQ(d.first->missing_from, 'B');
  EXPECT_EQ(d.first->a->type, "recover");
  EXPECT_EQ(d.first->b->type, "step");
  ASSERT_EQ(d.first->causes.size(), 1u);
  EXPECT_EQ(d.first->causes[0].player, "defender");
  EXPECT_EQ(d.first->a->lines.b, 0);  // the recovery is in A only
  // The same record extra in B is missing from A.
  const TraceDiff swapped = diff_traces(write("b2.jsonl", lines), kGolden);
  EXPECT_EQ(swapped.first->missing_from, 'A');
}

TEST_F(TraceDiffTest, AMissingStepRecordIsNamedWithoutAPlayerBehindIt) {
  auto lines = golden_lines();
  lines.erase(lines.begin() + 7);  // the step of k=1
  const TraceDiff d = against_golden(write("b.jsonl", lines));
  ASSERT_TRUE(d.first);
  EXPECT_EQ(d.first->kind, Divergence::Kind::missing);
  EXPECT_EQ(d.first->missing_from, 'B');
  EXPECT_EQ(d.first->a->type, "step");
  EXPECT_EQ(d.first->a->k, 1);
  EXPECT_TRUE(d.first->causes.empty());
}

TEST_F(TraceDiffTest, ATruncatedTraceEndsFirstWithTheReadersWarning) {
  auto lines = golden_lines();
  lines.resize(20);
  const TraceDiff d = diff_traces(write("cut.jsonl", lines), kGolden);
  ASSERT_TRUE(d.first);
  EXPECT_EQ(d.first->kind, Divergence::Kind::ended);
  EXPECT_EQ(d.first->missing_from, 'A');
  EXPECT_EQ(d.first->lines.b, 21);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_THAT(d.warnings[0], HasSubstr("incomplete"));
}

TEST_F(TraceDiffTest, DownInsteadOfActiveIsAFormatDifference) {
  const TraceDiff d = against_golden(edited(8, R"("active":[0,1])", R"("down":[])"));
  ASSERT_TRUE(d.first);
  const FieldDifference* active = field(*d.first, "active");
  const FieldDifference* down = field(*d.first, "down");
  ASSERT_NE(active, nullptr);
  ASSERT_NE(down, nullptr);
  EXPECT_FALSE(active->b);
  EXPECT_FALSE(down->a);
}

TEST_F(TraceDiffTest, BadInputIsRefusedWithTheFileAndTheLine) {
  auto lines = golden_lines();
  lines[6] = "{\"type\":\"jam\",\"k\":";
  const std::string torn = write("torn.jsonl", lines);
  EXPECT_THROW(
      {
        try {
          diff_traces(kGolden, torn);
        } catch (const TraceInputError& e) {
          EXPECT_THAT(e.what(), HasSubstr(torn + ":7:"));
          throw;
        }
      },
      TraceInputError);
  auto newer = golden_lines();
  newer[0] = replaced(newer[0], R"("k":0,)", R"("k":0,"format":99,)");
  EXPECT_THROW(diff_traces(write("newer.jsonl", newer), kGolden), TraceInputError);
  EXPECT_THROW(diff_traces(kGolden, write("text.jsonl", {"hello"})), TraceInputError);
}

TEST_F(TraceDiffTest, TheTextReportSaysWhatDiffersAndTheChain) {
  std::ostringstream out;
  print_trace_diff(against_golden(edited(13, R"("recover":[1])", R"("recover":[0])")), out);
  EXPECT_THAT(out.str(), HasSubstr("recover: only in A [1], only in B [0]"));
  EXPECT_THAT(out.str(), HasSubstr("the defender's action at k=2 differs"));
  EXPECT_THAT(out.str(), HasSubstr("the defender's decision at k=2 (line 11 in A and B)"));
  const auto json =
      trace_diff_json(against_golden(edited(13, R"("recover":[1])", R"("recover":[0])")));
  EXPECT_EQ(json["same"], false);
  EXPECT_EQ(json["divergence"]["causes"][0]["decision"]["line_a"], 11);
}

}  // namespace
}  // namespace jamsim
