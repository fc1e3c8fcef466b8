"""cmerl from Python: the thesis's MDPs as Gymnasium-style environments, its transition models
fitted on numpy arrays, and whole runs of the explorative loop.

    import cmerl
    env = cmerl.make("cart_pole")                      # cmerl.mdp_names()
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(0)

    model = cmerl.models.make("cme_schur_l1proj", mdp="cart_pole",
                              kernel={...}, bandwidth=0.4)   # cmerl.algorithm_names()
    model.fit(S, A, S_next)
    W = model.weights(states, a)                       # scipy.sparse.csr_array or ndarray

    results = cmerl.run("pipelines/experiments/examples/ks_mountain_car.yaml")

Everything runs in C++ (cmerl._core); a bad argument raises ValueError with the message the
command line would print.
"""
import os as _os
import sys as _sys

try:
    import numpy as _numpy  # noqa: F401  (the module's arrays need it)
except ImportError:
    # numpy comes from Debian's python3-numpy (scripts/install_deps.sh). Another CPython of
    # the same version on PATH (pyenv's) has no numpy of its own and no PyPI to get one from:
    # it gets Debian's packages, built for the same ABI, after its own.
    _debian = "/usr/lib/python3/dist-packages"
    if _os.path.isdir(_os.path.join(_debian, "numpy")) and _debian not in _sys.path:
        _sys.path.append(_debian)

from . import _core
from . import models
from ._core import algorithm_names, code_version, data_root, mdp_names

__all__ = ["make", "run", "models", "Env", "Discrete", "Box", "mdp_names", "algorithm_names",
           "data_root", "code_version"]


class Discrete:
    """Gymnasium's Discrete(n): actions 0 .. n-1."""

    def __init__(self, n, seed=None):
        import numpy as np
        self.n = int(n)
        self.shape = ()
        self.dtype = np.int64
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        import numpy as np
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return int(self._rng.integers(self.n))

    def contains(self, x):
        try:
            return 0 <= int(x) < self.n and int(x) == x
        except (TypeError, ValueError):
            return False

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    """Gymnasium's Box(low, high): the MDP's state box (float64)."""

    def __init__(self, low, high):
        import numpy as np
        self.low = np.asarray(low, dtype=np.float64)
        self.high = np.asarray(high, dtype=np.float64)
        self.shape = self.low.shape
        self.dtype = np.float64

    def contains(self, x):
        import numpy as np
        x = np.asarray(x, dtype=np.float64)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.tolist()}, {self.high.tolist()}, {self.shape}, float64)"


class Env:
    """One of the thesis's MDPs with Gymnasium's signatures (reset, step, action_space,
    observation_space), so that a thin adapter makes a gymnasium.Env of it.

    One decision may span several simulator steps (the MDP's action_repeat); the reward of a
    decision is r(s, a) at the state where it is taken. `terminated` is true when the successor
    is absorbing (the quadrocopter's crash); `truncated` after max_episode_steps decisions (never
    when it is None; the thesis's loop uses horizon 100).
    """

    metadata = {"render_modes": []}

    def __init__(self, name, noise=True, max_episode_steps=None, **params):
        self._env = _core.Env(name, noise, params, max_episode_steps)
        self.action_space = Discrete(self._env.num_actions)
        self.observation_space = Box(self._env.lower, self._env.upper)
        self.spec_name = name

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self.action_space.seed(seed)
        return self._env.reset(seed)

    def step(self, action):
        return self._env.step(int(action))

    def reward(self, state, action):
        """r(s, a), the MDP's known reward, at any state."""
        return self._env.reward(state, int(action))

    def action_value(self, action):
        """The physical value of an action (its coordinates in the state-action kernel)."""
        return self._env.action_value(int(action))

    @property
    def unwrapped(self):
        return self

    @property
    def noisy(self):
        return self._env.noisy

    @property
    def max_episode_steps(self):
        return self._env.max_episode_steps

    def close(self):
        pass

    def __repr__(self):
        return f"cmerl.Env({self.spec_name!r}, noise={self.noisy})"


def make(name, noise=True, max_episode_steps=None, **params):
    """The MDP `name` (cmerl.mdp_names()) as an environment; keyword arguments are the MDP's
    parameters as a config's mdp: section names them (e.g. action_repeat=5)."""
    return Env(name, noise=noise, max_episode_steps=max_episode_steps, **params)


def run(config, out=None, progress=False, as_frame=None):
    """Runs one config (a path to a run YAML file, or the same as a dict) and returns its
    results.csv and timings.csv columns: a pandas DataFrame when pandas is installed (or
    as_frame=True), else a dict of numpy arrays (as_frame=False). With `out`, the run also
    writes its files there (results.csv, timings.csv, dataset.csv, manifest.json, run.log) and
    resumes from its checkpoint when called again after being killed."""
    if isinstance(config, _os.PathLike):
        config = _os.fspath(config)
    columns = _core.run(config, None if out is None else _os.fspath(out), progress)
    if as_frame is False:
        return columns
    try:
        import pandas
    except ImportError:
        if as_frame:
            raise
        return columns
    return pandas.DataFrame(columns)
