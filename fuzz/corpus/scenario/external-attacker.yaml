# The paper's Case 1 with its attacker played by another process: examples/external_attacker.py,
# a greedy Python policy, against jamsim's rolling-horizon defender. See README, "Co-simulation":
#   python3 examples/external_attacker.py unix:/tmp/jamsim-attacker.sock &
#   build/jamsim run examples/external-attacker.yaml
name: external-attacker
description: "Paper Case 1's timing; the attacker is an external Python process"
steps: 40
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
attacker:
  strategy: external
  endpoint: "unix:/tmp/jamsim-attacker.sock"
  join_timeout: 30
  reply_timeout: 5
  on_error: abort
  energy: {kappa: 1.5, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 3
  period: 1
defender:
  strategy: rolling-horizon
  energy: {kappa: 0.5, rho: 0.5}
  cost: {recover: 1}
  horizon: 2
  period: 2
