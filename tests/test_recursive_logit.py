"""Exact MaxEnt as the recursive logit (drive_irl.mdp.recursive_logit) against soft value iteration."""

import itertools
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp

from drive_irl.evaluate.routes import (
    evaluate_routes,
    route_log_likelihood,
    routes_to_table,
    simulate_population,
)
from drive_irl.irl.routes import fit_routes, link_size_attribute, prepare_demos, route_objective
from drive_irl.mdp import recursive_logit as rl
from drive_irl.mdp.roads import grid_network, rhip_backward, road_network

ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / "scenarios" / "routes" / "tiny.net.xml"


def _population(net, n, seed):
    rng = np.random.default_rng(seed)
    w = rng.uniform(0.5, 2.0, size=len(net.feature_names))
    _o, _d, R = simulate_population(net, w, n, seed=seed, min_hops=3)
    return w, prepare_demos(net, routes_to_table(net, R))


def _perturbed_costs(which, grid_size, net_seed, seed):
    """A grid (or the tiny SUMO net), 15 demonstrations and turn costs near (not at) the population's."""
    net = grid_network(grid_size, seed=net_seed) if which == "grid" else road_network(TINY)
    w, demos = _population(net, 15, seed)
    c = net.turn_costs(w) * 0.8 + np.random.default_rng(seed + 1).uniform(0.0, 0.3, net.n_turns)
    return net, demos, c


@pytest.mark.parametrize("which", ["grid", "tiny"])
def test_objective_and_gradient_match_value_iteration_to_1e8(which):
    net, demos, c = _perturbed_costs(which, 4, 1, 3)
    l_lin, g_lin, conv = route_objective(net, demos, c, horizon=None, batch_size=4)
    l_vi, g_vi, conv_vi = route_objective(net, demos, c, horizon=None, batch_size=4, solver="value-iteration",
                                          tol=1e-14, max_iter=200_000)
    assert conv and conv_vi
    assert abs(l_lin - l_vi) < 1e-8
    np.testing.assert_allclose(g_lin, g_vi, atol=1e-8, rtol=0)
    assert np.abs(g_lin).max() > 1e-3  # a gradient that is not trivially zero


def test_log_partition_equals_converged_soft_values():
    net = grid_network(5, seed=2)
    c = net.turn_costs(np.random.default_rng(0).uniform(0.5, 2.0, len(net.feature_names)))
    dests = np.array([0, 11, 37, 60])
    V = rl.log_partition(net, c, dests, batch_size=3)
    back = rhip_backward(net, c, dests, horizon=None, tol=1e-13, max_iter=100_000)
    fin = np.isfinite(back.V_soft)
    np.testing.assert_array_equal(np.isfinite(V), fin)
    np.testing.assert_allclose(V[fin], back.V_soft[fin], atol=1e-9)
    assert (V[dests, np.arange(4)] == 0).all()


def test_level_scheduled_solves_match_the_matrix():
    net = grid_network(6, seed=0)
    c = net.turn_costs(np.ones(len(net.feature_names)))
    fac = rl.factorize(net, c)
    S = net.n_states
    A = sp.identity(S) - sp.csr_matrix((np.exp(-c), net.turn_to, net.out_ptr), shape=(S, S))
    B = np.random.default_rng(1).random((S, 7))
    np.testing.assert_allclose(A @ fac.lu.solve(B), B, atol=1e-12)
    np.testing.assert_allclose(A.T @ fac.lu.solve(B, trans="T"), B, atol=1e-12)


BACKENDS = ["levels", pytest.param("numba", marks=pytest.mark.skipif(not rl.HAVE_NUMBA, reason="numba not installed"))]


