"""The main job on a tiny scenario: the run folder, and the same numbers with or without dask workers."""

import json

import pandas as pd
import pytest

from drive_irl.demo import run_demo
from drive_irl.schema import read_table


@pytest.fixture(autouse=True)
def cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


KW = {"scenario": "tiny", "styles": ("speedy", "cautious"), "episodes": 3, "heldout": 2, "explore_episodes": 3,
      "transfer": None, "bayesian": False}


def test_demo_writes_its_folder_and_says_where_the_report_is(tmp_path):
    lines = []
    run_demo(tmp_path / "serial", workers=1, log=lines.append, **KW)
    for name in ("report.md", "summary.json", "demos.parquet", "heldout.parquet", "rewards/speedy.json",
                 "weights.png", "behaviour.png", "feature_counts.png"):
        assert (tmp_path / "serial" / name).exists(), name
    assert not list(tmp_path.glob(".serial.*"))  # the temporary folder was published, not left behind
    # the last line says where the report is and how long the run took
    assert lines[-1].startswith("done in ") and lines[-1].endswith(f"report: {tmp_path / 'serial' / 'report.md'}")
    report = (tmp_path / "serial" / "report.md").read_text()
    assert "## How the styles drive" in report and "| speedy | expert |" in report
    saved = json.loads((tmp_path / "serial" / "summary.json").read_text())
    assert set(saved["styles"]) == {"speedy", "cautious"}
    assert saved["styles"]["speedy"]["behaviour"]["expert"]["mean_speed"] > 0


def test_world_model_on_workers_is_the_serial_one():
    """Exploration and refinement in chunks on a client give the same table (fast: an in-process client)."""
    pytest.importorskip("dask.distributed")
    from drive_irl.parallel import close_client, dask_client
    from drive_irl.sources.highway import load_scenario, load_style, world_model

    sc, st = load_scenario("tiny"), load_style("speedy")
    kw = {"episodes": 5, "refine_styles": [st], "refine_episodes": 2, "cache": False}  # 5: two chunks of 4 and 1
    _, serial = world_model(sc, **kw)
    client = dask_client(workers=2, processes=False)
    try:
        _, chunked = world_model(sc, client=client, **kw)
    finally:
        close_client(client)
    pd.testing.assert_frame_equal(chunked, serial)


@pytest.mark.slow  # two demo runs and a process cluster; the two fast tests above cover folder and chunking
def test_workers_do_not_change_the_demo_results(tmp_path, monkeypatch):
    pytest.importorskip("dask.distributed")
    serial = run_demo(tmp_path / "serial", workers=1, log=lambda s: None, **KW)
    # an empty cache: the parallel run explores and refines its world model on the workers, in chunks
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache-parallel"))
    parallel = run_demo(tmp_path / "parallel", workers=2, log=lambda s: None, **KW)
    assert list((tmp_path / "cache-parallel").glob("world-tiny-*.parquet"))
    pd.testing.assert_frame_equal(read_table(tmp_path / "parallel" / "demos.parquet"),
                                  read_table(tmp_path / "serial" / "demos.parquet"))
    for style, s in serial["styles"].items():
        p = parallel["styles"][style]
        assert p["learned_weights"] == pytest.approx(s["learned_weights"])
        assert p["feature_count_rel_error"] == pytest.approx(s["feature_count_rel_error"])


def test_report_never_shows_an_unconverged_posterior_as_a_result():
    from drive_irl.demo import ESS_MIN, RHAT_MAX, _bayesian_lines

    def post(rhat, ess):
        return {"weights": {"speed": {"mean": 0.8, "lo": 0.2, "hi": 1.4}}, "normalised_mean": {"speed": 0.9},
                "max_rhat": rhat, "min_ess": ess, "alpha_times_norm": {"mean": 3.1}}

    summary = {"styles": {"a": {"true_weights": {"speed": 3.0}}, "b": {"true_weights": {"speed": 3.0}},
                          "c": {"true_weights": {"speed": 3.0}}},
               "bayesian": {"a": {"posterior": post(1.405, 4.0), "cosine_mean": 0.9},
                            "b": {"posterior": post(RHAT_MAX, ESS_MIN), "cosine_mean": 0.99},
                            "c": {"posterior": {"weights": None}, "cosine_mean": None}}}
    text = "\n".join(_bayesian_lines(summary))
    assert "**a: WARNING - not converged (max R-hat 1.405, min ESS 4)" in text
    assert "**b**: converged" in text and "b: WARNING" not in text
    assert "**c: WARNING - not converged" in text  # no diagnostics at all is not convergence
    assert "only alpha x theta is identified" in text  # the scale of the posterior means is explained


def test_demo_cli_refuses_bad_options_before_writing_anything(tmp_path, capsys):
    from drive_irl.cli import main

    for args, msg in ((["--episodes", "0"], "--episodes must be >= 1, got 0"),
                      (["--full", "--heldout", "-1"], "--heldout must be >= 1, got -1"),
                      (["--styles", ","], "--styles: expected comma-separated style names")):
        assert main(["demo", "--out", str(tmp_path / "run"), *args]) == 2
        assert msg in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
