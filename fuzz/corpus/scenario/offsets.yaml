# Staggered decisions: both players re-plan every 2 steps over 3-step horizons, the defender
# one step after the attacker (offset 1), so each always plans against the other's commitments.
# Before its first decision (step 0) the defender does nothing.
name: offsets
description: "Periodic schedules with offsets: T=2, h=3, defender offset 1"
steps: 60
network:
  agents: 4
  edges: [[0, 1], [1, 2], [2, 3], [3, 0]]
  weights: 0.2
  x0: [0, 1, 3, 6]
utility: {a: 1, b: 0.5}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 3
  period: 2
  offset: 0
defender:
  strategy: rolling-horizon
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  horizon: 3
  period: 2
  offset: 1
