# Thesis figure 3.3 (§3.1.5): the exploration ε of the second trajectory of each iteration.
id: fig3_3_cp
title: "Cart-pole swing-up: exploration ε of the behaviour policy (CME-Schur-L1ProjSparse)"
thesis_figure: "3.3"
caption: >-
  CME-Schur-L1ProjSparse with ε ∈ {0, 0.15, 0.3, 0.5} for the ε-greedy trajectory of each
  iteration (ε = 0: both trajectories greedy). Same MDP settings as the benchmark figure.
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
  - {name: eps_0, label: "ε = 0", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.0}}}
  - {name: eps_0.15, label: "ε = 0.15", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.15}}}
  - {name: eps_0.3, label: "ε = 0.3", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.3}}}
  - {name: eps_0.5, label: "ε = 0.5", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.5}}}
profiles:
  quick: {seeds: 2, iterations: 20}
  full: {seeds: 20, iterations: 35}
