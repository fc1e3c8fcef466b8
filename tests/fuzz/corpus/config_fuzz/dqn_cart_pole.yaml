mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
kernel:
  state_scaling: [1, 0.25]
  state_action_scaling: [1, 0.25, 0.0001]
  state_bandwidth: 0.5
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
algorithm: dqn
model: {updates_per_transition: 1}
experiment: figA_2_cp
seed: 1
iterations: 20

%%
seed=3
iterations=2
