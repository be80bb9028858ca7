// A generated network end to end: `jamsim run` writes the generated graph, weights and positions
// into the header, and `jamsim analyze --trace` and `jamsim trace` read that trace back; `jamsim
// validate` prints the generated graph's facts. On the shipped swarm-30-sinr.yaml.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/commands.hpp"
#include "support/commands.hpp"
#include "support/temp_dir.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kSwarm = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/swarm-30-sinr.yaml";
const std::string kCase1 = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/paper-case-1.yaml";

nlohmann::json header_of(const std::string& trace) {
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  return nlohmann::json::parse(line);
}

std::string run_to(const std::string& scenario, const test::TempDir& dir) {
  RunCommand cmd;
  cmd.scenario = scenario;
  cmd.trace = dir.file("t.jsonl");
  cmd.verbosity = -1;
  cmd.command_line = "jamsim run";
  const test::Ran ran = test::run(cmd);
  EXPECT_EQ(ran.status, 0) << ran.err;
  return cmd.trace;
}

TEST(GeneratedRun, HeaderCarriesTheGeneratedGraphWeightsAndPositions) {
  const test::TempDir dir;
  const nlohmann::json h = header_of(run_to(kSwarm, dir));
  EXPECT_EQ(h["agents"], 30);
  EXPECT_EQ(h["edges"].size(), 48U);
  EXPECT_EQ(h["weights"].size(), 48U);
  ASSERT_EQ(h["positions"].size(), 30U);
  EXPECT_EQ(h["positions"][0].size(), 2U);
  EXPECT_EQ(h["generated"]["kind"], "geometric");
  EXPECT_EQ(h["generated"]["seed"], 6);
  EXPECT_EQ(h["generated"]["tries"], 2);
  EXPECT_EQ(h["generated"]["connect"], "resample");
  EXPECT_EQ(h["x0"].size(), 30U);
}

TEST(GeneratedRun, ListedNetworkHeaderHasNoGeneratedFields) {
  const test::TempDir dir;
  const nlohmann::json h = header_of(run_to(kCase1, dir));
  EXPECT_FALSE(h.contains("weights"));
  EXPECT_FALSE(h.contains("positions"));
  EXPECT_FALSE(h.contains("generated"));
}

TEST(GeneratedRun, AnalyzeAndTraceReadTheGeneratedTraceBack) {
  const test::TempDir dir;
  const std::string trace = run_to(kSwarm, dir);
  AnalyzeCommand analyze;
  analyze.scenario = kSwarm;
  analyze.trace = trace;
  analyze.json = true;
  const test::Ran a = test::analyze(analyze);
  EXPECT_EQ(a.status, 0) << a.err;
  const nlohmann::json report = nlohmann::json::parse(a.out);
  EXPECT_EQ(report["agents"], 30);
  EXPECT_EQ(report["edges"], 48);
  TraceCommand show;
  show.file = trace;
  show.summary = true;
  const test::Ran t = test::trace(show);
  EXPECT_EQ(t.status, 0) << t.err;
  EXPECT_THAT(t.err, Not(HasSubstr("warning")));
}

TEST(GeneratedRun, ValidatePrintsDegreesConnectivityAndSeedTries) {
  const test::Ran v = test::validate(kSwarm);
  EXPECT_EQ(v.status, 0) << v.err;
  EXPECT_THAT(v.out, HasSubstr("generated: geometric, n = 30, m = 48, degrees 1..5, edge "
                               "connectivity 1\n"));
  EXPECT_THAT(v.out, HasSubstr("seed 6 after 2 tries (connect resample)\n"));
  EXPECT_THAT(test::validate(kCase1).out, Not(HasSubstr("generated")));
}

}  // namespace
}  // namespace jamsim
