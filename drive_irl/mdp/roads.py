"""A road network as a deterministic MDP -- edges are states, turns are actions, the destination absorbs -- and
the batched numerics of route-choice IRL on it.

Ziebart et al. (2008), "Maximum Entropy Inverse Reinforcement Learning" (AAAI) and Barnes et al. (2023),
"Massively Scalable Inverse Reinforcement Learning in Google Maps" (arXiv:2305.11290, RHIP).

Why not :mod:`drive_irl.mdp.tabular`: that module stores an (S*A, S) transition matrix with a fixed action count
and a dense (S, A, K) feature array, and plans for one reward at a time. A road network has out-degrees from 1 to
~6, hundreds of thousands of states, and one MDP *per destination* (the destination is the absorbing state).
Here a network is a list of turns (``turn_from[t] -> turn_to[t]``, sorted by ``turn_from``) and every backward /
forward pass handles M destinations at once: values are dense (S, M) arrays and each sweep is a gather over the
turns followed by a segment reduction -- the product of the sparse (S, T) incidence matrix with a dense (T, M)
matrix -- instead of a Python loop per trip. :func:`to_tabular` builds the equivalent :class:`TabularMDP` for one
destination on small networks (the tests check both agree).

Index conventions: ``s`` edge (state) index in ``RoadNetwork.edge_ids`` order; ``t`` turn index; ``m`` column
of a destination batch. ``V[s, m]`` is a *cost-to-go* (>= 0; ``inf`` where the destination cannot be reached):
``V_det`` the shortest-path cost, ``V^(k)`` after k soft (log-sum-exp) backups of ``V_det``. A route's cost is
the sum of the costs of its turns; the cost of a turn is that of entering its ``to`` edge plus the turn itself.

RHIP with horizon H: ``V^(0) = V_det`` (Dijkstra, scipy.sparse.csgraph) and ``V^(k)(s) = softmin_t (c_t +
V^(k-1)(to_t))``; the policy is stochastic for the first H steps from the origin -- at step ``i`` it is
``pi_i(t | s) = exp(V^(H-i)(s) - c_t - V^(H-i-1)(to_t))`` -- and follows the shortest path afterwards. H = 0 is
max-margin planning (deterministic), H = None iterates the soft backup to its fixed point: MaxEnt.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.lazy import lazy_module
from drive_irl.specs import FeatureSpec

pd = lazy_module("pandas")
sp = lazy_module("scipy.sparse")
csgraph = lazy_module("scipy.sparse.csgraph")

__all__ = [
    "COST_FLOOR",
    "Backward",
    "RoadNetwork",
    "RouteError",
    "grid_network",
    "rhip_backward",
    "rhip_forward",
    "road_network",
    "road_network_from_tables",
    "shortest_to",
    "soft_backup",
    "to_tabular",
]

#: First search radius of :func:`shortest_to_near`, in median turn costs.
NEAR_START = 30.0

#: Smallest cost of a turn: Dijkstra needs non-negative weights and scipy's csgraph drops exact zeros.
COST_FLOOR = 1e-6


class RouteError(DriveIRLError):
    """A route or trip does not fit the network (unknown edge, gap, unreachable destination)."""


@dataclass
class RoadNetwork:
    """A road network as arrays.

    Attributes
    ----------
    edge_ids : list of str, length S
        Edge (state) ids.
    turn_from, turn_to : numpy.ndarray of int64, shape (T,)
        Turn ``t`` goes from edge ``turn_from[t]`` to edge ``turn_to[t]``; sorted by ``(turn_from, turn_to)``,
        one turn per edge pair.
    features : numpy.ndarray, shape (T, K)
        Cost features of each turn (those of the edge entered, then those of the turn); non-negative.
    feature_specs : list of FeatureSpec
        K names with units.
    n_edge_features : int
        The first ``n_edge_features`` columns are per-edge features (see :meth:`edge_costs`).
    edge_features : numpy.ndarray, shape (S, n_edge_features)
    length : numpy.ndarray, shape (S,)
        Edge length [m].
    free_flow_time : numpy.ndarray, shape (S,)
        Edge length / speed limit [s].
    meta : dict
        Where it came from (net file, vehicle class, road classes, junction types).
    """

    edge_ids: list[str]
    turn_from: np.ndarray
    turn_to: np.ndarray
    features: np.ndarray
    feature_specs: list[FeatureSpec]
    n_edge_features: int
    edge_features: np.ndarray
    length: np.ndarray
    free_flow_time: np.ndarray
    meta: dict[str, Any] = field(default_factory=dict)
    _index: dict[str, int] | None = field(default=None, repr=False)
    _incidence_to: sp.csr_matrix | None = field(default=None, repr=False)
    _incidence_from: sp.csr_matrix | None = field(default=None, repr=False)
    _rev: tuple | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self.turn_from = np.asarray(self.turn_from, dtype=np.int64)
        self.turn_to = np.asarray(self.turn_to, dtype=np.int64)
        S, T = len(self.edge_ids), len(self.turn_from)
        order = np.lexsort((self.turn_to, self.turn_from))
        if not np.array_equal(order, np.arange(T)):
            self.turn_from, self.turn_to = self.turn_from[order], self.turn_to[order]
            self.features = self.features[order]
        self.features = np.ascontiguousarray(self.features, dtype=float)
        if self.features.shape != (T, len(self.feature_specs)):
            raise RouteError(f"features has shape {self.features.shape}, expected (T, K) = ({T}, {len(self.feature_specs)})")
        if (self.features < 0).any():
            t, k = np.argwhere(self.features < 0)[0]
            raise RouteError(f"feature {self.feature_specs[k].name!r} of turn {t} is negative; route cost features must be >= 0")
        keys = self.turn_from * S + self.turn_to
        if T and (np.diff(keys) <= 0).any():
            raise RouteError("two turns join the same pair of edges; merge them into one turn")
        self._keys = keys
        self.out_ptr = np.searchsorted(self.turn_from, np.arange(S + 1)).astype(np.int64)

    # ------------------------------------------------------------------------------------------ basics
    @property
    def n_states(self) -> int:
        return len(self.edge_ids)

    @property
    def n_turns(self) -> int:
        return len(self.turn_from)

    @property
    def feature_names(self) -> list[str]:
        return [f.name for f in self.feature_specs]

    @property
    def index(self) -> dict[str, int]:
        """``{edge id: state index}`` (built lazily: only reading routes needs it)."""
        if self._index is None:
            self._index = {e: i for i, e in enumerate(self.edge_ids)}
        return self._index

    @property
    def incidence_to(self) -> sp.csr_matrix:
        """(S, T) sparse matrix with a 1 at ``(turn_to[t], t)``: ``incidence_to @ X`` sums turn flows into edges."""
        if self._incidence_to is None:
            T = self.n_turns
            self._incidence_to = sp.csr_matrix((np.ones(T), (self.turn_to, np.arange(T))), shape=(self.n_states, T))
        return self._incidence_to

    @property
    def incidence_from(self) -> sp.csr_matrix:
        """(S, T) sparse matrix with a 1 at ``(turn_from[t], t)``: ``incidence_from @ X`` sums over out-turns."""
        if self._incidence_from is None:
            T = self.n_turns
            self._incidence_from = sp.csr_matrix((np.ones(T), np.arange(T), self.out_ptr), shape=(self.n_states, T))
        return self._incidence_from

    def turn_costs(self, weights: np.ndarray) -> np.ndarray:
        """Cost of each turn, ``features @ weights`` floored at :data:`COST_FLOOR`, shape (T,)."""
        return np.maximum(self.features @ np.asarray(weights, dtype=float), COST_FLOOR)

    def edge_costs(self, weights: np.ndarray) -> pd.Series:
        """Learned cost of entering each edge (the per-edge features only; turn costs excluded), indexed by edge id.

        This is what a SUMO edge-weight file can carry (``export.py``); turn costs are in :meth:`turn_costs`.
        """
        w = np.asarray(weights, dtype=float)[: self.n_edge_features]
        return pd.Series(self.edge_features @ w, index=pd.Index(self.edge_ids, name="edge"), name="cost")

    def graph(self, costs: np.ndarray, *, reverse: bool = False) -> sp.csr_matrix:
        """(S, S) CSR matrix of turn costs (``[from, to]``; ``[to, from]`` when ``reverse``) for csgraph.

        The sparsity pattern is fixed, so only the data array is filled per call (O(T), no sorting): a fit
        builds this graph once per destination batch and iteration.
        """
        c = np.maximum(np.asarray(costs, dtype=float), COST_FLOOR)
        S = self.n_states
        if not reverse:
            return sp.csr_matrix((c, self.turn_to, self.out_ptr), shape=(S, S))
        if self._rev is None:
            order = np.lexsort((self.turn_from, self.turn_to))
            ptr = np.searchsorted(self.turn_to[order], np.arange(S + 1))
            self._rev = (order, self.turn_from[order], ptr)
        order, idx, ptr = self._rev
        return sp.csr_matrix((c[order], idx, ptr), shape=(S, S))

    def turn_index(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Turn ids of the edge pairs ``a[i] -> b[i]``; -1 where the network has no such turn."""
        a = np.asarray(a, dtype=np.int64)
        b = np.asarray(b, dtype=np.int64)
        key = a * self.n_states + b
        pos = np.searchsorted(self._keys, key)
        pos = np.minimum(pos, max(self.n_turns - 1, 0))
        ok = self._keys[pos] == key if self.n_turns else np.zeros(len(key), bool)
        return np.where(ok, pos, -1)

    def successor_map(self) -> dict[str, set[str]]:
        """``{edge id: set of edge ids one turn away}`` (for :func:`drive_irl.route_table.validate_routes`)."""
        ids = self.edge_ids
        out: dict[str, set[str]] = {e: set() for e in ids}
        for a, b in zip(self.turn_from.tolist(), self.turn_to.tolist()):
            out[ids[a]].add(ids[b])
        return out

    def encode_route(self, edges: list[str], *, vehicle: str = "?", source: str = "routes") -> tuple[np.ndarray, np.ndarray]:
        """State indices (L,) and turn indices (L-1,) of a route given as edge ids.

        Raises
        ------
        RouteError
            Naming the vehicle and the edge when an edge is not in the network (or not usable by its vehicle
            class), and the vehicle and the edge pair when two consecutive edges are not connected.
        """
        idx = self.index
        try:
            s = np.fromiter((idx[e] for e in edges), dtype=np.int64, count=len(edges))
        except KeyError as exc:
            where = (f"the link table ({self.meta.get('links')})" if self.meta.get("source") == "tables" else
                     f"the network (or not usable by vehicle class {self.meta.get('vclass')!r})")
            raise RouteError(f"{source}: vehicle {vehicle!r}: edge {exc.args[0]!r} is not in {where}") from None
        t = self.turn_index(s[:-1], s[1:])
        if (t < 0).any():
            k = int(np.flatnonzero(t < 0)[0])
            if self.meta.get("source") == "tables":
                raise RouteError(f"{source}: route {vehicle!r} uses the turn {edges[k]!r} -> {edges[k + 1]!r}, "
                                 f"which is not listed in the turn table ({self.meta.get('turns')})")
            raise RouteError(f"{source}: vehicle {vehicle!r}: route has a gap: edge {edges[k]!r} is not connected to edge {edges[k + 1]!r}")
        return s, t


