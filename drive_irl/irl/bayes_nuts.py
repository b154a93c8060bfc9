"""NUTS for Bayesian IRL through nutpie: ``fit_bayesian(..., sampler="nuts")``.

nutpie (https://github.com/pymc-devs/nutpie, maintained by the PyMC developers) is a Rust implementation of the
No-U-Turn Sampler (Hoffman & Gelman 2014) with step-size dual averaging and a diagonal mass matrix adapted from
draws *and* gradients. It samples any log density with gradient given as a Python function
(``nutpie.compiled_pyfunc.from_pyfunc``), so it runs on exactly the target :func:`~drive_irl.irl.bayes_samplers.hmc`
samples (:func:`~drive_irl.irl.bayes_samplers.log_posterior`: unconstrained coordinates, Jacobian included).
It is used rather than written here because a correct NUTS (multinomial sampling of the trajectory, the
generalised U-turn criterion, adaptation windows) is exactly what a maintained library should own; the library
keeps only the glue. nutpie is part of the ``bayes`` extra (``pip install 'drive_irl[bayes]'``); a missing
install is a :class:`~drive_irl.irl.bayes_arviz.MissingExtraError` naming it, raised before any MDP solve.

**Chains.** Each chain is one ``nutpie.sample(chains=1)`` call seeded from ``[seed, chain]``, started from the
chain's start point (the same prior draw HMC would start from), so a chain's draws depend on neither the
number of chains nor where it runs (here, a process pool, Dask). nutpie gives identical draws for the same
seed and start (``tests/test_bayes_nuts.py`` checks it).

**The stack-size gotcha.** nutpie calls the Python log density from a thread it starts itself, and a Rust
thread's default stack (2 MiB) is too small for the LAPACK LU solve of the MDP's policy evaluation: the process
dies with a segmentation fault. Rust reads ``RUST_MIN_STACK`` when it starts a thread, so :func:`nuts_chain`
sets it to 64 MiB (unless the user set it) before nutpie starts any; a process that already ran nutpie with a
smaller stack keeps it (Rust caches the value), which is why it is set here, before the first sample.

**What is recorded per draw** (the same fields as HMC's, so :class:`~drive_irl.irl.bayesian.BayesResult` and
:func:`~drive_irl.irl.bayes_arviz.to_inference_data` need no special case): ``step_size``, ``acceptance_rate``
(nutpie's ``mean_tree_accept``), ``n_steps`` (leapfrog steps of the tree), ``tree_depth``, ``diverging``,
``energy``; ``accepted`` is "the draw moved" (NUTS has no accept/reject; a draw that stays where it was is
``index_in_trajectory == 0``). The log-likelihood per decision, the log posterior and the posterior predictive
of each kept draw are recomputed after sampling (one warm-started MDP solve per draw, counted in ``solves``
and in ``seconds``): nutpie's callback does not return them.
"""

from __future__ import annotations

import math
import os
import time
from typing import Any

import numpy as np

from drive_irl.irl.bayes_likelihood import BoltzmannModel
from drive_irl.irl.bayes_samplers import ChainResult, Progress, log_posterior

__all__ = ["RUST_STACK_BYTES", "nuts_chain", "require_nutpie"]

#: the Rust thread stack nutpie's sampler thread gets [bytes]; 2 MiB (Rust's default) overflows in LAPACK
RUST_STACK_BYTES = 64 * 1024 * 1024


def require_nutpie() -> Any:
    """Import nutpie (with a large enough Rust thread stack), or raise ``MissingExtraError`` naming the extra."""
    os.environ.setdefault("RUST_MIN_STACK", str(RUST_STACK_BYTES))  # before nutpie starts its first thread
    try:
        import nutpie
        from nutpie.compiled_pyfunc import from_pyfunc  # noqa: F401  (the entry point used below)
    except ImportError:
        from drive_irl.irl.bayes_arviz import MissingExtraError

        raise MissingExtraError("sampler 'nuts' needs nutpie: install the 'bayes' extra (pip install "
                                "'drive_irl[bayes]', or pip install nutpie)") from None
    return nutpie


def _nutpie_seed(seed: int, chain: int) -> int:
    """A 32-bit nutpie seed per chain from ``[seed, chain]`` (as HMC's ``default_rng([seed, chain])``)."""
    return int(np.random.SeedSequence([seed, chain]).generate_state(1)[0])


