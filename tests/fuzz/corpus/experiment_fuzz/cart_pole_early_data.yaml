# Not a thesis figure: the mechanism behind fig5_2's shortfall, measured. In their own loops
# CCME (every contraction, every sigma_SA tried: ccme_cart_pole_loop) and CME-Schur-L1ProjSparse
# spin the pole (|theta'| > 6 in ~70 % of their 4000 transitions, < 1 % near upright and slow)
# from the first iteration on; KS spins too at first but leaves that basin after ~400 samples.
# Here every model plans once from the same early data: KS's first 800 transitions
# (data/reference/offline/cart_pole_ks_800.csv), plus 200 from pi_0, as contraction_study does
# with KS's 4000.
id: cart_pole_early_data
title: "Cart-pole, KS's first 800 transitions: which models plan out of the spinning basin"
thesis_figure: "none (the fig. 5.2 shortfall, measured)"
layout: table
caption: >-
  One planning step on the same 800 early KS transitions (plus 200 from pi_0), evaluated over
  100 episodes. A return near 30 is the spinning policy (mean reward ~0.5); the balancing
  policy earns ~50.
reference_return: 50
base:
  data: {initial: data/reference/offline/cart_pole_ks_800.csv}
  mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
  kernel:
    state_scaling: [1, 0.25]
    state_action_scaling: [1, 0.25, 0.0001]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 100}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: ks, label: "Kernel smoothing (its CV)", claim: "KS's own loop leaves the basin here", config: {algorithm: ks}}
  - {name: cme_schur_l1proj, label: "CME-Schur-L1ProjSparse (its CV)", claim: "Fig. 3.2", config: {algorithm: cme_schur_l1proj}}
  - {name: cme_schur_clip, label: "CME-Schur, clip and renormalise (addition)", claim: "none (not in the thesis)", config: {algorithm: cme_schur_clip}}
  - name: ccme
    label: "CCME-LassoSparse (delta 0.1, |B| <= 500; second fit)"
    claim: "Fig. 5.2"
    config: {algorithm: ccme, model: {delta: 0.1, max_basis: 500}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
  - name: ccme_clip
    label: "CCME, clip (addition; second fit)"
    claim: "none (not in the thesis)"
    config: {algorithm: ccme_clip, model: {delta: 0.1, max_basis: 500}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
profiles:
  quick: {seeds: 1, iterations: 1}
  full: {seeds: 5, iterations: 1}
