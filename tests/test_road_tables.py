"""Road networks from link / turn / node tables, through fit, predict, evaluate and export; OSM via netconvert."""

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.evaluate.routes import routes_to_table, simulate_population
from drive_irl.features.road_tables import NetworkTableError, split_unit
from drive_irl.irl.routes import fit_routes, prepare_demos
from drive_irl.mdp.roads import RouteError, grid_network, road_network, road_network_from_tables
from drive_irl.reward import load_reward
from drive_irl.route_table import read_routes

DATA = Path(__file__).parent / "data"


def _tables(n=4):
    """A grid city written as plain tables (what a GIS export looks like), plus its node coordinates."""
    g = grid_network(n, seed=3)
    ids = np.array(g.edge_ids)
    links = pd.DataFrame({
        "id": ids,
        "from_node": [e.split("_")[0][1:] for e in ids],
        "to_node": [e.split("_")[1] for e in ids],
        "length": g.length,
        "speed": g.length / g.free_flow_time,
        "travel_time[min]": g.free_flow_time / 60.0,
        "major": (g.free_flow_time < g.length / 10.0).astype(float),
        "road_type": np.where(g.free_flow_time < g.length / 10.0, "primary", "residential"),
    })
    left = g.features[:, g.feature_names.index("turn_left")]
    turns = pd.DataFrame({"from": ids[g.turn_from], "to": ids[g.turn_to], "left_turn": left})
    k = np.arange(n * n)
    nodes = pd.DataFrame({"id": k.astype(str), "x": (k % n) * 100.0, "y": (k // n) * 100.0})
    return links, turns, nodes


def test_split_unit():
    assert split_unit("travel_time[min]") == ("travel_time", "min")
    assert split_unit("length") == ("length", "m")
    assert split_unit("angle [rad]") == ("angle", "rad")


def test_network_from_tables_features_units_and_baselines():
    links, turns, nodes = _tables()
    net = road_network_from_tables(links, turns, nodes)
    # default: numeric columns but speed, plus the link constant; link features first, then turn features
    assert net.feature_names == ["length", "travel_time", "major", "link_constant", "left_turn"]
    units = {f.name: f.unit for f in net.feature_specs}
    assert units["travel_time"] == "min" and units["length"] == "m" and units["link_constant"] == "count"
    src = {s["name"]: s for s in net.meta["feature_sources"]}
    assert src["travel_time"]["column"] == "travel_time[min]" and src["left_turn"]["table"] == "turns"
    # the fastest baseline is in seconds whatever the header's unit
    np.testing.assert_allclose(net.free_flow_time, links["travel_time[min]"].to_numpy() * 60.0)
    # a turn's features are the entered link's, then its own
    t = 5
    to = net.turn_to[t]
    assert net.features[t, 0] == pytest.approx(links["length"].iloc[to])
    assert net.features[t, 3] == 1.0
    assert net.meta["geometry"].shape == (net.n_states, 2, 2)
    chosen = road_network_from_tables(links, turns, features=["travel_time", "left_turn"])
    assert chosen.feature_names == ["travel_time", "left_turn"]


def test_turns_derived_from_nodes_and_lengths_from_coordinates():
    links, _, nodes = _tables(3)
    net = road_network_from_tables(links.drop(columns=["length"]), None, nodes, features=["travel_time"])
    assert net.meta["turns"] == "turns derived from the links' nodes"
    np.testing.assert_allclose(net.length, 100.0)  # straight lines between grid nodes
    # every pair of links meeting at a node, U-turns included
    assert net.n_turns == sum((links["from_node"] == v).sum() for v in links["to_node"])


def test_csv_and_parquet_give_the_same_network(tmp_path):
    links, turns, _nodes = _tables()
    links.to_csv(tmp_path / "l.csv", index=False)
    turns.to_csv(tmp_path / "t.csv", index=False)
    links.to_parquet(tmp_path / "l.parquet")
    turns.to_parquet(tmp_path / "t.parquet")
    a = road_network_from_tables(tmp_path / "l.csv", tmp_path / "t.csv")
    b = road_network_from_tables(tmp_path / "l.parquet", tmp_path / "t.parquet")
    c = road_network_from_tables(links, turns)
    assert a.edge_ids == b.edge_ids == c.edge_ids
    np.testing.assert_array_equal(a.features, b.features)
    np.testing.assert_array_equal(a.features, c.features)


@pytest.mark.parametrize("edit, match", [
    (lambda L, T: (L, pd.concat([T, pd.DataFrame({"from": ["nope"], "to": [T["to"].iloc[0]], "left_turn": [0.0]})])),
     r"line \d+: turn 'nope' -> .*link 'nope' \(column 'from'\) is not in"),
    (lambda L, T: (pd.concat([L, L.iloc[[2]]]), T), r"duplicate link id .* \(first at line 4\)"),
    (lambda L, T: (L.assign(major=np.r_[-1.0, L["major"].to_numpy()[1:]]), T), r"line 2: link column 'major' is -1.0"),
    (lambda L, T: (L.assign(length=np.r_[np.inf, L["length"].to_numpy()[1:]]), T), r"line 2: link column 'length'"),
    (lambda L, T: (L, pd.concat([T, T.iloc[[0]]])), r"is listed twice"),
    (lambda L, T: (L.drop(columns=["id"]), T), r"missing column 'id'"),
])
def test_bad_tables_are_named_errors(tmp_path, edit, match):
    links, turns, _ = _tables(3)
    L, T = edit(links, turns)
    L.to_csv(tmp_path / "links.csv", index=False)
    T.to_csv(tmp_path / "turns.csv", index=False)
    with pytest.raises(NetworkTableError, match=match):
        road_network_from_tables(tmp_path / "links.csv", tmp_path / "turns.csv")


def test_unknown_feature_and_non_numeric_feature():
    links, turns, _ = _tables(3)
    with pytest.raises(NetworkTableError, match=r"\['lanes'\] are not columns"):
        road_network_from_tables(links, turns, features=["lanes"])
    with pytest.raises(NetworkTableError, match="'road_type' is not numeric"):
        road_network_from_tables(links, turns, features=["road_type"])


def test_route_with_unlisted_turn_names_route_and_links():
    links, turns, _ = _tables(3)
    net = road_network_from_tables(links, turns.iloc[1:])  # drop one listed turn
    a, b = turns["from"].iloc[0], turns["to"].iloc[0]
    table = pd.DataFrame({"id": ["r7"], "edges": [f"{a} {b}"]})
    with pytest.raises(RouteError, match=f"route 'r7' uses the turn '{a}' -> '{b}', which is not listed"):
        prepare_demos(net, table)


def test_fit_on_tables_records_feature_sources_in_the_reward(tmp_path):
    links, turns, nodes = _tables()
    net = road_network_from_tables(links, turns, nodes)
    w = np.array([0.0, 1.5, 0.0, 0.8, 1.0])
    _o, _d, R = simulate_population(net, w, 60, seed=1, min_hops=3)
    fit = fit_routes(net, routes_to_table(net, R), max_iter=20)
    fit.reward.save(tmp_path / "m.json")
    js = json.loads((tmp_path / "m.json").read_text())
    mdp = js["mdp"]
    assert mdp["network"] == "tables" and mdp["features"] == net.feature_names
    assert {"name": "travel_time", "table": "links", "column": "travel_time[min]", "unit": "min"}.items() <= \
        mdp["feature_sources"][1].items()
    assert fit.reward.weight_dict()["travel_time"] > fit.reward.weight_dict()["length"]


def test_cli_tables_fit_predict_evaluate_export(tmp_path, capsys):
    links, turns, nodes = _tables()
    for name, df in (("links", links), ("turns", turns), ("nodes", nodes)):
        df.to_csv(tmp_path / f"{name}.csv", index=False)
    net = road_network_from_tables(links, turns, nodes)
    w = np.array([0.0, 1.5, 0.0, 0.8, 1.0])
    _o, _d, R = simulate_population(net, w, 80, seed=2, min_hops=3)
    routes_to_table(net, R[:60]).to_csv(tmp_path / "train.csv", index=False)
    routes_to_table(net, R[60:]).to_csv(tmp_path / "test.csv", index=False)
    netopts = ["--links", str(tmp_path / "links.csv"), "--turns", str(tmp_path / "turns.csv"),
               "--nodes", str(tmp_path / "nodes.csv")]
    assert main(["routes", "fit", *netopts, "--features", "travel_time,link_constant,left_turn",
                 "--routes", str(tmp_path / "train.csv"), "--out", str(tmp_path / "m.json"), "--quiet",
                 "--max-iter", "15"]) == 0
    model = load_reward(tmp_path / "m.json")
    assert model.feature_names == ["travel_time", "link_constant", "left_turn"]
    # predict / evaluate take the model's features without --features
    assert main(["routes", "predict", *netopts, "--model", str(tmp_path / "m.json"), "--trips",
                 str(tmp_path / "test.csv"), "--out", str(tmp_path / "pred.csv"), "--quiet"]) == 0
    assert len(read_routes(tmp_path / "pred.csv")) == 20
    capsys.readouterr()
    assert main(["routes", "evaluate", *netopts, "--model", str(tmp_path / "m.json"), "--observed",
                 str(tmp_path / "test.csv"), "--json", str(tmp_path / "ev.json")]) == 0
    out = capsys.readouterr().out
    assert "LL/turn" in out and "baseline_fastest" in out
    ev = json.loads((tmp_path / "ev.json").read_text())
    assert ev["model"]["mean_log_likelihood"] < 0 and ev["model"]["log_likelihood_per_decision"] < 0
    assert 0 <= ev["baseline_fastest"]["mean_iou"] <= 1
    assert main(["export", "--reward", str(tmp_path / "m.json"), "--format", "cost-table", *netopts,
                 "--out", str(tmp_path / "costs.csv")]) == 0
    ct = pd.read_csv(tmp_path / "costs.csv", dtype={"from": str, "to": str})
    assert len(ct) == net.n_turns and (ct["cost"] > 0).all()
    # SUMO edge weights need a SUMO network: a clean one-line error
    assert main(["export", "--reward", str(tmp_path / "m.json"), "--format", "sumo-weights", *netopts,
                 "--out", str(tmp_path / "w.xml")]) == 2
    assert "needs a SUMO network" in capsys.readouterr().err
    assert not (tmp_path / "w.xml").exists()
    # both network forms at once is refused before anything is written
    assert main(["routes", "fit", "--net", "x.net.xml", *netopts, "--routes", str(tmp_path / "train.csv"),
                 "--out", str(tmp_path / "m2.json")]) == 2
    assert not (tmp_path / "m2.json").exists()


def _netconvert() -> str | None:
    try:
        import sumo

        p = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
        return str(p) if p.exists() else shutil.which("netconvert")
    except ImportError:
        return shutil.which("netconvert")


@pytest.mark.skipif(_netconvert() is None, reason="netconvert (eclipse-sumo) not installed")
def test_openstreetmap_through_netconvert(tmp_path):
    out = tmp_path / "osm.net.xml"
    r = subprocess.run([_netconvert(), "--osm-files", str(DATA / "tiny.osm"), "-o", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    net = road_network(out)
    assert net.n_states == 22  # 6 ways, 12 segments, two-way but the one-way street's 2
    assert {"length_highway.primary", "length_highway.residential"} <= set(net.feature_names)
    g = np.zeros(len(net.feature_names))
    g[net.feature_names.index("free_flow_time")] = 2.0
    g[net.feature_names.index("turn_left")] = 0.5
    _o, _d, R = simulate_population(net, g, 30, seed=0, min_hops=2)
    fit = fit_routes(net, routes_to_table(net, R), max_iter=10)
    assert fit.diagnostics["final_loss"] < fit.curve["loss"].iloc[0]