@pytest.mark.parametrize("backend", BACKENDS)
def test_block_solves_of_each_backend_match_the_matrix(backend):
    # 70 columns: two full compiled chunks of 32 and a partial one; unit columns (zero above the destination's
    # row, where the compiled forward substitution starts late) and dense columns
    net = grid_network(6, seed=0)
    c = net.turn_costs(np.ones(len(net.feature_names)))
    fac = rl.factorize(net, c, backend=backend)
    assert type(fac.lu).__name__ == ("_CompiledFactor" if backend == "numba" else "_Factor")
    S = net.n_states
    A = sp.identity(S) - sp.csr_matrix((np.exp(-c), net.turn_to, net.out_ptr), shape=(S, S))
    rng = np.random.default_rng(1)
    B = rng.random((S, 70))
    B[:, :40] = 0.0
    B[rng.choice(S, 40), np.arange(40)] = 1.0
    for trans, Am in (("N", A), ("T", A.T)):
        X = fac.lu.solve(B, trans=trans)
        np.testing.assert_allclose(Am @ X, B, atol=1e-12)
        np.testing.assert_allclose(fac.lu.solve(B[:, 5], trans=trans), X[:, 5], atol=1e-14)


def test_compiled_and_level_scheduled_gradients_agree():
    if not rl.HAVE_NUMBA:
        pytest.skip("numba not installed")
    net = grid_network(6, seed=3)
    w, demos = _population(net, 60, 2)
    c = net.turn_costs(w)
    dests, col = np.unique(demos.dest, return_inverse=True)
    res = {}
    for b in ("levels", "numba"):
        fac = rl.factorize(net, c, backend=b)
        res[b] = (rl.batch_gradient_terms(fac, dests, demos.origin, col),
                  rl.batch_gradient_terms(fac, dests, demos.origin, col, per_destination=True))
    (v1, D1), (_, P1) = res["levels"]
    (v2, D2), (_, P2) = res["numba"]
    assert len(dests) > 32 and abs(v1 - v2) < 1e-10
    np.testing.assert_allclose(D2, D1, atol=1e-11)
    np.testing.assert_allclose(P2, P1, atol=1e-11)  # per destination, in the caller's column order
    np.testing.assert_allclose(P1.sum(axis=1), D1, atol=1e-11)


def test_unknown_backend_is_refused():
    net = grid_network(3, seed=0)
    with pytest.raises(ValueError, match="backend"):
        rl.factorize(net, np.ones(net.n_turns), backend="cuda")


def test_divergent_path_sums_are_a_clear_error():
    net = grid_network(4, seed=1)
    c = np.full(net.n_turns, 0.05)  # exp(-0.05) ~ 0.95 per turn, three out-turns per junction: sums diverge
    with pytest.raises(rl.PathSumDivergence, match="diverge"):
        rl.log_partition(net, c, np.array([3]))
    # value iteration does not converge there either: the error is not an artefact of the solver
    assert not rhip_backward(net, c, np.array([3]), horizon=None, max_iter=300).converged


def test_fit_linear_equals_value_iteration_fit():
    net = grid_network(4, seed=1)
    _, demos = _population(net, 30, 5)
    a = fit_routes(net, demos, max_iter=15)
    b = fit_routes(net, demos, max_iter=15, solver="value-iteration", soft_max_iter=5000)
    assert a.diagnostics["solver"] == "linear"
    np.testing.assert_allclose(a.reward.weights, b.reward.weights, atol=1e-3)
    ll = route_log_likelihood(net, net.turn_costs(a.reward.weights), demos.routes)
    ll_vi = route_log_likelihood(net, net.turn_costs(a.reward.weights), demos.routes, solver="value-iteration")
    np.testing.assert_allclose(ll, ll_vi, atol=1e-5)
    assert np.mean(ll) == pytest.approx(-a.diagnostics["final_loss"], abs=1e-9)


