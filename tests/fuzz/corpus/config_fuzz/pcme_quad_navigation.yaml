mdp:
  name: quad_navigation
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
    - 0.01
  state_bandwidth: 1.25
loop:
  horizon: 100
  gamma: 0.99
  epsilon: 0.3
  eval_episodes: 20
planner:
  improvements: 10
algorithm: pcme
model:
  brm: true
  fit_gamma: 0.96
  conservative: 0.1
  delta_model: true
  max_basis: 200
  learn_state_features: true
experiment: fig4_7
seed: 1
iterations: 4

%%
seed=3
iterations=2
