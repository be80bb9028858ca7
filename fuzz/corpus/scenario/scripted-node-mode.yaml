# A scripted node attacker on the Fig. 2 graph (agent 0 hangs on agent 1 of the triangle 1-2-3):
# strongly jamming node 1 cuts every edge at it; normally jamming node 3 takes down edges (2,3)
# and (1,3), which the scripted defender can recover. Node costs are per node.
name: scripted-node-mode
description: "Scripted node-mode attacker and scripted defender on the Fig. 2 graph"
steps: 10
network:
  agents: [a, b, c, d]
  edges: [[a, b], [b, c], [c, d], [b, d]]
  weights: 0.2
  x0: [0, 2, 5, 9]
attacker:
  mode: node
  strategy: scripted
  energy: {kappa: 4, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, strong: [b]}
    - {k: 1, normal: [d]}
    - {k: 2, normal: [b], strong: [d]}
    - {k: 4, normal: [c]}
defender:
  strategy: scripted
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  script:
    - {k: 1, recover: [2]}
    - {k: 4, recover: [1, 2]}
