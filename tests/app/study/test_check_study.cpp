// check_study asks the scenario loader (here a fake with the loader's contract) about every value
// a study gives a key: a key the scenario does not have, or a value of the wrong type for it, is
// an error of the study file at that value's line; a value out of range is left to its run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "app/errors/input_error.hpp"
#include "app/study/check_study.hpp"
#include "app/study/study_file.hpp"

namespace jamsim::study {
namespace {

using ::testing::HasSubstr;

const std::string kHead = "name: t\nscenario: s.yaml\n";

Study study(const std::string& body) {
  return parse_study(kHead + body, "study.yaml");
}

// A fake loader: `rule` sees each override and may throw as the real loader would.
struct FakeLoader {
  std::function<void(const Override&)> rule;
  std::vector<std::vector<Override>> calls;

  ScenarioCheck check() {
    return [this](const std::vector<Override>& overrides) {
      calls.push_back(overrides);
      for (const Override& o : overrides) rule(o);
    };
  }
};

// The scenario has integer keys a.p and a.q, a list key net.x0 of integers and nothing else.
void schema(const Override& o) {
  const auto fail = [&](const std::string& key, const std::string& msg, InputProblem p) {
    throw InputError(o.origin, 0, 0, key, msg, p);
  };
  if (o.key != "a.p" && o.key != "a.q" && o.key != "net.x0" && o.key != "a")
    fail(o.key, "unknown key", InputProblem::unknown_key);
  if (o.key == "net.x0") {
    if (o.value.front() != '[') fail(o.key, "expected a list", InputProblem::wrong_type);
    if (o.value.find('.') != std::string::npos)
      fail(o.key + "[0]", "expected an integer", InputProblem::wrong_type);
    return;
  }
  if (o.key == "a") return;
  if (o.value.find_first_not_of("-0123456789") != std::string::npos)
    fail(o.key, "expected an integer, got " + o.value, InputProblem::wrong_type);
  if (o.value.front() == '-') fail(o.key, "must be >= 0", InputProblem::bad_value);
}

InputError refusal(const Study& s, FakeLoader& loader, const ListLengths& lengths = {}) {
  try {
    check_study(s, loader.check(), lengths);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", 0, 0, "", "");
}

TEST(CheckStudy, AGoodStudyLoadsSetThenSetWithEachValue) {
  FakeLoader loader{schema, {}};
  check_study(study("set: {a.q: 2}\ngrid:\n  a.p: [1, 2]\nzip:\n  net.x0: [[1, 2]]\n"),
              loader.check());
  ASSERT_EQ(loader.calls.size(), 4u);
  ASSERT_EQ(loader.calls[0].size(), 1u);
  EXPECT_EQ(loader.calls[0][0].key, "a.q");
  ASSERT_EQ(loader.calls[2].size(), 2u);
  EXPECT_EQ(loader.calls[2][1].key, "a.p");
  EXPECT_EQ(loader.calls[2][1].value, "2");
  EXPECT_EQ(loader.calls[2][1].origin, "study.yaml:5:12");
  EXPECT_EQ(loader.calls[3][1].value, "[1,2]");
}

TEST(CheckStudy, AnUnknownKeyPathIsAStudyErrorAtItsValuesLine) {
  FakeLoader loader{schema, {}};
  const InputError e = refusal(study("grid:\n  a.r: [1, 2]\n"), loader);
  EXPECT_EQ(e.file(), "study.yaml");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 9);
  EXPECT_EQ(e.key(), "grid.a.r[0]");
  EXPECT_THAT(e.message(), HasSubstr("unknown key"));
}

TEST(CheckStudy, AValueOfTheWrongTypeIsAStudyErrorAtItsLine) {
  FakeLoader loader{schema, {}};
  const InputError e = refusal(study("grid:\n  a.p: [1,\n    x]\n"), loader);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "grid.a.p[1]");
  EXPECT_THAT(e.message(), HasSubstr("expected an integer, got \"x\" (the value \"x\")"));
}

TEST(CheckStudy, AnErrorWithinTheKeyIsTheValuesToo) {
  FakeLoader loader{schema, {}};
  const InputError e = refusal(study("zip:\n  net.x0: [[1, 2], [1.5, 2]]\n"), loader);
  EXPECT_EQ(e.key(), "zip.net.x0[1]");
  EXPECT_THAT(e.message(), HasSubstr("expected an integer"));
}

TEST(CheckStudy, AValueOutOfRangeIsLeftToItsRun) {
  FakeLoader loader{schema, {}};
  EXPECT_NO_THROW(check_study(study("grid:\n  a.p: [1, -1]\n"), loader.check()));
  EXPECT_EQ(loader.calls.size(), 2u);
}

TEST(CheckStudy, AnErrorAboutAnotherKeyIsLeftToTheRuns) {
  FakeLoader loader{[](const Override& o) {
                      if (o.key == "a.p")
                        throw InputError(o.origin, 0, 0, "a.pp", "wrong", InputProblem::wrong_type);
                    },
                    {}};
  EXPECT_NO_THROW(check_study(study("grid:\n  a.p: [1]\n"), loader.check()));
}

TEST(CheckStudy, ASyntaxErrorOfTheBaseScenarioIsLeftToTheRuns) {
  FakeLoader loader{[](const Override& o) {
                      throw InputError("s.yaml", 3, 1, o.key, "YAML syntax error",
                                       InputProblem::syntax);
                    },
                    {}};
  EXPECT_NO_THROW(check_study(study("grid:\n  a.p: [1]\n"), loader.check()));
}

TEST(CheckStudy, ASetKeyOfTheWrongTypeNamesItsSetLine) {
  FakeLoader loader{schema, {}};
  const InputError e = refusal(study("set:\n  a: {p: 1}\n  a.q: 1.5\n"), loader);
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "set.a.q");
}

