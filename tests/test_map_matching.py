"""Map matching that survives real GPS: table networks, the kubicka loader, outliers, sparse sampling, outputs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.sources.kubicka import KubickaFormatError, read_kubicka, read_kubicka_track
from drive_irl.sources.match_plot import plot_match
from drive_irl.sources.road_geometry import NetworkTableError, network_from_tables
from drive_irl.sources.traces import MapMatcher, TraceError, read_traces, route_accuracy

KUBICKA = Path(__file__).parent / "data" / "kubicka"


def grid_tables(n: int = 5, block: float = 200.0) -> tuple[pd.DataFrame, pd.DataFrame]:
    """An n x n grid of two-way streets, ``block`` m apart: node ``i_j`` at (i block, j block)."""
    nodes = pd.DataFrame([{"id": f"{i}_{j}", "x": i * block, "y": j * block} for i in range(n) for j in range(n)])
    links = []
    for i in range(n):
        for j in range(n):
            for di, dj in ((1, 0), (0, 1)):
                if i + di < n and j + dj < n:
                    a, b = f"{i}_{j}", f"{i + di}_{j + dj}"
                    links += [{"id": f"{a}>{b}", "from_node": a, "to_node": b},
                              {"id": f"{b}>{a}", "from_node": b, "to_node": a}]
    return pd.DataFrame(links), nodes


def drive(path_nodes: list[tuple[int, int]], *, block: float = 200.0, speed: float = 10.0, every: float = 1.0,
          noise: float = 0.0, seed: int = 0) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Fixes every ``every`` s along a node path of the grid at ``speed`` m/s, and its link ids."""
    pts = np.array(path_nodes, dtype=float) * block
    seg = np.hypot(*np.diff(pts, axis=0).T)
    s = np.arange(20.0, seg.sum() - 20.0 + 1e-9, speed * every)  # not at the end nodes: those are ambiguous
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    u = (s - cum[k]) / seg[k]
    xy = pts[k] + u[:, None] * (pts[k + 1] - pts[k])
    xy += np.random.default_rng(seed).normal(0, noise, xy.shape)
    ids = [f"{a[0]}_{a[1]}>{b[0]}_{b[1]}" for a, b in zip(path_nodes, path_nodes[1:])]
    return s / speed, xy, ids


L_PATH = [(0, 1), (1, 1), (2, 1), (3, 1), (3, 2), (3, 3)]


# --------------------------------------------------------------------------------------------------- tables


def test_network_from_tables_geometry_successors_and_uturns():
    links, nodes = grid_tables(3)
    net = network_from_tables(links, nodes)
    assert len(net.edge_ids) == len(links) and np.allclose(net.length, 200.0)
    i = net.index
    # 0_0>1_0 is followed by 1_0>2_0, 1_0>1_1 and its U-turn 1_0>0_0, nothing else
    succ = {net.edge_ids[k] for k in net.graph[i["0_0>1_0"]].indices}
    assert succ == {"1_0>2_0", "1_0>1_1", "1_0>0_0"}
    assert net.reverse[i["0_0>1_0"]] == i["1_0>0_0"]
    # the U-turn costs the penalty in the matcher's graph, the other turns only the next link's length
    m = MapMatcher(net, uturn_penalty=100.0)
    assert m.graph[i["0_0>1_0"], i["1_0>0_0"]] == pytest.approx(300.0, abs=1e-3)
    assert m.graph[i["0_0>1_0"], i["1_0>2_0"]] == pytest.approx(200.0, abs=1e-3)


def test_network_from_tables_shapes_and_lonlat():
    nodes = pd.DataFrame({"id": ["a", "b"], "x": [0.0, 100.0], "y": [0.0, 0.0]})
    links = pd.DataFrame({"id": ["ab"], "from_node": ["a"], "to_node": ["b"], "shape": ["0,0 50,50 100,0"]})
    net = network_from_tables(links, nodes)
    assert net.length[0] == pytest.approx(2 * np.hypot(50, 50)) and len(net.seg) == 2
    geo = pd.DataFrame({"id": ["a", "b"], "lon": [13.0, 13.001], "lat": [52.0, 52.0]})
    g = network_from_tables(links.drop(columns="shape"), geo)
    assert g.length[0] == pytest.approx(68.6, abs=0.5)  # 0.001 deg of longitude at 52 N
    x, y = g.lonlat_to_xy(np.array([13.0005]), np.array([52.0]))
    lon, lat = g.xy_to_lonlat(x, y)
    assert lon[0] == pytest.approx(13.0005) and lat[0] == pytest.approx(52.0)


