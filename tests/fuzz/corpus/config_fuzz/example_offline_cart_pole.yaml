# Plan once on fixed, good data: 4000 cart-pole transitions that kernel smoothing collected in
# explorative pseudo-PI (data/reference/offline/, its manifest beside it; KS's own return on them
# was 51.3). One iteration adds 200 transitions from π₀ (all −50 N), fits, plans and evaluates
# over 100 episodes. This separates a model's planning quality from the data it would collect.
#   cmerl run --config THIS --out out/offline_l1
#   cmerl run --config THIS --set algorithm=ks --out out/offline_ks
#   cmerl run --config THIS --set model.bandwidth=0.13572088083 --set model.regulariser=1000 \
#       --set planner.evaluation=direct --out out/offline_l1_nw
# docs/findings.md ("Where chapter 3 falls short") lists what each model earns here.
experiment: offline_cart_pole
algorithm: cme_schur_l1proj
seed: 1
iterations: 1
data: {initial: data/reference/offline/cart_pole_ks_4000.csv}
mdp: {name: cart_pole, noise: true, start_sigma: [0.01, 0.01]}
kernel:
  state_scaling: [1, 0.25]
  state_action_scaling: [1, 0.25, 0.0001]
  state_bandwidth: 0.5
loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 100}
planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
