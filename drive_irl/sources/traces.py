"""GPS-like traces: sample noisy positions from SUMO trajectories, and map-match traces back to edge routes.

Map matching follows Newson & Krumm (2009), "Hidden Markov map matching through noise and sparseness"
(ACM SIGSPATIAL GIS '09): a hidden Markov model whose states are candidate road positions near each point,

- emission: a Gaussian on the distance between the point and its projection on the candidate's lane,
  ``log p(z | r) = -0.5 (d / sigma)^2``;
- transition: an exponential on the difference between the route distance between two consecutive candidates
  and the straight-line distance between the two points, ``log p = -|d_route - d_line| / beta``;

decoded with Viterbi. Route distances come from bounded shortest-path searches over the network's edge graph
(:mod:`drive_irl.sources.bounded_dijkstra`, rows cached per matcher) that stop once every candidate of the next
fix that a source could still win is found (an exact pruning: see ``step`` in :meth:`MapMatcher._match`); the
edges between consecutive matched positions are filled in from the same searches' predecessors. Candidates are
found with an R-tree over the lane segments (shapely's ``STRtree``; vectorised, no per-point Python calls into
sumolib).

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

import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.schema import atomic_write
from drive_irl.sources.bounded_dijkstra import BoundedDijkstra
from drive_irl.sources.match_network import Network, TraceError, load_network

__all__ = [
    "FIX_STATUS",
    "MapMatcher",
    "MatchResult",
    "MatchTables",
    "Network",
    "TraceError",
    "load_network",
    "read_traces",
    "route_accuracy",
    "sample_traces",
    "true_routes",
    "write_traces",
]


# --------------------------------------------------------------------------------------------------- network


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


def _times(v: pd.Series) -> tuple[np.ndarray, np.ndarray]:
    """Timestamps as seconds: numbers as they are, ISO 8601 date-times as seconds since 1970-01-01 UTC.

    Returns the values [s] and a mask of the entries that are neither (NaN in the values)."""
    num = pd.to_numeric(v, errors="coerce")
    if num.notna().any() or v.isna().all():
        return num.to_numpy(dtype=float), (num.isna() & v.notna() | v.isna()).to_numpy()
    dt = pd.to_datetime(v, errors="coerce", format="ISO8601", utc=True)
    ok = dt.notna().to_numpy()
    sec = np.full(len(v), np.nan)
    sec[ok] = (dt[ok] - pd.Timestamp("1970-01-01", tz="UTC")).dt.total_seconds().to_numpy()
    return sec, ~ok


def read_traces(path: str | os.PathLike | Sequence[str | os.PathLike]) -> pd.DataFrame:
    """Read traces: one table for many (``.csv``/``.parquet``), or one CSV per trace (a folder of them, or a list).

    Columns: ``trace`` (optional in a one-trace file: the file's stem names it), ``t`` [s] (numbers, or ISO 8601
    date-times such as ``2013-05-01T08:00:03Z``, read as seconds since 1970 UTC), and ``x, y`` [m] or
    ``lon, lat`` [deg].

    A value that is not a number does not stop the others: its trace is recorded in
    ``attrs["invalid"]`` (trace -> "row R: column 'c' is 'v', expected a number") and
    :meth:`MapMatcher.match_all` lists it with that reason while matching the rest.

    Raises
    ------
    TraceError
        A file is missing or unreadable, lacks ``t`` and a pair ``x, y`` or ``lon, lat``, or a row has no trace
        id (file and row named).
    """
    if isinstance(path, (str, os.PathLike)) and Path(path).is_dir():
        files = sorted(Path(path).glob("*.csv")) + sorted(Path(path).glob("*.parquet"))
        if not files:
            raise TraceError(f"{path}: no .csv or .parquet traces in this folder")
        path = files
    if not isinstance(path, (str, os.PathLike)):
        parts = [read_traces(p) for p in path]
        if not parts:
            raise TraceError("no traces files given")
        invalid = {k: v for d in parts for k, v in d.attrs.get("invalid", {}).items()}
        cols = list(dict.fromkeys(c for d in parts for c in d.columns))
        out = pd.concat([d.reindex(columns=cols) for d in parts], ignore_index=True)
        out.attrs = {"invalid": invalid, "source": ", ".join(d.attrs["source"] for d in parts)}
        return out
    p = Path(path)
    if not p.exists():
        raise TraceError(f"{p}: no such traces file")
    try:
        df = pd.read_parquet(p) if p.suffix == ".parquet" else pd.read_csv(p, dtype={"trace": str},
                                                                            keep_default_na=False, na_values=[""])
    except Exception as exc:
        raise TraceError(f"{p}: cannot read traces: {exc}") from None
    if "trace" not in df.columns:
        df.insert(0, "trace", p.stem.removesuffix(".traces"))
    if "t" not in df.columns or not ({"x", "y"} <= set(df.columns) or {"lon", "lat"} <= set(df.columns)):
        raise TraceError(f"{p}: a traces table needs columns trace, t and x, y or lon, lat; got {list(df.columns)}")
    if df["trace"].isna().any():
        row = int(np.flatnonzero(df["trace"].isna().to_numpy())[0])
        raise TraceError(f"{p}: row {row}: missing trace id")
    df["trace"] = df["trace"].astype(str)
    invalid: dict[str, str] = {}
    for c in ("t", "x", "y", "lon", "lat"):
        if c in df.columns:
            if c == "t":
                v, bad = _times(df[c])
                bad = bad | ~np.isfinite(v)
            else:
                num = pd.to_numeric(df[c], errors="coerce")
                v = num.to_numpy(dtype=float, na_value=np.nan)
                bad = ~np.isfinite(v)  # one rule for NaN, infinity and text: the fix's trace is listed as an error
            for row in np.flatnonzero(bad):
                tid = df["trace"].iloc[row]
                if tid not in invalid:
                    fix = int((df["trace"].iloc[:row] == tid).sum())
                    what = "a finite number" + (" or an ISO 8601 date-time" if c == "t" else "")
                    invalid[tid] = (f"fix {fix} ({p} row {row}): column '{c}' is {df[c].iloc[row]!r}, "
                                    f"expected {what}")
            df[c] = v
    df.attrs["source"] = str(p)
    df.attrs["invalid"] = invalid
    return df


# --------------------------------------------------------------------------------------------------- matching

#: Reasons a fix does not take part in the Viterbi decoding (the ``status`` of the per-fix table), and why.
FIX_STATUS = {
    "matched": "decoded by the HMM",
    "duplicate": "same timestamp as the previous fix: collapsed into it",
    "stationary": "within 2 sigma of the last kept fix (standing still, or noise): collapsed (Newson & Krumm 4.1)",
    "far": "no road within the search radius: dropped as an outlier",
    "outlier": "no plausible route to or from it while its neighbours connect: dropped as an outlier",
    "unbridged": "in a piece of the trace that no route joins to the rest: dropped",
    "offroad": "explained as off the mapped roads (parking area, courtyard, petrol station): no route while off-road",
}


@dataclass
class MatchResult:
    """One matched trace.

    Attributes
    ----------
    trace : str
    edges : list of str
        The matched edge route in driving order (gaps between matched points filled with shortest paths; pieces
        of a trace split at a break joined by the shortest route between them).
    point_edges : list of str
        The matched edge of each fix that the HMM decoded (status ``matched`` in ``points``).
    score : float
        Viterbi log-probability of the decoded path divided by the number of decoded fixes (<= 0; closer to 0
        is a better fit).
    mean_distance : float
        Mean distance between the decoded fixes and their matched positions [m].
    dropped : int
        Fixes dropped (status ``far``, ``outlier`` or ``unbridged``); collapsed fixes are not counted.
    sigma, beta, radius : float
        The emission sigma [m], transition scale [m] and candidate search radius [m] the match used (given, or
        estimated from the trace).
    counts : dict
        Number of fixes per status (see :data:`FIX_STATUS`).
    pieces : int
        Chains the trace was split into where no route at all crosses a break (1: none).
    bridged : int
        Breaks that dropping one fix could not mend, crossed by a route longer than plausible (a gap in the
        trace, or a wrong road left).
    points : pandas.DataFrame
        One row per fix given: ``fix`` (its position in the trace), ``t`` [s], ``x``, ``y`` [m], ``status``,
        ``edge`` (the matched edge; for fixes not decoded, the nearest edge of the matched route), ``offset``
        (position along the edge [m]), ``distance`` (from the fix to that position [m]).
    """

    trace: str
    edges: list[str]
    point_edges: list[str]
    score: float
    mean_distance: float
    dropped: int = 0
    sigma: float = float("nan")
    beta: float = float("nan")
    radius: float = float("nan")
    counts: dict = field(default_factory=dict)
    pieces: int = 1
    bridged: int = 0
    points: pd.DataFrame | None = field(default=None, repr=False)
    _median_distance: float = field(default=float("nan"), repr=False)
    _median_transition: float = field(default=float("nan"), repr=False)


class MatchTables(NamedTuple):
    """What :meth:`MapMatcher.match_all` returns: three tables, every trace and every fix in one of them."""

    routes: pd.DataFrame
    errors: pd.DataFrame
    points: pd.DataFrame


class MapMatcher:
    """HMM map matcher (Newson & Krumm 2009) that survives real GPS tracks, over a SUMO or a table network.

    Paper: P. Newson and J. Krumm, "Hidden Markov map matching through noise and sparseness", ACM SIGSPATIAL
    GIS 2009. States are candidate road positions near each fix; emission ``-0.5 (d / sigma)^2``; transition
    ``-|d_route - d_line| / beta`` where ``d_route`` is the driving distance between two candidates and
    ``d_line`` the great-circle (projected straight-line) distance between the fixes; Viterbi decoding.

    What real tracks need beyond the paper's model (each reported per trace and per fix):

    - fixes with the same timestamp are collapsed, fixes within ``2 sigma`` of the last kept one too (the
      paper's 4.1: standing at a light, or noise);
    - a fix with no road within the search radius is dropped (``far``), not the trace;
    - a break in the chain (no candidate of fix ``j`` reachable from any candidate of the last kept fix) is
      mended by dropping the shortest run of at most ``max_run`` fixes around it as ``outlier`` that
      reconnects the chain (fixes before the break first); otherwise the trace is split at ``j`` and the pieces are joined by the shortest route between
      them (a tunnel gap, a missing road);
    - U-turns onto the reverse link cost ``uturn_penalty`` metres of extra route, and a transition whose route
      exceeds ``max_speed * dt + 2 * radius`` is impossible (implausible detours);
    - an *off-road* hidden state explains fixes off the mapped roads (parking areas, courtyards, petrol
      stations): a flat emission (the Gaussian's at ``offroad`` sigma; the search radius by default), entering
      and leaving it cost ``offroad_cost`` nats each, no route while off-road (the route joins the last fix on
      the road before to the first one after by the N&K transition), and off the map a car moves at most
      ``offroad_speed``; it is added once sigma and beta are estimated (priced against the trace's own road
      model), and a trace may end off-road but not start so. Such fixes have status ``offroad``;
    - sigma, beta and the radius are estimated from the trace (below) unless given.

    Parameters
    ----------
    net : path or Network
        A SUMO ``.net.xml`` or a :class:`Network` (e.g. :meth:`from_tables`).
    sigma : float, optional
        Standard deviation of the GPS noise [m]. Default: Newson & Krumm's robust estimate
        ``1.4826 * median`` of the distances between the fixes and their roads (the median absolute deviation
        of a zero-centred error), floored at ``min_sigma``: first from the nearest roads, then from the matched
        positions, re-matching until the estimate changes by less than 10% (at most three matches).
    beta : float, optional
        Transition scale [m]. Default: Newson & Krumm's estimate ``median |d_route - d_line| / ln 2`` over the
        decoded transitions, re-estimated with sigma, floored at ``min_beta``; the first match uses
        ``max(min_beta, sigma)``.
    radius : float, optional
        Candidate search radius [m]; default ``max(min_radius, 5 * sigma)`` (beyond 5 sigma a Gaussian error is
        a one-in-a-million event: the fix is an outlier).
    thin : bool
        Collapse fixes within ``2 sigma`` of the last kept fix (Newson & Krumm, section 4.1).
    max_candidates : int
        Keep the candidate edges at the ``K`` nearest distinct distances per fix (links meeting at one node are
        equally near and share a place). Newson & Krumm keep every road within the radius; 32 bounds the cost
        and on the kubicka tracks keeps the driven road wherever it is within the radius (8 did not, near
        junctions of dual carriageways).
    max_speed : float
        [m/s] Bounds plausible routes between fixes (``max_speed * dt + 2 * radius``) and the route searches.
    min_sigma, min_beta, min_radius : float
        Floors of the estimates [m].
    uturn_penalty : float
        Extra route length [m] charged for a turn onto the link's reverse (a U-turn at a node).
    max_dropped : float
        Most fixes of one trace that may be dropped as outliers to mend breaks: a count when >= 1, else a
        share of the trace's fixes (default 10%, and at least ``max_run``); further breaks split the trace.
    max_run : int
        Longest run of consecutive fixes dropped together as outliers to mend one break (default 3); also the
        longest run of fixes that no road explains which the off-road state may carry.
    offroad : float or None
        Off-road emission, in sigmas: a fix off-road costs ``0.5 * offroad**2`` nats, the emission of a road
        ``offroad`` sigma away (default 5: the search radius, so a fix within it is never cheaper off-road by its
        emission alone, only by avoiding an implausible route). None or 0: no off-road state.
    offroad_cost : float
        Nats to enter and (again) to leave the off-road state (default 15, a probability of 3e-7 per switch).
    offroad_speed : float
        [m/s] Fastest move between consecutive fixes while off-road (default 10: parking areas, courtyards;
        a sparse taxi trace moving 600 m in 30 s is on a road).
    """

    def __init__(
        self,
        net: str | os.PathLike | Network,
        *,
        sigma: float | None = None,
        beta: float | None = None,
        radius: float | None = None,
        thin: bool = True,
        max_candidates: int = 32,
        max_speed: float = 50.0,
        min_sigma: float = 3.0,
        min_beta: float = 2.0,
        min_radius: float = 50.0,
        uturn_penalty: float = 100.0,
        max_dropped: float = 0.1,
        max_run: int = 3,
        offroad: float | None = 5.0,
        offroad_cost: float = 15.0,
        offroad_speed: float = 10.0,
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
            positive_int("max_run", max_run)
            optional(finite_float, "offroad", offroad, min=0.0)
            finite_float("offroad_cost", offroad_cost, min=0.0)
            positive_float("offroad_speed", offroad_speed)
        except DriveIRLError as exc:
            raise TraceError(str(exc)) from None
        self.net = load_network(net) if isinstance(net, (str, os.PathLike)) else net
        for name, v in (("sigma", sigma), ("beta", beta), ("radius", radius)):
            if v is not None and not (math.isfinite(v) and v > 0):
                raise TraceError(f"{name} must be a positive number of metres, got {v!r}")
        if max_candidates < 1:
            raise TraceError(f"max_candidates must be >= 1, got {max_candidates}")
        if not max_dropped >= 0:
            raise TraceError(f"max_dropped must be >= 0, got {max_dropped}")
        self.sigma, self.beta, self.radius, self.thin = sigma, beta, radius, thin
        self.max_candidates, self.max_speed, self.min_sigma = max_candidates, max_speed, min_sigma
        self.min_beta, self.min_radius, self.uturn_penalty = min_beta, min_radius, uturn_penalty
        self.max_dropped, self.max_run = max_dropped, max_run
        self.offroad, self.offroad_cost, self.offroad_speed = offroad, offroad_cost, offroad_speed
        graph = self.net.graph.tocoo(copy=True)
        rev = getattr(self.net, "reverse", None)
        if rev is not None and uturn_penalty > 0:
            # Charge the U-turn on the graph itself, so that route distances and filled-in paths agree.
            graph.data[rev[graph.row] == graph.col] += uturn_penalty
        graph = graph.tocsr()
        self.graph = graph
        self._search = BoundedDijkstra(graph)
        # Shortest-path rows, compressed to the reached edges: source -> (limit, idx, dist, pred).
        self._rowcache: dict[int, tuple[float, np.ndarray, np.ndarray, np.ndarray]] = {}
        self._cached = 0

    @classmethod
    def from_tables(cls, links: pd.DataFrame, nodes: pd.DataFrame, *, name: str = "tables", **options: Any
                    ) -> MapMatcher:
        """A matcher over a link/node table network (see :func:`drive_irl.sources.road_geometry.network_from_tables`).

        Examples
        --------
        >>> m = MapMatcher.from_tables(links, nodes)  # doctest: +SKIP
        >>> routes, errors, points = m.match_all(traces)  # doctest: +SKIP
        """
        from drive_irl.sources.road_geometry import network_from_tables

        return cls(network_from_tables(links, nodes, name=name), **options)

    # ------------------------------------------------------------------ shortest paths

    def _row(self, source: int, limit: float, targets: np.ndarray | None = None, bounds: np.ndarray | None = None,
             *, grow: bool = False) -> None:
        """Make sure the cached shortest-path row ``(radius, idx, dist, pred)`` of ``source`` is far enough.

        Far enough: ``limit`` m, or (given ``targets``) far enough that each target is in the row or farther
        than its bound [m] (default ``limit``). A cached row is complete up to its radius."""
        source = int(source)
        got = self._rowcache.get(source)
        h = got[0] if got is not None else -1.0
        if h >= limit:
            return
        if targets is not None and got is not None:
            found = np.isfinite(self._dist(source, targets))
            if np.all(found | ((limit if bounds is None else bounds) <= h)):
                return
        if self._cached > 5_000_000:  # bound the memory (compressed entries), not the reuse within a trace
            self._rowcache.clear()
            self._cached = 0
        # ``grow``: a row searched again is searched twice as far as before, so that limits growing step by step
        # (the join after a long off-road stretch) cost a logarithmic, not a linear, number of searches. Only
        # there: for the road steps, searching twice as far cost 70% more time on the Beijing graph.
        if grow and 0 <= h < limit:
            limit = max(limit, 2.0 * h)
        # The compiled search touches only the links it reaches and stops once every target is found or beyond
        # its bound (bounded_dijkstra: why); csgraph searches to the limit.
        idx, dist, pred, radius = self._search.row(source, limit, targets, bounds)
        self._rowcache[source] = (radius, idx, dist, pred)
        self._cached += len(idx)

    def _dist(self, source: int, targets: np.ndarray) -> np.ndarray:
        """(len(targets),) cached distances [m] end of source -> end of target (inf: not in the row)."""
        _, idx, dist, _ = self._rowcache[int(source)]
        out = np.full(len(targets), np.inf)
        if len(idx):
            pos = np.minimum(np.searchsorted(idx, targets), len(idx) - 1)
            ok = idx[pos] == targets
            out[ok] = dist[pos[ok]]
        return out

    def _step_distances(self, ea: np.ndarray, eb: np.ndarray, delta: np.ndarray, rest_a: np.ndarray,
                        rest_b: np.ndarray, short: np.ndarray, back: np.ndarray, line: float, cap: float,
                        beta: float, grow: bool) -> np.ndarray:
        """:meth:`BoundedDijkstra.step` without numba: the same pruning on cached csgraph rows, in two rounds (the
        most probable source, then the others) instead of per source; ``grow`` as in :meth:`_row`."""
        D = np.full((len(ea), len(eb)), np.inf)  # end of source -> end of target [m]
        live = np.flatnonzero(np.isfinite(delta))
        live = live[np.argsort(-delta[live], kind="stable")]
        top = np.full(len(eb), -np.inf)  # best score of each target so far
        for group in (live[:1], live[1:]):
            group = group[delta[group] >= top.min()] if len(eb) else group[:0]
            if not len(group):
                break
            # route = rest_a + D - rest_b <= min(cap, line + beta (delta - top))
            need = (np.minimum(cap, line + beta * (delta[group, None] - top[None, :]))
                    - rest_a[group, None] + rest_b[None, :])
            want = (need >= 0) & ~short[group]
            for k, a in enumerate(group.tolist()):
                w = want[k]
                if w.any():
                    self._row(ea[a], float(need[k, w].max()), eb[w], need[k, w], grow=grow)
                    D[a] = self._dist(ea[a], eb)
            if len(live) > 1 and group[0] == live[0]:
                r = np.where(short[live[0]], np.abs(back[live[0]]), rest_a[live[0]] + D[live[0]] - rest_b)
                ok = np.isfinite(r) & (r <= cap)
                top[ok] = delta[live[0]] - np.abs(r[ok] - line) / beta
        return D

    def _path(self, a: int, b: int) -> list[int]:
        """Edges strictly between a and b on the cached shortest path a -> b."""
        # Evicted, or searched not far enough: search again, twice as far each time. An unbounded search reaches
        # the whole graph (70k links on Beijing, tens of times a local search), and a route between two decoded
        # fixes is short; a limited search gives the same paths within its limit (same order of settling).
        lim = max(self._rowcache.get(a, (0.0,))[0], 500.0)
        while a not in self._rowcache or not np.isfinite(self._dist(a, np.array([b]))[0]):
            lim = 2.0 * lim if lim < 1e7 else math.inf
            self._row(a, lim, np.array([b]))
            if not math.isfinite(lim):
                break
        _, idx, _, pred = self._rowcache[a]

        def p(k: int) -> int:
            j = int(np.searchsorted(idx, k))
            return int(pred[j]) if j < len(idx) and idx[j] == k else -9999

        out = []
        k = p(b)
        while k != a and k >= 0:
            out.append(k)
            k = p(k)
        return out[::-1]

    def _bridge(self, a: int, b: int) -> list[int] | None:
        """Edges strictly between a and b on the shortest path of any length; None when b is unreachable."""
        if a == b:
            return []
        self._row(a, math.inf, np.array([b]))
        if not np.isfinite(self._dist(a, np.array([b]))[0]):
            return None
        return self._path(a, b)

    # ------------------------------------------------------------------ candidates

    def candidates(self, xy: np.ndarray, radius: float) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Candidate edges of each fix: ``(edge index (K,), distance [m] (K,), position along the edge [m] (K,))``.

        Parameters
        ----------
        xy : ndarray, shape (P, 2)
        """
        P = len(xy)
        pt, sg = self.net.segments_near(xy, radius)
        o = np.lexsort((sg, pt))  # a fixed order for the stable sorts below
        pt, sg = pt[o], sg[o]
        empty = (np.empty(0, int), np.empty(0), np.empty(0))
        if not len(pt):
            return [empty] * P
        # All (fix, segment) pairs at once, projected in one vectorised pass.
        e, d, pos = self._project(xy[pt], sg)
        # Per (fix, edge) its nearest segment; then per fix the K nearest edges within the radius.
        o = np.lexsort((d, e, pt))
        pt, e, d, pos = pt[o], e[o], d[o], pos[o]
        first = np.concatenate([[True], (pt[1:] != pt[:-1]) | (e[1:] != e[:-1])])
        keep = first & (d <= radius)
        pt, e, d, pos = pt[keep], e[keep], d[keep], pos[keep]
        o = np.lexsort((d, pt))
        pt, e, d, pos = pt[o], e[o], d[o], pos[o]
        # Rank by distinct distance (1 cm), not by link: near a junction every link at the node is equally near,
        # and ranking links would let the links of one node fill the K places and push the driven road out
        # (kubicka 00000016: the true link was 9th at 25 m behind three links of one node at 12 m).
        new_d = np.concatenate([[True], (pt[1:] != pt[:-1]) | (np.round(d[1:], 2) != np.round(d[:-1], 2))])
        dense = np.cumsum(new_d)
        start = np.searchsorted(pt, np.arange(P))
        rank = dense - dense[start[pt]]
        keep = rank < self.max_candidates
        pt, e, d, pos = pt[keep], e[keep], d[keep], pos[keep]
        cuts = np.searchsorted(pt, np.arange(1, P))
        return list(zip(np.split(e, cuts), np.split(d, cuts), np.split(pos, cuts)))

    def _project(self, q: np.ndarray, sg: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Project points ``q`` (N, 2) on segments ``sg`` (N,): (edge, distance [m], position along edge [m])."""
        x0, y0, x1, y1 = self.net.seg[sg].T
        dx, dy = x1 - x0, y1 - y0
        L2 = np.maximum(dx * dx + dy * dy, 1e-12)
        u = np.clip(((q[:, 0] - x0) * dx + (q[:, 1] - y0) * dy) / L2, 0.0, 1.0)
        d = np.hypot(q[:, 0] - (x0 + u * dx), q[:, 1] - (y0 + u * dy))
        pos = (self.net.seg_offset[sg] + u * np.sqrt(L2)) * self.net.seg_scale[sg]
        return self.net.seg_edge[sg], d, pos

    def _nearest_on(self, xy: np.ndarray, edges: list[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Per fix (P, 2) the nearest position on any of ``edges``: (edge, offset [m], distance [m])."""
        segs = np.flatnonzero(np.isin(self.net.seg_edge, np.unique(edges)))
        P = len(xy)
        be, bd, bp = np.full(P, -1), np.full(P, np.inf), np.full(P, np.nan)
        step = max(1, 2_000_000 // max(1, len(segs)))
        for s in range(0, P, step):
            q = xy[s:s + step]
            n = len(q)
            e, d, pos = self._project(np.repeat(q, len(segs), axis=0), np.tile(segs, n))
            d = d.reshape(n, -1)
            k = np.argmin(d, axis=1)
            r = np.arange(n)
            be[s:s + n], bd[s:s + n] = e.reshape(n, -1)[r, k], d[r, k]
            bp[s:s + n] = pos.reshape(n, -1)[r, k]
        return be, bp, bd

    # ------------------------------------------------------------------ one trace

    def match(self, trace: str, t: np.ndarray, xy: np.ndarray) -> MatchResult:
        """Match one trace.

        Parameters
        ----------
        trace : str
            Its id (for messages).
        t : ndarray, shape (P,)
            Time of each fix [s], non-decreasing (fixes with the same time are collapsed).
        xy : ndarray, shape (P, 2)
            Fixes in the network frame [m].

        Raises
        ------
        TraceError
            Fewer than two fixes, a coordinate or time that is not a finite number, time going backwards, or
            no fix near any road (trace and fix named).
        """
        t = np.asarray(t, dtype=float)
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        P = len(t)
        if P < 2:
            raise TraceError(f"trace {trace!r}: {P} fix(es); a trace needs at least two")
        bad = ~(np.isfinite(xy).all(axis=1) & np.isfinite(t))
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise TraceError(f"trace {trace!r}: fix {i}: coordinates or time not a finite number "
                             f"(t={t[i]!r}, x={xy[i, 0]!r}, y={xy[i, 1]!r})")
        dts = np.diff(t)
        if (dts < 0).any():
            i = int(np.flatnonzero(dts < 0)[0]) + 1
            raise TraceError(f"trace {trace!r}: fix {i}: time {t[i]:g} s is before {t[i - 1]:g} s of fix {i - 1} "
                             "(timestamps must increase)")
        status = np.full(P, "matched", dtype=object)
        status[1:][dts == 0] = "duplicate"
        live = np.flatnonzero(status == "matched")
        if len(live) < 2:
            raise TraceError(f"trace {trace!r}: all {P} fixes share one timestamp; a trace needs two times")
        cache: dict[float, list] = {}
        if self.sigma is not None:
            res = self._match(trace, t, xy, live, status, float(self.sigma), self.beta, cache, offroad=False)
        else:
            # Newson & Krumm's robust estimate; the roads are not known before matching, so start from the
            # nearest roads (an underestimate where roads are dense: a noisy fix is often nearer another road
            # than its own), match, and re-estimate from the matched positions until the estimate settles.
            near = self.net.nearest_distance(xy[live])
            sigma = max(self.min_sigma, 1.4826 * float(np.median(near)))
            res = self._match(trace, t, xy, live, status, sigma, self.beta, cache, offroad=False)
            for _ in range(2):
                new = max(self.min_sigma, 1.4826 * res._median_distance)
                beta = self.beta if self.beta is not None else self._beta_from(res)
                if abs(new - sigma) <= 0.1 * sigma and abs(beta - res.beta) <= 0.1 * res.beta:
                    break
                sigma = new
                res = self._match(trace, t, xy, live, status, sigma, beta, cache, offroad=False)
        if self.offroad:
            # The off-road state is priced against the road model's own transitions, so it is added once sigma
            # and beta describe the trace (with the first guess beta = sigma, a sparse trace's every transition
            # looked improbable and the whole trace went "off-road"). Beta from the plain match (N&K).
            beta = self.beta if self.beta is not None else self._beta_from(res)
            res = self._match(trace, t, xy, live, status, res.sigma, beta, cache, offroad=True)
        return res

    def _beta_from(self, res: MatchResult) -> float:
        """Newson & Krumm's beta: median |d_route - d_line| of the decoded transitions / ln 2, floored."""
        m = res._median_transition
        return max(self.min_beta, m / math.log(2)) if math.isfinite(m) else res.beta

    def _match(self, trace: str, t: np.ndarray, xy: np.ndarray, live: np.ndarray, status0: np.ndarray,
               sigma: float, beta: float | None, cache: dict, *, offroad: bool = False) -> MatchResult:
        """Match one checked trace with a given sigma [m] (and beta [m], None: ``max(min_beta, sigma)``);
        ``live`` are the fixes left after collapsing duplicates; ``cache`` keeps candidates per radius."""
        status = status0.copy()
        radius = self.radius if self.radius is not None else max(self.min_radius, 5.0 * sigma)
        beta = float(beta) if beta is not None else max(self.min_beta, sigma)
        if radius not in cache:
            cache[radius] = self.candidates(xy[live], radius)
        cand_of = dict(zip(live.tolist(), cache[radius]))
        kept_fix = [int(i) for i in live if len(cand_of[int(i)][0])]
        for i in live:
            if not len(cand_of[int(i)][0]):
                status[i] = "far"
        if not kept_fix:
            near = float(self.net.nearest_distance(xy[live[:1]])[0])
            raise TraceError(f"trace {trace!r}: no fix lies within the search radius {radius:g} m of a road "
                             f"(fix {live[0]}: nearest road {near:.0f} m away); is the trace in the network's "
                             "frame?")
        # Collapse stationary fixes: within 2 sigma of the last kept one the noise, not the motion, decides the
        # straight-line distance (Newson & Krumm 4.1). The last fix is kept.
        if self.thin and len(kept_fix) > 2:
            k2 = [kept_fix[0]]
            for i in kept_fix[1:-1]:
                if np.hypot(*(xy[i] - xy[k2[-1]])) >= 2.0 * sigma:
                    k2.append(i)
                else:
                    status[i] = "stationary"
            k2.append(kept_fix[-1])
            kept_fix = k2
        fixes = np.array(kept_fix)
        cands = [cand_of[i] for i in kept_fix]
        # A fix on a node is as near the links entering it as the links leaving it. At the start of a trip it
        # is on the link that leaves, at the end on the link that enters (else the route gains a link the
        # driver never drove). The tie is broken in the log-probability (1e-3), not by moving the fix: the
        # route distances differ by rounding (~1e-6 m) between the two, which a tiny distance would not beat.
        tie = {j: np.zeros(len(cands[j][0])) for j in (0, len(cands) - 1)}
        e0, _, p0 = cands[0]
        tie[0] -= 1e-3 * (p0 >= self.net.length[e0] - 0.5)
        p1 = cands[-1][2]
        tie[len(cands) - 1] -= 1e-3 * (p1 <= 0.5)
        P = len(fixes)
        length = self.net.length
        tf, xf = t[fixes], xy[fixes]

        def cap_of(i: int, j: int) -> float:
            return self.max_speed * float(tf[j] - tf[i]) + 2 * radius

        def step(i: int, j: int, delta: np.ndarray, uncapped: bool = False, grow: bool = False
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            """Viterbi step from kept fix i (log-probabilities ``delta``) to j: (new delta, argmax, |route-line|)."""
            ea, _, pa = cands[i]
            eb, db, pb = cands[j]
            line = float(np.hypot(*(xf[j] - xf[i])))
            cap = math.inf if uncapped else cap_of(i, j)
            rest_a, rest_b = length[ea] - pa, length[eb] - pb  # what is left of each edge after its fix
            # Same edge: forward moves are the distance travelled; backward moves within 2 sigma are noise, not
            # loops; a longer backward move needs a real route (a loop or a U-turn elsewhere).
            back = pa[:, None] - pb[None, :]
            short = (ea[:, None] == eb[None, :]) & (back <= 2 * sigma)
            if self._search.compiled:  # the same pruned search, compiled (BoundedDijkstra.step)
                D = self._search.step(ea, eb, delta, rest_a, rest_b, short, back, line=line, cap=cap, beta=beta)
            else:
                D = self._step_distances(ea, eb, delta, rest_a, rest_b, short, back, line, cap, beta, grow)
            route = np.where(short, np.abs(back), rest_a[:, None] + D - rest_b[None, :])
            gap = np.abs(route - line)
            score = np.where(np.isfinite(route) & (route <= cap), delta[:, None] - gap / beta, -np.inf)
            best = np.argmax(score, axis=0)
            cols = np.arange(len(eb))
            return score[best, cols] - 0.5 * (db / sigma) ** 2 + tie.get(j, 0.0), best, gap[best, cols]

        emis = lambda j: -0.5 * (cands[j][1] / sigma) ** 2 + tie.get(j, 0.0)
        # A share allows at least one run of outliers: on a short sparse trace (26 fixes at 30 s) 10% is 2
        # fixes, fewer than one multipath run.
        if self.max_dropped >= 1 or self.max_dropped == 0:
            budget = int(self.max_dropped)
        else:
            budget = max(self.max_run, int(self.max_dropped * len(live)))
        dropped = bridged = 0
        # The off-road state (see the class docstring): a fix explained as "not on a mapped road" costs ``c_off``
        # (the Gaussian emission at ``offroad`` sigma, flat beyond), entering and leaving it ``c_switch`` each;
        # there is no route while off-road, and leaving it is the N&K transition from the last on-road fix (the
        # exit) to the first one after. ``off`` is None or [exit position in ``kept``, log-probabilities over the
        # exit's candidates] for the last kept fix being off-road. Of two exits the more probable one is kept (one
        # off-road state per fix, not one per exit). A trace does not start off-road: a start in a parking area
        # made kubicka 00000009 skip the first roads of its true route (0.98 -> 0.93).
        use_off = offroad and self.offroad is not None and self.offroad > 0
        c_off = 0.5 * float(self.offroad) ** 2 if use_off else math.inf
        c_switch = float(self.offroad_cost)
        # chains: [kept positions, deltas, backs, gaps, off]; backs[p] = (predecessor position in kept, predecessor
        # state) per state of kept fix p (None for the first); a chain starts at an unmendable break.
        def new_chain(j: int) -> list:
            return [[j], [emis(j)], [None], [None], None]

        def reentry(kept: list, off: list, j: int, best_on: float) -> tuple | None:
            """Leave the off-road state at fix j: (delta, back position, back state, gap), or None (not worth it)."""
            e, v = off
            top = float(np.max(v)) - c_switch
            # Beam: an exit that cannot come near the best on-road hypothesis is not searched (route searches
            # from old exits are the cost of the off-road state).
            if not top > best_on - 10.0:
                return None
            new2, best2, gap2 = step(kept[e], j, v, grow=True)
            return new2 - c_switch, np.full(len(new2), e), best2, gap2

        chains = [new_chain(0)]
        # dead: (first fix, off state before it, len(kept)) of the current run of fixes kept with no on-road
        # hypothesis (only the off-road state carries the trace through them); at most ``max_run`` such fixes,
        # then they are rolled back and the break is mended as below.
        dead: tuple | None = None
        no_cont = -1
        j = 1
        while j < P:
            kept, deltas, backs, gaps, off = chains[-1]
            if np.isfinite(deltas[-1]).any():
                new, best, gap = step(kept[-1], j, deltas[-1])
            else:  # the last kept fix is off-road on every hypothesis
                n = len(cands[j][0])
                new, best, gap = np.full(n, -np.inf), np.zeros(n, int), np.zeros(n)
            bpos = np.full(len(new), len(kept) - 1)
            if off is not None:
                fin = new[np.isfinite(new)]
                r = reentry(kept, off, j, float(fin.max()) if len(fin) else -math.inf)
                if r is not None:
                    win = r[0] > new
                    new, bpos = np.where(win, r[0], new), np.where(win, r[1], bpos)
                    best, gap = np.where(win, r[2], best), np.where(win, r[3], gap)
            alive = bool(np.isfinite(new).any())
            may_pass = (off is not None and j != no_cont and j + 1 < P
                        and float(np.hypot(*(xf[j] - xf[kept[-1]]))) <= self.offroad_speed * float(tf[j] - tf[kept[-1]])
                        and (dead is None or j - dead[0] < self.max_run))
            if alive or may_pass:
                off0 = off
                i = kept[-1]
                slow = float(np.hypot(*(xf[j] - xf[i]))) <= self.offroad_speed * max(float(tf[j] - tf[i]), 1e-9)
                if use_off and not slow:
                    off = None  # off the map a car moves slowly (parking areas, courtyards), not 600 m in 30 s
                elif use_off:  # fix j off-road: continue the stretch, or leave the road at the last kept fix
                    d_last = deltas[-1]
                    cont = None if off is None else float(np.max(off[1]))
                    if np.isfinite(d_last).any() and (cont is None or d_last.max() - c_switch > cont):
                        off = [len(kept) - 1, d_last - c_switch - c_off]
                    elif off is not None:
                        off = [off[0], off[1] - c_off]
                if alive or off is not None:
                    if alive:
                        dead = None
                    elif dead is None:
                        dead = (j, off0, len(kept))
                    kept.append(j), deltas.append(new), backs.append((bpos, best)), gaps.append(gap)
                    chains[-1][4] = off
                    j += 1
                    continue
            if dead is not None:  # roll back the fixes that only the off-road state carried; mend the break
                j, chains[-1][4], n0 = dead
                del kept[n0:], deltas[n0:], backs[n0:], gaps[n0:]
                no_cont, dead = j, None
                continue
            # A run of up to ``max_run`` outliers (multipath near buildings gives runs, not single fixes): the
            # shortest run whose removal mends the break is dropped. A run may hold the last kept fixes (``b``
            # of them) and the next ones (``f``); of the runs of one length the most probable mend is taken.
            mended = False
            for run in range(1, self.max_run + 1):
                if dropped + run > budget:
                    break
                options = []
                for b in range(min(run, len(kept) - 1), -1, -1):
                    f = run - b
                    if j + f < P and np.isfinite(deltas[-1 - b]).any():
                        new2, best2, gap2 = step(kept[-1 - b], j + f, deltas[-1 - b])
                        if np.isfinite(new2).any():
                            options.append((float(new2.max()), b, f, new2, best2, gap2))
                if not options:
                    continue
                _, b, f, new2, best2, gap2 = max(options, key=lambda o: o[0])
                for _ in range(b):
                    status[fixes[kept[-1]]] = "outlier"
                    kept.pop(), deltas.pop(), backs.pop(), gaps.pop()
                status[fixes[j:j + f]] = "outlier"
                backs.append((np.full(len(new2), len(kept) - 1), best2))
                kept.append(j + f), deltas.append(new2), gaps.append(gap2)
                chains[-1][4] = None  # the off-road hypotheses before the dropped run do not carry over it
                dropped += run
                j += f + 1
                mended = True
                break
            if mended:
                continue
            # No plausible route: allow any route (the trace has a gap, or the last fixes sat on a wrong road
            # that the decoding can still leave); a transition of any length is then merely improbable.
            new, best, gap = step(kept[-1], j, deltas[-1], uncapped=True) if np.isfinite(deltas[-1]).any() else (
                np.full(len(cands[j][0]), -np.inf), None, None)
            if np.isfinite(new).any():
                backs.append((np.full(len(new), len(kept) - 1), best))
                kept.append(j), deltas.append(new), gaps.append(gap)
                chains[-1][4] = None
                bridged += 1
                j += 1
                continue
            chains.append(new_chain(j))  # split: the pieces are joined after decoding
            j += 1
        # Decode each chain (it may end off-road: then from its exit); join them by the shortest routes between
        # them, from the largest chain outwards.
        decoded = []
        for kept, deltas, backs, gaps, off in chains:
            p = len(kept) - 1
            while p > 0 and not np.isfinite(deltas[p]).any():
                p -= 1  # a chain's last fixes may hold off-road hypotheses only
            k = int(np.argmax(deltas[p]))
            total = float(deltas[p][k])
            if off is not None and float(np.max(off[1])) > total:
                p, k = off[0], int(np.argmax(off[1]))
                total = float(off[1][k])
            on_path, states, tgap = [p], [k], []
            while backs[p] is not None:
                bp, bs = backs[p]
                tgap.append(float(gaps[p][k]))
                p, k = int(bp[k]), int(bs[k])
                on_path.append(p), states.append(k)
            on_path.reverse(), states.reverse()
            path_set = set(on_path)
            for q in range(len(kept)):
                if q not in path_set:
                    status[fixes[kept[q]]] = "offroad"
            decoded.append(([kept[q] for q in on_path], states, total, tgap))
        anchor = max(range(len(decoded)), key=lambda c: len(decoded[c][0]))
        use = [anchor]
        for c in range(anchor + 1, len(decoded)):  # forwards
            a = self._edges_of(decoded[use[-1]], cands)[-1]
            if self._bridge(a, self._edges_of(decoded[c], cands)[0]) is not None:
                use.append(c)
        for c in range(anchor - 1, -1, -1):  # backwards
            b = self._edges_of(decoded[use[0]], cands)[0]
            if self._bridge(self._edges_of(decoded[c], cands)[-1], b) is not None:
                use.insert(0, c)
        for c in set(range(len(decoded))) - set(use):
            status[fixes[decoded[c][0]]] = "unbridged"
        pe, dist, pos, total, tgaps = [], [], [], 0.0, []
        route_idx: list[int] = []
        for c in use:
            kept, states, tot, tgap = decoded[c]
            e_c = [int(cands[i][0][s]) for i, s in zip(kept, states)]
            if route_idx:
                route_idx.extend(self._bridge(route_idx[-1], e_c[0]) or [])
                if route_idx[-1] != e_c[0]:
                    route_idx.append(e_c[0])
            else:
                route_idx.append(e_c[0])
            for a, b in zip(e_c[:-1], e_c[1:]):
                if a == b:
                    continue
                route_idx.extend(self._path(a, b))
                route_idx.append(b)
            pe += e_c
            dist += [float(cands[i][1][s]) for i, s in zip(kept, states)]
            pos += [float(cands[i][2][s]) for i, s in zip(kept, states)]
            total += tot
            tgaps += tgap
        ids = self.net.edge_ids
        # Per fix: decoded fixes at their decoded position; the others projected on the matched route.
        P0 = len(t)
        f_edge, f_off, f_dist = np.full(P0, -1), np.full(P0, np.nan), np.full(P0, np.nan)
        dec = np.array([fixes[i] for c in use for i in decoded[c][0]])
        f_edge[dec], f_off[dec], f_dist[dec] = pe, pos, dist
        rest = np.flatnonzero(f_edge < 0)
        if len(rest):
            f_edge[rest], f_off[rest], f_dist[rest] = self._nearest_on(xy[rest], route_idx)
        points = pd.DataFrame({"fix": np.arange(P0), "t": t, "x": xy[:, 0], "y": xy[:, 1],
                               "status": pd.array(status.astype(str), dtype="str"),
                               "edge": [ids[e] for e in f_edge], "offset": f_off, "distance": f_dist})
        counts = {k: int((status == k).sum()) for k in FIX_STATUS}
        n_drop = counts["far"] + counts["outlier"] + counts["unbridged"]
        res = MatchResult(trace, [ids[e] for e in route_idx], [ids[e] for e in pe], total / len(pe),
                          float(np.mean(dist)), n_drop, sigma, beta, radius, counts, len(chains), bridged, points)
        res._median_distance = float(np.median(dist))
        tg = np.asarray(tgaps, dtype=float)
        tg = tg[np.isfinite(tg)]
        res._median_transition = float(np.median(tg)) if len(tg) else math.nan
        return res

    @staticmethod
    def _edges_of(chain: tuple, cands: list) -> list[int]:
        kept, states = chain[0], chain[1]
        return [int(cands[i][0][s]) for i, s in zip(kept, states)]

    # ------------------------------------------------------------------ many traces

    def match_all(self, traces: pd.DataFrame, *, progress: bool = False) -> MatchTables:
        """Match every trace of a traces table; every trace ends up in ``routes`` or ``errors``.

        Returns
        -------
        MatchTables
            ``routes``: route table (:mod:`drive_irl.route_table`) with ``id`` (trace), ``edges``, ``depart``
            (first fix's time) and ``score``, ``mean_distance`` [m], ``points`` (fixes given), ``dropped``, the
            fix counts per status (``duplicate``, ``stationary``, ``far``, ``outlier``, ``unbridged``),
            ``bridged``, ``pieces``, ``sigma``, ``beta``, ``radius`` [m]; ``errors``: ``trace``, ``points``, ``reason``;
            ``points``: the per-fix table of every matched trace (``trace`` then the columns of
            :attr:`MatchResult.points`).
        """
        from drive_irl.route_table import coerce_routes

        tr = traces["trace"].astype(str).to_numpy()
        t = traces["t"].to_numpy(dtype=float)
        xy = _xy(traces, self.net)
        invalid = traces.attrs.get("invalid", {}) if isinstance(traces.attrs.get("invalid"), dict) else {}
        order = np.argsort(tr, kind="stable")  # keep each trace's file order: time going back is an error
        tr, t, xy = tr[order], t[order], xy[order]
        starts = np.flatnonzero(np.concatenate([[True], tr[1:] != tr[:-1]])) if len(tr) else np.empty(0, int)
        ends = np.append(starts[1:], len(tr))
        rows, errs, pts = [], [], []
        it: Iterable = zip(starts, ends)
        if progress:
            from tqdm import tqdm

            it = tqdm(list(it), desc="matching", unit="trace")
        for s, e in it:
            name = str(tr[s])
            if name in invalid:
                errs.append({"trace": name, "points": int(e - s), "reason": f"trace {name!r}: {invalid[name]}"})
                continue
            try:
                r = self.match(name, t[s:e], xy[s:e])
            except TraceError as exc:
                errs.append({"trace": name, "points": int(e - s), "reason": str(exc)})
                continue
            row = {"id": name, "edges": " ".join(r.edges), "depart": f"{t[s]:.2f}", "score": r.score,
                   "mean_distance": r.mean_distance, "points": int(e - s), "dropped": r.dropped}
            row.update({k: r.counts[k] for k in _COUNT_COLS})
            row.update({"bridged": r.bridged, "pieces": r.pieces, "sigma": r.sigma, "beta": r.beta, "radius": r.radius})
            rows.append(row)
            pts.append(r.points.assign(trace=name))
        cols = ["id", "edges", "depart", "score", "mean_distance", "points", "dropped", *_COUNT_COLS, "bridged",
                "pieces", "sigma", "beta", "radius"]
        routes = coerce_routes(pd.DataFrame(rows, columns=cols), source="matched routes")
        for c in ("score", "mean_distance", "sigma", "beta", "radius"):
            routes[c] = routes[c].astype(float)
        for c in ("points", "dropped", *_COUNT_COLS, "bridged", "pieces"):
            routes[c] = routes[c].astype("Int64")
        pcols = ["trace", "fix", "t", "x", "y", "status", "edge", "offset", "distance"]
        points = pd.concat(pts, ignore_index=True)[pcols] if pts else pd.DataFrame(columns=pcols)
        if self.net.proj is not None and len(points):
            points["lon"], points["lat"] = self.net.xy_to_lonlat(points["x"].to_numpy(), points["y"].to_numpy())
        return MatchTables(routes, pd.DataFrame(errs, columns=["trace", "points", "reason"]), points)

    def match_many(self, traces: pd.DataFrame, *, progress: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
        """Match every trace of a traces table: ``(routes, errors)`` of :meth:`match_all`."""
        out = self.match_all(traces, progress=progress)
        return out.routes, out.errors


_COUNT_COLS = ("duplicate", "stationary", "far", "outlier", "unbridged", "offroad")


def _xy(traces: pd.DataFrame, net: Network) -> np.ndarray:
    """(P, 2) network x/y of a traces table: its x/y columns, else lon/lat through the network's projection."""
    if {"x", "y"} <= set(traces.columns):
        return np.column_stack([traces["x"].to_numpy(float), traces["y"].to_numpy(float)])
    x, y = net.lonlat_to_xy(traces["lon"].to_numpy(float), traces["lat"].to_numpy(float))
    return np.column_stack([x, y])


# --------------------------------------------------------------------------------------------------- accuracy


def route_accuracy(predicted: dict[str, Sequence[str]], truth: dict[str, Sequence[str]], *,
                   lengths: dict[str, float] | None = None) -> dict[str, float]:
    """Exact-route share and mean edge Jaccard of predicted routes against the true ones.

    Every true route counts: a trace with no prediction (unmatched) scores Jaccard 0, is not exact and has
    route mismatch fraction 1.

    Parameters
    ----------
    lengths : dict, optional
        Edge id -> length [m]; adds ``mismatch``, the mean of Newson & Krumm's route mismatch fraction
        ``(length erroneously added + length erroneously subtracted) / true length`` over edge sets.

    Returns
    -------
    dict
        ``n`` (true routes), ``exact`` (share whose edge sequence is identical), ``jaccard`` (mean of
        ``|A & B| / |A | B|`` over edge sets), ``recall``, ``precision`` (edge-set, micro-averaged),
        ``unmatched`` (count), and with ``lengths`` ``mismatch``.
    """
    n = len(truth)
    if n == 0:
        return {"n": 0, "exact": math.nan, "jaccard": math.nan, "recall": math.nan, "precision": math.nan, "unmatched": 0}
    exact = jac = 0.0
    hit = n_true = n_pred = 0
    unmatched = 0
    mis = 0.0
    L = (lambda s: sum(lengths[e] for e in s)) if lengths is not None else None
    for k, tr in truth.items():
        pr = predicted.get(k)
        A = set(tr)
        n_true += len(A)
        if pr is None:
            unmatched += 1
            mis += 1.0
            continue
        B = set(pr)
        if L is not None:
            mis += (L(B - A) + L(A - B)) / max(L(A), 1e-9)
        n_pred += len(B)
        hit += len(A & B)
        exact += list(pr) == list(tr)
        jac += len(A & B) / max(1, len(A | B))
    out = {"n": n, "exact": exact / n, "jaccard": jac / n, "recall": hit / max(1, n_true),
           "precision": hit / max(1, n_pred), "unmatched": unmatched}
    if lengths is not None:
        out["mismatch"] = mis / n
    return out
