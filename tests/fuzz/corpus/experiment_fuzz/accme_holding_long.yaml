# Not a thesis figure: fig6_9's ACCME and ACCME-R (the same configs) run past the quick
# profile's 5 iterations, for the thesis's holding-pattern claims (§6.3.2: ACCME learns it;
# ACCME-R ends slightly below ACCME). The thesis's x-axis runs to 35 iterations.
id: accme_holding_long
title: "Quadrocopter holding pattern: ACCME and ACCME-R over 15 iterations"
thesis_figure: "none (fig. 6.9's ACCME claims, measured further)"
panel_c: support_size
caption: >-
  fig6_9's ACCME-Top40Max and ACCME-R-Top40Max runs, unchanged, for 15 iterations (the quick
  fig6_9 stops at 5). Panel (c) is |C|.
reference_return: 60
reference_grid_points: 0   # 13-d state
base:
  mdp: {name: quad_holding, noise: true}
  kernel:
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01]
    state_bandwidth: 1.25                    # σ_S (Table 5.1)
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: accme, label: "ACCME-Top40Max", config: {algorithm: accme, model: {top_n: 40, learning_rate: 0.0001}}}
  - {name: accme_r, label: "ACCME-R-Top40Max", config: {algorithm: accme_r, model: {top_n: 40, learning_rate: 0.0001}}}
profiles:
  quick: {seeds: 1, iterations: 15}
  full: {seeds: 20, iterations: 35}
