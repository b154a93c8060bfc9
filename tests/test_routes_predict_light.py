"""``drive-irl routes predict`` on XML without pandas: the same files as the chunked path, and no heavy imports."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.irl.routes import make_reward
from drive_irl.mdp import route_search as rs
from drive_irl.mdp.roads import grid_network, road_network
from drive_irl.route_table import quoteattr, read_route_records, read_routes

ROOT = Path(__file__).resolve().parents[1]
GRID = ROOT / "scenarios" / "routes" / "grid.net.xml"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("light")
    net = road_network(GRID)
    w = np.zeros(len(net.feature_names))
    w[net.feature_names.index("free_flow_time")] = 1.0
    w[net.feature_names.index("turn_left")] = 2.0
    make_reward(net, w, method="fastest", horizon=None, l2=0.0).save(tmp / "model.json")
    ids = net.edge_ids
    rng = np.random.default_rng(0)
    lines = ['<routes>', '  <vType id="car"/>']
    for k in range(40):
        a, b = rng.integers(0, net.n_states, 2)
        lines.append(f'  <trip id="t{k}" depart="{k}.00" from="{ids[a]}" to="{ids[b]}" type="car" departLane="best"/>')
    lines.append(f'  <trip id="bad" depart="1" from="nope" to="{ids[0]}"/>')
    lines.append(f'  <vehicle id="veh &amp; co" depart="3"><route edges="{ids[0]}  {ids[5]}"/></vehicle>')
    lines.append(f'  <trip id="via" depart="4" from="{ids[1]}" to="{ids[9]}" via=" {ids[3]} "/>')
    lines.append("</routes>")
    (tmp / "trips.xml").write_text("\n".join(lines) + "\n")
    return tmp


def predict(files, out, *extra):
    return main(["routes", "predict", "--net", str(GRID), "--model", str(files / "model.json"), "--trips",
                 str(files / "trips.xml"), "--out", str(out), "--quiet", "--force", *extra])


def test_light_path_writes_the_chunked_paths_files(files, monkeypatch, tmp_path):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))
    light, chunked = tmp_path / "light.rou.xml", tmp_path / "chunked.rou.xml"
    assert predict(files, light) == 0
    assert not (tmp_path / "light.rou.xml.parts").exists()
    assert predict(files, chunked, "--chunk-size", "7") == 0  # more rows than a chunk: the pandas path
    assert light.read_bytes() == chunked.read_bytes()
    assert (tmp_path / "light.rou.xml.errors.csv").read_bytes() == (tmp_path / "chunked.rou.xml.errors.csv").read_bytes()
    pred = read_routes(light)
    assert len(pred) == 42 and "bad" not in set(pred["id"])
    assert json.loads(pred.set_index("id").loc["t0", "attributes"]) == {"departLane": "best"}
    assert "nope" in (tmp_path / "light.rou.xml.errors.csv").read_text()


def test_records_match_the_table_reader(files):
    rows = read_route_records(files / "trips.xml")
    table = read_routes(files / "trips.xml")
    assert [r["id"] for r in rows] == table["id"].tolist()
    for c in ("edges", "via", "from", "to", "depart", "type", "attributes"):
        got = [r[c] for r in rows]
        want = [None if pd.isna(v) else str(v) for v in table[c]]
        assert got == want, c


def test_records_reader_checks_ids(tmp_path):
    p = tmp_path / "dup.xml"
    p.write_text('<routes><trip id="a" from="x" to="y"/><trip id="a" from="x" to="y"/></routes>')
    from drive_irl.route_table import RouteFileError

    with pytest.raises(RouteFileError, match="row 1: id 'a' appears more than once"):
        read_route_records(p)


def test_quoteattr_matches_saxutils():
    from xml.sax.saxutils import quoteattr as sax

    for s in ["", "a", 'say "hi"', "it's", "both ' and \"", "a&b<c>d", "line\nbreak\ttab\r"]:
        assert quoteattr(s) == sax(s)


def test_heap_dijkstra_gives_csgraphs_routes(monkeypatch):
    net = grid_network(6, seed=2)
    c = np.random.default_rng(5).uniform(0.5, 2.0, net.n_turns)
    o, d = np.random.default_rng(6).integers(0, net.n_states, (2, 200))
    monkeypatch.setattr(rs, "HEAP_MAX_WORK", 0)
    ref = rs.dijkstra_routes(net, c, o, d)
    monkeypatch.setattr(rs, "HEAP_MAX_WORK", 10**12)
    got = rs.dijkstra_routes(net, c, o, d)
    assert all(np.array_equal(a, b) for a, b in zip(ref, got))


def test_warm_predict_imports_no_pandas_scipy_or_jsonschema(files, tmp_path):
    code = ("import sys; from drive_irl.cli import main; "
            f"rc = main(['routes', 'predict', '--net', {str(GRID)!r}, '--model', {str(files / 'model.json')!r}, "
            f"'--trips', {str(files / 'trips.xml')!r}, '--out', {str(tmp_path / 'p.rou.xml')!r}, '--quiet', '--force']); "
            "print(rc, sorted(m for m in ('pandas', 'scipy', 'jsonschema') if m in sys.modules))")
    env = dict(os.environ, PYTHONPATH=str(ROOT), DRIVE_IRL_CACHE=str(tmp_path / "cache"))
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT,
                           env=env).stdout.strip().splitlines()[-1] for _ in range(2)]
    assert runs[1] == "0 []", runs  # the second run: network and model checks from the cache
