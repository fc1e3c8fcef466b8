# Thesis figure 7.4 (ch. 7): the thesis's methods and DQN compared on quadrocopter holding pattern.
id: fig7_4
title: "Quadrocopter holding pattern: algorithm comparison"
thesis_figure: "7.4"
caption: >-
  Chapter 7's comparison: Kernel Smoothing, CME-Schur-L1ProjSparse, PCME, CCME-LassoSparse,
  ACCME and DQN in the same explorative loop (200 new transitions per iteration; DQN's samples
  counted alike). Each curve is the run its chapter's figure draws (same_as: computed once,
  shared), so its settings are that figure's; the curve's seconds are its own. PCME is left out here: chapter 4 never ran it on the holding pattern, and no setting of it is given for this task.
  DQN runs here only (App. A.2's quadrocopter settings: hidden {25, 50, 100, 200, 300,
  500}, target refresh 2000 updates; the rest as fig. A.2). The thesis claims every model-based method retains sample efficiency over DQN.
comparison: true   # chapter 7: joins the summary page and the measured Table 7.1
reference_return: 60
reference_grid_points: 0   # 13-d state
base:
  mdp: {name: quad_holding, noise: true}
  kernel:                                # for DQN's config only (unused by it)
    state_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0]
    state_action_scaling: [0.2, 0.2, 0.2, 0.01, 0.01, 0.01, 1, 1, 1, 0.01, 0.01, 0.01, 0,
                           0.01, 0.01]
    state_bandwidth: 1.0
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
runs:
  - {name: ks, label: "Kernel Smoothing", same_as: quad_holding_benchmarks/ks}
  - {name: cme_schur_l1proj, label: "CME-Schur-L1ProjSparse", same_as: quad_holding_benchmarks/cme_schur_l1proj}
  - {name: ccme, label: "CCME-LassoSparse", same_as: fig5_4/ccme}
  - {name: accme, label: "ACCME-Top40Max", same_as: fig6_9/accme}
  - {name: dqn, label: "DQN (5 minibatches per transition)", config: {algorithm: dqn, model: {hidden: [25, 50, 100, 200, 300, 500], target_refresh: 2000}}}
profiles:                            # for its own runs; shared ones keep their figure's
  quick: {seeds: 1, iterations: 5}
  full: {seeds: 20, iterations: 35}
