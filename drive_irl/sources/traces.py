"""GPS-like traces: sample noisy positions from SUMO trajectories, and map-match traces back to edge routes.

Map matching follows Newson & Krumm (2009), "Hidden Markov map matching through noise and sparseness"
(ACM SIGSPATIAL GIS '09): a hidden Markov model whose states are candidate road positions near each point,

- emission: a Gaussian on the distance between the point and its projection on the candidate's lane,
  ``log p(z | r) = -0.5 (d / sigma)^2``;
- transition: an exponential on the difference between the route distance between two consecutive candidates
  and the straight-line distance between the two points, ``log p = -|d_route - d_line| / beta``;

decoded with Viterbi. Route distances come from one shortest-path search per candidate edge over the network's
edge graph (``scipy.sparse.csgraph.dijkstra``, cached per matcher); the edges between consecutive matched
positions are filled in from the same search's predecessors. Candidates are found with a KD-tree over points
densified along the lanes (vectorised, no per-point Python calls into sumolib).

Traces table (CSV/Parquet): one row per fix, columns ``trace`` (str), ``t`` [s], and ``x``, ``y`` [m, network
frame] and/or ``lon``, ``lat`` [deg, WGS84; only for georeferenced networks].

Examples
--------
>>> from drive_irl.sources.sumo import run_sumo
>>> from drive_irl.sources.traces import sample_traces, MapMatcher
>>> df = run_sumo("scenarios/sumo/tiny_town/tiny_town.sumocfg", heading=False)      # doctest: +SKIP
>>> traces = sample_traces(df, every=5, noise=5, seed=0, net="scenarios/sumo/tiny_town/tiny_town.net.xml")  # doctest: +SKIP
>>> matched, errors = MapMatcher("scenarios/sumo/tiny_town/tiny_town.net.xml").match_many(traces)  # doctest: +SKIP
"""

from __future__ import annotations

import contextlib
import io
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from drive_irl.errors import DriveIRLError
from drive_irl.schema import atomic_write

__all__ = [
    "MapMatcher",
    "MatchResult",
    "Network",
    "TraceError",
    "load_network",
    "read_traces",
    "route_accuracy",
    "sample_traces",
    "true_routes",
    "write_traces",
]


class TraceError(DriveIRLError):
    """A trace is malformed or cannot be matched (the message names the trace and the point)."""


# --------------------------------------------------------------------------------------------------- network


