"""Route IRL on road networks: analytic checks of the batched passes, the fit, prediction, CLI, resume, Dask."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.evaluate.routes import (
    baseline_costs,
    destination_posterior,
    most_likely_routes,
    next_turn_probabilities,
    predict_table,
    route_log_likelihood,
    route_metrics,
    routes_to_table,
    sample_routes,
    simulate_population,
)
from drive_irl.features.roads import NetworkError
from drive_irl.irl.routes import fit_routes, fit_routes_deep, prepare_demos, route_objective
from drive_irl.mdp.roads import (
    RoadNetwork,
    RouteError,
    grid_network,
    rhip_backward,
    rhip_forward,
    road_network,
    to_tabular,
)
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.reward import FeatureSpec, load_reward
from drive_irl.route_table import coerce_routes, read_routes, write_routes

ROOT = Path(__file__).resolve().parents[1]
TINY = ROOT / "scenarios" / "routes" / "tiny.net.xml"


def dag():
    """Six edges, turns (row = from -> to):
    0 -> 1, 0 -> 2      two ways out of the origin
    1 -> 3, 1 -> 4      edge 1 can go straight to the destination 3 or detour via 4
    2 -> 3, 2 -> 4
    4 -> 3
    3 -> 5              beyond the destination (never used: 3 absorbs)
    """
    pairs = [(0, 1), (0, 2), (1, 3), (1, 4), (2, 3), (2, 4), (4, 3), (3, 5)]
    rng = np.random.default_rng(3)
    X = rng.uniform(0.2, 1.5, size=(len(pairs), 2))
    f, t = np.array(pairs).T
    specs = [FeatureSpec("a", "u"), FeatureSpec("b", "u")]
    return RoadNetwork([f"e{i}" for i in range(6)], f, t, X, specs, 0, np.zeros((6, 0)), np.full(6, 100.0),
                       np.full(6, 10.0))


def all_paths(net, o, d):
    succ = {}
    for a, b in zip(net.turn_from, net.turn_to):
        succ.setdefault(int(a), []).append(int(b))
    out = []

    def rec(p):
        if p[-1] == d:
            out.append(p)
            return
        for b in succ.get(p[-1], []):
            rec(p + [b])
    rec([o])
    return out


def test_maxent_forward_matches_path_enumeration():
    net = dag()
    c = net.turn_costs(np.array([1.0, 0.7]))
    back = rhip_backward(net, c, np.array([3]), horizon=None)
    assert back.converged
    p0 = np.zeros((6, 1))
    p0[0, 0] = 1.0
    D = rhip_forward(net, c, back, p0)
    paths = all_paths(net, 0, 3)
    costs = np.array([c[net.turn_index(p[:-1], p[1:])].sum() for p in paths])
    prob = np.exp(-costs) / np.exp(-costs).sum()
    D_ref = np.zeros(net.n_turns)
    for p, pr in zip(paths, prob):
        D_ref[net.turn_index(p[:-1], p[1:])] += pr
    np.testing.assert_allclose(D, D_ref, atol=1e-10)
    # V_soft(origin) is -log Z: the MaxEnt log-likelihood of each path is -cost + V
    np.testing.assert_allclose(back.V_soft[0, 0], -np.log(np.exp(-costs).sum()), atol=1e-10)
    ll = route_log_likelihood(net, c, [np.array(p) for p in paths])
    np.testing.assert_allclose(np.exp(ll), prob, atol=1e-10)


def test_rhip_horizon_one_is_soft_first_step_then_shortest_path():
    net = dag()
    c = net.turn_costs(np.array([1.0, 0.7]))
    back = rhip_backward(net, c, np.array([3]), horizon=1)
    p0 = np.zeros((6, 1))
    p0[0, 0] = 1.0
    D = rhip_forward(net, c, back, p0)
    V0 = back.V_det[:, 0]
    first = [net.turn_index([0], [b])[0] for b in (1, 2)]
    q = np.array([c[t] + V0[b] for t, b in zip(first, (1, 2))])
    pfirst = np.exp(-q) / np.exp(-q).sum()
    D_ref = np.zeros(net.n_turns)
    for t, b, pr in zip(first, (1, 2), pfirst):
        D_ref[t] += pr
        s = b
        while s != 3:  # shortest path from b
            nxt = int(back.succ[s, 0])
            D_ref[net.turn_index([s], [nxt])[0]] += pr
            s = nxt
    np.testing.assert_allclose(D, D_ref, atol=1e-12)
    # H = 0: all mass on the shortest path; total visits = its number of turns
    b0 = rhip_backward(net, c, np.array([3]), horizon=0)
    D0 = rhip_forward(net, c, b0, p0)
    assert set(np.unique(D0)) <= {0.0, 1.0}
    assert D0.sum() == len(most_likely_routes(net, c, [0], [3])[0]) - 1


def test_batched_soft_values_match_tabular_mdp():
    net = road_network(TINY)
    rng = np.random.default_rng(0)
    w = rng.uniform(0.5, 3.0, size=len(net.feature_names))
    c = net.turn_costs(w)
    dests = np.array([0, 7, 13])
    back = rhip_backward(net, c, dests, horizon=None, tol=1e-11)
    assert back.converged
    for m, d in enumerate(dests):
        mdp, r, _ = to_tabular(net, c, int(d))
        V0 = -np.where(np.isfinite(back.V_det[:, m]), back.V_det[:, m], 1e3)
        plan = soft_value_iteration(mdp, r, V0=V0, tol=1e-11, max_iter=20000)
        fin = np.isfinite(back.V_soft[:, m])
        np.testing.assert_allclose(-plan.V[fin], back.V_soft[fin, m], atol=1e-6)


@pytest.mark.parametrize("horizon", [None, 3])
def test_objective_gradient_matches_finite_differences(horizon):
    net = grid_network(4, seed=1)
    rng = np.random.default_rng(1)
    w = rng.uniform(1.0, 4.0, size=len(net.feature_names))
    o, d, R = simulate_population(net, w, 12, seed=2, min_hops=3)
    demos = prepare_demos(net, routes_to_table(net, R))
    c = net.turn_costs(w) + rng.uniform(0.0, 0.5, net.n_turns)
    loss, g, conv = route_objective(net, demos, c, horizon=horizon, batch_size=5)
    assert conv and loss >= 0
    for t in rng.choice(net.n_turns, 6, replace=False):
        e = np.zeros(net.n_turns)
        e[t] = 1e-5
        lp = route_objective(net, demos, c + e, horizon=horizon)[0]
        lm = route_objective(net, demos, c - e, horizon=horizon)[0]
        assert (lp - lm) / 2e-5 == pytest.approx(g[t], abs=1e-5)


@pytest.fixture(scope="module")
def population():
    net = grid_network(6, seed=0)
    w = np.zeros(len(net.feature_names))
    for k, v in {"free_flow_time": 12.0, "length_residential": 8.0, "turn_left": 1.5, "traffic_light": 1.0}.items():
        w[net.feature_names.index(k)] = v
    o, d, R = simulate_population(net, w, 240, seed=0, min_hops=4)
    return net, w, o, d, R


def test_fit_recovers_preferences_and_beats_fastest(population):
    net, w, o, d, R = population
    train = routes_to_table(net, R[:160])
    fit = fit_routes(net, train, horizon=None, max_iter=25)
    curve = fit.curve["loss"].to_numpy()
    assert curve[-1] < curve[0]
    wd = fit.reward.weight_dict()
    assert wd["turn_left"] > 0.5 and wd["length_residential"] > 2.0
    c = net.turn_costs(fit.reward.weights)
    m = route_metrics(net, R[160:], most_likely_routes(net, c, o[160:], d[160:]))
    fast = route_metrics(net, R[160:], most_likely_routes(net, baseline_costs(net, "fastest"), o[160:], d[160:]))
    assert m["mean_iou"] > fast["mean_iou"] + 0.05
    # the learned model's held-out likelihood is close to the true model's
    ll = route_log_likelihood(net, c, R[160:]).mean()
    ll_true = route_log_likelihood(net, net.turn_costs(w), R[160:]).mean()
    assert ll > ll_true - 0.3
    # RHIP with a finite horizon learns similar costs
    fit_h = fit_routes(net, train, horizon=5, max_iter=25)
    assert np.corrcoef(net.turn_costs(fit_h.reward.weights), c)[0, 1] > 0.95


def test_sampling_frequencies_match_forward_visits():
    net = dag()
    c = net.turn_costs(np.array([1.0, 0.7]))
    S = sample_routes(net, c, np.array([0]), np.array([3]), n=4000, seed=0)[0]
    freq = np.zeros(net.n_turns)
    for r in S:
        freq[net.turn_index(r[:-1], r[1:])] += 1
    back = rhip_backward(net, c, np.array([3]), horizon=None)
    p0 = np.zeros((6, 1))
    p0[0, 0] = 1
    np.testing.assert_allclose(freq / len(S), rhip_forward(net, c, back, p0), atol=0.03)


def test_destination_posterior_and_next_turn():
    net = grid_network(5, seed=0)
    c = net.turn_costs(np.r_[np.zeros(1), 10.0, np.zeros(len(net.feature_names) - 2)])
    o, d = 0, 60
    route = most_likely_routes(net, c, [o], [d])[0]
    cands = np.array([d, 5, 17, 33, 70])
    post = destination_posterior(net, c, route[: len(route) // 2 + 1], cands)
    assert post.sum() == pytest.approx(1.0) and np.argmax(post) == 0
    p = next_turn_probabilities(net, c, int(route[1]), np.array([d]))
    assert p.sum() == pytest.approx(1.0) and p.idxmax() == net.edge_ids[route[2]]
    p_mix = next_turn_probabilities(net, c, int(route[1]), cands, weights=post)
    assert p_mix.sum() == pytest.approx(1.0)


def test_gap_and_bad_trips_reported(population, tmp_path):
    net, w, o, d, R = population
    bad = coerce_routes(pd.DataFrame({"id": ["ok", "gap"], "edges": [" ".join(net.edge_ids[k] for k in R[0]),
                                                                    f"{net.edge_ids[0]} {net.edge_ids[50]}"]}))
    with pytest.raises(RouteError, match=rf"vehicle 'gap'.*{net.edge_ids[0]!r} is not connected to edge {net.edge_ids[50]!r}"):
        prepare_demos(net, bad)
    trips = coerce_routes(pd.DataFrame({"id": ["a", "b", "c"], "from": [net.edge_ids[o[0]], "nope", net.edge_ids[o[1]]],
                                        "to": [net.edge_ids[d[0]], net.edge_ids[d[0]], net.edge_ids[d[1]]]}))
    routes, errors = predict_table(net, net.turn_costs(w), trips)
    assert routes["id"].tolist() == ["a", "c"]
    assert errors["id"].tolist() == ["b"] and "origin edge 'nope'" in errors["error"].iloc[0]


def test_unreachable_destination_is_an_error_row():
    net = dag()
    trips = coerce_routes(pd.DataFrame({"id": ["x", "y"], "from": ["e3", "e0"], "to": ["e0", "e3"]}))
    routes, errors = predict_table(net, net.turn_costs(np.ones(2)), trips)
    assert routes["id"].tolist() == ["y"] and "not reachable" in errors["error"].iloc[0]


def test_unreadable_network_names_file_and_line(tmp_path):
    p = tmp_path / "broken.net.xml"
    p.write_text('<net>\n<edge id="a">\n</net>\n')
    with pytest.raises(NetworkError, match=r"broken.net.xml: line 3"):
        road_network(p)


def test_user_edge_columns(tmp_path):
    net0 = road_network(TINY)
    p = tmp_path / "extra.csv"
    p.write_text("id,toll\n" + net0.edge_ids[0] + ",2.5\n")
    net = road_network(TINY, edge_csv=p)
    k = net.feature_names.index("toll")
    assert net.edge_features[0, k] == 2.5 and net.edge_features[1:, k].sum() == 0
    p.write_text("id,toll\n" + net0.edge_ids[0] + ",-1\n")
    with pytest.raises(NetworkError, match="row 2 column 'toll'"):
        road_network(TINY, edge_csv=p)


def test_deep_variant_lowers_loss(population):
    net, w, o, d, R = population
    _, curve, _ = fit_routes_deep(net, routes_to_table(net, R[:40]), horizon=4, epochs=6, hidden=8)
    assert curve["loss"].iloc[-1] < curve["loss"].iloc[0]


def test_edge_costs_for_export():
    net = road_network(TINY)
    w = np.zeros(len(net.feature_names))
    w[net.feature_names.index("length")] = 2.0
    ec = net.edge_costs(w)
    assert ec.index[0] == net.edge_ids[0] and ec.iloc[0] == pytest.approx(2.0 * net.length[0] / 1000)


# --------------------------------------------------------------------------------------------------- CLI


@pytest.fixture(scope="module")
def cli_files(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("routes_cli")
    net = road_network(TINY)
    w = np.zeros(len(net.feature_names))
    w[net.feature_names.index("free_flow_time")] = 15.0
    w[net.feature_names.index("turn_left")] = 1.0
    o, d, R = simulate_population(net, w, 60, seed=0, min_hops=2)
    ids = [f"v{i}" for i in range(60)]
    write_routes(routes_to_table(net, R[:40], ids[:40]), tmp / "train.rou.xml")
    write_routes(routes_to_table(net, R[40:], ids[40:], [str(i) for i in range(20)]), tmp / "test.rou.xml")
    trips = pd.DataFrame({"id": ids[40:] + ["bad"], "from": [net.edge_ids[k] for k in o[40:]] + ["nope"],
                          "to": [net.edge_ids[k] for k in d[40:]] + [net.edge_ids[0]],
                          "depart": [str(i) for i in range(20)] + ["99"]})
    trips.to_csv(tmp / "trips.csv", index=False)
    assert main(["routes", "fit", "--net", str(TINY), "--routes", str(tmp / "train.rou.xml"), "--out",
                 str(tmp / "model.json"), "--horizon", "5", "--max-iter", "15", "--quiet"]) == 0
    return tmp


def test_cli_fit_predict_evaluate(cli_files, capsys):
    tmp = cli_files
    model = load_reward(tmp / "model.json")
    assert model.kind == "route" and model.mdp["horizon"] == 5
    out = tmp / "pred.rou.xml"
    assert main(["routes", "predict", "--net", str(TINY), "--model", str(tmp / "model.json"), "--trips",
                 str(tmp / "trips.csv"), "--out", str(out), "--chunk-size", "6", "--quiet", "--force"]) == 0
    pred = read_routes(out)
    assert pred["id"].tolist() == [f"v{i}" for i in range(40, 60)]
    assert pred["depart"].tolist() == [str(i) for i in range(20)]
    err = pd.read_csv(tmp / "pred.rou.xml.errors.csv")
    assert err["id"].tolist() == ["bad"]
    assert not (tmp / "pred.rou.xml.parts").exists()
    js = tmp / "metrics.json"
    assert main(["routes", "evaluate", "--net", str(TINY), "--observed", str(tmp / "test.rou.xml"), "--predicted",
                 str(out), "--model", str(tmp / "model.json"), "--json", str(js)]) == 0
    res = json.loads(js.read_text())
    assert 0 <= res["predicted"]["mean_iou"] <= 1 and res["model_mean_log_likelihood"] < 0
    assert "baseline_fastest" in res
    # --plot: a sample of trips drawn over the learned edge cost, one non-empty PNG each
    plots = tmp / "plots"
    assert main(["routes", "evaluate", "--net", str(TINY), "--observed", str(tmp / "test.rou.xml"), "--predicted",
                 str(out), "--model", str(tmp / "model.json"), "--plot", str(plots), "--plot-trips", "3"]) == 0
    pngs = sorted(plots.glob("trip-*.png"))
    assert len(pngs) == 3 and all(p.stat().st_size > 5000 for p in pngs)
    assert pngs[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # an existing plot folder is not overwritten silently; a bad count is refused before any output
    assert main(["routes", "evaluate", "--net", str(TINY), "--observed", str(tmp / "test.rou.xml"), "--predicted",
                 str(out), "--plot", str(plots)]) == 2
    assert "holds trip plots already" in capsys.readouterr().err
    assert main(["routes", "evaluate", "--net", str(TINY), "--observed", str(tmp / "test.rou.xml"), "--predicted",
                 str(out), "--plot", str(tmp / "p2"), "--plot-trips", "0"]) == 2
    assert not (tmp / "p2").exists()


def test_cli_resume_keeps_finished_chunks(cli_files):
    tmp = cli_files
    out = tmp / "res.csv"
    args = ["routes", "predict", "--net", str(TINY), "--model", str(tmp / "model.json"), "--trips",
            str(tmp / "trips.csv"), "--out", str(out), "--chunk-size", "6", "--quiet"]
    assert main(args) == 0
    full = read_routes(out)
    # simulate an interrupted job: the manifest and chunk 0 exist, with a marker route in chunk 0
    import argparse

    from drive_irl.cli.routes import _job_key

    parts = tmp / "res.csv.parts"
    parts.mkdir()
    ns = argparse.Namespace(net=str(TINY), model=str(tmp / "model.json"), trips=str(tmp / "trips.csv"),
                            chunk_size=6, vclass=None)
    (parts / "manifest.json").write_text(json.dumps(_job_key(ns, 21)))
    marked = full.iloc[:6].copy()
    marked.loc[0, "edges"] = "MARKER"
    marked.to_csv(parts / "chunk-00000.csv", index=False)
    pd.DataFrame(columns=["id", "from", "to", "error"]).to_csv(parts / "chunk-00000.errors.csv", index=False)
    assert main(args + ["--resume"]) == 0
    again = read_routes(out)
    assert again["edges"].iloc[0] == "MARKER"  # chunk 0 was not redone
    assert again["edges"].iloc[1:].tolist() == full["edges"].iloc[1:].tolist()
    # a parts folder of another job is refused with --resume
    parts.mkdir()
    (parts / "manifest.json").write_text("{}")
    assert main(args + ["--resume"]) == 2


def test_cli_gap_in_training_routes_fails(tmp_path, capsys):
    p = tmp_path / "gap.csv"
    p.write_text("id,edges\nv0,A0A1 B1B2\n")
    assert main(["routes", "fit", "--net", str(TINY), "--routes", str(p), "--out", str(tmp_path / "m.json"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "vehicle 'v0'" in err and "'A0A1' is not connected to edge 'B1B2'" in err


def test_dask_backend_on_local_cluster(cli_files):
    distributed = pytest.importorskip("dask.distributed")
    tmp = cli_files
    cluster = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None)
    try:
        addr = cluster.scheduler_address
        out, local = tmp / "dask.csv", tmp / "local.csv"
        common = ["routes", "predict", "--net", str(TINY), "--model", str(tmp / "model.json"), "--trips",
                  str(tmp / "trips.csv"), "--chunk-size", "7", "--quiet"]
        assert main(common + ["--out", str(out), "--backend", "dask", "--scheduler", addr]) == 0
        assert main(common + ["--out", str(local)]) == 0
        assert read_routes(out)["edges"].tolist() == read_routes(local)["edges"].tolist()
        # the fit's destination batches on the cluster give the local fit
        for backend, name in (("dask", "m_dask.json"), ("local", "m_local.json")):
            assert main(["routes", "fit", "--net", str(TINY), "--routes", str(tmp / "train.rou.xml"), "--out",
                         str(tmp / name), "--horizon", "5", "--max-iter", "3", "--batch-size", "4", "--quiet",
                         "--backend", backend, "--scheduler", addr]) == 0
    finally:
        cluster.close()
    np.testing.assert_allclose(load_reward(tmp / "m_dask.json").weights, load_reward(tmp / "m_local.json").weights)


def test_near_dijkstra_gives_the_same_rhip_pass(monkeypatch):
    import drive_irl.mdp.roads as mr

    monkeypatch.setattr(mr, "NEAR_START", 2.0)
    net = grid_network(24, seed=2)
    rng = np.random.default_rng(4)
    c = net.turn_costs(rng.uniform(0.5, 3.0, size=len(net.feature_names)))
    dests = np.array([3, 100, 1500])
    # origins one or two turns before their destination (and one far away), so that the searches can stop early
    before = [int(net.turn_from[np.flatnonzero(net.turn_to == d)[0]]) for d in dests]
    orig = np.array([before[0], 2000, before[1], before[2], int(net.turn_from[np.flatnonzero(net.turn_to == before[2])[0]])])
    cols = np.array([0, 0, 1, 2, 2])
    p0 = np.zeros((net.n_states, 3))
    np.add.at(p0, (orig, cols), 1.0)
    ref = rhip_backward(net, c, dests, horizon=4, origins=orig)
    near = rhip_backward(net, c, dests, horizon=4, origins=orig, origin_cols=cols, near_threshold=0)
    assert not np.isfinite(near.V_det).all()  # the searches did stop early
    np.testing.assert_allclose(near.soft_at(orig, cols), ref.soft_at(orig, cols))
    np.testing.assert_allclose(rhip_forward(net, c, near, p0), rhip_forward(net, c, ref, p0), atol=1e-12)


def test_cli_predict_samples_route_distributions(cli_files):
    tmp = cli_files
    out = tmp / "samples.rou.xml"
    assert main(["routes", "predict", "--net", str(TINY), "--model", str(tmp / "model.json"), "--trips",
                 str(tmp / "trips.csv"), "--out", str(out), "--samples", "20", "--quiet"]) == 0
    alts = read_routes(out, distributions="all")
    assert set(alts["id"]) == {f"v{i}" for i in range(40, 60)}
    np.testing.assert_allclose(alts.groupby("id")["probability"].sum().to_numpy(), 1.0)
    assert "<routeDistribution>" in out.read_text()


def test_destination_posterior_equals_path_enumeration():
    net = dag()
    c = net.turn_costs(np.array([1.0, 0.7]))
    partial = np.array([0, 1])
    cands = np.array([3, 4])
    prior = np.array([0.3, 0.7])
    ref = []
    for d, pr in zip(cands, prior):
        paths = all_paths(net, 0, int(d))
        w = np.array([np.exp(-c[net.turn_index(p[:-1], p[1:])].sum()) for p in paths])
        on = np.array([p[:2] == [0, 1] for p in paths])
        ref.append(pr * w[on].sum() / w.sum())  # P(d) P(route starts 0 -> 1 | d)
    ref = np.array(ref) / np.sum(ref)
    np.testing.assert_allclose(destination_posterior(net, c, partial, cands, prior=prior), ref, atol=1e-10)
