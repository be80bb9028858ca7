# A generated swarm of 100 agents, uniform in the unit square and linked within 0.15 of each other
# (seed 7 draws a disconnected graph; resample keeps seed 14 after 8 tries: 307 edges, degrees
# 1..12), past the exact planner's 64 edges. Both players plan with method restricted, an exact
# search over the moves of the 16 best-scoring edges, on a local view of the graph (docs/planner.md,
# "Past 64 edges"). The paper's timing: attacker h = 3, T = 1; defender h = 2, T = 2; budgets of
# 2-3 edges a step. The benchmark of issue 18 runs it for 1000 steps:
#   jamsim run scenarios/swarm-100-geometric.yaml --steps 1000 [--set planner.threads=2]
name: swarm-100-geometric
description: "Generated geometric swarm, 100 agents and 307 edges, restricted planners for both players"
steps: 100
network:
  generate: {kind: geometric, agents: 100, radius: 0.15, seed: 7, connect: resample}
  weights: metropolis
  x0: {uniform: [0, 10], seed: 3}
utility: {a: 1, b: 0}
planner: {method: restricted, moves: 16}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 3, rho: 2.5}
  cost: {normal: 1, strong: 3}
  horizon: 3
  period: 1
defender:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 2}
  cost: {recover: 1}
  horizon: 2
  period: 2