def road_network(
    net: Any,
    *,
    vclass: str | None = "passenger",
    edge_csv: str | os.PathLike | None = None,
    classes: list[str] | None = None,
    junction_types: list[str] | None = None,
) -> RoadNetwork:
    """Build a :class:`RoadNetwork` from a SUMO network (path or sumolib Net).

    Internal edges are skipped; only edges and connections ``vclass`` may use are kept (``None``: all).

    Raises
    ------
    drive_irl.features.roads.NetworkError
        For an unreadable network (file and XML line named) or a bad edge-feature CSV.

    Examples
    --------
    >>> net = road_network("scenarios/routes/grid.net.xml")  # doctest: +SKIP
    >>> net.n_states, net.n_turns, net.feature_names[:3]  # doctest: +SKIP
    """
    from drive_irl.features.roads import add_edge_columns, edge_table, read_net, turn_table

    source = str(net) if isinstance(net, (str, Path)) else None
    if source is not None:
        net = read_net(source)
    edges = edge_table(net, vclass=vclass)
    if edge_csv is not None:
        edges = add_edge_columns(edges, edge_csv)
    turns = turn_table(net, edges, vclass=vclass)
    return _from_tables(edges, turns, classes=classes, junction_types=junction_types,
                        meta={"net": source, "vclass": vclass, "edge_csv": None if edge_csv is None else str(edge_csv)})


