"""Interval estimates of the evaluation: Wilson intervals for rates, bootstrap means and paired bootstrap
of distances between two sets of episodes (percentile intervals, 95%). Hand-written: a few lines each, and
``scipy.stats.bootstrap`` does not resample paired episode sets through an arbitrary distance."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np


def wilson_interval(k: int, n: int, z: float = 1.96) -> tuple[float, float, float]:
    if n == 0:
        return (math.nan, math.nan, math.nan)
    p = k / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (p, max(0.0, c - h), min(1.0, c + h))


def bootstrap_mean(x: np.ndarray, rng: np.random.Generator, B: int) -> dict[str, float]:
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) == 0:
        return {"mean": math.nan, "lo": math.nan, "hi": math.nan, "n": 0}
    bs = rng.choice(x, size=(B, len(x)), replace=True).mean(axis=1)
    return {"mean": float(x.mean()), "lo": float(np.quantile(bs, 0.025)), "hi": float(np.quantile(bs, 0.975)),
            "n": len(x)}


def bootstrap_distance(dist: Callable[[np.ndarray], float], n: int, rng: np.random.Generator, B: int) -> dict[str, float]:
    """A distance between two sets of episodes paired by seed, and a bootstrap over seed indices."""
    if n == 0:
        return {"mean": math.nan, "lo": math.nan, "hi": math.nan, "n": 0}
    full = dist(np.arange(n))
    bs = np.array([dist(rng.integers(0, n, n)) for _ in range(B)])
    bs = bs[~np.isnan(bs)]
    lo, hi = (np.quantile(bs, [0.025, 0.975]) if len(bs) else (math.nan, math.nan))
    return {"mean": float(full), "lo": float(lo), "hi": float(hi), "n": int(n)}


def learned_minus_bc(episodes: Sequence[Mapping[str, Any]], style: str, *, bootstrap: int = 400,
                     seed: int = 0) -> dict[str, float] | None:
    """EVD of the learned reward minus that of BC, paired by episode seed, with a 95% bootstrap interval.

    ``EVD_learned - EVD_bc = mean over seeds of (G_bc - G_learned)``: negative means the learned reward earns more
    of the true reward than BC on the same traffic. ``None`` without both drivers.
    """
    diff = paired_bc_gaps(episodes, [style])
    return None if diff is None else bootstrap_mean(diff, np.random.default_rng([seed, 7]), bootstrap)


def scenario_learned_minus_bc(episodes: Sequence[Mapping[str, Any]], *, bootstrap: int = 400,
                              seed: int = 0) -> dict[str, float] | None:
    """:func:`learned_minus_bc` over all styles of a scenario: per seed the mean over styles, then the bootstrap.

    Every style drives the same traffic seeds, so the styles' differences are averaged per seed before resampling
    seeds (a style-balanced mean with its interval). ``None`` unless every style has both drivers on a seed.
    """
    styles = sorted({r["style"] for r in episodes if r.get("driver") == "learned"})
    diff = paired_bc_gaps(episodes, styles)
    return None if diff is None else bootstrap_mean(diff, np.random.default_rng([seed, 8]), bootstrap)


def paired_bc_gaps(episodes: Sequence[Mapping[str, Any]], styles: Sequence[str]) -> np.ndarray | None:
    """Per traffic seed common to every style: the mean over ``styles`` of ``G_bc - G_learned`` (rows are paired
    by ``seed``; ``episode`` numbers differ between drivers)."""
    per = []
    for st in styles:
        g = {d: {int(r.get("seed", r["episode"])): float(r["return"]) for r in episodes
                 if r.get("style") == st and r.get("driver") == d and r.get("return") is not None}
             for d in ("learned", "bc")}
        per.append({e: g["bc"][e] - g["learned"][e] for e in set(g["learned"]) & set(g["bc"])})
    common = sorted(set.intersection(*(set(p) for p in per))) if per else []
    if not common:
        return None
    return np.array([np.mean([p[e] for p in per]) for e in common])
