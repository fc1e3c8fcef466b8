# Thesis figure 5.4 (§5.2, §5.3.3): CCME-LassoSparse against CCME with the chapter-3 L1 projection.
id: fig5_4
title: "Quadrocopter holding pattern: comparison of contraction constraints"
thesis_figure: "5.4"
caption: >-
  CCME (Alg 19) in explorative PI, 200 new transitions per iteration: C by the delta-lossy rule
  (Alg 26), B by approximate matching pursuit (Alg 20; m_chol = 200, |D_eval| <= 1000, sigma_SA
  CV over 8 log-spaced bandwidths in [0.01, 5] at fits 1, 2, 5), W by Lemma 6 with lambda CV
  over 1e-7..1 (one per decade) every fit. Choices where the thesis is silent: the matching-
  pursuit targets are an incomplete Cholesky of L over D_eval's successors; K_BB carries the
  1e-8 ridge the thesis puts on L_CC; the lasso is the exact homotopy
  (backend homotopy; the mountain-car and cart-pole figures use coordinate descent: the same
  optima, the homotopy about 7x faster on these lassos). The task
  as in quad_holding_benchmarks; 169 actions, so 169 lassos per state (the thesis's most
  expensive case). delta_lossy = 0.4, |B| <= 500 (Table 5.1).
reference_return: 60
reference_grid_points: 0   # 13-d state
base:
  mdp: {name: quad_holding, noise: true}
  kernel:
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01]
    state_bandwidth: 1.25                    # σ_S for CCME (Table 5.1)
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: ccme, label: "CCME-LassoSparse", config: {algorithm: ccme, model: {delta: 0.4, max_basis: 500}, backend: homotopy}}
  - {name: ccme_l1proj, label: "CCME-L1-Projection", config: {algorithm: ccme_l1proj, model: {delta: 0.4, max_basis: 500}, backend: homotopy}}
profiles:
  quick: {seeds: 1, iterations: 5}    # 1000 samples
  full: {seeds: 20, iterations: 35}
