mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
kernel:
  state_scaling: [1, 100]
  state_action_scaling: [1, 100, 0.04]
  state_bandwidth: 0.5
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
algorithm: dccme
model: {delta: 0.01}
experiment: fig6_6
seed: 1
iterations: 10

%%
seed=3
iterations=2
