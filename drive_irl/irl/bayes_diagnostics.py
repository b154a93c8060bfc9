"""Posterior summaries of Bayesian IRL chains: means, sd, intervals, and bulk/tail ESS and rank-normalised split
R-hat from ArviZ (:mod:`drive_irl.irl.bayes_arviz`)."""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from drive_irl.irl.bayes_samplers import (
    ChainResult,
)


# ================================================================================================== summaries
def ess(x: np.ndarray) -> float:
    """Bulk effective sample size of draws ``x`` shaped (chains, draws): rank-normalised, split chains (ArviZ).

    NaN for constant draws (no information about mixing). Needs the ``bayes`` extra (ArviZ).
    """
    from drive_irl.irl.bayes_arviz import ess_bulk

    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    if x.size == 0 or np.ptp(x) == 0 or not np.all(np.isfinite(x)):
        return float("nan")
    return float(ess_bulk(x))


def rhat(x: np.ndarray) -> float:
    """Rank-normalised split R-hat (Vehtari et al. 2021), max of bulk and tail, of draws shaped (chains, draws).

    ArviZ's ``rhat(method="rank")``; NaN with fewer than 2 chains or 4 draws, or for constant draws.
    """
    from drive_irl.irl.bayes_arviz import rhat_rank

    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[0] < 2 or x.shape[1] < 4 or np.ptp(x) == 0:
        return float("nan")
    return float(rhat_rank(x))


def _stats_many(x: np.ndarray, interval: float, map_values: np.ndarray | None, names: Sequence[str]
                ) -> dict[str, dict[str, Any]]:
    """Per-name summaries of draws ``x`` shaped (chains, draws, K); ESS and R-hat from ArviZ in one call."""
    from drive_irl.irl.bayes_arviz import ess_bulk, ess_tail, rhat_rank

    C, n, K = x.shape
    flat = x.reshape(C * n, K)
    lo, hi = np.quantile(flat, [(1 - interval) / 2, (1 + interval) / 2], axis=0)
    const = np.ptp(flat, axis=0) == 0
    bulk, tail = ess_bulk(x), ess_tail(x)
    rh = rhat_rank(x) if C >= 2 else np.full(K, np.nan)
    out = {}
    for k, name in enumerate(names):
        out[name] = {"mean": float(flat[:, k].mean()), "sd": float(flat[:, k].std(ddof=1)) if flat.shape[0] > 1 else 0.0,
                     "median": float(np.median(flat[:, k])), "lo": float(lo[k]), "hi": float(hi[k]),
                     "map": None if map_values is None else float(map_values[k]),
                     "ess_bulk": float("nan") if const[k] else float(bulk[k]),
                     "ess_tail": float("nan") if const[k] else float(tail[k]),
                     "rhat": (float("nan") if const[k] else float(rh[k])) if C >= 2 else None}
    return out


def _stats(x: np.ndarray, interval: float, map_value: float | None) -> dict[str, Any]:
    return _stats_many(x[:, :, None], interval, None if map_value is None else np.array([map_value]), ["x"])["x"]


def summarize(chains: Sequence[ChainResult], names: Sequence[str], *, interval: float = 0.9,
              map_theta: np.ndarray | None = None, map_alpha: float | None = None, alpha_inferred: bool = True
              ) -> dict[str, Any]:
    """JSON-ready posterior summary over the chains that are fine; the others are listed under ``excluded``.

    Returns
    -------
    dict
        ``interval``, ``weights`` (per name: mean, sd, median, lo, hi, map, ess_bulk, ess_tail, rhat; ESS and
        R-hat from ArviZ, see :mod:`drive_irl.irl.bayes_arviz`), ``alpha`` (same
        keys, when inferred), ``normalised_mean`` (mean of ``theta / |theta|``), ``chains_used``,
        ``excluded`` (list of ``{"chain", "reason"}``), ``max_rhat``, ``min_ess``.
    """
    excluded = [{"chain": i, "reason": c.problem()} for i, c in enumerate(chains) if c.problem()]
    good = [c for c in chains if not c.problem()]
    out: dict[str, Any] = {"interval": interval, "chains": len(chains), "chains_used": len(good),
                           "excluded": excluded}
    if not good:
        out["weights"] = None
        return out
    n = min(len(c.alpha) for c in good)
    th = np.stack([c.theta[:n] for c in good])  # (chains, draws, K)
    out["weights"] = _stats_many(th, interval, map_theta, names)
    if alpha_inferred:
        al = np.stack([c.alpha[:n] for c in good])
        out["alpha"] = _stats(al, interval, map_alpha)
        # alpha and the scale of theta trade off under a hard-Q likelihood: the data pin down their product
        scale = al * np.linalg.norm(th, axis=2)
        out["alpha_times_norm"] = _stats(scale, interval, None)
    nrm = np.linalg.norm(th, axis=2, keepdims=True)
    unit = np.where(nrm > 0, th / np.where(nrm > 0, nrm, 1.0), 0.0)
    out["normalised_mean"] = {name: float(unit[:, :, k].mean()) for k, name in enumerate(names)}
    rh = [v["rhat"] for v in out["weights"].values() if v["rhat"] is not None and np.isfinite(v["rhat"])]
    es = [v["ess_bulk"] for v in out["weights"].values() if np.isfinite(v["ess_bulk"])]
    out["max_rhat"] = max(rh) if rh else None
    out["min_ess"] = min(es) if es else None
    return out
