# Thesis figure 6.8 (§6.2, §6.3) and its part of figure 6.11: the deep CMEs against CCME.
id: fig6_8
title: "Quadrocopter navigation: deep CMEs"
thesis_figure: "6.8"
panel_c: support_size
caption: >-
  Deep compressed CMEs (Alg 22, 23) in explorative PI, 200 new transitions per iteration:
  alpha = sigma(W psi_theta(s, a) + b), psi_theta a ReLU MLP {100, 200, 200, 200, 200, 200, 1000}
  (Table 6.1; weights N(0, 0.01), new rows of W N(0, 1e-4)), trained by Adam (beta 0.9, 0.99;
  float32) on M = 3000 minibatches of 20 per iteration of the RKHS loss (eq. 6.2), planned as
  a pseudo-MDP over C. DCCME keeps C by the delta-lossy rule of Table 5.1; ACCME adds every
  successor and prunes rows of W shrunk to zero (eq. 6.6, lambda_21 0.1, step 1; lambda_2 1e-4
  on active rows; prune window 330). Choices where the thesis is silent: network inputs are
  the state and action value mapped to [-1, 1] by the state box and the action range; Adam's
  moments persist across iterations; TopNMax N = 40 on every MDP (the thesis gives it for
  mountain car only). ACCME-R learns r = beta' psi + beta_0 (eq. 6.7; the bias is this project's) and plans with it. Panel (c) is |C| (figure 6.11). delta_lossy = 0.1; learning rate 0.0001 (Table 6.1). CCME-LassoSparse
  (ch. 5, |B| <= 200) at the same delta for reference.
reference_return: 45
reference_grid_points: 0   # 13-d state
base:
  mdp: {name: quad_navigation, noise: true}
  kernel:
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01, 0.01]
    state_bandwidth: 1.25                    # σ_S (Table 5.1)
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: dccme, label: "DCCME-Softmax", config: {algorithm: dccme, model: {delta: 0.1, learning_rate: 0.0001}}}
  - {name: dccme_topn, label: "DCCME-Top40Max", config: {algorithm: dccme_topn, model: {delta: 0.1, top_n: 40, learning_rate: 0.0001}}}
  - {name: accme, label: "ACCME-Top40Max", config: {algorithm: accme, model: {top_n: 40, learning_rate: 0.0001}}}
  - {name: accme_r, label: "ACCME-R-Top40Max", config: {algorithm: accme_r, model: {top_n: 40, learning_rate: 0.0001}}}
  - {name: ccme, label: "*CCME-LassoSparse (ch. 5)", config: {algorithm: ccme, model: {delta: 0.1, max_basis: 200}, backend: homotopy}}
profiles:
  quick: {seeds: 1, iterations: 8}    # 1600 samples
  full: {seeds: 20, iterations: 35}
