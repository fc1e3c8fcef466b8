# Not a thesis figure: what keeps CME-Schur-L1ProjSparse in cart-pole's spinning basin
# (docs/findings.md, "In the loop: the projection's mass loss, placed where the data are
# sparse"). Each run changes one thing against fig3_2's CME-Schur-L1ProjSparse (the data, the
# contraction, or the horizon) and asks whether the loop still leaves the basin. The measure is
# the data's coverage, `python3 scripts/cart_pole_coverage.py --blocks cart_pole_basin fig3_2`
# (fig3_2's folder holds the two same_as runs): the share of each 800 transitions near upright
# and slow and spinning. The pseudo-MDPs themselves: `scripts/cart_pole_pseudo_mdp.py`; the
# mass transplant onto KS: `scripts/cart_pole_mass_transplant.py`.
id: cart_pole_basin
title: "Cart-pole: what keeps the L1-projected CME in the spinning basin"
thesis_figure: "none (the fig. 3.2 shortfall, measured)"
caption: >-
  Explorative pseudo-PI on cart-pole as in fig3_2. KS started from the L1-projected CME's own
  first 800 transitions (0 % near upright, 74 % spinning) leaves the basin, so the data do not
  trap the CME; the same CME weights clipped and renormalised (mass 1) leave it, so the
  embedding does not; KS planned with a discount of 0.94 or 0.891 (the L1 pseudo-MDP's
  effective discount is about 0.92) leaves it too, so a uniformly shorter horizon does not.
  The two discounted runs' returns are discounted at their own gamma and are not comparable
  with the others; compare their coverage.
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
  - {name: cme_schur_l1proj, label: "CME-Schur-L1ProjSparse (the fig. 3.2 experiment's run)", same_as: fig3_2/cme_schur_l1proj}
  - {name: cme_schur_clip, label: "the same CME, clipped and renormalised (the fig. 3.2 experiment's run)", same_as: fig3_2/cme_schur_clip}
  - name: ks_from_cme_data
    label: "KS from the L1 CME's first 800 transitions (then its own 3200)"
    config: {algorithm: ks, data: {initial: data/reference/offline/cart_pole_cme_l1_800.csv}}
    profiles: {quick: {seeds: 2, iterations: 16}, full: {seeds: 20, iterations: 31}}
  - name: ks_gamma_094
    label: "KS planned and scored at gamma 0.94 (returns not comparable)"
    config: {algorithm: ks, loop: {gamma: 0.94}}
  - name: ks_gamma_0891
    label: "KS planned and scored at gamma 0.891 = 0.9 x 0.99 (returns not comparable)"
    config: {algorithm: ks, loop: {gamma: 0.891}}
profiles:
  quick: {seeds: 2, iterations: 20}   # 4000 samples
  full: {seeds: 20, iterations: 35}
