# Node attacks (paper Remark 1) on the paper's Fig. 2 graph: agent 0 hangs on agent 1 of the
# triangle 1-2-3. Jamming a node jams every edge at it; a strongly jammed node's edges cannot be
# recovered. Costs are per node.
name: node-attack-fig2
description: "Node-mode rolling-horizon attacker on the Fig. 2 graph"
steps: 60
network:
  agents: 4
  edges: [[0, 1], [1, 2], [2, 3], [1, 3]]
  weights: 0.2
  x0: [0, 2, 5, 9]
utility: {a: 1, b: 0}
attacker:
  mode: node
  strategy: rolling-horizon
  energy: {kappa: 2, rho: 2}
  cost: {normal: 1, strong: 2.5}
  horizon: 2
  period: 1
defender:
  strategy: rolling-horizon
  energy: {kappa: 1, rho: 1}
  cost: {recover: 1}
  horizon: 2
  period: 2
