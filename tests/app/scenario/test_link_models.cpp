// The link models a scenario may name come from one registry: a model registered by one more
// line is usable from a scenario file like a built-in one, with the same checks of its keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "app/errors/input_error.hpp"
#include "app/scenario/link_models.hpp"
#include "app/scenario/scenario.hpp"
#include "support/run.hpp"
#include "support/scenarios.hpp"

namespace jamsim {
namespace {

using ::testing::HasSubstr;

// A link model as a newcomer adds one: this parser (its own file, in a real tree) and the one
// registration line below. "fragile": any jamming takes an edge down, boosted or not, unless
// the edge is listed in `hardened`.
LinkModel parse_fragile(const LinkModelInput& in) {
  Mask hardened = 0;
  if (const auto h = in.fields.get("hardened"))
    for (const yaml::Val& item : in.reader.items(*h)) {
      const std::int64_t e = in.reader.in_range(item, 0, in.edges - 1);
      hardened |= bit(static_cast<int>(e));
    }
  return LinkModel::tabulated(
      LinkModel::Kind("fragile"), in.edges, [hardened](int e, JamLevel level, bool boosted) {
        return level == JamLevel::none ||
               ((hardened >> e) & 1U && boosted && level == JamLevel::normal);
      });
}

const LinkModelEntry& fragile = link_models().add({"fragile", {"hardened"}, parse_fragile});

// Both edges jammed normally at step 0 and both recovered.
std::string with_link(const std::string& link) {
  return test::line_of_three("fragile-links", 4) + "  link: " + link + "\n" +
         test::scripted_players("    - {k: 0, normal: [0, 1]}\n",
                                "    - {k: 0, recover: [0, 1]}\n");
}

std::string load_error(const std::string& yaml) {
  try {
    (void)parse_scenario(yaml, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LinkModels, BuiltInsAreRegisteredInTheOrderTheLoaderListsThem) {
  const std::vector<std::string> names = link_models().names();
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names[0], "binary");
  EXPECT_EQ(names[1], "sinr");
  EXPECT_EQ(link_models().takers("noise"), "sinr");
  EXPECT_EQ(link_models().takers("hardened"), "fragile");
}

TEST(LinkModels, RegisteringATakenNameIsRefused) {
  EXPECT_THROW(link_models().add({"sinr", {}, nullptr}), std::invalid_argument);
  EXPECT_THROW(link_models().add({"", {}, nullptr}), std::invalid_argument);
}

TEST(LinkModels, RegisteredModelIsUsableFromAScenarioFile) {
  const test::TraceRun run = test::run_text(with_link("{model: fragile, hardened: [1]}"));
  const LinkModel& link = run.scenario.game->link;
  EXPECT_STREQ(to_string(link.kind()), fragile.name.c_str());
  EXPECT_FALSE(link.is_up(0, JamLevel::normal, true));  // not hardened: a boost does not help
  EXPECT_TRUE(link.is_up(1, JamLevel::normal, true));
  EXPECT_FALSE(link.is_up(1, JamLevel::strong, true));
  EXPECT_EQ(run.events.front()["link"], "fragile") << run.lines.front();
  // Step 0: both edges jammed normally and both recovered; only the hardened one stays up.
  EXPECT_EQ(test::ints(run.step(0)["active"]), std::vector<int>{1}) << run.step(0).dump();
}

TEST(LinkModels, UnknownModelListsTheRegisteredNames) {
  EXPECT_THAT(load_error(with_link("{model: wifi}")),
              HasSubstr("expected one of binary, sinr, fragile, got 'wifi'"));
}

TEST(LinkModels, KeyOfAnotherModelIsRefusedNamingTheModelsThatTakeIt) {
  EXPECT_THAT(load_error(with_link("{model: fragile, noise: 1}")),
              HasSubstr("only the sinr link model takes this key (this one is fragile)"));
  EXPECT_THAT(load_error(with_link("{model: binary, hardened: [0]}")),
              HasSubstr("only the fragile link model takes this key (this one is binary)"));
}

}  // namespace
}  // namespace jamsim
