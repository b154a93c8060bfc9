"""Bayesian IRL: the Boltzmann model against a hand-computed posterior, gradients, samplers, summaries, bad input.

The hand-computable MDP (two states, two deterministic actions): action 0 goes to s0, action 1 goes to s1;
the reward is ``theta`` in s0 and 0 in s1 (one feature, ``[s == 0]``). Whatever the sign of ``theta``,
``V*(s0) - V*(s1) = theta``:

* theta > 0: always go to s0: V0 = theta / (1 - g), V1 = g theta / (1 - g), difference theta;
* theta < 0: always go to s1: V1 = 0, V0 = theta + g V1 = theta.

So in *both* states ``Q*(s, 0) - Q*(s, 1) = g (V0 - V1) = g theta`` and each "go to s0" decision has likelihood
``sigmoid(alpha g theta)``, each "go to s1" one ``sigmoid(-alpha g theta)``. With n0 and n1 such decisions the
posterior is ``prior(theta) sigmoid(alpha g theta)^n0 sigmoid(-alpha g theta)^n1``: one-dimensional quadrature.
"""

import json

import numpy as np
import pandas as pd
import pytest
import scipy.sparse as sp
from random_mdps import random_mdp
from scipy.special import expit, log_expit

from drive_irl.errors import DriveIRLError
from drive_irl.irl.bayesian import (
    AlphaPrior,
    BayesianError,
    BoltzmannModel,
    ChainResult,
    Prior,
    ess,
    fit_bayesian,
    map_estimate,
    parse_prior,
    policy_walk,
    rhat,
    soft_policy_iteration,
    summarize,
)
from drive_irl.irl.maxent import Demonstrations
from drive_irl.mdp.tabular import TabularMDP, soft_value_iteration, value_iteration
from drive_irl.reward import load_reward

G = 0.5  # discount of the hand-built MDP
N0, N1 = 7, 3  # decisions "go to s0" and "go to s1"


def two_state(discount=G):
    P = np.array([
        [1.0, 0.0],  # s0, a0 -> s0
        [0.0, 1.0],  # s0, a1 -> s1
        [1.0, 0.0],  # s1, a0 -> s0
        [0.0, 1.0],  # s1, a1 -> s1
    ])
    feats = np.array([[[1.0], [1.0]], [[0.0], [0.0]]])  # (S, A, K): reward theta in s0
    return TabularMDP(sp.csr_matrix(P), 2, feats, np.array([0.5, 0.5]), ["in_s0"], discount=discount)


def two_state_demos():
    # 7 "go to s0" and 3 "go to s1" decisions, spread over both states
    states = [np.array([0, 0, 1, 1, 0, 1, 0, 0, 1, 1])]
    actions = [np.array([0, 0, 0, 0, 0, 0, 0, 1, 1, 1])]
    return Demonstrations(states, actions)


def exact_loglik(theta, alpha):
    x = alpha * G * np.asarray(theta, dtype=float)
    return N0 * log_expit(x) + N1 * log_expit(-x)


def quad_posterior(logprior, lo, hi, alpha=2.0, n=200_001):
    th = np.linspace(lo, hi, n)
    lp = logprior(th) + exact_loglik(th, alpha)
    w = np.exp(lp - lp.max())
    w /= w.sum()
    cdf = np.cumsum(w)
    return th, w, float(th @ w), (float(np.interp(0.05, cdf, th)), float(np.interp(0.95, cdf, th)))


