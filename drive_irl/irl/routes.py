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
from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork, RouteError, rhip_backward, rhip_forward
from drive_irl.reward import Reward

__all__ = [
    "RouteDemos",
    "RouteFit",
    "check_model_network",
    "fit_routes",
    "fit_routes_deep",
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
                max_iter: int = 500) -> tuple[float, np.ndarray, bool]:
    """For one destination batch: ``sum_i V^(H)(o_i)``, the expected turn visits (T,), and convergence.

    A plain function of arrays (no closures) so that dask can ship it to a worker.
    """
    dests, orig, col = batch
    back = rhip_backward(net, costs, dests, horizon=horizon, max_iter=max_iter, origins=orig, origin_cols=col)
    p0 = np.zeros((net.n_states, len(dests)))
    np.add.at(p0, (orig, col), 1.0)
    D = rhip_forward(net, costs, back, p0, max_iter=max_iter)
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
) -> tuple[float, np.ndarray, bool]:
    """Mean RHIP loss over the demonstrations and its gradient with respect to the turn costs.

    Returns
    -------
    loss : float
        ``mean_i (cost(r_i) - V^(H)(o_i; d_i))``.
    grad_costs : numpy.ndarray, shape (T,)
        ``(turn_counts - expected visits) / N``: the gradient of ``loss`` with respect to ``costs``.
    converged : bool
        Whether every MaxEnt backward pass converged (always True for finite H).
    """
    batches = _batches(demos, batch_size)
    if client is None:
        parts = [batch_terms(net, costs, b, horizon, max_iter) for b in batches]
    else:
        futs = client.map(batch_terms, [net_future] * len(batches), [costs] * len(batches), batches,
                          [horizon] * len(batches), [max_iter] * len(batches), pure=False)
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


def _initial_weights(net: RoadNetwork) -> np.ndarray:
    """Fastest-path costs scaled to about 2 per turn: high enough that MaxEnt's partition function is finite."""
    w = np.zeros(len(net.feature_specs))
    k = net.feature_names.index("free_flow_time") if "free_flow_time" in net.feature_names else 0
    mean = float(net.features[:, k].mean()) or 1.0
    w[k] = 2.0 / mean
    return w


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
    if not isinstance(demos, RouteDemos):
        demos = prepare_demos(net, demos)
    X = net.features
    w = _initial_weights(net) if w0 is None else np.asarray(w0, dtype=float).copy()
    net_future = client.scatter(net, broadcast=True) if client is not None else None
    rows: list[dict[str, Any]] = []
    state = {"evals": 0, "converged": True, "eval_seconds": 0.0, "last": None}
    t0 = time.perf_counter()

    def fun(wv: np.ndarray) -> tuple[float, np.ndarray]:
        t = time.perf_counter()
        costs = np.maximum(X @ wv, COST_FLOOR)
        loss, gc, conv = route_objective(net, demos, costs, horizon=horizon, batch_size=batch_size, client=client,
                                         net_future=net_future, max_iter=soft_max_iter)
        state["evals"] += 1
        state["converged"] &= conv
        state["eval_seconds"] += time.perf_counter() - t
        state["last"] = (loss, conv)
        obj = loss + 0.5 * l2 * float(wv @ wv)
        return obj, X.T @ gc + l2 * wv

    def callback(wv: np.ndarray) -> None:
        loss, _ = state["last"]
        obj = loss + 0.5 * l2 * float(wv @ wv)
        rows.append({"iteration": len(rows) + 1, "loss": loss, "objective": obj, "grad_norm": float("nan"),
                     "seconds": time.perf_counter() - t0})
        if progress is not None:
            progress(len(rows), loss)

    obj0, g0 = fun(w)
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
        "maxent_converged": bool(state["last"][1]), "n_trips": len(demos), "n_destinations": len(np.unique(demos.dest)),
    }
    reward = make_reward(net, w, method="rhip" if horizon is not None else "maxent", horizon=horizon, l2=l2,
                         diagnostics=diag, curve=curve)
    return RouteFit(reward, curve, diag)


def make_reward(net: RoadNetwork, w: np.ndarray, *, method: str, horizon: int | None, l2: float,
                diagnostics: dict | None = None, curve: pd.DataFrame | None = None, network: dict | None = None) -> Reward:
    """Wrap route-cost weights as a :class:`Reward` (``kind="route"``) that records how to rebuild the features."""
    return Reward(
        kind="route",
        features=list(net.feature_specs),
        weights=np.asarray(w, dtype=float),
        provenance={"method": method, "paper": "Ziebart et al. 2008; Barnes et al. 2023 (RHIP)",
                    "horizon": horizon, "l2": l2, "net": net.meta.get("net")},
        mdp={"type": "road", "vclass": net.meta.get("vclass"), "classes": net.meta.get("classes"),
             "junction_types": net.meta.get("junction_types"), "user_columns": net.meta.get("user_columns", []),
             "n_edge_features": net.n_edge_features, "cost_floor": COST_FLOOR, "horizon": horizon,
             "sign": "weights are costs per feature unit (reward = -cost)"},
        network=network,
        extra={"diagnostics": diagnostics or {}, "training_curve": [] if curve is None else curve.to_dict("records")},
    )


