"""Bayesian-IRL posteriors as ArviZ ``InferenceData``, and the chain diagnostics (ESS, R-hat) from ArviZ.

ArviZ (https://python.arviz.org) is an optional dependency, the ``bayes`` extra (``pip install
'drive_irl[bayes]'``); it is imported only here, lazily, and a missing install says so in one line.

:func:`to_inference_data` turns a :class:`~drive_irl.irl.bayesian.BayesResult` into an ``arviz.InferenceData``:

* ``posterior``: one variable per reward weight (``theta`` with dims ``(chain, draw, feature)``, the feature names
  as coordinates) and ``alpha`` when the demonstrator's confidence was inferred;
* ``sample_stats``: ``lp`` (log posterior), ``loglik`` (the log-likelihood of the draw), ``accepted`` and, for HMC / MALA,
  ``step_size``, ``acceptance_rate``, ``n_steps`` (leapfrog steps), ``diverging`` and ``energy`` (so that
  ``az.bfmi`` and ``az.plot_energy`` work); PolicyWalk has no step size or energy;
* ``log_likelihood``: ``actions``, one per demonstrated decision (dims ``(chain, draw, decision)``, coordinates
  ``state`` and ``action`` of each decision) for ``az.loo`` / ``az.waic`` / ``az.compare``. Decisions are grouped
  by their (state, action) pair: decisions of one pair have the same likelihood under every draw.

Only the chains the summary kept are converted (an excluded chain is listed in ``attrs["excluded_chains"]``).

Diagnostics: :func:`ess_bulk`, :func:`ess_tail` and :func:`rhat_rank` are ArviZ's rank-normalised split
diagnostics (Vehtari, Gelman, Simpson, Carpenter & Buerkner 2021) on arrays shaped (chains, draws, ...), the
last axes vectorised. The library's own implementation was retired after a test showed both agree on the
samplers' chains (``tests/test_bayes_arviz.py``).

Example
-------
>>> idata = fit_bayesian(mdp, demos, chains=4, samples=500).to_inference_data()  # doctest: +SKIP
>>> import arviz as az; az.summary(idata, var_names=["theta"]); az.loo(idata)  # doctest: +SKIP
>>> idata.to_netcdf("runs/birl/speedy.nc")  # doctest: +SKIP
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.schema import atomic_write

__all__ = [
    "MissingExtraError",
    "ess_bulk",
    "ess_tail",
    "require_arviz",
    "rhat_rank",
    "to_inference_data",
    "write_netcdf",
]


class MissingExtraError(DriveIRLError):
    """An optional dependency (an extra of drive_irl) is not installed."""


def require_arviz():
    """Import ArviZ, or raise :class:`MissingExtraError` with the install command."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", FutureWarning)  # arviz 0.2x announces its 1.0 refactor on import
            import arviz
    except ImportError:
        raise MissingExtraError("ArviZ is needed for Bayesian IRL's diagnostics and InferenceData: install the "
                                "'bayes' extra (pip install 'drive_irl[bayes]', or pip install arviz h5netcdf)") from None
    return arviz


def _dataset(x: np.ndarray):
    az = require_arviz()
    x = np.asarray(x, dtype=float)
    if x.ndim < 2:
        raise DriveIRLError(f"diagnostics need draws shaped (chains, draws, ...), got shape {x.shape}")
    return az, az.convert_to_dataset({"x": x})