def _from_tables(edges: pd.DataFrame, turns: pd.DataFrame, *, classes, junction_types, meta) -> RoadNetwork:
    """The SUMO front door: SUMO-style edge / turn tables -> road-class cost features -> :func:`_build`."""
    from drive_irl.features.roads import cost_features, road_class

    if classes is None:
        classes = sorted(set(road_class(edges)))
    if junction_types is None:
        junction_types = sorted(set(turns["junction_type"]) - {"priority", "traffic_light", "dead_end", ""})
    cf = cost_features(edges, turns, classes=classes, junction_types=junction_types)
    meta = dict(meta, classes=list(classes), junction_types=list(junction_types),
                user_columns=list(edges.attrs.get("user_columns", [])))
    return _build(edges["id"].tolist(), turns["from"], turns["to"], cf, edges["length"].to_numpy(float),
                  edges["free_flow_time"].to_numpy(float), meta)


def _build(edge_ids: list[str], turn_from: Any, turn_to: Any, cf: Any, length: np.ndarray,
           free_flow_time: np.ndarray, meta: dict[str, Any]) -> RoadNetwork:
    """The one builder behind both front doors: ids and turn lists (edge ids) + cost features -> arrays."""
    idx = pd.Index(edge_ids)
    tf = idx.get_indexer(pd.Index(turn_from))
    tt = idx.get_indexer(pd.Index(turn_to))
    return RoadNetwork(
        edge_ids=list(edge_ids),
        turn_from=tf,
        turn_to=tt,
        features=cf.on_turns(tt),
        feature_specs=cf.specs,
        n_edge_features=len(cf.edge_specs),
        edge_features=cf.edge_values,
        length=np.asarray(length, dtype=float),
        free_flow_time=np.asarray(free_flow_time, dtype=float),
        meta=meta,
    )


