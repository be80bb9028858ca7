# The run benchmark's swarm: ten agents on a ring with five chords (15 edges), case 1's timing
# (h^A = 3, h^D = 2, T^A = 1, T^D = 2) and the agent-group index in the utility.
name: swarm-10
description: "Ten agents, 15 edges; attacker h=3 re-planning every step, defender h=2 every other"
steps: 100
network:
  agents: 10
  edges: [[0, 1], [1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9], [9, 0],
          [0, 5], [2, 7], [1, 4], [3, 8], [6, 9]]
  weights: 0.2
  x0: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
  link: {model: binary}
utility: {a: 1, b: 0.5}
attacker:
  mode: edge
  strategy: rolling-horizon
  energy: {kappa: 1.5, rho: 1.5}
  cost: {normal: 1, strong: 2}
  horizon: 3
  period: 1
defender:
  strategy: rolling-horizon
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  horizon: 2
  period: 2
