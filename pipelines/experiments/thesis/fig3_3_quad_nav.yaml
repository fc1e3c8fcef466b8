# Thesis figure 3.3 (§3.1.5), its quadrocopter-navigation panel: the exploration ε of the
# second trajectory of each iteration. Same task and kernels as quad_nav_benchmarks.yaml.
id: fig3_3_quad_nav
title: "Quadrocopter navigation: exploration ε of the behaviour policy (CME-Schur-L1ProjSparse)"
thesis_figure: "3.3"
caption: >-
  CME-Schur-L1ProjSparse with ε ∈ {0, 0.15, 0.3, 0.5} for the ε-greedy trajectory of each
  iteration (ε = 0: both trajectories greedy), on the QRSim-like navigation task of
  quad_nav_benchmarks (its choices: 10 simulator steps per decision, 81 actions, target 4 m north
  and 3 m up, light wind and turbulence). The quick profile is one seed of 8 iterations: the
  planner's cost grows as n²·|A| with |A| = 81.
reference_return: 45
reference_grid_points: 0   # no grid-DP optimum (13-d state)
base:
  mdp: {name: quad_navigation, noise: true}
  kernel:
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01, 0.01]
    state_bandwidth: 1.0
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: eps_0, label: "ε = 0", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.0}}}
  - {name: eps_0.15, label: "ε = 0.15", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.15}}}
  - {name: eps_0.3, label: "ε = 0.3", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.3}}}
  - {name: eps_0.5, label: "ε = 0.5", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.5}}}
profiles:
  quick: {seeds: 1, iterations: 8}
  full: {seeds: 20, iterations: 35}
