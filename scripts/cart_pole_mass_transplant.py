#!/usr/bin/env python3
"""Kernel smoothing in cart-pole's explorative loop with the L1-projected CME's row masses
transplanted onto its weights (docs/findings.md,
"In the loop: the projection's mass loss, placed where the data are sparse").

KS's weights are distributions (mass 1). The L1-ball projection leaves each CME row with mass
Σα < 1, least where the data cover the state-action least. This loop fits both models on the
same data every iteration and plans with
  ks           KS's weights as they are;
  ks_l1_mass   row (s, a) of KS scaled by the L1 CME's mass Σα(s, a) there;
  ks_mean_mass every row of KS scaled by the mean of those masses over the support (the same
               loss of value on average, spread evenly);
  ks_uniform   every row of KS scaled by a fixed --mass (default 0.65, about the lowest mean
               the L1 CME's masses reach in ks_l1_mass's runs);
  l1           the L1 CME's own weights (the loop's check against `cmerl run`).
The loop, planner and rollouts are bench/peer's (Alg 8: one greedy and one ε-greedy episode of
100 steps per iteration, 10 policy improvements, 20 evaluation episodes); its random streams
are numpy's, so compare with `cmerl run` in distribution, not bit for bit. Prints, per
iteration, the return and the shares of the data near upright and slow and spinning.

    OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 PYTHONPATH=build/python \
        python3 scripts/cart_pole_mass_transplant.py ks_l1_mass --seed 1

One thread, as the runs in docs/findings.md: two BLAS threads change the last bits of the
weights, and with them a greedy action now and then (iteration 1's return 25.77 against 25.91).
"""
import argparse
import math
import os
import sys

import numpy as np
import scipy.sparse

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "bench", "peer"))
from cme_schur_peer import GreedyPolicy, plan, rollout  # noqa: E402  (the peer's loop parts)

import cmerl  # noqa: E402

KERNEL = {"state_scaling": [1, 0.25], "state_action_scaling": [1, 0.25, 0.0001],
          "state_bandwidth": 0.5}
MODES = ("ks", "ks_l1_mass", "ks_mean_mass", "ks_uniform", "l1")


class TransplantModel:
    def __init__(self, mode, uniform_mass):
        self.mode, self.uniform_mass = mode, uniform_mass
        self.ks = cmerl.models.make("ks", mdp="cart_pole", kernel=KERNEL)
        self.l1 = cmerl.models.make("cme_schur_l1proj", mdp="cart_pole", kernel=KERNEL)
        self.fits = 0

    def fit(self, S, A, S1):
        self.fits += 1
        self.ks.fit(S, A, S1, seed=self.fits)
        self.l1.fit(S, A, S1, seed=self.fits)
        for m in (self.ks, self.l1):  # both weigh the successors in data order
            assert np.array_equal(m.support, S1)
        # The L1 masses at the support, kept for the planner's weights (which query S1 itself).
        self.S1 = S1
        self.support_mass = [np.asarray(self.l1.weights(S1, a).sum(1)).ravel() for a in range(3)]
        self.mean_mass = float(np.mean(np.concatenate(self.support_mass)))

    def weights(self, states, a):
        """CSR matrices: the peer's planner takes rows of them (csr_array has no 1-D rows)."""
        if self.mode == "l1":
            return scipy.sparse.csr_matrix(self.l1.weights(states, a))
        W = scipy.sparse.csr_matrix(self.ks.weights(states, a))
        if self.mode == "ks":
            return W
        if self.mode == "ks_mean_mass":
            return W * self.mean_mass
        if self.mode == "ks_uniform":
            return W * self.uniform_mass
        mass = (self.support_mass[a] if states is self.S1
                else np.asarray(self.l1.weights(states, a).sum(1)).ravel())
        return scipy.sparse.diags(mass) @ W


def shares(S):
    up = np.mean([abs(math.remainder(s[0], 2 * math.pi)) < 0.5 and abs(s[1]) < 2 for s in S])
    return 100 * up, 100 * np.mean(np.abs(S[:, 1]) > 6)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", choices=MODES)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--iterations", type=int, default=20)
    parser.add_argument("--mass", type=float, default=0.65, help="ks_uniform's row mass")
    args = parser.parse_args()
    gamma, horizon, epsilon, num_actions = 0.99, 100, 0.3, 3
    make = lambda: cmerl.make("cart_pole", noise=True, start_sigma=[0.01, 0.01])
    env = make()
    rng = np.random.default_rng(args.seed)
    collect_envs, eval_envs = [make(), make()], [make() for _ in range(20)]
    greedy = lambda states: np.zeros(len(states), dtype=int)  # π₀: all −50 N
    S = np.zeros((0, 2)); A = np.zeros(0, dtype=int); S1 = S.copy()
    model = TransplantModel(args.mode, args.mass)
    for k in range(1, args.iterations + 1):
        s, a, s1, _ = rollout(collect_envs[:1], greedy, 0.0, horizon, gamma, rng, num_actions)
        s_e, a_e, s1_e, _ = rollout(collect_envs[1:], greedy, epsilon, horizon, gamma, rng, num_actions)
        S, A, S1 = np.vstack([S, s, s_e]), np.concatenate([A, a, a_e]), np.vstack([S1, s1, s1_e])
        model.fit(S, A, S1)
        P = [model.weights(S1, b) for b in range(num_actions)]
        R = np.array([[env.reward(x, b) for b in range(num_actions)] for x in S1])
        v, sweeps = plan(P, R, gamma, 10, 1e-6)
        greedy = GreedyPolicy(env, model, v, gamma, num_actions).act
        _, _, _, returns = rollout(eval_envs, greedy, 0.0, horizon, gamma, rng, num_actions)
        up, spin = shares(S[-800:])
        print(f"{args.mode} seed {args.seed} iter {k:2d} n={len(S):5d} return {returns.mean():6.2f} "
              f"last-800 upright {up:5.1f} % spinning {spin:5.1f} %  L1 mean mass {model.mean_mass:.3f}  "
              f"sweeps {sweeps}", flush=True)


if __name__ == "__main__":
    main()
