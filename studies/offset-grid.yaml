# Staggered decisions: on the offsets scenario's ring of four agents both players re-plan every
# 3 steps over 3-step horizons, and each player's offset ranges over 0..2, so the defender plans
# before, with or after the attacker. Replications vary the defender's recovery cost.
name: offset-grid
scenario: ../scenarios/offsets.yaml
set: {steps: 90, attacker.period: 3, defender.period: 3}
grid:
  attacker.offset: {range: [0, 2]}
  defender.offset: {range: [0, 2]}
replications: 3
seed: 5
random:
  defender.cost.recover: {choice: [0.5, 1, 2]}
