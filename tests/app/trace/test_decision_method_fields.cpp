// A decision record names an approximate planner's method and budget (docs/trace.md); an exact
// decision's record is what it always was.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario.hpp"
#include "support/run.hpp"

namespace jamsim {
namespace {

const std::string kCase1 = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/paper-case-1.yaml";

std::vector<nlohmann::json> decisions(const std::vector<std::string>& args, Role who) {
  std::vector<Override> o;
  for (const std::string& a : args) o.push_back(parse_set_argument(a));
  std::vector<nlohmann::json> out;
  for (const nlohmann::json& e : test::run_in_memory(load_scenario(kCase1, o)).events)
    if (e["type"] == "decision" && e["player"] == to_string(who)) out.push_back(e);
  return out;
}

TEST(DecisionMethodFields, RestrictedDecisionsSayTheMethodTheirMovesAndNodes) {
  const auto records =
      decisions({"steps=6", "attacker.planner.method=restricted", "attacker.planner.moves=2"},
                Role::attacker);
  ASSERT_FALSE(records.empty());
  for (const nlohmann::json& d : records) {
    EXPECT_EQ(d["method"], "restricted");
    EXPECT_EQ(d["moves"], 2);
    EXPECT_TRUE(d.contains("nodes"));
  }
  // The defender plans exactly: its records carry no method.
  for (const nlohmann::json& d :
       decisions({"steps=6", "attacker.planner.method=restricted"}, Role::defender))
    EXPECT_FALSE(d.contains("method"));
}

TEST(DecisionMethodFields, GreedyDecisionsSayTheMethodWithoutMoves) {
  const auto records = decisions({"steps=6", "defender.planner.method=greedy"}, Role::defender);
  ASSERT_FALSE(records.empty());
  for (const nlohmann::json& d : records) {
    EXPECT_EQ(d["method"], "greedy");
    EXPECT_FALSE(d.contains("moves"));
  }
}

TEST(DecisionMethodFields, ExactDecisionsHaveNoMethodField) {
  for (const Role who : {Role::attacker, Role::defender})
    for (const nlohmann::json& d : decisions({"steps=6", "planner.method=exact"}, who))
      EXPECT_FALSE(d.contains("method") || d.contains("moves"));
}

}  // namespace
}  // namespace jamsim