def test_link_size_attribute_and_nested_fit():
    net = grid_network(4, seed=1)
    _, demos = _population(net, 20, 6)
    base = net.turn_costs(np.ones(len(net.feature_names)))
    ud, LS = link_size_attribute(net, base, demos.origin, demos.dest)
    # every trip enters its destination exactly once; flows are expected entries, so in [0, 1]-ish and >= 0
    np.testing.assert_allclose(LS[ud, np.arange(len(ud))], 1.0, atol=1e-9)
    assert (LS >= -1e-12).all()
    lin = fit_routes(net, demos, max_iter=20)
    ls = fit_routes(net, demos, max_iter=20, link_size=True)
    assert ls.reward.feature_names[-1] == "link_size" and ls.reward.mdp["link_size"]["base_weights"]
    # the link-size model nests the logit (weight 0): its training loss is no worse
    assert ls.diagnostics["final_loss"] <= lin.diagnostics["final_loss"] + 1e-6
    res = evaluate_routes(net, demos.routes, model=ls.reward)
    assert res["model"]["mean_log_likelihood"] == pytest.approx(-ls.diagnostics["final_loss"], abs=1e-6)
    assert res["model"]["log_likelihood_per_decision"] < 0


def test_destination_subsample_keeps_whole_destinations():
    from drive_irl.irl.routes import destination_subsample

    net = grid_network(5, seed=1)
    _, demos = _population(net, 80, 6)
    sub = destination_subsample(net, demos, 6)
    ud = np.unique(demos.dest)
    assert 0 < len(np.unique(sub.dest)) <= 7 and set(sub.dest) <= set(ud)
    # every trip to a kept destination is kept, and the turn counts are those of the kept routes
    assert len(sub) == int(np.isin(demos.dest, sub.dest).sum())
    full = prepare_demos(net, routes_to_table(net, sub.routes))
    np.testing.assert_array_equal(sub.turn_counts, full.turn_counts)


def test_warm_start_reaches_the_same_optimum(monkeypatch):
    import drive_irl.irl.routes as R

    net = grid_network(4, seed=1)
    _, demos = _population(net, 40, 6)
    monkeypatch.setattr(R, "WARM_START_DESTINATIONS", 6)
    seen = []
    inner = R.route_objective

    def counting(net_, demos_, costs, **kw):
        seen.append((len(demos_), costs.copy()))
        return inner(net_, demos_, costs, **kw)

    monkeypatch.setattr(R, "route_objective", counting)
    cold = fit_routes(net, demos, max_iter=100, tol=1e-10, warm_start=False)
    warm = fit_routes(net, demos, max_iter=100, tol=1e-10, warm_start=True)
    assert cold.diagnostics["warm_start"] is None
    ws = warm.diagnostics["warm_start"]
    assert ws["destinations"] <= 7 and ws["evaluations"] > 0
    assert warm.diagnostics["final_objective"] == pytest.approx(cold.diagnostics["final_objective"], abs=1e-7)
    np.testing.assert_allclose(warm.reward.weights, cold.reward.weights, atol=1e-3)
    # the memo: no solve is repeated at the same point (L-BFGS-B's first call and the final read use the cache)
    assert len(seen) > 10
    assert not any(a[0] == b[0] and np.array_equal(a[1], b[1]) for a, b in itertools.pairwise(seen))


def test_deep_fit_scales_a_divergent_start_up(monkeypatch):
    import drive_irl.irl.routes as R

    net = grid_network(4, seed=1)
    _, demos = _population(net, 10, 2)
    # a start 100x too cheap: exp(-cost) sums over the grid's cycles diverge
    monkeypatch.setattr(R, "_initial_weights", lambda n: 0.01 * np.ones(len(n.feature_names)))
    with pytest.raises(rl.PathSumDivergence):
        rl.log_partition(net, 0.01 * net.turn_costs(np.ones(len(net.feature_names))), np.array([3]))
    reward, curve, _model = R.fit_routes_deep(net, demos, epochs=2, hidden=4)
    assert np.isfinite(curve["loss"]).all() and reward.network["cost_scale"] > 0


