"""The Beijing taxi benchmark reader, on a hand-written folder in the published layout."""

from pathlib import Path

import numpy as np
import pytest

from drive_irl.sources.beijing import (
    BeijingFormatError,
    read_beijing_network,
    read_beijing_paths,
    read_beijing_trajectories,
)

ROOT = Path(__file__).parent / "data" / "beijing_tiny"


def test_network_tables_units_and_way_attributes():
    net = read_beijing_network(ROOT)
    links = net.links.set_index("id")
    assert list(links.index) == ["0", "1", "2", "3", "4"]
    assert links.loc["0", "length"] == pytest.approx(100.0)  # file unit 0.1 -> 100 m
    # the negative sentinel length takes the nodes' straight-line distance
    assert links.loc["3", "length"] == pytest.approx(100.0)
    assert links.loc["3", "length_source"] == "coordinates"
    assert links.loc["0", "road_type"] == "primary" and links.loc["0", "speed"] == pytest.approx(60 / 3.6)
    assert links.loc["0", "major"] == 1.0
    assert links.loc["3", "road_type"] == "residential" and links.loc["3", "speed_source"] == "fallback"
    assert links.loc["4", "road_type"] == "residential"  # reverse direction of a way segment
    np.testing.assert_allclose(links["travel_time"], links["length"] / links["speed"])
    assert set(net.nodes.columns) >= {"id", "x", "y"}
    turns = net.turns()
    assert ("0", "1") in set(zip(turns["from"], turns["to"]))  # 0->1 then 1->0: a U-turn
    assert turns.loc[(turns["from"] == "0") & (turns["to"] == "1"), "uturn"].item() == 1.0


def test_paths_pair_with_trajectories_by_geometry():
    net = read_beijing_network(ROOT)
    traces = read_beijing_trajectories(ROOT / "manual_matched" / "beijing_tiny.coor.txt")
    assert traces["trace"].unique().tolist() == ["tiny/0", "tiny/1"]
    assert traces["x"].max() == pytest.approx(99.0)
    routes, errors = read_beijing_paths(ROOT / "manual_matched" / "beijing_tiny.txt", net, trajectories=traces)
    assert dict(zip(routes["id"], routes["edges"])) == {"tiny/0": "0 2", "tiny/1": "3 4"}
    assert errors["row"].tolist() == [1] and "fewer than two" in errors["reason"].item()


def test_bad_files_name_file_and_line(tmp_path):
    bad = tmp_path / "map"
    bad.mkdir()
    (bad / "vertexMap.txt").write_text("0 1 0 0\n1 2 x 0\n")
    (bad / "adjacentList.txt").write_text("2\n0 1 0.1\n")
    with pytest.raises(BeijingFormatError, match="vertexMap.txt"):
        read_beijing_network(tmp_path)
    (bad / "vertexMap.txt").write_text("0 1 0 0\n1 2 1 0\n")
    (bad / "adjacentList.txt").write_text("2\n0 5 0.1\n")
    with pytest.raises(BeijingFormatError, match=r"adjacentList.txt: line 2: dst node 5"):
        read_beijing_network(tmp_path)
    with pytest.raises(BeijingFormatError, match="unit_m"):
        read_beijing_network(ROOT, unit_m=float("nan"))
