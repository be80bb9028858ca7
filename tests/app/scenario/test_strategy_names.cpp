// The strategies a scenario may name come from one table: the loader accepts each of them and
// lists exactly them when a name is unknown.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/strategy_names.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;

std::string waste_with_attacker(const std::string& strategy) {
  std::ifstream in(std::string(JAMSIM_SOURCE_DIR) + "/scenarios/scripted-waste.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "strategy: scripted";
  s.replace(s.find(from), from.size(), "strategy: " + strategy);
  return s;
}

std::string load_error(const std::string& yaml) {
  const fs::path path = fs::temp_directory_path() / "jamsim-strategy-names.yaml";
  std::ofstream(path) << yaml;
  std::string message;
  try {
    (void)load_scenario(path.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  fs::remove(path);
  return message;
}

TEST(StrategyNames, UnknownStrategyListsTheRegisteredNames) {
  const std::string message = load_error(waste_with_attacker("nonsense"));
  ASSERT_NE(message.find("attacker.strategy"), std::string::npos) << message;
  for (const StrategyName& s : strategy_names())
    EXPECT_NE(message.find(s.name), std::string::npos) << s.name << " missing from: " << message;
}

TEST(StrategyNames, EveryRegisteredNameMapsToItsKindAndBack) {
  for (const StrategyName& s : strategy_names()) {
    EXPECT_EQ(strategy_kind(s.name), s.kind);
    EXPECT_STREQ(to_string(s.kind), s.name);
  }
  EXPECT_FALSE(strategy_kind("nonsense").has_value());
}

}  // namespace
}  // namespace jamsim
