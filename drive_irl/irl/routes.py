"""MaxEnt route IRL and its receding-horizon hybrid (RHIP): link-additive route costs learned from observed routes.

Papers: Ziebart, Maas, Bagnell & Dey (2008), "Maximum Entropy Inverse Reinforcement Learning", AAAI -- and the
PROCAB taxi-driver study (Ziebart et al. 2008, "Navigate Like a Cabbie", UbiComp); Barnes, Abueg, Lange, Deeds,
Trader, Molitor, Wulfmeier & O'Banion (2023), "Massively Scalable Inverse Reinforcement Learning in Google
Maps", arXiv:2305.11290 (RHIP); Wulfmeier, Ondruska & Posner (2015), "Maximum Entropy Deep IRL" for the deep
variant.

Model: a route's cost is the sum of its turns' costs ``c_t = features[t] @ w`` with ``w >= 0`` (features are
non-negative, so costs are and Dijkstra applies). With horizon H the objective per trip from origin o to
destination d along route r is

    loss_i(w) = cost_w(r) - V^(H)_w(o; d)  >= 0,

where ``V^(H)`` is the cost-to-go after H soft backups of the shortest-path cost (see :mod:`drive_irl.mdp.roads`):
H = None is MaxEnt (``loss_i`` is then the negative log-likelihood of the route), H = 0 is max-margin planning
without margin (cost above the shortest path). The loss is convex in w; its gradient is the observed feature
count minus the expected count under the RHIP policy (soft for H steps, then shortest path). The fit minimises
``mean_i loss_i + l2 / 2 * |w|^2`` with L-BFGS-B under ``w >= 0``.

Trips are grouped by destination and batches of destinations are solved together (dense (S, M) value arrays);
each batch is independent, so batches can run on a dask.distributed cluster (``client=``).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.features.road_tables import LINK_SIZE_SPEC
from drive_irl.mdp import recursive_logit as rl
from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork, RouteError, rhip_backward, rhip_forward
from drive_irl.networks import route_mlp
from drive_irl.reward import Reward
from drive_irl.route_costs import check_model_network, network_costs

#: MaxEnt solvers of :func:`route_objective` / :func:`fit_routes` (``horizon=None``): the recursive logit's
#: linear system by sparse LU ("linear") or by ILU-preconditioned iteration ("linear-iterative", for networks whose
#: LU fill does not fit in memory), or soft value iteration (the former method).
SOLVERS = ("linear", "linear-iterative", "value-iteration")
_LINEAR_BACKEND = {"linear": "auto", "linear-iterative": "iterative"}

__all__ = [
    "SOLVERS",
    "RouteDemos",
    "RouteFit",
    "check_model_network",
    "destination_subsample",
    "fit_routes",
    "fit_routes_deep",
    "link_size_attribute",
    "link_size_costs",
    "network_costs",
    "prepare_demos",
    "route_objective",
]


@dataclass
class RouteDemos:
    """Observed routes encoded on a network.

    Attributes
    ----------
    ids : list of str, length N
    origin, dest : numpy.ndarray of int64, shape (N,)
        First and last edge of each route.
    turn_counts : numpy.ndarray, shape (T,)
        How often each turn was taken, summed over routes.
    routes : list of numpy.ndarray
        Edge (state) indices of each route.
    """

    ids: list[str]
    origin: np.ndarray
    dest: np.ndarray
    turn_counts: np.ndarray
    routes: list[np.ndarray]

    def __len__(self) -> int:
        return len(self.ids)


def prepare_demos(net: RoadNetwork, table: pd.DataFrame, *, source: str | None = None) -> RouteDemos:
    """Encode a route table (rows with ``edges``) on the network.

    Raises
    ------
    RouteError
        If a row has no route, or a route has an unknown edge or a gap (vehicle and edge pair named).
    """
    src = source or table.attrs.get("source", "routes")
    ids, o, d, routes = [], [], [], []
    counts = np.zeros(net.n_turns)
    for vid, e in zip(table["id"], table["edges"]):
        if pd.isna(e) or not str(e).split():
            raise RouteError(f"{src}: vehicle {vid!r} has no route (edges); route IRL needs observed routes")
        s, t = net.encode_route(str(e).split(), vehicle=str(vid), source=src)
        ids.append(str(vid))
        o.append(s[0])
        d.append(s[-1])
        routes.append(s)
        if len(t):
            counts += np.bincount(t, minlength=net.n_turns)
    if not ids:
        raise RouteError(f"{src}: no routes to learn from")
    return RouteDemos(ids, np.array(o, dtype=np.int64), np.array(d, dtype=np.int64), counts, routes)


def _batches(demos: RouteDemos, batch_size: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """``(dests (M,), origins of the batch's trips, column of each trip)`` per batch of destinations."""
    ud, col = np.unique(demos.dest, return_inverse=True)
    out = []
    for b0 in range(0, len(ud), batch_size):
        sel = (col >= b0) & (col < b0 + batch_size)
        out.append((ud[b0:b0 + batch_size], demos.origin[sel], col[sel] - b0))
    return out


def batch_terms(net: RoadNetwork, costs: np.ndarray, batch: tuple, horizon: int | None,
                max_iter: int = 500, tol: float = 1e-6, solver: str = "linear") -> tuple[float, np.ndarray, bool]:
    """For one destination batch: ``sum_i V^(H)(o_i)``, the expected turn visits (T,), and convergence.

    A plain function of arrays (no closures) so that dask can ship it to a worker. With ``horizon=None`` and
    ``solver="linear"`` the batch factorises its own ``I - M`` (:mod:`drive_irl.mdp.recursive_logit`);
    :func:`route_objective` shares one factor between the batches instead when it runs locally.
    """
    dests, orig, col = batch
    if horizon is None and solver in _LINEAR_BACKEND:
        vsum, D = rl.batch_gradient_terms(rl.factorize(net, costs, backend=_LINEAR_BACKEND[solver]), dests, orig, col)
        return vsum, D, True
    back = rhip_backward(net, costs, dests, horizon=horizon, max_iter=max_iter, origins=orig, origin_cols=col, tol=tol)
    p0 = np.zeros((net.n_states, len(dests)))
    np.add.at(p0, (orig, col), 1.0)
    D = rhip_forward(net, costs, back, p0, max_iter=max_iter, tol=min(1e-9, tol * 1e-3))
    v = back.soft_at(orig, col)
    if not np.isfinite(v).all():
        raise RouteError("a demonstrated destination is unreachable under the model (network changed?)")
    return float(v.sum()), D, bool(back.converged)


def route_objective(
    net: RoadNetwork,
    demos: RouteDemos,
    costs: np.ndarray,
    *,
    horizon: int | None,
    batch_size: int = 64,
    client: Any = None,
    net_future: Any = None,
    max_iter: int = 500,
    tol: float = 1e-6,
    solver: str = "linear",
) -> tuple[float, np.ndarray, bool]:
    """Mean RHIP loss over the demonstrations and its gradient with respect to the turn costs.

    Parameters
    ----------
    solver : {"linear", "linear-iterative", "value-iteration"}
        MaxEnt (``horizon=None``) only: ``"linear"`` solves the recursive logit's sparse linear system with one
        LU factor shared by every destination (:mod:`drive_irl.mdp.recursive_logit`); ``"linear-iterative"`` the
        same system with an incomplete LU and iterative refinement (less memory; the same values to ~1e-13,
        relative); ``"value-iteration"``
        iterates soft backups to a sup-change below ``tol`` (at most ``max_iter`` sweeps), the former method.

    Returns
    -------
    loss : float
        ``mean_i (cost(r_i) - V^(H)(o_i; d_i))``.
    grad_costs : numpy.ndarray, shape (T,)
        ``(turn_counts - expected visits) / N``: the gradient of ``loss`` with respect to ``costs``.
    converged : bool
        Whether every MaxEnt backward pass converged (always True for finite H).
    """
    if solver not in SOLVERS:
        raise RouteFitError(f"solver: expected one of {list(SOLVERS)}, got {solver!r}")
    batches = _batches(demos, batch_size)
    if client is None and horizon is None and solver in _LINEAR_BACKEND:
        # one factor for every destination batch of this cost vector
        fac = rl.factorize(net, costs, backend=_LINEAR_BACKEND[solver])
        parts = [(*rl.batch_gradient_terms(fac, *b), True) for b in batches]
    elif client is None:
        parts = [batch_terms(net, costs, b, horizon, max_iter, tol, solver) for b in batches]
    else:
        futs = client.map(batch_terms, [net_future] * len(batches), [costs] * len(batches), batches,
                          [horizon] * len(batches), [max_iter] * len(batches), [tol] * len(batches),
                          [solver] * len(batches), pure=False)
        parts = client.gather(futs)
    vsum = sum(p[0] for p in parts)
    D = sum(p[1] for p in parts)
    N = len(demos)
    loss = (float(demos.turn_counts @ costs) - vsum) / N
    return loss, (demos.turn_counts - D) / N, all(p[2] for p in parts)


@dataclass
class RouteFit:
    """Result of :func:`fit_routes`: the reward (``kind="route"``, weights are costs per feature unit), the
    training curve (one row per L-BFGS iteration: ``iteration, loss, objective, grad_norm, seconds``) and
    diagnostics."""

    reward: Reward
    curve: pd.DataFrame
    diagnostics: dict[str, Any] = field(default_factory=dict)


#: Destinations of the warm-start subsample of :func:`fit_routes` (one block solve of this many columns).
WARM_START_DESTINATIONS = 256
#: Above this many destinations :func:`fit_routes` warm-starts MaxEnt from a subsample fit by default.
WARM_START_MIN_DESTINATIONS = 1000


def destination_subsample(net: RoadNetwork, demos: RouteDemos, n_destinations: int) -> RouteDemos:
    """The trips to every k-th destination (sorted edge index), about ``n_destinations`` of them.

    Sampling whole destinations (not trips) is what makes the subsample cheap: an evaluation costs two solves
    per destination.
    """
    ud = np.unique(demos.dest)
    k = max(1, -(-len(ud) // n_destinations))
    keep = np.isin(demos.dest, ud[::k])
    idx = np.flatnonzero(keep)
    counts = np.zeros_like(demos.turn_counts)
    routes = [demos.routes[i] for i in idx]
    for r in routes:
        if len(r) > 1:
            np.add.at(counts, net.turn_index(r[:-1], r[1:]), 1.0)
    return RouteDemos([demos.ids[i] for i in idx], demos.origin[idx], demos.dest[idx], counts, routes)


def _initial_weights(net: RoadNetwork) -> np.ndarray:
    """Fastest-path costs scaled to about 2 per turn: high enough that MaxEnt's partition function is finite."""
    w = np.zeros(len(net.feature_specs))
    names = net.feature_names
    k = next((names.index(n) for n in ("free_flow_time", "travel_time", "length") if n in names), 0)
    mean = float(net.features[:, k].mean()) or 1.0
    if "link_constant" in names and names[k] != "link_constant":
        # table networks: half of the 2 per turn from the link constant, so that short links still cost >= 1
        w[k] = 1.0 / mean
        w[names.index("link_constant")] = 1.0
    else:
        w[k] = 2.0 / mean
    return w


def _check_fit_options(**opts: Any) -> None:
    """Numeric options of the route fits: finite, in range (a negative l2 rewards huge costs: ~1e20)."""
    from drive_irl.validate import finite_float, nonneg_int, positive_int

    try:
        for name, v in opts.items():
            if name in ("l2", "weight_decay"):
                finite_float(name, v, min=0.0)
            elif name in ("tol", "lr"):
                finite_float(name, v, min=0.0, min_open=True)
            elif name == "max_backoffs":
                nonneg_int(name, v)
            else:
                positive_int(name, v)
    except DriveIRLError as exc:
        raise RouteFitError(str(exc)) from None


def fit_routes(
    net: RoadNetwork,
    demos: RouteDemos | pd.DataFrame,
    *,
    horizon: int | None = None,
    l2: float = 1e-3,
    max_iter: int = 60,
    tol: float = 1e-7,
    w0: np.ndarray | None = None,
    batch_size: int = 64,
    client: Any = None,
    progress: Callable[[int, float], None] | None = None,
    soft_max_iter: int = 500,
    solver: str = "linear",
    link_size: bool = False,
    warm_start: bool | None = None,
) -> RouteFit:
    """Learn route-cost weights from observed routes (MaxEnt for ``horizon=None``, RHIP for a finite H).

    Parameters
    ----------
    net : RoadNetwork
    demos : RouteDemos or route table
        Observed routes with known origin (first edge) and destination (last edge).
    horizon : int or None
        RHIP horizon H (turns of stochastic planning from the origin); None: MaxEnt (H = infinity).
    l2 : float
        L2 regularisation strength on the weights (per trip).
    max_iter : int
        L-BFGS-B iterations.
    batch_size : int
        Destinations solved together (memory is about ``8 * S * batch_size * (H + 2)`` bytes).
    client : dask.distributed.Client, optional
        Solve destination batches on a cluster.
    progress : callable, optional
        ``progress(iteration, loss)`` after each iteration (the CLI's progress bar).
    solver : {"linear", "linear-iterative", "value-iteration"}
        How MaxEnt (``horizon=None``) computes the partition function and expected visits: ``"linear"`` (default)
        solves the recursive logit's sparse linear system, one LU factor per iteration for every destination
        (Fosgerau et al. 2013); ``"linear-iterative"`` solves it with an incomplete LU and iterative refinement
        (for networks whose LU fill does not fit in memory); ``"value-iteration"`` iterates soft backups (at most ``soft_max_iter``), the
        baseline. Ignored for a finite horizon.
    link_size : bool
        Add the link-size attribute of Fosgerau et al. (2013) as a cost feature ``link_size``: for each
        destination, the expected number of entries of each link by that destination's trips under the base
        (starting-weight, fastest-path-like) logit -- large on links that many overlapping paths share. Its
        weight is >= 0 like the others. Costs then depend on the destination, so each destination gets its own
        factorisation (MaxEnt, linear solver only). See :func:`link_size_attribute`.
    warm_start : bool or None
        First fit the trips of a subsample of about :data:`WARM_START_DESTINATIONS` destinations (every k-th),
        and start the full fit from its weights: each of its evaluations costs a fraction of a full one
        (the cost grows with the destinations), and the full fit then needs fewer iterations. It changes the
        path to the optimum, not the optimum (the objective is convex). None (default): on for MaxEnt with the
        linear solver and more than :data:`WARM_START_MIN_DESTINATIONS` destinations when ``w0`` is not given.
        Recorded in ``diagnostics["warm_start"]``.

    Returns
    -------
    RouteFit

    Raises
    ------
    RouteError
        For routes that do not fit the network.

    Examples
    --------
    >>> from drive_irl.mdp.roads import road_network
    >>> from drive_irl.route_table import read_routes
    >>> net = road_network("scenarios/routes/grid.net.xml")  # doctest: +SKIP
    >>> fit = fit_routes(net, read_routes("scenarios/routes/train.rou.xml"))  # doctest: +SKIP
    >>> fit.reward.weight_dict()  # doctest: +SKIP
    """
    if horizon is not None and horizon < 1:
        raise RouteFitError("horizon 0 (max-margin planning without a margin) is minimised by zero costs; use H >= 1 or None")
    _check_fit_options(l2=l2, max_iter=max_iter, batch_size=batch_size, tol=tol, soft_max_iter=soft_max_iter)
    if solver not in SOLVERS:
        raise RouteFitError(f"solver: expected one of {list(SOLVERS)}, got {solver!r}")
    if not isinstance(demos, RouteDemos):
        demos = prepare_demos(net, demos)
    if link_size:
        if horizon is not None or solver != "linear":
            raise RouteFitError("link_size needs MaxEnt with the linear solver (horizon=None, solver='linear')")
        return _fit_link_size(net, demos, l2=l2, max_iter=max_iter, tol=tol, w0=w0, progress=progress)
    X = net.features
    w = _initial_weights(net) if w0 is None else np.asarray(w0, dtype=float).copy()
    n_dest = len(np.unique(demos.dest))
    if warm_start is None:
        warm_start = (horizon is None and solver in _LINEAR_BACKEND and w0 is None and client is None
                      and n_dest > WARM_START_MIN_DESTINATIONS)
    warm: dict[str, Any] | None = None
    if warm_start:
        t = time.perf_counter()
        sub = destination_subsample(net, demos, WARM_START_DESTINATIONS)
        pre = fit_routes(net, sub, horizon=horizon, l2=l2, max_iter=max_iter, tol=tol, w0=w0, batch_size=batch_size,
                         client=client, soft_max_iter=soft_max_iter, solver=solver, warm_start=False)
        warm = {"trips": len(sub), "destinations": pre.diagnostics["n_destinations"],
                "iterations": pre.diagnostics["iterations"], "evaluations": pre.diagnostics["evaluations"],
                "seconds": time.perf_counter() - t, "weights": pre.reward.weights.tolist()}
    net_future = client.scatter(net, broadcast=True) if client is not None else None
    rows: list[dict[str, Any]] = []
    state = {"evals": 0, "converged": True, "eval_seconds": 0.0, "last": None, "diverged": 0}
    t0 = time.perf_counter()

    def fun(wv: np.ndarray) -> tuple[float, np.ndarray]:
        memo = state.get("memo")
        if memo is not None and np.array_equal(memo[0], wv):
            # L-BFGS-B evaluates the start point again, and the fit re-reads the final point: one solve each
            state["last"] = memo[3]
            return memo[1], memo[2].copy()
        t = time.perf_counter()
        costs = np.maximum(X @ wv, COST_FLOOR)
        try:
            loss, gc, conv = route_objective(net, demos, costs, horizon=horizon, batch_size=batch_size,
                                             client=client, net_future=net_future, max_iter=soft_max_iter,
                                             solver=solver)
        except rl.PathSumDivergence:
            if state["evals"] == 0:
                raise
            # a line-search trial beyond the region of finite path sums: the negative log-likelihood there is
            # +inf (the partition function diverges), which L-BFGS-B answers by shortening the step
            state["evals"] += 1
            state["diverged"] += 1
            return float("inf"), np.zeros_like(wv)
        state["evals"] += 1
        state["converged"] &= conv
        state["eval_seconds"] += time.perf_counter() - t
        state["last"] = (loss, conv)
        obj = loss + 0.5 * l2 * float(wv @ wv)
        grad = X.T @ gc + l2 * wv
        state["memo"] = (wv.copy(), obj, grad.copy(), state["last"])
        return obj, grad

    def callback(wv: np.ndarray) -> None:
        loss, _ = state["last"]
        obj = loss + 0.5 * l2 * float(wv @ wv)
        rows.append({"iteration": len(rows) + 1, "loss": loss, "objective": obj, "grad_norm": float("nan"),
                     "seconds": time.perf_counter() - t0})
        if progress is not None:
            progress(len(rows), loss)

    if warm is not None:
        try:
            obj0, g0 = fun(np.asarray(warm["weights"]))
            w = np.asarray(warm["weights"])
        except rl.PathSumDivergence:  # the subsample's optimum is outside the full problem's finite region
            warm["diverged"] = True
            state["evals"] = 0
    for doubling in range(31):
        if state["evals"]:  # the warm start was evaluated
            break
        try:
            obj0, g0 = fun(w)
            break
        except rl.PathSumDivergence:
            # the starting costs are too small for the network's cycles (short links, dense junctions): the
            # MaxEnt path sums diverge, so scale the start up until they are finite
            if doubling == 30 or w0 is not None:
                raise
            w = 2.0 * w
            state["evals"] = 0
    state["initial_doublings"] = doubling
    rows.append({"iteration": 0, "loss": state["last"][0], "objective": obj0, "grad_norm": float(np.linalg.norm(g0)),
                 "seconds": time.perf_counter() - t0})
    from scipy.optimize import minimize  # here: importing scipy.optimize costs `routes predict` a second

    res = minimize(fun, w, jac=True, method="L-BFGS-B", bounds=[(0.0, None)] * len(w), callback=callback,
                   options={"maxiter": max_iter, "ftol": tol, "gtol": 1e-6})
    w = res.x
    final_obj, final_g = fun(w)
    curve = pd.DataFrame(rows)
    diag = {
        "optimizer": "L-BFGS-B", "message": str(res.message), "success": bool(res.success), "iterations": int(res.nit),
        "evaluations": state["evals"], "seconds_per_evaluation": state["eval_seconds"] / max(state["evals"], 1),
        "final_loss": state["last"][0], "final_objective": final_obj,
        "projected_grad_norm": float(np.linalg.norm(np.where((w <= 0) & (final_g > 0), 0.0, final_g))),
        "maxent_converged": bool(state["last"][1]), "solver": solver if horizon is None else "rhip",
        "diverged_evaluations": state["diverged"], "initial_weight_doublings": state["initial_doublings"],
        "n_trips": len(demos), "n_destinations": n_dest,
        "warm_start": None if warm is None else {k: v for k, v in warm.items() if k != "weights"},
    }
    reward = make_reward(net, w, method="rhip" if horizon is not None else "maxent", horizon=horizon, l2=l2,
                         diagnostics=diag, curve=curve)
    return RouteFit(reward, curve, diag)


def make_reward(net: RoadNetwork, w: np.ndarray, *, method: str, horizon: int | None, l2: float,
                diagnostics: dict | None = None, curve: pd.DataFrame | None = None, network: dict | None = None,
                link_size: dict | None = None) -> Reward:
    """Wrap route-cost weights as a :class:`Reward` (``kind="route"``) that records how to rebuild the features.

    A table network's reward also records, per feature, its name, table, column and unit
    (``mdp.feature_sources``) and the tables it came from (``provenance``).
    """
    specs = list(net.feature_specs)
    if link_size is not None:
        specs.append(LINK_SIZE_SPEC)
    prov = {"method": method, "paper": "Ziebart et al. 2008; Barnes et al. 2023 (RHIP)"
            + ("; Fosgerau, Frejinger & Karlstrom 2013 (recursive logit, link size)" if link_size else ""),
            "horizon": horizon, "l2": l2, "net": net.meta.get("net")}
    mdp = {"type": "road", "vclass": net.meta.get("vclass"), "classes": net.meta.get("classes"),
           "junction_types": net.meta.get("junction_types"), "user_columns": net.meta.get("user_columns", []),
           "n_edge_features": net.n_edge_features, "cost_floor": COST_FLOOR, "horizon": horizon,
           "sign": "weights are costs per feature unit (reward = -cost)"}
    if net.meta.get("source") == "tables":
        prov.update({k: net.meta.get(k) for k in ("links", "turns", "nodes")})
        mdp.update({"network": "tables", "features": list(net.meta.get("features", net.feature_names)),
                    "feature_sources": net.meta.get("feature_sources"), "derived": net.meta.get("derived")})
    if link_size is not None:
        mdp["link_size"] = link_size
    return Reward(
        kind="route",
        features=specs,
        weights=np.asarray(w, dtype=float),
        provenance=prov,
        mdp=mdp,
        network=network,
        extra={"diagnostics": diagnostics or {}, "training_curve": [] if curve is None else curve.to_dict("records")},
    )


# ------------------------------------------------------------------------------------------ link-size attribute


def link_size_attribute(net: RoadNetwork, base_costs: np.ndarray, origins: np.ndarray, dests: np.ndarray,
                        *, batch_size: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """The link-size attribute per destination: ``LS[a, m]``, shape (S, M), with the destinations (M,).

    ``LS[a, m]`` is the expected number of times a trip to ``dests[m]`` (from that destination's origins, mean
    over its trips) enters link ``a`` under MaxEnt with ``base_costs`` -- the recursive logit of Fosgerau,
    Frejinger & Karlstrom (2013), Section 4, computes the attribute from link flows of a base model in the same
    way. Links shared by many of the paths to a destination get values near 1, links of one path among many
    near 0.
    """
    origins = np.asarray(origins, dtype=np.int64)
    ud, col = np.unique(np.asarray(dests, dtype=np.int64), return_inverse=True)
    fac = rl.factorize(net, base_costs)
    LS = np.zeros((net.n_states, len(ud)))
    for b0 in range(0, len(ud), batch_size):
        sel = (col >= b0) & (col < b0 + batch_size)
        db = ud[b0:b0 + batch_size]
        _, Dt = rl.batch_gradient_terms(fac, db, origins[sel], col[sel] - b0, per_destination=True)
        n = np.bincount(col[sel] - b0, minlength=len(db)).astype(float)
        LS[:, b0:b0 + len(db)] = (net.incidence_to @ Dt) / n[None, :]
    return ud, LS


def link_size_costs(reward: Reward, net: RoadNetwork, origins: np.ndarray, dests: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Per-destination turn costs (T, M) of a link-size model, for the distinct ``dests`` (M,) it returns."""
    info = (reward.mdp or {}).get("link_size")
    if not info:
        raise RouteError("reward has no link-size attribute (field 'mdp.link_size')")
    k = len(net.feature_specs)
    base = net.turn_costs(np.asarray(info["base_weights"], dtype=float))
    ud, LS = link_size_attribute(net, base, origins, dests)
    w = np.asarray(reward.weights, dtype=float)
    c = np.maximum(net.features @ w[:k], COST_FLOOR)[:, None] + w[k] * LS[net.turn_to]
    return ud, c


def _fit_link_size(net: RoadNetwork, demos: RouteDemos, *, l2: float, max_iter: int, tol: float,
                   w0: np.ndarray | None, progress: Callable[[int, float], None] | None) -> RouteFit:
    """MaxEnt with the link-size attribute: one factorisation per destination (costs depend on it)."""
    from scipy.optimize import minimize  # lazily, as in fit_routes

    X = net.features
    K = X.shape[1]
    base_w = _initial_weights(net)
    base = net.turn_costs(base_w)
    for _ in range(30):  # the base model itself needs finite path sums (as in fit_routes' start)
        try:
            ud, LS = link_size_attribute(net, base, demos.origin, demos.dest)
            break
        except rl.PathSumDivergence:
            base_w, base = 2.0 * base_w, 2.0 * base
    col = np.searchsorted(ud, demos.dest)
    groups = [np.flatnonzero(col == m) for m in range(len(ud))]
    counts = np.zeros((net.n_turns, len(ud)))
    for i, r in enumerate(demos.routes):
        if len(r) > 1:
            np.add.at(counts[:, col[i]], net.turn_index(r[:-1], r[1:]), 1.0)
    LS_t = LS[net.turn_to]  # (T, M): the link-size feature of each turn, per destination
    N = len(demos)
    state = {"evals": 0, "last": None, "diverged": 0}
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()

    def fun(wv: np.ndarray) -> tuple[float, np.ndarray]:
        base_c = np.maximum(X @ wv[:K], COST_FLOOR)
        loss, g_c, g_ls = 0.0, np.zeros(net.n_turns), 0.0
        try:
            for m, sel in enumerate(groups):
                c = base_c + wv[K] * LS_t[:, m]
                fac = rl.factorize(net, c, many_columns=False)
                vsum, D = rl.batch_gradient_terms(fac, ud[m:m + 1], demos.origin[sel], np.zeros(len(sel), np.int64))
                diff = counts[:, m] - D
                loss += float(counts[:, m] @ c) - vsum
                g_c += diff
                g_ls += float(LS_t[:, m] @ diff)
        except rl.PathSumDivergence:
            if state["evals"] == 0:
                raise
            state["diverged"] += 1
            return float("inf"), np.zeros_like(wv)
        state["evals"] += 1
        state["last"] = loss / N
        g = np.concatenate([X.T @ g_c, [g_ls]]) / N + l2 * wv
        return loss / N + 0.5 * l2 * float(wv @ wv), g

    w = np.concatenate([base_w if w0 is None else np.asarray(w0, dtype=float)[:K], [0.0]])
    if w0 is not None and len(w0) == K + 1:
        w[K] = float(w0[K])
    obj0, g0 = fun(w)
    rows.append({"iteration": 0, "loss": state["last"], "objective": obj0, "grad_norm": float(np.linalg.norm(g0)),
                 "seconds": time.perf_counter() - t0})

    def callback(wv: np.ndarray) -> None:
        rows.append({"iteration": len(rows), "loss": state["last"], "objective": state["last"] + 0.5 * l2 * float(wv @ wv),
                     "grad_norm": float("nan"), "seconds": time.perf_counter() - t0})
        if progress is not None:
            progress(len(rows) - 1, state["last"])

    res = minimize(fun, w, jac=True, method="L-BFGS-B", bounds=[(0.0, None)] * len(w), callback=callback,
                   options={"maxiter": max_iter, "ftol": tol, "gtol": 1e-6})
    final_obj, _ = fun(res.x)
    curve = pd.DataFrame(rows)
    diag = {"optimizer": "L-BFGS-B", "message": str(res.message), "success": bool(res.success),
            "iterations": int(res.nit), "evaluations": state["evals"], "final_loss": state["last"],
            "final_objective": final_obj, "solver": "linear, one factorisation per destination",
            "diverged_evaluations": state["diverged"], "n_trips": N, "n_destinations": len(ud),
            "seconds": time.perf_counter() - t0}
    reward = make_reward(net, res.x, method="maxent_link_size", horizon=None, l2=l2, diagnostics=diag, curve=curve,
                         link_size={"base_weights": base_w.tolist(),
                                    "definition": "expected entries per trip to the destination under the base "
                                                  "weights (MaxEnt), from the trips' own origins"})
    return RouteFit(reward, curve, diag)


# --------------------------------------------------------------------------------------------- deep variant

#: :func:`fit_routes_deep` retakes (at half the learning rate) an Adam step that raises the loss by more than
#: this fraction of the last accepted loss.
DEEP_MAX_INCREASE = 0.1
#: After each accepted step a backed-off learning rate grows by this factor, up to the one asked for.
DEEP_LR_GROWTH = 1.25


def fit_routes_deep(
    net: RoadNetwork,
    demos: RouteDemos | pd.DataFrame,
    *,
    horizon: int | None = None,
    hidden: int = 32,
    epochs: int = 60,
    lr: float = 1e-2,
    weight_decay: float = 1e-4,
    seed: int = 0,
    batch_size: int = 64,
    init: str = "safe",
    max_backoffs: int = 30,
    progress: Callable[[int, float], None] | None = None,
) -> tuple[Reward, pd.DataFrame, Any]:
    """Deep MaxEnt / RHIP (Wulfmeier et al. 2015): a torch MLP maps a turn's features to its cost (softplus >= 0).

    The loss's gradient with respect to each turn cost is ``(observed - expected visits) / N`` (from the same
    batched passes as :func:`fit_routes`); it is back-propagated through the network with Adam.

    MaxEnt's objective is finite only where the costs are large enough for the network's cycles (the path sums
    converge); an Adam step can leave that region (seen on Beijing's cycles of short links). Training is therefore
    guarded: when an evaluation diverges (:class:`~drive_irl.mdp.recursive_logit.PathSumDivergence`) or gives a
    non-finite loss or gradient, the network and the optimiser's moments are restored to the last finite point
    and the step is retaken with half the learning rate; the finite region is open, so a short enough step from a
    finite point is finite. Each accepted step lets a backed-off rate grow again by :data:`DEEP_LR_GROWTH`, up to
    ``lr`` (the "bold driver" of Battiti 1989): with halvings only, the rate collapsed to 1e-10 on Beijing
    within 20 epochs and training stalled. A step that raises the loss by more than
    :data:`DEEP_MAX_INCREASE` (relative) is retaken the same way: the loss is full-batch and deterministic, so
    such a jump is a step too long (the oscillation of a too-large Adam learning rate, which on MaxEnt usually
    comes before the step out of the finite region). Gradient clipping would not do this: Adam's step is about
    ``lr`` per parameter whatever the gradient's scale. Each back-off is recorded (``curve["lr"]``,
    ``reward.extra["diagnostics"]["backoffs"]``).

    Parameters
    ----------
    init : {"safe", "linear"}
        Starting costs. ``"safe"``: the network's output is scaled to the fastest-path-like costs of
        :func:`fit_routes`' start (doubled until MaxEnt's path sums are finite). ``"linear"``: first fit linear
        MaxEnt / RHIP (:func:`fit_routes`, same horizon) and regress the network onto its turn costs, so that
        the deep model starts at (about) the linear optimum and its epochs refine it.
    max_backoffs : int
        Learning-rate halvings allowed in a row (for one step) before the fit gives up with
        :class:`RouteFitError` (0: none, the first rejected step is an error).

    Returns
    -------
    (reward, curve, model)
        ``reward.network`` holds the architecture and feature scaling; save the state dict with
        :func:`save_deep` (the CLI does). ``reward.weights`` are the least-squares linear summary of the learned
        costs (for reading, not for prediction). ``curve`` has one row per epoch: ``iteration, loss, converged,
        lr, backoffs, seconds``.

    Raises
    ------
    RouteFitError
        For bad options, or when ``max_backoffs`` halvings did not give a finite step.
    PathSumDivergence
        If no start with finite path sums was found.
    """
    import copy

    import torch

    if horizon is not None and horizon < 1:
        raise RouteFitError("horizon must be >= 1 or None")
    if init not in ("safe", "linear"):
        raise RouteFitError(f"init: expected 'safe' or 'linear', got {init!r}")
    _check_fit_options(hidden=hidden, epochs=epochs, lr=lr, weight_decay=weight_decay, batch_size=batch_size,
                       max_backoffs=max_backoffs)

    if not isinstance(demos, RouteDemos):
        demos = prepare_demos(net, demos)
    torch.manual_seed(seed)
    scale = np.maximum(net.features.max(axis=0), 1e-9)
    X = torch.as_tensor(net.features / scale, dtype=torch.float32)
    model = route_mlp(X.shape[1], hidden)
    t0 = time.perf_counter()
    init_info: dict[str, Any] = {"init": init}
    if init == "linear":
        lin_fit = fit_routes(net, demos, horizon=horizon, batch_size=batch_size)
        target = np.maximum(net.features @ lin_fit.reward.weights, COST_FLOOR)
        cost_scale = float(target.mean()) / float(np.log(2.0))  # softplus(0) = log 2: mean cost at zero output
        init_info.update(linear_final_loss=lin_fit.diagnostics["final_loss"],
                         linear_evaluations=lin_fit.diagnostics["evaluations"],
                         regression_rmse=_regress_costs(model, X, target / cost_scale, seed=seed) * cost_scale)
    else:
        # start near the fastest-path costs used by the linear fit, so MaxEnt's values are finite from the start
        cost_scale = float(np.mean(net.features @ _initial_weights(net))) / float(np.log(2.0))
    if horizon is None:
        # as in fit_routes: where the start's path sums diverge (cycles of short links), scale the start up
        for doubling in range(31):
            with torch.no_grad():
                c0 = np.maximum((model(X).squeeze(1) * cost_scale).double().numpy(), COST_FLOOR)
            try:
                route_objective(net, demos, c0, horizon=None, batch_size=batch_size)
                break
            except rl.PathSumDivergence:
                if doubling == 30:
                    raise
                cost_scale *= 2.0
        init_info["start_doublings"] = doubling
    init_info["seconds"] = time.perf_counter() - t0
    opt = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=weight_decay)
    rows = []
    saved = None  # (network state, optimiser state, cost gradient) at the last finite point
    backoffs, run, ep, cur_lr = 0, 0, 0, lr  # back-offs in all, and in a row (at this step)
    t0 = time.perf_counter()
    while True:
        c_t = model(X).squeeze(1) * cost_scale
        costs = np.maximum(c_t.detach().double().numpy(), COST_FLOOR)
        try:
            loss, gc, conv = route_objective(net, demos, costs, horizon=horizon, batch_size=batch_size)
            finite = bool(np.isfinite(loss) and np.isfinite(gc).all())
            # full batch, so the loss is deterministic: a jump up is a step too long, not noise
            ok = finite and (saved is None or loss <= saved[3] + DEEP_MAX_INCREASE * abs(saved[3]))
        except rl.PathSumDivergence:
            if saved is None:
                raise
            finite = ok = False
        if ok:
            rows.append({"iteration": ep, "loss": loss, "converged": conv, "lr": cur_lr, "backoffs": backoffs,
                         "seconds": time.perf_counter() - t0})
            if progress is not None:
                progress(ep, loss)
            if ep == epochs:
                break
            saved = (copy.deepcopy(model.state_dict()), copy.deepcopy(opt.state_dict()), gc, loss)
            ep, run = ep + 1, 0
            if cur_lr < lr:  # bold driver: recover after back-offs, so that the step size does not collapse
                cur_lr = min(lr, cur_lr * DEEP_LR_GROWTH)
                for g in opt.param_groups:
                    g["lr"] = cur_lr
        else:
            if saved is None:
                raise RouteFitError("deep route fit: the starting costs give a non-finite loss or gradient")
            backoffs, run = backoffs + 1, run + 1
            if run > max_backoffs:
                raise RouteFitError(f"deep route fit: epoch {ep} found no acceptable step (finite MaxEnt path "
                                    f"sums, loss not up by > {DEEP_MAX_INCREASE:.0%}) after {max_backoffs} "
                                    f"learning-rate halvings (lr now {cur_lr:.3g}); use a finite horizon or larger "
                                    "starting costs")
            # back to the last finite point, and retake its step at half the learning rate
            model.load_state_dict(saved[0])
            opt.load_state_dict(saved[1])
            cur_lr *= 0.5
            for g in opt.param_groups:
                g["lr"] = cur_lr
            gc = saved[2]
            c_t = model(X).squeeze(1) * cost_scale
        opt.zero_grad()
        (c_t * torch.as_tensor(gc, dtype=torch.float32)).sum().backward()
        opt.step()
    curve = pd.DataFrame(rows)
    lin, *_ = np.linalg.lstsq(net.features, costs, rcond=None)
    diag = {"optimizer": "Adam", "epochs": epochs, "lr": lr, "final_lr": cur_lr, "backoffs": backoffs,
            "final_loss": float(curve["loss"].iloc[-1]), "n_trips": len(demos), **init_info}
    reward = make_reward(net, np.maximum(lin, 0.0), method="deep_maxent" if horizon is None else "deep_rhip",
                         horizon=horizon, l2=weight_decay, curve=curve, diagnostics=diag,
                         network={"format": "torch_state_dict", "hidden": hidden, "feature_scale": scale.tolist(),
                                  "cost_scale": cost_scale, "architecture": "Linear-Tanh-Linear-Softplus"})
    return reward, curve, model


def _regress_costs(model: Any, X: Any, target: np.ndarray, *, seed: int, steps: int = 400) -> float:
    """Fit ``model(X)`` to ``target`` (T,) by least squares on ``log`` costs (Adam, full batch); the RMSE.

    Log space so that cheap turns (which decide whether the path sums converge) count as much as dear ones.
    Returns the root-mean-square error of the costs (in units of ``target``).
    """
    import torch

    torch.manual_seed(seed)
    y = torch.as_tensor(np.log(np.maximum(target, COST_FLOOR)), dtype=torch.float32)
    opt = torch.optim.Adam(model.parameters(), lr=2e-2)
    for _ in range(steps):
        opt.zero_grad()
        loss = ((torch.log(model(X).squeeze(1).clamp_min(COST_FLOOR)) - y) ** 2).mean()
        loss.backward()
        opt.step()
    with torch.no_grad():
        return float(torch.sqrt(((model(X).squeeze(1) - torch.as_tensor(target, dtype=torch.float32)) ** 2).mean()))


def save_deep(reward: Reward, model: Any, json_path: str, *, force: bool = True) -> None:
    """Save a deep route reward: the state dict beside the JSON (``<name>.pt``, weights only, byte-identical for
    the same model), then the JSON, both atomically; both outputs are checked before either is written."""
    from pathlib import Path

    from drive_irl.validate import check_output
    from drive_irl.weights import save_state_dict

    p = Path(json_path)
    pt = p.with_suffix(".pt")
    check_output(p, force=force)
    check_output(pt, force=force)
    save_state_dict(model.state_dict(), pt, force=force)
    reward.network = dict(reward.network or {}, path=pt.name)
    reward.network.pop("resolved_path", None)
    try:
        reward.save(p, force=force)
    except BaseException:
        pt.unlink(missing_ok=True)
        raise
    reward.network["resolved_path"] = str(pt)


class RouteFitError(DriveIRLError):
    """The fit could not run (for example an empty training set)."""
