"""Transfer evaluation in SUMO: the whole command line (collect sumo-ego -> fit -> evaluate transfer sumo:NAME)
on the tiny scenario, and the refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from drive_irl.cli import main
from drive_irl.evaluate.transfer import TransferError, evaluate_transfer
from drive_irl.features.driving import feature_specs
from drive_irl.reward import Reward
from drive_irl.schema import read_table
from drive_irl.sources.highway import ScenarioError


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))


@pytest.mark.slow  # about 10 s idle (SUMO runs); CI runs it in make test-slow
def test_cli_end_to_end_on_tiny_writes_report_plots_and_transfer_json(tmp_path, capsys):
    demos, rewards, out = tmp_path / "demos.parquet", tmp_path / "rewards", tmp_path / "rep"
    assert main(["collect", "sumo-ego", "--scenario", "sumo:tiny", "--style", "speedy", "--episodes", "2",
                 "--explore-episodes", "2", "--out", str(demos)]) == 0
    df = read_table(demos)
    assert set(df["style"]) == {"speedy", "explore"}
    assert df.attrs["drive_irl"]["true_weights"]["speedy"]["speed"] == 3.0
    assert main(["fit", "--demos", str(demos), "--out", str(rewards)]) == 0
    assert main(["evaluate", "transfer", "--reward", str(rewards / "speedy.json"), "--scenario", "sumo:tiny",
                 "--episodes", "2", "--explore-episodes", "2", "--out", str(out)]) == 0
    res = json.loads((out / "transfer.json").read_text())
    assert res["scenario"]["env_id"] == "sumo" and res["scenario"]["name"] == "tiny"
    by = res["summary"]["speedy"]
    assert set(by) == {"expert", "learned", "bc", "default"}  # BC found the demos through the reward's provenance
    for d in ("learned", "bc", "default"):
        assert by[d]["episodes"] == 2 and "evd" in by[d] and "headway_w1" in by[d]
    assert by["expert"]["evd"]["mean"] == 0.0
    assert res["settings"]["default_label"] == "default driver (SUMO)"
    assert res["settings"]["ego"]["speed_mode"] == 6
    assert {"learned_beats_bc_on_evd", "collision_within_10pts"} <= set(res["targets"]["speedy"])
    seeds = {(e["driver"], e["seed"]) for e in res["episodes"]}
    assert {s for d, s in seeds if d == "learned"} == {s for d, s in seeds if d == "default"}  # same traffic seeds
    for f in ("report.md", "metrics.png", "headway_hist.png", "speed_hist.png", "trajectories.parquet"):
        assert (out / f).exists(), f
    assert "sumo, config" in (out / "report.md").read_text()
    # a deep MaxEnt reward goes through the same commands: its network plans the SUMO ego too
    assert main(["fit", "--demos", str(demos), "--method", "deep", "--hidden", "4", "--iterations", "5",
                 "--out", str(tmp_path / "deep")]) == 0
    assert main(["evaluate", "transfer", "--reward", str(tmp_path / "deep" / "speedy.json"), "--scenario",
                 "sumo:tiny", "--episodes", "2", "--explore-episodes", "2", "--drivers", "expert,learned",
                 "--out", str(tmp_path / "rep-deep")]) == 0
    deep = json.loads((tmp_path / "rep-deep" / "transfer.json").read_text())
    assert deep["summary"]["speedy"]["learned"]["episodes"] == 2 and deep["learned_weights"]["speedy"] is None
    assert deep["settings"]["learned_model"] == "refined"


def test_reward_whose_features_do_not_match_is_refused_before_any_simulation(tmp_path):
    r = Reward("driving", feature_specs(["speed", "headway"]), np.array([1.0, 1.0]))
    with pytest.raises(TransferError, match=r"missing feature\(s\) \['right_lane', 'collision', 'lane_change', 'accel'\]"):
        evaluate_transfer({"speedy": r}, "sumo:tiny", episodes=1, progress=False)
    with pytest.raises(ScenarioError, match="unknown SUMO scenario 'nope'"):
        evaluate_transfer({"speedy": r}, "sumo:nope", episodes=1, progress=False)
