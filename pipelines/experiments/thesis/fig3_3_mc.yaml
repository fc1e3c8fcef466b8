# Thesis figure 3.3 (§3.1.5): the exploration ε of the second trajectory of each iteration.
id: fig3_3_mc
title: "Mountain car: exploration ε of the behaviour policy (CME-Schur-L1ProjSparse)"
thesis_figure: "3.3"
caption: >-
  CME-Schur-L1ProjSparse with ε ∈ {0, 0.15, 0.3, 0.5} for the ε-greedy trajectory of each
  iteration (ε = 0: both trajectories greedy). Same MDP settings as the benchmark figure.
reference_return: 40
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
  kernel:
    state_scaling: [1, 100]              # M_S (§3.1.4)
    state_action_scaling: [1, 100, 0.04] # M_SA = diag(1, 100, 1/25)
    state_bandwidth: 0.5                 # σ_S
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: eps_0, label: "ε = 0", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.0}}}
  - {name: eps_0.15, label: "ε = 0.15", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.15}}}
  - {name: eps_0.3, label: "ε = 0.3", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.3}}}
  - {name: eps_0.5, label: "ε = 0.5", config: {algorithm: cme_schur_l1proj, loop: {epsilon: 0.5}}}
profiles:
  quick: {seeds: 2, iterations: 10}
  full: {seeds: 20, iterations: 35}
