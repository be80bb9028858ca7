# The mirror of Case 1: the defender has the longer horizon and the shorter period (h^D = 3,
# T^D = 1), the attacker the shorter horizon and the longer period (h^A = 2, T^A = 2). Energies,
# costs, graph and x0 as in paper-case-1.yaml.
name: mirror-defender-longer
description: "Mirror of Case 1: h^A=2, T^A=2, h^D=3, T^D=1"
steps: 150
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
utility: {a: 1, b: 0}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 1.5, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 2
  period: 2
defender:
  strategy: rolling-horizon
  energy: {kappa: 1.5, rho: 1.5}
  cost: {recover: 1}
  horizon: 3
  period: 1
