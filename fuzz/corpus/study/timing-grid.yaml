# The paper's Case 1 swarm (a path of three agents, its energies and costs) over every period and
# horizon in 1..4 for both players; points with period > horizon are invalid runs (the loader
# refuses them) and show grey in the phase diagrams. Three replications draw x0 afresh.
name: timing-grid
scenario: ../scenarios/paper-case-1.yaml
set: {steps: 150}
grid:
  attacker.period: {range: [1, 4]}
  attacker.horizon: {range: [1, 4]}
  defender.period: {range: [1, 4]}
  defender.horizon: {range: [1, 4]}
replications: 3
seed: 2026
random:
  network.x0: {uniform: [0, 5]}
