// Overrides of scenario keys (docs/scenario.md, "Overrides"): every kind of key can be set, an
// override is validated exactly like the file with the override as the location, errors are
// classified, and the resolved text loads to the same scenario.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/scenario/overrides.hpp"
#include "app/scenario/scenario.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kScenarios = std::string(JAMSIM_SOURCE_DIR) + "/scenarios/";
const std::string kCase1 = kScenarios + "paper-case-1.yaml";
const std::string kExplicit = kScenarios + "explicit-schedule.yaml";

std::vector<Override> sets(const std::vector<std::string>& args) {
  std::vector<Override> out;
  for (const std::string& a : args) out.push_back(parse_set_argument(a));
  return out;
}

Scenario load(const std::string& path, const std::vector<std::string>& args) {
  return load_scenario(path, sets(args));
}

// The error loading `path` with the overrides, or a failure when it loads.
InputError refusal(const std::string& path, const std::vector<std::string>& args) {
  try {
    (void)load(path, args);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without an error";
  return InputError("", 0, 0, "", "");
}

InputError parse_refusal(const std::string& text, const std::vector<Override>& overrides) {
  try {
    (void)parse_scenario(text, "s.yaml", overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded without an error";
  return InputError("", 0, 0, "", "");
}

const PlayerSpec& attacker(const Scenario& s) {
  return s.game->player(Role::attacker);
}

TEST(ScenarioOverrides, SetATopLevelInteger) {
  EXPECT_EQ(load(kCase1, {"steps=300"}).steps, 300);
}

TEST(ScenarioOverrides, SetANestedNumberKeepsItsSiblings) {
  const Scenario s = load(kCase1, {"attacker.energy.kappa=2.5"});
  EXPECT_EQ(attacker(s).energy.kappa, 2.5);
  EXPECT_EQ(attacker(s).energy.rho, 1.5);
}

TEST(ScenarioOverrides, SetAListValue) {
  const Scenario s = load(kCase1, {"network.x0=[1, 3, 4]"});
  EXPECT_EQ(s.x0(0, 0), 1.0);
  EXPECT_EQ(s.x0(1, 0), 3.0);
  EXPECT_EQ(s.x0(2, 0), 4.0);
}

TEST(ScenarioOverrides, SetAMapValueReplacesTheWholeMap) {
  const Scenario s = load(kCase1, {"attacker.energy={kappa: 3, rho: 2}"});
  EXPECT_EQ(attacker(s).energy.kappa, 3.0);
  EXPECT_EQ(attacker(s).energy.rho, 2.0);
}

TEST(ScenarioOverrides, SetKeysAbsentFromTheFileThatHaveDefaults) {
  // paper-case-1 has no planner, no summary and no offsets.
  const Scenario s = load(kCase1, {"planner.threads=2", "summary.window=12", "defender.offset=1"});
  EXPECT_EQ(s.planner.threads, 2);
  EXPECT_EQ(s.summary.window, 12);
  EXPECT_EQ(s.game->player(Role::defender).schedule.offset(), 1);
  EXPECT_EQ(s.game->player(Role::defender).schedule.period(), 2);
}

TEST(ScenarioOverrides, SetOnePlayersPlannerOverTheTopLevelOne) {
  const Scenario s = load(kCase1, {"planner.threads=2", "attacker.planner.method=restricted",
                                   "attacker.planner.moves=8"});
  EXPECT_EQ(s.attacker.planner.method, PlannerMethod::restricted);
  EXPECT_EQ(s.attacker.planner.moves, 8u);
  EXPECT_EQ(s.attacker.planner.threads, 2);  // the top level's, under the player's keys
  EXPECT_EQ(s.defender.planner.method, PlannerMethod::exact);
  EXPECT_EQ(s.defender.planner.threads, 2);
}

TEST(ScenarioOverrides, PeriodReplacesTheFilesSchedule) {
  const Scenario s = load(kExplicit, {"attacker.period=2"});
  EXPECT_EQ(attacker(s).schedule.kind(), DecisionSchedule::Kind::periodic);
  EXPECT_EQ(attacker(s).schedule.period(), 2);
  EXPECT_EQ(load(kExplicit, {"attacker.offset=1"}).game->player(Role::attacker).schedule.offset(),
            1);
}

TEST(ScenarioOverrides, ScheduleReplacesTheFilesPeriodAndOffset) {
  const Scenario s = load(kCase1, {"attacker.schedule=[0, 2, 5]"});
  EXPECT_EQ(attacker(s).schedule.kind(), DecisionSchedule::Kind::explicit_steps);
  EXPECT_EQ(attacker(s).schedule.steps(), (std::vector<Step>{0, 2, 5}));
}

TEST(ScenarioOverrides, LinkModelKeysCanBeSetAndBinaryDropsTheSinrKeys) {
  const Scenario sinr = load(kCase1, {"network.link.model=sinr", "network.link.noise=0.5"});
  EXPECT_EQ(sinr.game->link.kind(), LinkModel::Kind::sinr);
  // Setting the model back to binary removes the keys only sinr takes.
  const Scenario binary = load(
      kCase1, {"network.link.model=sinr", "network.link.noise=0.5", "network.link.model=binary"});
  EXPECT_EQ(binary.game->link.kind(), LinkModel::Kind::binary);
}

TEST(ScenarioOverrides, LaterOverridesWin) {
  EXPECT_EQ(load(kCase1, {"steps=10", "steps=20"}).steps, 20);
  EXPECT_EQ(
      attacker(load(kCase1, {"attacker.energy={kappa: 3, rho: 2}", "attacker.energy.kappa=4"}))
          .energy.kappa,
      4.0);
}

TEST(ScenarioOverrides, ScenarioRecordsItsOverridesAndKeepsTheFilesText) {
  const Scenario plain = load_scenario(kCase1);
  const Scenario s = load(kCase1, {"steps=30", "attacker.horizon=4"});
  ASSERT_EQ(s.overrides.size(), 2u);
  EXPECT_EQ(s.overrides[0].key, "steps");
  EXPECT_EQ(s.overrides[1].value, "4");
  EXPECT_EQ(s.text, plain.text);
  EXPECT_TRUE(plain.overrides.empty());
}

TEST(ScenarioOverrides, MapSharedThroughAnAliasKeepsItsOwnValues) {
  const std::string text =
      "name: t\nsteps: 10\n"
      "network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [1, 2]}\n"
      "attacker: {strategy: rolling-horizon, horizon: 2, energy: &e {kappa: 1, rho: 1},\n"
      "           cost: {normal: 1, strong: 2}}\n"
      "defender: {strategy: rolling-horizon, horizon: 2, energy: *e, cost: {recover: 1}}\n";
  const Scenario s = parse_scenario(text, "s.yaml", sets({"attacker.energy.kappa=2"}));
  EXPECT_EQ(attacker(s).energy.kappa, 2.0);
  EXPECT_EQ(s.game->player(Role::defender).energy.kappa, 1.0);
}

// ----- errors: located at the override, messages as the file's, classified

TEST(ScenarioOverrides, UnknownKeyIsRefusedWithTheNearestKeyAtTheOverride) {
  const InputError e = refusal(kCase1, {"attacker.perod=2"});
  EXPECT_STREQ(e.what(),
               "--set attacker.perod=2: attacker.perod: unknown key (did you mean "
               "'period'?)");
  EXPECT_EQ(e.problem(), InputProblem::unknown_key);
  const InputError top = refusal(kCase1, {"planer.threads=2"});
  EXPECT_STREQ(top.what(), "--set planer.threads=2: planer: unknown key (did you mean 'planner'?)");
  EXPECT_EQ(top.problem(), InputProblem::unknown_key);
}

TEST(ScenarioOverrides, ValueOfTheWrongTypeIsRefusedAtTheOverride) {
  const InputError e = refusal(kCase1, {"attacker.period=x"});
  EXPECT_STREQ(e.what(),
               "--set attacker.period=x: attacker.period: expected an integer, got the "
               "string 'x'");
  EXPECT_EQ(e.problem(), InputProblem::wrong_type);
  EXPECT_EQ(refusal(kCase1, {"network.x0=3"}).problem(), InputProblem::wrong_type);
  EXPECT_EQ(refusal(kCase1, {"network.link.model=wifi"}).problem(), InputProblem::wrong_type);
  EXPECT_EQ(refusal(kCase1, {"attacker.energy=[1, 2]"}).problem(), InputProblem::wrong_type);
}

TEST(ScenarioOverrides, ValueOutOfRangeIsRefusedAtTheOverride) {
  const InputError e = refusal(kCase1, {"attacker.period=0"});
  EXPECT_STREQ(e.what(), "--set attacker.period=0: attacker.period: must be >= 1, got 0");
  EXPECT_EQ(e.problem(), InputProblem::bad_value);
  EXPECT_EQ(e.file(), "--set attacker.period=0");
  EXPECT_EQ(e.line(), 0);
  const InputError cross = refusal(kCase1, {"attacker.period=4"});
  EXPECT_STREQ(cross.what(),
               "--set attacker.period=4: attacker.period: period 4 is longer than "
               "the horizon 3 (a plan must not run out before the next decision)");
  EXPECT_EQ(cross.problem(), InputProblem::bad_value);
}

TEST(ScenarioOverrides, ErrorAboutAValueInsideAnOverrideIsLocatedAtTheOverride) {
  const InputError e = refusal(kCase1, {"attacker.energy={kappa: 2}"});
  EXPECT_STREQ(e.what(),
               "--set attacker.energy={kappa: 2}: attacker.energy.rho: required key is missing");
  const InputError item = refusal(kCase1, {"network.x0=[1, x, 4]"});
  EXPECT_STREQ(item.what(),
               "--set network.x0=[1, x, 4]: network.x0[1]: expected a number, got the string 'x'");
}

TEST(ScenarioOverrides, ErrorAboutTheFilesOwnValueKeepsTheFileLocation) {
  // The defender's period 2 is the file's (line 26); the override made its horizon 1.
  const InputError e = refusal(kCase1, {"defender.horizon=1"});
  EXPECT_EQ(e.file(), kCase1);
  EXPECT_EQ(e.line(), 26);
  EXPECT_EQ(e.key(), "defender.period");
  EXPECT_THAT(e.message(), StartsWith("period 2 is longer than the horizon 1"));
}

TEST(ScenarioOverrides, MalformedSetArgumentIsRefusedNamingIt) {
  auto refused = [](const std::string& arg) {
    try {
      (void)parse_set_argument(arg);
    } catch (const InputError& e) {
      EXPECT_EQ(e.problem(), InputProblem::syntax) << arg;
      return std::string(e.what());
    }
    ADD_FAILURE() << arg << " was accepted";
    return std::string();
  };
  EXPECT_EQ(refused("steps"),
            "--set steps: expected KEY=VALUE: a key path as docs/scenario.md writes it, '=' and a "
            "YAML value (as in attacker.period=2)");
  EXPECT_THAT(refused("=3"), StartsWith("--set =3: the key is empty"));
  EXPECT_THAT(refused("attacker..period=3"),
              StartsWith("--set attacker..period=3: attacker..period: the key path has an empty "
                         "part"));
  EXPECT_THAT(refused(".steps=3"), HasSubstr("empty part"));
  EXPECT_THAT(refused("steps.=3"), HasSubstr("empty part"));
  // The value may hold '=' and may be empty.
  EXPECT_EQ(parse_set_argument("description=a=b").value, "a=b");
  EXPECT_EQ(parse_set_argument("description=").value, "");
}

TEST(ScenarioOverrides, KeyUnderAValueThatIsNotAMapIsRefusedNamingTheOverride) {
  const InputError e = refusal(kCase1, {"steps.x=1"});
  EXPECT_STREQ(e.what(),
               "--set steps.x=1: steps.x: steps is '150' in the scenario, not a map, so it has no "
               "key x to set");
  EXPECT_EQ(e.problem(), InputProblem::wrong_type);
}

TEST(ScenarioOverrides, ValueThatIsNotUtf8IsRefused) {
  const InputError e = refusal(kCase1, {"name=\xff"});
  EXPECT_THAT(e.what(), StartsWith("--set name=\\xff: name: the value is not valid UTF-8 (byte "
                                   "0xff at byte 1"));
  EXPECT_EQ(e.problem(), InputProblem::syntax);
}

TEST(ScenarioOverrides, ValueGoesThroughTheFilesYamlGuards) {
  const InputError syntax = refusal(kCase1, {"network.x0=[1, 2"});
  EXPECT_THAT(syntax.what(), StartsWith("--set network.x0=[1, 2: network.x0: YAML syntax error"));
  EXPECT_EQ(syntax.problem(), InputProblem::syntax);
  const InputError two = refusal(kCase1, {"steps=1\n---\n2"});
  EXPECT_THAT(two.what(), HasSubstr("steps: an override's value holds one YAML document, this one "
                                    "has 2"));
  // yaml-cpp 0.7 would loop for ever on a stray ',' through LoadAll.
  EXPECT_EQ(refusal(kCase1, {"steps=,"}).problem(), InputProblem::syntax);
  const std::vector<Override> big{
      Override{"description", std::string((std::size_t{1} << 20) + 1, 'x'), "big"}};
  EXPECT_THAT(parse_refusal(load_scenario(kCase1).text, big).what(),
              HasSubstr("larger than the 1048576 bytes"));
  const InputError empty = refusal(kCase1, {"description="});
  EXPECT_STREQ(empty.what(),
               "--set description=: description: expected a string, got nothing (an empty value)");
}

TEST(ScenarioOverrides, OverrideFromAStudyFileIsLocatedAtItsOrigin) {
  const std::vector<Override> o{Override{"attacker.period", "0", "studies/grid.yaml:5:20"}};
  const InputError e = parse_refusal(load_scenario(kCase1).text, o);
  EXPECT_STREQ(e.what(), "studies/grid.yaml:5:20: attacker.period: must be >= 1, got 0");
}

TEST(ScenarioErrorClasses, FileErrorsAreClassified) {
  const std::string ok_rest =
      "network: {agents: 2, edges: [[0, 1]], weights: 0.25, x0: [1, 2]}\n"
      "attacker: {strategy: none}\ndefender: {strategy: none}\n";
  EXPECT_EQ(parse_refusal("name: t\nsteps: [\n", {}).problem(), InputProblem::syntax);
  EXPECT_EQ(parse_refusal("name: t\nstep: 10\n" + ok_rest, {}).problem(),
            InputProblem::unknown_key);
  EXPECT_EQ(parse_refusal("name: t\nsteps: ten\n" + ok_rest, {}).problem(),
            InputProblem::wrong_type);
  EXPECT_EQ(parse_refusal("name: t\nsteps: 1.5\n" + ok_rest, {}).problem(),
            InputProblem::wrong_type);
  EXPECT_EQ(parse_refusal("name: t\nsteps: 0\n" + ok_rest, {}).problem(), InputProblem::bad_value);
  EXPECT_EQ(parse_refusal("name: [t]\nsteps: 10\n" + ok_rest, {}).problem(),
            InputProblem::wrong_type);
}

// ----- the resolved text

TEST(ResolvedScenarioText, LoadsToTheOverriddenScenario) {
  const std::string text = load_scenario(kExplicit).text;
  const std::vector<Override> o =
      sets({"attacker.period=1", "network.x0=[0.5, 2, 3.25]", "planner.threads=2"});
  const std::string resolved = resolved_scenario_text(text, kExplicit, o);
  const Scenario direct = parse_scenario(text, kExplicit, o);
  const Scenario again = parse_scenario(resolved, "resolved.yaml");
  EXPECT_EQ(again.name, direct.name);
  EXPECT_EQ(again.description, direct.description);
  EXPECT_EQ(again.steps, direct.steps);
  EXPECT_EQ(again.x0, direct.x0);
  EXPECT_EQ(again.planner.threads, 2);
  EXPECT_EQ(attacker(again).schedule.kind(), DecisionSchedule::Kind::periodic);
  EXPECT_TRUE(again.overrides.empty());
}

TEST(ResolvedScenarioText, KeepsQuotedStringsQuoted) {
  // A quoted number is a string to the grammar; written plain it would read as a number.
  const std::string text = "name: \"1e3\"\ndescription: \"~\"\n";
  const std::string resolved = resolved_scenario_text(text, "s.yaml", {});
  EXPECT_THAT(resolved, HasSubstr("\"1e3\""));
  EXPECT_THAT(resolved, HasSubstr("\"~\""));
}

TEST(ResolvedScenarioText, RefusesAnOverrideThatCannotBeApplied) {
  EXPECT_THROW(
      (void)resolved_scenario_text(load_scenario(kCase1).text, kCase1, sets({"steps.x=1"})),
      InputError);
}

}  // namespace
}  // namespace jamsim