def random_setup(S=15, A=3, K=3, seed=0, n_demos=25, T=15, alpha=3.0):
    rng = np.random.default_rng(seed)
    P = rng.random((S * A, S)) ** 4
    P /= P.sum(axis=1, keepdims=True)
    f = rng.normal(size=(S, A, K))
    mdp = TabularMDP(sp.csr_matrix(P), A, f, np.ones(S) / S, [f"f{i}" for i in range(K)], discount=0.9)
    theta = rng.normal(size=K)
    _, Q = value_iteration(mdp, mdp.reward(theta))
    pi = np.exp(alpha * (Q - Q.max(axis=1, keepdims=True)))
    pi /= pi.sum(axis=1, keepdims=True)
    states, actions = [], []
    for _ in range(n_demos):
        s = int(rng.integers(S))
        ss, aa = [], []
        for _ in range(T):
            a = int(rng.choice(A, p=pi[s]))
            ss.append(s)
            aa.append(a)
            s = int(rng.choice(S, p=P[s * A + a]))
        states.append(ss)
        actions.append(aa)
    return mdp, Demonstrations(states, actions), theta


# ------------------------------------------------------------------------------------------ the model
def test_two_state_likelihood_matches_hand_computation():
    model = BoltzmannModel(two_state(), two_state_demos(), prior=Prior("uniform", low=-2, high=2), alpha=2.0)
    for theta in (-1.7, -0.3, 0.0, 0.4, 1.9):
        sol = model.solve(np.array([theta]))
        assert sol.Q[0, 0] - sol.Q[0, 1] == pytest.approx(G * theta, abs=1e-12)
        assert sol.Q[1, 0] - sol.Q[1, 1] == pytest.approx(G * theta, abs=1e-12)
        assert model.loglik(sol.Q, 2.0) == pytest.approx(exact_loglik(theta, 2.0), abs=1e-10)


@pytest.mark.parametrize("q", ["hard", "soft"])
@pytest.mark.parametrize("param", ["linear", "state"])
def test_q_star_and_analytic_gradient(param, q):
    mdp, demos, _ = random_setup(seed=1)
    model = BoltzmannModel(mdp, demos, prior=Prior(), parameterization=param, q=q)
    rng = np.random.default_rng(5)
    theta = rng.normal(size=model.K)
    sol = model.solve(theta)
    if q == "hard":
        _, Q_ref = value_iteration(mdp, model.reward(theta))
    else:
        Q_ref = soft_value_iteration(mdp, model.reward(theta), tol=1e-12).Q
    np.testing.assert_allclose(sol.Q, Q_ref, atol=1e-7)
    ll, g, g_alpha = model.loglik_grad(sol, 1.7)
    eps = 1e-6
    fd = np.empty(model.K)
    for k in range(model.K):
        e = np.zeros(model.K)
        e[k] = eps
        fd[k] = (model.loglik(model.solve(theta + e).Q, 1.7) - model.loglik(model.solve(theta - e).Q, 1.7)) / (2 * eps)
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-5)
    fa = (model.loglik(sol.Q, 1.7 + eps) - model.loglik(sol.Q, 1.7 - eps)) / (2 * eps)
    assert g_alpha == pytest.approx(fa, rel=1e-6)


def test_prior_densities_and_unconstrained_jacobian():
    for pr in (Prior("gaussian", loc=0.3, scale=2.0), Prior("laplace", loc=-1, scale=0.5),
               Prior("beta", a=2.0, b=3.0, low=-1, high=2), Prior("uniform", low=-1, high=3)):
        # the density integrates to 1 (1-D quadrature)
        lo, hi = pr.bounds if pr.bounded else (-30, 30)
        x = np.linspace(lo, hi, 400_001)[1:-1]
        dens = np.exp([pr.logpdf(np.array([v])) for v in x[::100]])
        assert np.trapezoid(dens, x[::100]) == pytest.approx(1.0, abs=2e-3), pr
        # u-space density = theta-space density * |dtheta/du| (the Jacobian the gradient samplers use)
        u = np.array([-1.3, 0.2, 2.1])
        lpu, gu, dth = pr.logpdf_u(u)
        th = pr.to_theta(u)
        assert lpu == pytest.approx(pr.logpdf(th) + np.sum(np.log(dth)), rel=1e-9)
        eps = 1e-6
        fd = [(pr.logpdf_u(u + eps * e)[0] - pr.logpdf_u(u - eps * e)[0]) / (2 * eps) for e in np.eye(3)]
        np.testing.assert_allclose(gu, fd, rtol=1e-5, atol=1e-6)
        np.testing.assert_allclose(pr.to_u(th), u, rtol=1e-9)
    assert Prior("uniform").logpdf(np.array([1.5])) == -np.inf


