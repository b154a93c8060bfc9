"""Single-source shortest paths within a distance limit that touch only the nodes they reach.

The map matcher needs, for every candidate link of a fix, the distances to the links within a few hundred
metres (``max_speed * dt + 2 * radius``), and it asks for thousands of such rows per trace set.
``scipy.sparse.csgraph.dijkstra`` with ``limit`` settles only those links, but it allocates and fills dense
``(len(indices), N)`` distance and predecessor arrays per call and the caller must scan them for the reached
entries: on the 70,000-link Beijing graph that O(N) work per source, not the search, was most of the matcher's
time on sparse traces (measured with ``bench/bench_matching.py``, see ``docs/map_matching.md``).

Why hand-written: no maintained library offers a bounded search with sparse output on a CSR graph (networkx's
``single_source_dijkstra(cutoff=...)`` is pure Python, some 50x slower per settled node; igraph and graph-tool
return dense rows too). The search here is the textbook one (binary heap with lazy deletion, Dijkstra 1959)
compiled with numba, with scratch arrays kept between calls and reset only where a search wrote. Without numba
(the ``fast`` extra) :func:`bounded_rows` falls back to csgraph, with the same results.

Same results as csgraph: every node whose shortest distance is ``<= limit`` (csgraph's rule), its distance,
and a predecessor on a shortest path. Where several shortest paths tie exactly, the predecessor may differ
(csgraph's choice depends on its Fibonacci heap); ties are broken here by the smaller node index among nodes of
equal distance, so results are deterministic.
"""

from __future__ import annotations

import math

import numpy as np

from drive_irl.lazy import lazy_module

csgraph = lazy_module("scipy.sparse.csgraph")

__all__ = ["HAVE_NUMBA", "BoundedDijkstra"]

try:  # numba is an optional extra; the import is the only way to know
    import numba as _nb

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised where numba is not installed
    _nb = None
    HAVE_NUMBA = False

#: Predecessor of a source (and csgraph's "no predecessor" value).
NO_PRED = -9999


