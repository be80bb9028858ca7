# An attacker that re-plans at irregular, explicitly listed steps (each gap within its horizon);
# after its last decision it plays that decision's window to its end and then does nothing, so
# the swarm reaches consensus once the attacker stops.
name: explicit-schedule
description: "Explicit attacker schedule [0, 1, 4, 6, 9], h^A=3; defender periodic T=2, h=2"
steps: 40
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
attacker:
  strategy: rolling-horizon
  energy: {kappa: 1.5, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 3
  schedule: [0, 1, 4, 6, 9]
defender:
  strategy: rolling-horizon
  energy: {kappa: 0.5, rho: 0.5}
  cost: {recover: 1}
  horizon: 2
  period: 2
