# Not a thesis figure: why CCME-LassoSparse plans 51 on KS's cart-pole data (contraction_study)
# but stays near 25 in its own loop (fig5_2). Each run changes one thing against fig5_2's CCME.
id: ccme_cart_pole_loop
title: "Cart-pole: CCME-LassoSparse in the loop, one change per run"
thesis_figure: "none (the fig. 5.2 shortfall, measured)"
caption: >-
  fig5_2's CCME-LassoSparse (delta 0.1, |B| <= 500), with one change per run: the basis
  bandwidth fixed at the CME's CV point 0.324 or KS's 0.136 (one-point sigma grids, so no
  bandwidth CV); the clip contraction instead of the lasso. KS and a second seed of
  fig5_2's CCME separate the model from the seed (every seed-1 run shares its first 200
  transitions).
reference_return: 50
base:
  mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
  kernel:
    state_scaling: [1, 0.25]
    state_action_scaling: [1, 0.25, 0.0001]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: ks, label: "KS (its CV), the same seed", config: {algorithm: ks}}
  - name: ccme
    label: "CCME-LassoSparse as in fig5_2, seeds 1 and 2"
    config: {algorithm: ccme, model: {delta: 0.1, max_basis: 500}}
    profiles: {quick: {seeds: 2, iterations: 20}, full: {seeds: 5, iterations: 20}}
  - {name: ccme_sigma_0324, label: "CCME-LassoSparse, sigma_SA fixed 0.324", config: {algorithm: ccme, model: {delta: 0.1, max_basis: 500, cv_bandwidth_min: 0.3237394014347626, cv_bandwidth_max: 0.3237394014347626, cv_bandwidth_count: 1}}}
  - {name: ccme_sigma_0136, label: "CCME-LassoSparse, sigma_SA fixed 0.136", config: {algorithm: ccme, model: {delta: 0.1, max_basis: 500, cv_bandwidth_min: 0.13572088082974532, cv_bandwidth_max: 0.13572088082974532, cv_bandwidth_count: 1}}}
  - {name: ccme_clip, label: "CCME, clip and renormalise", config: {algorithm: ccme_clip, model: {delta: 0.1, max_basis: 500}}}
profiles:
  quick: {seeds: 1, iterations: 20}
  full: {seeds: 5, iterations: 20}
