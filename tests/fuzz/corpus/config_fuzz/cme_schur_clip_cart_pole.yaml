mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
kernel:
  state_scaling: [1, 0.25]
  state_action_scaling: [1, 0.25, 0.0001]
  state_bandwidth: 0.5
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
algorithm: cme_schur_clip
experiment: fig3_2
seed: 1
iterations: 20

%%
seed=3
iterations=2
