# Not a thesis figure: fig4_4's shortfalls against psi's bandwidth. On cart-pole the
# CV picks psi's bandwidth 2.06 or 5 (the grid's two widest) in every fit of every fig4_4 run;
# planned once on KS's 4000 transitions (pcme_good_data) the delta model reaches the line at
# 0.847 and 0.349 and not at 2.06. Here the thesis's best pair runs its own loop with psi fixed.
id: pcme_cart_pole_psi
title: "Cart-pole: PCME delta against vanilla in the loop, psi's bandwidth cross-validated or fixed"
thesis_figure: "none (the fig. 4.4 shortfalls, measured)"
caption: >-
  fig4_4's LSTD, gamma_fit 0.96, omega 0.1 pair (fixed 15 x 15 phi, sigma_S 0.5), delta and
  vanilla, with psi's bandwidth by fig4_4's CV (fig4_4's own runs) or fixed at 0.847 or 0.349
  (a one-point sigma grid).
reference_return: 50
base:
  mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
  kernel:
    state_scaling: [1, 0.25]
    state_action_scaling: [1, 0.25, 0.0001]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {improvements: 10}
runs:
  - {name: delta_cv, label: "delta, psi bandwidth by CV (fig4_4)", same_as: fig4_4/lstd_g96_w01_delta}
  - {name: vanilla_cv, label: "vanilla, psi bandwidth by CV (fig4_4)", same_as: fig4_4/lstd_g96_w01_vanilla}
  - {name: delta_0847, label: "delta, psi bandwidth 0.847", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500, cv_bandwidth_min: 0.847, cv_bandwidth_max: 0.847, cv_bandwidth_count: 1}}}
  - {name: vanilla_0847, label: "vanilla, psi bandwidth 0.847", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500, cv_bandwidth_min: 0.847, cv_bandwidth_max: 0.847, cv_bandwidth_count: 1}}}
  - {name: delta_0349, label: "delta, psi bandwidth 0.349", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500, cv_bandwidth_min: 0.349, cv_bandwidth_max: 0.349, cv_bandwidth_count: 1}}}
  - {name: vanilla_0349, label: "vanilla, psi bandwidth 0.349", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500, cv_bandwidth_min: 0.349, cv_bandwidth_max: 0.349, cv_bandwidth_count: 1}}}
profiles:
  quick: {seeds: 3, iterations: 10}
  full: {seeds: 20, iterations: 35}
