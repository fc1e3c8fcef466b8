# Not a thesis figure: a speed study. The same CME-Schur-L1ProjSparse cart-pole run
# (fig3_2's settings) with each kernel-system backend; the report adds a table of seconds per
# stage per backend, the returns, and the end-to-end speed-up over eigen.
id: speed_backends
title: "Cart-pole, CME-Schur-L1ProjSparse: linear-algebra backends"
thesis_figure: "none (speed study)"
caption: >-
  Runs differ only by `backend:`. eigen, lapack (appended Cholesky factors) and schur (the
  thesis's Schur-grown inverse) solve the same system, so their returns agree up to rounding
  (which can flip a greedy action and so diverge later). cholmod factors the Gaussian times a
  Wendland taper of radius 3σ_SA (a different, compactly supported kernel: an approximation);
  incomplete_cholesky a pivoted rank ≤ 1000 approximation (tolerance 1e-6), solved by Woodbury.
  The quick profile is 2 seeds × 12 iterations (2400 samples) to stay within ~15 minutes here.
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
  - {name: eigen, label: "eigen (LLT, appended)", config: {algorithm: cme_schur_l1proj, backend: eigen}}
  - {name: lapack, label: "lapack (potrf/potrs, appended)", config: {algorithm: cme_schur_l1proj, backend: lapack}}
  - {name: schur, label: "schur (thesis: grown inverse)", config: {algorithm: cme_schur_l1proj, backend: schur}}
  - {name: cholmod, label: "cholmod (tapered, radius 3σ; approximate)", config: {algorithm: cme_schur_l1proj, backend: {name: cholmod, taper_radius: 3.0}}}
  - {name: incomplete_cholesky, label: "incomplete_cholesky (rank ≤ 1000; approximate)", config: {algorithm: cme_schur_l1proj, backend: {name: incomplete_cholesky, rank_cap: 1000, tolerance: 1.0e-6}}}
profiles:
  quick: {seeds: 2, iterations: 12}   # 2400 samples
  full: {seeds: 20, iterations: 35}
