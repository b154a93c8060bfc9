"""Read a CommonRoad scenario (XML, versions 2018b and 2020a) into the trajectory table.

CommonRoad (Althoff, Koschi & Manzinger 2017, https://commonroad.in.tum.de) publishes real highway scenes, among
them NGSIM's US-101 and I-80 with lane geometry: ``<lanelet>`` elements (left and right bounds, ``adjacentLeft`` /
``adjacentRight`` neighbours of the same driving direction) and dynamic obstacles (``<dynamicObstacle>`` in 2020a,
``<obstacle>`` with ``<role>dynamic</role>`` in 2018b) whose ``<initialState>`` and ``<trajectory>`` states carry
position, orientation, velocity and (optionally) acceleration at integer time steps of ``timeStepSize`` seconds.

* ``vehicle``: the obstacle id; ``t = time step * timeStepSize`` [s]; ``x, y`` the position [m] (exact values, or
  the middle of an interval / the centre of an uncertainty shape); ``heading`` the orientation [rad]; ``length``
  from the obstacle's rectangle [m]; ``style`` the obstacle type (``car``, ``truck``, ...); one ``episode``.
* ``lane``: the lanelet whose centreline is nearest to the position, numbered by its ``adjacentRight`` hops to the
  rightmost lanelet (0 = rightmost, the project's convention); ``lanes`` = 1 + hops right + hops left.
* speeds are smoothed and resampled to the decision period (:mod:`drive_irl.sources.recordings`); leaders, gaps and
  meta-actions are derived by :func:`drive_irl.schema.complete`.

The XML is read with the standard library's ElementTree (no ``commonroad-io`` dependency: its scenario objects
are not needed for a table); entities are not expanded.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.sources.recordings import DECISION_PERIOD, SMOOTH_WINDOW, finish, resample, smooth_speeds

__all__ = ["CommonRoadError", "read_commonroad", "lanelet_lanes"]


class CommonRoadError(DriveIRLError):
    """A CommonRoad file is missing, malformed or has no dynamic obstacles."""


def _value(el: ET.Element | None) -> float:
    """An ``<exact>`` value, or the middle of ``<intervalStart>``/``<intervalEnd>``; NaN when absent."""
    if el is None:
        return float("nan")
    ex = el.find("exact")
    if ex is not None and ex.text is not None:
        return float(ex.text)
    lo, hi = el.find("intervalStart"), el.find("intervalEnd")
    if lo is not None and hi is not None:
        return 0.5 * (float(lo.text) + float(hi.text))
    return float("nan")


def _position(el: ET.Element | None) -> tuple[float, float]:
    if el is None:
        return float("nan"), float("nan")
    p = el.find("point")
    if p is None:
        p = el.find("*/center")
    if p is None:
        return float("nan"), float("nan")
    return float(p.findtext("x")), float(p.findtext("y"))


def _polyline(el: ET.Element) -> np.ndarray:
    return np.array([[float(p.findtext("x")), float(p.findtext("y"))] for p in el.findall("point")])


def lanelet_lanes(root: ET.Element) -> tuple[dict[str, np.ndarray], dict[str, tuple[int, int]]]:
    """Centrelines of the lanelets (id -> (P, 2) array) and their ``(lane, lanes)``: lane 0 = rightmost."""
    centre: dict[str, np.ndarray] = {}
    right: dict[str, str | None] = {}
    left: dict[str, str | None] = {}
    for ll in root.iter("lanelet"):
        lid = ll.get("id")
        lb, rb = ll.find("leftBound"), ll.find("rightBound")
        if lid is None or lb is None or rb is None:
            continue
        L, R = _polyline(lb), _polyline(rb)
        n = min(len(L), len(R))
        if n < 2:
            continue
        centre[lid] = 0.5 * (L[:n] + R[:n])
        for tag, d in (("adjacentRight", right), ("adjacentLeft", left)):
            a = ll.find(tag)
            d[lid] = a.get("ref") if a is not None and a.get("drivingDir", "same") == "same" else None

    def hops(lid: str, side: dict) -> int:
        k, seen = 0, {lid}
        while side.get(lid) is not None and side[lid] in centre and side[lid] not in seen:
            lid = side[lid]
            seen.add(lid)
            k += 1
        return k

    lanes = {lid: (hops(lid, right), hops(lid, right) + hops(lid, left) + 1) for lid in centre}
    return centre, lanes


def _nearest_lanelet(P: np.ndarray, centre: dict[str, np.ndarray]) -> np.ndarray:
    """Index into ``list(centre)`` of the centreline nearest to each point of P (N, 2)."""
    best = np.full(len(P), np.inf)
    arg = np.zeros(len(P), dtype=int)
    for k, C in enumerate(centre.values()):
        a, b = C[:-1], C[1:]
        ab = b - a
        L2 = np.maximum((ab ** 2).sum(axis=1), 1e-12)
        u = np.clip(((P[:, None, :] - a[None]) * ab[None]).sum(axis=2) / L2[None], 0.0, 1.0)
        q = a[None] + u[..., None] * ab[None]
        d = np.sqrt(((P[:, None, :] - q) ** 2).sum(axis=2)).min(axis=1)
        better = d < best
        best[better] = d[better]
        arg[better] = k
    return arg


def read_commonroad(
    path: str | os.PathLike,
    *,
    period: float = DECISION_PERIOD,
    smooth: float = SMOOTH_WINDOW,
    episode: int = 0,
) -> pd.DataFrame:
    """Read a CommonRoad scenario's dynamic obstacles into a trajectory table.

    Parameters
    ----------
    path : path
        CommonRoad XML file.
    period : float
        Decision period [s] to resample to.
    smooth : float
        Savitzky-Golay window [s] for the speeds (0: none).
    episode : int
        Value of the ``episode`` column.

    Returns
    -------
    pandas.DataFrame
        The trajectory table, plus the columns ``length`` [m] and ``lanelet`` (lanelet id).

    Raises
    ------
    CommonRoadError
        Missing or malformed file, no lanelets, no dynamic obstacle.

    Examples
    --------
    >>> df = read_commonroad("USA_US101-3_3_T-1.xml")  # doctest: +SKIP
    """
    path = Path(path)
    if not path.exists():
        raise CommonRoadError(f"{path}: no such file")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise CommonRoadError(f"{path}: not a CommonRoad XML file: {exc}") from None
    if root.tag != "commonRoad":
        raise CommonRoadError(f"{path}: root element <{root.tag}>, expected <commonRoad>")
    try:
        dt = float(root.get("timeStepSize", "0.1"))
    except ValueError:
        raise CommonRoadError(f"{path}: timeStepSize {root.get('timeStepSize')!r} is not a number") from None
    centre, lanes = lanelet_lanes(root)
    if not centre:
        raise CommonRoadError(f"{path}: no <lanelet> with left and right bounds")
    obs = [o for o in root if o.tag == "dynamicObstacle" or (o.tag == "obstacle" and o.findtext("role") == "dynamic")]
    rows = []
    for o in obs:
        vid = o.get("id")
        length = o.findtext("shape/rectangle/length")
        states = [o.find("initialState")] + o.findall("trajectory/state")
        for st in states:
            if st is None:
                continue
            x, y = _position(st.find("position"))
            step = _value(st.find("time"))
            rows.append({"vehicle": vid, "step": step, "x": x, "y": y, "speed": _value(st.find("velocity")),
                         "heading": _value(st.find("orientation")), "length": float(length) if length else np.nan,
                         "style": o.findtext("type") or "unknown"})
    if not rows:
        raise CommonRoadError(f"{path}: no dynamic obstacle with states")
    df = pd.DataFrame(rows)
    bad = df[["step", "x", "y", "speed"]].isna().any(axis=1).to_numpy()
    if bad.any():
        r = df.iloc[int(np.flatnonzero(bad)[0])]
        raise CommonRoadError(f"{path}: obstacle {r['vehicle']} time step {r['step']}: a state without time, "
                              f"position or velocity")
    df = df.drop_duplicates(["vehicle", "step"]).sort_values(["vehicle", "step"], kind="stable").reset_index(drop=True)
    df["t"] = df["step"] * dt
    df = smooth_speeds(df, rate=1.0 / dt, window=smooth)
    ids = list(centre)
    k = _nearest_lanelet(df[["x", "y"]].to_numpy(float), centre)
    df["lanelet"] = [ids[i] for i in k]
    df["lane"] = [lanes[ids[i]][0] for i in k]
    df["lanes"] = [lanes[ids[i]][1] for i in k]
    df["episode"] = episode
    df = resample(df.drop(columns=["step"]), period=period)
    return finish(df, source=str(path), reader="commonroad", time_step=dt, period=period, smooth_s=smooth,
                  benchmark_id=root.get("benchmarkID"))
