"""Bring-your-own tables: schema.complete derives the optional columns (issue 18, part 1)."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest

from drive_irl.errors import DriveIRLWarning
from drive_irl.schema import TrajectoryError, complete, infer_actions, read_table, validate

ISSUE_COLUMNS = ["episode", "vehicle", "t", "x", "y", "speed", "accel", "lane", "edge", "gap", "leader_speed",
                 "crashed", "action", "style"]


def issue_table() -> pd.DataFrame:
    """The issue's failing case: the once-documented columns, string episode ids, no heading / lanes."""
    rows = []
    for e, ep in enumerate(["run-a", "run-b"]):
        for v, (veh, lane, v0) in enumerate([("car1", 0, 20.0), ("car2", 1, 25.0)]):
            for k in range(4):
                speed = v0 + k
                rows.append({"episode": ep, "vehicle": veh, "t": float(k), "x": 10.0 * v + speed * k,
                             "y": 4.0 * lane, "speed": speed, "accel": 1.0, "lane": lane, "edge": None,
                             "gap": 30.0 if v == 0 else np.nan, "leader_speed": 25.0 if v == 0 else np.nan,
                             "crashed": False, "action": "FASTER" if k < 3 else None,
                             "style": "hurried" if v else "calm"})
    return pd.DataFrame(rows)[ISSUE_COLUMNS]


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
def test_issue_failing_case_reads(tmp_path, suffix):
    path = tmp_path / f"t{suffix}"
    df = issue_table()
    if suffix == ".csv":
        df.to_csv(path, index=False)
    else:
        df.to_parquet(path, index=False)
    t = read_table(path)
    assert t["episode"].dtype == np.int64
    assert sorted(t["episode"].unique().tolist()) == [0, 1]
    # the original string ids are kept beside the codes
    assert dict(zip(t["episode_id"], t["episode"])) == {"run-a": 0, "run-b": 1}
    assert t["lanes"].tolist() == [2] * len(t)
    assert t["heading"].notna().all()
    # given values are used unchanged
    assert t["accel"].tolist() == [1.0] * len(t)
    assert t["action"].fillna("NA").tolist() == df["action"].fillna("NA").tolist()


def test_issue_failing_case_fits():
    from drive_irl.fitting import fit_table

    t = complete(issue_table())
    from drive_irl.schema import coerce

    fits, _ = fit_table(validate(coerce(t)), method="maxent")
    assert set(fits) == {"calm", "hurried"}


def test_minimal_table_derives_everything(tmp_path):
    # vehicles as ints, positions only: leaders, gaps, actions, accel, lanes derived
    df = pd.DataFrame({
        "vehicle": [1, 1, 1, 2, 2, 2, 3, 3, 3],
        "t": [0.0, 1.0, 2.0] * 3,
        "x": [0.0, 20.0, 41.0, 30.0, 50.0, 70.0, 5.0, 25.0, 45.0],
        "y": [0.0] * 6 + [3.5] * 3,
        "speed": [20.0, 21.0, 21.2, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0],
        "lane": [0, 0, 0, 0, 0, 0, 1, 1, 1],
    })
    t = complete(df)
    validate(__import__("drive_irl.schema", fromlist=["coerce"]).coerce(t))
    a = t[t["vehicle"] == "1"]
    # vehicle 2 is 30 m ahead in the same lane at t = 0: gap = 30 - 4.5 (two half nominal lengths)
    assert a["gap"].iloc[0] == pytest.approx(30.0 - 4.5)
    assert a["leader_speed"].tolist() == [20.0, 20.0, 20.0]
    assert t[t["vehicle"] == "2"]["gap"].isna().all()  # nobody ahead
    assert t[t["vehicle"] == "3"]["gap"].isna().all()  # alone in lane 1
    assert a["action"].iloc[0] == "FASTER" and pd.isna(a["action"].iloc[-1])
    assert a["accel"].iloc[1] == pytest.approx((21.2 - 20.0) / 2)
    assert a["action"].iloc[1] == "IDLE"
    assert t["lanes"].unique().tolist() == [2]
    assert (t["episode"] == 0).all() and (t["style"] == "recorded").all() and not t["crashed"].any()
    assert "gap" in t.attrs["drive_irl"]["derived"]
    path = tmp_path / "min.csv"
    df.to_csv(path, index=False)
    assert len(read_table(path)) == 9


def test_gap_without_positions_integrates_speed():
    df = pd.DataFrame({"vehicle": ["a"] * 3, "t": [0.0, 1.0, 2.0], "speed": [10.0, 12.0, 12.0], "lane": [0] * 3,
                       "gap": [5.0, 6.0, 7.0]})
    t = complete(df)
    assert t["x"].tolist() == [0.0, 11.0, 23.0]
    assert t["gap"].tolist() == [5.0, 6.0, 7.0]


def test_missing_required_names_what_is_needed():
    with pytest.raises(TrajectoryError, match=r"missing column\(s\) \['lane', 'gap \(or positions x, y\)'\]"):
        complete(pd.DataFrame({"vehicle": [1], "t": [0.0], "speed": [1.0]}))


def test_speed_unit_warning():
    df = pd.DataFrame({"vehicle": [1, 1], "t": [0.0, 1.0], "speed": [100.0, 110.0], "lane": [0, 0], "gap": [1.0, 1.0]})
    with pytest.warns(DriveIRLWarning, match="km/h"):
        complete(df)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        complete(df.assign(speed=[30.0, 31.0]))


def test_complete_table_unchanged():
    t = complete(issue_table())
    from drive_irl.schema import coerce

    full = coerce(t)
    again = complete(full)
    assert again is full


def test_infer_actions_matches_sumo_rule():
    from drive_irl.sources.sumo import infer_actions as sumo_infer

    rng = np.random.default_rng(0)
    n = 40
    df = pd.DataFrame({"episode": np.repeat([0, 1], n // 2), "vehicle": np.tile(np.repeat(["a", "b"], n // 4), 2),
                       "t": np.tile(np.arange(n // 4, dtype=float), 4), "speed": rng.uniform(10, 12, n),
                       "lane": pd.array(rng.integers(0, 2, n), dtype="Int64"),
                       "edge": pd.array(rng.choice(["e1", "e2"], n), dtype="string")}).sample(frac=1, random_state=1)
    assert infer_actions(df).fillna("NA").tolist() == sumo_infer(df).fillna("NA").tolist()


def test_lane_changes_without_edges():
    df = pd.DataFrame({"vehicle": ["a"] * 4, "t": [0.0, 1.0, 2.0, 3.0], "speed": [20.0] * 4,
                       "lane": [0, 1, 1, 0], "gap": [np.nan] * 4})
    assert complete(df)["action"].fillna("NA").tolist() == ["LANE_LEFT", "IDLE", "LANE_RIGHT", "NA"]
