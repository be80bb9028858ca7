# Staggered decisions: the paper's Case 1 swarm (its graph, energies and costs) with both players
# re-planning every 4 steps over 4-step horizons, and each player's offset in 0..3, so the defender
# plans with the attacker or 1, 2 or 3 steps after it (mod 4). Condition (a) then holds exactly
# where the offsets are equal (docs/analysis.md, "Offsets"). Three replications draw x0 afresh.
name: offset-grid
scenario: ../scenarios/paper-case-1.yaml
set: {steps: 150, attacker.period: 4, attacker.horizon: 4, defender.period: 4, defender.horizon: 4}
grid:
  attacker.offset: {range: [0, 3]}
  defender.offset: {range: [0, 3]}
replications: 3
seed: 5
random:
  network.x0: {uniform: [0, 5]}