if HAVE_NUMBA:

    @_nb.njit(inline="always")
    def _before(d1, n1, d2, n2):  # pragma: no cover - compiled
        """Heap order: nearer first, and of equal distances the smaller node index (deterministic ties)."""
        return d1 < d2 or (d1 == d2 and n1 < n2)

    @_nb.njit(cache=True, nogil=True)
    def _search(indptr, indices, data, source, limit, dist, pred, done, heap_d, heap_n, out_n, touched,
                order, bound):  # pragma: no cover - compiled
        """Settle the nodes within ``limit`` of ``source``, stopping early once no target is left to find.

        ``order`` are the target nodes sorted by ``bound`` (their own limits) descending; the search stops once
        every target is settled or lies beyond its bound. Returns ``(settled, written, radius)``: the settled
        ids are ``out_n[:settled]``, the ids whose ``dist`` was written ``touched[:written]`` (the caller resets
        those), and every node at distance <= ``radius`` is settled. ``dist`` is +inf and ``done`` False
        everywhere on entry.
        """
        count = 0
        written = 1
        n_t = len(order)
        p = 0  # first target in ``order`` not yet settled
        dist[source] = 0.0
        pred[source] = -9999
        touched[0] = source
        heap_d[0] = 0.0
        heap_n[0] = source
        size = 1
        while size > 0:
            d = heap_d[0]
            u = heap_n[0]
            if n_t > 0:
                while p < n_t and done[order[p]]:
                    p += 1
                if p == n_t or d > bound[p]:
                    # every node nearer than d is settled; d itself may have unsettled ties
                    return count, written, np.nextafter(d, -np.inf)
            # pop: move the last entry to the root and sift it down
            size -= 1
            if size > 0:
                ld = heap_d[size]
                ln = heap_n[size]
                i = 0
                while True:
                    c = 2 * i + 1
                    if c >= size:
                        break
                    if c + 1 < size and _before(heap_d[c + 1], heap_n[c + 1], heap_d[c], heap_n[c]):
                        c += 1
                    if _before(heap_d[c], heap_n[c], ld, ln):
                        heap_d[i] = heap_d[c]
                        heap_n[i] = heap_n[c]
                        i = c
                    else:
                        break
                heap_d[i] = ld
                heap_n[i] = ln
            if done[u] or d > dist[u]:
                continue  # a stale entry (lazy deletion)
            done[u] = True
            out_n[count] = u
            count += 1
            for k in range(indptr[u], indptr[u + 1]):
                v = indices[k]
                if done[v]:
                    continue
                nd = d + data[k]
                if nd <= limit and nd < dist[v]:
                    if dist[v] == np.inf:
                        touched[written] = v
                        written += 1
                    dist[v] = nd
                    pred[v] = u
                    # push, sift up
                    i = size
                    size += 1
                    while i > 0:
                        q = (i - 1) // 2
                        if _before(nd, v, heap_d[q], heap_n[q]):
                            heap_d[i] = heap_d[q]
                            heap_n[i] = heap_n[q]
                            i = q
                        else:
                            break
                    heap_d[i] = nd
                    heap_n[i] = v
        return count, written, limit


    @_nb.njit(cache=True, nogil=True)
    def _step(indptr, indices, data, dist, pred, done, heap_d, heap_n, out_n, touched, ea, eb, delta, rest_a,
              rest_b, short, back, line, cap, beta):  # pragma: no cover - compiled
        """The route distances one Viterbi step of the map matcher needs (see :meth:`BoundedDijkstra.step`)."""
        Ka, Kb = len(ea), len(eb)
        D = np.full((Ka, Kb), np.inf)
        if Kb == 0:
            return D
        top = np.full(Kb, -np.inf)
        tg = np.empty(Kb, dtype=np.int64)
        bd = np.empty(Kb)
        order = np.argsort(-delta, kind="mergesort")
        for r in range(Ka):
            a = order[r]
            d_a = delta[a]
            if d_a == -np.inf or d_a < top.min():
                break  # this source, and every less probable one, can win no target
            n = 0
            for t in range(Kb):
                if short[a, t]:
                    continue
                nd = min(cap, line + beta * (d_a - top[t])) - rest_a[a] + rest_b[t]
                if nd >= 0.0:
                    tg[n] = eb[t]
                    bd[n] = nd
                    n += 1
            if n > 0:
                k = np.argsort(-bd[:n], kind="mergesort")
                otg = tg[:n][k]
                obd = bd[:n][k]
                _, w, _ = _search(indptr, indices, data, ea[a], obd[0], dist, pred, done, heap_d, heap_n,
                                  out_n, touched, otg, obd)
                for t in range(Kb):
                    if done[eb[t]]:
                        D[a, t] = dist[eb[t]]
                for q in range(w):
                    v = touched[q]
                    dist[v] = np.inf
                    pred[v] = -9999
                    done[v] = False
            for t in range(Kb):
                route = abs(back[a, t]) if short[a, t] else rest_a[a] + D[a, t] - rest_b[t]
                if route <= cap:
                    sc = d_a - abs(route - line) / beta
                    if sc > top[t]:
                        top[t] = sc
        return D


