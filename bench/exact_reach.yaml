# bench/exact_reach.py's scenario: the exact planner on a random connected graph with the paper's
# energies and costs (section VI: kappa^A = rho^A = 1.5, kappa^D = rho^D = 0.5, strong 2, normal 1,
# recover 1, b = 0) and Case 1's timing (h^A = 3, T^A = 1; h^D = 2, T^D = 2), 50 steps. The script
# sets network.generate.agents, .p and .seed per run (--set) and keeps the seeds whose graph has the
# wanted number of edges.
name: exact-reach
description: "Exact planner reach: erdos-renyi graph, the paper's energies, h^A=3, h^D=2"
steps: 50
network:
  generate:
    kind: erdos-renyi
    agents: 20
    p: 0.184
    seed: 1
    connect: resample
  weights: metropolis
  x0: {uniform: [0, 10], seed: 3}
  link: {model: binary}
utility: {a: 1, b: 0}
attacker:
  mode: edge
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
planner: {method: exact, threads: 1}
