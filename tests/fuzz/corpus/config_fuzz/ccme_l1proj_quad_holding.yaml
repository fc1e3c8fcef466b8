mdp:
  name: quad_holding
  noise: true
kernel:
  state_scaling:
    - 0.2
    - 0.2
    - 0.2
    - 0.01
    - 0.01
    - 0.01
    - 1
    - 1
    - 1
    - 0.01
    - 0.01
    - 0.01
    - 0
  state_action_scaling:
    - 0.2
    - 0.2
    - 0.2
    - 0.01
    - 0.01
    - 0.01
    - 1
    - 1
    - 1
    - 0.01
    - 0.01
    - 0.01
    - 0
    - 0.01
    - 0.01
  state_bandwidth: 1.25
loop:
  horizon: 100
  gamma: 0.99
  epsilon: 0.3
  eval_episodes: 20
planner:
  evaluation: auto
  tolerance: 1.0e-06
  improvements: 10
algorithm: ccme_l1proj
model:
  delta: 0.4
  max_basis: 500
experiment: fig5_4
seed: 1
iterations: 4

%%
seed=3
iterations=2