def road_network_from_tables(
    links: str | os.PathLike | pd.DataFrame,
    turns: str | os.PathLike | pd.DataFrame | None = None,
    nodes: str | os.PathLike | pd.DataFrame | None = None,
    *,
    features: list[str] | None = None,
) -> RoadNetwork:
    """Build a :class:`RoadNetwork` from link, turn and node tables (CSV, Parquet or DataFrames).

    The table front door to the builder the SUMO reader uses (:func:`road_network`). Table formats, units in
    headers (``travel_time[min]``) and the default features are described in :mod:`drive_irl.features.road_tables`.
    ``net.meta["feature_sources"]`` records each feature's name, table, column and unit (the fit copies it into
    the reward JSON); ``net.meta["geometry"]`` holds the (S, 2, 2) link end points [m] when ``nodes`` are given.

    Parameters
    ----------
    links : path or DataFrame
        ``id`` and attributes of each directed link.
    turns : path or DataFrame, optional
        ``from``, ``to`` link ids of each allowed turn and its attributes; default: every pair of links that
        meet at a node.
    nodes : path or DataFrame, optional
        ``id``, ``x``, ``y`` [m] (or ``lon``, ``lat``).
    features : list of str, optional
        Cost features (column names); default every numeric column but ``speed``.

    Raises
    ------
    drive_irl.features.road_tables.NetworkTableError
        For an unknown link in a turn, duplicate ids, negative or non-finite attributes (table, row, column).

    Examples
    --------
    >>> import pandas as pd
    >>> links = pd.DataFrame({"id": ["a", "b", "c"], "length": [100.0, 250.0, 80.0], "travel_time[s]": [9, 20, 8]})
    >>> turns = pd.DataFrame({"from": ["a", "a"], "to": ["b", "c"], "left": [0.0, 1.0]})
    >>> net = road_network_from_tables(links, turns)
    >>> net.feature_names, net.n_states, net.n_turns
    (['length', 'travel_time', 'link_constant', 'left'], 3, 2)
    """
    from drive_irl.features.road_tables import road_tables

    rt = road_tables(links, turns, nodes, features=features)
    meta = dict(rt.meta, net=None, source="tables", vclass=None, feature_sources=rt.sources,
                features=[s["name"] for s in rt.sources])
    if rt.geometry is not None:
        meta["geometry"] = rt.geometry
    return _build(rt.link_ids, rt.turn_from, rt.turn_to, rt.features, rt.length, rt.free_flow_time, meta)


def grid_network(n: int, *, block: float = 100.0, seed: int = 0) -> RoadNetwork:
    """A synthetic n x n grid city without SUMO (for benchmarks at 1M edges, where sumolib's objects don't fit).

    ``4 n (n - 1)`` directed edges; turns straight / left / right at every junction (no U-turns); every 5th street is a primary road (2 lanes, 19.4 m/s), every 10th a trunk (3 lanes, 25 m/s), the
    rest residential (1 lane, 8.3 m/s) or tertiary; junctions of two major roads have traffic lights. The same
    feature names as a SUMO network of these classes.
    """
    rng = np.random.default_rng(seed)
    # node (i, j) = i * n + j; edges in 4 directions
    ii, jj = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    dirs = [(0, 1), (1, 0), (0, -1), (-1, 0)]
    eu, ev, ed = [], [], []
    for k, (di, dj) in enumerate(dirs):
        ok = (ii + di >= 0) & (ii + di < n) & (jj + dj >= 0) & (jj + dj < n)
        eu.append((ii * n + jj)[ok])
        ev.append(((ii + di) * n + (jj + dj))[ok])
        ed.append(np.full(ok.sum(), k))
    eu, ev, ed = np.concatenate(eu), np.concatenate(ev), np.concatenate(ed)
    E = len(eu)
    # street index: horizontal edges (dir 0/2) lie on row i, vertical (1/3) on column j
    street = np.where(ed % 2 == 0, eu // n, eu % n)
    cls = np.where(street % 10 == 5, "trunk", np.where(street % 5 == 0, "primary",
                   np.where(rng.random(E) < 0.3, "tertiary", "residential")))
    speed = pd.Series(cls).map({"trunk": 25.0, "primary": 19.44, "tertiary": 13.89, "residential": 8.33}).to_numpy()
    lanes = pd.Series(cls).map({"trunk": 3, "primary": 2, "tertiary": 1, "residential": 1}).to_numpy()
    length = block * (1.0 + 0.2 * rng.random(E))
    major_node = np.zeros(n * n, bool)
    rows_major = (np.arange(n) % 5 == 0)
    major_node[(rows_major[:, None] & rows_major[None, :]).ravel()] = True
    ids = np.char.add(np.char.add(np.char.add("e", eu.astype(str)), "_"), ev.astype(str))
    edges = pd.DataFrame({
        "id": ids, "length": length, "speed": speed, "free_flow_time": length / speed, "lanes": lanes,
        "priority": np.where(cls == "trunk", 5, np.where(cls == "primary", 4, 1)), "type": cls,
        "tls_end": major_node[ev],
    })
    # turns: edge a = (u -> v), edge b = (v -> w); sort edges by start node to join on v
    order = np.argsort(eu, kind="stable")
    starts = np.searchsorted(eu[order], np.arange(n * n + 1))
    cnt = starts[ev + 1] - starts[ev]
    a = np.repeat(np.arange(E), cnt)
    b = order[_ranges(starts[ev], cnt)]
    rel = (ed[b] - ed[a]) % 4  # 0 straight, 1 right (clockwise in (i, j) with j east, i south), 2 u-turn, 3 left
    deg_out = cnt[a]
    keep = (rel != 2) | (deg_out == 1)
    a, b, rel = a[keep], b[keep], rel[keep]
    direction = np.array(["straight", "right", "uturn", "left"])[rel]
    minor = (edges["priority"].to_numpy()[a] < edges["priority"].to_numpy()[b]) & ~major_node[ev[a]]
    jtype = np.where(major_node[ev[a]], "traffic_light", "priority")
    turns = pd.DataFrame({"from": ids[a], "to": ids[b], "direction": direction, "minor": minor, "junction_type": jtype})
    return _from_tables(edges, turns, classes=["primary", "residential", "tertiary", "trunk"], junction_types=[],
                        meta={"net": f"grid_network({n}, seed={seed})", "vclass": None})


def _ranges(starts: np.ndarray, counts: np.ndarray) -> np.ndarray:
    """Concatenation of ``arange(s, s + c)`` for each pair, vectorised."""
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=np.int64)
    off = np.repeat(starts - np.concatenate([[0], np.cumsum(counts)[:-1]]), counts)
    return np.arange(total) + off


