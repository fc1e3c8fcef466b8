# Thesis figure 5.7 (§5.2, §5.3.4): the compression tolerance delta_lossy sets |C| and the planning cost.
id: fig5_7
title: "Quadrocopter navigation: varying delta-lossy"
thesis_figure: "5.7"
panel_c: support_size
caption: >-
  CCME (Alg 19) in explorative PI, 200 new transitions per iteration: C by the delta-lossy rule
  (Alg 26), B by approximate matching pursuit (Alg 20; m_chol = 200, |D_eval| <= 1000, sigma_SA
  CV over 8 log-spaced bandwidths in [0.01, 5] at fits 1, 2, 5), W by Lemma 6 with lambda CV
  over 1e-7..1 (one per decade) every fit. Choices where the thesis is silent: the matching-
  pursuit targets are an incomplete Cholesky of L over D_eval's successors; K_BB carries the
  1e-8 ridge the thesis puts on L_CC; the lasso is the exact homotopy
  (backend homotopy; the mountain-car and cart-pole figures use coordinate descent: the same
  optima, the homotopy about 7x faster on these lassos). CCME-
  LassoSparse with delta_lossy in {0.1, 0.17, 0.28, 0.46, 0.77, 1} (the thesis's legend), |B| <=
  200. The distance is the RKHS norm (not squared), at most 1 for a Gaussian kernel, so delta =
  1 keeps C at its first state: the thesis's legend includes it; read literally it is
  degenerate, and is run so.
reference_return: 45
reference_grid_points: 0   # 13-d state
base:
  mdp: {name: quad_navigation, noise: true}
  kernel:
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01, 0.01]
    state_bandwidth: 1.25                    # σ_S for CCME (Table 5.1)
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: delta_0_1, label: "delta = 0.1", config: {algorithm: ccme, model: {delta: 0.1, max_basis: 200}, backend: homotopy}}
  - {name: delta_0_17, label: "delta = 0.17", config: {algorithm: ccme, model: {delta: 0.17, max_basis: 200}, backend: homotopy}}
  - {name: delta_0_28, label: "delta = 0.28", config: {algorithm: ccme, model: {delta: 0.28, max_basis: 200}, backend: homotopy}}
  - {name: delta_0_46, label: "delta = 0.46", config: {algorithm: ccme, model: {delta: 0.46, max_basis: 200}, backend: homotopy}}
  - {name: delta_0_77, label: "delta = 0.77", config: {algorithm: ccme, model: {delta: 0.77, max_basis: 200}, backend: homotopy}}
  - {name: delta_1, label: "delta = 1", config: {algorithm: ccme, model: {delta: 1, max_basis: 200}, backend: homotopy}}
profiles:
  quick: {seeds: 1, iterations: 5}    # 1000 samples
  full: {seeds: 20, iterations: 35}
