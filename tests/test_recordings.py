"""Readers of recorded traffic on small hand-written files in the published layouts (tests/data/)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from drive_irl.cli import main
from drive_irl.schema import read_table, validate
from drive_irl.sources.commonroad import CommonRoadError, read_commonroad
from drive_irl.sources.highd import HighDError, read_highd
from drive_irl.sources.ngsim import NgsimError, read_ngsim

DATA = Path(__file__).resolve().parent / "data"
FT = 0.3048


def test_ngsim_units_lanes_resampling_gaps():
    df = read_ngsim(DATA / "ngsim_small.csv")
    validate(df)
    assert sorted(df["vehicle"].unique()) == ["11", "12", "13"]  # Vehicle_ID unchanged
    assert sorted(df["t"].unique()) == [0.0, 1.0, 2.0, 3.0, 4.0]  # 10 Hz resampled to 1 s
    assert (df["lanes"] == 3).all()
    v = {k: g.sort_values("t") for k, g in df.groupby("vehicle")}
    assert (v["11"]["lane"] == 2).all()  # Lane_ID 1 = leftmost -> 2 of 3 (0 = rightmost)
    assert v["13"]["lane"].tolist() == [1, 1, 0, 0, 0]
    assert v["13"]["action"].iloc[1] == "LANE_RIGHT"
    assert v["11"]["speed"].mean() == pytest.approx(60 * FT, abs=0.3)  # ft/s -> m/s
    # smoothed: the accelerations of a constant-speed vehicle with 1.5 ft/s noise stay small
    assert v["11"]["accel"].abs().max() < 1.5
    # 13 follows 12 in Lane_ID 2 at t = 0: 100 ft between fronts, minus two half lengths of 15 ft
    assert v["13"]["gap"].iloc[0] == pytest.approx((100 - 15) * FT, abs=0.01)
    assert v["13"]["leader_speed"].iloc[0] == pytest.approx(50 * FT, abs=0.4)
    assert df.attrs["drive_irl"]["source"]["reader"] == "ngsim"


def test_ngsim_errors(tmp_path):
    with pytest.raises(NgsimError, match="no such file"):
        read_ngsim(tmp_path / "none.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("Vehicle_ID,Frame_ID\n1,2\n")
    with pytest.raises(NgsimError, match=r"bad.csv: missing NGSIM column\(s\) \['Local_X'"):
        read_ngsim(bad)


def test_highd_both_directions_lanes_from_markings():
    df = read_highd(DATA / "highd" / "01_tracks.csv")
    validate(df)
    assert sorted(df["episode"].unique()) == [11, 12]  # 10 * recording + drivingDirection
    lane = df.groupby("vehicle")["lane"].first().to_dict()
    # upper road (towards -x): the top lane is the drivers' rightmost; lower road: the bottom lane
    assert lane == {"1": 0, "2": 1, "3": 1, "4": 0}
    assert (df["lanes"] == 2).all()
    assert df.groupby("vehicle")["speed"].mean().round(0).to_dict() == {"1": 30.0, "2": 25.0, "3": 28.0, "4": 33.0}
    assert sorted(df["t"].unique()) == [1.0, 2.0]
    assert df.groupby("vehicle")["style"].first()["2"] == "Truck"


def test_highd_errors(tmp_path):
    with pytest.raises(HighDError, match="XX_tracks.csv"):
        read_highd(DATA / "ngsim_small.csv")
    t = tmp_path / "07_tracks.csv"
    t.write_text((DATA / "highd" / "01_tracks.csv").read_text())
    with pytest.raises(HighDError, match="07_tracksMeta.csv: no such file"):
        read_highd(t)


def test_commonroad_lanelets_and_obstacles():
    df = read_commonroad(DATA / "commonroad_small.xml")
    validate(df)
    assert sorted(df["vehicle"].unique()) == ["101", "102", "103"]  # both <obstacle> (2018b) and <dynamicObstacle>
    lane = df.groupby("vehicle")["lane"].first().to_dict()
    assert lane == {"101": 0, "102": 0, "103": 2}
    assert (df["lanes"] == 3).all()
    a = df[df["vehicle"] == "101"].sort_values("t")
    assert a["gap"].iloc[0] == pytest.approx(40.0 - 4.5, abs=0.05)
    assert a["leader_speed"].iloc[0] == pytest.approx(15.0, abs=0.3)
    assert df[df["vehicle"] == "103"]["speed"].mean() == pytest.approx(25.0, abs=0.3)  # interval midpoints
    assert sorted(df["t"].unique()) == [0.0, 1.0, 2.0, 3.0, 4.0]


def test_commonroad_errors(tmp_path):
    bad = tmp_path / "x.xml"
    bad.write_text("<notCommonRoad/>")
    with pytest.raises(CommonRoadError, match="expected <commonRoad>"):
        read_commonroad(bad)
    bad.write_text("<commonRoad")
    with pytest.raises(CommonRoadError, match="not a CommonRoad XML"):
        read_commonroad(bad)


@pytest.mark.parametrize("args", [
    ["ngsim", "--trajectories", str(DATA / "ngsim_small.csv")],
    ["highd", "--tracks", str(DATA / "highd" / "01_tracks.csv")],
    ["commonroad", "--scenario", str(DATA / "commonroad_small.xml")],
])
def test_collect_cli(tmp_path, capsys, args):
    out = tmp_path / "t.parquet"
    assert main(["collect", *args, "--out", str(out)]) == 0
    assert len(read_table(out)) > 0
    assert "vehicles" in capsys.readouterr().out
    assert main(["collect", *args, "--out", str(out)]) == 2  # exists: refused without --force
    assert "--force" in capsys.readouterr().err
    assert main(["collect", *args, "--out", str(out), "--force"]) == 0
    assert main(["collect", *args, "--out", str(out), "--force", "--period", "0"]) == 2


def test_smoothing_reduces_noise():
    raw = read_ngsim(DATA / "ngsim_small.csv", smooth=0, period=0.1)
    smooth = read_ngsim(DATA / "ngsim_small.csv", period=0.1)
    a_raw = raw[raw["vehicle"] == "11"]["accel"].std()
    a_s = smooth[smooth["vehicle"] == "11"]["accel"].std()
    assert a_s < 0.5 * a_raw
    assert np.isfinite(smooth["accel"]).all()
