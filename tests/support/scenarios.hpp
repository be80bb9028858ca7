// Scenario texts that several test files play (one copy each): three agents on a line, and the
// two scripted players of the run-level tests, whose scripts are all that differ between them.
#pragma once

#include <string>

namespace jamsim::test {

// A scenario's network section: agents 0-1-2 on a line, x0 = [1, 2, 4]. A test may append keys
// of its own (indented by two spaces), e.g. "  link: {model: sinr}\n".
inline const std::string kLineOfThree = R"(network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
)";

// "name: NAME\nsteps: STEPS\n" and kLineOfThree, ready for the players' sections.
inline std::string line_of_three(const std::string& name, int steps) {
  return "name: " + name + "\nsteps: " + std::to_string(steps) + "\n" + kLineOfThree;
}

// Both players scripted, with the energies and costs the scripted tests use (attacker kappa 10,
// rho 1, costs 1 and 2; defender kappa 5, rho 1, recovery 1). Each script is its list's lines,
// as "    - {k: 1, normal: [0]}\n".
inline std::string scripted_players(const std::string& attacker_script,
                                    const std::string& defender_script) {
  return R"(attacker:
  strategy: scripted
  energy: {kappa: 10, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
)" + attacker_script +
         R"(defender:
  strategy: scripted
  energy: {kappa: 5, rho: 1}
  cost: {recover: 1}
  script:
)" + defender_script;
}

}  // namespace jamsim::test
