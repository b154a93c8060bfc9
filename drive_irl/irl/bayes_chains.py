"""Running Bayesian-IRL chains: one chain by sampler name, and many serially, in processes or on Dask.

The samplers themselves live in :mod:`drive_irl.irl.bayes_samplers` (PolicyWalk, HMC/MALA) and
:mod:`drive_irl.irl.bayes_nuts` (nutpie's NUTS, which builds on the former's log posterior); this module sits
above both, so that neither imports the other's dispatcher.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from drive_irl.irl.bayes_likelihood import BoltzmannModel
from drive_irl.irl.bayes_nuts import nuts_chain
from drive_irl.irl.bayes_samplers import ChainResult, Progress, hmc, one_blas_thread, policy_walk


def run_chain(model: BoltzmannModel, *, sampler: str, samples: int, warmup: int, delta: float | None,
               n_leapfrog: int, step_size: float | None, trajectory_length: float | None, target_accept: float,
               seed: int, chain: int, theta0: np.ndarray, alpha0: float | None,
               progress: Progress | None = None) -> ChainResult:
    """One chain from a fresh adjoint warm start, drawing from ``default_rng([seed, chain])``."""
    if sampler == "nuts":
        return nuts_chain(model, n_samples=samples, n_warmup=warmup, theta0=theta0, alpha0=alpha0,
                          target_accept=target_accept, seed=seed, chain=chain, progress=progress)
    crng = np.random.default_rng([seed, chain])
    model._lam = None
    if sampler == "policywalk":
        return policy_walk(model, n_samples=samples, n_warmup=warmup, delta=delta, theta0=theta0, alpha0=alpha0,
                           rng=crng, chain=chain, progress=progress)
    return hmc(model, n_samples=samples, n_warmup=warmup, theta0=theta0, alpha0=alpha0,
               n_leapfrog=1 if sampler == "mala" else n_leapfrog, step_size=step_size,
               trajectory_length=trajectory_length, target_accept=target_accept, rng=crng, chain=chain,
               progress=progress)


_WORKER_QUEUE: Any = None  # a worker process's progress queue (set by the pool initializer)


def _worker_init(queue: Any) -> None:
    global _WORKER_QUEUE
    _WORKER_QUEUE = queue


def _chain_in_worker(model: BoltzmannModel, kw: dict[str, Any], report: bool) -> ChainResult:
    """Process-pool task: one chain with one BLAS thread (as in the parent), progress sent back by queue."""
    q = _WORKER_QUEUE
    with one_blas_thread():
        return run_chain(model, **kw, progress=q.put if (report and q is not None) else None)


def run_chains(model: BoltzmannModel, calls: Sequence[dict[str, Any]], *, workers: int = 1, client: Any = None,
               progress: Progress | None = None) -> list[ChainResult]:
    """Run one chain per entry of ``calls`` (keyword arguments of ``run_chain``), results in order.

    Serially here (``workers=1``), in a process pool (``workers > 1``) or on a Dask ``client``. Each chain gets
    its own copy of ``model`` and its own generator, so the draws do not depend on where it runs. ``progress``
    receives the chains' reports in the parent (from the workers through a queue; not with Dask).
    """
    if client is not None:
        from drive_irl.parallel import run_calls

        return run_calls(run_chain, [dict(kw, model=model) for kw in calls], client)
    n = min(workers, len(calls))
    if n <= 1:
        return [run_chain(model, **kw, progress=progress) for kw in calls]
    import concurrent.futures as cf
    import multiprocessing as mp
    import queue as queue_mod

    if "forkserver" in mp.get_all_start_methods():
        # the fork server imports this module once; every worker is then a cheap fork of it (a spawned worker
        # re-imports numpy/scipy/pandas: seconds each on a loaded machine)
        ctx = mp.get_context("forkserver")
        ctx.set_forkserver_preload([__name__])
    else:  # pragma: no cover - Windows / macOS without forkserver
        ctx = mp.get_context("spawn")
    q = ctx.Queue() if progress is not None else None

    def drain() -> None:
        while q is not None:
            try:
                progress(q.get_nowait())  # type: ignore[misc]
            except queue_mod.Empty:
                return

    with cf.ProcessPoolExecutor(max_workers=n, mp_context=ctx, initializer=_worker_init, initargs=(q,)) as pool:
        futures = [pool.submit(_chain_in_worker, model, kw, progress is not None) for kw in calls]
        pending = set(futures)
        while pending:
            _, pending = cf.wait(pending, timeout=0.2)
            drain()
        out = [f.result() for f in futures]
    drain()
    for r in out:  # the workers' counters stayed in their copies of the model
        model.n_solves += r.solves
        model.n_evaluations += r.evaluations
    return out
