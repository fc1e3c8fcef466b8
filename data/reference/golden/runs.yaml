# The CI regression on reported returns (tests/pipelines/golden_regression_test.cc, layers in
# pipelines/golden.h): groups MDP × algorithm, each run for seeds 1..N, whose results.csv rows
# are kept in <group>.csv beside this file and the band of their seed-mean returns in
# <group>.band.json. `make golden` regenerates them; see the README ("The regression on
# returns"). Settings are fig3_1's and fig3_2's, shortened to 8 iterations (1600 samples) and 10
# evaluation episodes so a group of 8 seeds takes about a minute on one core.
bases:
  mountain_car:
    mdp: {name: mountain_car, noise: true, action_repeat: 5}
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
seeds: 8                # each group runs seeds 1..8
checkpoints: [4, 8]     # iterations (800 and 1600 samples) whose seed-mean return the band holds
band_width: 5           # the band's half-width in standard errors of that mean
