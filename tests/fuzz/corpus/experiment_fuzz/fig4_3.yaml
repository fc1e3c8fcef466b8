# Thesis figure 4.3 (§4.3-4.4): written by scripts/make_pcme_grids.py; edit that.
id: fig4_3
title: "Mountain car: PCME with fixed state features"
thesis_figure: "4.3"
layout: grid
grid_rows: ["gamma_fit 0.96", "gamma_fit 0.98", "gamma_fit 0.99"]
grid_columns: ["BRM (eq. 4.12)", "LSTD (eq. 4.13)"]
caption: >-
  PCME (Alg 11) in explorative PI, 200 new transitions per iteration: psi by matching
  pursuit (|B| <= 200, sigma_SA CV over 8 log-spaced bandwidths in [0.01, 5] at full
  updates 1, 3, 5), phi fixed: 15 x 15 Gaussians (sigma_S 0.5) over the state box; W by ridge (lambda CV over 20
  log-spaced values in [1e-7, 1000]); value weights by BRM or LSTD with lambda CV over
  1e-7..1 (one per decade) at gamma_fit; J_imp = 10 conservative improvements with omega
  (colours); the delta model solid, the vanilla model dashed. The quick profile runs three
  seeds.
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
  - {name: brm_g96_w01_delta, label: "omega 0.1, delta", panel: [0, 0], colour: 0, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: brm_g96_w01_vanilla, label: "omega 0.1, vanilla", panel: [0, 0], colour: 0, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: brm_g96_w04_delta, label: "omega 0.4, delta", panel: [0, 0], colour: 1, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.96, conservative: 0.4, delta_model: true, max_basis: 200}}}
  - {name: brm_g96_w04_vanilla, label: "omega 0.4, vanilla", panel: [0, 0], colour: 1, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.96, conservative: 0.4, delta_model: false, max_basis: 200}}}
  - {name: brm_g96_w10_delta, label: "omega 1, delta", panel: [0, 0], colour: 2, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.96, conservative: 1, delta_model: true, max_basis: 200}}}
  - {name: brm_g96_w10_vanilla, label: "omega 1, vanilla", panel: [0, 0], colour: 2, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.96, conservative: 1, delta_model: false, max_basis: 200}}}
  - {name: lstd_g96_w01_delta, label: "omega 0.1, delta", panel: [0, 1], colour: 0, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: lstd_g96_w01_vanilla, label: "omega 0.1, vanilla", panel: [0, 1], colour: 0, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: lstd_g96_w04_delta, label: "omega 0.4, delta", panel: [0, 1], colour: 1, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.4, delta_model: true, max_basis: 200}}}
  - {name: lstd_g96_w04_vanilla, label: "omega 0.4, vanilla", panel: [0, 1], colour: 1, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.4, delta_model: false, max_basis: 200}}}
  - {name: lstd_g96_w10_delta, label: "omega 1, delta", panel: [0, 1], colour: 2, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 1, delta_model: true, max_basis: 200}}}
  - {name: lstd_g96_w10_vanilla, label: "omega 1, vanilla", panel: [0, 1], colour: 2, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 1, delta_model: false, max_basis: 200}}}
  - {name: brm_g98_w01_delta, label: "omega 0.1, delta", panel: [1, 0], colour: 0, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.98, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: brm_g98_w01_vanilla, label: "omega 0.1, vanilla", panel: [1, 0], colour: 0, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.98, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: brm_g98_w04_delta, label: "omega 0.4, delta", panel: [1, 0], colour: 1, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.98, conservative: 0.4, delta_model: true, max_basis: 200}}}
  - {name: brm_g98_w04_vanilla, label: "omega 0.4, vanilla", panel: [1, 0], colour: 1, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.98, conservative: 0.4, delta_model: false, max_basis: 200}}}
  - {name: brm_g98_w10_delta, label: "omega 1, delta", panel: [1, 0], colour: 2, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.98, conservative: 1, delta_model: true, max_basis: 200}}}
  - {name: brm_g98_w10_vanilla, label: "omega 1, vanilla", panel: [1, 0], colour: 2, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.98, conservative: 1, delta_model: false, max_basis: 200}}}
  - {name: lstd_g98_w01_delta, label: "omega 0.1, delta", panel: [1, 1], colour: 0, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.98, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: lstd_g98_w01_vanilla, label: "omega 0.1, vanilla", panel: [1, 1], colour: 0, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.98, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: lstd_g98_w04_delta, label: "omega 0.4, delta", panel: [1, 1], colour: 1, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.98, conservative: 0.4, delta_model: true, max_basis: 200}}}
  - {name: lstd_g98_w04_vanilla, label: "omega 0.4, vanilla", panel: [1, 1], colour: 1, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.98, conservative: 0.4, delta_model: false, max_basis: 200}}}
  - {name: lstd_g98_w10_delta, label: "omega 1, delta", panel: [1, 1], colour: 2, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.98, conservative: 1, delta_model: true, max_basis: 200}}}
  - {name: lstd_g98_w10_vanilla, label: "omega 1, vanilla", panel: [1, 1], colour: 2, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.98, conservative: 1, delta_model: false, max_basis: 200}}}
  - {name: brm_g99_w01_delta, label: "omega 0.1, delta", panel: [2, 0], colour: 0, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.99, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: brm_g99_w01_vanilla, label: "omega 0.1, vanilla", panel: [2, 0], colour: 0, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.99, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: brm_g99_w04_delta, label: "omega 0.4, delta", panel: [2, 0], colour: 1, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.99, conservative: 0.4, delta_model: true, max_basis: 200}}}
  - {name: brm_g99_w04_vanilla, label: "omega 0.4, vanilla", panel: [2, 0], colour: 1, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.99, conservative: 0.4, delta_model: false, max_basis: 200}}}
  - {name: brm_g99_w10_delta, label: "omega 1, delta", panel: [2, 0], colour: 2, dashed: false, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.99, conservative: 1, delta_model: true, max_basis: 200}}}
  - {name: brm_g99_w10_vanilla, label: "omega 1, vanilla", panel: [2, 0], colour: 2, dashed: true, config: {algorithm: pcme, model: {brm: true, fit_gamma: 0.99, conservative: 1, delta_model: false, max_basis: 200}}}
  - {name: lstd_g99_w01_delta, label: "omega 0.1, delta", panel: [2, 1], colour: 0, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.99, conservative: 0.1, delta_model: true, max_basis: 200}}}
  - {name: lstd_g99_w01_vanilla, label: "omega 0.1, vanilla", panel: [2, 1], colour: 0, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.99, conservative: 0.1, delta_model: false, max_basis: 200}}}
  - {name: lstd_g99_w04_delta, label: "omega 0.4, delta", panel: [2, 1], colour: 1, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.99, conservative: 0.4, delta_model: true, max_basis: 200}}}
  - {name: lstd_g99_w04_vanilla, label: "omega 0.4, vanilla", panel: [2, 1], colour: 1, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.99, conservative: 0.4, delta_model: false, max_basis: 200}}}
  - {name: lstd_g99_w10_delta, label: "omega 1, delta", panel: [2, 1], colour: 2, dashed: false, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.99, conservative: 1, delta_model: true, max_basis: 200}}}
  - {name: lstd_g99_w10_vanilla, label: "omega 1, vanilla", panel: [2, 1], colour: 2, dashed: true, config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.99, conservative: 1, delta_model: false, max_basis: 200}}}
profiles:
  quick: {seeds: 3, iterations: 10}   # 2000 samples (the claim: the line by 1000); 3 seeds: one seed's pairs share its data
  full: {seeds: 20, iterations: 35}
  paper: {seeds: 5, iterations: 10}   # the claims' budget, 2000 samples; the first batch of seeds
