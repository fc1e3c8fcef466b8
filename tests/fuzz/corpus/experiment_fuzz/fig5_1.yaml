# Thesis figure 5.1 (§5.2, §5.3.3): CCME-LassoSparse against CCME with the chapter-3 L1 projection.
id: fig5_1
title: "Mountain car: comparison of contraction constraints"
thesis_figure: "5.1"
caption: >-
  CCME (Alg 19) in explorative PI, 200 new transitions per iteration: C by the delta-lossy rule
  (Alg 26), B by approximate matching pursuit (Alg 20; m_chol = 200, |D_eval| <= 1000, sigma_SA
  CV over 8 log-spaced bandwidths in [0.01, 5] at fits 1, 2, 5), W by Lemma 6 with lambda CV
  over 1e-7..1 (one per decade) every fit. Choices where the thesis is silent: the matching-
  pursuit targets are an incomplete Cholesky of L over D_eval's successors; K_BB carries the
  1e-8 ridge the thesis puts on L_CC; the lasso is coordinate descent (glmnet-style). The task
  as in fig3_1 (action repeat 5). delta_lossy = 0.01, |B| <= 200 (Table 5.1).
reference_return: 40
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
  kernel:
    state_scaling: [1, 100]              # M_S (§3.1.4)
    state_action_scaling: [1, 100, 0.04] # M_SA = diag(1, 100, 1/25)
    state_bandwidth: 0.5                 # σ_S (Table 5.1)
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: ccme, label: "CCME-LassoSparse", config: {algorithm: ccme, model: {delta: 0.01, max_basis: 200}}}
  - {name: ccme_l1proj, label: "CCME-L1-Projection", config: {algorithm: ccme_l1proj, model: {delta: 0.01, max_basis: 200}}}
  - {name: cme_schur_l1proj, label: "*CME-Schur-L1ProjSparse (ch. 3, for its seconds and returns)", config: {algorithm: cme_schur_l1proj}}
profiles:
  quick: {seeds: 2, iterations: 10}   # 2000 samples
  full: {seeds: 20, iterations: 35}
  paper: {seeds: 5, iterations: 10}   # the claims' budget, 2000 samples; the first batch of seeds
