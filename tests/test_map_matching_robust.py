"""The map matcher's model on the situations real tracks showed (issue 17, seventh round): a junction of many
links nearer than the driven road, link lengths that are not metres, a run of outlier fixes, a trip ending on
a node, a U-turn. Small synthetic networks; every test asserts what the old model got wrong."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from drive_irl.sources.road_geometry import NetworkTableError, network_from_tables
from drive_irl.sources.traces import MapMatcher, TraceError


def line_tables(xs: list[float], *, y: float = 0.0, prefix: str = "m", two_way: bool = False
                ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """A straight road through nodes at ``xs`` [m] (links ``m0, m1, ...``, and ``m0r ...`` back when two-way)."""
    nodes = pd.DataFrame({"id": [f"{prefix}{i}" for i in range(len(xs))], "x": xs, "y": [y] * len(xs)})
    rows = [{"id": f"{prefix}{i}", "from_node": f"{prefix}{i}", "to_node": f"{prefix}{i + 1}"} for i in range(len(xs) - 1)]
    if two_way:
        rows += [{"id": f"{prefix}{i}r", "from_node": f"{prefix}{i + 1}", "to_node": f"{prefix}{i}"}
                 for i in range(len(xs) - 1)]
    return pd.DataFrame(rows), nodes


def test_links_of_one_node_share_a_candidate_place():
    """Ten stubs meet at a node 10 m from the fix; the driven road is 20 m away. Ranked by link, K = 3 keeps
    three stubs and loses the road; ranked by distinct distance the stubs are one place and the road the next."""
    links, nodes = line_tables([0.0, 100.0], y=-20.0)
    hub = pd.DataFrame({"id": ["h"] + [f"s{k}" for k in range(10)], "x": [50.0] + [50 + 60 * np.cos(a) for a in
                        np.linspace(0.2, 2.9, 10)], "y": [10.0] + [10 + 60 * np.sin(a) for a in np.linspace(0.2, 2.9, 10)]})
    stubs = pd.DataFrame({"id": [f"s{k}" for k in range(10)], "from_node": "h", "to_node": [f"s{k}" for k in range(10)]})
    m = MapMatcher.from_tables(pd.concat([links, stubs]), pd.concat([nodes, hub]), max_candidates=3)
    e, d, _ = m.candidates(np.array([[50.0, 0.0]]), 50.0)[0]
    ids = [m.net.edge_ids[i] for i in e]
    assert "m0" in ids and d[ids.index("m0")] == pytest.approx(20.0)
    assert sum(i.startswith("s") for i in ids) == 10  # all links of the node, one place


def test_length_column_that_is_not_metres_falls_back_to_the_geometry():
    links, nodes = line_tables([0.0, 100.0, 200.0, 300.0])
    net = network_from_tables(links.assign(length=[100.0, 101.0, 102.0]), nodes)
    assert net.length_source == "column" and net.length.tolist() == [100.0, 101.0, 102.0]
    scaled = links.assign(length=[10.0, 300.0, 40.0])  # two of three links "shorter" than their own chord
    net = network_from_tables(scaled, nodes)
    assert net.length_source.startswith("geometry") and net.length == pytest.approx([100.0, 100.0, 100.0])
    assert network_from_tables(scaled, nodes, lengths="column").length.tolist() == [10.0, 300.0, 40.0]
    with pytest.raises(NetworkTableError, match="lengths must be"):
        network_from_tables(links, nodes, lengths="metres")


def test_scaled_lengths_do_not_turn_the_match_into_a_detour():
    """Two ways from A to B: straight (drawn 400 m, column says 40) and a detour (drawn 600 m, column 400). Fixes
    every 40 s at the ends only: with the column the detour's '400 m' matches the 400 m between the fixes."""
    nodes = pd.DataFrame({"id": ["a", "b", "c", "d", "e"], "x": [0.0, 400.0, 0.0, 400.0, 800.0],
                          "y": [0.0, 0.0, 100.0, 100.0, 0.0]})
    links = pd.DataFrame({"id": ["ab", "ac", "cd", "db", "be"], "from_node": ["a", "a", "c", "d", "b"],
                          "to_node": ["b", "c", "d", "b", "e"], "length": [40.0, 100.0, 400.0, 100.0, 400.0]})
    t = np.array([0.0, 40.0, 80.0])
    xy = np.array([[0.0, 0.0], [410.0, 0.0], [790.0, 0.0]])  # the first on node a, where both ways start
    assert MapMatcher.from_tables(links, nodes).match("scaled", t, xy).edges == ["ab", "be"]


