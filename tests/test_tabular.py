"""Analytic invariants of the shared MDP numerics."""

import numpy as np
import pytest
import scipy.sparse as sp

from drive_irl.mdp.tabular import (
    MDPError,
    TabularMDP,
    greedy_policy,
    occupancy,
    policy_evaluation,
    policy_iteration,
    soft_value_iteration,
    value_iteration,
)


def random_mdp(S=6, A=3, K=4, discount=0.9, seed=0):
    rng = np.random.default_rng(seed)
    P = rng.random((S * A, S)) ** 3
    P /= P.sum(axis=1, keepdims=True)
    feats = rng.normal(size=(S, A, K))
    p0 = rng.random(S)
    return TabularMDP(sp.csr_matrix(P), A, feats, p0 / p0.sum(), [f"f{i}" for i in range(K)], discount=discount)


def test_occupancy_sums_to_horizon_and_discounted_form():
    mdp = random_mdp(discount=1.0)
    plan = soft_value_iteration(mdp, mdp.reward(np.ones(4)), horizon=7)
    D = occupancy(mdp, plan.pi, horizon=7)
    assert D.sum() == pytest.approx(7.0)
    g = 0.8
    mdp = random_mdp(discount=g)
    plan = soft_value_iteration(mdp, mdp.reward(np.ones(4)))
    H = 9
    D = occupancy(mdp, plan.pi, horizon=H)
    assert D.sum() == pytest.approx((1 - g**H) / (1 - g))
    assert occupancy(mdp, plan.pi).sum() == pytest.approx(1 / (1 - g), rel=1e-8)


def test_soft_vi_satisfies_soft_bellman_equation():
    mdp = random_mdp()
    r = mdp.reward(np.array([1.0, -0.5, 0.2, 0.0]))
    plan = soft_value_iteration(mdp, r, tol=1e-12)
    Q = r + 0.9 * mdp.expected_next(plan.V)
    np.testing.assert_allclose(plan.Q, Q, atol=1e-9)
    np.testing.assert_allclose(np.exp(plan.log_pi).sum(axis=1), 1.0)
    # large rewards: no overflow in log space
    big = soft_value_iteration(mdp, 1e4 * r, tol=1e-6)
    assert np.all(np.isfinite(big.V))


def test_hard_planners_agree():
    mdp = random_mdp(S=10, A=4)
    r = mdp.reward(np.array([1.0, 0.3, -0.2, 0.5]))
    V, Q = value_iteration(mdp, r)
    pol, Vpi, _ = policy_iteration(mdp, r)
    np.testing.assert_allclose(V, Vpi, atol=1e-7)
    np.testing.assert_array_equal(pol, greedy_policy(Q))
    np.testing.assert_allclose(policy_evaluation(mdp, r, pol), V, atol=1e-7)
    # low temperature soft VI approaches hard VI
    soft = soft_value_iteration(mdp, r, temperature=1e-3, tol=1e-12)
    np.testing.assert_allclose(soft.V, V, atol=1e-2)


def test_hand_built_chain_with_terminal():
    # states: 0 -> 1 -> 2 (terminal); one action "go" and one "stay"
    # row s*A+a: (0,go)->1, (0,stay)->0, (1,go)->2, (1,stay)->1, (2,*)->2
    P = np.zeros((6, 3))
    P[0, 1] = P[1, 0] = P[2, 2] = P[3, 1] = P[4, 2] = P[5, 2] = 1
    feats = np.zeros((3, 2, 1))
    feats[:2, :, 0] = -1.0  # each step before the goal costs 1
    mdp = TabularMDP(sp.csr_matrix(P), 2, feats, np.array([1.0, 0, 0]), ["step"], discount=0.99,
                     terminal=np.array([False, False, True]))
    V, Q = value_iteration(mdp, mdp.reward(np.array([1.0])))
    np.testing.assert_allclose(V, [-1 - 0.99, -1, 0], atol=1e-8)
    D = occupancy(mdp, np.tile([1.0, 0.0], (3, 1)), horizon=10)
    np.testing.assert_allclose(D.sum(axis=1), [1, 0.99, 0])  # the terminal state absorbs


