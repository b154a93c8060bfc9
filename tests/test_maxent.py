"""MaxEnt IRL: exact gradients, visitation invariants, and recovery of a known linear reward."""

import numpy as np
import pytest
from random_mdps import random_mdp

from drive_irl.irl.maxent import (
    Demonstrations,
    fit_maxent,
    maxent_objective,
    ziebart_gradient,
)
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.reward import cosine


def sample(mdp, pi, n, T, rng, timed=False):
    S, A = mdp.n_states, mdp.n_actions
    P = mdp.P.toarray().reshape(S, A, S)
    states, actions = [], []
    for _ in range(n):
        s = rng.choice(S, p=mdp.p0)
        ss, aa = [], []
        for t in range(T):
            p = pi[t, s] if timed else pi[s]
            a = rng.choice(A, p=p / p.sum())
            ss.append(s)
            aa.append(a)
            if mdp.terminal is not None and mdp.terminal[s]:
                aa[-1] = -1
                break
            s = rng.choice(S, p=P[s, a])
        states.append(ss)
        actions.append(aa)
    return Demonstrations(states, actions)


@pytest.mark.parametrize("horizon,terminal", [(None, False), (6, False), (None, True), (5, True)])
def test_gradient_matches_finite_differences(horizon, terminal):
    mdp = random_mdp(discount=0.9 if horizon is None else 0.95, terminal=terminal)
    rng = np.random.default_rng(1)
    demos = sample(mdp, np.full((8, 3), 1 / 3), 15, 7, rng)
    theta = rng.normal(size=4)
    _, grad, _ = maxent_objective(mdp, demos, theta, horizon=horizon, l2=0.1)
    eps = 1e-6
    fd = np.array([
        (maxent_objective(mdp, demos, theta + eps * e, horizon=horizon, l2=0.1)[0]
         - maxent_objective(mdp, demos, theta - eps * e, horizon=horizon, l2=0.1)[0]) / (2 * eps)
        for e in np.eye(4)
    ])
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-7)


def test_ziebart_gradient_zero_in_expectation_at_truth():
    # with exact expected counts in place of sampled ones, the classic gradient vanishes at the true weights
    mdp = random_mdp(discount=1.0)
    theta = np.array([1.0, -0.5, 0.3, 0.0])
    H = 6
    plan = soft_value_iteration(mdp, mdp.reward(theta), horizon=H)
    from drive_irl.mdp.tabular import occupancy
    D = occupancy(mdp, plan.pi, horizon=H)
    mu = np.einsum("sa,sak->k", D, mdp.features)
    g, D2 = ziebart_gradient(mdp, theta, mu, horizon=H)
    np.testing.assert_allclose(g, 0, atol=1e-10)
    assert D2.sum() == pytest.approx(H)


@pytest.mark.parametrize("horizon", [None, 10])
def test_recovers_known_weights_from_200_demos(horizon):
    mdp = random_mdp(S=12, A=4, K=4, discount=0.9 if horizon is None else 1.0, seed=3)
    true = np.array([1.5, -1.0, 0.5, 0.8])
    plan = soft_value_iteration(mdp, mdp.reward(true), horizon=horizon)
    rng = np.random.default_rng(7)
    demos = sample(mdp, plan.pi, 200, 10 if horizon else 30, rng, timed=horizon is not None)
    res = fit_maxent(mdp, demos, horizon=horizon, l2=1e-3)
    assert cosine(res.weights, true) >= 0.95, res.weights
    assert res.curve and res.curve[-1]["loglik"] >= res.curve[0]["loglik"]
    # at the optimum, expected counts match the empirical ones up to the L2 term
    np.testing.assert_allclose(res.expected, res.empirical, atol=1e-2 * np.abs(res.empirical).max() + 1e-3)