def test_parse_prior_strings():
    assert parse_prior("gaussian:0,2") == Prior("gaussian", loc=0, scale=2)
    assert parse_prior("laplace") == Prior("laplace")
    assert parse_prior("beta:0.5,0.5,-2,2") == Prior("beta", a=0.5, b=0.5, low=-2, high=2)
    assert parse_prior("uniform:-3,3") == Prior("uniform", low=-3, high=3)
    for bad, msg in [("cauchy", "unknown kind"), ("gaussian:0", "expected parameters"), ("gaussian:0,-1", "scale"),
                     ("uniform:2,1", "low < high"), ("beta:0,1", "a, b must be > 0"), ("gaussian:a,b", "numbers")]:
        with pytest.raises(BayesianError, match=msg):
            parse_prior(bad)


# ------------------------------------------------------------------------------------------ samplers
def test_policywalk_samples_the_hand_computed_grid_posterior():
    """PolicyWalk's chain lives on the grid: its target is the posterior restricted to the grid points."""
    mdp, demos = two_state(), two_state_demos()
    prior = Prior("uniform", low=-2, high=2)
    model = BoltzmannModel(mdp, demos, prior=prior, alpha=2.0)
    delta = 0.2
    grid = -2 + delta * (np.arange(20) + 0.5)  # cell centres
    w = np.exp(exact_loglik(grid, 2.0))
    w /= w.sum()
    exact_mean = float(grid @ w)
    exact_sd = float(np.sqrt(((grid - exact_mean) ** 2) @ w))
    res = policy_walk(model, n_samples=6000, n_warmup=200, delta=delta, theta0=np.array([-1.0]),
                      rng=np.random.default_rng(0))
    draws = res.theta[:, 0]
    assert np.all(np.isin(np.round(draws, 9), np.round(grid, 9)))  # never leaves the grid or the box
    se = exact_sd / np.sqrt(ess(draws[None, :]))
    assert abs(draws.mean() - exact_mean) < 4 * se
    # visit frequencies match the exact grid posterior
    freq = np.array([np.mean(np.isclose(draws, g)) for g in grid])
    assert np.abs(freq - w).max() < 0.05
    # an optimal-policy change was handled by policy iteration: theta crosses 0 both ways
    assert (draws < 0).any() and (draws > 0).any()


@pytest.mark.parametrize("sampler", ["hmc", "mala"])
def test_gradient_sampler_matches_hand_computed_posterior(sampler):
    mdp, demos = two_state(), two_state_demos()
    prior = Prior("uniform", low=-2, high=2)
    _, _, mean, (q05, q95) = quad_posterior(lambda t: np.zeros_like(t), -2, 2)
    res = fit_bayesian(mdp, demos, prior=prior, chains=2, samples=600, warmup=200, alpha=2.0, sampler=sampler,
                       seed=1, n_leapfrog=4)
    s = res.summary["weights"]["in_s0"]
    se = s["sd"] / np.sqrt(s["ess_bulk"])
    assert abs(s["mean"] - mean) < 4 * se
    assert s["lo"] == pytest.approx(q05, abs=0.15) and s["hi"] == pytest.approx(q95, abs=0.15)
    assert s["rhat"] < 1.05
    # MAP of a uniform prior: the maximum-likelihood theta, g theta alpha = logit(7/10) (inside the box)
    assert res.map_weights[0] == pytest.approx(np.log(7 / 3) / (2.0 * G), abs=1e-3)
    # posterior predictive P(go to s0) = E[sigmoid(alpha g theta)]
    th, w, _, _ = quad_posterior(lambda t: np.zeros_like(t), -2, 2)
    p_exact = float(expit(2.0 * G * th) @ w)
    assert res.predictive[0, 0] == pytest.approx(p_exact, abs=0.02)
    assert res.predictive[1, 0] == pytest.approx(p_exact, abs=0.02)


