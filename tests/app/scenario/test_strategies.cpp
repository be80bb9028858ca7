// The strategies a scenario may name come from one registry: the loader accepts each of them and
// lists exactly them when a name is unknown, and a strategy registered by one more line is
// usable from a scenario file like a built-in one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/strategies.hpp"
#include "support/run.hpp"
#include "support/scenarios.hpp"

namespace jamsim {
namespace {

namespace fs = std::filesystem;

// A strategy as a newcomer adds one: this class (its own file, in a real tree) and the one
// registration line below.
class QuietStrategy final : public Strategy {
 public:
  const char* name() const override { return "quiet"; }
  Plan decide(const Snapshot&, int steps) override {
    Plan plan;
    plan.actions.resize(static_cast<std::size_t>(steps));
    plan.expected_opponent.resize(static_cast<std::size_t>(steps));
    return plan;
  }
};

const StrategyEntry& quiet = strategies().add(
    {"quiet", {}, [](const StrategyContext&) { return std::make_unique<QuietStrategy>(); }});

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

TEST(Strategies, UnknownStrategyListsTheRegisteredNames) {
  const std::string message = load_error(waste_with_attacker("nonsense"));
  ASSERT_NE(message.find("attacker.strategy"), std::string::npos) << message;
  for (const std::string& name : strategies().names())
    EXPECT_NE(message.find(name), std::string::npos) << name << " missing from: " << message;
}

TEST(Strategies, BuiltInsAreRegisteredInTheOrderTheLoaderListsThem) {
  const std::vector<std::string> names = strategies().names();
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"rolling-horizon", "scripted", "none", "external"}));
  EXPECT_EQ(no_strategy(), strategies().find("none"));
  EXPECT_EQ(strategies().find("nonsense"), nullptr);
}

TEST(Strategies, RegisteringATakenNameIsRefused) {
  EXPECT_THROW(strategies().add({"scripted", {}, nullptr}), std::invalid_argument);
  EXPECT_THROW(strategies().add({"", {}, nullptr}), std::invalid_argument);
}

TEST(Strategies, RegisteredStrategyIsUsableFromAScenarioFile) {
  const test::TraceRun run = test::run_text(test::line_of_three("quiet-attacker", 6) + R"(attacker:
  strategy: quiet
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  horizon: 2
  period: 2
defender:
  strategy: none
)");
  EXPECT_EQ(run.scenario.attacker.strategy, &quiet);
  EXPECT_EQ(run.events.front()["attacker"]["strategy"], "quiet") << run.lines.front();
  const std::vector<nlohmann::json> decisions = run.decisions("attacker");
  ASSERT_EQ(decisions.size(), 3u);
  for (const nlohmann::json& d : decisions) EXPECT_EQ(d["strategy"], "quiet") << d.dump();
}

}  // namespace
}  // namespace jamsim
