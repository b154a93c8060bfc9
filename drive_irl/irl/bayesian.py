"""Bayesian IRL: a posterior over reward weights from demonstrated state-action pairs.

Paper: Ramachandran & Amir, "Bayesian Inverse Reinforcement Learning", IJCAI 2007.

**The model** (Sec. 3 of the paper). The demonstrator picks action ``a`` in state ``s`` with probability

    P(a | s, R) = exp(alpha * Q*(s, a; R)) / sum_b exp(alpha * Q*(s, b; R)),

where ``Q*`` is the *optimal* (hard, discounted) action value under reward ``R`` and ``alpha > 0`` the
demonstrator's confidence. Demonstrated pairs are independent given ``R``, so the log-likelihood is
``sum_{s,a} N[s, a] * log P(a | s, R)`` with ``N`` the count of each demonstrated pair. The reward is linear in
the MDP's features, ``r[s, a] = features[s, a] @ theta`` (``parameterization="linear"``), or one free reward
per state, ``r[s, a] = theta[s]`` (``parameterization="state"``, the paper's setting, for small MDPs). Priors
(:class:`Prior`): independent Gaussian, Laplace, Beta (on an interval) or uniform box per component. ``alpha``
is fixed, or inferred with a log-normal prior.

**Samplers.**

* :func:`policy_walk` -- PolicyWalk exactly as in the paper's Fig. 2: a walk on the grid ``delta * Z^K``
  (cell centres of the box for bounded priors); propose a uniformly chosen grid neighbour ``R~``; compute
  ``Q^pi(., .; R~)`` for the current policy ``pi``; if ``pi`` is no longer optimal under ``R~``, run policy
  iteration warm-started from ``pi``; accept with probability ``min(1, P(R~, pi~) / P(R, pi))`` -- the ratio of
  posteriors, evaluated as ``exp`` of the difference of their logarithms to avoid overflow. With ``alpha``
  inferred, each reward move is followed by a random-walk move on ``log alpha`` (no MDP solve: ``Q*`` does
  not depend on ``alpha``).
* :func:`hmc` -- Hamiltonian Monte Carlo on the same posterior (in unconstrained coordinates: bounded priors
  through a logistic map, ``alpha`` through its log). The gradient is analytic: ``Q*`` is piecewise linear in
  ``theta`` (linear wherever the optimal policy ``pi`` is unique), ``dQ*/dtheta`` is obtained with one adjoint
  (transposed) solve of ``(I - gamma P_pi)``. With ``n_leapfrog=1`` HMC is exactly MALA (Metropolis-adjusted
  Langevin). Step size by dual averaging (Hoffman & Gelman 2014), diagonal mass matrix from warm-up draws.
* ``sampler="nuts"`` -- the No-U-Turn Sampler of nutpie (a maintained Rust NUTS, the ``bayes`` extra) on the
  same unconstrained target as HMC (:mod:`drive_irl.irl.bayes_nuts`); its effective samples per second against
  HMC's: ``bench/bench_bayesian.py --nuts --samplers hmc`` (docs/integrations.md, docs/bayesian.md).
* :func:`map_estimate` -- L-BFGS-B on the log-posterior with the same gradient.

**Summaries** (:func:`summarize`): mean, sd, MAP, equal-tailed credible intervals, rank-normalised split
R-hat and bulk / tail effective sample size (Vehtari, Gelman, Simpson, Carpenter & Buerkner 2021; computed by
ArviZ, the ``bayes`` extra) over >= 2 chains, :meth:`BayesResult.to_inference_data` for ArviZ itself,
posterior predictive action probabilities. A chain with non-finite draws, mostly divergent HMC transitions, or
no accepted move after warm-up is *reported and excluded* from the summaries, never silently averaged in.

Index conventions as in :mod:`drive_irl.mdp.tabular`: ``Q[s, a]``, ``V[s]``, ``N[s, a]``, ``pi[s]`` (action
index) or ``pi[s, a]`` (probabilities). Weights ``theta[k]`` are in reward units per unit of feature ``k``
per step.

Example
-------
>>> res = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=4, samples=500, seed=0)  # doctest: +SKIP
>>> res.summary["weights"]["speed"]["q05"], res.summary["weights"]["speed"]["q95"]  # doctest: +SKIP
>>> res.save("runs/birl")  # reward.json + samples.parquet  # doctest: +SKIP
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.irl.bayes_chains import run_chains
from drive_irl.irl.bayes_diagnostics import (
    ess,
    rhat,
    summarize,
)
from drive_irl.irl.bayes_likelihood import (
    BoltzmannModel,
    Solution,
    soft_policy_iteration,
)
from drive_irl.irl.bayes_priors import (
    AlphaPrior,
    BayesianError,
    Prior,
    parse_prior,
)
from drive_irl.irl.bayes_samplers import (
    ChainResult,
    Progress,
    auto_delta,
    hmc,
    log_posterior,
    map_estimate,
    one_blas_thread,
    policy_walk,
)
from drive_irl.irl.maxent import Demonstrations
from drive_irl.mdp.tabular import (
    TabularMDP,
)
from drive_irl.reward import FeatureSpec, Reward
from drive_irl.schema import atomic_write

__all__ = [
    "AlphaPrior",
    "BayesResult",
    "BayesianError",
    "BoltzmannModel",
    "ChainResult",
    "Prior",
    "Solution",
    "auto_delta",
    "ess",
    "fit_bayesian",
    "hmc",
    "log_posterior",
    "map_estimate",
    "parse_prior",
    "policy_walk",
    "rhat",
    "soft_policy_iteration",
    "summarize",
]

_RESERVED = ("chain", "draw", "alpha", "log_posterior", "log_likelihood", "accepted", "divergent")




# ================================================================================================== the fit
@dataclass
class BayesResult:
    """What :func:`fit_bayesian` returns.

    Attributes
    ----------
    reward : Reward
        Weights = posterior mean; ``reward.posterior`` = :attr:`summary`.
    samples : pandas.DataFrame
        One row per kept draw: ``chain, draw``, one column per weight, ``alpha, log_posterior, log_likelihood,
        accepted, divergent``.
    summary : dict
        See :func:`summarize`, plus sampler settings and cost (``mdp_solves``, ``evaluations``, ``seconds``).
    predictive : numpy.ndarray, shape (S, A)
        Posterior predictive action probabilities ``E[softmax(alpha Q*(s, .; theta))]`` over the kept chains.
    map_weights : numpy.ndarray, shape (K,)
    map_alpha : float
    chains : list of ChainResult
    pairs : numpy.ndarray, shape (P, 2), optional
        The distinct demonstrated ``(state, action)`` pairs, the columns of each chain's ``pair_loglik``.
    pair_counts : numpy.ndarray, shape (P,), optional
        Decisions per pair.
    """

    reward: Reward
    samples: pd.DataFrame
    summary: dict[str, Any]
    predictive: np.ndarray
    map_weights: np.ndarray
    map_alpha: float
    chains: list[ChainResult]
    pairs: np.ndarray | None = None
    pair_counts: np.ndarray | None = None

    def to_inference_data(self) -> Any:
        """The posterior as an ``arviz.InferenceData``: draws per chain with feature coordinates, sample stats,
        pointwise log-likelihood per decision (for ``az.loo``); see :mod:`drive_irl.irl.bayes_arviz`.

        Raises
        ------
        drive_irl.irl.bayes_arviz.MissingExtraError
            ArviZ (the ``bayes`` extra) is not installed.

        Examples
        --------
        >>> import arviz as az  # doctest: +SKIP
        >>> idata = res.to_inference_data(); az.summary(idata, var_names=["theta"])  # doctest: +SKIP
        """
        from drive_irl.irl.bayes_arviz import to_inference_data

        return to_inference_data(self)

    def save_netcdf(self, path: str | Path, *, force: bool = True) -> Path:
        """Write :meth:`to_inference_data` as NetCDF (h5netcdf), atomically."""
        from drive_irl.irl.bayes_arviz import write_netcdf

        return write_netcdf(self, path, force=force)

    def intervals(self) -> pd.DataFrame:
        """Per weight: mean, lo, hi, ess_bulk, rhat as a table."""
        return pd.DataFrame(self.summary["weights"]).T

    def save_samples(self, path: str | Path) -> Path:
        """Write the draws as Parquet, atomically."""
        return atomic_write(path, lambda tmp: self.samples.to_parquet(tmp, index=False))

    def save(self, out_dir: str | Path, *, name: str = "bayesian") -> tuple[Path, Path]:
        """Write ``<name>.json`` (the reward with its posterior) and ``<name>.samples.parquet`` into ``out_dir``."""
        out = Path(out_dir)
        samples = self.save_samples(out / f"{name}.samples.parquet")
        self.reward.extra = dict(self.reward.extra, samples=samples.name)
        return self.reward.save(out / f"{name}.json"), samples


def _default_kind(specs: Sequence[FeatureSpec]) -> str:
    """``"driving"`` when every feature is one of drive_irl's driving features (so the JSON loads back as a
    driving reward), else ``"tabular"`` (features named by their MDP)."""
    from drive_irl.reward import RewardFormatError, known_feature_check

    try:
        known_feature_check("driving", specs, None)
    except RewardFormatError:
        return "tabular"
    return "driving"


def _check_int(name: str, v: Any, lo: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
        raise BayesianError(f"{name} must be an integer >= {lo}, got {v!r}")
    return int(v)


def fit_bayesian(
    mdp: TabularMDP,
    demos: Demonstrations,
    *,
    prior: str | Prior | dict[str, Any] | None = "gaussian:0,1",
    chains: int = 4,
    samples: int = 1000,
    warmup: int | None = None,
    alpha: float | None = None,
    alpha_prior: AlphaPrior | None = None,
    sampler: str = "hmc",
    parameterization: str = "linear",
    q: str = "hard",
    delta: float | None = None,
    n_leapfrog: int = 8,
    step_size: float | None = None,
    trajectory_length: float | None = None,
    target_accept: float = 0.75,
    interval: float = 0.9,
    require_rhat: bool = True,
    theta0: np.ndarray | None = None,
    alpha0: float | Sequence[float] | None = None,
    compute_map: bool = True,
    seed: int = 0,
    progress: Progress | None = None,
    feature_specs: Sequence[FeatureSpec] | None = None,
    provenance: dict[str, Any] | None = None,
    kind: str | None = None,
    workers: int = 1,
    client: Any = None,
) -> BayesResult:
    """Sample the Bayesian-IRL posterior over reward weights and summarise it.

    Parameters
    ----------
    mdp : TabularMDP
        Discounted MDP with features (S, A, K).
    demos : Demonstrations
    prior : str, Prior or dict
        See :func:`parse_prior`; default ``"gaussian:0,1"``.
    chains : int
        Independent chains (>= 2 when ``require_rhat``), started from independent prior draws.
    samples : int
        Kept draws per chain.
    warmup : int, optional
        Discarded draws per chain (default ``samples // 2``; HMC adapts its step size during these).
    alpha : float, optional
        Fixed demonstrator confidence (> 0); ``None`` infers it (log-normal ``alpha_prior``).
    sampler : {"hmc", "mala", "policywalk", "nuts"}
        ``nuts``: nutpie's No-U-Turn Sampler on the same log posterior as HMC (the ``bayes`` extra; see
        :mod:`drive_irl.irl.bayes_nuts`), tuned for ``warmup`` draws towards ``target_accept``; same result type
        and ArviZ fields, plus ``tree_depth`` in the sample stats.
    parameterization : {"linear", "state"}
        Linear weights over the MDP's features, or one reward per state (small tabular MDPs).
    q : {"hard", "soft"}
        ``hard``: the paper's likelihood over the optimal Q*. ``soft``: over the MaxEnt soft Q (soft value
        iteration at temperature 1), ``P(a|s) = softmax(alpha Q_soft)``; with alpha = 1 this is exactly the
        soft-optimal demonstrator of MaxEnt IRL (and of ``drive_irl.sources.highway.ExpertPolicy``).
    delta : float, optional
        PolicyWalk's grid step (default: :func:`auto_delta`, the median conditional posterior sd at the MAP).
    n_leapfrog, step_size : int, float, optional
        HMC leapfrog steps per transition and (fixed) step; ``step_size=None`` adapts it.
    trajectory_length : float, optional
        HMC integration time instead of a fixed step count: ``ceil(trajectory_length / step)`` leapfrog steps
        per transition (at most 1000), in posterior standard deviations once the mass matrix is adapted. About 2
        mixes the per-state posteriors of the paper's random MDPs (see :func:`hmc`).
    target_accept : float
        HMC's (and MALA's, NUTS's) step-size adaptation target, the mean acceptance probability in (0, 1); raise it
        (e.g. 0.9) when a chain reports divergent transitions.
    interval : float
        Credible-interval mass in (0, 1) (default 0.9: the 5 % and 95 % quantiles).
    theta0 : numpy.ndarray, optional
        Start of every chain, shape (K,), or one start per chain, shape (chains, K) (must lie in the prior's
        support); default: independent prior draws. Per-chain starts let a caller start from a jittered MAP,
        which in hundreds of dimensions saves the warm-up the long walk in from the prior's bulk.
    alpha0 : float or sequence of float, optional
        Start of alpha (> 0) when it is inferred, one for all chains or one per chain; default: draws around
        the alpha prior's median.
    seed : int
    progress : callable, optional
        Called with ``{"chain", "draw", "of", "warmup", "accept_rate"}`` about 50 times per chain (and with
        ``{"chain", "problem"}`` when a chain is excluded).
    feature_specs : sequence of FeatureSpec, optional
        Names/units for the Reward (default: the MDP's feature names without units).
    kind : str, optional
        Reward kind; default ``"tabular"`` for per-state rewards, ``"driving"`` when every feature is a known
        driving feature, else ``"tabular"``.
    workers : int
        Run the chains in up to this many separate processes (``concurrent.futures.ProcessPoolExecutor``, the
        ``forkserver`` start method where the platform has it, else ``spawn``); 1 (default) runs them one after
        the other here. The draws are the same either way: chain ``c`` draws from its own generator seeded
        ``[seed, c]`` and starts from a fresh copy of the model. A process costs about a second to start
        (imports), so it pays for chains of more than a few seconds.
    client : dask.distributed.Client, optional
        Run the chains as tasks on this Dask cluster instead (``workers`` is then ignored); same draws.

    Returns
    -------
    BayesResult

    Raises
    ------
    BayesianError
        Before any sampling: non-positive alpha, fewer than 2 chains with ``require_rhat``, a start point outside
        the prior's support, a malformed prior, an undiscounted MDP, demonstrations without a decision,
        unknown sampler or parameterization, non-positive grid step, ``step_size`` with ``sampler="nuts"``.
    MissingExtraError
        ``sampler="nuts"`` without nutpie (the ``bayes`` extra).
    DriveIRLError
        Demonstrations that do not fit the MDP.
    """
    # ---- everything is checked before the first MDP solve
    pr = parse_prior(prior)
    chains = _check_int("chains", chains, 1)
    samples = _check_int("samples", samples, 1)
    warmup = samples // 2 if warmup is None else _check_int("warmup", warmup, 0)
    workers = _check_int("workers", workers, 1)
    if require_rhat and chains < 2:
        raise BayesianError(f"R-hat needs at least 2 chains, got chains={chains} (pass require_rhat=False to run one)")
    if sampler not in ("hmc", "mala", "policywalk", "nuts"):
        raise BayesianError(f"sampler {sampler!r}: expected 'hmc', 'mala', 'policywalk' or 'nuts'")
    if sampler == "nuts":
        from drive_irl.irl.bayes_nuts import require_nutpie

        require_nutpie()  # the missing extra is named before any MDP solve
        if step_size is not None:
            raise BayesianError("step_size is an HMC / MALA setting; NUTS (nutpie) adapts its own step size")
    if not 0.0 < interval < 1.0:
        raise BayesianError(f"interval must lie in (0, 1), got {interval}")
    model = BoltzmannModel(mdp, demos, prior=pr, parameterization=parameterization, alpha=alpha,
                           alpha_prior=alpha_prior, q=q)
    if q == "soft" and sampler == "policywalk":
        raise BayesianError("PolicyWalk needs the hard optimal Q* (its optimality check); use sampler='hmc' or "
                            "'mala' with q='soft'")
    K = model.K
    names = model.names
    clash = [n for n in names if n in _RESERVED]
    if clash:
        raise BayesianError(f"feature names {clash} clash with sample-table columns {list(_RESERVED)}; rename them")
    if delta is not None and not (np.isfinite(delta) and delta > 0):
        raise BayesianError(f"delta (PolicyWalk grid step) must be > 0, got {delta}")
    if delta is not None and pr.bounded and delta >= (pr.high - pr.low) / 2:
        raise BayesianError(f"delta {delta} leaves fewer than 2 grid points in [{pr.low}, {pr.high}]")
    if n_leapfrog < 1:
        raise BayesianError(f"n_leapfrog must be >= 1, got {n_leapfrog}")
    if step_size is not None and not step_size > 0:
        raise BayesianError(f"step_size must be > 0, got {step_size}")
    if not 0.0 < target_accept < 1.0:
        raise BayesianError(f"target_accept must lie in (0, 1), got {target_accept}")
    if trajectory_length is not None and not (np.isfinite(trajectory_length) and trajectory_length > 0):
        raise BayesianError(f"trajectory_length must be > 0, got {trajectory_length}")
    if trajectory_length is not None and sampler != "hmc":
        raise BayesianError(f"trajectory_length is an HMC setting; sampler is {sampler!r}")
    rng = np.random.default_rng(seed)
    if theta0 is not None:
        theta0 = np.asarray(theta0, dtype=float)
        if theta0.shape not in ((K,), (chains, K)):
            raise BayesianError(f"theta0 has shape {theta0.shape}, expected ({K},) or (chains, {K}) = "
                                f"({chains}, {K}) for weights {names[:5]}...")
        bad = ~pr.in_support(theta0.reshape(-1))
        if bad.any():
            j = int(np.flatnonzero(bad)[0]) % K
            raise BayesianError(f"theta0[{j}] ({names[j]}) = {theta0.reshape(-1)[np.flatnonzero(bad)[0]]} lies "
                                f"outside the support {pr.bounds} of the {pr.kind} prior")
        starts = [theta0.copy() for _ in range(chains)] if theta0.ndim == 1 else [t.copy() for t in theta0]
    else:
        starts = []
        for _ in range(chains):
            st = pr.sample(rng, K)
            if pr.bounded:  # keep bounded starts off the edges, where logit coordinates blow up
                st = np.clip(st, pr.low + 0.02 * (pr.high - pr.low), pr.high - 0.02 * (pr.high - pr.low))
            starts.append(st)
    alpha_starts = [float(np.exp(rng.normal(model.alpha_prior.mu, 0.5))) if model.infer_alpha else None
                    for _ in range(chains)]
    if alpha0 is not None and model.infer_alpha:
        a0 = np.broadcast_to(np.asarray(alpha0, dtype=float), (chains,)) if np.ndim(alpha0) == 0 else \
            np.asarray(alpha0, dtype=float)
        if a0.shape != (chains,) or not np.all(np.isfinite(a0) & (a0 > 0)):
            raise BayesianError(f"alpha0 must be one number > 0 or {chains} of them (one per chain), got {alpha0}")
        alpha_starts = [float(a) for a in a0]

    # ---- sampling
    with one_blas_thread():
        return _fit(model, pr, mdp, demos, names=names, chains=chains, samples=samples, warmup=warmup, alpha=alpha,
                    sampler=sampler, parameterization=parameterization, delta=delta, n_leapfrog=n_leapfrog,
                    step_size=step_size, trajectory_length=trajectory_length, target_accept=target_accept,
                    interval=interval, starts=starts, alpha_starts=alpha_starts,
                    compute_map=compute_map, seed=seed, progress=progress, feature_specs=feature_specs,
                    provenance=provenance, kind=kind, workers=workers, client=client)


def _fit(model: BoltzmannModel, pr: Prior, mdp: TabularMDP, demos: Demonstrations, *, names: list[str], chains: int,
         samples: int, warmup: int, alpha: float | None, sampler: str, parameterization: str, delta: float | None,
         n_leapfrog: int, step_size: float | None, trajectory_length: float | None, target_accept: float,
         interval: float, starts: list[np.ndarray], alpha_starts: list[float | None], compute_map: bool, seed: int,
         progress: Progress | None, feature_specs: Sequence[FeatureSpec] | None, provenance: dict[str, Any] | None,
         kind: str | None, workers: int = 1, client: Any = None) -> BayesResult:
    t_start = time.perf_counter()
    if sampler == "policywalk" and delta is None:
        delta = auto_delta(model)
    settings = dict(sampler=sampler, samples=samples, warmup=warmup, delta=delta, n_leapfrog=n_leapfrog,
                    step_size=step_size, trajectory_length=trajectory_length, target_accept=target_accept,
                    seed=seed)
    calls = [dict(settings, chain=c, theta0=starts[c], alpha0=alpha_starts[c]) for c in range(chains)]
    results = run_chains(model, calls, workers=workers, client=client, progress=progress)
    for c, res in enumerate(results):
        problem = res.problem()
        if problem:
            warnings.warn(f"Bayesian IRL: chain {c} {problem}; it is excluded from the summary", RuntimeWarning)
            if progress is not None:
                progress({"chain": c, "problem": problem})
    seconds = time.perf_counter() - t_start
    good = [c for c in results if not c.problem()]

    # ---- MAP: L-BFGS-B from the best draw and from the posterior mean
    map_theta, map_alpha = None, None
    if good:
        best_c = max(good, key=lambda c: float(np.max(c.log_posterior)))
        i_best = int(np.argmax(best_c.log_posterior))
        mean_theta = np.mean([c.theta.mean(axis=0) for c in good], axis=0)
        mean_alpha = float(np.mean([c.alpha.mean() for c in good]))
        map_theta, map_alpha = best_c.theta[i_best].copy(), float(best_c.alpha[i_best])
        if compute_map:
            st = [(map_theta, map_alpha), (mean_theta, mean_alpha)]
            m_theta, m_alpha, m_lp = map_estimate(model, st)
            if m_theta is not None and m_lp >= float(best_c.log_posterior[i_best]) - 1e-9:
                map_theta, map_alpha = m_theta, m_alpha
    summary = summarize(results, names, interval=interval, map_theta=map_theta, map_alpha=map_alpha,
                        alpha_inferred=model.infer_alpha)
    summary.update({
        "method": "bayesian", "sampler": sampler, "prior": pr.describe(),
        "alpha_fixed": model.alpha_fixed,
        "alpha_prior": None if not model.infer_alpha else {"kind": "lognormal", "mu": model.alpha_prior.mu,
                                                            "sigma": model.alpha_prior.sigma},
        "parameterization": parameterization, "q": model.q, "samples_per_chain": samples, "warmup": warmup,
        "mdp_solves": int(sum(c.solves for c in results)),
        "evaluations": int(sum(c.evaluations for c in results)),
        "seconds": seconds, "seed": seed, "workers": min(max(1, workers), chains) if client is None else "dask",
        "chain_info": [dict(c.info, solves=c.solves, evaluations=c.evaluations, seconds=c.seconds)
                       for c in results],
    })
    if not good:
        raise BayesianError(f"every chain failed ({[e['reason'] for e in summary['excluded']]}): no posterior to report")
    predictive = np.mean([c.predictive for c in good], axis=0)

    # ---- samples table
    rows = []
    for ci, c in enumerate(results):
        df = pd.DataFrame(c.theta, columns=names)
        df.insert(0, "draw", np.arange(len(c.alpha)))
        df.insert(0, "chain", ci)
        df["alpha"] = c.alpha
        df["log_posterior"] = c.log_posterior
        df["log_likelihood"] = c.log_likelihood
        df["accepted"] = c.accepted
        df["divergent"] = c.divergent
        rows.append(df)
    table = pd.concat(rows, ignore_index=True)
    table.attrs = {}

    mean_w = np.array([summary["weights"][n]["mean"] for n in names])
    if feature_specs is not None:
        specs = list(feature_specs)
    else:
        specs = [FeatureSpec(n) for n in names]
    prov = {"method": "bayesian", "settings": {
        "sampler": sampler, "prior": pr.describe(), "chains": chains, "samples": samples, "warmup": warmup,
        "alpha": alpha, "parameterization": parameterization, "q": model.q, "discount": mdp.discount, "seed": seed,
        "delta": delta if sampler == "policywalk" else None, "n_leapfrog": n_leapfrog if sampler == "hmc" else None,
        "trajectory_length": trajectory_length, "target_accept": target_accept},
        "n_demonstrations": len(demos), "n_decisions": int(model.N.sum())}
    prov.update(provenance or {})
    if kind is None:
        kind = "tabular" if parameterization == "state" else _default_kind(specs)
    reward = Reward(kind=kind, features=specs,
                    weights=mean_w, provenance=prov, posterior=summary)
    return BayesResult(reward, table, summary, predictive, np.asarray(map_theta), float(map_alpha), results,
                       pairs=model.pairs, pair_counts=model.pair_counts)
