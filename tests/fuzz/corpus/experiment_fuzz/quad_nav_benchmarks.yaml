# Quadrocopter navigation (thesis §3.1.4; figure 7.3's task): benchmark pseudo-MDPs on the
# QRSim-like simulator of data/mdps/quad_tasks.h.
id: quad_nav_benchmarks
title: "Quadrocopter navigation: KS and CME-Schur-L1ProjSparse"
thesis_figure: "7.3"
caption: >-
  Explorative pseudo-PI (Alg 8) on quadrocopter navigation, 200 new transitions per iteration.
  Choices where the thesis is silent: one decision holds its set-point for 10 simulator steps
  (0.2 s; an episode is 20 s of flight); 81 actions = hover + 80 directions at 3 m/s on a
  Fibonacci sphere; r = exp(-||p - p_targ||^2/5) with the target 4 m north and 3 m up; the start
  is N(0, 0.1^2) per position axis and N(0, 0.05^2) per velocity axis, level, thrust m g; light
  mean wind (W20 = 0.5 m/s from the north, log shear, launch 10 m above ground) and MIL-F-8785C
  turbulence (W20 = 0.5 m/s); failure is an absorbing crashed state with reward 0. Kernel
  scalings (the thesis's are garbled): M_S = diag(1/5 position, 1/100 velocity, 1 angles,
  1/100 rates, 0 thrust), σ_S = 1; M_SA adds 1/100 per action coordinate (m/s). A scripted
  oracle earns 51.3 here. No grid-DP optimum: the state is 13-d.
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
  - {name: ks, label: "Kernel Smoothing", config: {algorithm: ks}}
  - {name: cme_schur_l1proj, label: "*CME-Schur-L1ProjSparse", config: {algorithm: cme_schur_l1proj}}
profiles:
  quick: {seeds: 1, iterations: 8}    # 1600 samples (3–4 min here on one core)
  full: {seeds: 20, iterations: 35}
