# Not a thesis figure: chapter 3's finding, measured (docs/findings.md, "Where chapter 3 falls short").
# One planning step on fixed, good data: the 4000 cart-pole transitions that kernel smoothing
# collected in explorative pseudo-PI (data/reference/offline/, its manifest beside it), plus 200
# from π₀ (all −50 N); fit, plan, evaluate over 100 episodes. Each row fixes the CME at a point
# of the thesis's CV grid (σ_SA = 0.01·2500^(i/9), λ = 10^(−7 + 10j/19)) and changes only the
# contraction, so the table separates what the contraction does from the data and the CV.
# `layout: table`: the report shows a table of mass Σα, ‖α‖₁ and return per run instead of a
# figure (one iteration has no curve).
id: contraction_study
title: "Cart-pole, fixed KS data: what each contraction keeps of the CME's weights"
thesis_figure: "none (chapter 3's finding; thesis §3.1.5, §5.3.3)"
layout: table
caption: >-
  Same data, same kernel, one planning step (J_imp = 10) per row. Mass Σα and ‖α‖₁ are the
  median and 10th percentile over the pseudo-MDP's rows (support states × actions), before
  (raw) and after the contraction; the pseudo-MDP's effective discount is about γ·Σα. The CV
  point (σ_SA = 0.324, λ = 1.27e-5, κ = nλ = 0.0535) is where CME-Schur-L1ProjSparse's own CV
  lands on these data. The thesis claims (fig. 3.2) that the L1-projected CME plans cart-pole
  near-optimally by about 4000 samples, and itself prefers lasso over this "blind" projection
  (§5.3.3); here the projection sheds 10–30 % of each row's mass and plans below plain
  normalisation, while the same weights clipped and renormalised plan almost as well as KS.
reference_return: 50
base:
  data: {initial: data/reference/offline/cart_pole_ks_4000.csv}
  mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
  kernel:
    state_scaling: [1, 0.25]                 # M_S = diag(1, 1/4)
    state_action_scaling: [1, 0.25, 0.0001]  # M_SA = diag(1, 1/4, 1/10000)
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 100}
  planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
runs:
  - name: ks
    label: "Kernel smoothing (its CV): a distribution by construction"
    claim: "Fig. 3.2: near-optimal (≥ 50) by about 4000 samples"
    config: {algorithm: ks}
  - name: l1_cv_point
    label: "CME, L1-ball projection (thesis: CME-Schur-L1ProjSparse) at its CV point"
    claim: "Fig. 3.2: near-optimal (≥ 50) by about 4000 samples; §5.3.3: lasso does better"
    config: {algorithm: cme_schur_l1proj, model: {bandwidth: 0.3237394014347626, regulariser: 1.274274985703132e-05}}
  - name: normalised_cv_point
    label: "CME, α/‖α‖₁ (thesis: CME-Schur, eq. 2.58) at the same point"
    claim: "Fig. 3.2: near-optimal by about 4000 samples"
    config: {algorithm: cme_schur, model: {bandwidth: 0.3237394014347626, regulariser: 1.274274985703132e-05}}
  - name: clip_cv_point
    label: "CME, clip negatives and renormalise (addition, not in the thesis) at the same point"
    claim: "none (not in the thesis)"
    config: {algorithm: cme_schur_clip, model: {bandwidth: 0.3237394014347626, regulariser: 1.274274985703132e-05}}
  - name: l1_narrow
    label: "CME, L1-ball projection, σ_SA = 0.136 (KS's bandwidth), same λ"
    claim: "as the L1 row"
    config: {algorithm: cme_schur_l1proj, model: {bandwidth: 0.13572088082974532, regulariser: 1.274274985703132e-05}}
  - name: clip_narrow
    label: "CME, clip and renormalise (addition), σ_SA = 0.136, same λ"
    claim: "none (not in the thesis)"
    config: {algorithm: cme_schur_clip, model: {bandwidth: 0.13572088082974532, regulariser: 1.274274985703132e-05}}
  - name: l1_grid_corner
    label: "CME, L1-ball projection, σ_SA = 0.136, λ = 1000 (the grid's corner: rows inside the ball, normalised kernel smoothing; direct solve)"
    claim: "the CV never picks this corner"
    config: {algorithm: cme_schur_l1proj, model: {bandwidth: 0.13572088082974532, regulariser: 1000}, planner: {evaluation: direct}}
  # CCME fits twice (profiles: 2 iterations): its first fit learns B on the reward (Alg 20's
  # proxy while W = 0), the second on the successors' features, as in the loop; the second fit
  # adds the 200 transitions the first policy collected.
  - name: ccme_lasso_sparse
    label: "CCME-LassoSparse (ch. 5; its CV, delta 0.1, |B| <= 500; second fit)"
    claim: "Fig. 5.2: near-optimal (>= 50) by 4000 samples; §5.3.3: beats the L1 projection"
    config: {algorithm: ccme, model: {delta: 0.1, max_basis: 500}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
  - name: ccme_l1proj
    label: "CCME with the L1-ball projection (ch. 5's comparison), same settings"
    claim: "Fig. 5.2: below CCME-LassoSparse"
    config: {algorithm: ccme_l1proj, model: {delta: 0.1, max_basis: 500}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
  - name: ccme_clip
    label: "CCME, clip and renormalise (addition, not in the thesis), same settings"
    claim: "none (not in the thesis)"
    config: {algorithm: ccme_clip, model: {delta: 0.1, max_basis: 500}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
  - name: ccme_lasso_sparse_cme_bandwidth
    label: "CCME-LassoSparse with sigma_SA fixed at the CME's CV point 0.324 (one-point grid)"
    claim: "as CCME-LassoSparse"
    config: {algorithm: ccme, model: {delta: 0.1, max_basis: 500, cv_bandwidth_min: 0.3237394014347626, cv_bandwidth_max: 0.3237394014347626, cv_bandwidth_count: 1}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
  - name: ccme_clip_cme_bandwidth
    label: "CCME, clip (addition), sigma_SA fixed at 0.324"
    claim: "none (not in the thesis)"
    config: {algorithm: ccme_clip, model: {delta: 0.1, max_basis: 500, cv_bandwidth_min: 0.3237394014347626, cv_bandwidth_max: 0.3237394014347626, cv_bandwidth_count: 1}}
    profiles: {quick: {seeds: 1, iterations: 2}, full: {seeds: 5, iterations: 2}}
profiles:
  quick: {seeds: 1, iterations: 1}
  full: {seeds: 5, iterations: 1}   # seeds change the 200 π₀ transitions and the evaluation
