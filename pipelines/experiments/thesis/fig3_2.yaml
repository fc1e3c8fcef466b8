# Thesis figure 3.2 (§3.1.4–3.1.5): cart-pole swing-up, benchmark pseudo-MDPs.
id: fig3_2
title: "Cart-pole swing-up: benchmark algorithms"
thesis_figure: "3.2"
caption: >-
  Explorative pseudo-PI (Alg 8) on cart-pole swing-up, 200 new transitions per iteration.
  Choices where the thesis is silent: θ wraps to (−π, π]; the start is N((π, 0), diag(0.01², 0.01²)).
  The quick profile runs 2 seeds to 4000 samples, except the two methods whose model costs
  grow cubically every iteration: the plain CME (full cross-validation: 323 s at n = 4000 here)
  and FLAM-ADMM (50 ADMM iterations: 69 s at n = 2000), run for 1 seed to 2400 samples.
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
  - {name: ks, label: "Kernel Smoothing", config: {algorithm: ks}}
  - name: cme
    label: "CME"
    config: {algorithm: cme}
    profiles: {quick: {seeds: 1, iterations: 12}}
  - name: flam_admm
    label: "FLAM-ADMM"
    config: {algorithm: flam_admm}
    profiles: {quick: {seeds: 1, iterations: 12}}
  - {name: cme_schur, label: "*CME-Schur", config: {algorithm: cme_schur}}
  - {name: cme_schur_l1proj, label: "*CME-Schur-L1ProjSparse", config: {algorithm: cme_schur_l1proj}}
  - {name: cme_schur_clip, label: "CME-Schur-Clip (mass-preserving; not in the thesis)", config: {algorithm: cme_schur_clip}}
profiles:
  quick: {seeds: 2, iterations: 20}   # 4000 samples
  full: {seeds: 20, iterations: 35}
  paper: {seeds: 5, iterations: 20}   # the claims' budget, 4000 samples; the first batch of seeds
