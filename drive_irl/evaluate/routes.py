"""Route prediction with learned route costs, destination prediction, and route-accuracy metrics and baselines.

Most likely route: Dijkstra on the sparse turn graph (scipy.sparse.csgraph), never networkx. Route sampling and
next-turn probabilities use the RHIP / MaxEnt policy of :mod:`drive_irl.mdp.roads`. Destination prediction from a
partial route is Bayes over candidate destinations as in PROCAB (Ziebart, Maas, Dey & Bagnell 2008, "Navigate
Like a Cabbie", UbiComp): ``P(d | route so far from o to s) ∝ P(d) exp(V(o; d) - cost(route so far) - V(s; d))``.

Metrics (Ziebart et al. 2008; Barnes et al. 2023): exact match, edge Jaccard (IoU), % of the observed distance
matched by the prediction, % of trips with >= 90% distance matched, mean log-likelihood of held-out routes.
Baselines: shortest length and fastest free-flow time, on the same trips.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from drive_irl.lazy import lazy_module
from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork, RouteError, rhip_backward

pd = lazy_module("pandas")
csgraph = lazy_module("scipy.sparse.csgraph")

__all__ = [
    "TripProblem",
    "baseline_costs",
    "destination_posterior",
    "encode_trips",
    "evaluate_routes",
    "most_likely_routes",
    "next_turn_probabilities",
    "route_log_likelihood",
    "route_metrics",
    "routes_to_table",
    "sample_routes",
    "simulate_population",
]


@dataclass
class TripProblem:
    """One trip to predict, or why it cannot be: ``origin``/``dest`` state indices (-1 when unknown)."""

    id: str
    origin: int
    dest: int
    error: str | None = None


def encode_trips(net: RoadNetwork, table: pd.DataFrame) -> list[TripProblem]:
    """Origin and destination of each row (``from``/``to``, else the route's ends); unknown edges become errors."""
    from drive_irl.route_table import endpoints

    orig, dest = endpoints(table)
    return encode_endpoints(net, table["id"], orig, dest)


def encode_endpoints(net: RoadNetwork, ids: Any, orig: list[str | None], dest: list[str | None]) -> list[TripProblem]:
    """:func:`encode_trips` of given origin and destination edge ids (None: unknown)."""
    idx = net.index
    out = []
    for vid, o, d in zip(ids, orig, dest):
        err = None
        if o is None or d is None:
            err = "no origin/destination (needs from/to or a route)"
        elif o not in idx:
            err = f"origin edge {o!r} is not in the network (or not usable by vehicle class {net.meta.get('vclass')!r})"
        elif d not in idx:
            err = f"destination edge {d!r} is not in the network (or not usable by vehicle class {net.meta.get('vclass')!r})"
        out.append(TripProblem(str(vid), idx.get(o, -1) if o else -1, idx.get(d, -1) if d else -1, err))
    return out


def most_likely_routes(net: RoadNetwork, costs: np.ndarray, origins: np.ndarray, dests: np.ndarray,
                       *, search: str = "auto") -> list[np.ndarray | None]:
    """Least-cost route (edge indices, origin first) of each trip; None where the destination is unreachable.

    Exact searches in C (scipy.sparse.csgraph), see :mod:`drive_irl.mdp.route_search`: ``search="dijkstra"``
    (one search per distinct origin), ``"astar"`` (goal-directed, landmarks; one search per destination) or
    ``"auto"``. All return the same, canonical route where several are equally short.
    """
    from drive_irl.mdp.route_search import least_cost_routes

    return least_cost_routes(net, costs, origins, dests, search=search)


def sample_routes(net: RoadNetwork, costs: np.ndarray, origins: np.ndarray, dests: np.ndarray, *,
                  horizon: int | None = None, n: int = 1, seed: int = 0, max_len: int | None = None,
                  batch_size: int = 64) -> list[list[np.ndarray]]:
    """Sample ``n`` routes per trip from the RHIP (``horizon``) / MaxEnt (None) route distribution.

    Returns a list (per trip) of ``n`` arrays of edge indices. A sample longer than ``max_len`` (default 4 S)
    is cut and finished along the shortest path.
    """
    rng = np.random.default_rng(seed)
    origins = np.asarray(origins, dtype=np.int64)
    dests = np.asarray(dests, dtype=np.int64)
    max_len = max_len or 4 * net.n_states
    out: list[list[np.ndarray]] = [[] for _ in origins]
    ud, col = np.unique(dests, return_inverse=True)
    to, ptr = net.turn_to, net.out_ptr
    for b0 in range(0, len(ud), batch_size):
        db = ud[b0:b0 + batch_size]
        back = rhip_backward(net, costs, db, horizon=horizon)
        H = back.iterations
        for i in np.flatnonzero((col >= b0) & (col < b0 + batch_size)):
            m = col[i] - b0
            for _ in range(n):
                s = origins[i]
                path = [s]
                step = 0
                while s != db[m]:
                    if not back.stationary and step >= H or step >= max_len:
                        nxt = back.succ[s, m]
                    else:
                        k = back.top if back.stationary else H - step
                        ts = slice(ptr[s], ptr[s + 1])
                        lp = back.value(k, [s])[0, m] - costs[ts] - back.value(k if back.stationary else k - 1, to[ts])[:, m]
                        p = np.exp(lp - lp.max())
                        if not np.isfinite(p).any() or p.sum() == 0:
                            nxt = back.succ[s, m]
                        else:
                            nxt = to[ts][rng.choice(len(p), p=p / p.sum())]
                    if nxt < 0:
                        raise RouteError(f"trip {i}: destination {net.edge_ids[db[m]]!r} unreachable from {net.edge_ids[s]!r}")
                    s = int(nxt)
                    path.append(s)
                    step += 1
                out[i].append(np.array(path, dtype=np.int64))
    return out


def route_log_likelihood(net: RoadNetwork, costs: np.ndarray, routes: list[np.ndarray], *,
                         horizon: int | None = None, batch_size: int = 64, solver: str = "linear") -> np.ndarray:
    """``-loss_i`` of each route (its MaxEnt log-probability when ``horizon`` is None), shape (N,).

    MaxEnt's partition function comes from the recursive logit's linear system (``solver="linear"``, one sparse
    LU for all destinations, :mod:`drive_irl.mdp.recursive_logit`; ``"linear-iterative"``: the same system by
    ILU-preconditioned iteration) or from soft value iteration (``"value-iteration"``).
    """
    o = np.array([r[0] for r in routes])
    d = np.array([r[-1] for r in routes])
    cost = np.array([costs[net.turn_index(r[:-1], r[1:])].sum() for r in routes])
    ud, col = np.unique(d, return_inverse=True)
    V = np.empty(len(routes))
    if horizon is None and solver in ("linear", "linear-iterative"):
        from drive_irl.mdp import recursive_logit as rl

        fac = rl.factorize(net, costs, many_columns=len(ud) > 4,
                           backend="iterative" if solver == "linear-iterative" else "auto")
        for b0 in range(0, len(ud), batch_size):
            sel = np.flatnonzero((col >= b0) & (col < b0 + batch_size))
            Z = fac.solve_z(ud[b0:b0 + batch_size])
            with np.errstate(divide="ignore"):
                V[sel] = -np.log(Z[o[sel], col[sel] - b0])
        return V - cost
    for b0 in range(0, len(ud), batch_size):
        sel = np.flatnonzero((col >= b0) & (col < b0 + batch_size))
        back = rhip_backward(net, costs, ud[b0:b0 + batch_size], horizon=horizon, origins=o[sel])
        V[sel] = back.soft_at(o[sel], col[sel] - b0)
    return V - cost


def destination_posterior(net: RoadNetwork, costs: np.ndarray, partial: np.ndarray, candidates: np.ndarray, *,
                          prior: np.ndarray | None = None, horizon: int | None = None) -> np.ndarray:
    """PROCAB destination prediction: ``P(d | partial route)`` over candidate destination edges, shape (C,).

    Parameters
    ----------
    partial : numpy.ndarray of int
        Edge indices driven so far (origin first).
    candidates : numpy.ndarray of int, shape (C,)
        Candidate destination edges.
    prior : numpy.ndarray, shape (C,), optional
        Prior over candidates (default uniform).
    """
    partial = np.asarray(partial, dtype=np.int64)
    cand = np.asarray(candidates, dtype=np.int64)
    t = net.turn_index(partial[:-1], partial[1:])
    if (t < 0).any():
        k = int(np.flatnonzero(t < 0)[0])
        raise RouteError(f"partial route has a gap: {net.edge_ids[partial[k]]!r} -> {net.edge_ids[partial[k + 1]]!r}")
    cost = float(costs[t].sum())
    back = rhip_backward(net, costs, cand, horizon=horizon)
    V = back.V_soft
    o, s = partial[0], partial[-1]
    with np.errstate(invalid="ignore"):
        logp = V[o] - cost - V[s]
    logp = np.where(np.isfinite(V[s]) & np.isfinite(V[o]), logp, -np.inf)
    # a candidate already passed (on the partial route but not the current edge) is excluded: the trip would have ended
    passed = np.isin(cand, partial[:-1])
    logp[passed & (cand != s)] = -np.inf
    if prior is not None:
        with np.errstate(divide="ignore"):
            logp = logp + np.log(np.asarray(prior, dtype=float))
    if not np.isfinite(logp).any():
        return np.full(len(cand), np.nan)
    p = np.exp(logp - logp.max())
    return p / p.sum()


def next_turn_probabilities(net: RoadNetwork, costs: np.ndarray, edge: int, destinations: np.ndarray, *,
                            weights: np.ndarray | None = None, horizon: int | None = None) -> pd.Series:
    """Probability of each next edge from ``edge``, mixing over destinations with ``weights`` (e.g. a posterior).

    With H finite the first step of the RHIP policy is used. Returns a Series indexed by next-edge id.
    """
    dests = np.asarray(destinations, dtype=np.int64)
    w = np.full(len(dests), 1.0 / len(dests)) if weights is None else np.asarray(weights, dtype=float)
    back = rhip_backward(net, costs, dests, horizon=horizon)
    H = back.iterations
    k = back.top
    ts = slice(net.out_ptr[edge], net.out_ptr[edge + 1])
    nxt = net.turn_to[ts]
    with np.errstate(invalid="ignore"):
        lp = back.value(k, [edge]) - costs[ts][:, None] - back.value(k if back.stationary else max(k - 1, 0), nxt)
    P = np.where(np.isfinite(lp), np.exp(np.where(np.isfinite(lp), lp, 0.0)), 0.0)  # (n_next, M)
    if H == 0 and not back.stationary:  # deterministic: the shortest-path successor
        P = (nxt[:, None] == back.succ[edge][None, :]).astype(float)
    at_dest = dests == edge
    P[:, at_dest] = 0.0
    mix = P @ w
    tot = mix.sum()
    return pd.Series(mix / tot if tot > 0 else mix, index=[net.edge_ids[k] for k in nxt], name="probability")


# --------------------------------------------------------------------------------------------- metrics


def route_metrics(net: RoadNetwork, observed: list[np.ndarray | None], predicted: list[np.ndarray | None]) -> dict[str, float]:
    """Route-accuracy metrics of predictions against observed routes (same order; None = no prediction).

    Returns
    -------
    dict
        ``n``, ``n_missing`` (no prediction, scored 0), ``exact_match`` (fraction), ``mean_iou`` (edge Jaccard),
        ``distance_matched`` (mean over trips of the fraction of the observed route's length [m] on edges of
        the prediction), ``trips_90pct`` (fraction of trips with >= 90% distance matched).
    """
    ex, iou, dm = [], [], []
    missing = 0
    L = net.length
    for o, p in zip(observed, predicted):
        if p is None or o is None:
            missing += 1
            ex.append(0.0), iou.append(0.0), dm.append(0.0)
            continue
        so, sp_ = set(o.tolist()), set(p.tolist())
        ex.append(float(len(o) == len(p) and np.array_equal(o, p)))
        iou.append(len(so & sp_) / len(so | sp_))
        inter = np.fromiter(so & sp_, dtype=np.int64)
        tot = L[np.fromiter(so, dtype=np.int64)].sum()
        dm.append(float(L[inter].sum() / tot) if tot > 0 else 1.0)
    dm_a = np.array(dm)
    return {
        "n": len(ex), "n_missing": missing,
        "exact_match": float(np.mean(ex)) if ex else float("nan"),
        "mean_iou": float(np.mean(iou)) if iou else float("nan"),
        "distance_matched": float(dm_a.mean()) if len(dm_a) else float("nan"),
        "trips_90pct": float((dm_a >= 0.9).mean()) if len(dm_a) else float("nan"),
    }


def baseline_costs(net: RoadNetwork, kind: str) -> np.ndarray:
    """Turn costs of a baseline: ``"shortest"`` (length of the edge entered [m]) or ``"fastest"`` (free-flow [s])."""
    if kind == "shortest":
        return np.maximum(net.length[net.turn_to], COST_FLOOR)
    if kind == "fastest":
        return np.maximum(net.free_flow_time[net.turn_to], COST_FLOOR)
    raise ValueError(f"unknown baseline {kind!r}, expected 'shortest' or 'fastest'")


# --------------------------------------------------------------------------------------------- demonstrations


def simulate_population(net: RoadNetwork, weights: np.ndarray, n_trips: int, *, seed: int = 0,
                        min_hops: int = 4, origins: np.ndarray | None = None, dests: np.ndarray | None = None,
                        horizon: int | None = None) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """A logit route-choice population: routes sampled from the MaxEnt distribution of a true cost ``weights``.

    Origins and destinations are drawn uniformly among edge pairs at least ``min_hops`` shortest-path turns apart
    (unless given). Returns ``(origins, dests, routes)``. Sampling the same ``origins, dests`` with another
    ``seed`` gives the noise ceiling: the same population routed again.
    """
    rng = np.random.default_rng(seed)
    costs = net.turn_costs(weights)
    if origins is None or dests is None:
        hops = np.ones(net.n_turns)
        o_list, d_list = [], []
        while len(o_list) < n_trips:
            o = rng.integers(0, net.n_states, size=2 * n_trips)
            d = rng.integers(0, net.n_states, size=2 * n_trips)
            dist = csgraph.dijkstra(net.graph(hops), directed=True, indices=np.unique(o))
            row = {v: i for i, v in enumerate(np.unique(o))}
            for a, b in zip(o, d):
                h = dist[row[a], b]
                if np.isfinite(h) and h >= min_hops and len(o_list) < n_trips:
                    o_list.append(a), d_list.append(b)
        origins, dests = np.array(o_list, dtype=np.int64), np.array(d_list, dtype=np.int64)
    samples = sample_routes(net, costs, origins, dests, horizon=horizon, n=1, seed=seed + 1)
    return origins, dests, [s[0] for s in samples]


def routes_to_table(net: RoadNetwork, routes: list[np.ndarray | None], ids: list[str] | None = None,
                    depart: list[Any] | None = None) -> pd.DataFrame:
    """A route table (see :mod:`drive_irl.route_table`) of edge-index routes."""
    from drive_irl.route_table import coerce_routes

    ids = ids or [f"trip{i}" for i in range(len(routes))]
    e = [None if r is None else " ".join(net.edge_ids[k] for k in r) for r in routes]
    df = pd.DataFrame({"id": ids, "edges": e})
    if depart is not None:
        df["depart"] = depart
    return coerce_routes(df)


def predict_table(net: RoadNetwork, costs: np.ndarray, trips: pd.DataFrame, *,
                  search: str = "auto") -> tuple[pd.DataFrame, pd.DataFrame]:
    """Most likely route of every trip of a route table; trips that cannot be predicted go to an error table.

    Returns
    -------
    (routes, errors)
        ``routes``: a route table with one row per predictable input row, ``id``, ``depart``, ``type`` and
        ``attributes`` preserved, ``edges`` the prediction (``from``/``to``/``via`` dropped: the route replaces
        them). ``errors``: columns ``id``, ``from``, ``to``, ``error`` (unknown edge, unreachable destination).
    """
    from drive_irl.route_table import coerce_routes, endpoints

    probs = encode_trips(net, trips)
    orig, dest = endpoints(trips)
    pred, errs = _solve_trips(net, costs, probs, orig, dest, search=search)
    keep = np.flatnonzero([p.error is None for p in probs])
    out = trips.iloc[keep].copy()
    out["edges"] = [" ".join(net.edge_ids[k] for k in pred[i]) for i in keep]
    for c in ("from", "to", "via"):
        out[c] = pd.NA
    errors = pd.DataFrame(errs, columns=["id", "from", "to", "error"])
    return coerce_routes(out.reset_index(drop=True)), errors


def _solve_trips(net: RoadNetwork, costs: np.ndarray, probs: list, orig: Sequence[Any], dest: Sequence[Any], *,
                 search: str) -> tuple[list[np.ndarray | None], list[dict[str, Any]]]:
    """Most likely route of every encodable trip of ``probs``; a trip whose destination cannot be reached gets
    its ``error`` set. Returns ``(pred, errors)``: the route (edge indices) or None per trip, and one
    ``{id, from, to, error}`` per trip that has no route, in input order."""
    ok = np.array([p.error is None for p in probs], dtype=bool)
    o = np.array([p.origin for p in probs], dtype=np.int64)
    d = np.array([p.dest for p in probs], dtype=np.int64)
    pred: list[np.ndarray | None] = [None] * len(probs)
    if ok.any():
        for i, r in zip(np.flatnonzero(ok), most_likely_routes(net, costs, o[ok], d[ok], search=search)):
            pred[i] = r
    errors = []
    for i, p in enumerate(probs):
        if p.error is None and pred[i] is None:
            p.error = f"destination {dest[i]!r} is not reachable from origin {orig[i]!r}"
        if p.error is not None:
            errors.append({"id": p.id, "from": orig[i], "to": dest[i], "error": p.error})
    return pred, errors


def predict_records(net: RoadNetwork, costs: np.ndarray, rows: list[dict[str, Any]], *,
                    search: str = "auto") -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """:func:`predict_table` of rows as from :func:`drive_irl.route_table.read_route_records`, without pandas.

    Returns ``(routes, errors)``: the predictable rows with ``edges`` the prediction and ``from``/``to``/``via``
    cleared, and one ``{id, from, to, error}`` per trip that cannot be predicted, with the same messages.
    """
    orig = [r["from"] if r["from"] is not None else (r["edges"].split()[0] if r["edges"] else None) for r in rows]
    dest = [r["to"] if r["to"] is not None else (r["edges"].split()[-1] if r["edges"] else None) for r in rows]
    probs = encode_endpoints(net, [r["id"] for r in rows], orig, dest)
    pred, errors = _solve_trips(net, costs, probs, orig, dest, search=search)
    ids = net.edge_ids
    routes = [dict(rows[i], edges=" ".join(ids[k] for k in pred[i]), **{"from": None, "to": None, "via": None})
              for i, p in enumerate(probs) if p.error is None]
    return routes, errors


def sample_table(net: RoadNetwork, costs: np.ndarray, trips: pd.DataFrame, *, n: int, seed: int = 0,
                 horizon: int | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Route distributions: ``n`` routes sampled per trip, distinct routes kept with their frequencies.

    Returns ``(routes, errors)`` like :func:`predict_table`; ``routes`` is in the one-row-per-alternative form
    (columns ``alternative`` and ``probability``), which :func:`drive_irl.route_table.write_routes` writes as
    ``<routeDistribution>`` elements.
    """
    from drive_irl.route_table import coerce_routes
    from drive_irl.validate import nonneg_int, positive_int

    positive_int("n", n)
    nonneg_int("seed", seed)
    best, errors = predict_table(net, costs, trips)  # reachability and unknown edges, reported the same way
    idx = net.index
    ok = best["id"].tolist()
    if not ok:
        return best.assign(alternative=pd.Series([], dtype="Int64"), probability=pd.Series([], dtype=float)), errors
    o = np.array([idx[e.split()[0]] for e in best["edges"]])
    d = np.array([idx[e.split()[-1]] for e in best["edges"]])
    samples = sample_routes(net, costs, o, d, horizon=horizon, n=n, seed=seed)
    rows = []
    for i, ss in enumerate(samples):
        keys = [" ".join(net.edge_ids[k] for k in r) for r in ss]
        uniq, counts = np.unique(keys, return_counts=True)
        order = np.argsort(-counts, kind="stable")
        base = best.iloc[i]
        for a, j in enumerate(order):
            row = base.to_dict()
            row.update(edges=uniq[j], alternative=a, probability=counts[j] / n)
            rows.append(row)
    return coerce_routes(pd.DataFrame(rows)), errors


def evaluate_routes(net: RoadNetwork, observed: list[np.ndarray], *, model: Any = None,
                    predicted: list[np.ndarray | None] | None = None) -> dict[str, Any]:
    """Held-out route metrics of a model, of given predictions and of the fastest / shortest paths, in one table.

    Parameters
    ----------
    observed : list of numpy.ndarray
        Held-out routes (edge indices, origin first, destination last).
    model : drive_irl.reward.Reward, optional
        A route reward (linear, deep, RHIP or link-size): reported as ``model`` with the mean log-likelihood
        of the observed routes per route and per decision (turn) and the accuracy of its most likely routes.
    predicted : list, optional
        Routes predicted elsewhere (None where missing), reported as ``predicted``.

    Returns
    -------
    dict
        ``{name: metrics}`` with the keys of :func:`route_metrics`, plus ``mean_log_likelihood`` [nats per
        route] and ``log_likelihood_per_decision`` [nats per turn taken] for the model. The fastest / shortest
        paths are deterministic (log-likelihood -inf off their path), so they have accuracy only.
    """
    from drive_irl.irl.routes import link_size_costs, network_costs

    o = np.array([r[0] for r in observed], dtype=np.int64)
    d = np.array([r[-1] for r in observed], dtype=np.int64)
    res: dict[str, Any] = {}
    if model is not None:
        horizon = model.mdp.get("horizon") if model.mdp else None
        if (model.mdp or {}).get("link_size"):
            ud, C = link_size_costs(model, net, o, d)
            col = np.searchsorted(ud, d)
            ll = np.empty(len(observed))
            ml: list[np.ndarray | None] = [None] * len(observed)
            for m in range(len(ud)):
                sel = np.flatnonzero(col == m)
                ll[sel] = route_log_likelihood(net, C[:, m], [observed[i] for i in sel], horizon=None)
                for i, r in zip(sel, most_likely_routes(net, C[:, m], o[sel], d[sel])):
                    ml[i] = r
        else:
            costs = network_costs(model, net)
            ll = route_log_likelihood(net, costs, observed, horizon=horizon)
            ml = most_likely_routes(net, costs, o, d)
        m = route_metrics(net, observed, ml)
        turns = sum(len(r) - 1 for r in observed)
        m["mean_log_likelihood"] = float(np.mean(ll))
        m["log_likelihood_per_decision"] = float(ll.sum() / max(turns, 1))
        res["model"] = m
    if predicted is not None:
        res["predicted"] = route_metrics(net, observed, predicted)
        res["predicted"]["n_ids_without_prediction"] = int(sum(p is None for p in predicted))
    for kind in ("fastest", "shortest"):
        res[f"baseline_{kind}"] = route_metrics(net, observed, most_likely_routes(net, baseline_costs(net, kind), o, d))
    return res