@pytest.mark.parametrize("mutate, match", [
    (lambda L, N: (L, N.drop(columns=["x", "y"])), "no coordinates"),
    (lambda L, N: (L.assign(to_node=["zz"] + list(L["to_node"][1:])), N), r"row 0 .*to_node 'zz' is not in"),
    (lambda L, N: (L, N.assign(x=["oops"] + list(N["x"][1:]))), r"row 0 .*'x' is 'oops'"),
    (lambda L, N: (L.drop(columns=["from_node"]), N), "lacks column"),
    (lambda L, N: (pd.concat([L, L.iloc[:1]]), N), "duplicate link id"),
])
def test_network_from_tables_errors(mutate, match):
    links, nodes = mutate(*grid_tables(2))
    with pytest.raises(NetworkTableError, match=match):
        network_from_tables(links, nodes)


# --------------------------------------------------------------------------------------------------- kubicka


def test_kubicka_loader_reads_the_layout():
    tracks = read_kubicka(KUBICKA)
    assert [t.name for t in tracks] == ["00000022", "00000029", "00000037"]
    k = tracks[0]
    assert list(k.nodes.columns) == ["id", "lon", "lat"] and list(k.trace.columns) == ["trace", "t", "lon", "lat"]
    assert len(k.trace) == 150 and (np.diff(k.trace["t"]) > 0).all()
    links = k.links.set_index("id")
    truth = k.truth["edges"].iloc[0].split()
    assert set(truth) <= set(links.index)
    # the ground truth is a connected route of the graph
    assert all(links.loc[a, "to_node"] == links.loc[b, "from_node"] for a, b in zip(truth, truth[1:]))
    assert (k.links["length"] > 0).all() and k.links["length"].median() < 200


def test_kubicka_loader_errors(tmp_path):
    d = tmp_path / "00000001"
    d.mkdir()
    for ext, text in (("nodes", "1.0 2.0\n1.1 2.0\n"), ("arcs", "0 1\n1 5\n"), ("track", "1.0 2.0 0\n"),
                      ("route", "0\n")):
        (d / f"00000001.{ext}").write_text(text)
    with pytest.raises(KubickaFormatError, match=r"\.arcs: line 2: node id out of range"):
        read_kubicka_track(d)
    (d / "00000001.arcs").write_text("0 1\n1 x\n")
    with pytest.raises(KubickaFormatError, match=r"\.arcs: line 2: .* is not integers"):
        read_kubicka_track(d)
    (d / "00000001.route").unlink()
    (d / "00000001.arcs").write_text("0 1\n")
    with pytest.raises(KubickaFormatError, match="no such file"):
        read_kubicka_track(d)


def test_real_1hz_tracks_match_their_ground_truth():
    """Three real kubicka tracks (sliced small): none rejected, each close to its hand-checked route."""
    for k in read_kubicka(KUBICKA):
        m = MapMatcher.from_tables(k.links, k.nodes, name=k.name)
        out = m.match_all(k.trace)
        assert out.errors.empty, out.errors
        pred = {r.id: r.edges.split() for r in out.routes.itertuples()}
        lengths = dict(zip(k.links["id"], k.links["length"]))
        acc = route_accuracy(pred, {k.name: k.truth["edges"].iloc[0].split()}, lengths=lengths)
        assert acc["jaccard"] >= 0.9 and acc["mismatch"] <= 0.1, (k.name, acc)
        # one row per fix; decoded fixes lie near their road; the rest are accounted for by status
        pts = out.points
        assert len(pts) == len(k.trace) and (pts["fix"].to_numpy() == np.arange(len(k.trace))).all()
        assert (pts.loc[pts["status"] == "matched", "distance"] < 5 * out.routes["sigma"].iloc[0]).all()
        assert {"lon", "lat"} <= set(pts.columns)


# --------------------------------------------------------------------------------------------------- robustness


def test_outliers_stationary_and_duplicates_are_handled_not_fatal():
    links, nodes = grid_tables()
    m = MapMatcher.from_tables(links, nodes)
    t, xy, truth = drive(L_PATH, every=1.0, noise=3.0)
    xy[20] += [0.0, 1500.0]  # 900 m beyond the grid: no road within the search radius
    xy[35] += [80.0, 0.0]  # 80 m off, on no road of the route
    # standing still for 30 s at fix 50 (noise only), and one duplicated fix
    t = np.concatenate([t[:50], t[50] + np.arange(30.0), t[51:] + 30.0])
    xy = np.concatenate([xy[:50], xy[50] + np.random.default_rng(1).normal(0, 2.0, (30, 2)), xy[51:]])
    t = np.insert(t, 10, t[10])
    xy = np.insert(xy, 10, xy[10], axis=0)
    r = m.match("car", t, xy)
    assert r.edges == truth
    st = r.points.set_index("fix")["status"]
    assert st[21] == "far" and st[11] == "duplicate"
    assert r.counts["stationary"] >= 25 and r.dropped >= 1
    assert len(r.points) == len(t)


