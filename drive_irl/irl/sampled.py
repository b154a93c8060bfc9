"""Sampled-trajectory MaxEnt IRL: linear driving rewards from passive recordings, no dynamics model.

Paper: Kuderer, Gulati & Burgard 2015, "Learning driving styles for autonomous vehicles from demonstration"
(ICRA); Huang, Wu & Lv 2021, "Driving behavior modeling using naturalistic human driving data with inverse
reinforcement learning" (IEEE T-ITS, https://arxiv.org/abs/2010.03118), on NGSIM.

At every decision point ``d`` of a recorded vehicle the candidates ``c`` (:mod:`drive_irl.features.candidates`)
have features ``f[d, c]``; the driver is modelled as choosing a candidate with probability
``P(c | d) = exp(theta . f[d, c]) / sum_c' exp(theta . f[d, c'])``. The recorded trajectory is candidate 0, and
the weights maximise ``sum_d log P(0 | d) - l2 / 2 |theta|^2`` (concave; L-BFGS with the exact gradient
``sum_d (f[d, 0] - E_P f[d, .]) - l2 theta``: empirical minus expected features, as in every MaxEnt method).

The transitions of no MDP enter: the surrounding vehicles move as recorded, so a recording of anyone's driving
is enough. What it cannot see is how the others would have reacted to another choice.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np
import pandas as pd
import scipy.optimize
from scipy.special import logsumexp

from drive_irl.errors import DriveIRLError
from drive_irl.features.candidates import CandidateSet, candidate_specs
from drive_irl.reward import Reward

__all__ = ["SampledResult", "fit_sampled", "candidate_loglik", "candidate_probabilities", "choose_headway_clip",
           "choose_l2", "L2_GRID"]


@dataclass
class SampledResult:
    """What :func:`fit_sampled` returns.

    Attributes
    ----------
    reward : Reward
    curve : list of dict
        Per iteration: ``iteration``, ``loglik`` (mean per decision, penalty included), ``grad_norm``.
    empirical, expected : numpy.ndarray, shape (K,)
        Mean features of the recorded candidates and expected under the learned weights.
    """

    reward: Reward
    curve: list[dict[str, float]]
    empirical: np.ndarray
    expected: np.ndarray
    converged: bool
    diagnostics: dict[str, Any] = field(default_factory=dict)

    @property
    def weights(self) -> np.ndarray:
        return self.reward.weights


def candidate_probabilities(cands: CandidateSet, theta: np.ndarray) -> np.ndarray:
    """``P(c | d)`` of every candidate, shape (D, C) (0 on padding)."""
    z = np.where(cands.valid, cands.features @ np.asarray(theta, dtype=float), -np.inf)
    z -= z.max(axis=1, keepdims=True)
    p = np.exp(z)
    return p / p.sum(axis=1, keepdims=True)


def candidate_loglik(cands: CandidateSet, theta: np.ndarray) -> np.ndarray:
    """``log P(0 | d)`` of the recorded candidate at each decision, shape (D,)."""
    z = np.where(cands.valid, cands.features @ np.asarray(theta, dtype=float), -np.inf)
    return z[:, 0] - logsumexp(z, axis=1)


def fit_sampled(
    cands: CandidateSet,
    *,
    l2: float = 1e-3,
    max_iter: int = 500,
    tol: float = 1e-7,
    provenance: dict[str, Any] | None = None,
    progress: Callable[[dict], None] | None = None,
) -> SampledResult:
    """Fit linear reward weights that make the recorded trajectories likely among their candidates.

    Parameters
    ----------
    cands : CandidateSet
        Features (D, C, K) with candidate 0 the recorded one.
    l2 : float
        L2 penalty on the weights (per decision).

    Returns
    -------
    SampledResult
        Its ``reward`` has ``kind="driving"`` and the candidate features' specs.

    Raises
    ------
    DriveIRLError
        If there is no decision point.

    Examples
    --------
    >>> from drive_irl.features.candidates import candidate_sets  # doctest: +SKIP
    >>> res = fit_sampled(candidate_sets(table))  # doctest: +SKIP
    >>> res.reward.weight_dict()  # doctest: +SKIP
    """
    if len(cands) == 0:
        raise DriveIRLError("fit_sampled: no decision point")
    F = np.where(cands.valid[..., None], cands.features, 0.0)
    D, C, K = F.shape
    f0 = F[:, 0, :]
    curve: list[dict[str, float]] = []
    last: dict[str, Any] = {}

    def fun(th: np.ndarray) -> tuple[float, np.ndarray]:
        z = np.where(cands.valid, F @ th, -np.inf)
        lse = logsumexp(z, axis=1)
        p = np.exp(z - lse[:, None])
        ll = float((z[:, 0] - lse).mean()) - 0.5 * l2 * float(th @ th)
        grad = (f0 - np.einsum("dc,dck->dk", p, F)).mean(axis=0) - l2 * th
        last["v"] = (ll, grad)
        return -ll, -grad

    def callback(xk: np.ndarray) -> None:
        ll, grad = last["v"]
        entry = {"iteration": len(curve) + 1, "loglik": ll, "grad_norm": float(np.linalg.norm(grad))}
        curve.append(entry)
        if progress is not None:
            progress(entry)

    opt = scipy.optimize.minimize(fun, np.zeros(K), jac=True, method="L-BFGS-B", callback=callback,
                                  options={"maxiter": max_iter, "gtol": tol})
    theta = opt.x
    p = candidate_probabilities(cands, theta)
    expected = np.einsum("dc,dck->k", p, F) / D
    prov = {"method": "sampled", "settings": {"l2": l2, "max_iter": max_iter, "tol": tol,
                                              "candidates": cands.config.to_dict()},
            "n_decisions": int(D)}
    prov.update(provenance or {})
    reward = Reward(kind="driving", weights=theta, provenance=prov,
                    features=candidate_specs(cands.config.features, headway_clip=cands.config.feature_clip()))
    ll = candidate_loglik(cands, theta)
    return SampledResult(reward, curve, f0.mean(axis=0), expected, bool(opt.success),
                         {"loglik": float(ll.mean()), "iterations": int(opt.nit), "message": str(opt.message),
                          "uniform_loglik": float(-np.log(cands.valid.sum(axis=1)).mean())})


def choose_headway_clip(cands: CandidateSet, groups: np.ndarray, *, l2: float = 1e-3) -> tuple[float, dict]:
    """The headway clip [s] under which the recorded trajectories are most likely, one for all groups.

    For every clip of ``cands.config.clips()`` (candidates generated with ``CandidateConfig(headway_clip="auto")``)
    each group is fitted (:func:`fit_sampled`) and the per-decision log-likelihoods of the recorded candidates are
    summed over the groups; the clip with the largest sum wins. One clip for all groups, so that their headway
    weights stay comparable; chosen on the fitted (training) decisions only: with one scalar chosen from a handful,
    in-sample likelihood is an honest guide.

    Parameters
    ----------
    cands : CandidateSet
        With ``headway_alt``.
    groups : numpy.ndarray, shape (D,)
        The group of each decision.

    Returns
    -------
    (clip, loglik) : the chosen clip [s] and ``{clip: mean log-likelihood per decision}``

    Raises
    ------
    DriveIRLError
        If the candidates were generated without ``headway_clip="auto"``.
    """
    if cands.headway_alt is None:
        raise DriveIRLError("choose_headway_clip needs candidates generated with CandidateConfig(headway_clip='auto')")
    groups = np.asarray(groups)
    scores: dict[float, float] = {}
    for clip in cands.config.clips():
        c = cands.with_headway_clip(clip)
        total = 0.0
        for g in pd.unique(groups):
            sub = c.subset(groups == g)
            total += fit_sampled(sub, l2=l2).diagnostics["loglik"] * len(sub)
        scores[float(clip)] = total / len(cands)
    best = max(scores, key=lambda k: scores[k])
    return best, scores


#: L2 penalties tried by :func:`choose_l2` (per decision)
L2_GRID: tuple[float, ...] = (1e-3, 3e-3, 1e-2, 3e-2, 1e-1)


def choose_l2(cands: CandidateSet, *, grid: tuple[float, ...] = L2_GRID, folds: int = 5,
              seed: int = 0) -> tuple[float, dict]:
    """The L2 penalty under which held-out vehicles' recorded trajectories are most likely.

    Cross-validation by vehicle among the decisions of ``cands`` only (the vehicles of the training table: a test
    table never enters): the ``(episode, vehicle)`` pairs are split into ``folds`` groups at random (``seed``);
    for each penalty the weights are fitted on all folds but one and the mean log-probability of the recorded
    candidate (:func:`candidate_loglik`) is taken on the one left out, over every fold.

    Returns
    -------
    (l2, loglik) : the chosen penalty and ``{l2: held-out mean log-likelihood per decision}``

    Raises
    ------
    DriveIRLError
        With fewer than two vehicles (nothing to hold out).
    """
    key = cands.rows["episode"].astype(str) + "\x00" + cands.rows["vehicle"].astype(str)
    vehicles = pd.unique(key)
    if len(vehicles) < 2:
        raise DriveIRLError(f"choose_l2 needs decisions of at least 2 vehicles to cross-validate, got {len(vehicles)}")
    k = min(folds, len(vehicles))
    rng = np.random.default_rng(seed)
    fold_of = dict(zip(vehicles, rng.permutation(len(vehicles)) % k))
    fold = key.map(fold_of).to_numpy()
    scores: dict[float, float] = {}
    for l2 in grid:
        ll = np.empty(len(cands))
        for f in range(k):
            theta = fit_sampled(cands.subset(fold != f), l2=l2).weights
            ll[fold == f] = candidate_loglik(cands.subset(fold == f), theta)
        scores[float(l2)] = float(ll.mean())
    best = max(scores, key=lambda v: scores[v])
    return best, scores
