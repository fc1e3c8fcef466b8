# One run of KS on cart-pole: `cmerl run --config THIS --out out/ks_cp`.
experiment: example
algorithm: ks
seed: 1
iterations: 20
mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
kernel:
  state_scaling: [1, 0.25]
  state_action_scaling: [1, 0.25, 0.0001]
  state_bandwidth: 0.5
model: {}          # e.g. {bandwidth: 0.2} fixes σ_SA and skips cross-validation
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