@dataclass
class Network:
    """A SUMO network reduced to what matching needs (arrays; built once per file).

    Attributes
    ----------
    path : Path
    edge_ids : list of str, length E
        Non-internal edges that the vehicle class may use; the edge index of everything below.
    length : ndarray, shape (E,)
        Edge length [m].
    graph : scipy.sparse.csr_matrix, shape (E, E)
        ``graph[e, f]`` = length of the shortest junction connection from ``e`` to ``f`` plus ``length[f]`` [m]
        (so a path's weight is the distance from the end of its first edge to the end of its last).
    seg : ndarray, shape (M, 4)
        Lane segments ``x0, y0, x1, y1`` [m]; ``seg_edge`` (M,) their edge index, ``seg_offset`` (M,) the lane
        position [m] at the segment start, ``seg_scale`` (M,) edge length / lane length (lanes of one edge
        differ slightly in length).
    proj : pyproj.Proj or None
        The network's projection (None for a Cartesian network); ``offset`` (2,) SUMO's netOffset [m].
    """

    path: Path
    edge_ids: list[str]
    length: np.ndarray
    graph: sp.csr_matrix
    seg: np.ndarray
    seg_edge: np.ndarray
    seg_offset: np.ndarray
    seg_scale: np.ndarray
    proj: Any
    offset: np.ndarray
    index: dict[str, int] = field(default_factory=dict)
    _tree: Any = None
    _tree_seg: np.ndarray | None = None
    _sumolib_net: Any = None

    def __post_init__(self) -> None:
        self.index = {e: i for i, e in enumerate(self.edge_ids)}

    @property
    def tree(self) -> tuple[cKDTree, np.ndarray]:
        """KD-tree over points every <= 5 m along the lane segments, and each point's segment index.

        Built lazily: sampling a trace needs the projection only, not the tree."""
        if self._tree is None:
            x0, y0, x1, y1 = self.seg.T
            seg_len = np.hypot(x1 - x0, y1 - y0)
            n = np.maximum(1, np.ceil(seg_len / 5.0)).astype(int)
            rep = np.repeat(np.arange(len(self.seg)), n + 1)
            frac = np.concatenate([np.linspace(0, 1, k + 1) for k in n])
            pts = np.column_stack([x0[rep] + frac * (x1 - x0)[rep], y0[rep] + frac * (y1 - y0)[rep]])
            self._tree = cKDTree(pts)
            self._tree_seg = rep
        return self._tree, self._tree_seg

    @property
    def sumolib_net(self) -> Any:
        """The sumolib Net (for sumolib's own tools, e.g. the mapTrace baseline), read lazily."""
        if self._sumolib_net is None:
            self._sumolib_net = _read_sumolib(self.path, internal=False)
        return self._sumolib_net

    def xy_to_lonlat(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Network x/y [m] to lon/lat [deg]; arrays of the same shape."""
        if self.proj is None:
            raise TraceError(f"{self.path}: the network has no projection, so there is no lon/lat")
        return self.proj(np.asarray(x) - self.offset[0], np.asarray(y) - self.offset[1], inverse=True)

    def lonlat_to_xy(self, lon: np.ndarray, lat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """lon/lat [deg] to network x/y [m]."""
        if self.proj is None:
            raise TraceError(f"{self.path}: the network has no projection; give traces in x/y, not lon/lat")
        x, y = self.proj(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float))
        return np.asarray(x) + self.offset[0], np.asarray(y) + self.offset[1]


def _read_sumolib(path: Path, *, internal: bool) -> Any:
    from drive_irl.sources.sumo import SumoError, check_xml, sumo_home

    sumo_home()
    check_xml(path, what="network")
    import sumolib

    try:
        with contextlib.redirect_stderr(io.StringIO()):
            return sumolib.net.readNet(str(path), withInternal=internal, withConnections=True)
    except Exception as exc:  # sumolib raises bare exceptions (and may sys.exit) on bad nets
        raise SumoError(f"{path}: cannot read the SUMO network: {exc}") from None
    except SystemExit:
        raise SumoError(f"{path}: cannot read the SUMO network") from None


_NET_CACHE: dict[tuple[str, float, str | None], Network] = {}


def load_network(path: str | os.PathLike, *, vclass: str | None = "passenger") -> Network:
    """Read a SUMO ``.net.xml`` into a :class:`Network` (cached per file and modification time).

    Raises
    ------
    SumoError
        The file is missing, not valid XML (line named), or not a SUMO network.
    """
    from drive_irl.sources.sumo import SumoError

    p = Path(path)
    if not p.exists():
        raise SumoError(f"{p}: no such network")
    key = (str(p.resolve()), p.stat().st_mtime, vclass)
    if key in _NET_CACHE:
        return _NET_CACHE[key]
    net = _read_sumolib(p, internal=True)
    edges = [e for e in net.getEdges(withInternal=False) if vclass is None or e.allows(vclass)]
    if not edges:
        raise SumoError(f"{p}: the network has no edges that {vclass or 'vehicles'} may use")
    ids = [e.getID() for e in edges]
    idx = {e: i for i, e in enumerate(ids)}
    length = np.array([e.getLength() for e in edges], dtype=float)
    rows, cols, w = [], [], []
    segs, seg_edge, seg_off, seg_scale = [], [], [], []
    for i, e in enumerate(edges):
        best: dict[int, float] = {}
        for to, conns in e.getOutgoing().items():
            j = idx.get(to.getID())
            if j is None:
                continue
            for c in conns:
                if vclass is not None and not (c.getFromLane().allows(vclass) and c.getToLane().allows(vclass)):
                    continue
                via = c.getViaLaneID()
                vlen = 0.0
                if via:
                    with contextlib.suppress(Exception):
                        vlen = net.getLane(via).getLength()
                best[j] = min(best.get(j, math.inf), vlen)
        for j, vlen in best.items():
            rows.append(i)
            cols.append(j)
            w.append(vlen + length[j] + 1e-6)  # csgraph treats explicit 0 as "no arc"
        for lane in e.getLanes():
            if vclass is not None and not lane.allows(vclass):
                continue
            shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
            if len(shape) < 2:
                continue
            d = np.hypot(*np.diff(shape, axis=0).T)
            lane_len = max(float(d.sum()), 1e-9)
            segs.append(np.column_stack([shape[:-1], shape[1:]]))
            seg_edge.append(np.full(len(d), i))
            seg_off.append(np.concatenate([[0.0], np.cumsum(d)[:-1]]))
            seg_scale.append(np.full(len(d), length[i] / lane_len))
    E = len(ids)
    graph = sp.csr_matrix((w, (rows, cols)), shape=(E, E))
    loc = getattr(net, "_location", {}) or {}
    proj = None
    offset = np.zeros(2)
    if net.hasGeoProj():
        import pyproj

        proj = pyproj.Proj(loc["projParameter"])
        offset = np.asarray(net.getLocationOffset(), dtype=float)
    out = Network(p, ids, length, graph, np.concatenate(segs), np.concatenate(seg_edge), np.concatenate(seg_off),
                  np.concatenate(seg_scale), proj, offset)
    _NET_CACHE[key] = out
    return out


# --------------------------------------------------------------------------------------------------- sampling


def _trace_ids(df: pd.DataFrame) -> pd.Series:
    """Trace id per row: the vehicle id, prefixed by ``<episode>:`` when the table holds several episodes."""
    veh = df["vehicle"].astype(str)
    if df["episode"].nunique() > 1:
        return df["episode"].astype(str) + ":" + veh
    return veh


def sample_traces(
    df: pd.DataFrame,
    *,
    every: float,
    noise: float = 0.0,
    seed: int | None = 0,
    net: str | os.PathLike | Network | None = None,
    coords: str = "auto",
    include_end: bool = True,
) -> pd.DataFrame:
    """Sample GPS-like fixes from a trajectory table: every ``every`` seconds per vehicle, Gaussian noise added.

    ``every`` must be a finite number > 0 and ``noise`` finite and >= 0 (:class:`TraceError` otherwise).

    Parameters
    ----------
    df : pandas.DataFrame
        Trajectory table (e.g. from :func:`drive_irl.sources.sumo.run_sumo`); its step must divide ``every``.
    every : float
        Sampling period [s]; fixes at ``t0, t0 + every, ...`` from each vehicle's first row ``t0``.
    noise : float
        Standard deviation of the isotropic Gaussian position noise [m] (per coordinate).
    seed : int, optional
        Seed of the noise.
    net : path or Network, optional
        The network; needed for lon/lat.
    coords : {"auto", "xy", "lonlat", "both"}
        ``auto``: x/y and lon/lat when the network is georeferenced, x/y otherwise.
    include_end : bool
        Also keep each vehicle's last row (the fix at the end of the trip, as a GPS logger that stops with the
        trip writes), even off the sampling grid.

    Returns
    -------
    pandas.DataFrame
        Columns ``trace``, ``t`` and ``x``, ``y`` and/or ``lon``, ``lat``; sorted by trace then time.
    """
    from drive_irl.validate import finite_float, positive_float

    try:  # NaN compares False with everything: check finiteness explicitly
        positive_float("every", every)
        finite_float("noise", noise, min=0.0)
    except DriveIRLError as exc:
        raise TraceError(str(exc)) from None
    ids = _trace_ids(df)
    t = df["t"].to_numpy(dtype=float)
    work = pd.DataFrame({"trace": ids.to_numpy(), "t": t, "x": df["x"].to_numpy(float), "y": df["y"].to_numpy(float)})
    work = work.sort_values(["trace", "t"], kind="stable")
    t0 = work.groupby("trace", sort=False)["t"].transform("min").to_numpy()
    rel = (work["t"].to_numpy() - t0) / every
    on_grid = np.abs(rel - np.round(rel)) < 1e-6
    if include_end:
        last = ~work["trace"].duplicated(keep="last").to_numpy()
        on_grid |= last
    out = work[on_grid].reset_index(drop=True)
    rng = np.random.default_rng(seed)
    if noise > 0:
        out["x"] = out["x"] + rng.normal(0.0, noise, len(out))
        out["y"] = out["y"] + rng.normal(0.0, noise, len(out))
    network = load_network(net) if isinstance(net, (str, os.PathLike)) else net
    geo = network is not None and network.proj is not None
    if coords == "auto":
        coords = "both" if geo else "xy"
    if coords in ("lonlat", "both"):
        if not geo:
            raise TraceError("lon/lat asked for, but " + ("no network was given" if network is None else
                             f"the network {network.path} has no projection"))
        lon, lat = network.xy_to_lonlat(out["x"].to_numpy(), out["y"].to_numpy())
        out["lon"], out["lat"] = lon, lat
        if coords == "lonlat":
            out = out.drop(columns=["x", "y"])
    elif coords != "xy":
        raise TraceError(f"coords must be auto, xy, lonlat or both, got {coords!r}")
    out["trace"] = out["trace"].astype(pd.StringDtype())
    out.attrs["drive_irl"] = {"every": every, "noise": noise, "seed": seed, "include_end": include_end}
    return out


def true_routes(df: pd.DataFrame) -> pd.DataFrame:
    """The edge route each vehicle of a trajectory table actually drove, as a route table.

    The sequence of the vehicle's edges with internal (junction) edges left out and repeats collapsed. It is
    complete when the table's step is shorter than the time on any edge (1 s steps on >= 40 m edges).

    Returns
    -------
    pandas.DataFrame
        Route table (:mod:`drive_irl.route_table`): ``id`` (trace id, as :func:`sample_traces` names it),
        ``edges``, ``depart`` (first row's time), ``type`` (the style).
    """
    from drive_irl.route_table import coerce_routes

    ids = _trace_ids(df)
    work = pd.DataFrame({"id": ids.to_numpy(), "t": df["t"].to_numpy(float), "edge": df["edge"].astype(str).to_numpy(),
                         "style": df["style"].astype(str).to_numpy()}).sort_values(["id", "t"], kind="stable")
    work = work[~work["edge"].str.startswith(":")]
    rows = []
    for vid, g in work.groupby("id", sort=True):
        e = g["edge"].to_numpy()
        keep = np.concatenate([[True], e[1:] != e[:-1]])
        rows.append({"id": vid, "edges": " ".join(e[keep]), "depart": f"{g['t'].iloc[0]:.2f}", "type": g["style"].iloc[0]})
    return coerce_routes(pd.DataFrame(rows, columns=["id", "edges", "depart", "type"]), source="true routes")


def write_traces(traces: pd.DataFrame, path: str | os.PathLike, *, force: bool = True) -> Path:
    """Write a traces table atomically to ``.csv`` or ``.parquet`` (``force=False``: refuse an existing file)."""
    p = Path(path)
    if p.suffix == ".csv":
        return atomic_write(p, lambda tmp: traces.to_csv(tmp, index=False, float_format="%.10g"), force=force)
    if p.suffix == ".parquet":
        def _w(tmp: str) -> None:
            d = traces.copy()
            d.attrs = {}
            d.to_parquet(tmp, index=False)
        return atomic_write(p, _w, force=force)
    raise TraceError(f"{p}: unknown traces format '{p.suffix}', expected .csv or .parquet")


def read_traces(path: str | os.PathLike) -> pd.DataFrame:
    """Read a traces table (``.csv``/``.parquet``), checking its columns.

    Raises
    ------
    TraceError
        The file is missing or unreadable, or lacks ``trace``, ``t`` and a pair ``x, y`` or ``lon, lat``, or a
        value is not a number (file, row and column named).
    """
    p = Path(path)
    if not p.exists():
        raise TraceError(f"{p}: no such traces file")
    try:
        df = pd.read_parquet(p) if p.suffix == ".parquet" else pd.read_csv(p, dtype={"trace": str})
    except Exception as exc:
        raise TraceError(f"{p}: cannot read traces: {exc}") from None
    need = {"trace", "t"}
    if not need <= set(df.columns) or not ({"x", "y"} <= set(df.columns) or {"lon", "lat"} <= set(df.columns)):
        raise TraceError(f"{p}: a traces table needs columns trace, t and x, y or lon, lat; got {list(df.columns)}")
    for c in ("t", "x", "y", "lon", "lat"):
        if c in df.columns:
            v = pd.to_numeric(df[c], errors="coerce")
            # one rule for NaN, infinity and text: a fix without a finite position or time is a hard error
            bad = ~np.isfinite(v.to_numpy(dtype=float, na_value=np.nan))
            if bad.any():
                row = int(np.flatnonzero(bad)[0])
                raise TraceError(f"{p}: row {row} (trace {df['trace'].iloc[row]!r}): column '{c}' is "
                                 f"{df[c].iloc[row]!r}, expected a finite number")
            df[c] = v.astype(float)
    if df["trace"].isna().any():
        row = int(np.flatnonzero(df["trace"].isna().to_numpy())[0])
        raise TraceError(f"{p}: row {row}: missing trace id")
    df["trace"] = df["trace"].astype(str)
    df.attrs["source"] = str(p)
    return df


# --------------------------------------------------------------------------------------------------- matching


@dataclass
class MatchResult:
    """One matched trace.

    Attributes
    ----------
    trace : str
    edges : list of str
        The matched edge route in driving order (gaps between matched points filled with shortest paths).
    point_edges : list of str
        The matched edge of each fix that the matcher kept (see ``thin`` in :class:`MapMatcher`).
    score : float
        Viterbi log-probability of the decoded path divided by the number of fixes (<= 0; closer to 0 is a
        better fit).
    mean_distance : float
        Mean distance between the fixes and their matched lane positions [m].
    dropped : int
        Fixes dropped as outliers to mend breaks (see ``max_dropped`` in :class:`MapMatcher`).
    sigma : float
        The emission sigma the match used [m] (given, or estimated).
    """

    trace: str
    edges: list[str]
    point_edges: list[str]
    score: float
    mean_distance: float
    dropped: int = 0
    sigma: float = float("nan")
    _median_distance: float = field(default=float("nan"), repr=False)


class MapMatcher:
    """HMM map matcher (Newson & Krumm 2009) over a SUMO network.

    Parameters
    ----------
    net : path or Network
    sigma : float, optional
        Standard deviation of the GPS noise in the emission model [m]. Default: estimated per trace as
        Newson & Krumm do, ``1.4826 * median`` distance between the fixes and their roads, floored at
        ``min_sigma``: first from the nearest lanes, then from the matched positions, re-matching until the
        estimate changes by less than 10% (at most three matches).
    beta : float, optional
        Scale of the transition model [m]: how much longer than the straight line a route between two fixes may
        plausibly be. Default ``max(10, sigma)``: straight-line distances between noisy fixes are noisy too.
    radius : float, optional
        Candidate search radius [m]; default ``max(50, 5 * sigma)`` per trace. A fix with no lane within it
        makes the trace unmatchable ("far from any road").
    thin : bool
        Drop fixes within ``2 sigma`` of the last kept fix before matching (Newson & Krumm, section 4.1); the
        first and last fix are always kept.
    max_candidates : int
        Keep the nearest ``K`` candidate edges per fix.
    max_speed : float
        Implausible-speed cut [m/s]: transitions whose route distance exceeds ``max_speed * dt + 2 * radius``
        are impossible. Also bounds the shortest-path searches.
    min_sigma : float
        [m]; the lateral offset of a lane from the centre line alone is ~1.6 m.
    max_dropped : float
        Most fixes of one trace that may be dropped as outliers to mend a break in the chain: a count when
        >= 1, else a share of the trace's fixes (default 10%). 0 turns mending off: every break is an error.
    """

    def __init__(
        self,
        net: str | os.PathLike | Network,
        *,
        sigma: float | None = None,
        beta: float | None = None,
        radius: float | None = None,
        thin: bool = True,
        max_candidates: int = 8,
        max_speed: float = 60.0,
        min_sigma: float = 3.0,
        max_dropped: float = 0.1,
    ) -> None:
        from drive_irl.validate import finite_float, optional, positive_float, positive_int

        try:  # options before the network is read: a NaN sigma used to give misleading per-trace reasons
            optional(positive_float, "sigma", sigma)
            optional(positive_float, "beta", beta)
            optional(positive_float, "radius", radius)
            positive_int("max_candidates", max_candidates)
            positive_float("max_speed", max_speed)
            positive_float("min_sigma", min_sigma)
            finite_float("max_dropped", max_dropped, min=0.0)
        except DriveIRLError as exc:
            raise TraceError(str(exc)) from None
        self.net = load_network(net) if isinstance(net, (str, os.PathLike)) else net
        self.sigma, self.beta, self.radius, self.thin = sigma, beta, radius, thin
        self.max_candidates, self.max_speed, self.min_sigma = max_candidates, max_speed, min_sigma
        self.max_dropped = max_dropped
        self._dist: dict[int, np.ndarray] = {}
        self._pred: dict[int, np.ndarray] = {}
        self._limit: float = 0.0

    # ------------------------------------------------------------------ shortest paths

    def _rows(self, sources: np.ndarray, limit: float) -> None:
        """Make sure the shortest-path rows of ``sources`` (searched up to ``limit`` m) are cached."""
        if limit > self._limit:  # a longer search invalidates the shorter rows
            self._dist.clear()
            self._pred.clear()
            self._limit = max(limit, 2 * self._limit)
        todo = np.array([s for s in np.unique(sources) if int(s) not in self._dist], dtype=int)
        if len(todo):
            d, p = dijkstra(self.net.graph, directed=True, indices=todo, limit=self._limit, return_predecessors=True)
            for k, s in enumerate(todo):
                self._dist[int(s)] = d[k]
                self._pred[int(s)] = p[k]

    def _path(self, a: int, b: int) -> list[int]:
        """Edges strictly between a and b on the cached shortest path a -> b."""
        pred = self._pred[a]
        out = []
        k = pred[b]
        while k != a and k >= 0:
            out.append(int(k))
            k = pred[k]
        return out[::-1]

    # ------------------------------------------------------------------ candidates

    def candidates(self, xy: np.ndarray, radius: float) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Candidate edges of each fix: ``(edge index (K,), distance [m] (K,), position along the edge [m] (K,))``.

        Parameters
        ----------
        xy : ndarray, shape (P, 2)
        """
        P = len(xy)
        tree, tree_seg = self.net.tree
        hits = tree.query_ball_point(xy, r=radius + 5.0)  # + half the densification step: no lane is missed
        n_hit = np.fromiter((len(h) for h in hits), dtype=np.int64, count=P)
        empty = (np.empty(0, int), np.empty(0), np.empty(0))
        if n_hit.sum() == 0:
            return [empty] * P
        # All (fix, segment) pairs at once, projected in one vectorised pass.
        pt = np.repeat(np.arange(P), n_hit)
        sg = tree_seg[np.concatenate([np.asarray(h, dtype=np.int64) for h in hits if h])]
        key = np.unique(pt * len(self.net.seg) + sg)
        pt, sg = key // len(self.net.seg), key % len(self.net.seg)
        x0, y0, x1, y1 = self.net.seg[sg].T
        dx, dy = x1 - x0, y1 - y0
        L2 = np.maximum(dx * dx + dy * dy, 1e-12)
        qx, qy = xy[pt, 0], xy[pt, 1]
        u = np.clip(((qx - x0) * dx + (qy - y0) * dy) / L2, 0.0, 1.0)
        d = np.hypot(qx - (x0 + u * dx), qy - (y0 + u * dy))
        pos = (self.net.seg_offset[sg] + u * np.sqrt(L2)) * self.net.seg_scale[sg]
        e = self.net.seg_edge[sg]
        # Per (fix, edge) its nearest segment; then per fix the K nearest edges within the radius.
        o = np.lexsort((d, e, pt))
        pt, e, d, pos = pt[o], e[o], d[o], pos[o]
        first = np.concatenate([[True], (pt[1:] != pt[:-1]) | (e[1:] != e[:-1])])
        keep = first & (d <= radius)
        pt, e, d, pos = pt[keep], e[keep], d[keep], pos[keep]
        o = np.lexsort((d, pt))
        pt, e, d, pos = pt[o], e[o], d[o], pos[o]
        start = np.searchsorted(pt, np.arange(P))
        rank = np.arange(len(pt)) - start[pt]
        keep = rank < self.max_candidates
        pt, e, d, pos = pt[keep], e[keep], d[keep], pos[keep]
        cuts = np.searchsorted(pt, np.arange(1, P))
        return list(zip(np.split(e, cuts), np.split(d, cuts), np.split(pos, cuts)))

    # ------------------------------------------------------------------ one trace

    def match(self, trace: str, t: np.ndarray, xy: np.ndarray) -> MatchResult:
        """Match one trace.

        Parameters
        ----------
        trace : str
            Its id (for messages).
        t : ndarray, shape (P,)
            Time of each fix [s], strictly increasing.
        xy : ndarray, shape (P, 2)
            Fixes in the network frame [m].

        Raises
        ------
        TraceError
            Non-increasing time, a fix far from any road, or two consecutive fixes that no route connects
            (trace and point named).
        """
        P = len(t)
        if P == 0:
            raise TraceError(f"trace {trace!r}: no points")
        if not np.all(np.isfinite(xy)) or not np.all(np.isfinite(t)):
            i = int(np.flatnonzero(~(np.isfinite(xy).all(axis=1) & np.isfinite(t)))[0])
            raise TraceError(f"trace {trace!r}: point {i}: coordinates or time not finite")
        dts = np.diff(t)
        if (dts <= 0).any():
            i = int(np.flatnonzero(dts <= 0)[0]) + 1
            raise TraceError(f"trace {trace!r}: point {i}: time {t[i]:g} s is not after {t[i - 1]:g} s "
                             "(timestamps must increase)")
        if self.sigma is not None:
            return self._match(trace, t, xy, float(self.sigma), {})
        # Sigma: Newson & Krumm's robust estimate, 1.4826 * median distance between the fixes and their roads.
        # The roads are not known before matching, so start from the nearest lanes (an underestimate where
        # roads are dense: a noisy fix is often nearer another road than its own), match, and re-estimate from
        # the matched positions until the estimate settles (at most 3 rounds).
        near = self.net.tree[0].query(xy)[0]
        sigma = max(self.min_sigma, 1.4826 * float(np.median(near)))
        cache: dict[float, list] = {}
        res = self._match(trace, t, xy, sigma, cache)
        for _ in range(2):
            new = max(self.min_sigma, 1.4826 * res._median_distance)
            if abs(new - sigma) <= 0.1 * sigma:
                break
            sigma = new
            res = self._match(trace, t, xy, sigma, cache)
        return res

    def _match(self, trace: str, t: np.ndarray, xy: np.ndarray, sigma: float, cache: dict) -> MatchResult:
        """Match one (checked) trace with a given emission sigma [m]; ``cache`` keeps the candidates of all its
        fixes per search radius between rounds."""
        P = len(t)
        dts = np.diff(t)
        radius = self.radius if self.radius is not None else max(50.0, 5.0 * sigma)
        beta = self.beta if self.beta is not None else max(10.0, sigma)
        # Newson & Krumm drop fixes within 2 sigma of the last kept one: there the noise, not the motion,
        # decides the straight-line distance. The first and the last fix are always kept.
        if radius not in cache:
            cache[radius] = self.candidates(xy, radius)
        full = cache[radius]
        orig = np.arange(P)  # fix numbers in the trace as given, for messages
        if self.thin and P > 2:
            keep = [0]
            for i in range(1, P - 1):
                if np.hypot(*(xy[i] - xy[keep[-1]])) >= 2.0 * sigma:
                    keep.append(i)
            keep.append(P - 1)
            t, xy, orig = t[keep], xy[keep], orig[keep]
            dts = np.diff(t)
            P = len(t)
        cands = [full[i] for i in orig]
        for i, (e, d, _) in enumerate(cands):
            if len(e) == 0:
                near = float(self.net.tree[0].query(xy[i])[0])
                raise TraceError(f"trace {trace!r}: point {orig[i]} (t={t[i]:g} s, x={xy[i, 0]:.1f}, y={xy[i, 1]:.1f}) is "
                                 f"far from any road: nearest lane {near:.0f} m away, search radius {radius:g} m")
        limit = self.max_speed * float(dts.max(initial=0.0)) + 2 * radius + float(self.net.length.max())
        all_e = np.concatenate([c[0] for c in cands])
        self._rows(all_e, limit)
        length = self.net.length
        # The trace's candidate edges U and their distances among themselves, once: (|U|, |U|).
        U, inv = np.unique(all_e, return_inverse=True)
        DU = np.stack([self._dist[int(u)][U] for u in U])
        local = np.split(inv, np.cumsum([len(c[0]) for c in cands])[:-1])

        def step(i: int, j: int, delta: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
            """Viterbi step from fix i (log-probabilities ``delta``) to fix j: (new delta, argmax, cap, line)."""
            ea, _, pa = cands[i]
            eb, db, pb = cands[j]
            line = float(np.hypot(xy[j, 0] - xy[i, 0], xy[j, 1] - xy[i, 1]))
            D = DU[np.ix_(local[i], local[j])]  # (Ka, Kb): end of a -> end of b
            route = (length[ea] - pa)[:, None] + D - (length[eb] - pb)[None, :]
            same = ea[:, None] == eb[None, :]
            # Same edge: forward moves are the distance travelled; small backward moves are noise, not loops.
            route = np.where(same, np.abs(pb[None, :] - pa[:, None]), route)
            cap = self.max_speed * (t[j] - t[i]) + 2 * radius
            logt = np.where(np.isfinite(route) & (route <= cap), -np.abs(route - line) / beta, -np.inf)
            score = delta[:, None] + logt
            best = np.argmax(score, axis=0)
            return score[best, np.arange(len(eb))] - 0.5 * (db / sigma) ** 2, best, cap, line

        # Viterbi in log space over the kept fixes; deltas[k][c] = best log-probability of candidate c at fix
        # kept[k]. A break (no candidate of the next fix reachable) is mended by dropping one fix as an outlier:
        # first the previous fix (often a noisy fix matched to a dead end), else the new one; at most
        # ``max_dropped`` of a trace's fixes are dropped, and the result says how many.
        emis = lambda j: -0.5 * (cands[j][1] / sigma) ** 2
        kept, deltas, backs = [0], [emis(0)], []
        budget = self.max_dropped if self.max_dropped >= 1 else int(self.max_dropped * P)
        dropped = 0
        j = 1
        while j < P:
            new, best, cap, line = step(kept[-1], j, deltas[-1])
            if np.isfinite(new).any():
                kept.append(j), deltas.append(new), backs.append(best)
                j += 1
                continue
            if dropped < budget:
                if len(kept) == 1:  # drop the first fix: restart at j
                    kept, deltas, backs = [j], [emis(j)], []
                    dropped += 1
                    j += 1
                    continue
                new2, best2, _, _ = step(kept[-2], j, deltas[-2])
                if np.isfinite(new2).any():
                    kept.pop(), deltas.pop(), backs.pop()
                    kept.append(j), deltas.append(new2), backs.append(best2)
                    dropped += 1
                    j += 1
                    continue
                if j < P - 1 or len(kept) > 1:  # drop fix j itself
                    dropped += 1
                    j += 1
                    continue
            raise TraceError(
                f"trace {trace!r}: point {orig[j]} (t={t[j]:g} s) cannot be reached from point {orig[kept[-1]]} "
                f"(t={t[kept[-1]]:g} s): no route of at most {cap:.0f} m connects their candidate roads "
                f"({line:.0f} m apart)" + (f"; {dropped} point(s) already dropped as outliers" if dropped else ""))
        delta = deltas[-1]
        k = int(np.argmax(delta))
        total = float(delta[k])
        states = [k]
        for best in reversed(backs):
            k = int(best[k])
            states.append(k)
        states.reverse()
        pe = [int(cands[i][0][c]) for i, c in zip(kept, states)]
        dist = [float(cands[i][1][c]) for i, c in zip(kept, states)]
        route_idx: list[int] = [pe[0]]
        for a, b in zip(pe[:-1], pe[1:]):
            if a == b:
                continue
            route_idx.extend(self._path(a, b))
            route_idx.append(b)
        ids = self.net.edge_ids
        res = MatchResult(trace, [ids[e] for e in route_idx], [ids[e] for e in pe], total / len(kept),
                          float(np.mean(dist)), dropped, sigma)
        res._median_distance = float(np.median(dist))
        return res

    # ------------------------------------------------------------------ many traces

    def match_many(self, traces: pd.DataFrame, *, progress: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
        """Match every trace of a traces table.

        Returns
        -------
        routes : pandas.DataFrame
            Route table (:mod:`drive_irl.route_table`) with ``id`` (trace), ``edges``, ``depart`` (first fix's
            time), and extra columns ``score``, ``mean_distance`` [m], ``points`` (fixes given), ``dropped``
            (fixes dropped as outliers).
        errors : pandas.DataFrame
            ``trace``, ``points``, ``reason``: every trace that could not be matched (none is dropped silently).
        """
        from drive_irl.route_table import coerce_routes

        xy = _xy(traces, self.net)
        tr = traces["trace"].astype(str).to_numpy()
        t = traces["t"].to_numpy(dtype=float)
        order = np.argsort(tr, kind="stable")  # keep each trace's file order: non-increasing times are errors
        tr, t, xy = tr[order], t[order], xy[order]
        starts = np.flatnonzero(np.concatenate([[True], tr[1:] != tr[:-1]]))
        ends = np.append(starts[1:], len(tr))
        rows, errs = [], []
        it: Iterable = zip(starts, ends)
        if progress:
            from tqdm import tqdm

            it = tqdm(list(it), desc="matching", unit="trace")
        for s, e in it:
            name = str(tr[s])
            try:
                r = self.match(name, t[s:e], xy[s:e])
            except TraceError as exc:
                errs.append({"trace": name, "points": int(e - s), "reason": str(exc)})
                continue
            rows.append({"id": name, "edges": " ".join(r.edges), "depart": f"{t[s]:.2f}", "score": r.score,
                         "mean_distance": r.mean_distance, "points": int(e - s), "dropped": r.dropped})
        routes = pd.DataFrame(rows, columns=["id", "edges", "depart", "score", "mean_distance", "points", "dropped"])
        routes = coerce_routes(routes, source="matched routes")
        routes["score"] = routes["score"].astype(float)
        routes["mean_distance"] = routes["mean_distance"].astype(float)
        routes["points"] = routes["points"].astype("Int64")
        routes["dropped"] = routes["dropped"].astype("Int64")
        return routes, pd.DataFrame(errs, columns=["trace", "points", "reason"])


def _xy(traces: pd.DataFrame, net: Network) -> np.ndarray:
    """(P, 2) network x/y of a traces table: its x/y columns, else lon/lat through the network's projection."""
    if {"x", "y"} <= set(traces.columns):
        return np.column_stack([traces["x"].to_numpy(float), traces["y"].to_numpy(float)])
    x, y = net.lonlat_to_xy(traces["lon"].to_numpy(float), traces["lat"].to_numpy(float))
    return np.column_stack([x, y])


# --------------------------------------------------------------------------------------------------- accuracy


def route_accuracy(predicted: dict[str, Sequence[str]], truth: dict[str, Sequence[str]]) -> dict[str, float]:
    """Exact-route share and mean edge Jaccard of predicted routes against the true ones.

    Every true route counts: a trace with no prediction (unmatched) scores Jaccard 0 and is not exact.

    Returns
    -------
    dict
        ``n`` (true routes), ``exact`` (share whose edge sequence is identical), ``jaccard`` (mean of
        ``|A & B| / |A | B|`` over edge sets), ``recall``, ``precision`` (edge-set, micro-averaged),
        ``unmatched`` (count).
    """
    n = len(truth)
    if n == 0:
        return {"n": 0, "exact": math.nan, "jaccard": math.nan, "recall": math.nan, "precision": math.nan, "unmatched": 0}
    exact = jac = 0.0
    hit = n_true = n_pred = 0
    unmatched = 0
    for k, tr in truth.items():
        pr = predicted.get(k)
        A = set(tr)
        n_true += len(A)
        if pr is None:
            unmatched += 1
            continue
        B = set(pr)
        n_pred += len(B)
        hit += len(A & B)
        exact += list(pr) == list(tr)
        jac += len(A & B) / max(1, len(A | B))
    return {"n": n, "exact": exact / n, "jaccard": jac / n, "recall": hit / max(1, n_true),
            "precision": hit / max(1, n_pred), "unmatched": unmatched}
