# The CI regression on reported returns (tests/pipelines/golden/golden_regression_test.cc, layers in
# pipelines/golden/golden.h): groups MDP × algorithm, each run for seeds 1..N, whose results.csv rows
# are kept in <group>.csv beside this file; the band is computed from them. `make golden` regenerates them; see docs/reproduce.md ("The regression on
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
# The band (pipelines/golden/golden.h): per seed the mean over iterations of each column, then the seed
# mean within t_{1-α/2,7} · √2 · sd/√8 of the golden's: return, the contracted weights' median
# mass (the effective discount), the planner's sweeps (its solver's work, which grows with the
# horizon) and the planned values' mean (the solution's scale, about r̄/(1 − γ·mass)).
band_statistics: [return, mass_median, sweeps, value_mean]
band_alpha: 1.0e-4
