# Not a thesis figure: PCME's seconds beside CME-Schur-L1ProjSparse's at the same n (the
# thesis's Table 7.1 gives PCME's cost as |B| and the feature count, not n).
id: pcme_seconds
title: "Cart-pole: PCME's seconds against CME-Schur-L1ProjSparse's"
thesis_figure: "none (§4.4.1, Table 7.1)"
caption: >-
  PCME in the thesis's best setting (delta model, LSTD, omega 0.1, gamma_fit 0.96, fixed 15 x 15
  phi, |B| <= 500) and CME-Schur-L1ProjSparse, 200 new transitions per iteration to 4000. The
  stage table gives each component's log-log growth in n (n >= 1000).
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
  - {name: pcme, label: "PCME (delta, LSTD, omega 0.1, gamma_fit 0.96)", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}}}
  - {name: cme_schur_l1proj, label: "*CME-Schur-L1ProjSparse", config: {algorithm: cme_schur_l1proj}}
profiles:
  quick: {seeds: 1, iterations: 20}
  full: {seeds: 20, iterations: 35}
