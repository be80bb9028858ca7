// Canonical values (docs/studies.md): one spelling per value, so equal values give equal seeds,
// and a spelling that reads back (as YAML) to itself, so an override means what the study wrote.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/study/canonical.hpp"
#include "app/study/study_file.hpp"

namespace jamsim::study {
namespace {

std::string canonical_of(const std::string& yaml_value) {
  const Study s =
      parse_study("name: t\nscenario: s.yaml\ngrid:\n  a: [" + yaml_value + "]\n", "study.yaml");
  return s.grid.at(0).values.at(0).canonical;
}

struct Case {
  std::string yaml;
  std::string canonical;
};

TEST(Canonical, EachValueHasOneSpelling) {
  const std::vector<Case> cases{
      {"3", "3"},
      {"+3", "3"},
      {"003", "3"},
      {"-0", "0"},
      {"-007", "-7"},
      {"3.0", "3"},
      {"1e3", "1000"},
      {"-0.0", "0"},
      {"1.50", "1.5"},
      {"0.1", "0.1"},
      {"2.5e-3", "0.0025"},
      {"1e-7", "1e-07"},
      {"1e20", "1e+20"},
      {"123456789012345678901234567890", "123456789012345678901234567890"},
      {"abc", "\"abc\""},
      {"'3'", "\"3\""},
      {"yes", "\"yes\""},
      {"true", "true"},
      {"False", "false"},
      {"~", "null"},
      {"null", "null"},
      {"'null'", "\"null\""},
      {"'a\"b\\\\c'", "\"a\\\"b\\\\\\\\c\""},
      {"\"tab\\there\"", "\"tab\\there\""},
      {"\"\\u0001\"", "\"\\u0001\""},
      {"caf\xc3\xa9", "\"caf\xc3\xa9\""},
      {"[]", "[]"},
      {"{}", "{}"},
      {"[1, [2, 3.0], x]", "[1,[2,3],\"x\"]"},
      {"{b: 1, a: [x], 10: 2}", "{\"10\":2,\"a\":[\"x\"],\"b\":1}"},
      {"{model: sinr, params: {beta: 2.0}}", "{\"model\":\"sinr\",\"params\":{\"beta\":2}}"},
  };
  for (const Case& c : cases) EXPECT_EQ(canonical_of(c.yaml), c.canonical) << c.yaml;
}

TEST(Canonical, ACanonicalValueReadsBackToItself) {
  for (const std::string v :
       {"[1, [2, 3.5], x, 'y z', {q: ~, p: [true, '1']}]", "0.30000000000000004", "-1e-300",
        "\"\\u001f\\n\\\"\"", "{\"a b\": {c: [[], {}]}}"}) {
    const std::string once = canonical_of(v);
    EXPECT_EQ(canonical_of(once), once) << v;
  }
}

TEST(Canonical, NumbersAreShortestRoundTripAndIntegralOnesAreIntegers) {
  EXPECT_EQ(canonical_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(canonical_number(9007199254740991.0), "9007199254740991");
  EXPECT_EQ(canonical_number(1e300), "1e+300");
  EXPECT_EQ(canonical_number(-2.0), "-2");
  EXPECT_EQ(canonical_integer(-9223372036854775807 - 1), "-9223372036854775808");
  EXPECT_EQ(canonical_integer_literal("+000"), "0");
}

}  // namespace
}  // namespace jamsim::study