@pytest.mark.parametrize("every", [30.0, 60.0, 120.0])
def test_sparse_sampling_still_gives_the_route(every):
    """Taxi-log sampling: fixes 300 m to 1.2 km apart (several links each), the route is still exact where the
    grid has one shortest route between the fixes, and as long as the true one where it has several (at 60 s the
    second fix lies 17 m past a corner: two routes of one length reach it, and which is kept is a tie)."""
    links, nodes = grid_tables(6)
    path = [(0, 0), (1, 0), (2, 0), (2, 1), (2, 2), (3, 2), (4, 2), (5, 2), (5, 3), (5, 4), (5, 5)]
    t, xy, truth = drive(path, every=every, noise=5.0, seed=3)
    t, xy = np.append(t, 1960.0 / 10.0), np.vstack([xy, [1000.0, 980.0]])  # and the trip's last fix
    r = MapMatcher.from_tables(links, nodes).match("taxi", t, xy)
    assert r.dropped == 0 and r.edges[0] == truth[0] and r.edges[-1] == truth[-1]
    if every <= 30:
        assert r.edges == truth
    else:  # 600 m to 1.2 km between fixes: several equally short routes across the grid's blocks
        assert len(r.edges) == len(truth)
    to = dict(zip(links["id"], links["to_node"]))
    fr = dict(zip(links["id"], links["from_node"]))
    assert all(to[a] == fr[b] for a, b in zip(r.edges, r.edges[1:]))


def test_no_uturn_loops_on_a_straight_drive():
    links, nodes = grid_tables()
    t, xy, truth = drive([(0, 2), (1, 2), (2, 2), (3, 2), (4, 2)], every=1.0, noise=6.0, seed=5)
    r = MapMatcher.from_tables(links, nodes).match("straight", t, xy)
    assert r.edges == truth  # no detours, no back-and-forth on the two-way street


def test_tunnel_gap_is_bridged():
    """Fixes missing for 30 s over 300 m (a tunnel), longer than plausible at ``max_speed``: bridged by the
    route between the pieces, no fix dropped."""
    links, nodes = grid_tables()
    t, xy, truth = drive(L_PATH, every=1.0, noise=2.0)
    keep = (t < 20) | (t > 50)
    r = MapMatcher.from_tables(links, nodes, max_speed=5.0).match("tunnel", t[keep], xy[keep])
    assert r.edges == truth and r.dropped == 0 and r.bridged == 1


def test_lonlat_traces_on_a_lonlat_table_network_match_like_xy():
    links, nodes = grid_tables()
    xy_net = network_from_tables(links, nodes)
    # the same grid in lon/lat, via a local projection
    from drive_irl.sources.road_geometry import local_projection

    proj = local_projection(np.array([13.4]), np.array([52.5]))
    lon, lat = proj(nodes["x"].to_numpy(), nodes["y"].to_numpy(), inverse=True)
    geo = pd.DataFrame({"id": nodes["id"], "lon": lon, "lat": lat})
    t, xy, truth = drive(L_PATH, every=5.0, noise=4.0)
    tl, ta = proj(xy[:, 0], xy[:, 1], inverse=True)
    traces = pd.DataFrame({"trace": "a", "t": t, "lon": tl, "lat": ta})
    r_geo = MapMatcher.from_tables(links, geo).match_all(traces).routes
    r_xy = MapMatcher(xy_net).match_all(pd.DataFrame({"trace": "a", "t": t, "x": xy[:, 0], "y": xy[:, 1]})).routes
    assert r_geo["edges"].iloc[0].split() == truth == r_xy["edges"].iloc[0].split()


