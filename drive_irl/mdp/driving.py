"""The driving MDP: discretised driving states, the five meta-actions, transitions estimated from trajectories.

A state is ``(speed bin, lane, headway bin)`` (optionally with side-lane and closing flags) plus one absorbing
*crashed* state; the actions are highway-env's
meta-actions (:data:`drive_irl.schema.ACTIONS`). Transitions are counted from consecutive rows of trajectory
tables (any source: highway-env, SUMO) and smoothed towards a structural prior -- the state the action
intends (one speed bin up for FASTER, one lane over for a lane change, same headway) -- so that pairs never
seen still have a plausible next state; those pairs are reported in :attr:`DrivingMDP.unseen`.

Features are evaluated at each state's representative values with the definitions of
:mod:`drive_irl.features.driving`, so learned weights mean the same on the MDP and on raw trajectories.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd
import scipy.sparse as sp

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import (
    ACCEL_CLIP,
    DEFAULT_FEATURES,
    GAP_CLIP,
    HEADWAY_CLIP,
    SPEED_SCALE,
    feature_specs,
)
from drive_irl.mdp.demonstrations import Demonstrations
from drive_irl.mdp.tabular import TabularMDP, long_run_distribution
from drive_irl.schema import ACTIONS, SIDE_COLUMNS

__all__ = ["DISCRETISATION_KEYS", "Discretisation", "DrivingMDP", "SIDE_GAPS", "build_driving_mdp", "has_side_gaps", "to_demonstrations",
           "state_features", "long_run_speed"]

A_LEFT, A_IDLE, A_RIGHT, A_FASTER, A_SLOWER = range(5)


#: Names of the side-gap columns, in schema order.
SIDE_GAPS: tuple[str, ...] = tuple(c.name for c in SIDE_COLUMNS)


@dataclass(frozen=True)
class Discretisation:
    """How continuous driving states map to MDP states.

    A state is ``(speed bin, lane, headway bin[, closing][, side])`` plus the absorbing crashed state. With ``side_lanes``
    the state also says whether the lane to the left and the lane to the right are *clear* for a lane change:
    the lane exists, its leader is at least ``side_headway`` seconds (at the ego's speed) ahead and its follower at
    least ``side_rear_gap`` metres behind. Without it a planner changes lanes blind: in dense traffic the crash
    risk of a lane change depends mostly on the target lane's leader gap (measured on random exploration of the
    default scenario: 60-100% crashes within two steps below 5 m, 8-20% above 20 m, 18% when keeping the lane).
    With ``closing`` the state also says whether the ego is closing on its leader, faster than it by more than
    ``closing_speed``: a time headway alone does not tell a planner that the gap is about to vanish (on random
    exploration of the default scenario, below 0.5 s of headway 48% of the steps closing by more than 2.5 m/s ended
    in a crash at the next step, none of the others).

    Attributes
    ----------
    speeds : tuple of float
        Representative speeds [m/s] (highway-env's target speeds); a speed maps to the nearest.
    lanes : int
        Number of lanes; lane 0 is the rightmost.
    headway_edges : tuple of float
        Time-headway bin edges [s]; bin ``i`` is ``[edges[i-1], edges[i])``, the last bin open (and "no leader").
    decision_period : float
        Seconds between decisions [s] (the ``accel`` feature of FASTER/SLOWER is one speed step per period).
    side_lanes : bool
        Add the left/right clear flags to the state (needs the side-gap columns
        :data:`drive_irl.schema.SIDE_COLUMNS` in the tables).
    side_headway : float
        Minimum time gap [s] to the target lane's leader for that lane to count as clear.
    side_rear_gap : float
        Minimum gap [m] to the target lane's follower for that lane to count as clear.
    closing : bool
        Add the closing flag to the state (needs ``leader_speed`` in the tables).
    closing_speed : float
        Speed excess over the leader [m/s] above which the ego is closing on it.
    open_ends : bool
        Whether the lowest and highest speeds are open bins (a grid fitted to a recording's speed percentiles: the
        speeds beyond them fall into them). Then FASTER in the top bin and SLOWER in the bottom one still cost an
        acceleration (``accel`` feature), as the recorded action was read off a real speed change. Closed (the
        default: highway-env's target speeds), FASTER at the top speed does nothing and costs nothing. With closed
        ends on a recording, a FASTER in the top bin would be an IDLE without its rare chance of slowing down,
        for free: a softmax policy can make the drivers who sit in the top bin and rarely accelerate there (the
        SUMO motorway's speedy) likely only by a negative speed weight.
    """

    speeds: tuple[float, ...] = (15.0, 20.0, 25.0, 30.0, 35.0)
    lanes: int = 3
    headway_edges: tuple[float, ...] = (0.5, 1.0, 2.0, 3.0)
    decision_period: float = 1.0
    side_lanes: bool = False
    side_headway: float = 0.75
    side_rear_gap: float = 5.0
    closing: bool = False
    closing_speed: float = 2.5
    open_ends: bool = False

    @property
    def n_speeds(self) -> int:
        return len(self.speeds)

    @property
    def n_headway(self) -> int:
        return len(self.headway_edges) + 1

    @property
    def n_side(self) -> int:
        """Side configurations per (speed, lane, headway): 4 (left clear x right clear) or 1."""
        return 4 if self.side_lanes else 1

    @property
    def n_closing(self) -> int:
        """Closing configurations per (speed, lane, headway): 2 (closing on the leader or not) or 1."""
        return 2 if self.closing else 1

    @property
    def n_states(self) -> int:
        return self.n_speeds * self.lanes * self.n_headway * self.n_closing * self.n_side + 1

    @property
    def crashed(self) -> int:
        """Index of the absorbing crashed state (the last)."""
        return self.n_states - 1

    def headway_reps(self) -> np.ndarray:
        """Representative time headway of each bin [s]: bin midpoints, the open bin at the clip value."""
        e = (0.0,) + tuple(self.headway_edges)
        mids = [(e[i] + e[i + 1]) / 2 for i in range(len(e) - 1)]
        return np.array(mids + [HEADWAY_CLIP])

    def index(self, speed_bin: np.ndarray, lane: np.ndarray, hw_bin: np.ndarray, side: np.ndarray | int = 0,
              closing: np.ndarray | int = 0) -> np.ndarray:
        """State index; ``side = 2 * left_clear + right_clear`` (0 without side lanes), ``closing`` 0 or 1 (0
        without the closing flag)."""
        hk = (np.asarray(speed_bin) * self.lanes + np.asarray(lane)) * self.n_headway + np.asarray(hw_bin)
        return (hk * self.n_closing + np.asarray(closing)) * self.n_side + np.asarray(side)

    def unravel(self, s: int) -> tuple[int, int, int, int, int]:
        """``(speed bin, lane, headway bin, side, closing)`` of a non-crashed state."""
        o = s % self.n_side
        rest = s // self.n_side
        k = rest % self.n_closing
        rest //= self.n_closing
        hw = rest % self.n_headway
        rest //= self.n_headway
        return rest // self.lanes, rest % self.lanes, hw, o, k

    def possible(self, s: int) -> bool:
        """Whether a non-crashed state can occur: no clear flag for a lane that does not exist."""
        _, l, _, o, _ = self.unravel(s)
        return not ((o & 2 and l >= self.lanes - 1) or (o & 1 and l <= 0))

    def state_name(self, s: int) -> str:
        if s == self.crashed:
            return "crashed"
        v, l, h, o, k = self.unravel(s)
        hw = self.headway_reps()[h]
        name = f"v={self.speeds[v]:g} lane={l} thw~{hw:g}s"
        if self.closing:
            name += " closing" if k else " not-closing"
        if self.side_lanes:
            name += f" left={'clear' if o & 2 else 'blocked'} right={'clear' if o & 1 else 'blocked'}"
        return name

    def encode(self, speed: np.ndarray, lane: np.ndarray, gap: np.ndarray, crashed: np.ndarray,
               side: np.ndarray | None = None, leader_speed: np.ndarray | None = None) -> np.ndarray:
        """Map per-row continuous values to state indices.

        Parameters
        ----------
        speed : [m/s]; lane : index, 0 = rightmost (values >= ``lanes`` are clipped to the leftmost lane);
        gap : [m], NaN for no leader; crashed : bool; side : ``2 * left_clear + right_clear`` per row
        (:meth:`side_flags`), required with ``side_lanes``; leader_speed : [m/s], NaN for no leader, required
        with ``closing``.
        """
        speed = np.asarray(speed, dtype=float)
        sp_bin = np.abs(speed[:, None] - np.asarray(self.speeds)[None, :]).argmin(axis=1)
        lane = np.clip(np.nan_to_num(np.asarray(lane, dtype=float), nan=0.0), 0, self.lanes - 1).astype(int)
        gap = np.asarray(gap, dtype=float)
        with np.errstate(invalid="ignore", divide="ignore"):
            thw = np.where(np.isnan(gap), np.inf, gap / np.maximum(speed, 0.1))
        hw_bin = np.searchsorted(np.asarray(self.headway_edges), thw, side="right")
        if self.side_lanes:
            if side is None:
                raise DriveIRLError("Discretisation.encode: side_lanes is on, so the side flags are needed")
            o = np.asarray(side, dtype=int)
            # a lane that does not exist in the MDP is never clear (a wider road is clipped to `lanes`)
            o = o & np.where(lane >= self.lanes - 1, 1, 3) & np.where(lane <= 0, 2, 3)
        else:
            o = 0
        if self.closing:
            if leader_speed is None:
                raise DriveIRLError("Discretisation.encode: closing is on, so the leaders' speeds are needed")
            with np.errstate(invalid="ignore"):
                k = ((speed - np.asarray(leader_speed, dtype=float) > self.closing_speed) & ~np.isnan(gap)).astype(int)
        else:
            k = 0
        s = self.index(sp_bin, lane, hw_bin, o, k)
        return np.where(np.asarray(crashed, dtype=bool), self.crashed, s)

    def side_flags(self, df: pd.DataFrame | Mapping[str, Any]) -> np.ndarray:
        """``2 * left_clear + right_clear`` per row of a trajectory table (or one row as a dict).

        A side is clear when the lane exists (from ``lane`` and ``lanes``), its leader gap is at least
        ``side_headway * speed`` (or there is none) and its follower gap at least ``side_rear_gap``.

        Raises
        ------
        DriveIRLError
            If a side-gap column is missing.
        """
        missing = [c for c in SIDE_GAPS if c not in df]
        if missing:
            raise DriveIRLError(f"the driving MDP sees the side lanes (side_lanes = true) but the table lacks the "
                                f"column(s) {missing} (gaps to the leader/follower in the adjacent lanes, m)")

        speed = _float_column(df, "speed")
        lane = np.nan_to_num(_float_column(df, "lane"), nan=0.0)
        lanes = _float_column(df, "lanes") if "lanes" in df else np.full_like(lane, np.nan)
        lanes = np.where(np.isnan(lanes), self.lanes, lanes)

        def clear(side: str, exists: np.ndarray) -> np.ndarray:
            lead, follow = _float_column(df, f"{side}_lead_gap"), _float_column(df, f"{side}_follow_gap")
            with np.errstate(invalid="ignore"):
                ok_lead = np.isnan(lead) | (lead >= self.side_headway * np.maximum(speed, 1.0))
                ok_follow = np.isnan(follow) | (follow >= self.side_rear_gap)
            return exists & ok_lead & ok_follow

        return 2 * clear("left", lane < lanes - 1).astype(int) + clear("right", lane > 0).astype(int)

    def _leader_speed(self, df: pd.DataFrame | Mapping[str, Any]) -> np.ndarray | None:
        if not self.closing:
            return None
        if "leader_speed" not in df:
            raise DriveIRLError("the driving MDP sees whether the ego closes on its leader (closing = true) but the "
                                "table lacks the column 'leader_speed' (speed of the leader, m/s)")
        return _float_column(df, "leader_speed")

    def encode_table(self, df: pd.DataFrame) -> np.ndarray:
        """State index of every row of a trajectory table (see :meth:`encode`)."""
        side = self.side_flags(df) if self.side_lanes else None
        return self.encode(df["speed"].to_numpy(float), df["lane"].to_numpy(float, na_value=np.nan),
                           df["gap"].to_numpy(float, na_value=np.nan), df["crashed"].to_numpy(bool), side,
                           self._leader_speed(df))

    def encode_row(self, row: Mapping[str, Any]) -> int:
        """State index of one row given as a dict (a policy's observation)."""
        side = self.side_flags(row) if self.side_lanes else None
        lane = row.get("lane")
        return int(self.encode(np.array([row["speed"]], dtype=float),
                               np.array([np.nan if lane is None or lane is pd.NA else lane], dtype=float),
                               np.array([row["gap"]], dtype=float), np.array([bool(row["crashed"])]), side,
                               self._leader_speed(row))[0])

    def to_dict(self) -> dict:
        d = asdict(self)
        d["speeds"] = list(self.speeds)
        d["headway_edges"] = list(self.headway_edges)
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], **defaults: Any) -> "Discretisation":
        """The discretisation a dict describes (:meth:`to_dict`, or a scenario's ``[discretisation]`` table).

        A key missing from ``d`` takes its value from ``defaults``, else the attribute's default; values are cast
        to the attribute's type (``ValueError`` / ``TypeError`` if they cannot be).
        """
        given = {**defaults, **d}
        kw: dict[str, Any] = {}
        for f in fields(cls):
            if f.name in given:
                v = given[f.name]
                kw[f.name] = tuple(float(x) for x in v) if isinstance(f.default, tuple) else type(f.default)(v)
        return cls(**kw)


#: The keys a ``[discretisation]`` table may hold: the attributes of :class:`Discretisation`.
DISCRETISATION_KEYS: frozenset[str] = frozenset(f.name for f in fields(Discretisation))


def _float_column(df: pd.DataFrame | Mapping[str, Any], name: str) -> np.ndarray:
    """A column of a table, or one row's value (a dict), as floats; missing values (None, NA) are NaN."""
    v = df[name]
    if np.isscalar(v) or v is None or v is pd.NA:
        return np.array([np.nan if v is None or v is pd.NA else v], dtype=float)
    return pd.Series(v).to_numpy(dtype=float, na_value=np.nan)


def has_side_gaps(df: pd.DataFrame) -> bool:
    """Whether a trajectory table records the side-lane gaps (all four columns, not all empty)."""
    return all(c in df.columns for c in SIDE_GAPS) and bool(df[list(SIDE_GAPS)].notna().any().any())


def state_features(disc: Discretisation, names: Sequence[str] = DEFAULT_FEATURES) -> np.ndarray:
    """Features of every state-action pair at the states' representative values, shape (S, A, K)."""
    feature_specs(names)
    S, A = disc.n_states, len(ACTIONS)
    f = np.zeros((S, A, len(names)))
    hw = disc.headway_reps()
    step = np.diff(disc.speeds).mean() if disc.n_speeds > 1 else 0.0
    for s in range(S - 1):
        v, l, h, _, _ = disc.unravel(s)
        speed = disc.speeds[v]
        for a in range(A):
            vals = {
                "speed": min(speed / SPEED_SCALE, 1.0),
                "speed_sq": min(speed / SPEED_SCALE, 1.0) ** 2,
                "right_lane": 1.0 - l / (disc.lanes - 1) if disc.lanes > 1 else 1.0,
                "headway": min(hw[h], HEADWAY_CLIP) / HEADWAY_CLIP,
                "gap": 1.0 if h == disc.n_headway - 1 else min(hw[h] * speed, GAP_CLIP) / GAP_CLIP,
                "collision": 0.0,
                "lane_change": float((a == A_LEFT and l < disc.lanes - 1) or (a == A_RIGHT and l > 0)),
                "accel": float((a == A_FASTER and (v < disc.n_speeds - 1 or disc.open_ends))
                               or (a == A_SLOWER and (v > 0 or disc.open_ends)))
                * min(step / disc.decision_period, ACCEL_CLIP) / ACCEL_CLIP,
            }
            f[s, a] = [vals[n] for n in names]
    if "collision" in names:
        f[S - 1, :, list(names).index("collision")] = 1.0
    return f


def _change_context(disc: Discretisation, l: np.ndarray, o: np.ndarray, a: np.ndarray) -> np.ndarray:
    """What a step attempts: 0 keep lane (also a lane change towards no lane, which highway-env ignores),
    1 change into a blocked lane, 2 change into a clear lane (or into a lane whose occupancy is not observed)."""
    left, right = a == A_LEFT, a == A_RIGHT
    exists = (left & (l < disc.lanes - 1)) | (right & (l > 0))
    if not disc.side_lanes:
        return np.where(exists, 2, 0)
    clear = np.where(left, (o >> 1) & 1, o & 1)
    return np.where(exists, 1 + clear, 0)


def _factored_transitions(disc: Discretisation, s: np.ndarray, a: np.ndarray, s2: np.ndarray, alpha: float, *,
                          speed_by_headway: bool = False) -> np.ndarray:
    """Factored estimate of P(s' | s, a), shape (S*A, S).

    ``P(s'|s,a) = p_crash(v,h,k,c,a) [s' = crashed]
    + (1 - p_crash) P(v'|v,a) P(l'|l,a) P(h',k'|v,h,k,c,a) P(o'|v,o,a,l')``
    with ``c`` the lane-change context (:func:`_change_context`), ``k`` the closing flag and ``o`` the side flags.
    ``p_crash`` backs off to the crash rate per (h, k, c, a) and that to the rate per (c, a);
    ``P(h',k'|v,h,k,c,a)`` backs off to the pooled ``P(h',k'|h,k,c)``, the speed and lane factors to the intended
    outcome of the action, each side flag to its rate per (o, a); each with pseudo-count ``alpha``. A side flag of
    a lane that does not exist at ``l'`` is 0. With ``speed_by_headway`` the speed factor is ``P(v'|v,h,k,a)``,
    backed off to ``P(v'|v,a)``: what an action does to the speed depends on how close the leader is (behind a
    close leader a recorded IDLE or FASTER still ends slower), the world's part of a speed change.
    """
    nv, L, nh, A, no, nk = disc.n_speeds, disc.lanes, disc.n_headway, len(ACTIONS), disc.n_side, disc.n_closing
    crash = s2 == disc.crashed
    v, l, h, o, k = np.array([disc.unravel(int(x)) for x in s]).T.reshape(5, -1)
    c = _change_context(disc, l, o, a)
    ok = ~crash
    v2, l2, h2, o2, k2 = (np.array([disc.unravel(int(x)) for x in s2[ok]]).T.reshape(5, -1) if ok.any()
                          else (np.zeros(0, int),) * 5)
    # crash factor, backed off (v, h, k, c, a) -> (h, k, c, a) -> (c, a)
    n = np.zeros((nv, nh, nk, 3, A))
    nc = np.zeros((nv, nh, nk, 3, A))
    np.add.at(n, (v, h, k, c, a), 1.0)
    np.add.at(nc, (v[crash], h[crash], k[crash], c[crash], a[crash]), 1.0)
    pc_ca = (nc.sum(axis=(0, 1, 2)) + 0.5) / (n.sum(axis=(0, 1, 2)) + 1.0)
    pc_hkca = (nc.sum(axis=0) + alpha * pc_ca) / (n.sum(axis=0) + alpha)
    p_crash = (nc + alpha * pc_hkca) / (n + alpha)
    # speed and lane factors, backed off to the intended outcome
    Pv = np.zeros((nv, A, nv))
    np.add.at(Pv, (v[ok], a[ok], v2), 1.0)
    Nvh = None
    if speed_by_headway:  # counts per headway bin, backed off below to the pooled P(v'|v,a)
        Nvh = np.zeros((nv, nh * nk, A, nv))
        np.add.at(Nvh, (v[ok], (h * nk + k)[ok], a[ok], v2), 1.0)
    Pl = np.zeros((L, A, L))
    np.add.at(Pl, (l[ok], a[ok], l2), 1.0)
    for vi in range(nv):
        for ai in range(A):
            Pv[vi, ai, min(vi + 1, nv - 1) if ai == A_FASTER else max(vi - 1, 0) if ai == A_SLOWER else vi] += alpha
    for li in range(L):
        for ai in range(A):
            Pl[li, ai, min(li + 1, L - 1) if ai == A_LEFT else max(li - 1, 0) if ai == A_RIGHT else li] += alpha
    Pv /= Pv.sum(axis=2, keepdims=True)
    Pl /= Pl.sum(axis=2, keepdims=True)
    if Nvh is not None:
        Pvh = (Nvh + alpha * Pv[:, None, :, :]) / (Nvh.sum(axis=3, keepdims=True) + alpha)  # (v, hk, a, v')
    else:
        Pvh = np.broadcast_to(Pv[:, None, :, :], (nv, nh * nk, A, nv))
    # joint headway-and-closing factor over hk = h * nk + k, backed off to the pooled P(h',k'|h,k,c)
    nhk = nh * nk
    hk, hk2 = h * nk + k, h2 * nk + k2
    c_ok = c[ok]
    Nh = np.zeros((nv, nhk, 3, A, nhk))
    np.add.at(Nh, (v[ok], hk[ok], c_ok, a[ok], hk2), 1.0)
    pool = Nh.sum(axis=(0, 3)) + np.eye(nhk)[:, None, :]  # (hk, c, hk')
    pool /= pool.sum(axis=2, keepdims=True)
    Ph = (Nh + alpha * pool[None, :, :, None, :]) / (Nh.sum(axis=4, keepdims=True) + alpha)
    # side factors: P(left clear' | v, o, a) where the left lane exists at l', likewise right
    q = np.full((2, nv, no, A), 0.5)
    if disc.side_lanes:
        for j, (bit, exists) in enumerate(((2, l2 < L - 1), (1, l2 > 0))):
            m = exists
            cnt = np.zeros((nv, no, A))
            pos = np.zeros((nv, no, A))
            np.add.at(cnt, (v[ok][m], o[ok][m], a[ok][m]), 1.0)
            np.add.at(pos, (v[ok][m], o[ok][m], a[ok][m]), ((o2[m] & bit) > 0).astype(float))
            back = (pos.sum(axis=0) + 0.5) / (cnt.sum(axis=0) + 1.0)  # per (o, a)
            q[j] = (pos + alpha * back) / (cnt + alpha)
    S = disc.n_states
    P = np.zeros((S, A, S))
    for si in range(S - 1):
        vi, li, hi, oi, ki = disc.unravel(si)
        hki = hi * nk + ki
        for ai in range(A):
            ci = int(_change_context(disc, np.array([li]), np.array([oi]), np.array([ai]))[0])
            if disc.side_lanes:
                # (l', o') joint: the flags of l' (a flag is 0 where its lane does not exist)
                po = np.zeros((L, 4))
                for lj in range(L):
                    pl = q[0, vi, oi, ai] if lj < L - 1 else 0.0
                    pr = q[1, vi, oi, ai] if lj > 0 else 0.0
                    po[lj] = [(1 - pl) * (1 - pr), (1 - pl) * pr, pl * (1 - pr), pl * pr]
                lo = Pl[li, ai][:, None] * po  # (l', o')
            else:
                lo = Pl[li, ai][:, None]
            # state order (v, l, h, k, o): hk' is the flattened (h', k') axis
            joint = np.einsum("i,jl,k->ijkl", Pvh[vi, hki, ai], lo, Ph[vi, hki, ci, ai])  # (v', l', hk', o')
            P[si, ai, : S - 1] = (1 - p_crash[vi, hi, ki, ci, ai]) * joint.ravel()
            P[si, ai, S - 1] = p_crash[vi, hi, ki, ci, ai]
    return P.reshape(S * A, S)


def _intended(disc: Discretisation) -> np.ndarray:
    """Structural prior: the next state each action intends, shape (S, A) of state indices."""
    S, A = disc.n_states, len(ACTIONS)
    nxt = np.empty((S, A), dtype=int)
    for s in range(S - 1):
        v, l, h, o, k = disc.unravel(s)
        for a in range(A):
            v2 = min(v + 1, disc.n_speeds - 1) if a == A_FASTER else max(v - 1, 0) if a == A_SLOWER else v
            l2 = min(l + 1, disc.lanes - 1) if a == A_LEFT else max(l - 1, 0) if a == A_RIGHT else l
            nxt[s, a] = disc.index(v2, l2, h, o if disc.possible(disc.index(v2, l2, h, o, k)) else 0, k)
    nxt[S - 1] = S - 1
    return nxt


@dataclass
class DrivingMDP:
    """A driving MDP and what it was estimated from.

    Attributes
    ----------
    mdp : TabularMDP
    disc : Discretisation
    counts : numpy.ndarray, shape (S, A)
        Observed transitions per state-action pair.
    unseen : list of str
        Names of the (non-crashed) states never observed in the data.
    """

    mdp: TabularMDP
    disc: Discretisation
    counts: np.ndarray
    unseen: list[str] = field(default_factory=list)
    feature_names: tuple[str, ...] = DEFAULT_FEATURES

    def describe(self) -> dict:
        return {"discretisation": self.disc.to_dict(), "features": list(self.feature_names),
                "discount": self.mdp.discount, "n_states": self.mdp.n_states,
                "observed_transitions": int(self.counts.sum()), "unseen_states": len(self.unseen)}


def _transitions(df: pd.DataFrame, disc: Discretisation) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(s, a, s') index arrays of consecutive rows with a recorded action, per vehicle."""
    d = df.sort_values(["episode", "vehicle", "t"], kind="stable")
    s = disc.encode_table(d)
    act = d["action"].map({a: i for i, a in enumerate(ACTIONS)}).to_numpy(dtype=float, na_value=np.nan)
    key = (d["episode"].astype(str) + "\x00" + d["vehicle"].astype(str)).to_numpy()
    same = key[1:] == key[:-1]
    ok = same & ~np.isnan(act[:-1]) & (s[:-1] != disc.crashed)
    return s[:-1][ok], act[:-1][ok].astype(int), s[1:][ok]


def build_driving_mdp(
    tables: pd.DataFrame | Sequence[pd.DataFrame],
    *,
    disc: Discretisation | None = None,
    features: Sequence[str] = DEFAULT_FEATURES,
    discount: float = 0.9,
    smoothing: float = 1.0,
    p0: np.ndarray | None = None,
    transitions: str = "factored",
    speed_by_headway: bool = False,
) -> DrivingMDP:
    """Estimate a driving MDP from trajectory tables.

    Parameters
    ----------
    tables : DataFrame or sequence of DataFrames
        Trajectory tables (``drive_irl.schema``); every row with an action and a next row of the same vehicle
        gives one observed transition.
    disc : Discretisation, optional
        Default: five speeds 15..35 m/s and the largest ``lanes`` value in the data.
    smoothing : float
        Pseudo-count given to the prior of each conditional distribution (see ``transitions``).
    transitions : {"factored", "counts"}
        ``"counts"``: one categorical distribution per state-action pair, counts plus ``smoothing`` on the
        intended next state. ``"factored"`` (default): the next state is factored into crash / speed / lane /
        headway, each estimated from data pooled over the state components it does not depend on and backed off
        to a pooled estimate, so that rarely visited pairs borrow the outcomes of similar states instead of
        looking safe (per-pair counts make an unobserved action look crash-free, and a planner seeks those).
    p0 : numpy.ndarray, optional
        Initial distribution; default the empirical distribution of first rows.
    speed_by_headway : bool
        ``"factored"`` only: the speed outcome of an action also depends on the headway bin (and closing flag),
        backed off to the pooled outcome (see :func:`_factored_transitions`).

    Returns
    -------
    DrivingMDP

    Raises
    ------
    DriveIRLError
        If the tables hold no transition.
    """
    dfs = [tables] if isinstance(tables, pd.DataFrame) else list(tables)
    df = pd.concat(dfs, ignore_index=True)
    if disc is None:
        lanes = int(np.nanmax(df["lanes"].to_numpy(dtype=float, na_value=np.nan))) if df["lanes"].notna().any() else 1
        disc = Discretisation(lanes=max(lanes, 1), side_lanes=has_side_gaps(df))
    S, A = disc.n_states, len(ACTIONS)
    s, a, s2 = _transitions(df, disc)
    if len(s) == 0:
        raise DriveIRLError("build_driving_mdp: the tables hold no transition (rows with an action followed by a row of the same vehicle)")
    if transitions == "factored":
        P = _factored_transitions(disc, s, a, s2, smoothing, speed_by_headway=speed_by_headway)
    elif transitions == "counts":
        counts = np.zeros((S * A, S))
        np.add.at(counts, (s * A + a, s2), 1.0)
        prior = np.zeros((S * A, S))
        prior[np.arange(S * A), _intended(disc).ravel()] = smoothing
        P = counts + prior
    else:
        raise DriveIRLError(f"build_driving_mdp: transitions must be 'factored' or 'counts', got {transitions!r}")
    P[(S - 1) * A:, :] = 0.0
    P[(S - 1) * A:, S - 1] = 1.0  # crashed is absorbing
    P /= P.sum(axis=1, keepdims=True)
    n_sa = np.bincount(s * A + a, minlength=S * A).reshape(S, A).astype(float)
    first = df.sort_values(["episode", "vehicle", "t"]).groupby(["episode", "vehicle"], sort=False).head(1)
    if p0 is None:
        s0 = disc.encode_table(first)
        p0 = np.bincount(s0, minlength=S).astype(float)
        p0 /= p0.sum()
    mask = np.ones((S, A), dtype=bool)
    mask[S - 1, :] = False
    mask[S - 1, A_IDLE] = True  # one action in the crashed state: no entropy bonus for lingering there
    feats = state_features(disc, features)
    mdp = TabularMDP(sp.csr_matrix(P), A, feats, p0, list(features), discount=discount, action_mask=mask,
                     state_names=[disc.state_name(i) for i in range(S)])
    seen = n_sa.sum(axis=1) > 0
    unseen = [disc.state_name(i) for i in range(S - 1) if not seen[i] and disc.possible(i)]
    return DrivingMDP(mdp, disc, n_sa, unseen, tuple(features))


def long_run_speed(model: DrivingMDP, pi: np.ndarray) -> dict:
    """Where a policy drives in the MDP's world model, in the long run: its mean speed and speed distribution.

    The quasi-stationary state distribution of ``pi`` (:func:`drive_irl.mdp.tabular.long_run_distribution`, the
    crashed state excluded) from the MDP's start distribution, read through the states' representative speeds.
    On a passive recording this is how a learned reward's speed preference is compared across groups that share
    one world model: it is the speed the reward's soft-optimal policy settles at, whatever the features.

    Parameters
    ----------
    pi : numpy.ndarray, shape (S, A)
        Stationary policy on ``model.mdp`` (e.g. ``soft_value_iteration(...).pi``).

    Returns
    -------
    dict
        ``mean_m_s`` [m/s] and ``by_speed`` (share of the long run per representative speed [m/s]).
    """
    disc = model.disc
    S = model.mdp.n_states
    exclude = np.zeros(S, bool)
    exclude[disc.crashed] = True
    d = long_run_distribution(model.mdp, pi, exclude=exclude)
    v_bin = np.array([disc.unravel(s)[0] for s in range(S - 1)])
    share = np.bincount(v_bin, weights=d[: S - 1], minlength=disc.n_speeds)
    return {"mean_m_s": float(share @ np.asarray(disc.speeds)),
            "by_speed": {f"{v:g}": float(p) for v, p in zip(disc.speeds, share)}}


def to_demonstrations(df: pd.DataFrame, disc: Discretisation) -> Demonstrations:
    """Turn a trajectory table into state/action index sequences, one per (episode, vehicle).

    Rows without an action (the last row of an episode, a crash) get action -1. A crashed row ends the
    trajectory: later rows of the same vehicle are not decisions of a driving state.
    """
    d = df.sort_values(["episode", "vehicle", "t"], kind="stable")
    s = disc.encode_table(d)
    a = d["action"].map({x: i for i, x in enumerate(ACTIONS)}).to_numpy(dtype=float, na_value=np.nan)
    a = np.where(np.isnan(a) | (s == disc.crashed), -1, a).astype(int)
    states, actions = [], []
    for _, idx in d.groupby(["episode", "vehicle"], sort=False).indices.items():
        ss, aa = s[idx], a[idx]
        crash = np.flatnonzero(ss == disc.crashed)
        if len(crash):
            ss, aa = ss[: crash[0] + 1], aa[: crash[0] + 1]
        states.append(ss)
        actions.append(aa)
    return Demonstrations(states, actions)
