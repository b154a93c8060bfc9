"""The parsed-network cache (issue 21): same network as parsing, keyed by content, arrays only, atomic."""

import zipfile
from pathlib import Path

import numpy as np
import pytest

from drive_irl.mdp import road_cache
from drive_irl.mdp.road_cache import cached_road_network, network_cache_dir
from drive_irl.mdp.roads import road_network

GRID = Path(__file__).resolve().parents[1] / "scenarios" / "routes" / "grid.net.xml"


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))


def same(a, b):
    assert a.edge_ids == b.edge_ids and a.n_edge_features == b.n_edge_features and a.meta == b.meta
    assert [s.__dict__ for s in a.feature_specs] == [s.__dict__ for s in b.feature_specs]
    for k in ("turn_from", "turn_to", "features", "edge_features", "length", "free_flow_time", "out_ptr"):
        np.testing.assert_array_equal(getattr(a, k), getattr(b, k), err_msg=k)


def test_second_load_comes_from_the_cache_and_equals_parsing(tmp_path, monkeypatch):
    net = tmp_path / "g.net.xml"
    net.write_bytes(GRID.read_bytes())
    parsed = road_network(net)
    first = cached_road_network(net)
    files = list(network_cache_dir().glob("net-*.npz"))
    assert len(files) == 1
    # the file holds arrays only: numpy refuses nothing with allow_pickle=False, and no .npy is an object array
    with np.load(files[0], allow_pickle=False) as z:
        assert all(z[k].dtype != object for k in z.files)

    def no_parse(*a, **k):
        raise AssertionError("parsed again")

    monkeypatch.setattr(road_cache, "road_network", no_parse)
    second = cached_road_network(net)
    same(parsed, first)
    same(parsed, second)
    # other options are other keys: they parse
    with pytest.raises(AssertionError, match="parsed again"):
        cached_road_network(net, vclass=None)


def test_changed_content_is_parsed_again_and_a_broken_cache_file_is_replaced(tmp_path):
    net = tmp_path / "g.net.xml"
    net.write_bytes(GRID.read_bytes())
    cached_road_network(net)
    f = next(network_cache_dir().glob("net-*.npz"))
    f.write_bytes(b"not a zip")
    again = cached_road_network(net)  # unreadable cache file: parsed and rewritten
    assert zipfile.is_zipfile(f)
    same(road_network(net), again)
    text = net.read_text().replace('length="', 'length="1', 1)  # a different network, same path
    net.write_text(text)
    assert len(list(network_cache_dir().glob("net-*.npz"))) == 1
    cached_road_network(net)
    assert len(list(network_cache_dir().glob("net-*.npz"))) == 2


def test_missing_file_raises_the_readers_error(tmp_path):
    from drive_irl.features.roads import NetworkError

    with pytest.raises(NetworkError, match="no such network file"):
        cached_road_network(tmp_path / "nope.net.xml")


def test_cli_start_up_imports_no_pandas():
    """Building the drive-irl parser (every command does) imports neither pandas nor the experiments."""
    import subprocess
    import sys

    code = ("import sys; from drive_irl.cli import build_parser; build_parser(); "
            "print(sorted(m for m in ('pandas', 'scipy', 'drive_irl.reproduce', 'drive_irl.reward') if m in sys.modules))")
    root = Path(__file__).resolve().parents[1]
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=root,
                         env={"PYTHONPATH": str(root), "PATH": ""}).stdout.strip()
    assert out == "[]"
    from drive_irl.cli.reproduce import EXPERIMENT_NAMES
    from drive_irl.reproduce import EXPERIMENTS

    assert tuple(sorted(EXPERIMENTS)) == EXPERIMENT_NAMES
