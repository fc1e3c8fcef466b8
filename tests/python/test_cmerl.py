"""The Python module against independent references: the C++ command line's files for the same
config and seed, and closed forms computed here in numpy. Run by ctest (python_module) with
PYTHONPATH at the build tree's package and CMERL_BINARY at the cmerl executable."""
import os
import subprocess

import numpy as np
import pytest

import cmerl

CMERL = os.environ.get("CMERL_BINARY", "cmerl")

# A small run: KS with a fixed bandwidth (no cross-validation) on noise-free mountain car.
CONFIG = {
    "experiment": "python_test",
    "algorithm": "ks",
    "seed": 7,
    "iterations": 2,
    "mdp": {"name": "mountain_car", "noise": False, "action_repeat": 5},
    "kernel": {"state_scaling": [1, 100], "state_action_scaling": [1, 100, 0.04],
               "state_bandwidth": 0.5},
    "model": {"bandwidth": 0.2},
    "loop": {"horizon": 30, "gamma": 0.99, "epsilon": 0.3, "eval_episodes": 2},
    "planner": {"evaluation": "auto", "tolerance": 1.0e-6, "improvements": 10},
}
CONFIG_YAML = """\
experiment: python_test
algorithm: ks
seed: 7
iterations: 2
mdp: {name: mountain_car, noise: false, action_repeat: 5}
kernel: {state_scaling: [1, 100], state_action_scaling: [1, 100, 0.04], state_bandwidth: 0.5}
model: {bandwidth: 0.2}
loop: {horizon: 30, gamma: 0.99, epsilon: 0.3, eval_episodes: 2}
planner: {evaluation: auto, tolerance: 1.0e-6, improvements: 10}
"""


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    """The command line's run of CONFIG: its directory."""
    root = tmp_path_factory.mktemp("cli")
    config = root / "config.yaml"
    config.write_text(CONFIG_YAML)
    out = root / "run"
    subprocess.run([CMERL, "run", "--quiet", "--config", str(config), "--out", str(out)],
                   check=True)
    return root


def read_csv(path):
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    return header, [line.split(",") for line in lines[1:]]


# ---- environments ----------------------------------------------------------------------------

@pytest.mark.parametrize("name", cmerl.mdp_names())
def test_every_mdp_has_gymnasiums_signatures(name):
    env = cmerl.make(name)
    obs, info = env.reset(seed=3)
    assert isinstance(info, dict)
    assert obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert env.observation_space.low.shape == env.observation_space.high.shape == obs.shape
    assert np.all(env.observation_space.low < env.observation_space.high)
    assert env.action_space.n >= 2 and env.action_space.contains(env.action_space.n - 1)
    assert not env.action_space.contains(env.action_space.n)
    out = env.step(env.action_space.n - 1)
    assert len(out) == 5
    obs2, reward, terminated, truncated, info = out
    assert obs2.shape == obs.shape and isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)


def test_the_same_seed_gives_the_same_noisy_trajectory():
    def trajectory(seed):
        env = cmerl.make("cart_pole", noise=True)
        obs, _ = env.reset(seed=seed)
        states = [obs]
        for t in range(20):
            states.append(env.step(t % env.action_space.n)[0])
        return np.array(states)
    a, b, c = trajectory(5), trajectory(5), trajectory(6)
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_truncation_after_max_episode_steps():
    env = cmerl.make("mountain_car", max_episode_steps=3)
    env.reset(seed=1)
    assert [env.step(1)[3] for _ in range(3)] == [False, False, True]


def test_a_noise_free_episode_equals_the_cli_dataset(cli_run):
    """The run's first trajectory (greedy, noise off) replayed through the environment: every
    state and reward bit for bit (dataset.csv keeps 17 significant digits)."""
    header, rows = read_csv(cli_run / "run" / "dataset.csv")
    data = np.array([[float(x) for x in row] for row in rows])
    d = (len(header) - 2) // 2
    horizon = CONFIG["loop"]["horizon"]
    env = cmerl.make("mountain_car", noise=False, action_repeat=5)
    obs, _ = env.reset(seed=123)  # noise off: the seed does not matter
    for t in range(horizon):
        s, a, r, s_next = data[t, :d], int(data[t, d]), data[t, d + 1], data[t, d + 2:]
        assert np.array_equal(obs, s), t
        obs, reward, terminated, truncated, _ = env.step(a)
        assert reward == r and np.array_equal(obs, s_next), t
        assert not terminated


# ---- runs ------------------------------------------------------------------------------------

def test_run_of_a_file_writes_the_cli_bytes(cli_run, tmp_path):
    out = tmp_path / "py"
    columns = cmerl.run(str(cli_run / "config.yaml"), out=out, as_frame=False)
    for name in ("results.csv", "dataset.csv"):
        assert (out / name).read_bytes() == (cli_run / "run" / name).read_bytes(), name
    assert (out / "run.log").read_text().count(" iter ") == CONFIG["iterations"]
    header, rows = read_csv(cli_run / "run" / "results.csv")
    returns = np.array([float(row[header.index("return")]) for row in rows])
    assert np.array_equal(columns["return"], returns)
    assert columns["iteration"].dtype == np.int64
    assert list(columns["iteration"]) == [1, 2]
    assert "model_seconds" in columns  # timings.csv's columns too


