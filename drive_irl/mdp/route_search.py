"""Exact least-cost routes on a road network's turn graph: Dijkstra, and goal-directed A* with landmarks (ALT).

Both searches run in C (``scipy.sparse.csgraph.dijkstra``); this module only prepares arrays for it. A priority
queue in Python is slower per trip than csgraph's full Dijkstra on networks of a few thousand edges, so the one
hand-written heap here (:mod:`heapq`) serves only small jobs, where importing scipy.sparse would cost more than
the whole search (``HEAP_MAX_WORK``). A* is Dijkstra on *reduced* costs ``c'(u, v) = c(u, v) - h(u) + h(v)`` for a
consistent lower bound ``h`` of the cost to the destination (Goldberg & Harrelson 2005, "Computing the Shortest
Path: A* Search Meets Graph Theory", SODA). ``h`` comes from landmarks and the triangle inequality (ALT):

    h(v) = max_L max(d(L, goal) - d(L, v), d(v, L) - d(goal, L)),

exact for any non-negative learned costs (no geometry, no assumption about costs per metre). One csgraph call per
destination on the reweighted graph, with ``limit`` set to the landmarks' upper bound on the reduced distance to
the goal (``min_L d(o, L) + d(L, goal) - h(o)``), settles only the nodes whose A* key ``g + h`` is below that
bound instead of the whole network, and is exact: every node of every least-cost route has a reduced distance
below the limit.

Ties: grids have many equally short routes, and which one a search returns depends on the order it settles
nodes. Both searches here return the same, canonical route instead: walking back from the goal, the predecessor
with the smallest index among those on a least-cost route (equal within a tolerance far below
:data:`~drive_irl.mdp.roads.COST_FLOOR`). So A* and Dijkstra give identical routes (tested), not merely equally
short ones.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

import numpy as np

from drive_irl.lazy import lazy_module
from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork

csgraph = lazy_module("scipy.sparse.csgraph")
sparse = lazy_module("scipy.sparse")

__all__ = ["SEARCHES", "Landmarks", "astar_routes", "dijkstra_routes", "least_cost_routes", "pick_search"]

#: The searches :func:`least_cost_routes` accepts.
SEARCHES = ("auto", "astar", "dijkstra")

#: ``search="auto"`` uses A* from this many edges on. Measured (``bench/bench_routes_predict.py --part search``):
#: A* settles 2.7x fewer nodes than Dijkstra on a 19,320-edge grid, but reweighting the graph for each destination
#: (O(S + T) numpy work) costs as much as the search it saves: A* took 1.02x Dijkstra's time there and 2.1-2.2x on
#: 3,480 edges, so "auto" stays with Dijkstra on every size.
ASTAR_MIN_EDGES: int | None = None

#: Dijkstra runs on :mod:`heapq` when (distinct origins) x (edges + turns) is at most this: about 0.2 s of Python,
#: less than what importing scipy.sparse.csgraph costs (``drive-irl routes predict`` on the 224-edge shipped grid).
HEAP_MAX_WORK = 300_000

#: Above this many edges Dijkstra searches one origin at a time with a growing radius (``limit``).
RADIUS_MIN_EDGES = 20000

# Two route costs closer than this (relative, capped far below the cost floor) count as equal when the canonical
# predecessor is chosen: summing the same costs in another order differs by a few ulps, never by a turn's cost.
_REL_TOL = 1e-9
_ABS_TOL = 0.25 * COST_FLOOR


@dataclass
class _InAdjacency:
    """Predecessors of each node, padded: ``node[v, j]`` (ascending, ``S`` = none) and ``cost[v, j]``, (S, J)."""

    node: np.ndarray
    cost: np.ndarray


def _in_adjacency(net: RoadNetwork, costs: np.ndarray) -> _InAdjacency:
    S = net.n_states
    order = np.lexsort((net.turn_from, net.turn_to))  # by node entered, then predecessor ascending
    to = net.turn_to[order]
    ptr = np.searchsorted(to, np.arange(S + 1))
    deg = np.diff(ptr)
    J = max(int(deg.max()) if S else 0, 1)
    node = np.full((S + 1, J), S, dtype=np.int64)  # row S: the padding column's own row, never read
    cost = np.full((S + 1, J), np.inf)
    col = np.arange(len(order)) - np.repeat(ptr[:-1], deg)
    node[to, col] = net.turn_from[order]
    cost[to, col] = costs[order]
    return _InAdjacency(node, cost)


def _canonical_paths(adj: _InAdjacency, dist: np.ndarray, origins: np.ndarray, goals: np.ndarray) -> list[np.ndarray]:
    """Canonical least-cost routes from ``dist`` (n, S+1): ``dist[i]`` the costs from ``origins[i]``, last column inf.

    Vectorised over the n trips: one numpy step per edge of the longest route.
    """
    n = len(origins)
    rows = np.arange(n)
    cur = goals.copy()
    steps = [cur.copy()]
    length = np.ones(n, dtype=np.int64)
    active = np.flatnonzero(cur != origins)
    limit = dist.shape[1]
    while len(active) and len(steps) <= limit:
        v = cur[active]
        cand = adj.node[v]                                      # (m, J) predecessors of each current node
        dv = dist[active, v]
        gap = dist[active[:, None], cand] + adj.cost[v] - dv[:, None]  # >= 0; 0 on a least-cost route
        tol = np.minimum(_REL_TOL * np.maximum(np.abs(dv), 1.0), _ABS_TOL)
        ok = gap <= tol[:, None]
        # the smallest-index predecessor on a least-cost route; argmin of the gap if rounding hid every one
        j = np.where(ok.any(axis=1), ok.argmax(axis=1), np.argmin(gap, axis=1))
        cur[active] = cand[np.arange(len(active)), j]
        length[active] += 1
        step = np.full(n, -1, dtype=np.int64)
        step[active] = cur[active]
        steps.append(step)
        active = active[cur[active] != origins[active]]
    M = np.stack(steps)  # (steps, n), goal first
    return [M[length[i] - 1::-1, i].copy() for i in rows]


def _csr(net: RoadNetwork, data: np.ndarray) -> sparse.csr_matrix:
    # int32 indices: csgraph converts int64 ones on every call, a copy of the whole pattern per search
    S = net.n_states
    return sparse.csr_matrix((data, net.turn_to.astype(np.int32), net.out_ptr.astype(np.int32)), shape=(S, S))


def _heap_distances(ptr: list[int], to: list[int], cost: list[float], root: int, S: int) -> list[float]:
    """Dijkstra from ``root`` over plain lists with :mod:`heapq`: the same distances as csgraph's."""
    inf = float("inf")
    dist = [inf] * (S + 1)
    dist[root] = 0.0
    done = [False] * S
    heap = [(0.0, root)]
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        du, u = pop(heap)
        if done[u]:
            continue
        done[u] = True
        for t in range(ptr[u], ptr[u + 1]):
            v = to[t]
            nd = du + cost[t]
            if nd < dist[v]:
                dist[v] = nd
                push(heap, (nd, v))
    return dist


