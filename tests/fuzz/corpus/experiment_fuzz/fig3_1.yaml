# Thesis figure 3.1 (§3.1.4–3.1.5): mountain car, benchmark pseudo-MDPs in explorative pseudo-PI.
id: fig3_1
title: "Mountain car: benchmark algorithms"
thesis_figure: "3.1"
caption: >-
  Explorative pseudo-PI (Alg 8) on mountain car, 200 new transitions per iteration.
  Choices where the thesis is silent: each decision holds its action for 5 simulator steps
  (read literally, one step per decision cannot reach the thesis's line: its grid-DP optimum
  is about 9.5) with the thesis's noise at every simulator step; there the noisy grid DP's own
  policy earns 43.2 (sd 6.4 over 4000 episodes), so the line of 40 sits below the achievable
  optimum (at 4 steps it earned 39.3, below the line). x and v are clipped to their ranges; the
  start is N((-0.5, 0), diag(0.01², 0.001²)). The quick profile runs 2 seeds.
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
  - {name: ks, label: "Kernel Smoothing", config: {algorithm: ks}}
  - {name: cme, label: "CME", config: {algorithm: cme}}
  - {name: flam_admm, label: "FLAM-ADMM", config: {algorithm: flam_admm}}
  - {name: cme_schur, label: "*CME-Schur", config: {algorithm: cme_schur}}
  - {name: cme_schur_l1proj, label: "*CME-Schur-L1ProjSparse", config: {algorithm: cme_schur_l1proj}}
  - {name: cme_schur_clip, label: "CME-Schur-Clip (mass-preserving; not in the thesis)", config: {algorithm: cme_schur_clip}}
profiles:
  quick: {seeds: 2, iterations: 10}   # 2000 samples
  full: {seeds: 20, iterations: 35}   # the thesis's scale
  paper: {seeds: 5, iterations: 10}   # the claims' budget, 2000 samples; the first batch of seeds
