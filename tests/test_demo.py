"""The main job on a tiny scenario: the run folder, and the same numbers with or without dask workers."""

import json

import pandas as pd
import pytest

from drive_irl.demo import run_demo
from drive_irl.schema import read_table


@pytest.fixture(autouse=True)
def cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def test_demo_writes_its_folder_and_workers_do_not_change_the_results(tmp_path):
    pytest.importorskip("dask.distributed")
    kw = dict(scenario="tiny", styles=("speedy", "cautious"), episodes=3, heldout=2, explore_episodes=3,
              transfer=None, bayesian=False,
              log=lambda s: None)
    serial = run_demo(tmp_path / "serial", workers=1, **kw)
    parallel = run_demo(tmp_path / "parallel", workers=2, **kw)
    for name in ("report.md", "summary.json", "demos.parquet", "heldout.parquet", "rewards/speedy.json",
                 "weights.png"):
        assert (tmp_path / "serial" / name).exists(), name
    assert not list(tmp_path.glob(".serial.*"))  # the temporary folder was published, not left behind
    pd.testing.assert_frame_equal(read_table(tmp_path / "parallel" / "demos.parquet"),
                                  read_table(tmp_path / "serial" / "demos.parquet"))
    for style, s in serial["styles"].items():
        p = parallel["styles"][style]
        assert p["learned_weights"] == pytest.approx(s["learned_weights"])
        assert p["feature_count_rel_error"] == pytest.approx(s["feature_count_rel_error"])
    saved = json.loads((tmp_path / "serial" / "summary.json").read_text())
    assert set(saved["styles"]) == {"speedy", "cautious"}
