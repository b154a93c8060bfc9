"""Route-prediction pictures: observed vs predicted route of a trip over the learned per-edge cost.

:func:`edge_cost_map` gives the learned cost of entering each edge (linear route rewards: the per-edge part of
the weights, :meth:`drive_irl.mdp.roads.RoadNetwork.edge_costs`; deep ones: the mean learned cost of the turns
into the edge). :func:`plot_trip` draws one trip on the network coloured by that cost; :func:`plot_trips` picks a
seeded sample of trips and writes one PNG each -- what ``drive-irl routes evaluate --plot DIR`` does.

Example
-------
>>> from drive_irl.evaluate.plots import edge_shapes  # doctest: +SKIP
>>> cost = edge_cost_map(load_reward("model.json"), road_network("grid.net.xml"))  # doctest: +SKIP
>>> ax = plot_trip(edge_shapes("grid.net.xml"), obs_edges, pred_edges, edge_cost=cost)  # doctest: +SKIP
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.evaluate.plots import Shapes, new_axes, plot_network, plot_route, save_figure

__all__ = ["edge_cost_map", "plot_trip", "plot_trips"]


def edge_cost_map(model: Any, net: Any) -> pd.Series:
    """Learned cost of entering each edge, a Series indexed by edge id (units of the model's cost).

    ``model`` is a route :class:`~drive_irl.reward.Reward`, ``net`` its :class:`~drive_irl.mdp.roads.RoadNetwork`.
    """
    from drive_irl.irl.routes import network_costs

    if model.network and model.network.get("format") == "torch_state_dict":
        c = network_costs(model, net)
        by_edge = pd.Series(c).groupby(np.asarray(net.turn_to)).mean()
        return pd.Series(by_edge.reindex(range(net.n_states)).to_numpy(), index=pd.Index(net.edge_ids, name="edge"),
                         name="cost")
    return net.edge_costs(model.weights)


def plot_trip(shapes: Shapes, observed: Sequence[str], predicted: Sequence[str] | None, *,
              edge_cost: Mapping[str, float] | pd.Series | None = None, ax=None, title: str | None = None,
              cost_label: str = "learned edge cost"):
    """One trip: the network (coloured by ``edge_cost``), the observed route and the predicted one on top.

    Parameters
    ----------
    shapes : mapping of edge id to numpy.ndarray, shape (n, 2)
        Edge shapes [m] (:func:`drive_irl.evaluate.plots.edge_shapes`).
    observed, predicted : sequence of str
        Edge ids in driving order; ``predicted`` may be None (no prediction for the trip).

    Returns
    -------
    matplotlib.axes.Axes
    """
    if ax is None:
        _, ax = new_axes(figsize=(7.0, 6.0))
    values = None if edge_cost is None else {str(k): float(v) for k, v in dict(edge_cost).items()}
    plot_network(shapes, values=values, ax=ax, label=cost_label, cmap="magma_r")
    plot_route(shapes, observed, ax=ax, color="tab:green", label="observed", linewidth=8.0, alpha=0.5,
               what="observed route")
    if predicted is not None and len(predicted):
        plot_route(shapes, predicted, ax=ax, color="tab:blue", label="predicted", linewidth=3.0, linestyle="--",
                   what="predicted route")
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    return ax


def plot_trips(shapes: Shapes, trips: Sequence[tuple[str, Sequence[str], Sequence[str] | None]], out_dir: str | os.PathLike,
               *, edge_cost: Mapping[str, float] | pd.Series | None = None, cost_label: str = "learned edge cost",
               n: int = 6, seed: int = 0, force: bool = True) -> list[Path]:
    """Write ``<out_dir>/trip-<id>.png`` for a seeded sample of ``n`` trips ``(id, observed, predicted)``.

    Each title gives the edge overlap (IoU of the edge sets) of the prediction with the observed route.
    """
    rng = np.random.default_rng(seed)
    pick = sorted(rng.choice(len(trips), size=min(n, len(trips)), replace=False)) if len(trips) else []
    out = Path(out_dir)
    paths = []
    for i in pick:
        tid, obs, pred = trips[int(i)]
        iou = float("nan")
        if pred is not None and len(pred):
            a, b = set(obs), set(pred)
            iou = len(a & b) / len(a | b)
        ax = plot_trip(shapes, obs, pred, edge_cost=edge_cost, cost_label=cost_label,
                       title=f"trip {tid}: edge IoU {iou:.2f}" if np.isfinite(iou) else f"trip {tid}: no prediction")
        safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in str(tid))
        paths.append(save_figure(ax.figure, out / f"trip-{safe}.png", force=force))
    return paths
