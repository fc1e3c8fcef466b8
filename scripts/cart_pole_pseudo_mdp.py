#!/usr/bin/env python3
"""What each contraction of the CME makes of one cart-pole dataset's pseudo-MDP
(docs/findings.md, "In the loop: the projection's mass loss, placed where the data are sparse").

Fits CME-Schur-L1ProjSparse (its own CV), the same CME clipped and renormalised and
α/‖α‖₁-normalised at the CV's point, KS (its CV) and CCME-LassoSparse (fig5_2's δ = 0.1,
|B| ≤ 500) on the dataset's transitions; then, per model, the row mass Σα of its weights at its
support states by how densely the data cover each state-action (Σᵢ k_SA((s, a), (sᵢ, aᵢ)), the CME's own kernel), and the pseudo-MDP solved by
value iteration (γ = 0.99, to a sup-norm change of 1e-9): the value at the start state (π, 0),
the mean value, the sweeps it took (an effective discount γ_eff ≈ (1e-9 / V_max)^(1/sweeps)),
and how often the greedy action agrees with the clipped CME's.

    PYTHONPATH=build/python python3 scripts/cart_pole_pseudo_mdp.py data/reference/offline/cart_pole_cme_l1_800.csv
"""
import sys

import numpy as np

import cmerl

KERNEL = {"state_scaling": [1, 0.25], "state_action_scaling": [1, 0.25, 0.0001],
          "state_bandwidth": 0.5}
GAMMA = 0.99


def density(env, S, A, Q, a, bandwidth):
    """Σᵢ k_SA((q, a), (sᵢ, aᵢ)) for each row q of Q: how densely the data cover (q, a)."""
    scaling = np.array(KERNEL["state_action_scaling"])
    u = lambda b: float(np.ravel(env.action_value(int(b)))[0])
    X = np.hstack([S, np.array([u(b) for b in A])[:, None]])
    Y = np.hstack([Q, np.full((len(Q), 1), u(a))])
    d2 = ((Y[:, None, :] - X[None, :, :]) ** 2) @ scaling
    return np.exp(-d2 / (2 * bandwidth * bandwidth)).sum(1)


def solve(env, model):
    """Value iteration on the model's pseudo-MDP over its support."""
    Q = model.support
    R = np.array([[env.reward(q, a) for a in range(3)] for q in Q])
    W = [model.weights(Q, a) for a in range(3)]
    V = np.zeros(len(Q))
    for sweep in range(1, 100001):
        Qv = np.stack([R[:, a] + GAMMA * (W[a] @ V) for a in range(3)], 1)
        V_new = Qv.max(1)
        done = np.abs(V_new - V).max() < 1e-9
        V = V_new
        if done:
            break
    start = np.array([[np.pi, 0.0]])
    v_start = max(env.reward(start[0], a) + GAMMA * float((model.weights(start, a) @ V)[0])
                  for a in range(3))
    return W, V, Qv.argmax(1), sweep, v_start


def main():
    data = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
    S, A, S1 = data[:, 0:2], data[:, 2].astype(int), data[:, 4:6]
    env = cmerl.make("cart_pole")
    l1 = cmerl.models.make("cme_schur_l1proj", mdp="cart_pole", kernel=KERNEL).fit(S, A, S1, seed=1)
    bandwidth, lam = l1.fit_summary["bandwidth"], l1.fit_summary["ridge"] / len(S)
    at_cv = dict(mdp="cart_pole", kernel=KERNEL, bandwidth=bandwidth, regulariser=lam)
    models = {
        "L1 projection": l1,
        "clip": cmerl.models.make("cme_schur_clip", **at_cv).fit(S, A, S1),
        "normalised": cmerl.models.make("cme_schur", **at_cv).fit(S, A, S1),
        "KS": cmerl.models.make("ks", mdp="cart_pole", kernel=KERNEL).fit(S, A, S1, seed=1),
        "CCME-LassoSparse": cmerl.models.make("ccme", mdp="cart_pole", kernel=KERNEL, delta=0.1,
                                              max_basis=500).fit(S, A, S1, seed=1),
    }
    print(f"{len(S)} transitions; the L1 CME's CV: σ_SA = {bandwidth:.4g}, λ = {lam:.4g}")
    print("row mass Σα, median, at the support states whose (s', a) the data cover least / "
          "most (deciles of Σᵢ k_SA), per action a = 0, 1, 2:")
    greedy = {}
    for name, model in models.items():
        W, V, greedy[name], sweeps, v_start = solve(env, model)
        cells = []
        for a in range(3):
            mass = np.asarray(W[a].sum(1)).ravel()
            dens = density(env, S, A, model.support, a, bandwidth)  # at the model's own support
            lo, hi = np.quantile(dens, [0.1, 0.9])
            cells.append(f"{np.median(mass[dens <= lo]):.2f} / {np.median(mass[dens >= hi]):.2f}")
        gamma_eff = (1e-9 / max(V.max(), 1e-300)) ** (1.0 / sweeps)
        print(f"  {name:14s} mass {' | '.join(cells):32s} V(start) {v_start:6.2f}  V mean "
              f"{V.mean():6.2f}  sweeps {sweeps:5d} (γ_eff ≈ {gamma_eff:.3f})")
    same = np.mean(greedy["L1 projection"] == greedy["clip"])
    print(f"the L1 CME's greedy action is the clipped CME's at {100 * same:.1f} % of the support states")


if __name__ == "__main__":
    main()