def test_deep_fit_backs_off_a_learning_rate_that_leaves_the_finite_region():
    import drive_irl.irl.routes as R

    net = grid_network(4, seed=1)
    _, demos = _population(net, 10, 2)
    # without back-off lr = 1 fails: its steps overshoot (the former training, which accepted every step, stepped
    # out of the region of finite path sums here: PathSumDivergence at an epoch after the start)
    with pytest.raises(R.RouteFitError, match="no acceptable step"):
        R.fit_routes_deep(net, demos, epochs=30, hidden=4, lr=1.0, max_backoffs=0)
    reward, curve, _model = R.fit_routes_deep(net, demos, epochs=30, hidden=4, lr=1.0)
    d = reward.extra["diagnostics"]
    assert d["backoffs"] >= 1 and curve["lr"].min() < 1.0 and d["final_lr"] <= 1.0
    assert np.isfinite(curve["loss"]).all()
    # accepted steps never raise the loss by more than the 10% the guard allows
    assert (np.diff(curve["loss"]) <= R.DEEP_MAX_INCREASE * curve["loss"].to_numpy()[:-1] + 1e-12).all()
    # it converges: as low as a well-chosen learning rate gets in the same epochs
    _, good, _ = R.fit_routes_deep(net, demos, epochs=30, hidden=4, lr=0.1)
    assert curve["loss"].iloc[-1] < 0.5 * curve["loss"].iloc[0]
    assert curve["loss"].iloc[-1] <= 1.1 * good["loss"].min()


def test_deep_fit_can_start_from_the_linear_model():
    import drive_irl.irl.routes as R

    net = grid_network(4, seed=1)
    _, demos = _population(net, 10, 2)
    reward, curve, _model = R.fit_routes_deep(net, demos, epochs=3, hidden=8, init="linear")
    d = reward.extra["diagnostics"]
    assert d["init"] == "linear" and d["linear_evaluations"] > 0
    # the regression puts the network's start close to the linear optimum: its loss is near the linear loss,
    # far below the safe start's
    _, safe, _ = R.fit_routes_deep(net, demos, epochs=1, hidden=8)
    assert curve["loss"].iloc[0] < d["linear_final_loss"] + 0.1 < safe["loss"].iloc[0]
    with pytest.raises(R.RouteFitError, match="init"):
        R.fit_routes_deep(net, demos, init="ols")


@pytest.mark.parametrize("which", ["grid", "tiny"])
def test_iterative_backend_matches_the_lu(which):
    net, demos, c = _perturbed_costs(which, 9, 3, 5)
    l_lu, g_lu, _ = route_objective(net, demos, c, horizon=None, batch_size=4)
    l_it, g_it, _ = route_objective(net, demos, c, horizon=None, batch_size=4, solver="linear-iterative")
    assert abs(l_lu - l_it) < 1e-10 * max(1.0, abs(l_lu))
    np.testing.assert_allclose(g_it, g_lu, atol=1e-10, rtol=0)
    # every path sum to relative accuracy, the tiny ones far from the destination included (V = -log z)
    dests = np.unique(demos.dest)
    V_lu = rl.log_partition(net, c, dests)
    V_it = rl.log_partition(net, c, dests, rl=rl.factorize(net, c, backend="iterative"))
    fin = np.isfinite(V_lu)
    np.testing.assert_array_equal(np.isfinite(V_it), fin)
    np.testing.assert_allclose(V_it[fin], V_lu[fin], atol=1e-9, rtol=0)
    ll = route_log_likelihood(net, c, demos.routes)
    np.testing.assert_allclose(route_log_likelihood(net, c, demos.routes, solver="linear-iterative"), ll, atol=1e-9)


def test_iterative_backend_reports_divergent_path_sums():
    net = grid_network(6, seed=0)
    c = 0.01 * net.turn_costs(np.ones(len(net.feature_names)))
    with pytest.raises(rl.PathSumDivergence):
        rl.log_partition(net, c, np.array([3]))  # the LU's verdict
    with pytest.raises(rl.PathSumDivergence):
        rl.log_partition(net, c, np.array([3]), rl=rl.factorize(net, c, backend="iterative"))
