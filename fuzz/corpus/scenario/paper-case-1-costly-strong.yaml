# Case 1's timing (h^A=3, h^D=2, T^A=1, T^D=2) with strong jamming at 3 and the defender's supply
# at 1 per step (kappa^D stays 0.5, as in Case 1; jamsim warns that kappa < rho): the defender can
# afford to recover, and its open-loop commitments meet an attacker that re-plans every step and
# dodges them, so half of what the defender spends is wasted.
name: paper-case-1-costly-strong
description: "Case 1 timing with a costlier strong jam (3) and a richer defender (rho 1)"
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
  cost: {normal: 1, strong: 3}
  horizon: 3
  period: 1
defender:
  strategy: rolling-horizon
  energy: {kappa: 0.5, rho: 1}
  cost: {recover: 1}
  horizon: 2
  period: 2
