"""Read NGSIM vehicle trajectories (US-101, I-80, Lankershim, Peachtree) as downloaded into the trajectory table.

The CSV has one row per vehicle and frame (10 frames per second): ``Vehicle_ID, Frame_ID, Total_Frames,
Global_Time [ms], Local_X, Local_Y [ft], Global_X, Global_Y, v_length, v_Width [ft], v_Class, v_Vel [ft/s],
v_Acc [ft/s^2], Lane_ID (1 = leftmost), Preceding, Following (0 = none), Space_Headway [ft], Time_Headway [s]``
(U.S. FHWA, Next Generation Simulation, https://data.transportation.gov).

* ``vehicle`` = ``Vehicle_ID`` unchanged; ``t = (Frame_ID - first frame) / 10`` [s]; one ``episode``;
* ``x`` = the vehicle's centre along the road, ``Local_Y - v_length / 2`` in metres (Local_Y is the front);
  ``y = -Local_X`` in metres (Local_X grows to the right from the left edge; ``y`` grows to the left, so that
  the road frame's lateral axis points to the drivers' left as the lanes' order does);
* ``speed`` from ``v_Vel`` in m/s, smoothed, ``accel`` its Savitzky-Golay derivative (NGSIM's own ``v_Acc`` is too
  noisy to use: :mod:`drive_irl.sources.recordings`); ``length`` = ``v_length`` in metres;
* ``lane = lanes - Lane_ID`` with ``lanes`` the largest ``Lane_ID`` of the file, so 0 is the rightmost lane (the
  project's convention) -- on US-101 and I-80 the auxiliary lane and the ramps (Lane_ID 6-8) count as the right-
  most lanes;
* ``style`` from ``v_Class``: 1 motorcycle, 2 car, 3 truck;
* resampled to the decision period; leaders and gaps are derived from the positions by
  :func:`drive_irl.schema.complete` (NGSIM's ``Preceding`` and ``Space_Headway`` are not needed).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.sources.recordings import DECISION_PERIOD, SMOOTH_WINDOW, finish, resample, smooth_speeds

__all__ = ["NGSIM_COLUMNS", "NgsimError", "read_ngsim"]

FT = 0.3048  # [m/ft]
RATE = 10.0  # [Hz]
NGSIM_COLUMNS: tuple[str, ...] = ("Vehicle_ID", "Frame_ID", "Local_X", "Local_Y", "v_length", "v_Class", "v_Vel",
                                  "Lane_ID")
_CLASS = {1: "motorcycle", 2: "car", 3: "truck"}


class NgsimError(DriveIRLError):
    """An NGSIM file is missing or lacks the published columns."""


def read_ngsim(path: str | os.PathLike, *, period: float = DECISION_PERIOD, smooth: float = SMOOTH_WINDOW,
               episode: int = 0) -> pd.DataFrame:
    """Read an NGSIM trajectory CSV into a trajectory table (see the module docstring for each column).

    Parameters
    ----------
    path : path
        The CSV as downloaded (extra columns are ignored).
    period : float
        Decision period [s] to resample to (a multiple of 0.1 s).
    smooth : float
        Savitzky-Golay window [s] for the speeds (0: none).

    Raises
    ------
    NgsimError
        Missing file or column, non-numeric values, ``Lane_ID`` < 1.

    Examples
    --------
    >>> df = read_ngsim("trajectories-0750am-0805am.csv")  # doctest: +SKIP
    """
    path = Path(path)
    if not path.exists():
        raise NgsimError(f"{path}: no such file")
    try:
        raw = pd.read_csv(path, skipinitialspace=True)
    except Exception as exc:  # pandas parse errors have many types
        raise NgsimError(f"{path}: cannot read CSV: {exc}") from None
    raw.columns = [c.strip() for c in raw.columns]
    missing = [c for c in NGSIM_COLUMNS if c not in raw.columns]
    if missing:
        raise NgsimError(f"{path}: missing NGSIM column(s) {missing}; expected at least {list(NGSIM_COLUMNS)}")
    num = {}
    for c in NGSIM_COLUMNS:
        v = pd.to_numeric(raw[c], errors="coerce")
        if v.isna().any():
            row = int(np.flatnonzero(v.isna().to_numpy())[0])
            raise NgsimError(f"{path}: column '{c}' row {row}: {raw[c].iloc[row]!r} is not a number")
        num[c] = v.to_numpy()
    lane_id = num["Lane_ID"].astype(int)
    if (lane_id < 1).any():
        row = int(np.flatnonzero(lane_id < 1)[0])
        raise NgsimError(f"{path}: column 'Lane_ID' row {row}: {lane_id[row]}, expected >= 1 (1 = leftmost lane)")
    lanes = int(lane_id.max())
    length = num["v_length"] * FT
    df = pd.DataFrame({
        "vehicle": num["Vehicle_ID"].astype(np.int64).astype(str),
        "frame": num["Frame_ID"].astype(np.int64),
        "x": num["Local_Y"] * FT - length / 2,
        "y": -num["Local_X"] * FT,
        "speed": num["v_Vel"] * FT,
        "length": length,
        "lane": lanes - lane_id,
        "lanes": lanes,
        "style": [_CLASS.get(int(c), f"class{int(c)}") for c in num["v_Class"]],
    })
    df = df.drop_duplicates(["vehicle", "frame"]).sort_values(["vehicle", "frame"], kind="stable")
    df = df.reset_index(drop=True)
    df["t"] = (df["frame"] - df["frame"].min()) / RATE
    df = smooth_speeds(df, rate=RATE, window=smooth)
    df["episode"] = episode
    df = resample(df.drop(columns=["frame"]), period=period)
    return finish(df, source=str(path), reader="ngsim", period=period, smooth_s=smooth, lanes=lanes)
