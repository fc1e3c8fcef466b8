"""Transition models fitted from numpy arrays (the pseudo-MDP models of chapters 3, 5 and 6).

    m = cmerl.models.make("ks", mdp="mountain_car",
                          kernel={"state_scaling": [1, 100],
                                  "state_action_scaling": [1, 100, 0.04]},
                          bandwidth=0.2)
    m.fit(S, A, S_next)          # S, S_next: (n, d) float arrays; A: (n,) action indices
    W = m.weights(Q, a)          # (len(Q), |support|): E[v(S') | q, a] ≈ W @ v(m.support)

`cmerl list algorithms --verbose` lists each model's parameters; PCME and DQN plan on their
own and have no model here.
"""
from . import _core


class Model:
    """A fitted (or yet to be fitted) transition model."""

    def __init__(self, core):
        self._core = core

    def fit(self, S, A, S_next, R=None, seed=1):
        """Fits on the transitions (S[i], A[i], S_next[i]); R defaults to the MDP's known reward.
        `seed` seeds the fit's engine (cross-validation folds, network initialisation)."""
        self._core.fit(S, A, S_next, R, seed)
        return self

    def weights(self, states, a):
        """α(q, a) over the support for each row q of `states`: a scipy.sparse.csr_array for
        the sparse models (L1 projection, lasso, KS), else a dense ndarray."""
        w = self._core.weights(states, int(a))
        if not isinstance(w, tuple):
            return w
        data, indices, indptr, shape = w
        try:
            from scipy.sparse import csr_array
        except ImportError:  # without scipy: dense
            import numpy as np
            dense = np.zeros(shape)
            for r in range(shape[0]):
                dense[r, indices[indptr[r]:indptr[r + 1]]] = data[indptr[r]:indptr[r + 1]]
            return dense
        return csr_array((data, indices, indptr), shape=shape)

    @property
    def support(self):
        """The support states (m × d), in the order of the weights' columns."""
        return self._core.support

    @property
    def fit_summary(self):
        """What the last fit chose: bandwidth σ_SA, ridge, cross-validation, solver."""
        return self._core.fit_summary

    @property
    def parameters(self):
        """Every section's parameters in use, defaults filled in."""
        return self._core.parameters

    @property
    def name(self):
        return self._core.name

    def __repr__(self):
        return f"cmerl.models.Model({self.name!r})"


def make(name, mdp, noise=True, mdp_params=None, kernel=None, backend="", backend_options=None,
         **params):
    """The model of algorithm `name` (cmerl.algorithm_names()) for MDP `mdp`; keyword arguments
    are its model: parameters, `kernel` its kernel: section, `backend` a kernel-system or lasso
    backend by name (`cmerl list backends`)."""
    return Model(_core.Model(name, mdp, noise, mdp_params or {}, kernel or {}, backend,
                             backend_options or {}, params))