def test_bad_traces_named_others_matched(tmp_path):
    """A non-numeric coordinate, a one-fix trace and time going back: each listed by trace and fix; the good
    trace is matched; every trace is in one of the two tables."""
    links, nodes = grid_tables()
    t, xy, truth = drive(L_PATH, every=5.0)
    rows = [("good", a, b, c) for a, (b, c) in zip(t, xy)]
    rows += [("nan", a, b, c) for a, (b, c) in zip(t, xy)]
    rows[len(t) + 3] = ("nan", t[3], "n/a", xy[3, 1])
    rows += [("one", 0.0, 200.0, 200.0)]
    rows += [("back", a, b, c) for a, (b, c) in zip(t[::-1], xy)]
    p = tmp_path / "tr.csv"
    pd.DataFrame(rows, columns=["trace", "t", "x", "y"]).to_csv(p, index=False)
    out = MapMatcher.from_tables(links, nodes).match_all(read_traces(p))
    assert out.routes["id"].tolist() == ["good"] and out.routes["edges"].iloc[0].split() == truth
    reasons = dict(zip(out.errors["trace"], out.errors["reason"]))
    assert set(reasons) == {"nan", "one", "back"}
    assert "fix 3" in reasons["nan"] and "'x' is 'n/a'" in reasons["nan"]
    assert "at least two" in reasons["one"] and "fix 1" in reasons["back"] and "before" in reasons["back"]


def test_one_csv_per_trace_and_iso_times(tmp_path):
    _, xy, _ = drive(L_PATH, every=5.0)
    d = tmp_path / "traces"
    d.mkdir()
    times = pd.date_range("2013-05-01T08:00:00Z", periods=len(xy), freq="5s")
    for name in ("car1", "car2"):
        pd.DataFrame({"t": times.strftime("%Y-%m-%dT%H:%M:%SZ"), "x": xy[:, 0], "y": xy[:, 1]}).to_csv(
            d / f"{name}.csv", index=False)
    tr = read_traces(d)
    assert sorted(tr["trace"].unique()) == ["car1", "car2"]
    g = tr[tr["trace"] == "car1"]
    assert np.allclose(np.diff(g["t"]), 5.0) and g["t"].iloc[0] == pd.Timestamp("2013-05-01T08:00:00Z").timestamp()


def test_cli_table_network_points_and_plot(tmp_path, capsys):
    links, nodes = grid_tables()
    links.to_csv(tmp_path / "links.csv", index=False)
    nodes.to_csv(tmp_path / "nodes.csv", index=False)
    t, xy, truth = drive(L_PATH, every=3.0, noise=3.0)
    pd.DataFrame({"trace": "a", "t": t, "x": xy[:, 0], "y": xy[:, 1]}).to_csv(tmp_path / "tr.csv", index=False)
    pd.DataFrame({"id": ["a"], "edges": [" ".join(truth)]}).to_csv(tmp_path / "truth.csv", index=False)
    out = tmp_path / "m.csv"
    argv = ["traces", "match", "--links", str(tmp_path / "links.csv"), "--nodes", str(tmp_path / "nodes.csv"),
            "--traces", str(tmp_path / "tr.csv"), "--out", str(out), "--plot", str(tmp_path / "png"),
            "--truth", str(tmp_path / "truth.csv")]
    assert main(argv) == 0
    routes = pd.read_csv(out, dtype={"id": str})
    assert routes["edges"].iloc[0].split() == truth
    pts = pd.read_csv(tmp_path / "m.points.csv")
    assert len(pts) == len(t) and {"edge", "offset", "distance", "status"} <= set(pts.columns)
    assert (tmp_path / "png" / "a.png").read_bytes()[:4] == b"\x89PNG"
    # bad options: refused before anything is written
    assert main(["traces", "match", "--links", str(tmp_path / "links.csv"), "--traces", str(tmp_path / "tr.csv"),
                 "--out", str(tmp_path / "n.csv")]) == 2
    assert "both --links and --nodes" in capsys.readouterr().err and not (tmp_path / "n.csv").exists()


def test_plot_match_writes_a_png(tmp_path):
    links, nodes = grid_tables(3)
    m = MapMatcher.from_tables(links, nodes)
    t, xy, truth = drive([(0, 0), (1, 0), (2, 0)], every=2.0, noise=2.0)
    r = m.match("a", t, xy)
    p = plot_match(m.net, r.points, tmp_path / "a.png", route=r.edges, truth=truth, title="a")
    assert p.read_bytes()[:4] == b"\x89PNG" and p.stat().st_size > 5000


def test_matcher_options_are_checked():
    links, nodes = grid_tables(2)
    with pytest.raises(TraceError, match="sigma"):
        MapMatcher.from_tables(links, nodes, sigma=-1.0)
    with pytest.raises(TraceError, match="max_candidates"):
        MapMatcher.from_tables(links, nodes, max_candidates=0)
