"""The closed-loop SUMO ego: it follows its meta-actions, records schema rows with side gaps, collides when it
drives into traffic, refuses bad scenario files, and keeps failed episodes."""

from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest

from drive_irl.schema import ACTIONS, SIDE_COLUMNS, validate
from drive_irl.sources.highway import ScenarioError
from drive_irl.sources.sumo_ego import (
    SumoEgo,
    collect_sumo,
    drive_sumo,
    is_sumo_scenario,
    load_sumo_scenario,
    rollout_sumo,
    rollout_table,
)

A = {a: i for i, a in enumerate(ACTIONS)}
TINY_CFG = (Path(__file__).resolve().parents[1] / "scenarios" / "sumo" / "tiny_motorway" / "tiny_motorway.sumocfg")


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))


def _run(sc, actions, seed=0, default=False):
    ego = SumoEgo(sc, default_driver=default)
    try:
        seq = list(actions)
        pol = None if default else (lambda row, rng: A[seq[min(int(row["t"]), len(seq) - 1)]])
        return rollout_sumo(ego, pol, seed=seed, episode=0, style="test")
    finally:
        ego.close()


def test_faster_raises_speed_and_slower_lowers_it_one_grid_step_per_period():
    sc = dataclasses.replace(load_sumo_scenario("sumo:tiny"), depart_speed=20.0)
    rows = _run(sc, ["FASTER", "FASTER", "SLOWER", "IDLE"] + ["IDLE"] * 4)
    v = [r["speed"] for r in rows]
    assert v[0] == pytest.approx(20.0, abs=0.01)
    assert v[1] == pytest.approx(25.0, abs=0.01) and v[2] == pytest.approx(30.0, abs=0.01)
    assert v[3] == pytest.approx(25.0, abs=0.01) and v[4] == pytest.approx(25.0, abs=0.01)
    assert [r["action"] for r in rows[:3]] == ["FASTER", "FASTER", "SLOWER"]
    assert rows[-1]["action"] is None and rows[-1]["t"] == pytest.approx(sc.duration)


def test_lane_left_changes_lane_and_a_change_towards_no_lane_is_ignored():
    sc = dataclasses.replace(load_sumo_scenario("sumo:tiny"), depart_lane="0")
    rows = _run(sc, ["LANE_RIGHT", "LANE_LEFT", "IDLE", "LANE_LEFT", "LANE_LEFT", "IDLE"])
    lanes = [r["lane"] for r in rows]
    assert lanes[:6] == [0, 0, 1, 1, 2, 2]  # right of lane 0: nothing; then one lane per LANE_LEFT; 3 lanes
    assert all(r["lanes"] == 3 for r in rows)
    assert np.isnan(rows[0]["right_lead_gap"]) and np.isnan(rows[0]["right_follow_gap"])  # no lane to the right
    assert np.isnan(rows[4]["left_lead_gap"]) and np.isnan(rows[4]["left_follow_gap"])  # lane 2 is the leftmost


def test_rows_validate_with_side_gaps_in_traffic():
    sc = dataclasses.replace(load_sumo_scenario("sumo:motorway"), duration=10.0)
    rows = _run(sc, ["IDLE"], seed=3)
    df = validate(rollout_table(rows), source="test")
    for c in SIDE_COLUMNS:
        assert c.name in df.columns
    side = df[[c.name for c in SIDE_COLUMNS]].to_numpy(float)
    assert np.isfinite(side).any(), "the motorway has neighbours in the adjacent lanes"
    ok = side[np.isfinite(side)]
    assert (ok >= 0).all() and (ok <= 200).all()
    assert df["gap"].notna().any() and (df["gap"].dropna() <= 200).all()
    assert df["accel"].iloc[:-1].notna().all()


def test_ego_that_keeps_accelerating_collides_and_the_episode_ends_there_sumo_driver_does_not():
    sc = dataclasses.replace(load_sumo_scenario("sumo:motorway-dense"), depart_lane="1")
    crashed_ctl, crashed_default = [], []
    for seed in range(3):
        rows = _run(sc, ["FASTER"], seed=seed)
        crashed_ctl.append(rows[-1]["crashed"])
        assert not any(r["crashed"] for r in rows[:-1])  # the first crashed row ends the episode
        crashed_default.append(any(r["crashed"] for r in _run(sc, [], seed=seed, default=True)))
    assert any(crashed_ctl)
    assert not any(crashed_default)