def check_model_network(reward: Reward, net: RoadNetwork, *, source: str = "model") -> None:
    """Raise :class:`RouteError` unless the network's features are the model's (same names, same order)."""
    if reward.kind != "route":
        raise RouteError(f"{source}: reward kind is {reward.kind!r}, expected 'route'")
    if reward.feature_names != net.feature_names:
        missing = [n for n in reward.feature_names if n not in net.feature_names]
        raise RouteError(f"{source}: model features {reward.feature_names} do not match the network's "
                         f"{net.feature_names} (missing here: {missing}); build the network with the model's road classes")


def network_costs(reward: Reward, net: RoadNetwork) -> np.ndarray:
    """Turn costs (T,) of a route reward on a network (linear, or the torch network of a deep reward)."""
    check_model_network(reward, net)
    if reward.network and reward.network.get("format") == "torch_state_dict":
        return _deep_costs(reward, net)
    return net.turn_costs(reward.weights)


# --------------------------------------------------------------------------------------------- deep variant


def _mlp(k: int, hidden: int):
    import torch

    return torch.nn.Sequential(torch.nn.Linear(k, hidden), torch.nn.Tanh(), torch.nn.Linear(hidden, 1), torch.nn.Softplus())


def _deep_costs(reward: Reward, net: RoadNetwork) -> np.ndarray:
    import torch

    info = reward.network or {}
    path = info.get("resolved_path") or info.get("path")
    model = _mlp(len(reward.features), int(info["hidden"]))
    model.load_state_dict(torch.load(path, weights_only=True))
    scale = np.asarray(info["feature_scale"], dtype=float)
    with torch.no_grad():
        c = model(torch.as_tensor(net.features / scale, dtype=torch.float32)).squeeze(1).double().numpy()
    return np.maximum(c * float(info.get("cost_scale", 1.0)), COST_FLOOR)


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
    progress: Callable[[int, float], None] | None = None,
) -> tuple[Reward, pd.DataFrame, Any]:
    """Deep MaxEnt / RHIP (Wulfmeier et al. 2015): a torch MLP maps a turn's features to its cost (softplus >= 0).

    The loss's gradient with respect to each turn cost is ``(observed - expected visits) / N`` (from the same
    batched passes as :func:`fit_routes`); it is back-propagated through the network with Adam.

    Returns
    -------
    (reward, curve, model)
        ``reward.network`` holds the architecture and feature scaling; save the state dict with
        :func:`save_deep` (the CLI does). ``reward.weights`` are the least-squares linear summary of the learned
        costs (for reading, not for prediction).
    """
    import torch

    if not isinstance(demos, RouteDemos):
        demos = prepare_demos(net, demos)
    torch.manual_seed(seed)
    scale = np.maximum(net.features.max(axis=0), 1e-9)
    X = torch.as_tensor(net.features / scale, dtype=torch.float32)
    model = _mlp(X.shape[1], hidden)
    # start near the fastest-path costs used by the linear fit, so MaxEnt's values are finite from the start
    cost_scale = float(np.mean(net.features @ _initial_weights(net))) / float(np.log(2.0))
    opt = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=weight_decay)
    rows = []
    t0 = time.perf_counter()
    for ep in range(epochs + 1):
        c_t = model(X).squeeze(1) * cost_scale
        costs = np.maximum(c_t.detach().double().numpy(), COST_FLOOR)
        loss, gc, conv = route_objective(net, demos, costs, horizon=horizon, batch_size=batch_size)
        rows.append({"iteration": ep, "loss": loss, "converged": conv, "seconds": time.perf_counter() - t0})
        if progress is not None:
            progress(ep, loss)
        if ep == epochs:
            break
        opt.zero_grad()
        (c_t * torch.as_tensor(gc, dtype=torch.float32)).sum().backward()
        opt.step()
    curve = pd.DataFrame(rows)
    lin, *_ = np.linalg.lstsq(net.features, costs, rcond=None)
    reward = make_reward(net, np.maximum(lin, 0.0), method="deep_maxent" if horizon is None else "deep_rhip",
                         horizon=horizon, l2=weight_decay, curve=curve,
                         network={"format": "torch_state_dict", "hidden": hidden, "feature_scale": scale.tolist(),
                                  "cost_scale": cost_scale, "architecture": "Linear-Tanh-Linear-Softplus"})
    return reward, curve, model


def save_deep(reward: Reward, model: Any, json_path: str) -> None:
    """Save a deep route reward: the state dict beside the JSON (``<name>.pt``), then the JSON, both atomically."""
    from pathlib import Path

    import torch

    from drive_irl.schema import atomic_write

    p = Path(json_path)
    pt = p.with_suffix(".pt")
    atomic_write(pt, lambda tmp: torch.save(model.state_dict(), tmp))
    reward.network = dict(reward.network or {}, path=pt.name)
    reward.save(p)


class RouteFitError(DriveIRLError):
    """The fit could not run (for example an empty training set)."""
