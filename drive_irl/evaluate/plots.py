"""Maps of road networks: edges coloured by a value, routes on top, GPS traces and their map matching.

Generic on purpose: a network is a mapping ``edge id -> shape``, each shape an (n, 2) array of ``(x, y)``
points [m] in the network's planar coordinates (SUMO's, or any projected CRS); a route is a list of edge ids; a
trace is an (N, 2) array of ``(x, y)`` [m]. :func:`edge_shapes` reads the shapes of a SUMO ``.net.xml``. Drawing
goes through matplotlib (``LineCollection``); every function takes an ``ax`` (a new figure when omitted) and
returns it, so that notebooks compose them and :func:`save_figure` writes them atomically.

Example
-------
>>> shapes = edge_shapes("scenarios/routes/grid.net.xml")  # doctest: +SKIP
>>> ax = plot_match(shapes, trace_xy, matched_edges, truth=true_edges)  # doctest: +SKIP
>>> save_figure(ax.figure, "match.png")  # doctest: +SKIP
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.schema import atomic_write

__all__ = ["PlotError", "edge_shapes", "new_axes", "plot_match", "plot_network", "plot_route", "save_figure"]

Shapes = Mapping[str, np.ndarray]


class PlotError(DriveIRLError):
    """A route names an edge the network has no shape for, or an input array has the wrong shape."""


def edge_shapes(net: Any) -> dict[str, np.ndarray]:
    """Edge shapes ``{edge id: (n, 2) array of (x, y) [m]}`` of a SUMO network (a ``.net.xml`` path or a
    sumolib ``Net``); internal (junction) edges are left out."""
    if isinstance(net, (str, os.PathLike)):
        from drive_irl.features.roads import read_net

        net = read_net(net)
    out = {}
    for e in net.getEdges(withInternal=False):
        shape = np.asarray(e.getShape(), dtype=float)
        out[e.getID()] = shape[:, :2]
    return out


def new_axes(*, figsize: tuple[float, float] = (6.0, 6.0)):
    """A fresh ``(figure, axes)`` pair, equal aspect, without pyplot's global state (safe in a CLI)."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    ax = fig.add_subplot()
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return fig, ax


def _ax(ax):
    return new_axes()[1] if ax is None else ax


def _shape(shapes: Shapes, edge: str, what: str) -> np.ndarray:
    try:
        s = np.asarray(shapes[edge], dtype=float)
    except KeyError:
        raise PlotError(f"{what}: edge {edge!r} has no shape in the network ({len(shapes)} edges)") from None
    if s.ndim != 2 or s.shape[1] < 2 or len(s) < 2:
        raise PlotError(f"{what}: shape of edge {edge!r} is {s.shape}, expected (n >= 2, 2) points (x, y)")
    return s[:, :2]


def plot_network(shapes: Shapes, *, values: Mapping[str, float] | None = None, ax=None, cmap: str = "viridis",
                 label: str = "", linewidth: float = 1.5, colorbar: bool = True, color: str = "0.75"):
    """Draw every edge; with ``values`` (edge id -> number) coloured by it (NaN / missing edges in grey).

    Parameters
    ----------
    shapes : mapping of str to numpy.ndarray, shape (n, 2)
        Edge shapes [m].
    values : mapping of str to float, optional
        E.g. the learned cost per edge; drawn with ``cmap`` and a colour bar titled ``label``.
    """
    from matplotlib.collections import LineCollection

    ax = _ax(ax)
    ids = list(shapes)
    segs = [_shape(shapes, e, "network") for e in ids]
    base = LineCollection(segs, colors=color, linewidths=linewidth, zorder=1)
    ax.add_collection(base)
    if values is not None:
        v = np.array([float(values.get(e, np.nan)) for e in ids])
        ok = np.isfinite(v)
        if ok.any():
            lc = LineCollection([s for s, k in zip(segs, ok) if k], array=v[ok], cmap=cmap,
                                linewidths=linewidth * 1.6, zorder=2)
            ax.add_collection(lc)
            if colorbar:
                ax.figure.colorbar(lc, ax=ax, label=label, shrink=0.8)
    ax.autoscale_view()
    return ax


def plot_route(shapes: Shapes, edges: Sequence[str], *, ax=None, color: str = "tab:red", label: str | None = None,
               linewidth: float = 4.0, alpha: float = 0.8, linestyle: str = "-", what: str = "route"):
    """Draw a route (edge ids in driving order) as one thick line, with its start marked by a circle."""
    ax = _ax(ax)
    edges = list(edges)
    if not edges:
        raise PlotError(f"{what}: the route has no edges")
    pts = np.concatenate([_shape(shapes, e, what) for e in edges])
    ax.plot(pts[:, 0], pts[:, 1], color=color, lw=linewidth, alpha=alpha, ls=linestyle, label=label,
            solid_capstyle="round", zorder=3)
    ax.plot(pts[0, 0], pts[0, 1], "o", color=color, ms=linewidth * 1.8, zorder=4)
    return ax


def plot_match(network: Shapes | Any, trace: np.ndarray, matched: Sequence[str], truth: Sequence[str] | None = None,
               ax=None, *, title: str | None = None):
    """A GPS trace, its map-matched route and (when given) the true route on the network.

    Parameters
    ----------
    network : mapping of edge id to shape, or a SUMO ``.net.xml`` path / sumolib Net
    trace : numpy.ndarray, shape (N, 2)
        Trace points ``(x, y)`` [m] in the network's coordinates, in time order.
    matched, truth : sequence of str
        Edge ids of the matched and the true route.

    Returns
    -------
    matplotlib.axes.Axes

    Raises
    ------
    PlotError
        A trace not shaped (N, 2), or an edge without a shape.
    """
    shapes = network if isinstance(network, Mapping) else edge_shapes(network)
    xy = np.asarray(trace, dtype=float)
    if xy.ndim != 2 or xy.shape[1] < 2 or len(xy) == 0:
        raise PlotError(f"plot_match: trace has shape {xy.shape}, expected (N >= 1, 2) points (x, y)")
    ax = plot_network(shapes, ax=ax)
    if truth is not None:
        plot_route(shapes, truth, ax=ax, color="tab:green", label="ground truth", linewidth=7.0, alpha=0.45,
                   what="truth")
    plot_route(shapes, matched, ax=ax, color="tab:blue", label="matched", linewidth=3.0, what="matched")
    ax.plot(xy[:, 0], xy[:, 1], ".", color="black", ms=5, label="trace", zorder=5)
    ax.plot(xy[:, 0], xy[:, 1], "-", color="black", lw=0.6, alpha=0.5, zorder=5)
    ax.legend(loc="best", fontsize="small")
    if title:
        ax.set_title(title)
    _zoom(ax, np.concatenate([xy[:, :2]] + [_shape(shapes, e, "matched") for e in matched]))
    return ax


def _zoom(ax, pts: np.ndarray, margin: float = 0.15) -> None:
    """Limit the view to ``pts`` plus a margin (a route on a city network is a small part of the map)."""
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    pad = margin * max(float(np.max(hi - lo)), 50.0)
    ax.set_adjustable("box")  # fixed limits: keep the aspect by resizing the box, not by moving the limits
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)


def save_figure(fig, path: str | os.PathLike, *, dpi: int = 100, force: bool = True) -> Path:
    """Write a figure as PNG (or the format of ``path``'s suffix), atomically."""
    path = Path(path)
    fmt = path.suffix.lstrip(".") or "png"
    return atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=fmt), force=force)