def nuts_chain(
    model: BoltzmannModel,
    *,
    n_samples: int,
    n_warmup: int,
    theta0: np.ndarray,
    alpha0: float | None = None,
    target_accept: float = 0.8,
    max_tree_depth: int = 10,
    seed: int = 0,
    chain: int = 0,
    progress: Progress | None = None,
) -> ChainResult:
    """One NUTS chain (nutpie) on the Bayesian-IRL posterior: ``n_warmup`` tuning draws, ``n_samples`` kept.

    Parameters
    ----------
    model : BoltzmannModel
        The posterior; the chain starts from a fresh adjoint warm start.
    n_samples, n_warmup : int
        Kept draws and tuning draws (step size and mass matrix adaptation).
    theta0 : numpy.ndarray, shape (K,)
        Start, in the prior's support; ``alpha0`` the start of alpha when it is inferred (default 1).
    target_accept : float
        Step-size adaptation target in (0, 1) (nutpie's ``target_accept``).
    max_tree_depth : int
        At most ``2 ** max_tree_depth`` leapfrog steps per draw (nutpie's ``maxdepth``).
    seed, chain : int
        The chain draws from nutpie seeded by ``[seed, chain]``.

    Returns
    -------
    ChainResult
        Like :func:`~drive_irl.irl.bayes_samplers.hmc`'s, with ``stats["tree_depth"]`` added.

    Raises
    ------
    MissingExtraError
        nutpie is not installed.
    """
    nutpie = require_nutpie()
    from nutpie.compiled_pyfunc import from_pyfunc

    m = model
    K = m.K
    m.reset_warm_start()
    f = log_posterior(m)
    z0 = np.empty(f.dim)
    z0[:K] = m.prior.to_u(np.asarray(theta0, dtype=float))
    if m.infer_alpha:
        z0[K] = math.log(alpha0 if alpha0 is not None else 1.0)
    s0, e0 = m.n_solves, m.n_evaluations
    t0 = time.perf_counter()

    def make_logp_fn():
        def logp(x, **_):
            lp, g = f(np.asarray(x, dtype=np.float64))
            if not math.isfinite(lp):
                # -inf is a point outside the support: nutpie ends the trajectory there (a divergence). An
                # exception instead would panic nutpie's Rust thread and abort the whole sample.
                return -math.inf, np.zeros(len(x))
            return lp, np.ascontiguousarray(g, dtype=np.float64)
        return logp

    def make_expand_fn(seed1, seed2, chain_):
        def expand(x, **_):
            return {"theta": np.asarray(f.to_params(np.asarray(x, dtype=np.float64))[0], dtype=np.float64)}
        return expand

    cm = from_pyfunc(f.dim, make_logp_fn, make_expand_fn, [np.dtype("float64")], [(K,)], ["theta"],
                     make_initial_point_fn=lambda _seed: z0.copy())
    if progress is not None:
        progress({"chain": chain, "draw": 0, "of": n_warmup + n_samples, "warmup": True, "accept_rate": 0.0})
    idata = nutpie.sample(cm, draws=n_samples, tune=n_warmup, chains=1, cores=1, seed=_nutpie_seed(seed, chain),
                          progress_bar=False, save_warmup=False, store_unconstrained=True,
                          target_accept=target_accept, maxdepth=max_tree_depth)
    ss = idata.sample_stats
    z = np.asarray(ss["unconstrained_draw"].values[0], dtype=float).reshape(n_samples, f.dim)
    sample_solves = m.n_solves - s0

    # per kept draw: what HMC records on the fly (nutpie's callback cannot hand it back)
    theta = np.empty((n_samples, K))
    alpha = np.empty(n_samples)
    lpost = np.empty(n_samples)
    ll = np.empty(n_samples)
    pll = np.empty((n_samples, len(m.pairs)))
    pred = np.zeros((m.mdp.n_states, m.mdp.n_actions))
    warm = None
    for k in range(n_samples):
        th, a = f.to_params(z[k])
        sol = m.solve(th, warm)
        warm = sol
        theta[k], alpha[k] = th, a
        pll[k] = m.pair_loglik(sol.Q, a)
        ll[k] = m.loglik(sol.Q, a)
        lpost[k] = m.log_prior(th, a) + ll[k]
        pred += m.action_probs(sol.Q, a)
    div = np.asarray(ss["diverging"].values[0], dtype=bool)
    moved = np.asarray(ss["index_in_trajectory"].values[0]) != 0
    stats = {"step_size": np.asarray(ss["step_size"].values[0], dtype=float),
             "acceptance_rate": np.asarray(ss["mean_tree_accept"].values[0], dtype=float),
             "n_steps": np.asarray(ss["n_steps"].values[0], dtype=float),
             "tree_depth": np.asarray(ss["depth"].values[0], dtype=float),
             "energy": np.asarray(ss["energy"].values[0], dtype=float),
             "diverging": div.copy()}
    if progress is not None:
        progress({"chain": chain, "draw": n_warmup + n_samples, "of": n_warmup + n_samples, "warmup": False,
                  "accept_rate": float(moved.mean()) if n_samples else 0.0})
    return ChainResult(theta, alpha, lpost, ll, moved, div, pred / max(n_samples, 1), m.n_solves - s0,
                       m.n_evaluations - e0, time.perf_counter() - t0,
                       {"sampler": "nuts", "step_size": float(stats["step_size"][-1]) if n_samples else None,
                        "mean_tree_size": float(stats["n_steps"].mean()) if n_samples else None,
                        "max_tree_depth": max_tree_depth, "target_accept": target_accept,
                        "accept_rate": float(moved.mean()) if n_samples else 0.0, "divergent": int(div.sum()),
                        "sampling_solves": int(sample_solves), "nutpie_version": str(nutpie.__version__)},
                       pair_loglik=pll, stats=stats)