class BoundedDijkstra:
    """Bounded single-source searches on one CSR graph with non-negative weights.

    Parameters
    ----------
    graph : scipy.sparse.csr_matrix, shape (N, N)
        Arc ``i -> j`` of weight ``graph[i, j]`` >= 0 (e.g. [m]).
    compiled : bool, optional
        Use the numba search (default: where numba is installed); False: csgraph.

    Notes
    -----
    The compiled searches share scratch arrays (O(N + nnz) memory, allocated once): one instance per thread.

    Examples
    --------
    >>> search = BoundedDijkstra(graph)  # doctest: +SKIP
    >>> idx, dist, pred = search.row(source, limit=500.0)  # doctest: +SKIP
    """

    def __init__(self, graph, *, compiled: bool | None = None) -> None:
        self.graph = graph.tocsr()
        self.compiled = HAVE_NUMBA if compiled is None else bool(compiled and HAVE_NUMBA)
        n, nnz = self.graph.shape[0], self.graph.nnz
        if self.compiled:
            self._indptr = self.graph.indptr.astype(np.int64)
            self._indices = self.graph.indices.astype(np.int64)
            self._data = self.graph.data.astype(np.float64)
            self._dist = np.full(n, np.inf)
            self._pred = np.full(n, NO_PRED, dtype=np.int64)
            self._done = np.zeros(n, dtype=np.bool_)
            # lazy deletion pushes at most once per improving arc, plus the source
            self._heap_d = np.empty(nnz + 1)
            self._heap_n = np.empty(nnz + 1, dtype=np.int64)
            self._out = np.empty(n, dtype=np.int64)
            self._touched = np.empty(n, dtype=np.int64)
            if n:  # compile (first use after an install, ~10 s) or load the kernels now, with the matcher's build
                self.row(0, 0.0, np.zeros(1, np.int64), np.zeros(1))
                one = np.zeros(1, np.int64)
                self.step(one, one, np.full(1, -np.inf), np.zeros(1), np.zeros(1), np.zeros((1, 1), bool),
                          np.zeros((1, 1)), line=0.0, cap=0.0, beta=1.0)

    def row(self, source: int, limit: float, targets: np.ndarray | None = None,
            bounds: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """The nodes within ``limit`` of ``source``: ``(idx (sorted), dist, pred, radius)``, arrays of shape (M,).

        Parameters
        ----------
        source : int
            Start node.
        limit : float
            Search radius in the graph's weight unit (``inf``: the whole reachable graph).
        targets : array of int, shape (T,), optional
            Stop once each of these is settled or farther than its bound (compiled search only; csgraph
            searches to ``limit``).
        bounds : array of float, shape (T,), optional
            The targets' own limits (default ``limit``): a target farther than its bound is not wanted.

        Returns
        -------
        idx, dist, pred : np.ndarray
            Every node at distance ``<= radius``, its distance, and its predecessor on a shortest path
            (:data:`NO_PRED` for the source).
        radius : float
            ``limit``, or less where the search stopped early: the row is complete up to it, and a target
            missing from ``idx`` is farther than its bound.
        """
        lim = float(limit) if math.isfinite(limit) else np.inf
        if not self.compiled:
            d, p = csgraph.dijkstra(self.graph, directed=True, indices=[int(source)], limit=lim,
                                    return_predecessors=True)
            idx = np.flatnonzero(np.isfinite(d[0]))
            return idx, d[0, idx], p[0, idx].astype(np.int64), lim
        if targets is None or not len(targets):
            order, bound = np.empty(0, dtype=np.int64), np.empty(0)
        else:
            targets = np.asarray(targets, dtype=np.int64)
            bound = np.full(len(targets), lim) if bounds is None else np.minimum(np.asarray(bounds, float), lim)
            k = np.argsort(-bound, kind="stable")
            order, bound = targets[k], bound[k]
        m, w, radius = _search(self._indptr, self._indices, self._data, int(source), lim, self._dist, self._pred,
                               self._done, self._heap_d, self._heap_n, self._out, self._touched, order, bound)
        idx = np.sort(self._out[:m])
        dist, pred = self._dist[idx], self._pred[idx]
        written = self._touched[:w]
        self._dist[written] = np.inf  # reset only what this search wrote
        self._pred[written] = NO_PRED
        self._done[written] = False
        return idx, dist, pred, float(radius)

    def step(self, ea: np.ndarray, eb: np.ndarray, delta: np.ndarray, rest_a: np.ndarray, rest_b: np.ndarray,
             short: np.ndarray, back: np.ndarray, *, line: float, cap: float, beta: float) -> np.ndarray:
        """Route distances for one Viterbi step of the map matcher (compiled search only).

        A transition costs ``|route - line| / beta >= 0`` nats, so a source whose log-probability is below a
        target's best score so far cannot win it. Sources are searched from the most probable down; each search
        stops once every target the source could still win is settled or farther than the route that could win
        it (``delta - |route - line| / beta >= best  =>  route <= line + beta * (delta - best)``, and
        ``route <= cap``); the sources left once none can win any target are not searched. The scores this
        gives are those of the exhaustive step wherever they can be a target's best.

        Parameters
        ----------
        ea, eb : array of int, shapes (Ka,), (Kb,)
            Candidate edges of the two fixes (sources, targets).
        delta : ndarray, shape (Ka,)
            Log-probability of each source hypothesis (-inf: unreachable).
        rest_a, rest_b : ndarray, shapes (Ka,), (Kb,)
            [m] What is left of each edge after its fix's position: ``route = rest_a + D - rest_b``.
        short, back : ndarray, shape (Ka, Kb)
            Pairs whose route is ``|back|`` [m] without a search (short moves along one edge).
        line, cap, beta : float
            Straight-line distance [m], longest plausible route [m] (inf: none), transition scale [m].

        Returns
        -------
        D : ndarray, shape (Ka, Kb)
            [m] Shortest distance end of source -> end of target where it can matter, else inf.
        """
        if not self.compiled:
            raise RuntimeError("BoundedDijkstra.step needs numba: pip install 'drive_irl[fast]'")
        f = np.float64
        return _step(self._indptr, self._indices, self._data, self._dist, self._pred, self._done, self._heap_d,
                     self._heap_n, self._out, self._touched, np.asarray(ea, np.int64), np.asarray(eb, np.int64),
                     np.asarray(delta, f), np.asarray(rest_a, f), np.asarray(rest_b, f),
                     np.ascontiguousarray(short, np.bool_), np.ascontiguousarray(back, f), float(line), float(cap),
                     float(beta))