def _diagnostic(x: np.ndarray, fn: str, method: str) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.shape[1] < 4:
        return np.full(x.shape[2:], np.nan)
    az, ds = _dataset(x)
    with warnings.catch_warnings(), np.errstate(invalid="ignore", divide="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)  # constant draws: NaN, reported as such
        out = getattr(az, fn)(ds, method=method)["x"].to_numpy()
    return np.asarray(out, dtype=float)


def ess_bulk(x: np.ndarray) -> np.ndarray:
    """Bulk ESS (rank-normalised, split chains) of draws shaped (chains, draws, ...); shape ``x.shape[2:]``."""
    return _diagnostic(x, "ess", "bulk")


def ess_tail(x: np.ndarray) -> np.ndarray:
    """Tail ESS (min of the 5 % and 95 % quantile ESS) of draws shaped (chains, draws, ...)."""
    return _diagnostic(x, "ess", "tail")


def rhat_rank(x: np.ndarray) -> np.ndarray:
    """Rank-normalised split R-hat, max of bulk and folded (tail), of draws shaped (chains, draws, ...).

    NaN with fewer than 2 chains (a single chain's split halves do not show between-chain disagreement).
    """
    x = np.asarray(x, dtype=float)
    if x.ndim < 2 or x.shape[0] < 2:
        return np.full(x.shape[2:] if x.ndim >= 2 else (), np.nan)
    return _diagnostic(x, "rhat", "rank")


def to_inference_data(result: Any) -> Any:
    """The posterior of a Bayesian-IRL fit as an ``arviz.InferenceData`` (see the module docstring).

    Raises
    ------
    MissingExtraError
        ArviZ is not installed.
    """
    az = require_arviz()
    excluded = [e["chain"] for e in result.summary.get("excluded", [])]
    good = [c for i, c in enumerate(result.chains) if i not in excluded]
    n = min(len(c.alpha) for c in good)
    names = list(result.summary["weights"]) if result.summary.get("weights") else result.reward.feature_names
    theta = np.stack([c.theta[:n] for c in good])  # (chain, draw, K)
    posterior: dict[str, np.ndarray] = {"theta": theta}
    if result.summary.get("alpha") is not None:
        posterior["alpha"] = np.stack([c.alpha[:n] for c in good])
    stats: dict[str, np.ndarray] = {
        "lp": np.stack([c.log_posterior[:n] for c in good]),
        # not "log_likelihood": ArviZ would move that name into the log_likelihood group
        "loglik": np.stack([c.log_likelihood[:n] for c in good]),
        "accepted": np.stack([c.accepted[:n] for c in good]),
    }
    keys = set.intersection(*(set(c.stats) for c in good)) if all(c.stats for c in good) else set()
    for k in sorted(keys):
        stats[k] = np.stack([np.asarray(c.stats[k])[:n] for c in good])
    if "diverging" in stats:
        stats["diverging"] = stats["diverging"].astype(bool)
    coords: dict[str, Any] = {"feature": names}
    dims: dict[str, list[str]] = {"theta": ["feature"]}
    log_lik = None
    if result.pairs is not None and all(c.pair_loglik is not None for c in good):
        counts = np.asarray(result.pair_counts, dtype=int)
        pll = np.stack([c.pair_loglik[:n] for c in good])  # (chain, draw, P)
        # the observed data are the demonstrated actions, one per decision (variable and dim need two names)
        log_lik = {"actions": np.repeat(pll, counts, axis=-1)}
        coords["decision"] = np.arange(int(counts.sum()))
        dims["actions"] = ["decision"]
    idata = az.from_dict(posterior=posterior, sample_stats=stats, log_likelihood=log_lik, coords=coords, dims=dims,
                         attrs={"inference_library": "drive_irl", "sampler": str(result.summary.get("sampler")),
                                "method": "bayesian IRL (Ramachandran & Amir 2007)",
                                "prior": str(result.summary.get("prior")),
                                "excluded_chains": str(excluded)})
    if log_lik is not None:
        # the (state, action) of each decision as non-index coordinates, for az.loo's pointwise diagnostics
        st = np.repeat(result.pairs[:, 0], counts)
        ac = np.repeat(result.pairs[:, 1], counts)
        idata.log_likelihood = idata.log_likelihood.assign_coords(state=("decision", st), action=("decision", ac))
    return idata


def write_netcdf(result: Any, path: str | Path, *, force: bool = True) -> Path:
    """Write :func:`to_inference_data` of ``result`` as NetCDF (``.nc``), atomically.

    Raises
    ------
    MissingExtraError
        ArviZ or a NetCDF backend (h5netcdf or netCDF4) is missing.
    """
    idata = to_inference_data(result)

    def write(tmp: str) -> None:
        try:
            idata.to_netcdf(tmp, engine="h5netcdf")
        except (ImportError, ValueError) as exc:
            if "h5netcdf" not in str(exc) and "engine" not in str(exc):
                raise
            raise MissingExtraError(f"{path}: writing NetCDF needs h5netcdf (the 'bayes' extra): {exc}") from None

    return atomic_write(path, write, force=force)
