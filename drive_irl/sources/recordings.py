"""What the readers of recorded traffic (NGSIM, highD, CommonRoad) share: smoothing and resampling.

Real trajectories are noisy (NGSIM's speeds and accelerations especially: Punzo, Borzacchiello & Ciuffo 2011,
"On the assessment of vehicle trajectory data accuracy"), and differencing noise to get accelerations and
meta-actions amplifies it. Every reader therefore

1. smooths each vehicle's speed with a Savitzky-Golay filter (``scipy.signal.savgol_filter``, polynomial order 2,
   window ``smooth`` seconds, default 1 s: 11 frames at 10 Hz, 25 at 25 Hz) and takes the acceleration as the
   slope of a local straight-line fit over the same window (Savitzky-Golay order 1, first derivative: the
   quadratic's derivative is twice as noisy at the ends of a track);
2. resamples to the decision period (default 1 s): it keeps the frames whose time is a multiple of the period, so
   that all vehicles of a recording share the same time steps (the schema's leaders and gaps are derived per step);
3. leaves the remaining derivations (leaders and gaps from the positions, lanes, meta-actions from consecutive
   rows) to :func:`drive_irl.schema.complete`, the one place for them.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.signal import savgol_filter

from drive_irl.errors import DriveIRLError
from drive_irl.schema import coerce, complete, set_meta, validate

__all__ = ["smooth_speeds", "resample", "finish", "DECISION_PERIOD", "SMOOTH_WINDOW"]

DECISION_PERIOD = 1.0  # [s]
SMOOTH_WINDOW = 1.0  # [s]


def smooth_speeds(df: pd.DataFrame, *, rate: float, window: float = SMOOTH_WINDOW) -> pd.DataFrame:
    """Savitzky-Golay smoothed ``speed`` [m/s] and its local slope ``accel`` [m/s^2] per vehicle, in place.

    Parameters
    ----------
    df : DataFrame
        Rows of one recording sorted by vehicle and time, at ``rate`` frames per second.
    rate : float
        [Hz].
    window : float
        [s]; 0 turns smoothing off (``accel`` is then ``numpy.gradient`` of the speed). Vehicles with fewer
        frames than the window are fitted over their own length (odd, >= 3), shorter ones left as they are.
    """
    if window < 0:
        raise DriveIRLError(f"smoothing window must be >= 0 s, got {window}")
    n_win = int(round(window * rate)) | 1  # odd
    speed = df["speed"].to_numpy(float).copy()
    accel = np.full(len(df), np.nan)
    veh = df["vehicle"].astype(str).to_numpy()
    starts = np.flatnonzero(np.r_[True, veh[1:] != veh[:-1]])
    ends = np.r_[starts[1:], len(df)]
    for a, b in zip(starts, ends):
        n = b - a
        v = speed[a:b]
        w = min(n_win, n if n % 2 else n - 1)
        if window > 0 and w >= 3:
            accel[a:b] = savgol_filter(v, w, 1, deriv=1, delta=1.0 / rate)
            speed[a:b] = savgol_filter(v, w, 2)
        elif n >= 2:
            accel[a:b] = np.gradient(v, 1.0 / rate)
    df["speed"] = np.maximum(speed, 0.0)
    df["accel"] = accel
    return df


def resample(df: pd.DataFrame, *, period: float = DECISION_PERIOD) -> pd.DataFrame:
    """Keep the rows whose ``t`` is a multiple of ``period`` [s] (to 1 ms); all vehicles keep the same steps."""
    if period <= 0:
        raise DriveIRLError(f"decision period must be > 0 s, got {period}")
    t_ms = np.round(df["t"].to_numpy(float) * 1000).astype(np.int64)
    p_ms = int(round(period * 1000))
    return df[t_ms % p_ms == 0].reset_index(drop=True)


def finish(df: pd.DataFrame, *, source: str, reader: str, **meta) -> pd.DataFrame:
    """Derive the remaining columns (:func:`drive_irl.schema.complete`), cast, validate, record provenance."""
    if df.empty:
        raise DriveIRLError(f"{source}: no vehicle rows left (after resampling to the decision period?)")
    out = coerce(complete(df, source=source), source=source)
    validate(out, source=source)
    set_meta(out, source={"reader": reader, "file": source, **meta})
    return out
