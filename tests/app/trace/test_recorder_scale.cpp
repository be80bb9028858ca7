// What keeps a long run on a large swarm within bounds (docs/performance.md, "Kernel scale"): the
// recorder holds only the summary window's steps, whatever the run's length, and a step record of
// a graph past 64 edges grows with what was jammed, not with the graph's edges.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "agents/process/link_layer_process.hpp"
#include "agents/process/swarm_process.hpp"
#include "app/trace/recorder.hpp"
#include "sim/kernel.hpp"
#include "support/run.hpp"

namespace jamsim {
namespace {

std::string unplayed(const std::string& generate, int steps, const std::string& extra = "") {
  return "name: scale\nsteps: " + std::to_string(steps) + "\nnetwork:\n  generate: " + generate +
         "\n  weights: metropolis\n  x0: {uniform: [0, 10], seed: 3}\n" + extra +
         "attacker: {strategy: none}\ndefender: {strategy: none}\n";
}

TEST(RecorderScale, RetainsOnlyTheSummaryWindowOfALongRun) {
  const Step steps = 400;
  const Scenario s = parse_scenario(
      unplayed("{kind: ring, agents: 100}", static_cast<int>(steps), "summary: {window: 7}\n"),
      "test.yaml");
  Kernel kernel(steps);
  LinkLayerProcess links(s.game->link);
  SwarmProcess swarm(s.game->graph, s.x0);
  Recorder recorder(s, steps, TraceHeader{}, nullptr, nullptr);
  links.attach(kernel);
  swarm.attach(kernel);
  recorder.attach(kernel);
  kernel.run();
  ASSERT_EQ(recorder.summary().steps, steps);
  // The window's 7 active sets and the step before it: not one set per step of the run.
  EXPECT_LE(recorder.retained_steps(), 8u);
  EXPECT_EQ(recorder.summary().window_length, 7);
  EXPECT_EQ(recorder.summary().clusters.size(), 1u);  // nothing jammed: the ring is up
}

// The step record without its states `x`, which are O(n d) by design (docs/trace.md).
std::size_t bytes_besides_states(const test::TraceRun& run, Step k) {
  nlohmann::json step = run.step(k);
  step.erase("x");
  return step.dump().size();
}

TEST(RecorderScale, StepRecordOfAGraphPastSixtyFourEdgesDoesNotListItsEdges) {
  // 30 agents: a ring (30 edges, `active` listed) and the complete graph (435 edges, `down`).
  const auto ring = test::run_text(unplayed("{kind: ring, agents: 30}", 3));
  const auto complete = test::run_text(unplayed("{kind: complete, agents: 30}", 3));
  EXPECT_TRUE(ring.step(2).contains("active"));
  const nlohmann::json step = complete.step(2);
  EXPECT_FALSE(step.contains("active"));
  EXPECT_EQ(step["down"], nlohmann::json::array());
  // Besides x, the complete graph's record is shorter than the ring's (an empty `down` against
  // 30 listed edges), far from the 435 numbers an `active` would list.
  EXPECT_LT(bytes_besides_states(complete, 2), 400u);
  EXPECT_LT(bytes_besides_states(complete, 2), bytes_besides_states(ring, 2));
}

}  // namespace
}  // namespace jamsim
