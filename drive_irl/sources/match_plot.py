"""A PNG of one map-matched trace: the road network around it, its fixes (by status), the match and the truth.

Kept small and beside the matcher on purpose: it draws the matcher's own :class:`~drive_irl.sources.traces.Network`
segments and per-fix table (matplotlib, Agg backend, no display needed).

Examples
--------
>>> out = MapMatcher(net).match_all(traces)  # doctest: +SKIP
>>> plot_match(matcher.net, out.points[out.points["trace"] == "a"], "a.png", route=edges, truth=true_edges)  # doctest: +SKIP
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.schema import atomic_write

__all__ = ["plot_match"]

_STATUS_STYLE = {"matched": ("o", "tab:blue"), "stationary": (".", "tab:cyan"), "duplicate": (".", "tab:cyan"),
                 "far": ("x", "tab:red"), "outlier": ("x", "tab:orange"), "unbridged": ("x", "tab:purple")}


def plot_match(net, points: pd.DataFrame, path: str | os.PathLike, *, route: Sequence[str] | None = None,
               truth: Sequence[str] | None = None, title: str | None = None, margin: float = 100.0) -> Path:
    """Draw one trace and write it to ``path`` (PNG), atomically.

    Parameters
    ----------
    net : Network
        The matcher's network (``MapMatcher.net``).
    points : DataFrame
        The trace's rows of the per-fix table (``x``, ``y`` [m], ``status``, ``edge``).
    route, truth : sequence of str, optional
        The matched route and the ground-truth route (edge ids), drawn as thick lines.
    margin : float
        Network shown around the fixes [m].
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    x, y = points["x"].to_numpy(float), points["y"].to_numpy(float)
    box = (x.min() - margin, x.max() + margin, y.min() - margin, y.max() + margin)
    seg = net.seg
    inside = ((np.maximum(seg[:, 0], seg[:, 2]) >= box[0]) & (np.minimum(seg[:, 0], seg[:, 2]) <= box[1])
              & (np.maximum(seg[:, 1], seg[:, 3]) >= box[2]) & (np.minimum(seg[:, 1], seg[:, 3]) <= box[3]))
    fig, ax = plt.subplots(figsize=(8, 8))
    ax.add_collection(LineCollection(seg[inside].reshape(-1, 2, 2), colors="0.8", linewidths=0.8))

    def draw(edges: Sequence[str], **kw) -> None:
        idx = np.array([net.index[e] for e in edges if e in net.index])
        m = np.isin(net.seg_edge, idx)
        ax.add_collection(LineCollection(seg[m].reshape(-1, 2, 2), **kw))

    if truth:
        draw(truth, colors="tab:green", linewidths=6, alpha=0.5, label="ground truth")
    if route:
        draw(route, colors="k", linewidths=2, label="matched route")
    for st, (mk, col) in _STATUS_STYLE.items():
        sel = (points["status"] == st).to_numpy()
        if sel.any():
            ax.plot(x[sel], y[sel], mk, color=col, ms=4 if mk != "." else 2, label=f"fix: {st} ({sel.sum()})")
    ax.set_xlim(box[0], box[1])
    ax.set_ylim(box[2], box[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="best", fontsize=8)
    if title:
        ax.set_title(title)
    out = atomic_write(Path(path), lambda tmp: fig.savefig(tmp, format="png", dpi=110, bbox_inches="tight"))
    plt.close(fig)
    return out
