# Mountain car: DQN's sensitivity to Adam's learning rate
id: dqn_learning_rate
title: "Mountain car: DQN's sensitivity to Adam's learning rate"
thesis_figure: "none"
caption: >-
  DQN (App. A.2; Mnih et al. 2015) in the same loop as the model-based learners (200
  transitions per iteration, collected with the previous iteration's policy and its
  epsilon-greedy twin), learning after each new transition: ReLU MLP {25, 50, 100, 200, 300},
  Adam (beta 0.9, 0.99), target network copied every 100 updates, the TD error clipped at 1.
  Choices where the thesis is silent: minibatch 32, the replay holds every transition, weights
  N(0, 0.1^2), the state scaled to [-1, 1] by its box, learning rate 1e-3 (the OCR reads
  "1x10^-2"). The learning rate is the one choice the OCR leaves unreadable: tested once, at 1e-4, 1e-3 and 1e-2.
reference_return: 40
base:
  mdp: {name: mountain_car, noise: true, action_repeat: 5, start_sigma: [0.01, 0.001]}
  kernel:                                # unused by DQN; every learner's config carries one
    state_scaling: [1, 100]
    state_action_scaling: [1, 100, 0.04]
    state_bandwidth: 0.5
  loop: {horizon: 100, gamma: 0.99, epsilon: 0.3, eval_episodes: 20}
runs:
  - {name: lr_1e_4, label: "learning rate 1e-4", config: {algorithm: dqn, model: {learning_rate: 1.0e-4}}}
  - {name: lr_1e_3, label: "learning rate 1e-3 (the default)", config: {algorithm: dqn, model: {learning_rate: 1.0e-3}}}
  - {name: lr_1e_2, label: "learning rate 1e-2 (the OCR's reading)", config: {algorithm: dqn, model: {learning_rate: 1.0e-2}}}
profiles:
  quick: {seeds: 2, iterations: 10}   # 2000 samples
  full: {seeds: 20, iterations: 35}
