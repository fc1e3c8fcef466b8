mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
kernel:
  state_scaling: [1, 0.25]
  state_action_scaling: [1, 0.25, 0.0001]
  state_bandwidth: 0.5
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
planner: {improvements: 10}
algorithm: pcme
model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}
experiment: fig4_4
seed: 1
iterations: 20

%%
seed=3
iterations=2
