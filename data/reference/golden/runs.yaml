# The CI regression on reported returns (tests/pipelines/golden_regression_test.cc): a small
# fixed-seed set of runs whose per-iteration returns are kept in <name>.csv beside this file.
# `make golden` regenerates them; see the README ("When to regenerate the goldens").
# Settings are fig3_1's and fig3_2's, shortened to 8 iterations (1600 samples) and 10
# evaluation episodes so the eight runs take about a minute on one core.
bases:
  mountain_car:
    mdp: {name: mountain_car, noise: true, action_repeat: 4}
    kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
    loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 10}
    planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
  cart_pole:
    mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
    kernel: {state_scaling: [1, 0.25], state_action_scaling: [1, 0.25, 0.0001], state_bandwidth: 0.5}
    loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 10}
    planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
iterations: 8
algorithms: [ks, cme_schur_l1proj]
seeds: [1, 2]
