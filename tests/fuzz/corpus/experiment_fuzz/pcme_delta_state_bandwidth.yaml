# Not a thesis figure: why the delta model does not beat the vanilla one in fig4_4.
# Each pair is fig4_4's lstd_g96_w01 (the thesis's best setting: LSTD, gamma_fit 0.96, omega
# 0.1), with phi's bandwidth sigma_S at fig4_4's 0.5 and wider. One cart-pole step moves the
# state by about 1.8 sigma_S at 0.5 (scaled metric), so phi(s') - phi(s), the delta model's
# target, carries more energy than phi(s) itself; at sigma_S 1 and 2 it carries about 0.5 and
# 0.2 of it (scripts/pcme_delta_target.py).
id: pcme_delta_state_bandwidth
title: "Cart-pole: PCME delta against vanilla as phi's bandwidth widens"
thesis_figure: "none (the fig. 4.4 delta/vanilla shortfall, measured)"
caption: >-
  fig4_4's LSTD, gamma_fit 0.96, omega 0.1 pair (fixed 15 x 15 phi over fig4_4's box, psi's
  bandwidth by fig4_4's CV), delta and vanilla, with phi's bandwidth sigma_S 0.5 (fig4_4's), 1
  or 2. The wider phi is, the less of phi(s') the delta target phi(s') - phi(s) leaves to fit.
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
  - {name: delta_sigma_s_05, label: "delta, sigma_S 0.5 (fig4_4)", same_as: fig4_4/lstd_g96_w01_delta}
  - {name: vanilla_sigma_s_05, label: "vanilla, sigma_S 0.5 (fig4_4)", same_as: fig4_4/lstd_g96_w01_vanilla}
  - {name: delta_sigma_s_1, label: "delta, sigma_S 1", config: {algorithm: pcme, kernel: {state_bandwidth: 1}, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}}}
  - {name: vanilla_sigma_s_1, label: "vanilla, sigma_S 1", config: {algorithm: pcme, kernel: {state_bandwidth: 1}, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500}}}
  - {name: delta_sigma_s_2, label: "delta, sigma_S 2", config: {algorithm: pcme, kernel: {state_bandwidth: 2}, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}}}
  - {name: vanilla_sigma_s_2, label: "vanilla, sigma_S 2", config: {algorithm: pcme, kernel: {state_bandwidth: 2}, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500}}}
profiles:
  quick: {seeds: 3, iterations: 10}
  full: {seeds: 20, iterations: 35}
