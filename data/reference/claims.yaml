# The thesis's claims as data. Each entry quotes what the thesis says (its words, section and
# figure), names the computed runs that carry it, the statistic read from their per-seed results
# and the test that decides it. Runs are `experiment_id/run_name` of pipelines/experiments/*.yaml;
# a run shared between figures (same_as) is named by the experiment that owns it, so each
# computed run has one name.
#
# Samples are nominal: 200 new transitions per policy iteration (§3.1.6, n_new = 200), so a budget
# of N samples is iteration N/200. Budgets: mountain car 2000 and cart-pole 4000 samples, the
# totals by which §3.1.6 has the benchmark pseudo-MDPs near-optimal; the quadrocopter tasks 7000
# (the thesis names no budget there; its figures' iteration axes run to 35); chapter 4's line
# claims use §4.4.2's own 1000 and 2000. Return lines: mountain car 40 and cart-pole 50, near-
# optimal (§3.1.4); quadrocopter navigation 45 near-optimal, 40 good (§3.1.4); holding pattern 60,
# near-optimal (§5.2.1).
#
# Statistics, one value per seed:
#   final_return           the evaluated return at iteration budget/200
#   mean_return            the mean of the returns at iterations 1..budget/200 (sample efficiency:
#                          speed and level together)
#   samples_to_line        the samples of the first iteration whose return is >= line; budget + 200
#                          when no iteration up to the budget reaches it
#   seconds_per_iteration  the stage's seconds (a timings.csv column: model_seconds,
#                          planning_seconds, iteration_seconds) at iteration budget/200
#   exponent               the least-squares slope of log(stage seconds) on log(samples) over the
#                          iterations with samples in [400, budget]: the power of n of Table 7.1
# Better is higher for returns, lower for samples_to_line, seconds and exponents.
#
# Tests, at level alpha, on one value per seed (runs that are compared are paired by seed, over
# the seeds both have), oriented so that positive is the claim's direction:
#   at_least / at_most  the statistic minus threshold (at_most: threshold minus the statistic)
#   beats               run minus over (negated where lower is better): run better, for seconds faster
#   every_pair          beats for each pair [A, B] (A better), Holm's step-down over the pairs
#   monotone            beats for each adjacent pair of runs, in the order given, in the stated
#                       direction (increasing: each run's statistic above its predecessor's);
#                       Holm over the adjacent pairs
# One cell is decided by its (1 - alpha) Student-t interval: it holds when the interval lies
# above 0, fails when it lies below, and is undecided otherwise or below 5 seeds; several cells
# by their two-sided t p-values at Holm's levels, in the direction of each cell's mean. A claim holds when every
# cell holds, fails when any cell fails, and is undecided otherwise.
# Exponent thresholds are Table 7.1's power of n_k plus a margin of 0.5 (timings at small n carry
# fixed costs, which lower a slope; the margin allows for noise above it).
#
# not_tested: claims of the thesis that these statistics and tests cannot express, with the reason.

# headline: chapter 7's comparison (figures 7.1–7.4) as one table of final returns at the
# claims' budgets, in docs/claims.md; runs are named as the chapter-7 experiments name them.
# min_seeds: the paper profile gives a column's runs at least this many seeds, decided or not,
# so that each quoted cell rests on 10 seeds (the quadrocopter's come from its claims alone).
headline:
  title: "Chapter 7's comparison: final return at the budget"
  columns:
    - {experiment: fig7_1, label: "mountain car (line 40)", budget: 2000, min_seeds: 10}
    - {experiment: fig7_2, label: "cart-pole (line 50)", budget: 4000, min_seeds: 10}
    - {experiment: fig7_3, label: "navigation (line 45)", budget: 7000}
    - {experiment: fig7_4, label: "holding pattern (line 60)", budget: 7000}
  rows:
    - {run: ks, label: "Kernel Smoothing"}
    - {run: cme_schur_l1proj, label: "CME-Schur-L1ProjSparse"}
    - {run: pcme, label: "PCME"}
    - {run: ccme, label: "CCME-LassoSparse"}
    - {run: accme, label: "ACCME-Top40Max"}
    - {run: dqn, label: "DQN"}

