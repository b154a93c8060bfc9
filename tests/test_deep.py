"""Deep MaxEnt: the per-state-action gradient it back-propagates is exact, a linear network reproduces linear
MaxEnt's gradient, and a small network learns a nonlinear (Binaryworld) reward that a linear one cannot."""

import numpy as np
import pytest
import scipy.sparse as sp
import torch
from random_mdps import assert_reward_gradient_matches_finite_differences, random_mdp

from drive_irl.irl.deep import RewardNet, fit_deep_maxent, state_only_features
from drive_irl.irl.maxent import Demonstrations, fit_maxent, maxent_objective, reward_gradient
from drive_irl.mdp.tabular import TabularMDP
from drive_irl.testbeds import binaryworld


def sample(mdp, pi, n, T, rng):
    """Demonstrations from a stationary policy; a terminal state ends the episode with no action (-1)."""
    S, A = mdp.n_states, mdp.n_actions
    P = mdp.P.toarray().reshape(S, A, S)
    states, actions = [], []
    for _ in range(n):
        s = rng.choice(S, p=mdp.p0)
        ss, aa = [], []
        for _ in range(T):
            ss.append(s)
            if mdp.terminal is not None and mdp.terminal[s]:
                aa.append(-1)
                break
            a = rng.choice(A, p=pi[s])
            aa.append(a)
            s = rng.choice(S, p=P[s, a])
        states.append(ss)
        actions.append(aa)
    return Demonstrations(states, actions)


@pytest.mark.parametrize("horizon,terminal", [(None, False), (5, False), (None, True), (4, True)])
def test_reward_gradient_matches_finite_differences(horizon, terminal):
    mdp = random_mdp(S=6, A=3, discount=0.9 if horizon is None else 0.95, terminal=terminal)
    rng = np.random.default_rng(2)
    demos = sample(mdp, np.full((6, 3), 1 / 3), 12, 6, rng)
    r = rng.normal(size=(6, 3))
    assert_reward_gradient_matches_finite_differences(mdp, demos, r, horizon)


def test_maxent_objective_is_reward_gradient_through_features():
    mdp = random_mdp()
    rng = np.random.default_rng(0)
    demos = sample(mdp, np.full((8, 3), 1 / 3), 10, 6, rng)
    theta = rng.normal(size=4)
    v1, g1, _ = maxent_objective(mdp, demos, theta)
    v2, gr, _ = reward_gradient(mdp, demos, mdp.reward(theta))
    assert v1 == pytest.approx(v2)
    np.testing.assert_allclose(g1, np.einsum("sa,sak->k", gr, mdp.features))


def test_network_gradient_is_chain_rule_of_reward_gradient():
    # a linear network (no hidden layer, unit scaling) has d r / d w = features: its weight gradient after one
    # backward pass equals linear MaxEnt's gradient
    mdp = random_mdp(S=8, A=3, K=4)
    rng = np.random.default_rng(1)
    demos = sample(mdp, np.full((8, 3), 1 / 3), 10, 6, rng)
    net = RewardNet(4, hidden=())
    X = torch.as_tensor(mdp.features.reshape(-1, 4))
    out = net(X)
    _, gr, _ = reward_gradient(mdp, demos, out.detach().numpy().reshape(8, 3))
    out.backward(torch.as_tensor(gr.reshape(-1)))
    theta = net.body[0].weight.detach().numpy()[0]
    b = float(net.body[0].bias.detach())
    _, g_lin, _ = maxent_objective(mdp, demos, theta)  # the bias adds a constant: no effect on the policy
    np.testing.assert_allclose(net.body[0].weight.grad.numpy()[0], g_lin, rtol=1e-8, atol=1e-10)
    assert abs(b) < 10