def test_default_driver_records_inferred_actions():
    rows = _run(load_sumo_scenario("sumo:motorway"), [], seed=1, default=True)
    acts = {r["action"] for r in rows[:-1]}
    assert acts <= {"IDLE", "LANE_LEFT", "LANE_RIGHT"}
    for a, b in itertools.pairwise(rows):
        if a["action"] == "LANE_LEFT":
            assert b["lane"] == a["lane"] + 1


def _toml(tmp_path, text: str) -> Path:
    p = tmp_path / "bad.toml"
    p.write_text(f'sumocfg = "{TINY_CFG}"\n' + text)
    return p


def test_bad_scenario_files_are_refused_naming_the_file_and_key(tmp_path):
    p = _toml(tmp_path, '[ego]\nroute = ["main_out"]\nwarmup = 3\n')
    with pytest.raises(ScenarioError, match=r"bad\.toml: unknown key\(s\) \['warmup'\] in \[ego\]"):
        load_sumo_scenario(p)
    p = _toml(tmp_path, 'lanes = 3\n[ego]\nroute = ["main_out"]\n')
    with pytest.raises(ScenarioError, match=r"unknown key\(s\) \['lanes'\] in the top level"):
        load_sumo_scenario(p)
    p = _toml(tmp_path, '[ego]\nroute = ["main_out", "nowhere"]\n')
    with pytest.raises(ScenarioError, match=r"edge\(s\) \['nowhere'\] not in the network"):
        load_sumo_scenario(p)
    p = _toml(tmp_path, '[ego]\nroute = ["main_out"]\ndecel = "hard"\n')
    with pytest.raises(ScenarioError, match=r"bad\.toml: a value .* wrong type"):
        load_sumo_scenario(p)
    p = tmp_path / "nocfg.toml"
    p.write_text('sumocfg = "missing.sumocfg"\n[ego]\nroute = ["main_out"]\n')
    with pytest.raises(ScenarioError, match=r"nocfg\.toml: key 'sumocfg': .*missing\.sumocfg: no such SUMO config"):
        load_sumo_scenario(p)
    with pytest.raises(ScenarioError, match="unknown SUMO scenario 'nope'"):
        load_sumo_scenario("sumo:nope")
    assert is_sumo_scenario("sumo:tiny") and is_sumo_scenario(p) and not is_sumo_scenario("dense")


def test_a_failing_episode_is_recorded_with_its_seed_and_rows():
    sc = load_sumo_scenario("sumo:tiny")

    def pol(row, rng):
        if row["t"] >= 3:
            raise RuntimeError("policy broke")
        return A["IDLE"]

    tab, rec = drive_sumo(sc, pol, seeds=[5, 6], style="s", driver="learned")
    assert [r["status"] for r in rec] == ["failed", "failed"]
    assert rec[0]["seed"] == 5 and "policy broke" in rec[0]["error"] and rec[0]["rows"] == 3  # t = 0, 1, 2
    assert len(tab) == 6 and set(tab["driver"]) == {"learned"}
    # SUMO refuses the ego (a departure faster than it can drive): a failed episode, not a crash of the run
    bad = dataclasses.replace(sc, depart_speed=200.0)
    tab, rec = drive_sumo(bad, lambda row, rng: A["IDLE"], seeds=[1, 2], style="s", driver="expert")
    assert [r["status"] for r in rec] == ["failed", "failed"] and [r["seed"] for r in rec] == [1, 2]
    assert rec[0]["rows"] == 0 and len(tab) == 0


def test_collect_sumo_is_seeded():
    sc = load_sumo_scenario("sumo:tiny")
    rnd = lambda row, rng: int(rng.integers(0, 5))
    a = collect_sumo(sc, rnd, episodes=2, seed=7)
    b = collect_sumo(sc, rnd, episodes=2, seed=7)
    assert a[["t", "x", "speed", "lane", "action"]].equals(b[["t", "x", "speed", "lane", "action"]])
    assert a.attrs["drive_irl"]["scenario"]["env_id"] == "sumo"
