# Look-ahead against re-planning: the paper's Case 1 swarm (its graph, energies and costs) with the
# periods of its two cases, (T^A, T^D) = (1, 2) (Case 1) and (2, 2) (Case 2), zipped, and every
# horizon h^A, h^D in 1..6 for each; points with period > horizon are invalid runs (grey). Under
# Case 2's periods condition (a) holds exactly where h^D >= h^A; under Case 1's it holds nowhere.
# Four replications draw x0 afresh.
name: horizon-grid
scenario: ../scenarios/paper-case-1.yaml
set: {steps: 150}
grid:
  attacker.horizon: {range: [1, 6]}
  defender.horizon: {range: [1, 6]}
zip:
  attacker.period: [1, 2]
  defender.period: [2, 2]
replications: 4
seed: 17
random:
  network.x0: {uniform: [0, 5]}
