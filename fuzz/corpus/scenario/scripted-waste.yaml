# Scripted players that show wasted recovery energy: the defender commits at step 2 to recover
# edge 1 at steps 2-3 (its period is 2), but the attacker jams edge 1 normally only at step 2 and
# strongly at step 3, so the recovery of step 3 is paid for and wasted. At step 6 the defender
# recovers edge 0, which is not jammed at all: wasted again.
name: scripted-waste
description: "Scripted attacker and defender; two wasted recoveries"
steps: 12
network:
  agents: 3
  edges: [[0, 1], [1, 2]]
  weights: 0.25
  x0: [1, 2, 4]
attacker:
  strategy: scripted
  energy: {kappa: 2, rho: 1}
  cost: {normal: 1, strong: 2}
  script:
    - {k: 0, normal: [1]}
    - {k: 2, normal: [1]}
    - {k: 3, strong: [1]}
    - {k: 6, normal: [1]}
defender:
  strategy: scripted
  energy: {kappa: 1, rho: 0.5}
  cost: {recover: 1}
  horizon: 2
  period: 2
  script:
    - {k: 2, recover: [1]}
    - {k: 3, recover: [1]}
    - {k: 6, recover: [0]}
