# A generated swarm: 30 agents placed uniformly in the unit square, linked when within 0.24 of
# each other (seed 5 gives a disconnected graph, so resample keeps seed 6: 2 tries, 48 edges), with
# the SINR model's gains taken from the geometry and a jammer at the centre of the square. Edges
# near the jammer are lost to normal jamming even when boosted (`jamsim validate` counts them);
# those far from it a boost restores, so the attacker learns to jam near itself. The horizons are
# short so that the exact planner stays quick on 48 edges.
name: swarm-30-sinr
description: "Generated geometric swarm, 30 agents, SINR gains from positions, jammer at the centre"
steps: 40
network:
  generate: {kind: geometric, agents: 30, radius: 0.24, seed: 5, connect: resample}
  weights: metropolis
  x0: {uniform: [0, 10], seed: 3}
  link: {model: sinr, path_loss: 2, jammer: [0.5, 0.5], noise: 1, tx_power: 1, boost_power: 20,
         jam_normal: 4, jam_strong: 40, threshold: 4}
utility: {a: 1, b: 0}
attacker:
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 3}
  horizon: 2
  period: 2
defender:
  strategy: rolling-horizon
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  horizon: 1
  period: 1