def test_a_run_of_outliers_is_dropped_not_bridged():
    """Three fixes in a row 70 m off the road, on a lone parallel link that no route reaches (multipath): the
    three are dropped as outliers and the route is the road; with runs of one fix the trace was split."""
    links, nodes = line_tables([0.0, 200.0, 400.0, 600.0])
    ghost_l, ghost_n = line_tables([250.0, 350.0], y=70.0, prefix="g")
    links, nodes = pd.concat([links, ghost_l]), pd.concat([nodes, ghost_n])
    x = np.arange(10.0, 591.0, 20.0)
    xy = np.column_stack([x, np.zeros_like(x)])
    off = np.flatnonzero((x > 280) & (x < 340))
    assert len(off) == 3
    xy[off, 1] = 70.0
    t = np.arange(len(x)) * 2.0
    r = MapMatcher.from_tables(links, nodes, sigma=5.0).match("run", t, xy)
    assert r.edges == ["m0", "m1", "m2"] and r.counts["outlier"] == 3 and r.pieces == 1
    assert (r.points["status"].to_numpy()[off] == "outlier").all()
    single = MapMatcher.from_tables(links, nodes, sigma=5.0, max_run=1).match("run", t, xy)
    assert single.counts["outlier"] < 3 and (single.pieces > 1 or single.bridged > 0 or "g0" in single.edges)


def test_trip_ending_on_a_node_ends_on_the_link_that_enters_it():
    """The last fix lies exactly on node m2, the start of m2, and the one before 30 m off the road (so the
    route is shorter than the line between them). The route is m0 m1, not m0 m1 m2: the tie used to go to the
    link after the node, whose route distance is longer by 1e-6 m of the graph's weights."""
    links, nodes = line_tables([0.0, 300.0, 600.0, 900.0])
    xy = np.array([[0.0, 0.0], [250.0, 30.0], [600.0, 0.0]])
    m = MapMatcher.from_tables(links, nodes, sigma=20.0, beta=2.0)
    r = m.match("node", np.array([0.0, 30.0, 60.0]), xy)
    assert r.edges == ["m0", "m1"]
    r = m.match("start", np.array([0.0, 30.0]), np.array([[300.0, 0.0], [500.0, 30.0]]))
    assert r.edges == ["m1"]  # a trip starting on node m1 starts on the link that leaves it


def test_uturn_on_a_two_way_street_is_kept_when_the_fixes_turn_back():
    """Out 300 m and back on a two-way street: the route turns back (m0 m1 m1r m0r), without loops."""
    links, nodes = line_tables([0.0, 200.0, 400.0], two_way=True)
    x = np.concatenate([np.arange(10.0, 391.0, 20.0), np.arange(370.0, 9.0, -20.0)])
    xy = np.column_stack([x, np.where(np.arange(len(x)) < 20, -2.0, 2.0)])
    r = MapMatcher.from_tables(links, nodes, sigma=4.0).match("uturn", np.arange(len(x)) * 2.0, xy)
    assert r.edges == ["m0", "m1", "m1r", "m0r"]


def test_max_run_is_checked():
    links, nodes = line_tables([0.0, 100.0])
    with pytest.raises(TraceError, match="max_run"):
        MapMatcher.from_tables(links, nodes, max_run=0)