@pytest.mark.slow  # about 13 s idle; the 1-D quadrature checks of each sampler above stay in the fast suite
def test_inferred_alpha_matches_two_dimensional_quadrature():
    """(theta, alpha) jointly: gaussian prior on theta, log-normal on alpha, both against 2-D quadrature."""
    mdp, demos = two_state(), two_state_demos()
    ap = AlphaPrior(mu=0.5, sigma=0.5)
    th = np.linspace(-6, 6, 801)
    la = np.linspace(-2.5, 3.5, 801)
    T, L = np.meshgrid(th, la, indexing="ij")
    lp = -0.5 * T**2 - 0.5 * ((L - ap.mu) / ap.sigma) ** 2 + exact_loglik(T, np.exp(L))  # density in (theta, log alpha)
    w = np.exp(lp - lp.max())
    w /= w.sum()
    mean_theta, mean_alpha = float((T * w).sum()), float((np.exp(L) * w).sum())
    res = fit_bayesian(mdp, demos, prior="gaussian:0,1", alpha_prior=ap, chains=2, samples=800, warmup=200,
                       sampler="hmc", n_leapfrog=6, seed=3)
    s, a = res.summary["weights"]["in_s0"], res.summary["alpha"]
    assert abs(s["mean"] - mean_theta) < 4 * s["sd"] / np.sqrt(s["ess_bulk"])
    assert abs(a["mean"] - mean_alpha) < 4 * a["sd"] / np.sqrt(a["ess_bulk"])
    pw = fit_bayesian(mdp, demos, prior="gaussian:0,1", alpha_prior=ap, chains=2, samples=2500, warmup=300,
                      sampler="policywalk", delta=0.1, seed=3)
    s2 = pw.summary["weights"]["in_s0"]
    # the grid changes the target only slightly at delta = 0.1: same posterior mean within MC error + 0.03
    assert abs(s2["mean"] - mean_theta) < 4 * s2["sd"] / np.sqrt(s2["ess_bulk"]) + 0.03


def test_policywalk_and_hmc_agree_on_a_random_mdp():
    mdp, demos, theta = random_setup(S=12, K=2, seed=2, n_demos=15, T=10)
    kw = dict(prior="gaussian:0,1", chains=2, alpha=3.0, seed=4)
    a = fit_bayesian(mdp, demos, sampler="hmc", samples=300, warmup=150, n_leapfrog=5, **kw)
    b = fit_bayesian(mdp, demos, sampler="policywalk", samples=3000, warmup=500, **kw)
    for name in mdp.feature_names:
        sa, sb = a.summary["weights"][name], b.summary["weights"][name]
        se = np.hypot(sa["sd"] / np.sqrt(sa["ess_bulk"]), sb["sd"] / np.sqrt(sb["ess_bulk"]))
        assert abs(sa["mean"] - sb["mean"]) < 4 * se + 0.1 * sa["sd"], name
    # the gradient sampler needs far fewer MDP solves per effective sample
    per_a = a.summary["mdp_solves"] / a.summary["min_ess"]
    per_b = b.summary["mdp_solves"] / b.summary["min_ess"]
    assert per_a < per_b


# ------------------------------------------------------------------------------------------ diagnostics
def test_ess_and_rhat_on_known_chains():
    rng = np.random.default_rng(0)
    iid = rng.normal(size=(4, 2000))
    assert ess(iid) == pytest.approx(8000, rel=0.1)
    assert rhat(iid) < 1.01
    rho = 0.9
    x = np.zeros((4, 4000))
    for t in range(1, 4000):
        x[:, t] = rho * x[:, t - 1] + rng.normal(size=4) * np.sqrt(1 - rho**2)
    assert ess(x) == pytest.approx(16000 * (1 - rho) / (1 + rho), rel=0.25)
    shifted = iid + np.array([0.0, 0.0, 0.0, 1.5])[:, None]
    assert rhat(shifted) > 1.1
    assert np.isnan(rhat(iid[:1]))  # R-hat needs >= 2 chains


