"""Per-step driving features over a trajectory table, and feature counts.

Every feature is named, carries the unit of the raw quantity and its normalisation to roughly [0, 1], so that a
weight reads as "reward per step for the feature at its maximum". The same definitions are used by the
driving MDP (:mod:`drive_irl.mdp.driving`), evaluated there at the representative value of each discrete state,
so that a reward learned on the MDP scores raw trajectories with the same meaning.

============  ========  ================================================================================
feature       unit      definition
============  ========  ================================================================================
speed         m/s       ``speed / 40``, clipped to [0, 1]
speed_sq      m/s       ``(speed / 40)^2``, the speed feature squared: with ``speed`` beside it a reward can prefer a
                        speed (a concave quadratic peaks at ``-40 w_speed / (2 w_speed_sq)`` m/s), which a reward
                        linear in speed cannot (it says "always faster" or "always slower")
right_lane    lane      ``1 - lane / (lanes - 1)``: 1 on the rightmost lane, 0 on the leftmost (1 if one lane)
headway       s         time headway ``gap / speed`` clipped to [0, 4] s, divided by 4; 1 without a leader
gap           m         gap to the leader clipped to [0, 100] m, divided by 100; 1 without a leader
collision     --        1 while the vehicle is in a collision
lane_change   --        1 on a step whose action changes lane (LANE_LEFT / LANE_RIGHT)
accel         m/s^2     ``|accel|`` clipped to [0, 5] m/s^2, divided by 5
jerk          m/s^3     ``|d accel / dt|`` clipped to [0, 10] m/s^3, divided by 10 (sampled-trajectory IRL)
ttc           s         ``min(1, 2 s / TTC)`` when closing on the leader (TTC = gap / closing speed), else 0
============  ========  ================================================================================
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.specs import FeatureSpec

__all__ = [
    "DRIVING_FEATURES",
    "DEFAULT_FEATURES",
    "SPEED_SCALE",
    "preferred_speed",
    "HEADWAY_CLIP",
    "GAP_CLIP",
    "ACCEL_CLIP",
    "feature_specs",
    "step_features",
    "feature_counts",
]

SPEED_SCALE = 40.0  # [m/s] speed that maps to feature value 1
HEADWAY_CLIP = 4.0  # [s]
GAP_CLIP = 100.0  # [m]
ACCEL_CLIP = 5.0  # [m/s^2]
JERK_CLIP = 10.0  # [m/s^3]
TTC_REF = 2.0  # [s]

DRIVING_FEATURES: dict[str, FeatureSpec] = {
    "speed": FeatureSpec("speed", "m/s", f"speed / {SPEED_SCALE:g}, clipped to [0, 1]", "ego speed"),
    "speed_sq": FeatureSpec("speed_sq", "m/s", f"(speed / {SPEED_SCALE:g})^2, speed clipped to [0, {SPEED_SCALE:g}]",
                            "ego speed squared: with speed, a preferred speed"),
    "right_lane": FeatureSpec("right_lane", "lane", "1 - lane / (lanes - 1); 1 if one lane",
                              "position across the road: 1 on the rightmost lane"),
    "headway": FeatureSpec("headway", "s", f"min(gap / speed, {HEADWAY_CLIP:g}) / {HEADWAY_CLIP:g}; 1 without leader",
                           "time headway to the leader in the same lane"),
    "gap": FeatureSpec("gap", "m", f"min(gap, {GAP_CLIP:g}) / {GAP_CLIP:g}; 1 without leader",
                       "bumper-to-bumper gap to the leader in the same lane"),
    "collision": FeatureSpec("collision", "", "1 while in a collision, else 0", "collision indicator"),
    "lane_change": FeatureSpec("lane_change", "", "1 on a lane-changing step, else 0", "lane change indicator"),
    "accel": FeatureSpec("accel", "m/s^2", f"min(|accel|, {ACCEL_CLIP:g}) / {ACCEL_CLIP:g}", "longitudinal acceleration magnitude"),
    "jerk": FeatureSpec("jerk", "m/s^3", f"min(|jerk|, {JERK_CLIP:g}) / {JERK_CLIP:g}", "jerk magnitude"),
    "ttc": FeatureSpec("ttc", "s", f"min(1, {TTC_REF:g} s / TTC) when closing on the leader, else 0",
                       "inverse time to collision with the leader in the same lane"),
}

#: The features the driving MDP and the experts use unless told otherwise (``gap`` duplicates ``headway``).
DEFAULT_FEATURES: tuple[str, ...] = ("speed", "right_lane", "headway", "collision", "lane_change", "accel")


def feature_specs(names: Sequence[str] = DEFAULT_FEATURES) -> list[FeatureSpec]:
    """FeatureSpecs for ``names``; raises on an unknown feature name."""
    unknown = [n for n in names if n not in DRIVING_FEATURES]
    if unknown:
        raise DriveIRLError(f"unknown driving feature(s) {unknown}; known: {list(DRIVING_FEATURES)}")
    return [DRIVING_FEATURES[n] for n in names]


def step_features(df: pd.DataFrame, names: Sequence[str] = DEFAULT_FEATURES) -> pd.DataFrame:
    """Per-row feature values of a trajectory table, shape (rows, K), columns named by feature.

    ``accel`` falls back to the speed difference to the next row of the same vehicle when the ``accel`` column
    is missing.
    """
    feature_specs(names)
    speed = df["speed"].to_numpy(dtype=float)
    out: dict[str, np.ndarray] = {}
    gap = df["gap"].to_numpy(dtype=float, na_value=np.nan)
    for n in names:
        if n == "speed":
            out[n] = np.clip(speed / SPEED_SCALE, 0.0, 1.0)
        elif n == "speed_sq":
            out[n] = np.clip(speed / SPEED_SCALE, 0.0, 1.0) ** 2
        elif n == "right_lane":
            lane = df["lane"].to_numpy(dtype=float, na_value=np.nan)
            lanes = df["lanes"].to_numpy(dtype=float, na_value=np.nan)
            with np.errstate(invalid="ignore", divide="ignore"):
                v = np.where(lanes > 1, 1.0 - lane / (lanes - 1), 1.0)
            out[n] = np.where(np.isnan(lane), np.nan, v)
        elif n == "headway":
            with np.errstate(invalid="ignore", divide="ignore"):
                thw = np.where(speed > 0.1, gap / np.maximum(speed, 0.1), HEADWAY_CLIP)
            thw = np.where(np.isnan(gap), HEADWAY_CLIP, thw)
            out[n] = np.clip(thw, 0.0, HEADWAY_CLIP) / HEADWAY_CLIP
        elif n == "gap":
            out[n] = np.where(np.isnan(gap), 1.0, np.clip(gap, 0.0, GAP_CLIP) / GAP_CLIP)
        elif n == "collision":
            out[n] = df["crashed"].to_numpy(dtype=float)
        elif n == "lane_change":
            out[n] = df["action"].isin(["LANE_LEFT", "LANE_RIGHT"]).to_numpy(dtype=float)
        elif n == "accel":
            acc = df["accel"].to_numpy(dtype=float, na_value=np.nan)
            if np.isnan(acc).any():
                key = [df["episode"], df["vehicle"]]
                dv = df.groupby(key, sort=False)["speed"].diff(-1).to_numpy() * -1
                dt = df.groupby(key, sort=False)["t"].diff(-1).to_numpy() * -1
                with np.errstate(invalid="ignore", divide="ignore"):
                    acc = np.where(np.isnan(acc), dv / dt, acc)
            out[n] = np.clip(np.abs(np.nan_to_num(acc)), 0.0, ACCEL_CLIP) / ACCEL_CLIP
        elif n == "jerk":
            key = [df["episode"], df["vehicle"]]
            acc = df["accel"].to_numpy(dtype=float, na_value=np.nan)
            da = pd.Series(acc, index=df.index).groupby(key, sort=False).diff(-1).to_numpy() * -1
            dt = df.groupby(key, sort=False)["t"].diff(-1).to_numpy() * -1
            with np.errstate(invalid="ignore", divide="ignore"):
                j = np.abs(da / dt)
            out[n] = np.clip(np.nan_to_num(j), 0.0, JERK_CLIP) / JERK_CLIP
        elif n == "ttc":
            ls = df["leader_speed"].to_numpy(dtype=float, na_value=np.nan)
            with np.errstate(invalid="ignore", divide="ignore"):
                inv = np.where((speed - ls > 0) & ~np.isnan(gap), (speed - ls) / np.maximum(gap, 1e-3), 0.0)
            out[n] = np.minimum(1.0, TTC_REF * np.nan_to_num(inv))
    return pd.DataFrame(out, index=df.index)


def feature_counts(
    df: pd.DataFrame,
    names: Sequence[str] = DEFAULT_FEATURES,
    *,
    discount: float = 1.0,
    by: Sequence[str] = ("episode", "vehicle"),
) -> pd.DataFrame:
    """Feature counts per trajectory: ``sum_t discount^t * phi_t`` over each vehicle's rows in time order.

    Parameters
    ----------
    discount : float
        1 for plain sums; < 1 for discounted counts (t counted in rows, i.e. decision steps).
    by : sequence of str
        Columns identifying a trajectory.

    Returns
    -------
    pandas.DataFrame
        One row per trajectory (index ``by``), one column per feature. ``.mean()`` gives the counts of the
        demonstration set.
    """
    phi = step_features(df, names)
    order = df.sort_values(list(by) + ["t"]).index
    phi = phi.loc[order]
    keys = df.loc[order, list(by)]
    step = keys.groupby(list(by), sort=False).cumcount().to_numpy()
    w = discount ** step
    weighted = phi.mul(w, axis=0)
    weighted[list(by)] = keys.to_numpy()
    return weighted.groupby(list(by), sort=True).sum()


def preferred_speed(weights: Mapping[str, float], *, reference: float) -> dict:
    """The speed a linear driving reward prefers, from its ``speed`` and ``speed_sq`` weights.

    The reward's speed part is ``r(v) = w_speed s + w_speed_sq s^2`` with ``s = min(v / 40, 1)``. Concave
    (``w_speed_sq < 0``), it peaks at ``s* = -w_speed / (2 w_speed_sq)``; otherwise, or when ``s*`` falls outside
    [0, 1], the better end of the range is preferred (``at_bound``). A reward without ``speed_sq`` is linear: its
    preferred speed is always an end of the range, so only the slope says anything.

    Parameters
    ----------
    weights : mapping of feature name to weight
    reference : float
        Speed [m/s] at which to report the slope (e.g. the recording's median speed), so that groups compare at
        one speed.

    Returns
    -------
    dict
        ``preferred_speed_m_s`` [m/s], ``at_bound`` (bool: the peak is at 0 or 40 m/s, not inside),
        ``slope_per_m_s`` (``dr/dv`` at ``reference``, reward per step per m/s), ``reference_speed_m_s``.

    Examples
    --------
    >>> preferred_speed({"speed": 1.5, "speed_sq": -1.0}, reference=20.0)["preferred_speed_m_s"]
    30.0
    """
    w1, w2 = float(weights.get("speed", 0.0)), float(weights.get("speed_sq", 0.0))
    s_ref = min(max(reference / SPEED_SCALE, 0.0), 1.0)
    slope = (w1 + 2.0 * w2 * s_ref) / SPEED_SCALE
    if w2 < 0:
        s_star = -w1 / (2.0 * w2)
        at_bound = not 0.0 < s_star < 1.0
        s_star = min(max(s_star, 0.0), 1.0)
    else:  # convex or linear: the better end
        s_star = 1.0 if w1 + w2 > 0 else 0.0
        at_bound = True
    return {"preferred_speed_m_s": round(s_star * SPEED_SCALE, 3), "at_bound": bool(at_bound),
            "slope_per_m_s": slope, "reference_speed_m_s": float(reference)}