def test_run_of_a_dict_equals_the_cli(cli_run):
    frame = cmerl.run(CONFIG)
    header, rows = read_csv(cli_run / "run" / "results.csv")
    for column in ("return", "samples", "support_size", "sweeps", "mass_median"):
        expected = np.array([float(row[header.index(column)]) for row in rows])
        assert np.array_equal(np.asarray(frame[column], dtype=float), expected), column
    assert list(frame["algorithm"]) == ["ks", "ks"]


def test_run_returns_a_dataframe_when_pandas_is_there():
    pandas = pytest.importorskip("pandas")
    frame = cmerl.run(dict(CONFIG, iterations=1))
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 1


@pytest.mark.parametrize("change, message", [
    ({"algorithm": "no_such"}, "unknown algorithm 'no_such'"),
    ({"model": {"bandwidth": -1}}, "bandwidth"),
    ({"iterations": "ten"}, "iterations"),
    ({"mdp": {"name": "mountain_car", "gravity": 3}}, "gravity"),
])
def test_a_bad_config_is_one_line_value_error(change, message):
    with pytest.raises(ValueError, match=message) as caught:
        cmerl.run(dict(CONFIG, **change))
    assert "\n" not in str(caught.value)


# ---- models ----------------------------------------------------------------------------------

KERNEL = {"state_scaling": [1, 100], "state_action_scaling": [1, 100, 0.04]}


def transitions(n, seed=0):
    env = cmerl.make("mountain_car", noise=True, action_repeat=5)
    rng = np.random.default_rng(seed)
    low, high = env.observation_space.low, env.observation_space.high
    S = rng.uniform(low, high, size=(n, 2))
    A = rng.integers(env.action_space.n, size=n)
    S_next = S + rng.normal(scale=0.01, size=S.shape)
    return env, S, A, S_next


def gram(X, Y, scaling, sigma):
    diff = X[:, None, :] - Y[None, :, :]
    return np.exp(-np.einsum("ijk,k->ij", diff * diff, np.asarray(scaling)) / (2 * sigma ** 2))


def state_actions(env, S, A):
    return np.hstack([S, np.array([env.action_value(a) for a in A])])


def test_ks_weights_are_the_nadaraya_watson_closed_form():
    env, S, A, S_next = transitions(80)
    model = cmerl.models.make("ks", mdp="mountain_car", kernel=KERNEL, bandwidth=0.3)
    model.fit(S, A, S_next)
    assert np.array_equal(model.support, S_next)
    Q = transitions(15, seed=1)[1]
    for a in range(env.action_space.n):
        K = gram(state_actions(env, Q, [a] * len(Q)), state_actions(env, S, A),
                 KERNEL["state_action_scaling"], 0.3)
        expected = K / K.sum(axis=1, keepdims=True)
        W = model.weights(Q, a)
        W = W.toarray() if hasattr(W, "toarray") else W
        assert np.abs(W - expected).max() < 1e-12


def project_or_normalise_l1(y):
    """Duchi et al. (2008), Fig. 1: sort-based projection onto the unit L1 ball; inside it,
    normalisation to norm 1 (thesis §3.1.2)."""
    a = np.abs(y)
    if a.sum() <= 1:
        return y / a.sum()
    u = np.sort(a)[::-1]
    css = np.cumsum(u)
    rho = np.nonzero(u * np.arange(1, len(u) + 1) > css - 1)[0][-1]
    tau = (css[rho] - 1) / (rho + 1)
    return np.sign(y) * np.maximum(a - tau, 0)


def test_cme_schur_l1proj_weights_are_the_projected_dense_solve():
    env, S, A, S_next = transitions(60)
    lam = 1e-3
    model = cmerl.models.make("cme_schur_l1proj", mdp="mountain_car", kernel=KERNEL,
                              bandwidth=0.4, regulariser=lam)
    model.fit(S, A, S_next)
    n = len(S)
    X = state_actions(env, S, A)
    K = gram(X, X, KERNEL["state_action_scaling"], 0.4)
    Q = transitions(10, seed=2)[1]
    W = model.weights(Q, 1)
    assert hasattr(W, "tocsr"), "the L1-projected weights are sparse"
    W = W.toarray()
    k = gram(X, state_actions(env, Q, [1] * len(Q)), KERNEL["state_action_scaling"], 0.4)
    raw = np.linalg.solve(K + n * lam * np.eye(n), k)
    expected = np.array([project_or_normalise_l1(raw[:, i]) for i in range(len(Q))])
    assert np.abs(W - expected).max() < 1e-8
    assert np.all(np.abs(W).sum(axis=1) <= 1 + 1e-12)


def test_model_bad_inputs_are_value_errors():
    env, S, A, S_next = transitions(20)
    with pytest.raises(ValueError, match="unknown algorithm"):
        cmerl.models.make("no_such", mdp="mountain_car", kernel=KERNEL)
    with pytest.raises(ValueError, match="plans on its own"):
        cmerl.models.make("dqn", mdp="mountain_car", kernel=KERNEL)
    model = cmerl.models.make("ks", mdp="mountain_car", kernel=KERNEL, bandwidth=0.3)
    with pytest.raises(ValueError, match="fit"):
        model.weights(S, 0)
    bad = S.copy()
    bad[4, 1] = np.nan
    with pytest.raises(ValueError, match="row 4 is not finite"):
        model.fit(bad, A, S_next)
    with pytest.raises(ValueError, match="not an action"):
        model.fit(S, A + 5, S_next)
    with pytest.raises(ValueError, match="shape"):
        model.fit(S[:, :1], A, S_next)
    with pytest.raises(ValueError, match="unknown"):
        cmerl.make("no_such_mdp")
