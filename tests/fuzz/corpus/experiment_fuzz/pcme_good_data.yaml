# Not a thesis figure: fig4_4's line shortfall, measured. PCME with fixed phi spins the pole in
# its own loop (fig4_4: near upright and slow 3.5 % of its last 800 transitions, spinning 48 %).
# Here it plans once on KS's data instead: its first 800 transitions (what cart_pole_early_data
# gives every model) and all 4000 (contraction_study's; KS's own return on them 51.3), plus 200
# from pi_0. If PCME plans at the line on good data, its loop's shortfall is one of exploration;
# if not, of what its features can represent.
id: pcme_good_data
title: "Cart-pole, KS's data: PCME planned once, fixed and learnt phi"
thesis_figure: "none (the fig. 4.4 line shortfall, measured)"
layout: table
caption: >-
  PCME (LSTD, gamma_fit 0.96, omega 0.1; 1 at the first improvement) planned once on KS's first 800 or all
  4000 cart-pole transitions (plus 200 from pi_0), evaluated over 100 episodes; fixed phi (fig4_4's
  15 x 15 grid, sigma_S 0.5) or learnt (fig4_6's), delta or vanilla. A return near 30 is the
  spinning policy; the balancing policy earns about 50. The CV picks psi's bandwidth 2.06 here;
  four runs fix it at 0.847 or 0.349 (fig4_3's CV and the grid's next point). The first fit's
  pursuit fits the rewards (Alg 16); the last two runs go on to a third fit, whose CV fits
  phi(s') - phi(s), with d_max 500 (fig4_4's) or 200.
reference_return: 50
base:
  data: {initial: data/reference/offline/cart_pole_ks_4000.csv}
  mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
  kernel:
    state_scaling: [1, 0.25]
    state_action_scaling: [1, 0.25, 0.0001]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 100}
  planner: {improvements: 10}
runs:
  - {name: fixed_delta_800, label: "fixed phi, delta, KS's first 800 transitions", config: {algorithm: pcme, data: {initial: data/reference/offline/cart_pole_ks_800.csv}, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}}}
  - {name: fixed_vanilla_800, label: "fixed phi, vanilla, KS's first 800 transitions", config: {algorithm: pcme, data: {initial: data/reference/offline/cart_pole_ks_800.csv}, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500}}}
  - {name: learnt_delta_800, label: "learnt phi, delta, KS's first 800 transitions", config: {algorithm: pcme, data: {initial: data/reference/offline/cart_pole_ks_800.csv}, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500, learn_state_features: true}}}
  - {name: learnt_vanilla_800, label: "learnt phi, vanilla, KS's first 800 transitions", config: {algorithm: pcme, data: {initial: data/reference/offline/cart_pole_ks_800.csv}, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500, learn_state_features: true}}}
  - {name: fixed_delta_4000, label: "fixed phi, delta, KS's 4000 transitions", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}}}
  - {name: fixed_vanilla_4000, label: "fixed phi, vanilla, KS's 4000 transitions", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500}}}
  - {name: learnt_delta_4000, label: "learnt phi, delta, KS's 4000 transitions", config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500, learn_state_features: true}}}
  - {name: learnt_vanilla_4000, label: "learnt phi, vanilla, KS's 4000 transitions", config: {algorithm: pcme, model: {brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500, learn_state_features: true}}}
  - {name: fixed_delta_4000_psi_0847, label: "fixed phi, delta, KS's 4000 transitions, psi bandwidth 0.847", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500, cv_bandwidth_min: 0.847, cv_bandwidth_max: 0.847, cv_bandwidth_count: 1}}}
  - {name: fixed_vanilla_4000_psi_0847, label: "fixed phi, vanilla, KS's 4000 transitions, psi bandwidth 0.847", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500, cv_bandwidth_min: 0.847, cv_bandwidth_max: 0.847, cv_bandwidth_count: 1}}}
  - {name: fixed_delta_4000_psi_0349, label: "fixed phi, delta, KS's 4000 transitions, psi bandwidth 0.349", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500, cv_bandwidth_min: 0.349, cv_bandwidth_max: 0.349, cv_bandwidth_count: 1}}}
  - {name: fixed_vanilla_4000_psi_0349, label: "fixed phi, vanilla, KS's 4000 transitions, psi bandwidth 0.349", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: false, max_basis: 500, cv_bandwidth_min: 0.349, cv_bandwidth_max: 0.349, cv_bandwidth_count: 1}}}
  - {name: fixed_delta_4000_fit3_dmax500, label: "fixed phi, delta, KS's 4000 transitions, three fits, d_max 500", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 500}}, profiles: {quick: {seeds: 1, iterations: 3}, full: {seeds: 5, iterations: 3}}}
  - {name: fixed_delta_4000_fit3_dmax200, label: "fixed phi, delta, KS's 4000 transitions, three fits, d_max 200", config: {algorithm: pcme, model: {grid_lower: [-3.141592653589793, -12.566370614359172], grid_upper: [3.141592653589793, 12.566370614359172], brm: false, fit_gamma: 0.96, conservative: 0.1, delta_model: true, max_basis: 200}}, profiles: {quick: {seeds: 1, iterations: 3}, full: {seeds: 5, iterations: 3}}}
profiles:
  quick: {seeds: 1, iterations: 1}
  full: {seeds: 5, iterations: 1}
