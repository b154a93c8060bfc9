"""GPS-like traces and HMM map matching on the tiny town (all fast)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.route_table import edge_lists, read_routes, validate_routes
from drive_irl.sources.sumo import SumoError, run_sumo
from drive_irl.sources.traces import (
    FIX_STATUS,
    MapMatcher,
    TraceError,
    load_network,
    read_traces,
    route_accuracy,
    sample_traces,
    true_routes,
    write_traces,
)


@pytest.fixture(scope="module")
def town(tiny_town):
    df = run_sumo(tiny_town.config, heading=False, actions=False)
    return df, load_network(tiny_town.net)


def _truth(df):
    tr = true_routes(df)
    return dict(zip(tr["id"], edge_lists(tr)))


def test_true_routes_are_the_demand(town, tiny_town):
    """Vehicles that arrive drive exactly the routes of the route file (read with the route-table reader)."""
    df, net = town
    demand = read_routes(tiny_town.routes)
    want = dict(zip(demand["id"], edge_lists(demand)))
    got = _truth(df)
    assert set(got) == set(want)
    assert got == want
    validate_routes(true_routes(df), net.sumolib_net)


def test_sampling_grid_noise_and_lonlat(town):
    df, net = town
    tr = sample_traces(df, every=5, noise=0, net=net)
    assert list(tr.columns) == ["trace", "t", "x", "y", "lon", "lat"]
    t0 = df.groupby("vehicle")["t"].min()
    last = df.groupby("vehicle")["t"].max()
    rel = tr["t"].to_numpy() - t0.loc[tr["trace"]].to_numpy()
    on_grid = np.isclose(rel % 5, 0)
    is_last = np.isclose(tr["t"].to_numpy(), last.loc[tr["trace"]].to_numpy())
    assert (on_grid | is_last).all()
    # Noise-free fixes are the recorded positions; lon/lat go back to the same x/y.
    m = tr.merge(df[["vehicle", "t", "x", "y"]], left_on=["trace", "t"], right_on=["vehicle", "t"])
    assert np.allclose(m["x_x"], m["x_y"]) and np.allclose(m["y_x"], m["y_y"])
    x, y = net.lonlat_to_xy(tr["lon"].to_numpy(), tr["lat"].to_numpy())
    assert np.allclose(x, tr["x"], atol=1e-6) and np.allclose(y, tr["y"], atol=1e-6)
    assert 11.5 < tr["lon"].mean() < 11.6 and 48.1 < tr["lat"].mean() < 48.2  # where build.py put the town
    # Noise: the per-coordinate standard deviation is sigma.
    big = pd.concat([df.assign(episode=k) for k in range(8)], ignore_index=True)
    noisy = sample_traces(big, every=1, noise=5.0, seed=3, net=net, coords="xy", include_end=False)
    clean = sample_traces(big, every=1, noise=0.0, net=net, coords="xy", include_end=False)
    dx = (noisy["x"] - clean["x"]).to_numpy()
    assert len(dx) > 5000 and abs(dx.std() - 5.0) < 0.25 and abs(dx.mean()) < 0.25


def test_cartesian_network_has_no_lonlat(tiny_motorway):
    df = run_sumo(tiny_motorway.config, end=10, heading=False)
    net = load_network(tiny_motorway.net)
    assert list(sample_traces(df, every=2, net=net).columns) == ["trace", "t", "x", "y"]
    with pytest.raises(TraceError, match="no projection"):
        sample_traces(df, every=2, net=net, coords="lonlat")


@pytest.mark.parametrize("every", [1, 5, 10])
def test_noise_free_traces_match_exactly(town, every):
    df, net = town
    routes, errors = MapMatcher(net).match_many(sample_traces(df, every=every, noise=0, net=net))
    assert errors.empty
    acc = route_accuracy(dict(zip(routes["id"], edge_lists(routes))), _truth(df))
    assert acc["exact"] == 1.0 and acc["jaccard"] == 1.0
    assert (routes["score"] <= 0).all()
    validate_routes(routes, net.sumolib_net)  # matched routes are connected in the network


def test_noisy_traces_mostly_match(town):
    df, net = town
    routes, _ = MapMatcher(net).match_many(sample_traces(df, every=5, noise=5, seed=0, net=net))
    acc = route_accuracy(dict(zip(routes["id"], edge_lists(routes))), _truth(df))
    assert acc["jaccard"] >= 0.9 and acc["exact"] >= 0.7


def test_lonlat_only_matches_like_xy(town):
    df, net = town
    tr = sample_traces(df, every=5, noise=3, seed=1, net=net)
    a, _ = MapMatcher(net).match_many(tr.drop(columns=["lon", "lat"]))
    b, _ = MapMatcher(net).match_many(tr.drop(columns=["x", "y"]))
    assert a["edges"].tolist() == b["edges"].tolist()


def test_gaps_are_filled_with_shortest_paths(town):
    """Two fixes, at the start and the end of a route, give the whole (shortest) route."""
    df, net = town
    truth = _truth(df)
    vid = max(truth, key=lambda k: len(truth[k]))
    g = df[df["vehicle"] == vid].sort_values("t")
    xy = g[["x", "y"]].to_numpy()[[0, -1]]
    r = MapMatcher(net, max_speed=100).match(vid, g["t"].to_numpy()[[0, -1]], xy)
    assert r.edges[0] == truth[vid][0] and r.edges[-1] == truth[vid][-1]
    validate_routes(pd.DataFrame({"id": [vid], "edges": [" ".join(r.edges)]}).pipe(
        __import__("drive_irl.route_table", fromlist=["coerce_routes"]).coerce_routes), net.sumolib_net)


def test_bad_traces_are_listed_and_the_rest_matched(town):
    """Time going back is an error naming the fix; a repeated timestamp is collapsed and a fix 5 km from any
    road is dropped (reported), neither rejects its trace."""
    df, net = town
    tr = sample_traces(df, every=5, noise=0, net=net, coords="xy")
    ids = tr["trace"].unique()
    back, dup, far = ids[0], ids[1], ids[2]
    rows_b = np.flatnonzero((tr["trace"] == back).to_numpy())
    tr.loc[rows_b[2], "t"] = tr.loc[rows_b[1], "t"] - 1.0  # fix 2 is before fix 1
    rows_d = np.flatnonzero((tr["trace"] == dup).to_numpy())
    tr.loc[rows_d[2], "t"] = tr.loc[rows_d[1], "t"]  # fix 2 repeats fix 1's time
    rows_f = np.flatnonzero((tr["trace"] == far).to_numpy())
    tr.loc[rows_f[1], "x"] += 5000.0  # fix 1 is 5 km away from any road
    out = MapMatcher(net).match_all(tr)
    routes, errors = out.routes, out.errors
    assert set(routes["id"]) == set(ids) - {back}
    assert len(routes) + len(errors) == len(ids)
    reasons = dict(zip(errors["trace"], errors["reason"]))
    assert "fix 2" in reasons[back] and "increase" in reasons[back]
    r = routes.set_index("id")
    assert r.loc[dup, "duplicate"] == 1 and r.loc[far, "far"] == 1 and r.loc[far, "dropped"] == 1
    truth = _truth(df)
    assert r.loc[far, "edges"].split() == truth[far]
    pts = out.points[out.points["trace"] == far].set_index("fix")
    assert pts.loc[1, "status"] == "far" and pts.loc[1, "distance"] > 4000
    assert (pts.drop(index=1)["distance"] < 10).all()  # noise-free fixes, on one of the lanes
    assert len(out.points) == len(tr) - len(rows_b)  # every fix of every matched trace, none lost
    with pytest.raises(TraceError, match="before"):
        MapMatcher(net).match("x", np.array([1.0, 0.0]), np.zeros((2, 2)))
    with pytest.raises(TraceError, match="at least two"):
        MapMatcher(net).match("x", np.array([1.0]), np.zeros((1, 2)))


def test_outlier_is_dropped_not_fatal(town):
    """One fix thrown onto a parallel road mid-trace: mended by dropping it, and the route is still right."""
    df, net = town
    truth = _truth(df)
    tr = sample_traces(df, every=5, noise=0, net=net, coords="xy")
    vid = max(truth, key=lambda k: len(truth[k]))
    rows = np.flatnonzero((tr["trace"] == vid).to_numpy())
    one = tr.iloc[rows].reset_index(drop=True)
    k = len(one) // 2
    one.loc[k, "x"] += 45.0  # 45 m sideways, about half a block
    r = MapMatcher(net).match(vid, one["t"].to_numpy(), one[["x", "y"]].to_numpy())
    assert r.edges == truth[vid]


def test_route_accuracy_known_answers():
    truth = {"a": ["1", "2", "3"], "b": ["4", "5"], "c": ["6"]}
    pred = {"a": ["1", "2", "3"], "b": ["4", "7"]}  # c unmatched
    acc = route_accuracy(pred, truth)
    assert acc["exact"] == pytest.approx(1 / 3)
    assert acc["jaccard"] == pytest.approx((1 + 1 / 3 + 0) / 3)
    assert acc["unmatched"] == 1 and acc["recall"] == pytest.approx(4 / 6) and acc["precision"] == pytest.approx(4 / 5)


def test_read_traces_errors(tmp_path):
    with pytest.raises(TraceError, match="no such traces file"):
        read_traces(tmp_path / "none.csv")
    p = tmp_path / "t.csv"
    p.write_text("trace,t,x\na,0,1\n")
    with pytest.raises(TraceError, match="needs columns"):
        read_traces(p)
    p.write_text("trace,t,x,y\na,0,1,2\na,oops,1,2\nb,0,1,2\n")
    df = read_traces(p)  # the bad value is recorded for its trace; the other traces are kept
    assert set(df["trace"]) == {"a", "b"}
    assert df.attrs["invalid"] == {"a": f"fix 1 ({p} row 1): column 't' is 'oops', expected a finite number or an ISO "
                                        "8601 date-time"}


def test_cli_sample_and_match(tiny_town, tmp_path, capsys):
    traces, truth, out = tmp_path / "traces.csv", tmp_path / "truth.csv", tmp_path / "routes.rou.xml"
    assert main(["traces", "sample", "--sumocfg", str(tiny_town.config), "--every", "5", "--noise", "2",
                 "--truth", str(truth), "--out", str(traces)]) == 0
    tr = read_traces(traces)
    assert {"lon", "lat", "x", "y"} <= set(tr.columns)
    # Only lon/lat handed to the matcher, one trace broken.
    tr = tr.drop(columns=["x", "y"])
    broken = tr["trace"].iloc[0]
    tr.loc[tr.index[1], "t"] = -1.0
    write_traces(tr, traces)
    assert main(["traces", "match", "--net", str(tiny_town.net), "--traces", str(traces), "--out", str(out),
                 "--plot", str(tmp_path / "plots"), "--truth", str(truth)]) == 0
    routes = read_routes(out)
    pts = pd.read_csv(tmp_path / "routes.points.csv", dtype={"trace": str, "edge": str})
    assert len(pts) == (tr["trace"] != broken).sum()  # one row per fix of every matched trace
    assert set(pts["status"]) <= set(FIX_STATUS) and pts["distance"].notna().all()
    pngs = sorted((tmp_path / "plots").glob("*.png"))
    assert len(pngs) == len(routes) and pngs[0].read_bytes()[:4] == b"\x89PNG"
    # An existing output is refused without --force (before anything is matched or written).
    assert main(["traces", "match", "--net", str(tiny_town.net), "--traces", str(traces), "--out", str(out)]) == 2
    assert "exists; pass --force" in capsys.readouterr().err
    assert main(["traces", "match", "--net", str(tiny_town.net), "--traces", str(traces), "--out", str(out),
                 "--force"]) == 0
    errors = pd.read_csv(tmp_path / "routes.errors.csv", dtype={"trace": str})
    assert errors["trace"].tolist() == [broken]
    assert len(routes) + len(errors) == tr["trace"].nunique()
    scores = pd.read_csv(tmp_path / "routes.match.csv", dtype={"id": str})
    assert scores["id"].tolist() == routes["id"].tolist()
    t = read_routes(truth)
    acc = route_accuracy(dict(zip(routes["id"], edge_lists(routes))), dict(zip(t["id"], edge_lists(t))))
    assert acc["jaccard"] > 0.9
    capsys.readouterr()
    assert main(["traces", "match", "--net", str(tmp_path / "no.net.xml"), "--traces", str(traces),
                 "--out", str(tmp_path / "x.csv")]) == 2
    assert "no such network" in capsys.readouterr().err


def test_invalid_network_xml(tmp_path):
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net>\n<edge id='a'>\n</net>\n")
    with pytest.raises(SumoError, match="bad.net.xml: invalid XML at line 3"):
        load_network(bad)


def test_sigma_is_estimated_from_the_matched_roads(town):
    """Newson & Krumm's estimate, iterated from the matched positions, lands near the true noise."""
    df, net = town
    tr = sample_traces(df, every=2, noise=12.0, seed=5, net=net, coords="xy")
    m = MapMatcher(net)
    sig = []
    for tid, g in tr.groupby("trace"):
        sig.append(m.match(tid, g["t"].to_numpy(), g[["x", "y"]].to_numpy()).sigma)
    assert 8.0 < float(np.median(sig)) < 16.0
    near = net.nearest_distance(tr[["x", "y"]].to_numpy())
    assert 1.4826 * float(np.median(near)) < float(np.median(sig))  # the first guess alone is lower


def test_shipped_sample_data(tiny_town):
    """data/sumo: the tiny-town traces match back to the shipped true routes; the motorway table is valid."""
    from pathlib import Path

    from drive_irl.schema import read_table

    data = Path(__file__).resolve().parent.parent / "data" / "sumo"
    traces = read_traces(data / "tiny_town.traces.csv")
    truth = read_routes(data / "tiny_town.true.rou.xml")
    routes, errors = MapMatcher(tiny_town.net).match_many(traces)
    assert errors.empty
    acc = route_accuracy(dict(zip(routes["id"], edge_lists(routes))), dict(zip(truth["id"], edge_lists(truth))))
    assert acc["jaccard"] > 0.95
    shipped = read_routes(data / "tiny_town.matched.rou.xml")
    assert dict(zip(shipped["id"], edge_lists(shipped))) == dict(zip(routes["id"], edge_lists(routes)))
    df = read_table(data / "tiny_motorway.parquet")
    assert set(df["style"]) == {"speedy", "cautious", "keep-right"}