def to_tabular(net: RoadNetwork, costs: np.ndarray, destination: int, *, origin: int | None = None,
               discount: float = 1.0 - 1e-12):
    """The equivalent :class:`drive_irl.mdp.tabular.TabularMDP` for one destination (small networks only).

    Actions are the out-turns of each edge in ``turn`` order (A = the largest out-degree, the rest masked); the
    reward is ``-cost``; the destination is ``terminal``. Dead-end edges get a self-loop with a large cost.
    Returns ``(mdp, reward[s, a], turn_of[s, a])`` with ``turn_of = -1`` for masked actions.
    """
    from drive_irl.mdp.tabular import TabularMDP

    S = net.n_states
    deg = np.diff(net.out_ptr)
    A = max(int(deg.max()), 1)
    turn_of = -np.ones((S, A), dtype=np.int64)
    slot = np.arange(net.n_turns) - net.out_ptr[net.turn_from]
    turn_of[net.turn_from, slot] = np.arange(net.n_turns)
    mask = turn_of >= 0
    r = np.full((S, A), -1e6)
    r[mask] = -np.asarray(costs, dtype=float)[turn_of[mask]]
    nxt = np.where(mask, net.turn_to[np.maximum(turn_of, 0)], np.arange(S)[:, None])
    dead = ~mask.any(axis=1)
    mask[dead, 0] = True
    rows = (np.arange(S)[:, None] * A + np.arange(A)[None, :]).ravel()
    P = sp.csr_matrix((np.ones(S * A), (rows, nxt.ravel())), shape=(S * A, S))
    p0 = np.zeros(S)
    p0[destination if origin is None else origin] = 1.0
    term = np.zeros(S, bool)
    term[destination] = True
    mdp = TabularMDP(P, A, np.zeros((S, A, 1)), p0, ["none"], discount=discount, terminal=term, action_mask=mask,
                     state_names=list(net.edge_ids))
    return mdp, r, turn_of


# ---------------------------------------------------------------------------------------------- numerics


