# The paper's Case 1 with the swarm in another process: examples/external_swarm.py gets the active
# links of every step from jamsim and answers with the agents' next states. See README,
# "Co-simulation":
#   python3 examples/external_swarm.py unix:/tmp/jamsim-swarm.sock &
#   build/jamsim run examples/external-swarm.yaml
name: external-swarm
description: "Paper Case 1; the swarm is an external Python process"
steps: 40
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
  dynamics: external
  endpoint: "unix:/tmp/jamsim-swarm.sock"
  join_timeout: 30
  reply_timeout: 5
attacker:
  strategy: rolling-horizon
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