def _floored(costs: np.ndarray) -> np.ndarray:
    """Edge costs as float, floored at :data:`COST_FLOOR` (Dijkstra needs positive weights)."""
    return np.maximum(np.asarray(costs, dtype=float), COST_FLOOR)


def _search_inputs(costs: np.ndarray, origins: np.ndarray, dests: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The searches' common inputs: floored costs and int64 origin / destination edge indices."""
    return _floored(costs), np.asarray(origins, dtype=np.int64), np.asarray(dests, dtype=np.int64)


def dijkstra_routes(net: RoadNetwork, costs: np.ndarray, origins: np.ndarray, dests: np.ndarray, *,
                    block: int = 256) -> list[np.ndarray | None]:
    """Canonical least-cost route of each trip by Dijkstra from every distinct origin (the reference search).

    ``block`` origins are searched together (``8 * block * S`` bytes of distances). On networks over
    :data:`RADIUS_MIN_EDGES` edges each origin is searched alone, to a radius that grows 4x until all its trips'
    destinations are reached: most trips need a small part of the tree.
    """
    c, origins, dests = _search_inputs(costs, origins, dests)
    out: list[np.ndarray | None] = [None] * len(origins)
    if not len(origins):
        return out
    adj = _in_adjacency(net, c)
    roots, inv = np.unique(origins, return_inverse=True)
    S = net.n_states
    if len(roots) * (S + net.n_turns) <= HEAP_MAX_WORK:
        # a small job: Python's heap costs less than importing scipy.sparse (a third of a second on an idle core)
        ptr, to, cl = net.out_ptr.tolist(), net.turn_to.tolist(), c.tolist()
        dist = np.array([_heap_distances(ptr, to, cl, int(r), S) for r in roots])
        _fill(out, np.arange(len(origins)), adj, dist[inv], origins, dests)
        return out
    G = _csr(net, c)
    large = S > RADIUS_MIN_EDGES
    step = 30.0 * float(np.median(c))
    size = 1 if large else block
    for b0 in range(0, len(roots), size):
        rb = roots[b0:b0 + size]
        sel = np.flatnonzero((inv >= b0) & (inv < b0 + len(rb)))
        dist = np.full((len(rb), S + 1), np.inf)
        if large:
            limit = step
            while True:
                dist[:, :S] = csgraph.dijkstra(G, directed=True, indices=rb, limit=limit)
                if np.isfinite(dist[0, dests[sel]]).all() or not np.isfinite(limit):
                    break
                limit = limit * 4.0 if limit < 1e12 else np.inf
        else:
            dist[:, :S] = csgraph.dijkstra(G, directed=True, indices=rb)
        _fill(out, sel, adj, dist[inv[sel] - b0], origins[sel], dests[sel])
    return out


def _fill(out: list, sel: np.ndarray, adj: _InAdjacency, dist: np.ndarray, o: np.ndarray, d: np.ndarray) -> None:
    reach = np.isfinite(dist[np.arange(len(sel)), d])
    if reach.any():
        for i, p in zip(sel[reach], _canonical_paths(adj, dist[reach], o[reach], d[reach])):
            out[i] = p


@dataclass
class Landmarks:
    """ALT landmarks of one cost vector: ``fwd[k] = d(L_k, .)`` and ``bwd[k] = d(., L_k)``, shape (K, S) each."""

    nodes: np.ndarray
    fwd: np.ndarray
    bwd: np.ndarray

    @classmethod
    def build(cls, net: RoadNetwork, costs: np.ndarray, *, k: int = 8, seed: int = 0) -> Landmarks:
        """``k`` landmarks chosen farthest-first (each the node farthest from those chosen; Goldberg & Harrelson).

        Costs 2 k full Dijkstra searches.
        """
        c = _floored(costs)
        S = net.n_states
        G = _csr(net, c)
        Gr = net.graph(c, reverse=True)
        k = max(1, min(k, S))
        nodes = [int(np.random.default_rng(seed).integers(S))]
        fwd = [csgraph.dijkstra(G, directed=True, indices=nodes[0])]
        bwd = [csgraph.dijkstra(Gr, directed=True, indices=nodes[0])]
        near = np.minimum(np.where(np.isfinite(fwd[0]), fwd[0], np.inf), bwd[0])
        while len(nodes) < k:
            # farthest (in the symmetric sense) from every landmark so far, among the nodes it connects with
            score = np.where(np.isfinite(near), near, -1.0)
            score[nodes] = -1.0
            nxt = int(np.argmax(score))
            if score[nxt] <= 0:
                break
            nodes.append(nxt)
            fwd.append(csgraph.dijkstra(G, directed=True, indices=nxt))
            bwd.append(csgraph.dijkstra(Gr, directed=True, indices=nxt))
            near = np.minimum(near, np.minimum(fwd[-1], bwd[-1]))
        return cls(np.array(nodes), np.stack(fwd), np.stack(bwd))

    def lower_bound(self, goal: int, out: np.ndarray | None = None) -> np.ndarray:
        """``h(v) <= d(v, goal)`` for every node, shape (S,); huge where the goal is provably unreachable."""
        # rows: -d(L, v) and d(v, L); offsets d(L, goal) and -d(goal, L): h = max over rows of row + offset
        F = self._stacked
        off = np.concatenate([self._fwd_f[:, goal], -self._bwd_f[:, goal]])
        buf = np.add(F, off[:, None], out=self._buf)
        h = np.max(buf, axis=0, out=out)
        return np.maximum(h, 0.0, out=h)

    def upper_bound(self, origins: np.ndarray, goal: int) -> np.ndarray:
        """``min_L d(o, L) + d(L, goal) >= d(o, goal)`` for each origin, shape (n,) (inf: no landmark joins them)."""
        return (self.bwd[:, origins] + self.fwd[:, goal, None]).min(axis=0)

    def __post_init__(self) -> None:
        # inf (not connected) replaced by a distance far beyond every finite one, so that the bound needs no nan
        # handling: a term with it is either hugely negative (no information) or hugely positive, which happens
        # only where the goal is unreachable from the node (then any bound is admissible), or 0 (inf - inf)
        fin = np.concatenate([self.fwd[np.isfinite(self.fwd)], self.bwd[np.isfinite(self.bwd)], [1.0]])
        big = 1e6 * float(np.abs(fin).max())
        self._fwd_f = np.where(np.isfinite(self.fwd), self.fwd, big)
        self._bwd_f = np.where(np.isfinite(self.bwd), self.bwd, big)
        self._stacked = np.concatenate([-self._fwd_f, self._bwd_f])
        self._buf = np.empty_like(self._stacked)
        #: bounds above this mean "unreachable" (they come from the stand-in for inf)
        self.reach_max = 0.5 * big


def astar_routes(net: RoadNetwork, costs: np.ndarray, origins: np.ndarray, dests: np.ndarray, *,
                 landmarks: Landmarks | None = None, n_landmarks: int = 4, batch: int = 256) -> list[np.ndarray | None]:
    """Canonical least-cost route of each trip by A* (ALT), one csgraph search per destination: same routes as
    :func:`dijkstra_routes`.

    Parameters
    ----------
    costs : numpy.ndarray, shape (T,)
        Turn costs (floored at the cost floor, as everywhere).
    origins, dests : numpy.ndarray of int, shape (N,)
        Edge (state) indices.
    landmarks : Landmarks, optional
        Built from ``costs`` when not given (``n_landmarks`` of them).
    batch : int
        Trips whose distance rows are kept together for the route reconstruction (``8 * batch * S`` bytes).

    Returns
    -------
    list of numpy.ndarray or None
        Edge indices origin first; None where the destination is unreachable.
    """
    c, origins, dests = _search_inputs(costs, origins, dests)
    out: list[np.ndarray | None] = [None] * len(origins)
    if not len(origins):
        return out
    S = net.n_states
    lm = landmarks if landmarks is not None else Landmarks.build(net, c, k=n_landmarks)
    adj = _in_adjacency(net, c)
    G = _csr(net, c.copy())
    data = G.data  # refilled in place per destination: the pattern is the same
    tf, tt = net.turn_from, net.turn_to
    ud, col = np.unique(dests, return_inverse=True)
    groups = np.split(np.argsort(col, kind="stable"), np.cumsum(np.bincount(col, minlength=len(ud)))[:-1])
    pend_rows: list[np.ndarray] = []
    pend_sel: list[np.ndarray] = []
    pend_n = 0

    def flush() -> None:
        nonlocal pend_rows, pend_sel, pend_n
        if pend_sel:
            sel = np.concatenate(pend_sel)
            _fill(out, sel, adj, np.concatenate(pend_rows), origins[sel], dests[sel])
        pend_rows, pend_sel, pend_n = [], [], 0

    T = len(tf)
    h = np.empty(S)
    b1, b2 = np.empty(T), np.empty(T)
    reach_max = lm.reach_max
    frac = 0.25  # first limit, as a fraction of the guaranteed one
    seen: list[float] = []
    for m, g in enumerate(ud):
        sel = groups[m]
        lm.lower_bound(int(g), out=h)
        if len(sel) == 1:
            uo, oinv = origins[sel], np.zeros(1, dtype=np.int64)
        else:
            uo, oinv = np.unique(origins[sel], return_inverse=True)
        ho = h[uo]
        fin = ho <= reach_max
        if not fin.any():
            continue  # every origin provably cannot reach this goal
        # reduced costs c + h(to) - h(from), floored at 0 (a consistent h makes them >= 0 up to rounding)
        np.take(h, tt, out=b1)
        np.take(h, tf, out=b2)
        np.subtract(b1, b2, out=b1)
        np.add(b1, c, out=b1)
        np.maximum(b1, 0.0, out=data)
        ub = lm.upper_bound(uo, int(g))
        full = float(np.max(np.where(fin, ub - ho, 0.0))) * (1.0 + 1e-7) + 1e-9  # goal's reduced distance <= this
        if not np.isfinite(full):
            full = np.inf
        # A* proper stops at the goal's reduced distance, which is unknown here; searching to the full bound
        # settles several times more nodes, so the first search stops at a fraction of it, adapted to the ratios
        # seen so far, and a miss searches again to the full bound
        lim = min(frac * full, full)
        while True:
            dred = np.atleast_2d(csgraph.dijkstra(G, directed=True, indices=uo, limit=lim))
            got = np.isfinite(dred[:, g]) | ~fin
            if got.all() or lim >= full:
                break
            lim = full
        if np.isfinite(full) and full > 0:
            seen.append(float(np.max(np.where(fin, dred[:, g], 0.0))) / full)
            if len(seen) % 16 == 0:  # a bit above the recent 90th percentile: most first searches reach the goal
                recent = sorted(seen[-64:])
                frac = min(1.0, max(0.02, 1.25 * recent[int(0.9 * (len(recent) - 1))]))
        if (~got & fin).any():  # cannot happen in exact arithmetic; a safe fallback if rounding ever bit
            miss = ~got & fin
            dred[miss] = np.inf
            d_exact = csgraph.dijkstra(_csr(net, c), directed=True, indices=uo[miss])
            rows_m = np.where(fin[miss, None], d_exact, np.inf)
        # back to true costs from each origin: g(v) = g'(v) + h(o) - h(v)
        dist = dred + ho[:, None] - h[None, :]
        dist[~np.isfinite(dred) | (h > reach_max)[None, :]] = np.inf
        if (~got & fin).any():
            dist[miss] = rows_m
        rows = np.full((len(sel), S + 1), np.inf)
        rows[:, :S] = dist[oinv]
        pend_rows.append(rows)
        pend_sel.append(sel)
        pend_n += len(sel)
        if pend_n >= batch:
            flush()
    flush()
    return out


def pick_search(net: RoadNetwork, search: str) -> str:
    """The search ``search`` resolves to: ``"auto"`` is A* from :data:`ASTAR_MIN_EDGES` edges on (None: never)."""
    if search not in SEARCHES:
        from drive_irl.errors import DriveIRLError

        raise DriveIRLError(f"search: expected one of {list(SEARCHES)}, got {search!r}")
    if search == "auto":
        return "astar" if ASTAR_MIN_EDGES is not None and net.n_states >= ASTAR_MIN_EDGES else "dijkstra"
    return search


def least_cost_routes(net: RoadNetwork, costs: np.ndarray, origins: np.ndarray, dests: np.ndarray, *,
                      search: str = "auto") -> list[np.ndarray | None]:
    """Canonical least-cost routes by ``search`` (``"auto"``, ``"astar"`` or ``"dijkstra"``: the same routes)."""
    how = pick_search(net, search)
    if how == "astar":
        return astar_routes(net, costs, origins, dests)
    return dijkstra_routes(net, costs, origins, dests)
