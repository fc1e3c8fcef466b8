# Not a thesis figure: why the delta model loses to the vanilla one in fig4_3. Each
# pair is fig4_3's lstd_g96_w01 (the thesis's best setting), once with psi's bandwidth
# cross-validated as there (it picks 0.847 at the first fit and keeps it) and once fixed at
# 0.349, the grid's next point down and what the same CV picks on 2200 samples.
id: pcme_delta_bandwidth
title: "Mountain car: PCME delta against vanilla, psi's bandwidth cross-validated or fixed"
thesis_figure: "none (the fig. 4.3 delta/vanilla shortfall, measured)"
caption: >-
  fig4_3's LSTD, gamma_fit 0.96, omega 0.1 pair (fixed 15 x 15 phi), delta and vanilla, with
  psi's bandwidth by fig4_3's CV (0.847 in every run here) or fixed at 0.349 (a
  one-point sigma grid). At 0.847 the delta and vanilla models' held-out errors are within
  0.5 % of each other; at 0.349 the delta model's is lower and it plans at the line from its
  first iterations.
reference_return: 40
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
  kernel:
    state_scaling: [1, 100]
    state_action_scaling: [1, 100, 0.04]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {improvements: 10}
runs:
  - {name: delta_cv, label: "delta, psi bandwidth by CV (0.847)", config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: vanilla_cv, label: "vanilla, psi bandwidth by CV (0.847)", config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: delta_0349, label: "delta, psi bandwidth 0.349", config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 200, cv_bandwidth_min: 0.349, cv_bandwidth_max: 0.349, cv_bandwidth_count: 1}}}
  - {name: vanilla_0349, label: "vanilla, psi bandwidth 0.349", config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 200, cv_bandwidth_min: 0.349, cv_bandwidth_max: 0.349, cv_bandwidth_count: 1}}}
profiles:
  quick: {seeds: 3, iterations: 10}
  full: {seeds: 20, iterations: 35}
