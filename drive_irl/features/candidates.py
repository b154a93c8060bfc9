"""Candidate trajectories at the decision points of a recorded vehicle, and their features.

The input of sampled-trajectory MaxEnt IRL (:mod:`drive_irl.irl.sampled`; Kuderer, Gulati & Burgard 2015,
"Learning driving styles for autonomous vehicles from demonstration"; Huang, Wu & Lv 2021, "Driving behavior
modeling using naturalistic human driving data with inverse reinforcement learning", on NGSIM). No dynamics model
and no simulator: at a decision point ``t0`` of a vehicle, with its recorded state ``(s, d, v, a)`` in the
episode's road frame (:func:`lane_coordinates`), candidates over a horizon ``T`` are

* longitudinal: quartic polynomials ``s(t)`` from ``(s0, v0, a0)`` to a target speed ``v0 + dv`` with zero
  acceleration at ``T`` (``dv`` from ``speed_offsets``, speeds kept >= 0);
* lateral: quintic polynomials ``d(t)`` from ``(d0, d'0, 0)`` to the centre of the current lane or of a
  neighbouring lane, at rest laterally at ``T``;

every combination of the two. Candidate 0 is the *recorded* trajectory's nearest member of the same family: the
quartic to the recorded speed at ``t0 + T`` and the quintic to the recorded lateral offset at ``t0 + T``, so that
its features are computed exactly like the others' (the raw recorded positions carry measurement noise that
finite differences would turn into jerk no polynomial has).

Features are evaluated on a time grid of step ``dt`` against the *recorded* motion of the other vehicles of the
episode (linearly interpolated between their rows); they are normalised like the per-step driving features
(:mod:`drive_irl.features.driving`) and averaged over the grid:

============  ======  ===============================================================================
feature       unit    definition (mean over the grid unless said)
============  ======  ===============================================================================
speed         m/s     ``v / 40`` clipped to [0, 1]
accel         m/s^2   ``min(|s''|, 5) / 5``
jerk          m/s^3   ``min(sqrt(s'''^2 + d'''^2), 10) / 10``
right_lane    lane    ``1 - lane / (lanes - 1)`` of the lane whose centre is nearest to ``d(t)``
headway       s       ``min(gap / v, 4) / 4`` to the nearest vehicle ahead in that lane; 1 without one
ttc           s       ``min(1, 2 s / TTC)`` to that vehicle when closing on it (TTC = gap / closing speed), else 0
collision     --      1 if the candidate overlaps another vehicle (same lane, centre distance < half the lengths
                      plus 0.5 m) at any grid time, else 0 (not averaged)
lane_change   --      1 if the target lane differs from the current lane (not averaged)
============  ======  ===============================================================================

Written with numpy by hand because no library of the field generates Frenet candidates against recorded traffic
(CommonRoad's planners need a drivability checker and their own scenario objects); everything is vectorised over
candidates x grid times x other vehicles.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import (
    ACCEL_CLIP,
    DRIVING_FEATURES,
    HEADWAY_CLIP,
    JERK_CLIP,
    SPEED_SCALE,
    TTC_REF,
)
from drive_irl.schema import ACTIONS, NOMINAL_LENGTH, road_frame
from drive_irl.specs import FeatureSpec

__all__ = ["CANDIDATE_FEATURES", "CandidateConfig", "CandidateSet", "candidate_sets", "JERK_CLIP", "TTC_REF",
           "candidate_specs", "HEADWAY_CLIP_GRID"]

COLLISION_MARGIN = 0.5  # [m]
#: [s] headway clips tried by ``CandidateConfig(headway_clip="auto")`` (the fit keeps the most likely one)
HEADWAY_CLIP_GRID: tuple[float, ...] = (1.0, 1.5, 2.0, 3.0, 4.0, 6.0)

#: Default features of the sampled method, in order.
CANDIDATE_FEATURES: tuple[str, ...] = ("speed", "accel", "jerk", "right_lane", "headway", "ttc", "collision",
                                       "lane_change")


def candidate_specs(names: Sequence[str] = CANDIDATE_FEATURES, *,
                    headway_clip: float = HEADWAY_CLIP) -> list[FeatureSpec]:
    """FeatureSpecs of candidate features (the driving features' definitions, averaged over a candidate);
    ``headway_clip`` [s] the clip of the headway feature (:class:`CandidateConfig`)."""
    unknown = [n for n in names if n not in CANDIDATE_FEATURES]
    if unknown:
        raise DriveIRLError(f"unknown candidate feature(s) {unknown}; known: {list(CANDIDATE_FEATURES)}")
    specs = [DRIVING_FEATURES[n] for n in names]
    if float(headway_clip) != HEADWAY_CLIP:
        specs = [replace(f, description=f"min(gap / speed, {float(headway_clip):g}) / {float(headway_clip):g}; "
                                        "1 without leader") if f.name == "headway" else f for f in specs]
    return specs


@dataclass(frozen=True)
class CandidateConfig:
    """How candidates are generated.

    Attributes
    ----------
    horizon : float
        Candidate length T [s] (3-5 s in the literature); a decision point needs recorded motion up to ``t0 + T``.
    dt : float
        Feature grid step [s].
    speed_offsets : tuple of float
        Target speed minus current speed [m/s].
    decision_every : float
        Seconds between the decision points of a vehicle [s] (0: every row).
    features : tuple of str
    accel_threshold : float
        [m/s^2] mean acceleration over the horizon that maps a keep-lane candidate to FASTER / SLOWER
        (:meth:`CandidateSet.meta_actions`).
    headway_clip : float or "auto"
        [s] time headways above this count as this (the headway feature is ``min(gap / v, clip) / clip``).
        ``"auto"``: the headway feature is computed for every clip of :data:`HEADWAY_CLIP_GRID` and the fit
        (:func:`drive_irl.irl.sampled.choose_headway_clip`) keeps the one under which the recording is most likely.
        Why it matters: a linear weight on a clipped headway is the driver's mean trade-off over 0 ... clip; a
        driver who keeps long headways but drives much of the time beyond any leader's influence dilutes it (on
        the highway-env IDM/MOBIL recording a 4 s clip gave the calm style the lower headway weight; see
        ``docs/real_recordings.md``).
    """

    horizon: float = 3.0
    dt: float = 0.25
    speed_offsets: tuple[float, ...] = (-6.0, -4.0, -2.5, -1.5, -0.5, 0.0, 0.5, 1.5, 2.5, 4.0, 6.0)
    decision_every: float = 1.0
    features: tuple[str, ...] = CANDIDATE_FEATURES
    accel_threshold: float = 0.5
    headway_clip: float | str = "auto"

    def clips(self) -> tuple[float, ...]:
        """The headway clips [s] to compute: the grid for ``"auto"``, else the one clip."""
        return HEADWAY_CLIP_GRID if self.headway_clip == "auto" else (float(self.headway_clip),)

    def feature_clip(self) -> float:
        """[s] the clip of the ``headway`` feature column (``"auto"``: :data:`HEADWAY_CLIP` until chosen)."""
        return HEADWAY_CLIP if self.headway_clip == "auto" else float(self.headway_clip)

    def to_dict(self) -> dict:
        return {"horizon": self.horizon, "dt": self.dt, "speed_offsets": list(self.speed_offsets),
                "decision_every": self.decision_every, "features": list(self.features),
                "accel_threshold": self.accel_threshold, "headway_clip": self.headway_clip}


@dataclass
class CandidateSet:
    """Candidates of many decision points, padded to a common count.

    Attributes
    ----------
    features : numpy.ndarray, shape (D, C, K)
        Features of candidate c at decision d; candidate 0 is the recorded trajectory's.
    valid : numpy.ndarray of bool, shape (D, C)
        Which candidates exist (padding is False; candidate 0 always True).
    end : numpy.ndarray, shape (D, C, 2)
        Position ``(s, d)`` [m] at the horizon of each candidate (road frame).
    recorded_end : numpy.ndarray, shape (D, 2)
        Recorded position at the horizon.
    lateral : numpy.ndarray of int, shape (D, C)
        Target lane minus current lane (-1, 0, +1); for the recorded candidate the recorded lane change.
    target_dv : numpy.ndarray, shape (D, C)
        Target speed minus current speed [m/s].
    rows : pandas.DataFrame
        One row per decision: ``episode, vehicle, t, style``, the row index into the source table (``row``), lane
        and speed.
    start : numpy.ndarray, shape (D, 4)
        ``(s0, d0, v0, d'0)`` at the decision [m, m, m/s, m/s].
    leader : numpy.ndarray, shape (D, 2, G)
        Recorded ``s`` [m] and speed [m/s] over the horizon of the nearest vehicle ahead in the ego's lane at the
        decision time (NaN: none); what a car-following model follows.
    headway_alt : numpy.ndarray, shape (D, C, H), optional
        The headway feature under each clip of ``config.clips()`` (``headway_clip="auto"``; None otherwise).
    """

    features: np.ndarray
    valid: np.ndarray
    end: np.ndarray
    recorded_end: np.ndarray
    lateral: np.ndarray
    target_dv: np.ndarray
    rows: pd.DataFrame
    start: np.ndarray | None = None
    leader: np.ndarray | None = None
    config: CandidateConfig = field(default_factory=CandidateConfig)
    info: dict = field(default_factory=dict)
    headway_alt: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.features)

    def subset(self, mask: np.ndarray) -> "CandidateSet":
        """The decisions where ``mask`` (shape (D,)) is True."""
        m = np.asarray(mask, dtype=bool)
        return CandidateSet(self.features[m], self.valid[m], self.end[m], self.recorded_end[m], self.lateral[m],
                            self.target_dv[m], self.rows[m].reset_index(drop=True),
                            None if self.start is None else self.start[m], None if self.leader is None else self.leader[m],
                            self.config, dict(self.info), None if self.headway_alt is None else self.headway_alt[m])

    def with_headway_clip(self, clip: float) -> CandidateSet:
        """The same candidates with the headway feature under ``clip`` [s], one of ``config.clips()`` (needs
        ``headway_alt``); its config says ``headway_clip=clip``."""
        clips = self.config.clips()
        if self.headway_alt is None or float(clip) not in clips:
            raise DriveIRLError(f"headway clip {clip} s was not computed for these candidates (computed: "
                                f"{list(clips)} s); generate them with CandidateConfig(headway_clip='auto')")
        F = self.features.copy()
        if "headway" in self.config.features:
            F[..., self.config.features.index("headway")] = self.headway_alt[..., clips.index(float(clip))]
        return CandidateSet(F, self.valid, self.end, self.recorded_end, self.lateral, self.target_dv, self.rows,
                            self.start, self.leader, replace(self.config, headway_clip=float(clip)), dict(self.info))

    def meta_actions(self) -> np.ndarray:
        """Index into :data:`drive_irl.schema.ACTIONS` of each candidate, shape (D, C): a lane change to the left
        (right) is LANE_LEFT (LANE_RIGHT); keeping the lane, a mean acceleration ``dv / T`` above (below minus)
        ``accel_threshold`` is FASTER (SLOWER), else IDLE. Padding: -1."""
        A = {a: i for i, a in enumerate(ACTIONS)}
        acc = self.target_dv / self.config.horizon
        thr = self.config.accel_threshold
        a = np.where(acc > thr, A["FASTER"], np.where(acc < -thr, A["SLOWER"], A["IDLE"]))
        a = np.where(self.lateral > 0, A["LANE_LEFT"], np.where(self.lateral < 0, A["LANE_RIGHT"], a))
        return np.where(self.valid, a, -1)


def _quartic(s0: np.ndarray, v0: np.ndarray, a0: np.ndarray, vT: np.ndarray, T: float, t: np.ndarray):
    """Longitudinal quartics (N,) -> position, speed, accel, jerk on the grid, each (N, G)."""
    # s = s0 + v0 t + a0/2 t^2 + c3 t^3 + c4 t^4 with s'(T) = vT, s''(T) = 0
    b1 = vT - v0 - a0 * T
    b2 = -a0
    # [3T^2 4T^3; 6T 12T^2] [c3 c4] = [b1 b2]
    det = 3 * T**2 * 12 * T**2 - 4 * T**3 * 6 * T
    c3 = (b1 * 12 * T**2 - 4 * T**3 * b2) / det
    c4 = (3 * T**2 * b2 - 6 * T * b1) / det
    tt = t[None, :]
    s = s0[:, None] + v0[:, None] * tt + 0.5 * a0[:, None] * tt**2 + c3[:, None] * tt**3 + c4[:, None] * tt**4
    v = v0[:, None] + a0[:, None] * tt + 3 * c3[:, None] * tt**2 + 4 * c4[:, None] * tt**3
    a = a0[:, None] + 6 * c3[:, None] * tt + 12 * c4[:, None] * tt**2
    j = 6 * c3[:, None] + 24 * c4[:, None] * tt
    return s, v, a, j


def _quintic(d0: np.ndarray, vd0: np.ndarray, dT: np.ndarray, T: float, t: np.ndarray):
    """Lateral quintics (N,) from (d0, vd0, 0) to (dT, 0, 0) -> position and jerk on the grid, each (N, G)."""
    # d = d0 + vd0 t + c3 t^3 + c4 t^4 + c5 t^5 (d''(0) = 0)
    M = np.array([[T**3, T**4, T**5], [3 * T**2, 4 * T**3, 5 * T**4], [6 * T, 12 * T**2, 20 * T**3]])
    rhs = np.stack([dT - d0 - vd0 * T, -vd0, np.zeros_like(d0)])
    c = np.linalg.solve(M, rhs)  # (3, N)
    tt = t[None, :]
    d = d0[:, None] + vd0[:, None] * tt + c[0][:, None] * tt**3 + c[1][:, None] * tt**4 + c[2][:, None] * tt**5
    jd = 6 * c[0][:, None] + 24 * c[1][:, None] * tt + 60 * c[2][:, None] * tt**2
    return d, jd


#: [m] only vehicles within this distance of the ego at the decision time are surrounding traffic
NEIGHBOUR_RANGE = 150.0
#: at most this many nearest surrounding vehicles (by distance along the road at the decision time) are checked
MAX_NEIGHBOURS = 16
_CHUNK = 1024  # decisions evaluated at once (memory: chunk x candidates x grid x neighbours floats)


def lane_coordinates(df: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, dict]:
    """Road coordinates of every row: ``s`` [m] along the episode's direction of travel
    (:func:`drive_irl.schema.road_frame`) and ``d = lane * W + offset`` [m] across it, with ``W`` the episode's
    lane width and ``offset`` the row's lateral distance from the median of its (edge, lane), clipped to +-W/2.

    Lateral positions are measured from the lane index, not from the map, so that a road that bends a little or
    edges whose lanes sit at different places (SUMO networks) still give lane centres at ``l * W``.

    Returns
    -------
    (s, d, widths) : arrays of shape (rows,) and ``{episode: W [m]}`` (median spacing of adjacent lane medians on
    one edge; 3.5 m when the data has one lane)
    """
    s, d = road_frame(df)
    lane = pd.to_numeric(df["lane"], errors="coerce").to_numpy(float)
    # pandas 3 keeps NA through astype(str): missing edges become "" so that groupby does not drop them
    edge = df["edge"].astype(object).where(df["edge"].notna(), "").astype(str).to_numpy() if "edge" in df.columns \
        else np.full(len(df), "")
    key = pd.DataFrame({"episode": df["episode"].to_numpy(), "edge": edge, "lane": lane, "d": d})
    med = key.groupby(["episode", "edge", "lane"], dropna=False)["d"].transform("median").to_numpy()
    cen = key.groupby(["episode", "edge", "lane"], dropna=True)["d"].median().reset_index()
    widths: dict = {}
    for ep, part in cen.groupby("episode"):
        steps = []
        for _, e in part.groupby("edge"):
            e = e.sort_values("lane")
            dl = np.diff(e["lane"].to_numpy())
            dd = np.diff(e["d"].to_numpy())
            steps += list(np.abs(dd[dl == 1]))
        w = float(np.median(steps)) if steps else 3.5
        widths[ep] = w if 1.5 <= w <= 6.0 else 3.5
    W = np.array([widths.get(e, 3.5) for e in df["episode"].to_numpy()])
    off = np.clip(np.nan_to_num(d - med), -W / 2, W / 2)
    return s, np.nan_to_num(lane) * W + off, widths


def _on_grid(tg: np.ndarray, t: np.ndarray, values: Sequence[np.ndarray]) -> list[np.ndarray]:
    """Values of one vehicle interpolated onto the episode grid ``tg``; NaN outside its recorded time span."""
    inside = (tg >= t[0] - 1e-9) & (tg <= t[-1] + 1e-9)
    out = []
    for v in values:
        g = np.full(len(tg), np.nan)
        g[inside] = np.interp(tg[inside], t, v)
        out.append(g)
    return out


def candidate_sets(df: pd.DataFrame, *, config: CandidateConfig | None = None) -> CandidateSet:
    """Candidates and their features at every decision point of every vehicle of a trajectory table.

    A decision point is the first row of each ``config.decision_every`` seconds of a vehicle, not crashed, with
    recorded motion of the same vehicle up to ``t + horizon`` (so that the recorded candidate and the final
    displacement exist). Times are put on one grid of step ``dt`` per episode (decision times rounded to it).

    Parameters
    ----------
    df : pandas.DataFrame
        Trajectory table (``drive_irl.schema``) with positions ``x, y``; every vehicle of an episode is surrounding
        traffic for the others (the :data:`MAX_NEIGHBOURS` nearest within :data:`NEIGHBOUR_RANGE` at the decision
        time, and laterally on the map within the road's width plus a lane: a ramp beside the road is not a lane). An optional ``length`` column [m] gives the vehicles' lengths (default 4.5 m).

    Returns
    -------
    CandidateSet

    Raises
    ------
    DriveIRLError
        If no vehicle has a decision point (every recording shorter than the horizon).
    """
    cfg = config or CandidateConfig()
    for n in cfg.features:
        if n not in CANDIDATE_FEATURES:
            raise DriveIRLError(f"unknown candidate feature {n!r}; known: {list(CANDIDATE_FEATURES)}")
    if cfg.horizon <= 0 or cfg.dt <= 0 or cfg.dt > cfg.horizon or cfg.decision_every < 0:
        raise DriveIRLError(f"candidates need 0 < dt <= horizon and decision_every >= 0, got dt={cfg.dt} s, "
                            f"horizon={cfg.horizon} s, decision_every={cfg.decision_every} s")
    if not len(cfg.speed_offsets):
        raise DriveIRLError("candidates need at least one speed offset")
    if cfg.headway_clip != "auto" and not (isinstance(cfg.headway_clip, (int, float))
                                           and np.isfinite(cfg.headway_clip) and cfg.headway_clip > 0):
        raise DriveIRLError(f"candidates need headway_clip > 0 s or 'auto', got {cfg.headway_clip!r}")
    clips = cfg.clips()
    T = float(cfg.horizon)
    G = int(round(T / cfg.dt)) + 1
    dt = T / (G - 1)
    grid = np.arange(G) * dt
    offs = np.asarray(cfg.speed_offsets, dtype=float)
    C = 1 + 3 * len(offs)
    df = df.reset_index(drop=True)
    s_all, d_all, widths = lane_coordinates(df)
    _, d_geo = road_frame(df)  # the map's lateral position: tells a parallel road (a ramp) from a lane
    length_all = (pd.to_numeric(df["length"], errors="coerce").to_numpy(float) if "length" in df.columns
                  else np.full(len(df), NOMINAL_LENGTH))
    length_all = np.where(np.isnan(length_all), NOMINAL_LENGTH, length_all)
    lane_all = pd.to_numeric(df["lane"], errors="coerce").to_numpy(float)
    lanes_all = pd.to_numeric(df["lanes"], errors="coerce").to_numpy(float)
    accel_all = pd.to_numeric(df["accel"], errors="coerce").to_numpy(float)
    speed_all = df["speed"].to_numpy(float)
    t_all = df["t"].to_numpy(float)
    crashed_all = df["crashed"].to_numpy(bool)
    veh_all = df["vehicle"].astype(str).to_numpy()
    parts: list[tuple] = []
    row_parts: list[pd.DataFrame] = []
    for ep, idx in df.groupby("episode", sort=True).indices.items():
        idx = np.asarray(idx)
        lanes_here = lane_all[idx]
        if not np.isfinite(lanes_here).any():
            continue
        n_lanes = int(max(np.nanmax(lanes_all[idx]) if np.isfinite(lanes_all[idx]).any() else 1,
                          np.nanmax(lanes_here) + 1))
        centres = np.arange(n_lanes) * widths.get(ep, 3.5)
        t_min = float(t_all[idx].min())
        n_grid = int(np.ceil((t_all[idx].max() - t_min) / dt + 1e-9)) + 1
        tg = t_min + np.arange(n_grid) * dt
        vehs = pd.unique(veh_all[idx])
        V = len(vehs)
        Sg, Dg, Vg, Gg = (np.full((V, n_grid), np.nan) for _ in range(4))
        lengths = np.zeros(V)
        dec: dict[str, list] = {k: [] for k in ("veh", "row", "k0", "lane_end")}
        order_v = {v: i for i, v in enumerate(vehs)}
        vi_rows = pd.Series(np.arange(len(idx))).groupby(pd.Series(veh_all[idx]).map(order_v).to_numpy()).indices
        for vi in range(V):
            m = idx[np.asarray(vi_rows[vi])]
            m = m[np.argsort(t_all[m], kind="stable")]
            tv = t_all[m]
            Sg[vi], Dg[vi], Vg[vi], Gg[vi] = _on_grid(tg, tv, (s_all[m], d_all[m], speed_all[m], d_geo[m]))
            lengths[vi] = float(np.median(length_all[m]))
            ok = (tv + T <= tv[-1] + 1e-6) & ~crashed_all[m]
            if cfg.decision_every > 0:
                bucket = np.floor((tv - tv[0]) / cfg.decision_every + 1e-9)
                first = np.r_[True, bucket[1:] != bucket[:-1]]
                ok &= first
            sel = np.flatnonzero(ok)
            if not len(sel):
                continue
            k_end = np.clip(np.searchsorted(tv, tv[sel] + T - 1e-9), 0, len(tv) - 1)
            dec["veh"] += [vi] * len(sel)
            dec["row"] += list(m[sel])
            dec["k0"] += list(np.rint((tv[sel] - t_min) / dt).astype(int))
            dec["lane_end"] += list(lane_all[m[k_end]])
        if not dec["veh"]:
            continue
        dv_i = np.asarray(dec["veh"])
        rows = np.asarray(dec["row"])
        k0 = np.minimum(np.asarray(dec["k0"]), n_grid - G)
        cols = k0[:, None] + np.arange(G)[None, :]
        s_rec, d_rec, v_rec = Sg[dv_i[:, None], cols], Dg[dv_i[:, None], cols], Vg[dv_i[:, None], cols]
        keep = np.isfinite(s_rec).all(axis=1) & np.isfinite(d_rec).all(axis=1)
        dv_i, rows, k0, cols = dv_i[keep], rows[keep], k0[keep], cols[keep]
        s_rec, d_rec, v_rec = s_rec[keep], d_rec[keep], v_rec[keep]
        lane_end = np.asarray(dec["lane_end"])[keep]
        Dn = len(rows)
        if not Dn:
            continue
        v0 = speed_all[rows]
        a0 = np.clip(np.nan_to_num(accel_all[rows]), -8.0, 5.0)
        prev = Dg[dv_i, np.maximum(k0 - 1, 0)]
        d_dot = np.where(np.isfinite(prev), (d_rec[:, 1] - prev) / (2 * dt), (d_rec[:, 1] - d_rec[:, 0]) / dt)
        lane0 = np.clip(np.nan_to_num(lane_all[rows]), 0, n_lanes - 1).astype(int)
        # targets (Dn, C): candidate 0 recorded, then lateral -1, 0, +1 x speed offsets
        lat = np.zeros((Dn, C), dtype=int)
        lat[:, 0] = np.clip(np.nan_to_num(lane_end - lane0), -1, 1).astype(int)
        lat[:, 1:] = np.repeat(np.array([-1, 0, 1]), len(offs))[None, :]
        tgt_lane = lane0[:, None] + lat
        valid = (tgt_lane >= 0) & (tgt_lane < n_lanes)
        valid[:, 0] = True
        vT = np.maximum(v0[:, None] + np.tile(offs, 3)[None, :], 0.0)
        vT = np.column_stack([v_rec[:, -1], vT])
        dT = np.where(valid, centres[np.clip(tgt_lane, 0, n_lanes - 1)], 0.0)
        dT[:, 0] = d_rec[:, -1]
        S_c, V_c, A_c, J_c = _quartic(np.repeat(s_rec[:, 0], C), np.repeat(v0, C), np.repeat(a0, C), vT.ravel(), T, grid)
        D_c, JD_c = _quintic(np.repeat(d_rec[:, 0], C), np.repeat(d_dot, C), dT.ravel(), T, grid)
        V_c = np.maximum(V_c, 0.0)
        shape = (Dn, C, G)
        S_c, V_c, A_c, J_c, D_c, JD_c = (a.reshape(shape) for a in (S_c, V_c, A_c, J_c, D_c, JD_c))
        lane_c = np.abs(D_c[..., None] - centres).argmin(axis=-1)
        lane_g = np.where(np.isnan(Dg), -1, np.abs(np.nan_to_num(Dg)[..., None] - centres).argmin(axis=-1))
        F = np.zeros((Dn, C, len(cfg.features)))
        HW = np.zeros((Dn, C, len(clips)))
        lead_track = np.full((Dn, 2, G), np.nan)
        K = min(MAX_NEIGHBOURS, max(V - 1, 1))
        for a in range(0, Dn, _CHUNK):
            b = slice(a, min(a + _CHUNK, Dn))
            dist = np.abs(Sg[:, k0[b]].T - s_rec[b, :1])  # (chunk, V)
            dist = np.where(np.isnan(dist), np.inf, dist)
            dist[np.arange(dist.shape[0]), dv_i[b]] = np.inf
            nb = np.argsort(dist, axis=1)[:, :K] if V > 1 else np.zeros((dist.shape[0], 1), dtype=int)
            near = np.take_along_axis(dist, nb, axis=1) < NEIGHBOUR_RANGE if V > 1 else np.zeros(nb.shape, bool)
            # not on this carriageway: laterally further away on the map than the road is wide (a ramp beside it)
            lat_gap = np.abs(Gg[nb, k0[b][:, None]] - Gg[dv_i[b], k0[b]][:, None])
            near &= ~(lat_gap > (n_lanes + 1) * widths.get(ep, 3.5))
            cb = cols[b]
            So = np.where(near[..., None], Sg[nb[..., None], cb[:, None, :]], np.nan)  # (chunk, K, G)
            Vo = Vg[nb[..., None], cb[:, None, :]]
            Lo = np.where(near[..., None], lane_g[nb[..., None], cb[:, None, :]], -1)
            # the leader a car-following model would follow: nearest ahead in the ego's lane at the decision time
            ahead = near & (Lo[:, :, 0] == lane0[b][:, None]) & (So[:, :, 0] > s_rec[b, :1])
            dsa = np.where(ahead, So[:, :, 0] - s_rec[b, :1], np.inf)
            j = dsa.argmin(axis=1)
            got = np.isfinite(dsa[np.arange(len(j)), j])
            lead_track[b, 0] = np.where(got[:, None], So[np.arange(len(j)), j], np.nan)
            lead_track[b, 1] = np.where(got[:, None], Vo[np.arange(len(j)), j], np.nan)
            F[b], HW[b] = _features(cfg.features, S_c[b], V_c[b], A_c[b], J_c[b], JD_c[b], lane_c[b], n_lanes, So,
                                    Vo, Lo, lengths[nb], lengths[dv_i[b]], lat[b], clips)
        F[~valid] = 0.0
        HW[~valid] = 0.0
        E = np.stack([S_c[:, :, -1], D_c[:, :, -1]], axis=-1)
        parts.append((F, valid, E, np.column_stack([s_rec[:, -1], d_rec[:, -1]]), np.where(valid, lat, 0),
                      np.where(valid, vT - v0[:, None], 0.0), np.column_stack([s_rec[:, 0], d_rec[:, 0], v0, d_dot]),
                      lead_track, HW))
        row_parts.append(pd.DataFrame({"episode": ep, "vehicle": vehs[dv_i], "t": t_all[rows],
                                       "style": df["style"].to_numpy()[rows], "row": rows, "lane": lane0,
                                       "speed": v0}))
    if not parts:
        raise DriveIRLError(f"no decision point: no vehicle is recorded for {T:g} s (the candidate horizon) after "
                            f"any of its rows; shorten the horizon")
    cat = [np.concatenate([p[i] for p in parts]) for i in range(9)]
    return CandidateSet(*cat[:6], pd.concat(row_parts, ignore_index=True), cat[6], cat[7], cfg, {"n_candidates": C},
                        cat[8] if cfg.headway_clip == "auto" else None)


def _features(names: Sequence[str], S: np.ndarray, V: np.ndarray, A: np.ndarray, J: np.ndarray, JD: np.ndarray,
              lane: np.ndarray, n_lanes: int, So: np.ndarray, Vo: np.ndarray, lane_o: np.ndarray,
              length_o: np.ndarray, length_e: np.ndarray, lateral: np.ndarray,
              clips: Sequence[float] = (HEADWAY_CLIP,)) -> tuple[np.ndarray, np.ndarray]:
    """Features (B, N, K) of N candidates at B decisions on G grid times (S ... lane: (B, N, G)) against O
    others (So, Vo, lane_o: (B, O, G); length_o (B, O); length_e (B,); lateral (B, N)), and the headway feature
    under each of the H ``clips`` [s], shape (B, N, H); the ``headway`` column uses ``clips[0]``."""
    half = 0.5 * (length_o[:, None, None, :] + length_e[:, None, None, None])  # (B, 1, 1, O)
    ds = np.swapaxes(So, 1, 2)[:, None] - S[..., None]  # (B, N, G, O)
    same = (np.swapaxes(lane_o, 1, 2)[:, None] == lane[..., None]) & ~np.isnan(ds)
    with np.errstate(invalid="ignore"):
        ahead = same & (ds > 0)
    gap = np.where(ahead, np.maximum(ds - half, 0.0), np.inf)
    lead = gap.argmin(axis=3)
    g = np.take_along_axis(gap, lead[..., None], axis=3)[..., 0]
    Vo_b = np.broadcast_to(np.swapaxes(Vo, 1, 2)[:, None], gap.shape)
    vl = np.take_along_axis(Vo_b, lead[..., None], axis=3)[..., 0]
    has = np.isfinite(g)
    out = {}
    with np.errstate(invalid="ignore", divide="ignore"):
        thw = np.where(has, g / np.maximum(V, 0.1), np.inf)
        closing = np.where(has, V - vl, 0.0)
        inv_ttc = np.where(has & (closing > 0), closing / np.maximum(g, 1e-3), 0.0)
    hw = np.stack([(np.minimum(thw, c) / c).mean(axis=-1) for c in clips], axis=-1)  # no leader: 1
    for n in names:
        if n == "speed":
            out[n] = np.clip(V / SPEED_SCALE, 0.0, 1.0).mean(axis=-1)
        elif n == "accel":
            out[n] = (np.minimum(np.abs(A), ACCEL_CLIP) / ACCEL_CLIP).mean(axis=-1)
        elif n == "jerk":
            out[n] = (np.minimum(np.hypot(J, JD), JERK_CLIP) / JERK_CLIP).mean(axis=-1)
        elif n == "right_lane":
            out[n] = (1.0 - lane / (n_lanes - 1)).mean(axis=-1) if n_lanes > 1 else np.ones(S.shape[:2])
        elif n == "headway":
            # "auto" (several clips): the default clip until the fit chooses one (CandidateSet.with_headway_clip)
            out[n] = hw[..., list(clips).index(HEADWAY_CLIP) if HEADWAY_CLIP in clips else 0]
        elif n == "ttc":
            out[n] = np.minimum(1.0, TTC_REF * np.nan_to_num(inv_ttc)).mean(axis=-1)
        elif n == "collision":
            with np.errstate(invalid="ignore"):
                overlap = same & (np.abs(ds) < half + COLLISION_MARGIN)
            out[n] = overlap.any(axis=(2, 3)).astype(float)
        elif n == "lane_change":
            out[n] = (lateral != 0).astype(float)
    return np.stack([out[n] for n in names], axis=-1), hw
