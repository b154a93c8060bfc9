"""The off-road hidden state of the map matcher (issue 17, eighth round): fixes in an unmapped parking area
beside a one-way road are explained as off the map, not by a loop the driver never drove; the decoded route
skips the stretch. Small synthetic networks; each test also checks what the model without the state did."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from drive_irl.sources.traces import FIX_STATUS, MapMatcher, TraceError


def parking_tables() -> tuple[pd.DataFrame, pd.DataFrame]:
    """A one-way street a -> b -> c along y = 0, and a one-way loop b -> d -> e -> b south of it whose last leg
    e -> b runs north along x = 200 (the only road near the parking area at x = 205, y = -10 .. -80)."""
    nodes = pd.DataFrame({"id": list("abcde"), "x": [0.0, 200.0, 400.0, 320.0, 200.0],
                          "y": [0.0, 0.0, 0.0, -120.0, -120.0]})
    links = pd.DataFrame({"id": ["ab", "bc", "bd", "de", "eb"], "from_node": list("abbde"),
                          "to_node": list("bcdeb")})
    return links, nodes


def parking_trace() -> tuple[np.ndarray, np.ndarray]:
    """Along a -> b, into the parking area 5 m east of leg e -> b (south, against its direction, and back
    north, 5 m/s), then on along b -> c; on the road one fix a second, 10 m apart."""
    road_in = np.column_stack([np.arange(10.0, 191.0, 10.0), np.zeros(19)])
    ys = (-10.0, -25.0, -40.0, -55.0, -70.0, -80.0, -70.0, -55.0, -40.0, -25.0, -10.0)
    lot = np.array([[205.0, y] for y in ys])
    road_out = np.column_stack([np.arange(215.0, 391.0, 10.0), np.zeros(18)])
    xy = np.vstack([road_in, lot, road_out])
    dt = np.r_[np.ones(len(road_in)), np.full(len(lot), 3.0), np.ones(len(road_out) - 1)]  # 5 m/s in the lot
    return np.concatenate([[0.0], np.cumsum(dt)]), xy


def test_parking_area_is_off_road_not_a_loop():
    links, nodes = parking_tables()
    t, xy = parking_trace()
    r = MapMatcher.from_tables(links, nodes, sigma=5.0, beta=2.0).match("park", t, xy)
    assert r.edges == ["ab", "bc"]
    status = r.points["status"].to_numpy()
    lot = slice(19, 30)
    assert r.counts["offroad"] >= 3 and (status[lot] != "matched").sum() >= 3
    assert (status[:15] == "matched").all() and (status[-12:] == "matched").all()  # the road stays on the road
    assert "offroad" in FIX_STATUS and r.points["distance"].notna().all()  # every fix placed on the route
    # Without the off-road state the same fixes are explained by driving the loop b -> d -> e -> b.
    plain = MapMatcher.from_tables(links, nodes, sigma=5.0, beta=2.0, offroad=None).match("park", t, xy)
    assert {"bd", "de", "eb"} <= set(plain.edges) and plain.counts["offroad"] == 0


def test_off_road_is_not_used_on_a_clean_trace():
    """Noisy fixes along the street (sigma and beta estimated): nothing is off-road, the route is the street."""
    links, nodes = parking_tables()
    x = np.arange(10.0, 391.0, 10.0)
    rng = np.random.default_rng(0)
    xy = np.column_stack([x, np.zeros_like(x)]) + rng.normal(0.0, 3.0, (len(x), 2))
    r = MapMatcher.from_tables(links, nodes).match("clean", np.arange(len(x), dtype=float), xy)
    assert r.edges == ["ab", "bc"] and r.counts["offroad"] == 0


def test_fast_moves_are_not_off_road():
    """The same fixes crossed at 15 m/s (one a second): faster than a car moves off the map, so the lot's fixes
    are explained on the roads, not off-road (at 5 m/s they were)."""
    links, nodes = parking_tables()
    _, xy = parking_trace()
    r = MapMatcher.from_tables(links, nodes, sigma=5.0, beta=2.0).match("fast", np.arange(len(xy), dtype=float), xy)
    assert (r.points["status"].to_numpy()[19:30] != "offroad").all()
    slow = MapMatcher.from_tables(links, nodes, sigma=5.0, beta=2.0, offroad_speed=20.0).match(
        "fast", np.arange(len(xy), dtype=float), xy)
    assert (slow.points["status"].to_numpy()[19:30] == "offroad").sum() >= 3


def test_trace_ending_in_the_parking_area_ends_at_the_road():
    """The trip ends in the lot: the route ends where the car left the road (ab, or the start of bd next to the
    lot), with no loop around it, and the last fixes are reported off-road."""
    links, nodes = parking_tables()
    t, xy = parking_trace()
    r = MapMatcher.from_tables(links, nodes, sigma=5.0, beta=2.0).match("end", t[:30], xy[:30])
    assert r.edges[0] == "ab" and not {"de", "eb"} & set(r.edges) and r.counts["offroad"] >= 3
    status = r.points["status"].to_numpy()
    assert (status[-3:] == "offroad").all() and r.points["distance"].notna().all()  # the lot's last fixes


def test_offroad_options_are_checked():
    links, nodes = parking_tables()
    with pytest.raises(TraceError, match="offroad"):
        MapMatcher.from_tables(links, nodes, offroad=float("nan"))
    with pytest.raises(TraceError, match="offroad_cost"):
        MapMatcher.from_tables(links, nodes, offroad_cost=-1.0)


def test_cli_offroad_options(tmp_path, capsys):
    """`traces match --offroad 0` turns the state off (the loop comes back); a bad value is refused before any
    output is written."""
    from drive_irl.cli import main

    links, nodes = parking_tables()
    t, xy = parking_trace()
    links.to_csv(tmp_path / "links.csv", index=False)
    nodes.to_csv(tmp_path / "nodes.csv", index=False)
    pd.DataFrame({"trace": "p", "t": t, "x": xy[:, 0], "y": xy[:, 1]}).to_csv(tmp_path / "tr.csv", index=False)
    base = ["traces", "match", "--links", str(tmp_path / "links.csv"), "--nodes", str(tmp_path / "nodes.csv"),
            "--traces", str(tmp_path / "tr.csv"), "--sigma", "5", "--beta", "2"]
    assert main([*base, "--out", str(tmp_path / "on.csv")]) == 0
    on = pd.read_csv(tmp_path / "on.csv", dtype={"id": str})
    assert on["edges"].iloc[0].split() == ["ab", "bc"] and on["offroad"].iloc[0] >= 3
    assert main([*base, "--out", str(tmp_path / "off.csv"), "--offroad", "0"]) == 0
    off = pd.read_csv(tmp_path / "off.csv", dtype={"id": str})
    assert {"bd", "de", "eb"} <= set(off["edges"].iloc[0].split()) and off["offroad"].iloc[0] == 0
    capsys.readouterr()
    assert main([*base, "--out", str(tmp_path / "bad.csv"), "--offroad-speed", "-1"]) == 2
    assert "--offroad-speed" in capsys.readouterr().err and not (tmp_path / "bad.csv").exists()