# ---------------------------------------------------------------- the visitation objective (Ziebart 2008's own)
@pytest.mark.parametrize("terminal", [False, True])
def test_visitation_gradient_matches_finite_differences(terminal):
    from drive_irl.irl.maxent import visitation_objective

    mdp = random_mdp(discount=0.9, terminal=terminal)
    rng = np.random.default_rng(2)
    demos = sample(mdp, np.full((8, 3), 1 / 3), 12, 9, rng)  # lengths differ: crashes end some early
    theta = rng.normal(size=4)
    _, grad, _ = visitation_objective(mdp, demos, theta, l2=0.1)
    eps = 1e-6
    fd = np.array([(visitation_objective(mdp, demos, theta + eps * e, l2=0.1)[0]
                    - visitation_objective(mdp, demos, theta - eps * e, l2=0.1)[0]) / (2 * eps) for e in np.eye(4)])
    np.testing.assert_allclose(grad, fd, rtol=1e-5, atol=1e-7)


def test_visitation_fit_matches_each_demonstrations_counts_from_its_own_start():
    # demonstrations of one soft-optimal policy, of different lengths: at the optimum the counts expected from the
    # demonstrations' own starts over their own lengths equal theirs, and the weights point the true way
    mdp = random_mdp(S=12, A=4, K=4, discount=0.9, seed=3)
    true = np.array([1.5, -1.0, 0.5, 0.8])
    pi = soft_value_iteration(mdp, mdp.reward(true)).pi
    rng = np.random.default_rng(7)
    demos = sample(mdp, pi, 300, 30, rng)
    demos = Demonstrations([s[: 10 + i % 21] for i, s in enumerate(demos.states)],
                           [a[: 10 + i % 21] for i, a in enumerate(demos.actions)])
    res = fit_maxent(mdp, demos, l2=1e-4, objective="visitation")
    assert res.converged, res.message
    np.testing.assert_allclose(res.expected, res.empirical, atol=1e-3 * np.abs(res.empirical).max())
    assert cosine(res.weights, true) >= 0.95, res.weights
    assert res.reward.provenance["settings"]["objective"] == "visitation"
    # the decision likelihood's weights are a different estimate on the same data
    dec = fit_maxent(mdp, demos, l2=1e-4)
    assert not np.allclose(dec.weights, res.weights, atol=1e-3)


def test_visitation_cuts_demonstrations_where_no_decision_was_recorded():
    from drive_irl.irl.maxent import OwnStarts

    mdp = random_mdp(discount=0.9)
    own = OwnStarts.of(mdp, Demonstrations([[0, 1, 2, 3, 4]], [[1, 0, -1, 2, 1]]))
    assert own.horizon == 2
    # two segments (states 0-1 and 3-4), each from its own start with two decisions to go
    np.testing.assert_allclose(own.starts[0], np.eye(mdp.n_states)[0] + np.eye(mdp.n_states)[3])
    assert own.counts[0, 1] == 1.0 and own.counts[1, 0] == pytest.approx(0.9)
    assert own.counts[3, 2] == 1.0 and own.counts[4, 1] == pytest.approx(0.9) and own.counts[2].sum() == 0


def test_visitation_objective_refuses_a_fixed_horizon():
    from drive_irl.errors import DriveIRLError

    mdp = random_mdp(discount=0.9)
    demos = sample(mdp, np.full((8, 3), 1 / 3), 3, 4, np.random.default_rng(0))
    with pytest.raises(DriveIRLError, match="own length"):
        fit_maxent(mdp, demos, horizon=4, objective="visitation")
    with pytest.raises(DriveIRLError, match="unknown objective"):
        fit_maxent(mdp, demos, objective="states")


def test_choose_l2_picks_the_penalty_under_which_held_out_demonstrations_are_most_likely():
    from drive_irl.errors import DriveIRLError
    from drive_irl.irl.maxent import choose_l2

    mdp = random_mdp(S=12, A=4, K=4, discount=0.9, seed=3)
    pi = soft_value_iteration(mdp, mdp.reward(np.array([1.5, -1.0, 0.5, 0.8]))).pi
    demos = sample(mdp, pi, 40, 15, np.random.default_rng(5))
    for objective in ("decisions", "visitation"):
        l2, scores = choose_l2(mdp, demos, objective=objective, grid=(1e-3, 1.0, 100.0))
        assert l2 == max(scores, key=scores.get) and set(scores) == {1e-3, 1.0, 100.0}
        assert scores[100.0] < scores[1e-3]  # a penalty that flattens the policy predicts worse
    with pytest.raises(DriveIRLError, match="at least 2"):
        choose_l2(mdp, Demonstrations(demos.states[:1], demos.actions[:1]))
