"""The trajectory table: validation errors name column, row and problem; lossless file round trips."""

import numpy as np
import pandas as pd
import pytest

from drive_irl.schema import TrajectoryError, coerce, get_meta, read_table, set_meta, validate, write_table


def table(n=4):
    df = pd.DataFrame({
        "episode": [0] * n, "vehicle": ["a"] * (n // 2) + ["b"] * (n - n // 2),
        "t": [0.0, 1.0 / 3, 0.0, 1.0][:n], "x": np.linspace(0, 1, n) * np.pi, "y": [0.1] * n,
        "speed": [20.123456789012345, 21.0, 0.0, 5.5][:n], "accel": [0.5, np.nan, 1e-17, -2.0][:n],
        "heading": [0.0] * n, "lane": pd.array([0, 1, None, 2][:n], dtype="Int64"),
        "lanes": pd.array([3, 3, None, 3][:n], dtype="Int64"), "edge": [None, "e1", "e2", None][:n],
        "gap": [np.nan, 12.5, 3.0, np.nan][:n], "leader_speed": [np.nan, 19.0, 2.0, np.nan][:n],
        "crashed": [False, False, True, False][:n], "action": ["IDLE", None, "FASTER", "LANE_LEFT"][:n],
        "style": ["speedy", "speedy", "cautious", "cautious"][:n],
    })
    return validate(coerce(df))


@pytest.mark.parametrize("suffix", [".parquet", ".csv"])
def test_round_trip_is_lossless(tmp_path, suffix):
    df = set_meta(table(), true_weights={"speedy": {"speed": 1.0}})
    path = tmp_path / f"t{suffix}"
    write_table(df, path)
    back = read_table(path)
    pd.testing.assert_frame_equal(back, df, check_exact=True)
    assert get_meta(back)["true_weights"] == {"speedy": {"speed": 1.0}}


def test_side_gap_columns_are_optional_and_cast(tmp_path):
    df = table()
    df["right_follow_gap"] = ["1.5", None, "7", None]  # read from a CSV as text
    out = validate(coerce(df))
    assert out["right_follow_gap"].dtype == "float64" and out["right_follow_gap"].isna().sum() == 2
    write_table(out, tmp_path / "t.csv")
    pd.testing.assert_frame_equal(read_table(tmp_path / "t.csv"), out)
    with pytest.raises(TrajectoryError, match="column 'left_lead_gap' cannot be read as float64"):
        coerce(table().assign(left_lead_gap=["near", None, None, None]))


def test_extra_columns_are_kept(tmp_path):
    df = table()
    df["teleported"] = [False, True, False, False]
    write_table(df, tmp_path / "t.parquet")
    assert read_table(tmp_path / "t.parquet")["teleported"].tolist() == [False, True, False, False]


@pytest.mark.parametrize(
    "mutate,pattern",
    [
        (lambda d: d.drop(columns=["speed"]), r"missing column 'speed'"),
        (lambda d: d.assign(speed=d["speed"].astype(str)), r"column 'speed' has dtype"),
        (lambda d: d.assign(x=[0.0, np.nan, 1.0, 2.0]), r"column 'x' row 1: missing value"),
        (lambda d: d.assign(t=[0.0, 0.0, 0.0, 1.0]), r"column 't' row 1: .*not after"),
        (lambda d: d.assign(speed=[1.0, -0.5, 1.0, 1.0]), r"column 'speed' row 1: negative speed"),
        (lambda d: d.assign(lane=pd.array([0, 3, None, 2], dtype="Int64")), r"column 'lane' row 1: lane index 3 out of range"),
        (lambda d: d.assign(action=["IDLE", "JUMP", None, None]), r"column 'action' row 1: unknown action 'JUMP'"),
        (lambda d: d.assign(left_lead_gap=[np.nan, np.nan, -1.0, 3.0]), r"column 'left_lead_gap' row 2: gap -1.0 m"),
    ],
)
def test_validate_names_column_row_and_problem(mutate, pattern):
    with pytest.raises(TrajectoryError, match=pattern):
        validate(mutate(table()))


def test_read_errors_name_the_file(tmp_path):
    with pytest.raises(TrajectoryError, match="no such file"):
        read_table(tmp_path / "missing.parquet")
    bad = tmp_path / "bad.parquet"
    bad.write_bytes(b"not parquet at all")
    with pytest.raises(TrajectoryError, match="bad.parquet: cannot read"):
        read_table(bad)
    csv = tmp_path / "t.csv"
    table().drop(columns=["speed"]).to_csv(csv, index=False)
    with pytest.raises(TrajectoryError, match=r"t.csv: missing column"):
        read_table(csv)


def test_failed_write_leaves_no_partial_file(tmp_path):
    df = table().assign(speed=[1.0, -1.0, 1.0, 1.0])
    with pytest.raises(TrajectoryError):
        write_table(df, tmp_path / "t.parquet")
    assert list(tmp_path.iterdir()) == []