def test_malformed_inputs_name_shapes():
    with pytest.raises(MDPError, match=r"P.shape"):
        TabularMDP(sp.csr_matrix(np.ones((5, 3)) / 3), 2, np.zeros((3, 1)), np.ones(3) / 3, ["a"])
    mdp = random_mdp()
    with pytest.raises(MDPError, match="policy has shape"):
        policy_evaluation(mdp, mdp.reward(np.ones(4)), np.zeros(3, dtype=int))


def test_policy_evaluation_warm_start_matches_direct():
    mdp = random_mdp(S=30, A=3, discount=0.95, seed=3)
    r = mdp.reward(np.array([1.0, -0.5, 0.2, 0.0]))
    pol, V, _ = policy_iteration(mdp, r)
    for V0 in (np.zeros(30), V + 0.3):
        np.testing.assert_allclose(policy_evaluation(mdp, r, pol, V0=V0), V, rtol=1e-9, atol=1e-9)
    pol2, V2, _ = policy_iteration(mdp, r + 0.1, policy0=pol, V0=V)
    np.testing.assert_array_equal(pol2, pol)  # a constant shift changes no action's rank
    np.testing.assert_allclose(V2, V + 0.1 / (1 - 0.95), rtol=1e-9)
    # deterministic (S,) and one-hot (S, A) forms give the same values
    onehot = np.eye(3)[pol]
    np.testing.assert_allclose(policy_evaluation(mdp, r, onehot), V, rtol=1e-9)


def test_logsumexp_rows_matches_scipy_with_masked_actions():
    from scipy.special import logsumexp

    from drive_irl.mdp.tabular import _logsumexp_rows

    rng = np.random.default_rng(0)
    Q = rng.normal(scale=300.0, size=(50, 4))  # large magnitudes: a naive exp would overflow
    Q[rng.random((50, 4)) < 0.3] = -np.inf
    Q[:, 0] = rng.normal(size=50)  # every row keeps one allowed action
    np.testing.assert_allclose(_logsumexp_rows(Q), logsumexp(Q, axis=1), rtol=1e-13)
    Q3 = rng.normal(size=(3, 5, 2))
    np.testing.assert_allclose(_logsumexp_rows(Q3), logsumexp(Q3, axis=-1), rtol=1e-13)


def test_long_run_distribution_is_the_quasi_stationary_law():
    """A chain 0 <-> 1 with a leak into an absorbing state 2: excluding 2, the long run is the normalised left
    eigenvector of the substochastic block; without the leak, the stationary law; a periodic chain is averaged."""
    from drive_irl.mdp.tabular import long_run_distribution

    def chain(P):
        S = P.shape[0]
        return TabularMDP(sp.csr_matrix(P), 1, np.zeros((S, 1, 1)), np.eye(S)[0], ["f"], discount=0.9)

    P = np.array([[0.7, 0.2, 0.1], [0.3, 0.6, 0.1], [0.0, 0.0, 1.0]])
    d = long_run_distribution(chain(P), np.ones((3, 1)), exclude=np.array([False, False, True]))
    w, v = np.linalg.eig(P[:2, :2].T)
    q = np.abs(v[:, np.argmax(w.real)].real)
    np.testing.assert_allclose(d, np.r_[q / q.sum(), 0.0], atol=1e-8)
    # the periodic flip 0 <-> 1 never converges step by step; its Cesaro average does, to (1/2, 1/2)
    flip = np.array([[0.0, 1.0], [1.0, 0.0]])
    np.testing.assert_allclose(long_run_distribution(chain(flip), np.ones((2, 1))), [0.5, 0.5], atol=1e-3)
    with pytest.raises(MDPError, match="excluded"):
        long_run_distribution(chain(P), np.ones((3, 1)), p0=np.array([0.0, 0.0, 1.0]), exclude=np.array([0, 0, 1], bool))
