# Look-ahead alone: both players re-plan every step (T^A = T^D = 1) on the paper's Case 1 swarm,
# and the horizons h^A, h^D range over 1..5. Four replications draw x0 afresh.
name: horizon-grid
scenario: ../scenarios/paper-case-1.yaml
set: {steps: 150, attacker.period: 1, defender.period: 1}
grid:
  attacker.horizon: {range: [1, 5]}
  defender.horizon: {range: [1, 5]}
replications: 4
seed: 17
random:
  network.x0: {uniform: [0, 5]}
