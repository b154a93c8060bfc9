"""Exact least-cost routes: A* with landmarks gives Dijkstra's routes (ties included), and both are least-cost."""

import numpy as np
import pytest
from scipy.sparse import csgraph

from drive_irl.errors import DriveIRLError
from drive_irl.evaluate.routes import most_likely_routes
from drive_irl.mdp import route_search as rs
from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork, grid_network
from drive_irl.specs import FeatureSpec


def route_cost(net, c, r):
    t = net.turn_index(r[:-1], r[1:])
    assert (t >= 0).all(), "a route must follow turns of the network"
    return float(c[t].sum())


def predecessor_routes(net, c, o, d):
    """The plain csgraph Dijkstra with its own predecessors: the reference where routes are unique."""
    dist, pred = csgraph.dijkstra(net.graph(c), directed=True, indices=o, return_predecessors=True)
    out = []
    for k, (a, b) in enumerate(zip(o, d)):
        if not np.isfinite(dist[k, b]):
            out.append(None)
            continue
        p = [b]
        while p[-1] != a:
            p.append(pred[k, p[-1]])
        out.append(np.array(p[::-1]))
    return out, dist


@pytest.fixture(scope="module")
def grid():
    return grid_network(9, seed=1)  # 288 edges


def trips(net, n, seed):
    rng = np.random.default_rng(seed)
    return rng.integers(0, net.n_states, n), rng.integers(0, net.n_states, n)


def test_astar_equals_dijkstra_on_tied_costs(grid):
    # one cost per turn class on a regular grid: many equally short routes per trip
    c = np.round(grid.features[:, grid.feature_names.index("length")] / 100.0) + 1.0
    o, d = trips(grid, 400, 0)
    ref, dist = predecessor_routes(grid, c, o, d)
    dij = rs.dijkstra_routes(grid, c, o, d)
    ast = rs.astar_routes(grid, c, o, d, n_landmarks=3)
    n_tied = 0
    for k in range(len(o)):
        assert np.array_equal(dij[k], ast[k]), f"trip {k}: A* and Dijkstra differ"
        assert dij[k][0] == o[k] and dij[k][-1] == d[k]
        assert route_cost(grid, c, dij[k]) == pytest.approx(dist[k, d[k]], rel=1e-12)
        n_tied += not np.array_equal(ref[k], dij[k])
    assert n_tied > 0  # the test has ties: csgraph's own predecessors pick other, equally short routes


def test_astar_equals_csgraph_where_routes_are_unique(grid):
    c = np.random.default_rng(2).uniform(0.5, 3.0, grid.n_turns)
    o, d = trips(grid, 300, 1)
    ref, _ = predecessor_routes(grid, c, o, d)
    for search in ("dijkstra", "astar", "auto"):
        got = most_likely_routes(grid, c, o, d, search=search)
        assert all(np.array_equal(a, b) for a, b in zip(ref, got)), search


def test_unreachable_and_trivial_trips():
    # 0 -> 1 -> 2, 3 -> 0: nothing reaches 3; a trip from an edge to itself is that edge
    f, t = np.array([0, 1, 3]), np.array([1, 2, 0])
    net = RoadNetwork(["a", "b", "c", "d"], f, t, np.ones((3, 1)), [FeatureSpec("x", "u")], 0, np.zeros((4, 0)),
                      np.full(4, 10.0), np.full(4, 1.0))
    c = np.array([1.0, 2.0, 0.0])  # a zero cost: floored, still an edge
    for search in ("dijkstra", "astar"):
        got = most_likely_routes(net, c, np.array([0, 0, 2, 3, 1]), np.array([2, 3, 2, 2, 0]), search=search)
        assert got[0].tolist() == [0, 1, 2]
        assert got[1] is None and got[4] is None
        assert got[2].tolist() == [2]
        assert got[3].tolist() == [3, 0, 1, 2]


def test_landmark_bounds_are_admissible(grid):
    c = np.random.default_rng(4).uniform(COST_FLOOR, 2.0, grid.n_turns)
    lm = rs.Landmarks.build(grid, c, k=4)
    D = csgraph.dijkstra(grid.graph(c), directed=True)
    for g in (0, 17, 200):
        h = lm.lower_bound(g)
        assert (h <= D[:, g] + 1e-9).all()
        assert (h >= 0).all()
        # consistency: reduced costs are >= 0 (up to rounding), which A* on Dijkstra needs
        red = c - h[grid.turn_from] + h[grid.turn_to]
        assert red.min() > -1e-9
        o = np.arange(0, grid.n_states, 7)
        assert (lm.upper_bound(o, g) >= D[o, g] - 1e-9).all()


def test_unknown_search_is_an_error(grid):
    with pytest.raises(DriveIRLError, match="search"):
        most_likely_routes(grid, np.ones(grid.n_turns), [0], [1], search="bfs")
