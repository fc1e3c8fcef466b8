# Mountain car: DQN, minibatch updates per transition
id: figA_2_mc
title: "Mountain car: DQN, minibatch updates per transition"
thesis_figure: "A.2"
caption: >-
  DQN (App. A.2; Mnih et al. 2015) in the same loop as the model-based learners (200
  transitions per iteration, collected with the previous iteration's policy and its
  epsilon-greedy twin), learning after each new transition: ReLU MLP {25, 50, 100, 200, 300},
  Adam (beta 0.9, 0.99), target network copied every 100 updates, the TD error clipped at 1.
  Choices where the thesis is silent: minibatch 32, the replay holds every transition, weights
  N(0, 0.1^2), the state scaled to [-1, 1] by its box, learning rate 1e-3 (the OCR reads
  "1x10^-2"). The thesis finds 5 updates per transition best and fewer drastically worse.
reference_return: 40
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
  kernel:                                # unused by DQN; every learner's config carries one
    state_scaling: [1, 100]
    state_action_scaling: [1, 100, 0.04]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
runs:
  - {name: updates_1, label: "1 minibatch per transition", config: {algorithm: dqn, model: {updates_per_transition: 1}}}
  - {name: updates_2, label: "2 minibatches per transition", config: {algorithm: dqn, model: {updates_per_transition: 2}}}
  - {name: updates_5, label: "5 minibatches per transition", config: {algorithm: dqn, model: {updates_per_transition: 5}}}
  - {name: updates_10, label: "10 minibatches per transition", config: {algorithm: dqn, model: {updates_per_transition: 10}}}
profiles:
  quick: {seeds: 2, iterations: 10}   # 2000 samples
  full: {seeds: 20, iterations: 35}
  paper: {seeds: 5, iterations: 10}   # the claims' budget, 2000 samples; the first batch of seeds
