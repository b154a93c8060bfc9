"""The streaming finite-horizon backward/forward pass equals the old full-array implementation (to 1e-12).

The old implementation (before issue 21) kept Q, log_pi and pi as three (H, S, A) float64 arrays; it is kept
here, and only here (and in ``bench/bench_maxent.py``), as the reference.
"""

import numpy as np
import pytest
from random_mdps import random_mdp

from drive_irl.irl.maxent import Demonstrations, reward_gradient, ziebart_gradient
from drive_irl.mdp.tabular import SoftPlan, TabularMDP, occupancy, soft_value_iteration


def reference_soft_vi(mdp: TabularMDP, r: np.ndarray, H: int, T: float = 1.0):
    """The old finite-horizon soft value iteration: returns full (H, S) V and (H, S, A) Q, log_pi."""
    S, A = mdp.n_states, mdp.n_actions
    Vs, Qs = np.empty((H, S)), np.empty((H, S, A))
    Vn = np.zeros(S)
    for t in range(H - 1, -1, -1):
        if mdp.terminal is not None:
            Vn = np.where(mdp.terminal, 0.0, Vn)
        Q = r + mdp.discount * (mdp.P @ Vn).reshape(S, A)
        if mdp.action_mask is not None:
            Q = np.where(mdp.action_mask, Q, -np.inf)
        m = (Q / T).max(axis=1)
        Vn = T * (m + np.log(np.exp(Q / T - m[:, None]).sum(axis=1)))
        if mdp.terminal is not None:
            Vn = np.where(mdp.terminal, 0.0, Vn)
        Vs[t], Qs[t] = Vn, Q
    return Vs, Qs, (Qs - Vs[:, :, None]) / T


def reference_occupancy(mdp: TabularMDP, pi: np.ndarray, H: int, p0: np.ndarray) -> np.ndarray:
    d, D = p0.copy(), np.zeros(pi.shape[1:])
    keep = None if mdp.terminal is None else ~mdp.terminal
    w = 1.0
    for t in range(H):
        if keep is not None:
            d = d * keep
        sa = d[:, None] * pi[t]
        D += w * sa
        d = mdp.P.T @ sa.ravel()
        w *= mdp.discount
    return D


def masked_mdp(seed: int) -> TabularMDP:
    base = random_mdp(S=9, A=4, discount=0.97, seed=seed, terminal=True)
    mask = np.ones((9, 4), bool)
    mask[np.arange(9), np.arange(9) % 4] = False  # one forbidden action per state
    return TabularMDP(base.P, 4, base.features, base.p0, base.feature_names, discount=0.97,
                      terminal=base.terminal, action_mask=mask)


@pytest.mark.parametrize("case", ["plain", "terminal", "masked", "temperature"])
def test_streamed_plan_and_forward_pass_match_the_full_arrays(case):
    mdp = {"plain": lambda: random_mdp(S=10, A=3, discount=1.0, seed=3),
           "terminal": lambda: random_mdp(S=10, A=3, discount=0.95, seed=4, terminal=True),
           "masked": lambda: masked_mdp(5), "temperature": lambda: random_mdp(S=7, A=2, discount=1.0, seed=6)}[case]()
    T = 0.3 if case == "temperature" else 1.0
    H = 13
    r = mdp.reward(np.random.default_rng(0).normal(size=mdp.n_features) * 2)
    Vr, Qr, lpr = reference_soft_vi(mdp, r, H, T)
    plan = soft_value_iteration(mdp, r, horizon=H, temperature=T)
    assert plan.horizon == H and plan.V.shape == (H, mdp.n_states)
    np.testing.assert_allclose(plan.V, Vr, rtol=0, atol=1e-12)
    for t in (0, 5, H - 1):
        np.testing.assert_allclose(plan.step_log_pi(t), lpr[t], rtol=0, atol=1e-12)
    D_ref = reference_occupancy(mdp, np.exp(lpr), H, mdp.p0)
    D = occupancy(mdp, plan, horizon=H)  # streamed: the plan's own per-step policies
    np.testing.assert_allclose(D, D_ref, rtol=0, atol=1e-12)
    # the lazily built full arrays are the old ones too
    np.testing.assert_allclose(plan.Q, Qr, rtol=0, atol=1e-12)
    np.testing.assert_allclose(plan.pi, np.exp(lpr), rtol=0, atol=1e-12)
    np.testing.assert_allclose(occupancy(mdp, plan.pi, horizon=H), D_ref, rtol=0, atol=1e-12)


def test_ziebart_and_reward_gradient_match_the_reference():
    mdp = random_mdp(S=12, A=3, discount=0.98, seed=8, terminal=True)
    rng = np.random.default_rng(2)
    theta = rng.normal(size=4)
    H = 9
    _, _, lpr = reference_soft_vi(mdp, mdp.reward(theta), H)
    D_ref = reference_occupancy(mdp, np.exp(lpr), H, mdp.p0)
    g, D = ziebart_gradient(mdp, theta, np.zeros(4), horizon=H)
    np.testing.assert_allclose(D, D_ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(g, -np.einsum("sa,sak->k", D_ref, mdp.features), rtol=0, atol=1e-12)
    # reward_gradient's value streams log_pi[t]: same as summing the full array
    demos = Demonstrations([list(rng.integers(0, 11, 6)) for _ in range(5)], [list(rng.integers(0, 3, 6)) for _ in range(5)])
    value, _, plan = reward_gradient(mdp, demos, mdp.reward(theta), horizon=H)
    W_sa, _ = demos.weights(mdp, H)
    assert value == pytest.approx(float((W_sa * np.where(W_sa > 0, lpr, 0.0)).sum()), rel=0, abs=1e-12)
    assert isinstance(plan, SoftPlan)


def test_finite_horizon_plan_keeps_only_V():
    # the memory claim itself: no (H, S, A) array exists until one is asked for
    mdp = random_mdp(S=10, A=3, discount=1.0)
    plan = soft_value_iteration(mdp, mdp.reward(np.ones(4)), horizon=50)
    big = [k for k, v in vars(plan).items() if isinstance(v, np.ndarray) and v.size >= 50 * 10 * 3]
    assert big == []
    _ = plan.log_pi
    assert plan.log_pi.shape == (50, 10, 3)


def test_discounted_plan_is_stationary():
    mdp = random_mdp(S=6, A=2, discount=0.9)
    plan = soft_value_iteration(mdp, mdp.reward(np.ones(4)), tol=1e-12)
    assert plan.horizon is None and plan.pi.shape == (6, 2)
    np.testing.assert_array_equal(plan.step_pi(3), plan.pi)
    np.testing.assert_allclose(occupancy(mdp, plan, horizon=20), occupancy(mdp, plan.pi, horizon=20), atol=0)


def test_finite_horizon_plan_pickles():
    import pickle

    mdp = random_mdp(S=5, A=2, discount=1.0)
    plan = soft_value_iteration(mdp, mdp.reward(np.ones(4)), horizon=6)
    back = pickle.loads(pickle.dumps(plan))
    np.testing.assert_array_equal(back.step_pi(2), plan.step_pi(2))
