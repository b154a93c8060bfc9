"""The map matcher's bounded searches: the same distances as csgraph, and the pruned Viterbi step gives the
exhaustive step's scores."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import scipy.sparse as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import dijkstra
from test_map_matching import grid_tables

from drive_irl.sources.bounded_dijkstra import HAVE_NUMBA, NO_PRED, BoundedDijkstra
from drive_irl.sources.traces import MapMatcher

needs_numba = pytest.mark.skipif(not HAVE_NUMBA, reason="the compiled search needs numba (the fast extra)")


def random_graph(n: int, arcs: int, seed: int) -> sp.csr_matrix:
    rng = np.random.default_rng(seed)
    i, j = rng.integers(0, n, arcs), rng.integers(0, n, arcs)
    keep = i != j
    w = rng.uniform(0.5, 100.0, keep.sum())
    g = sp.coo_matrix((w, (i[keep], j[keep])), shape=(n, n)).tocsr()
    g.sum_duplicates()
    return g


@needs_numba
@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), limit=st.sampled_from([30.0, 150.0, 400.0, np.inf]),
       n_targets=st.integers(0, 6))
def test_rows_agree_with_csgraph(seed, limit, n_targets):
    g = random_graph(60, 240, seed)
    rng = np.random.default_rng(seed + 1)
    src = int(rng.integers(0, 60))
    full = dijkstra(g, directed=True, indices=[src], limit=limit)[0]
    targets = rng.choice(60, n_targets, replace=False)
    bounds = rng.uniform(0.0, 300.0, n_targets)
    idx, dist, pred, radius = BoundedDijkstra(g).row(src, limit, targets, bounds)
    # every node within the radius, each at its csgraph distance
    assert np.array_equal(idx, np.flatnonzero(np.isfinite(full) & (full <= radius)))
    assert np.allclose(dist, full[idx], rtol=0, atol=1e-9)
    # each target is found, or farther than its bound (or the limit)
    for t, b in zip(targets, bounds):
        assert t in idx or full[t] > min(b, limit)
    # predecessors lie on shortest paths
    D = dict(zip(idx.tolist(), dist.tolist()))
    for v, p in zip(idx, pred):
        if v == src:
            assert p == NO_PRED
        else:
            assert abs(D[int(p)] + g[int(p), int(v)] - D[int(v)]) < 1e-9
    if n_targets == 0:
        assert radius == limit


@needs_numba
def test_fallback_gives_the_same_rows():
    g = random_graph(80, 300, 3)
    fast, slow = BoundedDijkstra(g), BoundedDijkstra(g, compiled=False)
    for s in range(0, 80, 7):
        a, b = fast.row(s, 250.0), slow.row(s, 250.0)
        assert np.array_equal(a[0], b[0]) and np.allclose(a[1], b[1])


def exhaustive_scores(g, ea, eb, delta, rest_a, rest_b, short, back, line, cap, beta):
    """The step without pruning: every source searched to the speed bound, every pair scored."""
    lim = cap + rest_b.max()
    full = dijkstra(g, directed=True, indices=ea, limit=lim)[:, eb]
    return scores(full, delta, rest_a, rest_b, short, back, line, cap, beta)


def scores(D, delta, rest_a, rest_b, short, back, line, cap, beta):
    route = np.where(short, np.abs(back), rest_a[:, None] + D - rest_b[None, :])
    ok = np.isfinite(route) & (route <= cap)
    return np.where(ok, delta[:, None] - np.abs(route - line) / beta, -np.inf)


@needs_numba
@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), ka=st.integers(1, 8), kb=st.integers(1, 8),
       beta=st.sampled_from([2.0, 10.0, 40.0]), capped=st.booleans())
def test_pruned_step_keeps_every_best_score(seed, ka, kb, beta, capped):
    """Per target, the pruned step's best score and best source are the exhaustive step's."""
    g = random_graph(50, 200, seed)
    rng = np.random.default_rng(seed)
    ea, eb = rng.choice(50, ka, replace=False), rng.choice(50, kb, replace=False)
    delta = -rng.exponential(15.0, ka)
    delta[rng.random(ka) < 0.2] = -np.inf
    rest_a, rest_b = rng.uniform(0, 60, ka), rng.uniform(0, 60, kb)
    back = rng.uniform(-80, 80, (ka, kb))
    short = (ea[:, None] == eb[None, :]) & (back <= 10.0)
    line = float(rng.uniform(0, 200))
    cap = float(line + rng.uniform(20, 300)) if capped else np.inf
    args = (delta, rest_a, rest_b, short, back, line, cap, beta)
    want = exhaustive_scores(g, ea, eb, *args)
    D = BoundedDijkstra(g).step(ea, eb, delta, rest_a, rest_b, short, back, line=line, cap=cap, beta=beta)
    got = scores(D, *args)
    assert np.array_equal(want.max(axis=0), got.max(axis=0))
    reach = np.isfinite(want.max(axis=0))
    assert np.array_equal(want.argmax(axis=0)[reach], got.argmax(axis=0)[reach])
    assert (got <= want).all()  # pruned pairs only lose scores that could not win


def jittered_grid(n: int = 6, block: float = 200.0, seed: int = 0) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The tests' grid of two-way streets with jittered nodes: no two routes tie in length (unlike a regular grid)."""
    links, nodes = grid_tables(n, block)
    rng = np.random.default_rng(seed)
    nodes = nodes.assign(x=nodes["x"] + rng.uniform(-40, 40, len(nodes)), y=nodes["y"] + rng.uniform(-40, 40, len(nodes)))
    return links, nodes


@needs_numba
@pytest.mark.parametrize("every", [1.0, 10.0, 40.0])
def test_pruned_step_matches_like_the_exhaustive_one(every):
    """The compiled step (one kernel per step) and the cached-rows step of the csgraph fallback decode the same
    routes and per-fix matches on noisy traces with an outlier."""
    links, nodes = jittered_grid()
    pos = nodes.set_index("id")[["x", "y"]]
    rng = np.random.default_rng(1)
    traces = []
    for k, path in enumerate([["0_0", "1_0", "2_0", "2_1", "3_1", "3_2", "4_2", "5_2", "5_3"],
                              ["0_5", "0_4", "1_4", "2_4", "2_3", "2_2", "1_2", "1_1"]]):
        xy = pos.loc[path].to_numpy()
        seg = np.hypot(*np.diff(xy, axis=0).T)
        s = np.arange(15.0, seg.sum() - 15.0, 9.0 * every)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
        u = (s - cum[i]) / seg[i]
        p = xy[i] + u[:, None] * (xy[i + 1] - xy[i]) + rng.normal(0, 8.0, (len(s), 2))
        p[len(p) // 2] += 120.0  # an outlier
        traces.append(pd.DataFrame({"trace": f"t{k}", "t": s / 9.0, "x": p[:, 0], "y": p[:, 1]}))
    traces = pd.concat(traces, ignore_index=True)
    fast = MapMatcher.from_tables(links, nodes)
    slow = MapMatcher.from_tables(links, nodes)
    slow._search = BoundedDijkstra(slow.graph, compiled=False)
    assert fast._search.compiled and not slow._search.compiled
    (r1, _, p1), (r2, _, p2) = fast.match_all(traces), slow.match_all(traces)
    assert len(r1) == 2 and r1["edges"].tolist() == r2["edges"].tolist()
    pd.testing.assert_frame_equal(p1, p2)
