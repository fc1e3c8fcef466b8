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
  state_bandwidth: 1.0
loop:
  horizon: 100
  gamma: 0.99
  epsilon: 0.3
  eval_episodes: 20
algorithm: dqn
model:
  hidden:
    - 25
    - 50
    - 100
    - 200
    - 300
    - 500
  target_refresh: 2000
experiment: fig7_4
seed: 1
iterations: 4

%%
seed=3
iterations=2
