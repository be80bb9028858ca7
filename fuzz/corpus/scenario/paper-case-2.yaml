# The paper's section VI, Case 2: both players look two steps ahead and re-plan every other
# step (h = T = 2 for both). The paper gives neither x0 nor
# the weights; these are jamsim's choice (x0 = [1, 2, 4], all weights 0.25).
name: paper-case-2
description: "Paper Case 2: h^A=h^D=T^A=T^D=2 on a path of three agents"
steps: 150
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
  link: {model: binary}
utility: {a: 1, b: 0}
attacker:
  mode: edge
  strategy: rolling-horizon
  energy: {kappa: 1.5, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 2
  period: 2
defender:
  strategy: rolling-horizon
  energy: {kappa: 0.5, rho: 0.5}
  cost: {recover: 1}
  horizon: 2
  period: 2