def _chain(theta, ok=True):
    n = len(theta)
    return ChainResult(theta[:, None], np.ones(n), np.zeros(n) if ok else np.full(n, np.nan), np.zeros(n),
                       np.ones(n, dtype=bool), np.zeros(n, dtype=bool), np.zeros((2, 2)), 0, 0, 0.0)


def test_diverged_chain_is_reported_and_not_averaged_in():
    rng = np.random.default_rng(1)
    good = [_chain(rng.normal(size=500)) for _ in range(2)]
    bad = _chain(np.full(500, 50.0), ok=False)
    s = summarize(good + [bad], ["w"], alpha_inferred=False)
    assert s["chains_used"] == 2 and s["excluded"] == [{"chain": 2, "reason": "non-finite draws"}]
    assert abs(s["weights"]["w"]["mean"]) < 0.2  # the chain at 50 is not in the mean
    stuck = _chain(np.zeros(500))
    stuck.accepted[:] = False
    assert "stuck" in stuck.problem()
    div = _chain(rng.normal(size=500))
    div.divergent[:300] = True
    assert "divergent" in div.problem()


# ------------------------------------------------------------------------------------------ outputs
def test_samples_parquet_and_reward_json(tmp_path):
    mdp, demos, _ = random_setup(S=8, K=2, seed=3, n_demos=5, T=8)
    res = fit_bayesian(mdp, demos, prior="laplace:0,1", chains=2, samples=60, warmup=30, sampler="mala", seed=0)
    assert list(res.samples.columns[:2]) == ["chain", "draw"]
    assert len(res.samples) == 120 and {"f0", "f1", "alpha", "log_posterior", "divergent"} <= set(res.samples.columns)
    rpath, spath = res.save(tmp_path)
    back = pd.read_parquet(spath)
    pd.testing.assert_frame_equal(back, res.samples)
    r = load_reward(rpath)
    assert r.posterior["weights"]["f0"]["mean"] == pytest.approx(res.reward.weights[0])
    assert set(r.posterior["weights"]["f1"]) >= {"mean", "sd", "lo", "hi", "map", "ess_bulk", "rhat"}
    assert r.provenance["method"] == "bayesian" and r.extra["samples"] == spath.name
    json.dumps(r.posterior)  # JSON-clean
    np.testing.assert_allclose(res.predictive.sum(axis=1), 1.0)


def test_map_estimate_on_two_state():
    model = BoltzmannModel(two_state(), two_state_demos(), prior=Prior("gaussian", scale=1.0), alpha=2.0)
    th, _, lp = map_estimate(model, [(np.array([-1.0]), None)])
    # stationary point of -theta^2/2 + loglik: -theta + alpha g (7 sigmoid(-x) - 3 sigmoid(x)) = 0, x = alpha g theta
    x = 2.0 * G * th[0]
    assert -th[0] + 2.0 * G * (N0 * expit(-x) - N1 * expit(x)) == pytest.approx(0.0, abs=1e-4)


# ------------------------------------------------------------------------------------------ bad input
def test_trajectory_length_sets_the_leapfrog_count_and_samples_the_same_posterior():
    mdp, demos = two_state(), two_state_demos()
    prior = Prior("uniform", low=-2, high=2)
    _, _, mean, (q05, q95) = quad_posterior(lambda t: np.zeros_like(t), -2, 2)
    res = fit_bayesian(mdp, demos, prior=prior, chains=2, samples=500, warmup=200, alpha=2.0, seed=3,
                       trajectory_length=1.5, target_accept=0.9)
    for info in res.summary["chain_info"]:
        assert info["n_leapfrog"] == int(np.ceil(1.5 / info["step_size"]))
        assert info["trajectory_length"] == 1.5
    s = res.summary["weights"]["in_s0"]
    assert abs(s["mean"] - mean) < 4 * s["sd"] / np.sqrt(s["ess_bulk"])
    assert s["lo"] == pytest.approx(q05, abs=0.15) and s["hi"] == pytest.approx(q95, abs=0.15)
    assert res.reward.provenance["settings"]["trajectory_length"] == 1.5


