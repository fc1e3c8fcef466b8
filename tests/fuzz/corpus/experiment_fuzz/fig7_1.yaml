# Thesis figure 7.1 (ch. 7): the thesis's methods and DQN compared on mountain car.
id: fig7_1
title: "Mountain car: algorithm comparison"
thesis_figure: "7.1"
caption: >-
  Chapter 7's comparison: Kernel Smoothing, CME-Schur-L1ProjSparse, PCME, CCME-LassoSparse,
  ACCME and DQN in the same explorative loop (200 new transitions per iteration; DQN's samples
  counted alike). Each curve is the run its chapter's figure draws (same_as: computed once,
  shared), so its settings are that figure's; the curve's seconds are its own.
  DQN is fig. A.2's 5-updates run. The thesis claims every model-based method retains sample efficiency over DQN.
comparison: true   # chapter 7: joins the summary page and the measured Table 7.1
reference_return: 40
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
  kernel:
    state_scaling: [1, 100]
    state_action_scaling: [1, 100, 0.04]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
runs:
  - {name: ks, label: "Kernel Smoothing", same_as: fig3_1/ks}
  - {name: cme_schur_l1proj, label: "CME-Schur-L1ProjSparse", same_as: fig5_1/cme_schur_l1proj}
  - {name: pcme, label: "PCME (LSTD, delta, ω 0.1, γ-fit 0.96; fixed φ)", same_as: fig4_3/lstd_g96_w01_delta}
  - {name: ccme, label: "CCME-LassoSparse", same_as: fig5_1/ccme}
  - {name: accme, label: "ACCME-Top40Max", same_as: fig6_6/accme}
  - {name: dqn, label: "DQN (5 minibatches per transition)", same_as: figA_2_mc/updates_5}
profiles:                            # for its own runs; shared ones keep their figure's
  quick: {seeds: 1, iterations: 10}
  full: {seeds: 20, iterations: 35}
  paper: {seeds: 5, iterations: 10}   # the claims' budget, 2000 samples; the first batch of seeds
