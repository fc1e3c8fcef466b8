# Quadrocopter holding pattern (thesis §5.2.1; figure 7.4's task): benchmark pseudo-MDPs on the
# QRSim-like simulator of data/mdps/quad_tasks.h.
id: quad_holding_benchmarks
title: "Quadrocopter holding pattern: KS and CME-Schur-L1ProjSparse"
thesis_figure: "7.4"
caption: >-
  Explorative pseudo-PI (Alg 8) on the quadrocopter holding pattern, 200 new transitions per
  iteration. Choices where the thesis is silent: one decision holds its set-point for 10
  simulator steps (0.2 s); 169 actions = planar NED set-points on the 13 x 13 grid
  {-3, -2.5, ..., 3}^2 m/s with vertical set-point 0; r = exp(-(rho - 5)^2/8) exp(-(c - 1.5)^2/2);
  the start is on the orbit, N((5, 0, 0), 0.1^2) per position axis, flying east at
  N((0, 1.5, 0), 0.05^2) m/s, level, thrust m g; light mean wind (W20 = 0.5 m/s from the north,
  log shear, launch 10 m above ground) and MIL-F-8785C turbulence (W20 = 0.5 m/s); failure is an
  absorbing crashed state with reward 0. Kernel scalings as for navigation, the action's two
  coordinates weighted 1/100. A scripted oracle earns 61.1 here (the maximum is 63.4). No
  grid-DP optimum: the state is 13-d.
reference_return: 60
reference_grid_points: 0   # no grid-DP optimum (13-d state)
base:
  mdp: {name: quad_holding, noise: true}
  kernel:
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01]
    state_bandwidth: 1.0
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - {name: ks, label: "Kernel Smoothing", config: {algorithm: ks}}
  - {name: cme_schur_l1proj, label: "*CME-Schur-L1ProjSparse", config: {algorithm: cme_schur_l1proj}}
profiles:
  quick: {seeds: 1, iterations: 7}    # 1400 samples (169 actions: about twice navigation's cost per sample)
  full: {seeds: 20, iterations: 35}