class Backward:
    """Result of :func:`rhip_backward` for a batch of M destinations.

    Attributes
    ----------
    V_det : numpy.ndarray, shape (S, M)
        Shortest-path cost-to-go (0 at the destination, inf where it cannot be reached).
    succ : numpy.ndarray of int64, shape (S, M)
        Next edge on the shortest path from ``s`` to destination ``m`` (-1 at the destination or unreachable).
    dests : numpy.ndarray, shape (M,)
    stationary : bool
        MaxEnt converged: one soft value ``V^(inf)`` for every step.
    iterations : int
        Soft backups done (H for RHIP).
    converged : bool

    Use :meth:`value` to read ``V^(k)``: with ``origins`` given to :func:`rhip_backward` and a finite H, ``V^(k)``
    is only computed on the edges within ``H - k`` turns of an origin (all the forward pass can reach), and
    elsewhere :meth:`value` returns ``V_det``.
    """

    def __init__(self, V_det, succ, dests, *, stationary, iterations, converged, full=None, local=None):
        self.V_det = V_det
        self.succ = succ
        self.dests = dests
        self.stationary = stationary
        self.iterations = iterations
        self.converged = converged
        self._full = full  # list [V^(1), ..., V^(H)] of (S, M) arrays, or [V^(inf)] when stationary
        self._local = local  # list [(rows, vals)] for k = 1..H

    @property
    def top(self) -> int:
        """The ``k`` of the policy's first step: H, or 1 for a stationary MaxEnt policy."""
        return 1 if self.stationary else self.iterations

    def value(self, k: int, rows: np.ndarray | slice = slice(None)) -> np.ndarray:
        """``V^(k)[rows]`` as (len(rows), M) (k = 0 is ``V_det``; for a stationary result any k >= 1 is V^(inf))."""
        if k <= 0:
            return self.V_det[rows]
        if self.stationary:
            return self._full[-1][rows]
        if self._full is not None:
            return self._full[k - 1][rows]
        r, vals = self._local[k - 1]
        out = self.V_det[rows].copy()
        rows = np.arange(self.V_det.shape[0])[rows] if isinstance(rows, slice) else np.asarray(rows)
        if len(r):
            pos = np.minimum(np.searchsorted(r, rows), len(r) - 1)
            hit = r[pos] == rows
            out[hit] = vals[pos[hit]]
        return out

    @property
    def V_soft(self) -> np.ndarray:
        """The full (S, M) ``V^(H)`` (not available for a local result)."""
        if self._full is None and self.iterations > 0:
            raise RouteError("this backward pass was computed near its origins only; use value(k, rows)")
        return self.value(self.top)

    def soft_at(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """``V^(H)[rows[i], cols[i]]``, shape (N,) -- the soft cost-to-go of each trip's origin."""
        return self.value(self.top, rows)[np.arange(len(rows)), cols]


def shortest_to(net: RoadNetwork, costs: np.ndarray, dests: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Shortest-path cost-to-go to each destination and the next edge on that path.

    Dijkstra (scipy.sparse.csgraph) on the reversed graph from every destination.

    Returns
    -------
    V_det : numpy.ndarray, shape (S, M)
        Cost from edge s to destination m (0 at m, inf where m is unreachable).
    succ : numpy.ndarray of int64, shape (S, M)
        Next edge from s towards m; -1 at m and where unreachable.
    """
    dests = np.asarray(dests, dtype=np.int64)
    G = net.graph(costs, reverse=True)
    dist, pred = csgraph.dijkstra(G, directed=True, indices=dests, return_predecessors=True)
    pred = pred.astype(np.int64)
    pred[pred < 0] = -1
    return np.ascontiguousarray(dist.T), np.ascontiguousarray(pred.T)


def shortest_to_near(net: RoadNetwork, costs: np.ndarray, dests: np.ndarray, need: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """:func:`shortest_to`, but each destination's search stops once the edges ``need[m]`` are settled.

    The search radius starts at 30 median turn costs and grows 4x until every edge of ``need[m]`` has a finite
    cost (or the search is unlimited). Dijkstra settles edges in cost order, so every edge on the shortest path
    from a needed edge to the destination is settled too, with its true cost and successor. Elsewhere the cost
    is inf: on a large network RHIP needs only the neighbourhood of its origins and their paths.
    """
    dests = np.asarray(dests, dtype=np.int64)
    S, M = net.n_states, len(dests)
    G = net.graph(costs, reverse=True)
    V = np.full((S, M), np.inf)
    succ = np.full((S, M), -1, dtype=np.int64)
    step = NEAR_START * float(np.median(costs)) if len(costs) else 1.0
    for m, dst in enumerate(dests.tolist()):
        limit = step
        while True:
            dist, pred = csgraph.dijkstra(G, directed=True, indices=[dst], return_predecessors=True, limit=limit)
            if np.isfinite(dist[0, need[m]]).all() or not np.isfinite(limit):
                break
            limit = limit * 4.0 if limit < 1e12 else np.inf
        V[:, m] = dist[0]
        p = pred[0].astype(np.int64)
        p[p < 0] = -1
        succ[:, m] = p
    return V, succ


def soft_backup(net: RoadNetwork, costs: np.ndarray, V: np.ndarray, dests: np.ndarray) -> np.ndarray:
    """One soft Bellman backup ``V'(s) = -log sum_t exp(-(c_t + V(to_t)))`` with ``V'(dest) = 0``; (S, M) -> (S, M).

    The sum over each edge's out-turns is the sparse (S, T) out-incidence matrix times the dense (T, M) matrix
    of ``exp(V(s) - c_t - V(to_t))``: shifting by the previous value ``V(s)`` keeps the exponents small (the
    smallest is at most log(out-degree) because ``V`` is itself a softmin of larger terms), so nothing overflows.
    """
    shift = np.where(np.isfinite(V), V, 0.0)
    Q = costs[:, None] + V[net.turn_to]
    with np.errstate(over="ignore", invalid="ignore"):
        ex = np.exp(shift[net.turn_from] - Q)
    ex[np.isnan(ex)] = 0.0
    tot = net.incidence_from @ ex
    with np.errstate(divide="ignore"):
        Vn = shift - np.log(tot)
    Vn[dests, np.arange(len(dests))] = 0.0
    return Vn


def _out_turns(net: RoadNetwork, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Turn ids leaving ``rows`` (concatenated in row order) and the segment start of each row (rows with turns only)."""
    deg = net.out_ptr[rows + 1] - net.out_ptr[rows]
    turns = _ranges(net.out_ptr[rows], deg)
    return turns, deg


def _balls(net: RoadNetwork, origins: np.ndarray, H: int) -> list[np.ndarray]:
    """``B[j]``: sorted edges reachable from ``origins`` in at most j turns, j = 0..H."""
    B = [np.unique(origins)]
    for _ in range(H):
        turns, _ = _out_turns(net, B[-1])
        B.append(np.union1d(B[-1], net.turn_to[turns]))
    return B


def rhip_backward(
    net: RoadNetwork,
    costs: np.ndarray,
    dests: np.ndarray,
    *,
    horizon: int | None,
    origins: np.ndarray | None = None,
    origin_cols: np.ndarray | None = None,
    tol: float = 1e-6,
    max_iter: int = 500,
    near_threshold: int = 20_000,
) -> Backward:
    """Backward pass of RHIP (MaxEnt for ``horizon=None``, max-margin planning for ``horizon=0``).

    Parameters
    ----------
    costs : numpy.ndarray, shape (T,)
        Turn costs (>= :data:`COST_FLOOR`).
    dests : numpy.ndarray of int, shape (M,)
        Destination edges, one per column.
    horizon : int or None
        H soft backups from ``V_det``; None: to convergence (sup change < ``tol``), then the policy is stationary
        (MaxEnt). When the path distribution has no finite partition function (costs too low for the network's
        cycles) the values keep falling; after ``max_iter`` sweeps the result is RHIP with ``H = max_iter`` and
        ``converged`` is False.
    origins : numpy.ndarray of int, optional
        With a finite H: compute ``V^(k)`` only on edges within ``H - k`` turns of these origins (Barnes et al.'s
        point: the soft part of RHIP is local, the rest is Dijkstra), so the cost is one Dijkstra per
        destination plus O(|ball| * H).
    origin_cols : numpy.ndarray of int, optional
        The destination column of each origin. On networks with more than ``near_threshold`` edges each
        destination's Dijkstra then stops once its own origins' H-ball is settled (:func:`shortest_to_near`);
        ``V_det`` is inf beyond that radius.
    """
    dests = np.asarray(dests, dtype=np.int64)
    M = len(dests)
    cols = np.arange(M)
    costs = np.maximum(np.asarray(costs, dtype=float), COST_FLOOR)
    if horizon is not None and origins is not None and origin_cols is not None and net.n_states > near_threshold:
        origins = np.asarray(origins, dtype=np.int64)
        oc = np.asarray(origin_cols, dtype=np.int64)
        need = [_balls(net, origins[oc == m], int(horizon))[-1] for m in range(M)]
        V0, succ = shortest_to_near(net, costs, dests, need)
    else:
        V0, succ = shortest_to(net, costs, dests)
    if horizon is not None and origins is not None:
        H = int(horizon)
        B = _balls(net, np.asarray(origins, dtype=np.int64), H)
        back = Backward(V0, succ, dests, stationary=False, iterations=H, converged=True, local=[])
        for k in range(1, H + 1):
            rows = B[H - k]
            turns, deg = _out_turns(net, rows)
            has = deg > 0
            prev_rows = back.value(k - 1, rows)
            shift = np.where(np.isfinite(prev_rows), prev_rows, 0.0)
            Q = costs[turns, None] + back.value(k - 1, net.turn_to[turns])
            with np.errstate(over="ignore", invalid="ignore"):
                ex = np.exp(np.repeat(shift, deg, axis=0) - Q)
            ex[np.isnan(ex)] = 0.0
            vals = np.full((len(rows), M), np.inf)
            if has.any():
                st = np.concatenate([[0], np.cumsum(deg)[:-1]])[has]
                tot = np.add.reduceat(ex, st, axis=0)
                with np.errstate(divide="ignore"):
                    vals[has] = shift[has] - np.log(tot)
            pos = np.searchsorted(rows, dests)
            hit = (pos < len(rows)) & (rows[np.minimum(pos, len(rows) - 1)] == dests)
            vals[pos[hit], cols[hit]] = 0.0
            back._local.append((rows, vals))
        return back
    if horizon is not None:
        Vs = []
        V = V0
        for _ in range(int(horizon)):
            V = soft_backup(net, costs, V, dests)
            Vs.append(V)
        return Backward(V0, succ, dests, stationary=False, iterations=int(horizon), converged=True, full=Vs)
    # Keep every sweep until convergence: if the soft values do not converge (no finite partition function) the
    # sweeps done are a finite horizon and the forward pass needs each of them.
    Vs = []
    V = V0
    fin = np.isfinite(V0)
    for it in range(1, max_iter + 1):
        Vn = soft_backup(net, costs, V, dests)
        delta = np.max(np.abs(Vn[fin] - V[fin])) if fin.any() else 0.0
        Vs.append(Vn)
        V = Vn
        if delta < tol:
            return Backward(V0, succ, dests, stationary=True, iterations=it, converged=True, full=[Vn])
    return Backward(V0, succ, dests, stationary=False, iterations=max_iter, converged=False, full=Vs)


def rhip_forward(
    net: RoadNetwork,
    costs: np.ndarray,
    back: Backward,
    p0: np.ndarray,
    *,
    tol: float = 1e-9,
    max_iter: int = 2000,
    per_destination: bool = False,
) -> np.ndarray:
    """Forward pass: expected number of times each turn is taken, from start distributions ``p0``.

    Parameters
    ----------
    back : Backward
        From :func:`rhip_backward` with the same ``costs``.
    p0 : numpy.ndarray, shape (S, M)
        ``p0[s, m]`` = number (or probability) of trips from edge s to destination ``back.dests[m]``.
    per_destination : bool
        Return (T, M) instead of the sum over destinations (T,).

    Returns
    -------
    numpy.ndarray, shape (T,) or (T, M)
        ``D[t]``: expected visits of turn t, summed over the trips of ``p0``. For each trip, the first H steps
        follow the soft policy, the rest the shortest path (all steps soft for MaxEnt, until the mass left
        is below ``tol`` or after ``max_iter`` steps, then the shortest path).

    Notes
    -----
    The mass is kept on the edges that have any (``rows``, ``d[rows]``): the soft steps touch only the turns
    leaving them, so RHIP's forward pass costs O(|ball| * H), not O(T * H). Moving the mass along the turns is
    a sparse (rows', turns) x dense (turns, M) product.
    """
    M = len(back.dests)
    cols = np.arange(M)
    p0 = np.asarray(p0, dtype=float)
    rows = np.flatnonzero(p0.any(axis=1))
    d = p0[rows].copy()
    T = net.n_turns
    D = np.zeros((T, M)) if per_destination else np.zeros(T)

    def absorb(rows: np.ndarray, d: np.ndarray) -> None:  # a trip at its destination takes no more turns
        if len(rows) == 0:
            return
        pos = np.minimum(np.searchsorted(rows, back.dests), len(rows) - 1)
        hit = rows[pos] == back.dests
        d[pos[hit], cols[hit]] = 0.0

    absorb(rows, d)
    n_soft = max_iter if back.stationary else back.iterations
    total0 = d.sum()
    for i in range(n_soft):
        if len(rows) == 0:
            break
        k = back.top if back.stationary else back.iterations - i
        turns, deg = _out_turns(net, rows)
        to = net.turn_to[turns]
        with np.errstate(invalid="ignore", over="ignore"):
            logpi = np.repeat(back.value(k, rows), deg, axis=0) - costs[turns, None] - back.value(k - 1 if not back.stationary else k, to)
            x = np.repeat(d, deg, axis=0) * np.exp(np.where(np.isfinite(logpi), logpi, -np.inf))
        x[~np.isfinite(x)] = 0.0
        if per_destination:
            D[turns] += x
        else:
            D[turns] += x.sum(axis=1)
        rows, inv = np.unique(to, return_inverse=True)
        move = sp.csr_matrix((np.ones(len(to)), (inv, np.arange(len(to)))), shape=(len(rows), len(to)))
        d = np.asarray(move @ x)
        absorb(rows, d)
        keep = d.any(axis=1)
        rows, d = rows[keep], d[keep]
        if back.stationary and d.sum() <= tol * max(total0, 1.0):
            rows, d = rows[:0], d[:0]
            break
    _deterministic_tail(net, back, rows, d, D, per_destination)
    return D


def _deterministic_tail(net: RoadNetwork, back: Backward, rows: np.ndarray, d: np.ndarray, D: np.ndarray,
                        per_destination: bool) -> None:
    """Add the visits of mass ``d[i, m]`` at edge ``rows[i]`` following the shortest path to its destination.

    Walkers at the same (edge, destination) merge every step, so the work is the number of distinct
    (edge, destination) pairs on the shortest-path trees, not the number of trips.
    """
    M = d.shape[1] if d.ndim == 2 else len(back.dests)
    i, m = np.nonzero(d > 0)
    s = rows[i]
    mass = d[i, m]
    T = net.n_turns
    ts, ms, ws = [], [], []  # visits collected per step, added to D once at the end (D may have millions of rows)
    for _ in range(net.n_states + 1):
        live = s != back.dests[m]
        s, m, mass = s[live], m[live], mass[live]
        if len(s) == 0:
            break
        nxt = back.succ[s, m]
        ok = nxt >= 0  # unreachable mass (cannot happen for reachable trips) is dropped
        s, m, mass, nxt = s[ok], m[ok], mass[ok], nxt[ok]
        ts.append(net.turn_index(s, nxt))
        ms.append(m)
        ws.append(mass)
        if len(s) > 64:  # merge walkers that meet on the same (edge, destination)
            key = nxt * M + m
            uk, inv = np.unique(key, return_inverse=True)
            mass = np.bincount(inv, weights=mass)
            s, m = uk // M, uk % M
        else:
            s = nxt
    else:
        raise RouteError("shortest-path successors form a cycle (costs below the floor?)")
    if ts:
        t, mm, wt = np.concatenate(ts), np.concatenate(ms), np.concatenate(ws)
        if per_destination:
            np.add.at(D, (t, mm), wt)
        else:
            D += np.bincount(t, weights=wt, minlength=T)