TEST(CheckStudy, ARangeIsCheckedAtItsEnds) {
  FakeLoader loader{schema, {}};
  check_study(study("grid:\n  a.p: {range: [0, 1000000, 7]}\n"), loader.check());
  ASSERT_EQ(loader.calls.size(), 2u);
  EXPECT_EQ(loader.calls[0][0].value, "0");
  EXPECT_EQ(loader.calls[1][0].value, "999999");
  FakeLoader negative{schema, {}};
  EXPECT_NO_THROW(check_study(study("grid:\n  a.p: {range: [-5, 5]}\n"), negative.check()));
}

TEST(CheckStudy, ADistributionThatDoesNotFitItsKeyIsAStudyError) {
  FakeLoader loader{schema, {}};
  const InputError e = refusal(study("random:\n  a.p: {uniform: [0, 5]}\n"), loader);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "random.a.p");
  EXPECT_THAT(e.message(), HasSubstr("the distribution does not fit its key: expected an integer"));
  FakeLoader integers{schema, {}};
  EXPECT_NO_THROW(check_study(study("random:\n  a.p: {integers: [0, 5]}\n"), integers.check()));
}

TEST(CheckStudy, AListKeyIsCheckedWithADrawOfItsLength) {
  FakeLoader scalar{schema, {}};
  EXPECT_THAT(refusal(study("random:\n  net.x0: {integers: [0, 5]}\n"), scalar).message(),
              HasSubstr("expected a list"));
  FakeLoader list{schema, {}};
  check_study(study("random:\n  net.x0: {integers: [0, 5]}\n"), list.check(), {{"net.x0", 3}});
  ASSERT_EQ(list.calls.size(), 1u);
  EXPECT_EQ(list.calls[0][0].value.front(), '[');
}

TEST(CheckStudy, EveryChoiceIsChecked) {
  FakeLoader loader{schema, {}};
  const InputError e = refusal(study("random:\n  a.p: {choice: [1, 2, x]}\n"), loader);
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.key(), "random.a.p");
  EXPECT_THAT(e.message(), HasSubstr("(the value \"x\")"));
}

}  // namespace
}  // namespace jamsim::study
