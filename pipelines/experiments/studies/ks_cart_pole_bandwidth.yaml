# Not a thesis figure: what keeps KS below cart-pole's line (`ch3_cp_ks_line` fails). fig3_2's
# KS cross-validates σ_SA on the thesis's 10-point grid (0.01 … 25, a factor 2.4 apart) and
# picks 0.136 from the third fit on; the grid DP allows 52.7 (`cmerl optimum --mdp cart_pole`).
# Here σ_SA is fixed at points between the grid's 0.057 and 0.324 (no CV: a seed takes seconds),
# and one run cross-validates on a finer grid over the same span, which asks whether the CV's
# own loss would choose the σ that plans best if the grid offered it.
id: ks_cart_pole_bandwidth
title: "Cart-pole: KS against its bandwidth"
thesis_figure: "none (the fig. 3.2 KS shortfall, measured)"
caption: >-
  Explorative pseudo-PI with KS on cart-pole as in fig3_2, σ_SA by fig3_2's CV (its own runs),
  fixed, or by the same CV on six log-spaced points from 0.04 to 0.2.
reference_return: 50
base:
  mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
  kernel:
    state_scaling: [1, 0.25]                 # M_S = diag(1, 1/4)
    state_action_scaling: [1, 0.25, 0.0001]  # M_SA = diag(1, 1/4, 1/10000)
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: ks_cv, label: "σ_SA by CV on the thesis's grid (fig3_2)", same_as: fig3_2/ks}
  - {name: ks_cv_fine, label: "σ_SA by CV on 0.04 … 0.2 (6 points)", config: {algorithm: ks, model: {cv_bandwidth_min: 0.04, cv_bandwidth_max: 0.2, cv_bandwidth_count: 6}}}
  - {name: ks_0057, label: "σ_SA 0.057 (a grid point)", config: {algorithm: ks, model: {bandwidth: 0.057}}}
  - {name: ks_008, label: "σ_SA 0.08", config: {algorithm: ks, model: {bandwidth: 0.08}}}
  - {name: ks_010, label: "σ_SA 0.1", config: {algorithm: ks, model: {bandwidth: 0.1}}}
  - {name: ks_0136, label: "σ_SA 0.136 (the CV's pick)", config: {algorithm: ks, model: {bandwidth: 0.136}}}
  - {name: ks_020, label: "σ_SA 0.2", config: {algorithm: ks, model: {bandwidth: 0.2}}}
profiles:
  # 10 seeds: a seed's final return spreads by about ±3 here. In the committed quick seeds'
  # timings.csv (beside other jobs) a fixed-σ seed took about 10 s, a fine-grid CV seed 136 s.
  quick: {seeds: 10, iterations: 20}   # 4000 samples
  full: {seeds: 20, iterations: 35}