claims:

  - id: ch3_mc_ks_line
    section: "3.1.6"
    figure: "3.1"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig3_1/ks
    threshold: 40
    alpha: 0.05
    note: "the near-optimal line is §3.1.4's (\"discounted cumulative reward of 40 or over\"); \"with a total of\" read as the policy learnt from that many samples. The same run is figure 7.1's Kernel Smoothing curve."
  - id: ch3_mc_cme_line
    section: "3.1.6"
    figure: "3.1"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig3_1/cme
    threshold: 40
    alpha: 0.05
  - id: ch3_mc_flam_admm_line
    section: "3.1.6"
    figure: "3.1"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig3_1/flam_admm
    threshold: 40
    alpha: 0.05
  - id: ch3_mc_cme_schur_line
    section: "3.1.6"
    figure: "3.1"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig3_1/cme_schur
    threshold: 40
    alpha: 0.05
  - id: ch3_mc_cme_schur_l1proj_line
    section: "3.1.6"
    figure: "3.1"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig3_1/cme_schur_l1proj
    threshold: 40
    alpha: 0.05
  - id: ch3_cp_ks_line
    section: "3.1.6"
    figure: "3.2"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig3_2/ks
    threshold: 50
    alpha: 0.05
    note: "the near-optimal line is §3.1.4's (\"discounted cumulative reward of 50 or over\"); \"with a total of\" read as the policy learnt from that many samples. The same run is figure 7.2's Kernel Smoothing curve."
  - id: ch3_cp_cme_line
    section: "3.1.6"
    figure: "3.2"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig3_2/cme
    threshold: 50
    alpha: 0.05
    note: "read at 4000 samples like the others; the quick profile runs this one to 2400 samples only."
  - id: ch3_cp_flam_admm_line
    section: "3.1.6"
    figure: "3.2"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig3_2/flam_admm
    threshold: 50
    alpha: 0.05
    note: "read at 4000 samples like the others; the quick profile runs this one to 2400 samples only."
  - id: ch3_cp_cme_schur_line
    section: "3.1.6"
    figure: "3.2"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig3_2/cme_schur
    threshold: 50
    alpha: 0.05
  - id: ch3_cp_cme_schur_l1proj_line
    section: "3.1.6"
    figure: "3.2"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig3_2/cme_schur_l1proj
    threshold: 50
    alpha: 0.05
  - id: ch3_mc_cme_schur_model_faster
    section: "3.1.6"
    figure: "3.1"
    words: "The CME-Schur modification drastically reduces model construction times"
    statistic: seconds_per_iteration
    budget: 2000
    stage: model_seconds
    test: beats
    run: fig3_1/cme_schur
    over: fig3_1/cme
    alpha: 0.05
    note: "against the plain CME, whose model is the one modified"
  - id: ch3_cp_cme_schur_model_faster
    section: "3.1.6"
    figure: "3.2"
    words: "The CME-Schur modification drastically reduces model construction times"
    statistic: seconds_per_iteration
    budget: 4000
    stage: model_seconds
    test: beats
    run: fig3_2/cme_schur
    over: fig3_2/cme
    alpha: 0.05
    note: "against the plain CME, whose model is the one modified"
  - id: ch3_mc_l1proj_beats_cme
    section: "3.1.6"
    figure: "3.1"
    words: "adding the L1-projection constraint for CME-Schur-L1ProjSparse demonstrates better policy learning than the original CME algorithm"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig3_1/cme_schur_l1proj
    over: fig3_1/cme
    alpha: 0.05
    note: "\"better policy learning\" read as the mean return over the iterations (speed and level)"
  - id: ch3_cp_l1proj_beats_cme
    section: "3.1.6"
    figure: "3.2"
    words: "adding the L1-projection constraint for CME-Schur-L1ProjSparse demonstrates better policy learning than the original CME algorithm"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig3_2/cme_schur_l1proj
    over: fig3_2/cme
    alpha: 0.05
    note: "\"better policy learning\" read as the mean return over the iterations (speed and level)"
  - id: ch3_mc_eps03_beats_eps0
    section: "3.1.6"
    figure: "3.3"
    words: "An optimal value of ε = 0.3 consistently improves policy learning throughout the entire set of experiments when compared to ε = 0"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig3_3_mc/eps_0.3
    over: fig3_3_mc/eps_0
    alpha: 0.05
    note: "the thesis adds: \"However the improvement is quite small\""
  - id: ch3_cp_eps03_beats_eps0
    section: "3.1.6"
    figure: "3.3"
    words: "An optimal value of ε = 0.3 consistently improves policy learning throughout the entire set of experiments when compared to ε = 0"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig3_3_cp/eps_0.3
    over: fig3_3_cp/eps_0
    alpha: 0.05
  - id: ch3_nav_eps03_beats_eps0
    section: "3.1.6"
    figure: "3.3"
    words: "An optimal value of ε = 0.3 consistently improves policy learning throughout the entire set of experiments when compared to ε = 0"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig3_3_quad_nav/eps_0.3
    over: fig3_3_quad_nav/eps_0
    alpha: 0.05
    note: "the quadrocopter-navigation panel of figure 3.3; budget 7000 samples (35 iterations, the figures' axes) as the thesis gives no budget for this task"

  - id: ch4_mc_fixed_lstd_beats_brm
    section: "4.4.2"
    figure: "4.3"
    words: "model-based LSTD is more effective than model-based BRM when fitting the value function for all experimental variable combinations"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_3/lstd_g96_w01_delta, fig4_3/brm_g96_w01_delta]
      - [fig4_3/lstd_g96_w01_vanilla, fig4_3/brm_g96_w01_vanilla]
      - [fig4_3/lstd_g96_w04_delta, fig4_3/brm_g96_w04_delta]
      - [fig4_3/lstd_g96_w04_vanilla, fig4_3/brm_g96_w04_vanilla]
      - [fig4_3/lstd_g96_w10_delta, fig4_3/brm_g96_w10_delta]
      - [fig4_3/lstd_g96_w10_vanilla, fig4_3/brm_g96_w10_vanilla]
      - [fig4_3/lstd_g98_w01_delta, fig4_3/brm_g98_w01_delta]
      - [fig4_3/lstd_g98_w01_vanilla, fig4_3/brm_g98_w01_vanilla]
      - [fig4_3/lstd_g98_w04_delta, fig4_3/brm_g98_w04_delta]
      - [fig4_3/lstd_g98_w04_vanilla, fig4_3/brm_g98_w04_vanilla]
      - [fig4_3/lstd_g98_w10_delta, fig4_3/brm_g98_w10_delta]
      - [fig4_3/lstd_g98_w10_vanilla, fig4_3/brm_g98_w10_vanilla]
      - [fig4_3/lstd_g99_w01_delta, fig4_3/brm_g99_w01_delta]
      - [fig4_3/lstd_g99_w01_vanilla, fig4_3/brm_g99_w01_vanilla]
      - [fig4_3/lstd_g99_w04_delta, fig4_3/brm_g99_w04_delta]
      - [fig4_3/lstd_g99_w04_vanilla, fig4_3/brm_g99_w04_vanilla]
      - [fig4_3/lstd_g99_w10_delta, fig4_3/brm_g99_w10_delta]
      - [fig4_3/lstd_g99_w10_vanilla, fig4_3/brm_g99_w10_vanilla]
    alpha: 0.05
    note: "one pair per grid cell (γ_fit × ω × delta/vanilla), LSTD over BRM with the other settings equal"
  - id: ch4_cp_fixed_lstd_beats_brm
    section: "4.4.2"
    figure: "4.4"
    words: "model-based LSTD is more effective than model-based BRM when fitting the value function for all experimental variable combinations"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_4/lstd_g96_w01_delta, fig4_4/brm_g96_w01_delta]
      - [fig4_4/lstd_g96_w01_vanilla, fig4_4/brm_g96_w01_vanilla]
      - [fig4_4/lstd_g96_w04_delta, fig4_4/brm_g96_w04_delta]
      - [fig4_4/lstd_g96_w04_vanilla, fig4_4/brm_g96_w04_vanilla]
      - [fig4_4/lstd_g96_w10_delta, fig4_4/brm_g96_w10_delta]
      - [fig4_4/lstd_g96_w10_vanilla, fig4_4/brm_g96_w10_vanilla]
      - [fig4_4/lstd_g98_w01_delta, fig4_4/brm_g98_w01_delta]
      - [fig4_4/lstd_g98_w01_vanilla, fig4_4/brm_g98_w01_vanilla]
      - [fig4_4/lstd_g98_w04_delta, fig4_4/brm_g98_w04_delta]
      - [fig4_4/lstd_g98_w04_vanilla, fig4_4/brm_g98_w04_vanilla]
      - [fig4_4/lstd_g98_w10_delta, fig4_4/brm_g98_w10_delta]
      - [fig4_4/lstd_g98_w10_vanilla, fig4_4/brm_g98_w10_vanilla]
      - [fig4_4/lstd_g99_w01_delta, fig4_4/brm_g99_w01_delta]
      - [fig4_4/lstd_g99_w01_vanilla, fig4_4/brm_g99_w01_vanilla]
      - [fig4_4/lstd_g99_w04_delta, fig4_4/brm_g99_w04_delta]
      - [fig4_4/lstd_g99_w04_vanilla, fig4_4/brm_g99_w04_vanilla]
      - [fig4_4/lstd_g99_w10_delta, fig4_4/brm_g99_w10_delta]
      - [fig4_4/lstd_g99_w10_vanilla, fig4_4/brm_g99_w10_vanilla]
    alpha: 0.05
    note: "one pair per grid cell (γ_fit × ω × delta/vanilla), LSTD over BRM with the other settings equal"
  - id: ch4_mc_fixed_delta_beats_vanilla
    section: "4.4.2"
    figure: "4.3"
    words: "The delta model consistently out-performs the vanilla model in both MDPs for all combinations of experimental variables"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_3/brm_g96_w01_delta, fig4_3/brm_g96_w01_vanilla]
      - [fig4_3/brm_g96_w04_delta, fig4_3/brm_g96_w04_vanilla]
      - [fig4_3/brm_g96_w10_delta, fig4_3/brm_g96_w10_vanilla]
      - [fig4_3/lstd_g96_w01_delta, fig4_3/lstd_g96_w01_vanilla]
      - [fig4_3/lstd_g96_w04_delta, fig4_3/lstd_g96_w04_vanilla]
      - [fig4_3/lstd_g96_w10_delta, fig4_3/lstd_g96_w10_vanilla]
      - [fig4_3/brm_g98_w01_delta, fig4_3/brm_g98_w01_vanilla]
      - [fig4_3/brm_g98_w04_delta, fig4_3/brm_g98_w04_vanilla]
      - [fig4_3/brm_g98_w10_delta, fig4_3/brm_g98_w10_vanilla]
      - [fig4_3/lstd_g98_w01_delta, fig4_3/lstd_g98_w01_vanilla]
      - [fig4_3/lstd_g98_w04_delta, fig4_3/lstd_g98_w04_vanilla]
      - [fig4_3/lstd_g98_w10_delta, fig4_3/lstd_g98_w10_vanilla]
      - [fig4_3/brm_g99_w01_delta, fig4_3/brm_g99_w01_vanilla]
      - [fig4_3/brm_g99_w04_delta, fig4_3/brm_g99_w04_vanilla]
      - [fig4_3/brm_g99_w10_delta, fig4_3/brm_g99_w10_vanilla]
      - [fig4_3/lstd_g99_w01_delta, fig4_3/lstd_g99_w01_vanilla]
      - [fig4_3/lstd_g99_w04_delta, fig4_3/lstd_g99_w04_vanilla]
      - [fig4_3/lstd_g99_w10_delta, fig4_3/lstd_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_cp_fixed_delta_beats_vanilla
    section: "4.4.2"
    figure: "4.4"
    words: "The delta model consistently out-performs the vanilla model in both MDPs for all combinations of experimental variables"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_4/brm_g96_w01_delta, fig4_4/brm_g96_w01_vanilla]
      - [fig4_4/brm_g96_w04_delta, fig4_4/brm_g96_w04_vanilla]
      - [fig4_4/brm_g96_w10_delta, fig4_4/brm_g96_w10_vanilla]
      - [fig4_4/lstd_g96_w01_delta, fig4_4/lstd_g96_w01_vanilla]
      - [fig4_4/lstd_g96_w04_delta, fig4_4/lstd_g96_w04_vanilla]
      - [fig4_4/lstd_g96_w10_delta, fig4_4/lstd_g96_w10_vanilla]
      - [fig4_4/brm_g98_w01_delta, fig4_4/brm_g98_w01_vanilla]
      - [fig4_4/brm_g98_w04_delta, fig4_4/brm_g98_w04_vanilla]
      - [fig4_4/brm_g98_w10_delta, fig4_4/brm_g98_w10_vanilla]
      - [fig4_4/lstd_g98_w01_delta, fig4_4/lstd_g98_w01_vanilla]
      - [fig4_4/lstd_g98_w04_delta, fig4_4/lstd_g98_w04_vanilla]
      - [fig4_4/lstd_g98_w10_delta, fig4_4/lstd_g98_w10_vanilla]
      - [fig4_4/brm_g99_w01_delta, fig4_4/brm_g99_w01_vanilla]
      - [fig4_4/brm_g99_w04_delta, fig4_4/brm_g99_w04_vanilla]
      - [fig4_4/brm_g99_w10_delta, fig4_4/brm_g99_w10_vanilla]
      - [fig4_4/lstd_g99_w01_delta, fig4_4/lstd_g99_w01_vanilla]
      - [fig4_4/lstd_g99_w04_delta, fig4_4/lstd_g99_w04_vanilla]
      - [fig4_4/lstd_g99_w10_delta, fig4_4/lstd_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_mc_fixed_conservative_beats_greedy
    section: "4.4.2"
    figure: "4.3"
    words: "In all fixed state representation experiments, conservative updates (by setting ω = 0.1) outperform vanilla greedy updates"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_3/brm_g96_w01_delta, fig4_3/brm_g96_w10_delta]
      - [fig4_3/brm_g96_w01_vanilla, fig4_3/brm_g96_w10_vanilla]
      - [fig4_3/lstd_g96_w01_delta, fig4_3/lstd_g96_w10_delta]
      - [fig4_3/lstd_g96_w01_vanilla, fig4_3/lstd_g96_w10_vanilla]
      - [fig4_3/brm_g98_w01_delta, fig4_3/brm_g98_w10_delta]
      - [fig4_3/brm_g98_w01_vanilla, fig4_3/brm_g98_w10_vanilla]
      - [fig4_3/lstd_g98_w01_delta, fig4_3/lstd_g98_w10_delta]
      - [fig4_3/lstd_g98_w01_vanilla, fig4_3/lstd_g98_w10_vanilla]
      - [fig4_3/brm_g99_w01_delta, fig4_3/brm_g99_w10_delta]
      - [fig4_3/brm_g99_w01_vanilla, fig4_3/brm_g99_w10_vanilla]
      - [fig4_3/lstd_g99_w01_delta, fig4_3/lstd_g99_w10_delta]
      - [fig4_3/lstd_g99_w01_vanilla, fig4_3/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "ω = 0.1 over the greedy ω = 1 in every (fit, γ_fit, model) cell; ω = 0.4 is not part of the claim"
  - id: ch4_cp_fixed_conservative_beats_greedy
    section: "4.4.2"
    figure: "4.4"
    words: "In all fixed state representation experiments, conservative updates (by setting ω = 0.1) outperform vanilla greedy updates"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_4/brm_g96_w01_delta, fig4_4/brm_g96_w10_delta]
      - [fig4_4/brm_g96_w01_vanilla, fig4_4/brm_g96_w10_vanilla]
      - [fig4_4/lstd_g96_w01_delta, fig4_4/lstd_g96_w10_delta]
      - [fig4_4/lstd_g96_w01_vanilla, fig4_4/lstd_g96_w10_vanilla]
      - [fig4_4/brm_g98_w01_delta, fig4_4/brm_g98_w10_delta]
      - [fig4_4/brm_g98_w01_vanilla, fig4_4/brm_g98_w10_vanilla]
      - [fig4_4/lstd_g98_w01_delta, fig4_4/lstd_g98_w10_delta]
      - [fig4_4/lstd_g98_w01_vanilla, fig4_4/lstd_g98_w10_vanilla]
      - [fig4_4/brm_g99_w01_delta, fig4_4/brm_g99_w10_delta]
      - [fig4_4/brm_g99_w01_vanilla, fig4_4/brm_g99_w10_vanilla]
      - [fig4_4/lstd_g99_w01_delta, fig4_4/lstd_g99_w10_delta]
      - [fig4_4/lstd_g99_w01_vanilla, fig4_4/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "ω = 0.1 over the greedy ω = 1 in every (fit, γ_fit, model) cell; ω = 0.4 is not part of the claim"
  - id: ch4_mc_fixed_gamma_fit_096
    section: "4.4.2"
    figure: "4.3"
    words: "only when γ_fit = 0.96 then learning is quick and stable"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_3/brm_g96_w01_delta, fig4_3/brm_g98_w01_delta]
      - [fig4_3/brm_g96_w01_vanilla, fig4_3/brm_g98_w01_vanilla]
      - [fig4_3/brm_g96_w04_delta, fig4_3/brm_g98_w04_delta]
      - [fig4_3/brm_g96_w04_vanilla, fig4_3/brm_g98_w04_vanilla]
      - [fig4_3/brm_g96_w10_delta, fig4_3/brm_g98_w10_delta]
      - [fig4_3/brm_g96_w10_vanilla, fig4_3/brm_g98_w10_vanilla]
      - [fig4_3/lstd_g96_w01_delta, fig4_3/lstd_g98_w01_delta]
      - [fig4_3/lstd_g96_w01_vanilla, fig4_3/lstd_g98_w01_vanilla]
      - [fig4_3/lstd_g96_w04_delta, fig4_3/lstd_g98_w04_delta]
      - [fig4_3/lstd_g96_w04_vanilla, fig4_3/lstd_g98_w04_vanilla]
      - [fig4_3/lstd_g96_w10_delta, fig4_3/lstd_g98_w10_delta]
      - [fig4_3/lstd_g96_w10_vanilla, fig4_3/lstd_g98_w10_vanilla]
      - [fig4_3/brm_g96_w01_delta, fig4_3/brm_g99_w01_delta]
      - [fig4_3/brm_g96_w01_vanilla, fig4_3/brm_g99_w01_vanilla]
      - [fig4_3/brm_g96_w04_delta, fig4_3/brm_g99_w04_delta]
      - [fig4_3/brm_g96_w04_vanilla, fig4_3/brm_g99_w04_vanilla]
      - [fig4_3/brm_g96_w10_delta, fig4_3/brm_g99_w10_delta]
      - [fig4_3/brm_g96_w10_vanilla, fig4_3/brm_g99_w10_vanilla]
      - [fig4_3/lstd_g96_w01_delta, fig4_3/lstd_g99_w01_delta]
      - [fig4_3/lstd_g96_w01_vanilla, fig4_3/lstd_g99_w01_vanilla]
      - [fig4_3/lstd_g96_w04_delta, fig4_3/lstd_g99_w04_delta]
      - [fig4_3/lstd_g96_w04_vanilla, fig4_3/lstd_g99_w04_vanilla]
      - [fig4_3/lstd_g96_w10_delta, fig4_3/lstd_g99_w10_delta]
      - [fig4_3/lstd_g96_w10_vanilla, fig4_3/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "\"only when\" read as γ_fit = 0.96 beating both 0.98 and 0.99 with the other settings equal; \"quick and stable\" as the mean return over the iterations"
  - id: ch4_cp_fixed_gamma_fit_096
    section: "4.4.2"
    figure: "4.4"
    words: "only when γ_fit = 0.96 then learning is quick and stable"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_4/brm_g96_w01_delta, fig4_4/brm_g98_w01_delta]
      - [fig4_4/brm_g96_w01_vanilla, fig4_4/brm_g98_w01_vanilla]
      - [fig4_4/brm_g96_w04_delta, fig4_4/brm_g98_w04_delta]
      - [fig4_4/brm_g96_w04_vanilla, fig4_4/brm_g98_w04_vanilla]
      - [fig4_4/brm_g96_w10_delta, fig4_4/brm_g98_w10_delta]
      - [fig4_4/brm_g96_w10_vanilla, fig4_4/brm_g98_w10_vanilla]
      - [fig4_4/lstd_g96_w01_delta, fig4_4/lstd_g98_w01_delta]
      - [fig4_4/lstd_g96_w01_vanilla, fig4_4/lstd_g98_w01_vanilla]
      - [fig4_4/lstd_g96_w04_delta, fig4_4/lstd_g98_w04_delta]
      - [fig4_4/lstd_g96_w04_vanilla, fig4_4/lstd_g98_w04_vanilla]
      - [fig4_4/lstd_g96_w10_delta, fig4_4/lstd_g98_w10_delta]
      - [fig4_4/lstd_g96_w10_vanilla, fig4_4/lstd_g98_w10_vanilla]
      - [fig4_4/brm_g96_w01_delta, fig4_4/brm_g99_w01_delta]
      - [fig4_4/brm_g96_w01_vanilla, fig4_4/brm_g99_w01_vanilla]
      - [fig4_4/brm_g96_w04_delta, fig4_4/brm_g99_w04_delta]
      - [fig4_4/brm_g96_w04_vanilla, fig4_4/brm_g99_w04_vanilla]
      - [fig4_4/brm_g96_w10_delta, fig4_4/brm_g99_w10_delta]
      - [fig4_4/brm_g96_w10_vanilla, fig4_4/brm_g99_w10_vanilla]
      - [fig4_4/lstd_g96_w01_delta, fig4_4/lstd_g99_w01_delta]
      - [fig4_4/lstd_g96_w01_vanilla, fig4_4/lstd_g99_w01_vanilla]
      - [fig4_4/lstd_g96_w04_delta, fig4_4/lstd_g99_w04_delta]
      - [fig4_4/lstd_g96_w04_vanilla, fig4_4/lstd_g99_w04_vanilla]
      - [fig4_4/lstd_g96_w10_delta, fig4_4/lstd_g99_w10_delta]
      - [fig4_4/lstd_g96_w10_vanilla, fig4_4/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "\"only when\" read as γ_fit = 0.96 beating both 0.98 and 0.99 with the other settings equal; \"quick and stable\" as the mean return over the iterations"
  - id: ch4_mc_fixed_best_line
    section: "4.4.2"
    figure: "4.3"
    words: "The best parameter settings learn good policies in 1000 and 2000 transition samples for the mountain car and cart-pole respectively"
    statistic: samples_to_line
    budget: 1000
    line: 40
    test: at_most
    run: fig4_3/lstd_g96_w01_delta
    threshold: 1000
    alpha: 0.05
    note: "the best setting fixed from §4.4.2's words (LSTD, delta model, ω = 0.1, γ_fit = 0.96), the one figure 7.1 draws; \"good\" read as the near-optimal line of §3.1.4, the only line the thesis gives for this task; \"in N samples\" read as reaching it by then"
  - id: ch4_cp_fixed_best_line
    section: "4.4.2"
    figure: "4.4"
    words: "The best parameter settings learn good policies in 1000 and 2000 transition samples for the mountain car and cart-pole respectively"
    statistic: samples_to_line
    budget: 2000
    line: 50
    test: at_most
    run: fig4_4/lstd_g96_w01_delta
    threshold: 2000
    alpha: 0.05
    note: "the best setting fixed from §4.4.2's words (LSTD, delta model, ω = 0.1, γ_fit = 0.96), the one figure 7.2 draws; \"good\" read as the near-optimal line of §3.1.4, the only line the thesis gives for this task; \"in N samples\" read as reaching it by then"
  - id: ch4_mc_learnt_lstd_beats_brm
    section: "4.4.3"
    figure: "4.5"
    words: "However the same observations remain; such as ... LSTD is superior to BRM"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_5/lstd_g96_w01_delta, fig4_5/brm_g96_w01_delta]
      - [fig4_5/lstd_g96_w01_vanilla, fig4_5/brm_g96_w01_vanilla]
      - [fig4_5/lstd_g96_w04_delta, fig4_5/brm_g96_w04_delta]
      - [fig4_5/lstd_g96_w04_vanilla, fig4_5/brm_g96_w04_vanilla]
      - [fig4_5/lstd_g96_w10_delta, fig4_5/brm_g96_w10_delta]
      - [fig4_5/lstd_g96_w10_vanilla, fig4_5/brm_g96_w10_vanilla]
      - [fig4_5/lstd_g98_w01_delta, fig4_5/brm_g98_w01_delta]
      - [fig4_5/lstd_g98_w01_vanilla, fig4_5/brm_g98_w01_vanilla]
      - [fig4_5/lstd_g98_w04_delta, fig4_5/brm_g98_w04_delta]
      - [fig4_5/lstd_g98_w04_vanilla, fig4_5/brm_g98_w04_vanilla]
      - [fig4_5/lstd_g98_w10_delta, fig4_5/brm_g98_w10_delta]
      - [fig4_5/lstd_g98_w10_vanilla, fig4_5/brm_g98_w10_vanilla]
      - [fig4_5/lstd_g99_w01_delta, fig4_5/brm_g99_w01_delta]
      - [fig4_5/lstd_g99_w01_vanilla, fig4_5/brm_g99_w01_vanilla]
      - [fig4_5/lstd_g99_w04_delta, fig4_5/brm_g99_w04_delta]
      - [fig4_5/lstd_g99_w04_vanilla, fig4_5/brm_g99_w04_vanilla]
      - [fig4_5/lstd_g99_w10_delta, fig4_5/brm_g99_w10_delta]
      - [fig4_5/lstd_g99_w10_vanilla, fig4_5/brm_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_cp_learnt_lstd_beats_brm
    section: "4.4.3"
    figure: "4.6"
    words: "However the same observations remain; such as ... LSTD is superior to BRM"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_6/lstd_g96_w01_delta, fig4_6/brm_g96_w01_delta]
      - [fig4_6/lstd_g96_w01_vanilla, fig4_6/brm_g96_w01_vanilla]
      - [fig4_6/lstd_g96_w04_delta, fig4_6/brm_g96_w04_delta]
      - [fig4_6/lstd_g96_w04_vanilla, fig4_6/brm_g96_w04_vanilla]
      - [fig4_6/lstd_g96_w10_delta, fig4_6/brm_g96_w10_delta]
      - [fig4_6/lstd_g96_w10_vanilla, fig4_6/brm_g96_w10_vanilla]
      - [fig4_6/lstd_g98_w01_delta, fig4_6/brm_g98_w01_delta]
      - [fig4_6/lstd_g98_w01_vanilla, fig4_6/brm_g98_w01_vanilla]
      - [fig4_6/lstd_g98_w04_delta, fig4_6/brm_g98_w04_delta]
      - [fig4_6/lstd_g98_w04_vanilla, fig4_6/brm_g98_w04_vanilla]
      - [fig4_6/lstd_g98_w10_delta, fig4_6/brm_g98_w10_delta]
      - [fig4_6/lstd_g98_w10_vanilla, fig4_6/brm_g98_w10_vanilla]
      - [fig4_6/lstd_g99_w01_delta, fig4_6/brm_g99_w01_delta]
      - [fig4_6/lstd_g99_w01_vanilla, fig4_6/brm_g99_w01_vanilla]
      - [fig4_6/lstd_g99_w04_delta, fig4_6/brm_g99_w04_delta]
      - [fig4_6/lstd_g99_w04_vanilla, fig4_6/brm_g99_w04_vanilla]
      - [fig4_6/lstd_g99_w10_delta, fig4_6/brm_g99_w10_delta]
      - [fig4_6/lstd_g99_w10_vanilla, fig4_6/brm_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_nav_learnt_lstd_beats_brm
    section: "4.4.3"
    figure: "4.7"
    words: "However the same observations remain; such as ... LSTD is superior to BRM"
    statistic: mean_return
    budget: 7000
    test: every_pair
    pairs:
      - [fig4_7/lstd_g96_w01_delta, fig4_7/brm_g96_w01_delta]
      - [fig4_7/lstd_g96_w01_vanilla, fig4_7/brm_g96_w01_vanilla]
      - [fig4_7/lstd_g96_w04_delta, fig4_7/brm_g96_w04_delta]
      - [fig4_7/lstd_g96_w04_vanilla, fig4_7/brm_g96_w04_vanilla]
      - [fig4_7/lstd_g96_w10_delta, fig4_7/brm_g96_w10_delta]
      - [fig4_7/lstd_g96_w10_vanilla, fig4_7/brm_g96_w10_vanilla]
      - [fig4_7/lstd_g98_w01_delta, fig4_7/brm_g98_w01_delta]
      - [fig4_7/lstd_g98_w01_vanilla, fig4_7/brm_g98_w01_vanilla]
      - [fig4_7/lstd_g98_w04_delta, fig4_7/brm_g98_w04_delta]
      - [fig4_7/lstd_g98_w04_vanilla, fig4_7/brm_g98_w04_vanilla]
      - [fig4_7/lstd_g98_w10_delta, fig4_7/brm_g98_w10_delta]
      - [fig4_7/lstd_g98_w10_vanilla, fig4_7/brm_g98_w10_vanilla]
      - [fig4_7/lstd_g99_w01_delta, fig4_7/brm_g99_w01_delta]
      - [fig4_7/lstd_g99_w01_vanilla, fig4_7/brm_g99_w01_vanilla]
      - [fig4_7/lstd_g99_w04_delta, fig4_7/brm_g99_w04_delta]
      - [fig4_7/lstd_g99_w04_vanilla, fig4_7/brm_g99_w04_vanilla]
      - [fig4_7/lstd_g99_w10_delta, fig4_7/brm_g99_w10_delta]
      - [fig4_7/lstd_g99_w10_vanilla, fig4_7/brm_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_mc_learnt_delta_beats_vanilla
    section: "4.4.3"
    figure: "4.5"
    words: "However the same observations remain; such as delta models are more effective"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_5/brm_g96_w01_delta, fig4_5/brm_g96_w01_vanilla]
      - [fig4_5/brm_g96_w04_delta, fig4_5/brm_g96_w04_vanilla]
      - [fig4_5/brm_g96_w10_delta, fig4_5/brm_g96_w10_vanilla]
      - [fig4_5/lstd_g96_w01_delta, fig4_5/lstd_g96_w01_vanilla]
      - [fig4_5/lstd_g96_w04_delta, fig4_5/lstd_g96_w04_vanilla]
      - [fig4_5/lstd_g96_w10_delta, fig4_5/lstd_g96_w10_vanilla]
      - [fig4_5/brm_g98_w01_delta, fig4_5/brm_g98_w01_vanilla]
      - [fig4_5/brm_g98_w04_delta, fig4_5/brm_g98_w04_vanilla]
      - [fig4_5/brm_g98_w10_delta, fig4_5/brm_g98_w10_vanilla]
      - [fig4_5/lstd_g98_w01_delta, fig4_5/lstd_g98_w01_vanilla]
      - [fig4_5/lstd_g98_w04_delta, fig4_5/lstd_g98_w04_vanilla]
      - [fig4_5/lstd_g98_w10_delta, fig4_5/lstd_g98_w10_vanilla]
      - [fig4_5/brm_g99_w01_delta, fig4_5/brm_g99_w01_vanilla]
      - [fig4_5/brm_g99_w04_delta, fig4_5/brm_g99_w04_vanilla]
      - [fig4_5/brm_g99_w10_delta, fig4_5/brm_g99_w10_vanilla]
      - [fig4_5/lstd_g99_w01_delta, fig4_5/lstd_g99_w01_vanilla]
      - [fig4_5/lstd_g99_w04_delta, fig4_5/lstd_g99_w04_vanilla]
      - [fig4_5/lstd_g99_w10_delta, fig4_5/lstd_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_cp_learnt_delta_beats_vanilla
    section: "4.4.3"
    figure: "4.6"
    words: "However the same observations remain; such as delta models are more effective"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_6/brm_g96_w01_delta, fig4_6/brm_g96_w01_vanilla]
      - [fig4_6/brm_g96_w04_delta, fig4_6/brm_g96_w04_vanilla]
      - [fig4_6/brm_g96_w10_delta, fig4_6/brm_g96_w10_vanilla]
      - [fig4_6/lstd_g96_w01_delta, fig4_6/lstd_g96_w01_vanilla]
      - [fig4_6/lstd_g96_w04_delta, fig4_6/lstd_g96_w04_vanilla]
      - [fig4_6/lstd_g96_w10_delta, fig4_6/lstd_g96_w10_vanilla]
      - [fig4_6/brm_g98_w01_delta, fig4_6/brm_g98_w01_vanilla]
      - [fig4_6/brm_g98_w04_delta, fig4_6/brm_g98_w04_vanilla]
      - [fig4_6/brm_g98_w10_delta, fig4_6/brm_g98_w10_vanilla]
      - [fig4_6/lstd_g98_w01_delta, fig4_6/lstd_g98_w01_vanilla]
      - [fig4_6/lstd_g98_w04_delta, fig4_6/lstd_g98_w04_vanilla]
      - [fig4_6/lstd_g98_w10_delta, fig4_6/lstd_g98_w10_vanilla]
      - [fig4_6/brm_g99_w01_delta, fig4_6/brm_g99_w01_vanilla]
      - [fig4_6/brm_g99_w04_delta, fig4_6/brm_g99_w04_vanilla]
      - [fig4_6/brm_g99_w10_delta, fig4_6/brm_g99_w10_vanilla]
      - [fig4_6/lstd_g99_w01_delta, fig4_6/lstd_g99_w01_vanilla]
      - [fig4_6/lstd_g99_w04_delta, fig4_6/lstd_g99_w04_vanilla]
      - [fig4_6/lstd_g99_w10_delta, fig4_6/lstd_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_nav_learnt_delta_beats_vanilla
    section: "4.4.3"
    figure: "4.7"
    words: "However the same observations remain; such as delta models are more effective"
    statistic: mean_return
    budget: 7000
    test: every_pair
    pairs:
      - [fig4_7/brm_g96_w01_delta, fig4_7/brm_g96_w01_vanilla]
      - [fig4_7/brm_g96_w04_delta, fig4_7/brm_g96_w04_vanilla]
      - [fig4_7/brm_g96_w10_delta, fig4_7/brm_g96_w10_vanilla]
      - [fig4_7/lstd_g96_w01_delta, fig4_7/lstd_g96_w01_vanilla]
      - [fig4_7/lstd_g96_w04_delta, fig4_7/lstd_g96_w04_vanilla]
      - [fig4_7/lstd_g96_w10_delta, fig4_7/lstd_g96_w10_vanilla]
      - [fig4_7/brm_g98_w01_delta, fig4_7/brm_g98_w01_vanilla]
      - [fig4_7/brm_g98_w04_delta, fig4_7/brm_g98_w04_vanilla]
      - [fig4_7/brm_g98_w10_delta, fig4_7/brm_g98_w10_vanilla]
      - [fig4_7/lstd_g98_w01_delta, fig4_7/lstd_g98_w01_vanilla]
      - [fig4_7/lstd_g98_w04_delta, fig4_7/lstd_g98_w04_vanilla]
      - [fig4_7/lstd_g98_w10_delta, fig4_7/lstd_g98_w10_vanilla]
      - [fig4_7/brm_g99_w01_delta, fig4_7/brm_g99_w01_vanilla]
      - [fig4_7/brm_g99_w04_delta, fig4_7/brm_g99_w04_vanilla]
      - [fig4_7/brm_g99_w10_delta, fig4_7/brm_g99_w10_vanilla]
      - [fig4_7/lstd_g99_w01_delta, fig4_7/lstd_g99_w01_vanilla]
      - [fig4_7/lstd_g99_w04_delta, fig4_7/lstd_g99_w04_vanilla]
      - [fig4_7/lstd_g99_w10_delta, fig4_7/lstd_g99_w10_vanilla]
    alpha: 0.05
  - id: ch4_mc_learnt_gamma_fit_096
    section: "4.4.3"
    figure: "4.5"
    words: "γ_fit = 0.96 is more effective than using the MDP's γ = 0.99"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_5/brm_g96_w01_delta, fig4_5/brm_g99_w01_delta]
      - [fig4_5/brm_g96_w01_vanilla, fig4_5/brm_g99_w01_vanilla]
      - [fig4_5/brm_g96_w04_delta, fig4_5/brm_g99_w04_delta]
      - [fig4_5/brm_g96_w04_vanilla, fig4_5/brm_g99_w04_vanilla]
      - [fig4_5/brm_g96_w10_delta, fig4_5/brm_g99_w10_delta]
      - [fig4_5/brm_g96_w10_vanilla, fig4_5/brm_g99_w10_vanilla]
      - [fig4_5/lstd_g96_w01_delta, fig4_5/lstd_g99_w01_delta]
      - [fig4_5/lstd_g96_w01_vanilla, fig4_5/lstd_g99_w01_vanilla]
      - [fig4_5/lstd_g96_w04_delta, fig4_5/lstd_g99_w04_delta]
      - [fig4_5/lstd_g96_w04_vanilla, fig4_5/lstd_g99_w04_vanilla]
      - [fig4_5/lstd_g96_w10_delta, fig4_5/lstd_g99_w10_delta]
      - [fig4_5/lstd_g96_w10_vanilla, fig4_5/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "against γ_fit = 0.99 only, as the words say"
  - id: ch4_cp_learnt_gamma_fit_096
    section: "4.4.3"
    figure: "4.6"
    words: "γ_fit = 0.96 is more effective than using the MDP's γ = 0.99"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_6/brm_g96_w01_delta, fig4_6/brm_g99_w01_delta]
      - [fig4_6/brm_g96_w01_vanilla, fig4_6/brm_g99_w01_vanilla]
      - [fig4_6/brm_g96_w04_delta, fig4_6/brm_g99_w04_delta]
      - [fig4_6/brm_g96_w04_vanilla, fig4_6/brm_g99_w04_vanilla]
      - [fig4_6/brm_g96_w10_delta, fig4_6/brm_g99_w10_delta]
      - [fig4_6/brm_g96_w10_vanilla, fig4_6/brm_g99_w10_vanilla]
      - [fig4_6/lstd_g96_w01_delta, fig4_6/lstd_g99_w01_delta]
      - [fig4_6/lstd_g96_w01_vanilla, fig4_6/lstd_g99_w01_vanilla]
      - [fig4_6/lstd_g96_w04_delta, fig4_6/lstd_g99_w04_delta]
      - [fig4_6/lstd_g96_w04_vanilla, fig4_6/lstd_g99_w04_vanilla]
      - [fig4_6/lstd_g96_w10_delta, fig4_6/lstd_g99_w10_delta]
      - [fig4_6/lstd_g96_w10_vanilla, fig4_6/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "against γ_fit = 0.99 only, as the words say"
  - id: ch4_nav_learnt_gamma_fit_096
    section: "4.4.3"
    figure: "4.7"
    words: "γ_fit = 0.96 is more effective than using the MDP's γ = 0.99"
    statistic: mean_return
    budget: 7000
    test: every_pair
    pairs:
      - [fig4_7/brm_g96_w01_delta, fig4_7/brm_g99_w01_delta]
      - [fig4_7/brm_g96_w01_vanilla, fig4_7/brm_g99_w01_vanilla]
      - [fig4_7/brm_g96_w04_delta, fig4_7/brm_g99_w04_delta]
      - [fig4_7/brm_g96_w04_vanilla, fig4_7/brm_g99_w04_vanilla]
      - [fig4_7/brm_g96_w10_delta, fig4_7/brm_g99_w10_delta]
      - [fig4_7/brm_g96_w10_vanilla, fig4_7/brm_g99_w10_vanilla]
      - [fig4_7/lstd_g96_w01_delta, fig4_7/lstd_g99_w01_delta]
      - [fig4_7/lstd_g96_w01_vanilla, fig4_7/lstd_g99_w01_vanilla]
      - [fig4_7/lstd_g96_w04_delta, fig4_7/lstd_g99_w04_delta]
      - [fig4_7/lstd_g96_w04_vanilla, fig4_7/lstd_g99_w04_vanilla]
      - [fig4_7/lstd_g96_w10_delta, fig4_7/lstd_g99_w10_delta]
      - [fig4_7/lstd_g96_w10_vanilla, fig4_7/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "against γ_fit = 0.99 only, as the words say"
  - id: ch4_mc_fixed_beats_learnt
    section: "4.4.3"
    figure: "4.5"
    words: "Unfortunately using adaptive state representation leads to a considerable performance degradation"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [fig4_3/brm_g96_w01_delta, fig4_5/brm_g96_w01_delta]
      - [fig4_3/brm_g96_w01_vanilla, fig4_5/brm_g96_w01_vanilla]
      - [fig4_3/brm_g96_w04_delta, fig4_5/brm_g96_w04_delta]
      - [fig4_3/brm_g96_w04_vanilla, fig4_5/brm_g96_w04_vanilla]
      - [fig4_3/brm_g96_w10_delta, fig4_5/brm_g96_w10_delta]
      - [fig4_3/brm_g96_w10_vanilla, fig4_5/brm_g96_w10_vanilla]
      - [fig4_3/lstd_g96_w01_delta, fig4_5/lstd_g96_w01_delta]
      - [fig4_3/lstd_g96_w01_vanilla, fig4_5/lstd_g96_w01_vanilla]
      - [fig4_3/lstd_g96_w04_delta, fig4_5/lstd_g96_w04_delta]
      - [fig4_3/lstd_g96_w04_vanilla, fig4_5/lstd_g96_w04_vanilla]
      - [fig4_3/lstd_g96_w10_delta, fig4_5/lstd_g96_w10_delta]
      - [fig4_3/lstd_g96_w10_vanilla, fig4_5/lstd_g96_w10_vanilla]
      - [fig4_3/brm_g98_w01_delta, fig4_5/brm_g98_w01_delta]
      - [fig4_3/brm_g98_w01_vanilla, fig4_5/brm_g98_w01_vanilla]
      - [fig4_3/brm_g98_w04_delta, fig4_5/brm_g98_w04_delta]
      - [fig4_3/brm_g98_w04_vanilla, fig4_5/brm_g98_w04_vanilla]
      - [fig4_3/brm_g98_w10_delta, fig4_5/brm_g98_w10_delta]
      - [fig4_3/brm_g98_w10_vanilla, fig4_5/brm_g98_w10_vanilla]
      - [fig4_3/lstd_g98_w01_delta, fig4_5/lstd_g98_w01_delta]
      - [fig4_3/lstd_g98_w01_vanilla, fig4_5/lstd_g98_w01_vanilla]
      - [fig4_3/lstd_g98_w04_delta, fig4_5/lstd_g98_w04_delta]
      - [fig4_3/lstd_g98_w04_vanilla, fig4_5/lstd_g98_w04_vanilla]
      - [fig4_3/lstd_g98_w10_delta, fig4_5/lstd_g98_w10_delta]
      - [fig4_3/lstd_g98_w10_vanilla, fig4_5/lstd_g98_w10_vanilla]
      - [fig4_3/brm_g99_w01_delta, fig4_5/brm_g99_w01_delta]
      - [fig4_3/brm_g99_w01_vanilla, fig4_5/brm_g99_w01_vanilla]
      - [fig4_3/brm_g99_w04_delta, fig4_5/brm_g99_w04_delta]
      - [fig4_3/brm_g99_w04_vanilla, fig4_5/brm_g99_w04_vanilla]
      - [fig4_3/brm_g99_w10_delta, fig4_5/brm_g99_w10_delta]
      - [fig4_3/brm_g99_w10_vanilla, fig4_5/brm_g99_w10_vanilla]
      - [fig4_3/lstd_g99_w01_delta, fig4_5/lstd_g99_w01_delta]
      - [fig4_3/lstd_g99_w01_vanilla, fig4_5/lstd_g99_w01_vanilla]
      - [fig4_3/lstd_g99_w04_delta, fig4_5/lstd_g99_w04_delta]
      - [fig4_3/lstd_g99_w04_vanilla, fig4_5/lstd_g99_w04_vanilla]
      - [fig4_3/lstd_g99_w10_delta, fig4_5/lstd_g99_w10_delta]
      - [fig4_3/lstd_g99_w10_vanilla, fig4_5/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "each grid cell with fixed φ (figure 4.3) over the same cell with learnt φ"
  - id: ch4_cp_fixed_beats_learnt
    section: "4.4.3"
    figure: "4.6"
    words: "Unfortunately using adaptive state representation leads to a considerable performance degradation"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [fig4_4/brm_g96_w01_delta, fig4_6/brm_g96_w01_delta]
      - [fig4_4/brm_g96_w01_vanilla, fig4_6/brm_g96_w01_vanilla]
      - [fig4_4/brm_g96_w04_delta, fig4_6/brm_g96_w04_delta]
      - [fig4_4/brm_g96_w04_vanilla, fig4_6/brm_g96_w04_vanilla]
      - [fig4_4/brm_g96_w10_delta, fig4_6/brm_g96_w10_delta]
      - [fig4_4/brm_g96_w10_vanilla, fig4_6/brm_g96_w10_vanilla]
      - [fig4_4/lstd_g96_w01_delta, fig4_6/lstd_g96_w01_delta]
      - [fig4_4/lstd_g96_w01_vanilla, fig4_6/lstd_g96_w01_vanilla]
      - [fig4_4/lstd_g96_w04_delta, fig4_6/lstd_g96_w04_delta]
      - [fig4_4/lstd_g96_w04_vanilla, fig4_6/lstd_g96_w04_vanilla]
      - [fig4_4/lstd_g96_w10_delta, fig4_6/lstd_g96_w10_delta]
      - [fig4_4/lstd_g96_w10_vanilla, fig4_6/lstd_g96_w10_vanilla]
      - [fig4_4/brm_g98_w01_delta, fig4_6/brm_g98_w01_delta]
      - [fig4_4/brm_g98_w01_vanilla, fig4_6/brm_g98_w01_vanilla]
      - [fig4_4/brm_g98_w04_delta, fig4_6/brm_g98_w04_delta]
      - [fig4_4/brm_g98_w04_vanilla, fig4_6/brm_g98_w04_vanilla]
      - [fig4_4/brm_g98_w10_delta, fig4_6/brm_g98_w10_delta]
      - [fig4_4/brm_g98_w10_vanilla, fig4_6/brm_g98_w10_vanilla]
      - [fig4_4/lstd_g98_w01_delta, fig4_6/lstd_g98_w01_delta]
      - [fig4_4/lstd_g98_w01_vanilla, fig4_6/lstd_g98_w01_vanilla]
      - [fig4_4/lstd_g98_w04_delta, fig4_6/lstd_g98_w04_delta]
      - [fig4_4/lstd_g98_w04_vanilla, fig4_6/lstd_g98_w04_vanilla]
      - [fig4_4/lstd_g98_w10_delta, fig4_6/lstd_g98_w10_delta]
      - [fig4_4/lstd_g98_w10_vanilla, fig4_6/lstd_g98_w10_vanilla]
      - [fig4_4/brm_g99_w01_delta, fig4_6/brm_g99_w01_delta]
      - [fig4_4/brm_g99_w01_vanilla, fig4_6/brm_g99_w01_vanilla]
      - [fig4_4/brm_g99_w04_delta, fig4_6/brm_g99_w04_delta]
      - [fig4_4/brm_g99_w04_vanilla, fig4_6/brm_g99_w04_vanilla]
      - [fig4_4/brm_g99_w10_delta, fig4_6/brm_g99_w10_delta]
      - [fig4_4/brm_g99_w10_vanilla, fig4_6/brm_g99_w10_vanilla]
      - [fig4_4/lstd_g99_w01_delta, fig4_6/lstd_g99_w01_delta]
      - [fig4_4/lstd_g99_w01_vanilla, fig4_6/lstd_g99_w01_vanilla]
      - [fig4_4/lstd_g99_w04_delta, fig4_6/lstd_g99_w04_delta]
      - [fig4_4/lstd_g99_w04_vanilla, fig4_6/lstd_g99_w04_vanilla]
      - [fig4_4/lstd_g99_w10_delta, fig4_6/lstd_g99_w10_delta]
      - [fig4_4/lstd_g99_w10_vanilla, fig4_6/lstd_g99_w10_vanilla]
    alpha: 0.05
    note: "each grid cell with fixed φ (figure 4.4) over the same cell with learnt φ"

  - id: ch5_mc_lasso_beats_l1proj
    section: "5.3.3"
    figure: "5.1"
    words: "Empirical results in fig. 5.1 to fig. 5.4 consistently demonstrate that the lasso projection contraction constraint on α(s,a) outperforms the previously used fast L1-projection"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig5_1/ccme
    over: fig5_1/ccme_l1proj
    alpha: 0.05
    note: "the thesis adds: \"The difference in performance is significant even as a tolerance parameter of the fast L1-projection is set to zero\""
  - id: ch5_cp_lasso_beats_l1proj
    section: "5.3.3"
    figure: "5.2"
    words: "Empirical results in fig. 5.1 to fig. 5.4 consistently demonstrate that the lasso projection contraction constraint on α(s,a) outperforms the previously used fast L1-projection"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig5_2/ccme
    over: fig5_2/ccme_l1proj
    alpha: 0.05
  - id: ch5_nav_lasso_beats_l1proj
    section: "5.3.3"
    figure: "5.3"
    words: "Empirical results in fig. 5.1 to fig. 5.4 consistently demonstrate that the lasso projection contraction constraint on α(s,a) outperforms the previously used fast L1-projection"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig5_3/ccme
    over: fig5_3/ccme_l1proj
    alpha: 0.05
  - id: ch5_hold_lasso_beats_l1proj
    section: "5.3.3"
    figure: "5.4"
    words: "Empirical results in fig. 5.1 to fig. 5.4 consistently demonstrate that the lasso projection contraction constraint on α(s,a) outperforms the previously used fast L1-projection"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig5_4/ccme
    over: fig5_4/ccme_l1proj
    alpha: 0.05
  - id: ch5_mc_ccme_beats_cme_schur_l1proj
    section: "5.4"
    figure: "7.1"
    words: "Referring section 7.1, the CCME algorithm generally outperforms the CME (modified with the Schur kernel inverse and fast L1-projection contraction constraint)"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig5_1/ccme
    over: fig5_1/cme_schur_l1proj
    alpha: 0.05
    note: "\"generally\": tested on the two benchmark MDPs; the curves are figure 7.1's (its CME-Schur-L1ProjSparse is this run)"
  - id: ch5_cp_ccme_beats_cme_schur_l1proj
    section: "5.4"
    figure: "7.2"
    words: "Referring section 7.1, the CCME algorithm generally outperforms the CME (modified with the Schur kernel inverse and fast L1-projection contraction constraint)"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig5_2/ccme
    over: fig5_2/cme_schur_l1proj
    alpha: 0.05
    note: "\"generally\": tested on the two benchmark MDPs; the curves are figure 7.2's (its CME-Schur-L1ProjSparse is this run)"
  - id: ch5_mc_ccme_beats_pcme
    section: "5.3.1"
    figure: "7.1"
    words: "The CCME outperforms the PCME in learning better policies"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig5_1/ccme
    over: fig4_3/lstd_g96_w01_delta
    alpha: 0.05
    note: "PCME is the setting figure 7.1 draws (LSTD, delta, ω = 0.1, γ_fit = 0.96; fixed φ); paired by seed across the two experiments"
  - id: ch5_cp_ccme_beats_pcme
    section: "5.3.1"
    figure: "7.2"
    words: "The CCME outperforms the PCME in learning better policies"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig5_2/ccme
    over: fig4_4/lstd_g96_w01_delta
    alpha: 0.05
    note: "PCME is the setting figure 7.2 draws (LSTD, delta, ω = 0.1, γ_fit = 0.96; fixed φ); paired by seed across the two experiments"
  - id: ch5_nav_ccme_beats_pcme
    section: "5.3.1"
    figure: "7.3"
    words: "The CCME outperforms the PCME in learning better policies"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig5_3/ccme
    over: fig4_7/lstd_g96_w01_delta
    alpha: 0.05
    note: "PCME is the setting figure 7.3 draws (LSTD, delta, ω = 0.1, γ_fit = 0.96; learnt φ); paired by seed across the two experiments"
  - id: ch5_mc_delta_planning_monotone
    section: "5.3.4"
    figure: "5.5"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... controlling the size of C has a direct effect on the cost of planning"
    statistic: seconds_per_iteration
    budget: 2000
    stage: planning_seconds
    test: monotone
    runs: [fig5_5/delta_0_1, fig5_5/delta_0_17, fig5_5/delta_0_28, fig5_5/delta_0_46, fig5_5/delta_0_77, fig5_5/delta_1]
    direction: decreasing
    alpha: 0.05
    note: "planning seconds fall as δ_lossy grows (0.1 → 1, figure 5.6's legend); the |C| half of the words is under not_tested; δ = 1 keeps C at one state"
  - id: ch5_cp_delta_planning_monotone
    section: "5.3.4"
    figure: "5.6"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... controlling the size of C has a direct effect on the cost of planning"
    statistic: seconds_per_iteration
    budget: 4000
    stage: planning_seconds
    test: monotone
    runs: [fig5_6/delta_0_1, fig5_6/delta_0_17, fig5_6/delta_0_28, fig5_6/delta_0_46, fig5_6/delta_0_77, fig5_6/delta_1]
    direction: decreasing
    alpha: 0.05
  - id: ch5_nav_delta_planning_monotone
    section: "5.3.4"
    figure: "5.7"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... controlling the size of C has a direct effect on the cost of planning"
    statistic: seconds_per_iteration
    budget: 7000
    stage: planning_seconds
    test: monotone
    runs: [fig5_7/delta_0_1, fig5_7/delta_0_17, fig5_7/delta_0_28, fig5_7/delta_0_46, fig5_7/delta_0_77, fig5_7/delta_1]
    direction: decreasing
    alpha: 0.05
  - id: ch5_hold_delta_planning_monotone
    section: "5.3.4"
    figure: "5.8"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... controlling the size of C has a direct effect on the cost of planning"
    statistic: seconds_per_iteration
    budget: 7000
    stage: planning_seconds
    test: monotone
    runs: [fig5_8/delta_0_1, fig5_8/delta_0_17, fig5_8/delta_0_28, fig5_8/delta_0_46, fig5_8/delta_0_77, fig5_8/delta_1]
    direction: decreasing
    alpha: 0.05

  - id: ch5_mc_delta_support_monotone
    section: "5.3.4"
    figure: "5.5"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... The empirical results for all MDPs are consistent with this"
    statistic: support_size
    budget: 2000
    test: monotone
    runs: [fig5_5/delta_0_1, fig5_5/delta_0_17, fig5_5/delta_0_28, fig5_5/delta_0_46, fig5_5/delta_0_77, fig5_5/delta_1]
    direction: decreasing
    alpha: 0.05
    note: "|C| at the budget, along δ = 0.1, 0.17, 0.28, 0.46, 0.77, 1 (figure 5.6's legend)"
  - id: ch5_cp_delta_support_monotone
    section: "5.3.4"
    figure: "5.6"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... The empirical results for all MDPs are consistent with this"
    statistic: support_size
    budget: 4000
    test: monotone
    runs: [fig5_6/delta_0_1, fig5_6/delta_0_17, fig5_6/delta_0_28, fig5_6/delta_0_46, fig5_6/delta_0_77, fig5_6/delta_1]
    direction: decreasing
    alpha: 0.05
    note: "|C| at the budget, along δ = 0.1, 0.17, 0.28, 0.46, 0.77, 1 (figure 5.6's legend)"
  - id: ch5_nav_delta_support_monotone
    section: "5.3.4"
    figure: "5.7"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... The empirical results for all MDPs are consistent with this"
    statistic: support_size
    budget: 7000
    test: monotone
    runs: [fig5_7/delta_0_1, fig5_7/delta_0_17, fig5_7/delta_0_28, fig5_7/delta_0_46, fig5_7/delta_0_77, fig5_7/delta_1]
    direction: decreasing
    alpha: 0.05
    note: "|C| at the budget, along δ = 0.1, 0.17, 0.28, 0.46, 0.77, 1 (figure 5.6's legend)"
  - id: ch5_hold_delta_support_monotone
    section: "5.3.4"
    figure: "5.8"
    words: "the smaller δ_lossy tolerance, the larger the compression set C ... The empirical results for all MDPs are consistent with this"
    statistic: support_size
    budget: 7000
    test: monotone
    runs: [fig5_8/delta_0_1, fig5_8/delta_0_17, fig5_8/delta_0_28, fig5_8/delta_0_46, fig5_8/delta_0_77, fig5_8/delta_1]
    direction: decreasing
    alpha: 0.05
    note: "|C| at the budget, along δ = 0.1, 0.17, 0.28, 0.46, 0.77, 1 (figure 5.6's legend)"
  - id: ch6_mc_dccme_support_larger
    section: "6.3.1"
    figure: "6.11"
    words: "The size of |C| is much larger for the DCCME when compared to the CCME, despite the δ-lossy hyperparameters being identical"
    statistic: support_size
    budget: 2000
    test: beats
    run: fig6_6/dccme
    over: fig6_6/ccme
    better: higher
    alpha: 0.05
    note: "larger only: the test does not weigh 'much'"
  - id: ch6_cp_dccme_support_larger
    section: "6.3.1"
    figure: "6.11"
    words: "The size of |C| is much larger for the DCCME when compared to the CCME, despite the δ-lossy hyperparameters being identical"
    statistic: support_size
    budget: 4000
    test: beats
    run: fig6_7/dccme
    over: fig6_7/ccme
    better: higher
    alpha: 0.05
    note: "larger only: the test does not weigh 'much'"
  - id: ch6_nav_dccme_support_larger
    section: "6.3.1"
    figure: "6.11"
    words: "The size of |C| is much larger for the DCCME when compared to the CCME, despite the δ-lossy hyperparameters being identical"
    statistic: support_size
    budget: 7000
    test: beats
    run: fig6_8/dccme
    over: fig6_8/ccme
    better: higher
    alpha: 0.05
    note: "larger only: the test does not weigh 'much'"
  - id: ch6_hold_dccme_support_larger
    section: "6.3.1"
    figure: "6.11"
    words: "The size of |C| is much larger for the DCCME when compared to the CCME, despite the δ-lossy hyperparameters being identical"
    statistic: support_size
    budget: 7000
    test: beats
    run: fig6_9/dccme
    over: fig6_9/ccme
    better: higher
    alpha: 0.05
    note: "larger only: the test does not weigh 'much'"
  - id: ch6_mc_dccme_line
    section: "6.3.1"
    figure: "6.6"
    words: "The δ-lossy algorithm appears to work well with the deep function approximator in the first three MDPs"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig6_6/dccme
    threshold: 40
    alpha: 0.05
    note: "DCCME-Softmax; \"work well\" read as the near-optimal line of §3.1.4 (40)"
  - id: ch6_cp_dccme_line
    section: "6.3.1"
    figure: "6.7"
    words: "The δ-lossy algorithm appears to work well with the deep function approximator in the first three MDPs"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig6_7/dccme
    threshold: 50
    alpha: 0.05
    note: "DCCME-Softmax; \"work well\" read as the near-optimal line of §3.1.4 (50)"
  - id: ch6_nav_dccme_line
    section: "6.3.1"
    figure: "6.8"
    words: "The δ-lossy algorithm appears to work well with the deep function approximator in the first three MDPs"
    statistic: final_return
    budget: 7000
    test: at_least
    run: fig6_8/dccme
    threshold: 40
    alpha: 0.05
    note: "DCCME-Softmax; \"work well\" read as the good-policy line of §3.1.4 (40)"
  - id: ch6_mc_ccme_beats_dccme
    section: "6.3.1"
    figure: "6.6"
    words: "Although the deep embedding's performance is not as efficient as the CCME"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig6_6/ccme
    over: fig6_6/dccme
    alpha: 0.05
    note: "the CCME-LassoSparse curve of the same figure (same δ_lossy)"
  - id: ch6_cp_ccme_beats_dccme
    section: "6.3.1"
    figure: "6.7"
    words: "Although the deep embedding's performance is not as efficient as the CCME"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig6_7/ccme
    over: fig6_7/dccme
    alpha: 0.05
    note: "the CCME-LassoSparse curve of the same figure (same δ_lossy)"
  - id: ch6_nav_ccme_beats_dccme
    section: "6.3.1"
    figure: "6.8"
    words: "Although the deep embedding's performance is not as efficient as the CCME"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig6_8/ccme
    over: fig6_8/dccme
    alpha: 0.05
    note: "the CCME-LassoSparse curve of the same figure (same δ_lossy)"
  - id: ch6_mc_dccme_faster_planning
    section: "6.3.1"
    figure: "6.6"
    words: "the objective of speeding up planning has been achieved"
    statistic: seconds_per_iteration
    budget: 2000
    stage: planning_seconds
    test: beats
    run: fig6_6/dccme
    over: fig6_6/ccme
    alpha: 0.05
  - id: ch6_cp_dccme_faster_planning
    section: "6.3.1"
    figure: "6.7"
    words: "the objective of speeding up planning has been achieved"
    statistic: seconds_per_iteration
    budget: 4000
    stage: planning_seconds
    test: beats
    run: fig6_7/dccme
    over: fig6_7/ccme
    alpha: 0.05
  - id: ch6_nav_dccme_faster_planning
    section: "6.3.1"
    figure: "6.8"
    words: "the objective of speeding up planning has been achieved"
    statistic: seconds_per_iteration
    budget: 7000
    stage: planning_seconds
    test: beats
    run: fig6_8/dccme
    over: fig6_8/ccme
    alpha: 0.05
  - id: ch6_hold_dccme_fails
    section: "6.3.1"
    figure: "6.9"
    words: "Referring to fig. 6.9a it is clear that the DCCME embedding has difficulty learning the task"
    statistic: final_return
    budget: 7000
    test: at_most
    run: fig6_9/dccme
    threshold: 60
    alpha: 0.05
    note: "\"difficulty learning\" read as ending below the near-optimal line of §5.2.1 (60)"
  - id: ch6_hold_accme_beats_dccme
    section: "6.3.2"
    figure: "6.9"
    words: "Evidence is provided in fig. 6.9 that supports the hypothesis that a more aggressive pruning strategy enables more effective training"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig6_9/accme
    over: fig6_9/dccme
    alpha: 0.05
  - id: ch6_hold_accme_line
    section: "6.4"
    figure: "6.9"
    words: "a novel adaptation of the truncated gradient algorithm enables ACCME to learn good policies in the largest MDP featured in this investigation"
    statistic: final_return
    budget: 7000
    test: at_least
    run: fig6_9/accme
    threshold: 60
    alpha: 0.05
    note: "\"good policies\" read as the holding pattern's only line, near-optimal 60 (§5.2.1)"
  - id: ch6_nav_accme_line
    section: "6"
    figure: "6.8"
    words: "Explorative pseudo-PI with the deep embedding is shown to learn good policies for all test MDPs"
    statistic: final_return
    budget: 7000
    test: at_least
    run: fig6_8/accme
    threshold: 40
    alpha: 0.05
    note: "the chapter's introduction; ACCME-Top40Max, the final deep embedding; navigation's good-policy line (40)"
  - id: ch6_mc_accme_beats_accme_r
    section: "6.3.2"
    figure: "6.6"
    words: "however the speed of policy learning and final performance are slightly diminished"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig6_6/accme
    over: fig6_6/accme_r
    alpha: 0.05
    note: "ACCME-R-TopNMaxSparse against ACCME-TopNMaxSparse; \"slightly\": a small gap, which 20 seeds may not resolve"
  - id: ch6_cp_accme_beats_accme_r
    section: "6.3.2"
    figure: "6.7"
    words: "however the speed of policy learning and final performance are slightly diminished"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig6_7/accme
    over: fig6_7/accme_r
    alpha: 0.05
  - id: ch6_nav_accme_beats_accme_r
    section: "6.3.2"
    figure: "6.8"
    words: "however the speed of policy learning and final performance are slightly diminished"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig6_8/accme
    over: fig6_8/accme_r
    alpha: 0.05
  - id: ch6_hold_accme_beats_accme_r
    section: "6.3.2"
    figure: "6.9"
    words: "however the speed of policy learning and final performance are slightly diminished"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig6_9/accme
    over: fig6_9/accme_r
    alpha: 0.05

  - id: ch7_mc_ks_beats_dqn
    section: "7.1.1"
    figure: "7.1"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig3_1/ks
    over: figA_2_mc/updates_5
    alpha: 0.05
    note: "\"sample efficiency\" read as the mean return over iterations 1..budget/200; each curve is the run its chapter's figure draws; DQN with 5 minibatches per transition (Appendix A.2)"
  - id: ch7_mc_cme_schur_l1proj_beats_dqn
    section: "7.1.1"
    figure: "7.1"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig5_1/cme_schur_l1proj
    over: figA_2_mc/updates_5
    alpha: 0.05
  - id: ch7_mc_pcme_beats_dqn
    section: "7.1.1"
    figure: "7.1"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig4_3/lstd_g96_w01_delta
    over: figA_2_mc/updates_5
    alpha: 0.05
  - id: ch7_mc_ccme_beats_dqn
    section: "7.1.1"
    figure: "7.1"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig5_1/ccme
    over: figA_2_mc/updates_5
    alpha: 0.05
  - id: ch7_mc_accme_beats_dqn
    section: "7.1.1"
    figure: "7.1"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 2000
    test: beats
    run: fig6_6/accme
    over: figA_2_mc/updates_5
    alpha: 0.05
  - id: ch7_cp_ks_beats_dqn
    section: "7.1.1"
    figure: "7.2"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig3_2/ks
    over: figA_2_cp/updates_5
    alpha: 0.05
  - id: ch7_cp_cme_schur_l1proj_beats_dqn
    section: "7.1.1"
    figure: "7.2"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig5_2/cme_schur_l1proj
    over: figA_2_cp/updates_5
    alpha: 0.05
  - id: ch7_cp_pcme_beats_dqn
    section: "7.1.1"
    figure: "7.2"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig4_4/lstd_g96_w01_delta
    over: figA_2_cp/updates_5
    alpha: 0.05
  - id: ch7_cp_ccme_beats_dqn
    section: "7.1.1"
    figure: "7.2"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig5_2/ccme
    over: figA_2_cp/updates_5
    alpha: 0.05
  - id: ch7_cp_accme_beats_dqn
    section: "7.1.1"
    figure: "7.2"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 4000
    test: beats
    run: fig6_7/accme
    over: figA_2_cp/updates_5
    alpha: 0.05
  - id: ch7_nav_ks_beats_dqn
    section: "7.1.1"
    figure: "7.3"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: quad_nav_benchmarks/ks
    over: fig7_3/dqn
    alpha: 0.05
  - id: ch7_nav_cme_schur_l1proj_beats_dqn
    section: "7.1.1"
    figure: "7.3"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: quad_nav_benchmarks/cme_schur_l1proj
    over: fig7_3/dqn
    alpha: 0.05
  - id: ch7_nav_pcme_beats_dqn
    section: "7.1.1"
    figure: "7.3"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig4_7/lstd_g96_w01_delta
    over: fig7_3/dqn
    alpha: 0.05
  - id: ch7_nav_ccme_beats_dqn
    section: "7.1.1"
    figure: "7.3"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig5_3/ccme
    over: fig7_3/dqn
    alpha: 0.05
  - id: ch7_nav_accme_beats_dqn
    section: "7.1.1"
    figure: "7.3"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig6_8/accme
    over: fig7_3/dqn
    alpha: 0.05
  - id: ch7_hold_ks_beats_dqn
    section: "7.1.1"
    figure: "7.4"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: quad_holding_benchmarks/ks
    over: fig7_4/dqn
    alpha: 0.05
    note: "no PCME on the holding pattern: chapter 4 never ran it there"
  - id: ch7_hold_cme_schur_l1proj_beats_dqn
    section: "7.1.1"
    figure: "7.4"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: quad_holding_benchmarks/cme_schur_l1proj
    over: fig7_4/dqn
    alpha: 0.05
  - id: ch7_hold_ccme_beats_dqn
    section: "7.1.1"
    figure: "7.4"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig5_4/ccme
    over: fig7_4/dqn
    alpha: 0.05
  - id: ch7_hold_accme_beats_dqn
    section: "7.1.1"
    figure: "7.4"
    words: "All MBRL algorithms presented here retain sample efficiency when compared to a model-free DQN with experience replay"
    statistic: mean_return
    budget: 7000
    test: beats
    run: fig6_9/accme
    over: fig7_4/dqn
    alpha: 0.05
  - id: ch7_mc_cme_schur_l1proj_line
    section: "3.1.6"
    figure: "7.1"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig5_1/cme_schur_l1proj
    threshold: 40
    alpha: 0.05
  - id: ch7_mc_pcme_line
    section: "4.4.2"
    figure: "7.1"
    words: "The best parameter settings learn good policies in 1000 and 2000 transition samples for the mountain car and cart-pole respectively"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig4_3/lstd_g96_w01_delta
    threshold: 40
    alpha: 0.05
    note: "at the chapter-7 budget (the chapter-4 budget is ch4_*_fixed_best_line's)"
  - id: ch7_mc_ccme_line
    section: "5.4"
    figure: "7.1"
    words: "the CCME algorithm generally outperforms the CME (modified with the Schur kernel inverse and fast L1-projection contraction constraint)"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig5_1/ccme
    threshold: 40
    alpha: 0.05
    note: "the thesis gives no line for CCME on this task; it follows from CCME outperforming CME-Schur-L1ProjSparse, which §3.1.6 has at the line"
  - id: ch7_mc_accme_line
    section: "6"
    figure: "7.1"
    words: "Explorative pseudo-PI with the deep embedding is shown to learn good policies for all test MDPs"
    statistic: final_return
    budget: 2000
    test: at_least
    run: fig6_6/accme
    threshold: 40
    alpha: 0.05
  - id: ch7_cp_cme_schur_l1proj_line
    section: "3.1.6"
    figure: "7.2"
    words: "all methods learn near-optimal policies with a total of 2000 and 4000 samples for mountain car and cart-pole MDPs respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig5_2/cme_schur_l1proj
    threshold: 50
    alpha: 0.05
  - id: ch7_cp_pcme_line
    section: "4.4.2"
    figure: "7.2"
    words: "The best parameter settings learn good policies in 1000 and 2000 transition samples for the mountain car and cart-pole respectively"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig4_4/lstd_g96_w01_delta
    threshold: 50
    alpha: 0.05
    note: "at the chapter-7 budget (the chapter-4 budget is ch4_*_fixed_best_line's)"
  - id: ch7_cp_ccme_line
    section: "5.4"
    figure: "7.2"
    words: "the CCME algorithm generally outperforms the CME (modified with the Schur kernel inverse and fast L1-projection contraction constraint)"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig5_2/ccme
    threshold: 50
    alpha: 0.05
    note: "the thesis gives no line for CCME on this task; it follows from CCME outperforming CME-Schur-L1ProjSparse, which §3.1.6 has at the line"
  - id: ch7_cp_accme_line
    section: "6"
    figure: "7.2"
    words: "Explorative pseudo-PI with the deep embedding is shown to learn good policies for all test MDPs"
    statistic: final_return
    budget: 4000
    test: at_least
    run: fig6_7/accme
    threshold: 50
    alpha: 0.05

  - id: appA_mc_dqn_5_updates_beats_fewer
    section: "A.2"
    figure: "A.2"
    words: "making 5 minibatch updates per transition was optimal. Reducing the number of updates per transition drastically decreased DQN's sample efficiency"
    statistic: mean_return
    budget: 2000
    test: every_pair
    pairs:
      - [figA_2_mc/updates_5, figA_2_mc/updates_2]
      - [figA_2_mc/updates_5, figA_2_mc/updates_1]
    alpha: 0.05
    note: "\"reducing\": 5 over each fewer count (2 and 1); 5 against 10 (\"optimal\") is under not_tested"
  - id: appA_cp_dqn_5_updates_beats_fewer
    section: "A.2"
    figure: "A.2"
    words: "making 5 minibatch updates per transition was optimal. Reducing the number of updates per transition drastically decreased DQN's sample efficiency"
    statistic: mean_return
    budget: 4000
    test: every_pair
    pairs:
      - [figA_2_cp/updates_5, figA_2_cp/updates_2]
      - [figA_2_cp/updates_5, figA_2_cp/updates_1]
    alpha: 0.05
    note: "\"reducing\": 5 over each fewer count (2 and 1); 5 against 10 (\"optimal\") is under not_tested"

  - id: table7_1_cme_schur_model
    section: "7.1.1"
    figure: "Table 7.1"
    words: "CME-Schur ✓ ... |A|n_k² n_k² n_k"
    statistic: exponent
    budget: 4000
    stage: model_seconds
    test: at_most
    run: fig3_2/cme_schur
    threshold: 2.5
    alpha: 0.05
    note: "Table 7.1's row, partly illegible in the scan; its last three cells are planning improvement |A|n_k², model build n_k² and embedding evaluation n_k. The model build is n_k²: slope at most 2 plus a margin of 0.5. Cart-pole for the longer range of n (400 to 4000)"
  - id: table7_1_cme_schur_planning
    section: "7.1.1"
    figure: "Table 7.1"
    words: "CME-Schur ✓ ... |A|n_k² n_k² n_k"
    statistic: exponent
    budget: 4000
    stage: planning_seconds
    test: at_most
    run: fig3_2/cme_schur
    threshold: 2.5
    alpha: 0.05
    note: "planning improvement |A|n_k² (the row's evaluation cell is illegible in the scan; §3.1.6: \"The planning components of all pseudo-PI variants presented here scale unfavourably with n_k\"): slope at most 2 plus a margin of 0.5"
  - id: table7_1_pcme_planning
    section: "4.4.1"
    figure: "Table 7.1"
    words: "Creating a viable parametric alternative with explicit feature representations that do not scale with the training set"
    statistic: exponent
    budget: 4000
    stage: planning_seconds
    test: at_most
    run: fig4_4/lstd_g96_w01_delta
    threshold: 0.5
    alpha: 0.05
    note: "Table 7.1's PCME planning terms (|C_k|², |A||C_k||B_k|) hold no n_k: slope 0 plus a margin of 0.5; fixed φ (15 × 15 state Gaussians), |B| bounded by its cap"
  - id: table7_1_ccme_model
    section: "7.1.1"
    figure: "Table 7.1"
    words: "CCME continues this trend by decoupling from a polynomial complexity on the size of the data set to a linear dependency"
    statistic: exponent
    budget: 4000
    stage: model_seconds
    test: at_most
    run: fig5_2/ccme
    threshold: 1.5
    alpha: 0.05
    note: "linear in n_k (the C update n_k|C_k| of Table 7.2; the model build |B_k|² + |C_k|²): 1 plus a margin of 0.5; the full cross-validation fits at early iterations (§5.3.2's cost spikes) lower the slope"
  - id: table7_1_accme_model
    section: "7.1.1"
    figure: "Table 7.1"
    words: "ACCME not only breaks the training set dependency by making stochastic updates, but also maintaining the contraction constraint is linear in |C_k|"
    statistic: exponent
    budget: 4000
    stage: model_seconds
    test: at_most
    run: fig6_7/accme
    threshold: 0.5
    alpha: 0.05
    note: "Table 7.1's ACCME build N|C_k| holds no n_k (a fixed M = 3000 minibatches per iteration): slope 0 plus a margin of 0.5"

not_tested:
  - {id: ch4_mp_basis_size_error, section: "4.1.5",
     words: "The higher the sparsification, the higher the out-of-sample error. Backfitting the weights after the basis has been learnt provides significantly lower out-of-sample error",
     reason: "figures 4.1 and 4.2 are a supervised demonstration (held-out regression error), outside the policy-iteration loop whose returns and seconds the statistics read"}
  - {id: ch4_pcme_at_least_as_good, section: "4.4.1",
     words: "for both mountain car and cart-pole PCME is at least as good at learning policies as the non-parametric algorithms for the benchmark tasks",
     reason: "a non-inferiority claim: beats cannot express \"at least as good\", and the registry has no equivalence test"}
  - {id: ch4_learnt_conservative_some_cases, section: "4.4.3",
     words: "in some cases soft conservative updates lead to better performance",
     reason: "\"in some cases\" is an existence claim over the learnt-φ grids (figures 4.5–4.7); every_pair tests all cells, and no test expresses \"at least one\""}
  - {id: ch4_nav_pcme_difficulty, section: "4.5",
     words: "The larger quadrocopter MDP exposes PCME's difficulty in learning a good state-feature representation while making conservative weight updates",
     reason: "no return line or comparator is attached to \"difficulty\"; the comparison with CCME on this task is ch5_nav_ccme_beats_pcme"}
  - {id: ch5_most_performance_from_lassosparse, section: "5.3.3",
     words: "most CCME performance is attributed to the use of the LassoSparse contraction constraint as opposed to the L1-projection",
     reason: "an attribution (\"most\") of a gain between components; only its direction is testable, and that is ch5_*_lasso_beats_l1proj"}
  - {id: ch5_hold_ccme_reasonably_solves, section: "5.3.1",
     words: "The sparse embedding is therefore able to reasonably solve the quadrocopter holding pattern MDP without incurring too much computation cost",
     reason: "\"reasonably solve\" and \"too much computation cost\" have no line or budget; the holding pattern's only line (60) is for near-optimal policies"}
  - {id: ch5_hold_lasso_cost, section: "5.3.3",
     words: "the iteration cost is significantly high because the lasso cost is multiplied by |A| = 169",
     reason: "no comparator or threshold: the other quadrocopter task differs also in |B| and δ_lossy (Table 5.1), so a beats on seconds would not isolate |A|"}
  - {id: ch5_ccme_cost_spikes, section: "5.3.2",
     words: "the CCME suffers from the same cost spikes as the PCME when learning feature basis B during model construction",
     reason: "a pattern over iterations (spikes at the full cross-validation iterations), not a value at a budget"}
  - {id: ch6_topn_no_gain, section: "6.3.1",
     words: "DCCME-TopNMaxSparse achieves this however no performance increase was experienced over DCCME-Softmax",
     reason: "\"no increase\" is an absence of a difference: a beats of DCCME-TopNMax over DCCME-Softmax would be the claim's negation, and the registry has no equivalence test"}
  - {id: ch6_group_sparsity, section: "6.3.2",
     words: "Evidence of sparsification in the embedding's last layer is given in fig. 6.10",
     reason: "the last layer's group norms (figure 6.10, a demonstration outside the loop's results) are not among the registry's statistics"}
  - {id: appA_dqn_5_updates_optimal_over_10, section: "A.2",
     words: "making 5 minibatch updates per transition was optimal",
     reason: "against 10 updates, \"optimal\" claims no worse, not better: a non-inferiority the tests cannot express"}
  - {id: appA_mp_variants_similar, section: "A.1",
     words: "Both methods produce sparse embeddings with very similar test errors",
     reason: "figure A.1 (regression MP against RKHS-norm MP for sparsifying B) is held-out embedding error, outside the policy-iteration loop, and \"very similar\" is an equivalence claim"}