def test_bad_settings_refused_before_sampling():
    mdp, demos = two_state(), two_state_demos()
    calls = []
    prog = calls.append
    cases = [
        (dict(alpha=0.0), "alpha .* must be a finite number > 0"),
        (dict(alpha=-1.0), "alpha"),
        (dict(chains=1), "R-hat needs at least 2 chains"),
        (dict(prior="uniform:-1,1", theta0=np.array([1.5])), r"theta0\[0\] \(in_s0\) = 1.5 lies outside the support"),
        (dict(theta0=np.array([0.0, 1.0])), "theta0 has shape"),
        (dict(theta0=np.zeros((3, 1)), chains=2), "theta0 has shape"),
        (dict(alpha0=0.0), "alpha0 must be one number > 0"),
        (dict(alpha0=[1.0, 2.0, 3.0], chains=2), "alpha0 must be one number > 0 or 2 of them"),
        (dict(prior="wishart"), "unknown kind"),
        (dict(sampler="gibbs"), "sampler 'gibbs'"),
        (dict(samples=0), "samples must be an integer >= 1"),
        (dict(delta=-0.1, sampler="policywalk"), "delta"),
        (dict(interval=1.2), "interval"),
        (dict(parameterization="deep"), "parameterization"),
        (dict(q="soft", sampler="policywalk"), "PolicyWalk needs the hard optimal Q"),
        (dict(q="medium"), "q 'medium'"),
        (dict(trajectory_length=0.0), "trajectory_length must be > 0"),
        (dict(trajectory_length=2.0, sampler="policywalk"), "trajectory_length is an HMC setting"),
        (dict(target_accept=1.0), r"target_accept must lie in \(0, 1\)"),
    ]
    for kw, msg in cases:
        with pytest.raises(BayesianError, match=msg):
            fit_bayesian(mdp, demos, progress=prog, **kw)
    assert calls == []  # nothing sampled
    with pytest.raises(BayesianError, match="discounted"):
        fit_bayesian(two_state(discount=1.0), demos)
    with pytest.raises(BayesianError, match="no decision"):
        fit_bayesian(mdp, Demonstrations([np.array([0, 1])], [np.array([-1, -1])]))
    with pytest.raises(DriveIRLError, match="state index outside"):
        fit_bayesian(mdp, Demonstrations([np.array([0, 5])], [np.array([0, 0])]))
    assert issubclass(BayesianError, DriveIRLError)


def test_per_chain_starts_are_used():
    starts = np.array([[-2.0], [2.0]])
    res = fit_bayesian(two_state(), two_state_demos(), chains=2, samples=1, warmup=0, alpha0=[0.5, 3.0],
                       theta0=starts, sampler="policywalk", delta=0.5, compute_map=False, seed=0)
    # one PolicyWalk step from each start can move at most one grid step (delta) in theta
    first = res.samples.groupby("chain")["in_s0"].first().to_numpy()
    assert np.all(np.abs(first - starts[:, 0]) <= 0.5 + 1e-12)
    assert first[0] < 0 < first[1]


