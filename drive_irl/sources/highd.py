"""Read highD (and the same layout's exiD / rounD straight parts) recordings into the trajectory table.

A recording ``XX`` is three CSV files (Krajewski, Bock, Kloeker & Eckstein 2018, "The highD dataset",
https://www.highd-dataset.com): ``XX_tracks.csv`` (one row per vehicle and frame: ``frame, id, x, y, width,
height, xVelocity, yVelocity, xAcceleration, ...,  laneId``; metres, m/s, 25 Hz), ``XX_tracksMeta.csv`` (per
vehicle: ``id, ..., class, drivingDirection, ...``) and ``XX_recordingMeta.csv`` (``id, frameRate, ...,
upperLaneMarkings, lowerLaneMarkings``); the readers finds the two meta files beside the tracks.

* ``vehicle`` = ``id``; ``t = frame / frameRate`` [s]; ``length`` = the bounding box ``width`` (its extent along x);
* both driving directions: ``episode = 10 * recording id + drivingDirection`` (1: upper lanes, driving towards
  -x; 2: lower lanes, towards +x), so that each direction is a road of its own; column ``direction`` keeps it;
* ``x`` the bounding-box centre ``x + width / 2``; ``y = -(y + height / 2)`` (highD's y grows downwards in the image;
  flipped so that the lateral axis points to the drivers' left in both directions);
* ``lane`` from the lane markings (not ``laneId``): the interval of the direction's markings that holds the centre,
  0 = the drivers' rightmost lane (the top lane of the upper road, the bottom lane of the lower road);
  ``lanes`` = markings - 1; a centre outside the markings gets the nearest lane;
* ``speed = |(xVelocity, yVelocity)|`` smoothed, ``style`` the class (``Car``, ``Truck``), resampled to the decision
  period; leaders and gaps are derived from the positions by :func:`drive_irl.schema.complete`.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.sources.recordings import DECISION_PERIOD, SMOOTH_WINDOW, finish, resample, smooth_speeds

__all__ = ["HighDError", "read_highd", "TRACK_COLUMNS"]

TRACK_COLUMNS: tuple[str, ...] = ("frame", "id", "x", "y", "width", "height", "xVelocity", "yVelocity")
META_COLUMNS: tuple[str, ...] = ("id", "class", "drivingDirection")
RECORDING_COLUMNS: tuple[str, ...] = ("id", "frameRate", "upperLaneMarkings", "lowerLaneMarkings")


class HighDError(DriveIRLError):
    """A highD file is missing or lacks the published columns."""


def _read(path: Path, cols: tuple[str, ...]) -> pd.DataFrame:
    if not path.exists():
        raise HighDError(f"{path}: no such file (highD keeps XX_tracks.csv, XX_tracksMeta.csv and "
                         f"XX_recordingMeta.csv side by side)")
    try:
        df = pd.read_csv(path)
    except Exception as exc:  # pandas parse errors have many types
        raise HighDError(f"{path}: cannot read CSV: {exc}") from None
    missing = [c for c in cols if c not in df.columns]
    if missing:
        raise HighDError(f"{path}: missing highD column(s) {missing}; expected at least {list(cols)}")
    return df


def _markings(value: object, path: Path, name: str) -> np.ndarray:
    try:
        m = np.sort(np.array([float(v) for v in str(value).split(";") if v.strip()]))
    except ValueError:
        raise HighDError(f"{path}: {name} {value!r} is not a ';'-separated list of numbers") from None
    if len(m) < 2:
        raise HighDError(f"{path}: {name} {value!r}: need at least two lane markings")
    return m


def read_highd(tracks: str | os.PathLike, *, period: float = DECISION_PERIOD,
               smooth: float = SMOOTH_WINDOW) -> pd.DataFrame:
    """Read ``XX_tracks.csv`` (with ``XX_tracksMeta.csv`` and ``XX_recordingMeta.csv`` beside it).

    Parameters
    ----------
    tracks : path
        The tracks file; its name must end in ``_tracks.csv``.
    period : float
        Decision period [s] to resample to (a multiple of the frame period).
    smooth : float
        Savitzky-Golay window [s] for the speeds (0: none).

    Raises
    ------
    HighDError
        A missing file or column, a vehicle missing from the meta file, malformed lane markings.

    Examples
    --------
    >>> df = read_highd("data/01_tracks.csv")  # doctest: +SKIP
    """
    tracks = Path(tracks)
    if not tracks.name.endswith("_tracks.csv"):
        raise HighDError(f"{tracks}: expected a highD tracks file named XX_tracks.csv")
    stem = tracks.name[: -len("_tracks.csv")]
    meta_path = tracks.with_name(f"{stem}_tracksMeta.csv")
    rec_path = tracks.with_name(f"{stem}_recordingMeta.csv")
    tr = _read(tracks, TRACK_COLUMNS)
    meta = _read(meta_path, META_COLUMNS).set_index("id")
    rec = _read(rec_path, RECORDING_COLUMNS).iloc[0]
    rate = float(rec["frameRate"])
    rec_id = int(rec["id"])
    upper = _markings(rec["upperLaneMarkings"], rec_path, "upperLaneMarkings")
    lower = _markings(rec["lowerLaneMarkings"], rec_path, "lowerLaneMarkings")
    unknown = sorted(set(tr["id"]) - set(meta.index))
    if unknown:
        raise HighDError(f"{meta_path}: vehicle id(s) {unknown[:5]} of {tracks.name} are not in the meta file")
    direction = meta.loc[tr["id"], "drivingDirection"].to_numpy().astype(int)
    if not set(np.unique(direction)) <= {1, 2}:
        raise HighDError(f"{meta_path}: drivingDirection must be 1 or 2, got {sorted(set(np.unique(direction)))}")
    xc = tr["x"].to_numpy(float) + tr["width"].to_numpy(float) / 2
    yc = tr["y"].to_numpy(float) + tr["height"].to_numpy(float) / 2
    lane = np.zeros(len(tr), dtype=int)
    lanes = np.zeros(len(tr), dtype=int)
    for d, marks in ((1, upper), (2, lower)):
        m = direction == d
        k = len(marks) - 1
        j = np.clip(np.searchsorted(marks, yc[m], side="right") - 1, 0, k - 1)  # interval from the top
        lane[m] = j if d == 1 else (k - 1) - j
        lanes[m] = k
    df = pd.DataFrame({
        "vehicle": tr["id"].astype(np.int64).astype(str).to_numpy(),
        "t": tr["frame"].to_numpy(float) / rate,
        "x": xc,
        "y": -yc,
        "speed": np.hypot(tr["xVelocity"].to_numpy(float), tr["yVelocity"].to_numpy(float)),
        "length": tr["width"].to_numpy(float),
        "lane": lane,
        "lanes": lanes,
        "direction": direction,
        "episode": 10 * rec_id + direction,
        "style": meta.loc[tr["id"], "class"].astype(str).to_numpy(),
    })
    df = df.sort_values(["episode", "vehicle", "t"], kind="stable").reset_index(drop=True)
    df = smooth_speeds(df, rate=rate, window=smooth)
    df = resample(df, period=period)
    return finish(df, source=str(tracks), reader="highd", recording=rec_id, frame_rate=rate, period=period,
                  smooth_s=smooth)