def test_deep_beats_linear_on_small_binaryworld():
    world = binaryworld(10, seed=3)
    demos = world.demonstrations(64, 10, seed=4)
    assert state_only_features(world.mdp)
    deep = fit_deep_maxent(world.mdp, demos, hidden=(16, 16), n_iter=150, lr=2e-2, weight_decay=1e-4)
    lin = fit_maxent(world.mdp, demos, l2=1e-2)
    evd_deep = world.evd(deep.r)
    evd_lin = world.evd(world.mdp.reward(lin.weights))
    evd_zero = world.evd(np.zeros(world.n_states))
    assert deep.curve[-1]["loglik"] > deep.curve[0]["loglik"]
    assert evd_deep < 0.5 * evd_lin and evd_deep < 0.3 * evd_zero
    assert deep.reward.kind == "tabular" and len(deep.reward.weights) == world.n_states
    # the trained network applies to a new map's features (transfer)
    other = world.new_map(99)
    r_new = deep.net.reward(other.features["bits"])
    assert r_new.shape == (other.n_states,)


def test_deep_with_state_action_features_and_horizon():
    mdp = random_mdp(S=8, A=3, K=4, discount=1.0)
    rng = np.random.default_rng(0)
    demos = sample(mdp, np.full((8, 3), 1 / 3), 10, 6, rng)
    res = fit_deep_maxent(mdp, demos, horizon=6, hidden=(8,), n_iter=20)
    assert not res.diagnostics["state_only"]
    assert res.r.shape == (8, 3) and len(res.reward.weights) == 24
    assert res.curve[-1]["loglik"] >= res.curve[0]["loglik"] - 1e-9


def test_bad_input():
    mdp = random_mdp()
    bad = Demonstrations([np.array([0, 99])], [np.array([0, 1])])
    with pytest.raises(Exception, match="state index outside"):
        fit_deep_maxent(mdp, bad, n_iter=1)
    good = Demonstrations([np.array([0, 1])], [np.array([0, 1])])
    with pytest.raises(Exception, match="n_iter"):
        fit_deep_maxent(mdp, good, n_iter=0)


@pytest.mark.parametrize("horizon", [None, 6])
def test_deep_on_masked_terminal_mdp_like_the_road_mdp(horizon):
    # the road MDP's shape: absorbing destination (terminal), masked actions, state-action features
    S, A, K = 9, 3, 4
    rng = np.random.default_rng(5)
    P = rng.random((S * A, S)) ** 4
    P /= P.sum(axis=1, keepdims=True)
    mask = rng.random((S, A)) < 0.7
    mask[:, 0] = True
    term = np.zeros(S, bool)
    term[-1] = True
    mdp = TabularMDP(sp.csr_matrix(P), A, rng.normal(size=(S, A, K)), np.full(S, 1 / S), [f"f{i}" for i in range(K)],
                     discount=0.9 if horizon is None else 1.0, terminal=term, action_mask=mask)
    pi = np.where(mask, 1.0, 0.0)
    pi /= pi.sum(axis=1, keepdims=True)
    demos = sample(mdp, pi, 20, 7, rng)
    res = fit_deep_maxent(mdp, demos, horizon=horizon, hidden=(8,), n_iter=40, lr=2e-2)
    assert res.curve[-1]["loglik"] > res.curve[0]["loglik"]
    probs = res.plan.pi if horizon is None else res.plan.pi[0]
    assert np.all(probs[~mask] == 0.0)


def test_lbfgs_optimizer_improves_the_regularised_objective():
    world = binaryworld(8, seed=2)
    demos = world.demonstrations(32, 8, seed=3)
    res = fit_deep_maxent(world.mdp, demos, hidden=(8,), n_iter=30, optimizer="lbfgs", weight_decay=1e-2)
    assert res.curve[-1]["loglik"] > res.curve[0]["loglik"]
    assert 1 <= len(res.curve) <= 40  # at most 1.25 * n_iter + 1 objective evaluations
    assert res.reward.provenance["settings"]["optimizer"] == "lbfgs"
    with pytest.raises(Exception, match="optimizer"):
        fit_deep_maxent(world.mdp, demos, n_iter=1, optimizer="sgd")