def test_soft_policy_iteration_matches_soft_value_iteration():
    base = random_mdp(S=9, A=3, K=2, seed=3, terminal=True)
    mask = np.ones((9, 3), bool)
    mask[2, 1] = mask[5, 0] = False
    mdp = TabularMDP(base.P, 3, base.features, base.p0, base.feature_names, discount=0.9, terminal=base.terminal,
                     action_mask=mask)
    r = mdp.reward(np.array([1.5, -0.7]))
    ref = soft_value_iteration(mdp, r, tol=1e-13)
    for V0 in (None, ref.V + 0.3):
        pi, V, Q = soft_policy_iteration(mdp, r, V0=V0, tol=1e-11)
        np.testing.assert_allclose(V, ref.V, atol=1e-9)
        np.testing.assert_allclose(pi, ref.pi, atol=1e-9)
        assert np.all(np.isneginf(Q[~mask])) and np.allclose(Q[mask], ref.Q[mask], atol=1e-9)
        assert V[-1] == 0.0  # terminal


def test_one_chain_allowed_without_rhat():
    res = fit_bayesian(two_state(), two_state_demos(), chains=1, samples=50, warmup=20, require_rhat=False,
                       alpha=1.0, sampler="mala", seed=0)
    assert res.summary["weights"]["in_s0"]["rhat"] is None


def test_progress_reports_per_chain():
    seen = []
    fit_bayesian(two_state(), two_state_demos(), chains=2, samples=40, warmup=10, alpha=1.0, sampler="policywalk",
                 delta=0.2, progress=seen.append, seed=0)
    assert {e["chain"] for e in seen} == {0, 1}
    assert max(e["draw"] for e in seen if e["chain"] == 1) == 50


def test_highway_demonstrations_pair_with_the_experts_states():
    """The calibration on highway-env experts needs every recorded decision at the state the expert acted in.

    ``ExpertPolicy`` encodes the live observation (``Discretisation.encode_row``); the demonstrations encode the
    recorded table (``to_demonstrations`` -> ``encode_table``). Rows as ``observe`` returns them -- missing
    leaders and side lanes (NaN), lanes at the road's edges, a crash that ends the episode -- must give the
    same state index and the recorded action, and the crashed row no decision.
    """
    from drive_irl.mdp.driving import Discretisation, to_demonstrations
    from drive_irl.schema import ACTIONS
    from drive_irl.sources.highway import rollout_table

    disc = Discretisation(side_lanes=True)
    rng = np.random.default_rng(3)
    rows, live = [], []
    for ep in range(4):
        n = 12
        for k in range(n + 1):
            lane = int(rng.integers(0, 3))
            gaps = {c: (np.nan if rng.random() < 0.3 else float(rng.uniform(0, 80)))
                    for c in ("left_lead_gap", "left_follow_gap", "right_lead_gap", "right_follow_gap")}
            if lane == 2:
                gaps["left_lead_gap"] = gaps["left_follow_gap"] = np.nan  # no lane to the left
            if lane == 0:
                gaps["right_lead_gap"] = gaps["right_follow_gap"] = np.nan
            crashed = ep == 1 and k == 7
            row = {"x": 10.0 * k, "y": 4.0 * lane, "speed": float(rng.uniform(12, 37)), "heading": 0.0,
                   "lane": lane, "lanes": 3, "gap": np.nan if rng.random() < 0.3 else float(rng.uniform(0, 120)),
                   "leader_speed": 25.0, "crashed": crashed, **gaps}
            last = k == n or crashed
            a = None if last else int(rng.integers(0, len(ACTIONS)))
            if a is not None:
                live.append((disc.encode_row(row), a))  # what the expert saw and chose
            rows.append({**row, "episode": ep, "vehicle": "ego", "t": float(k), "style": "x",
                         "action": None if a is None else ACTIONS[a]})
            if last:
                break
    demos = to_demonstrations(rollout_table(rows), disc)
    recorded = [(int(s), int(a)) for ss, aa in zip(demos.states, demos.actions) for s, a in zip(ss, aa) if a >= 0]
    assert recorded == live
    assert demos.states[1][-1] == disc.crashed and demos.actions[1][-1] == -1
    assert sum(len(s) for s in demos.states) == len(rows)
