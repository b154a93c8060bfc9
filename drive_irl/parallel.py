"""Running independent simulator jobs on a dask.distributed cluster, or in this process.

Rollouts dominate the run time of the demo and of the transfer evaluation, and their episodes are independent:
each episode's traffic and the policy's random draws are seeded by the episode's own seed
(:func:`drive_irl.sources.highway.rollout`), so splitting a batch of episodes into chunks and running them on
several workers gives the same table as running them in one loop. Without a client everything runs here, in
order, exactly as before -- or, with ``workers > 1``, in a local process pool (no Dask needed).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Callable, Sequence

from drive_irl.errors import DriveIRLError

if TYPE_CHECKING:  # pragma: no cover
    pass  # imported where used: the CLI imports this module for every command

__all__ = ["dask_client", "close_client", "local_client", "run_calls", "process_pool",
           "run_calls_in_processes", "shutdown_pools"]


def dask_client(scheduler: str | None = None, *, workers: int = 2, processes: bool = True) -> Any:
    """A dask.distributed Client on ``scheduler`` or on a new LocalCluster (imported lazily).

    Raises
    ------
    DriveIRLError
        If dask.distributed is not installed.
    """
    from drive_irl.validate import positive_int

    positive_int("workers", workers)  # 0 workers used to wait 33 s for a cluster that never starts
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise DriveIRLError("--backend dask needs dask.distributed: pip install 'drive_irl[dask]'") from None
    if scheduler:
        return Client(scheduler)
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=processes,
                           dashboard_address=":0",  # an unused port: two clusters on one machine do not collide
                           worker_dashboard_address=None)
    return Client(cluster)


def local_client(workers: int) -> Any | None:
    """A LocalCluster client with ``workers`` processes, or None for ``workers <= 1`` or without dask."""
    if workers <= 1:
        return None
    try:
        return dask_client(workers=workers)
    except DriveIRLError:
        return None


def close_client(client: Any) -> None:
    """Close a client and the LocalCluster it started (no-op for None)."""
    if client is None:
        return
    cluster = getattr(client, "cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


def run_calls(fn: Callable[..., Any], calls: Sequence[dict[str, Any]], client: Any = None,
              done: Callable[[int], None] | None = None) -> list[Any]:
    """``[fn(**kw) for kw in calls]``, on the cluster when ``client`` is given; results in the order of ``calls``.

    ``done(i)`` is called as call ``i`` finishes (for progress bars).
    """
    if client is None:
        out = []
        for i, kw in enumerate(calls):
            out.append(fn(**kw))
            if done:
                done(i)
        return out
    from dask.distributed import as_completed

    futures = [client.submit(fn, pure=False, **kw) for kw in calls]
    index = {f.key: i for i, f in enumerate(futures)}
    for f in as_completed(futures):
        if done:
            done(index[f.key])
    return client.gather(futures)


def process_pool(workers: int, preload: Sequence[str] = ()) -> Any:
    """A ``concurrent.futures.ProcessPoolExecutor`` of ``workers`` processes started by ``forkserver`` (where the
    platform has it, with the modules ``preload`` imported once in the server so that each worker is a cheap
    fork), else ``spawn``. Never plain ``fork``: the parent may hold threads (BLAS, tqdm, dask)."""
    import concurrent.futures as cf
    import multiprocessing as mp

    if "forkserver" in mp.get_all_start_methods():
        ctx = mp.get_context("forkserver")
        if preload:
            ctx.set_forkserver_preload(list(preload))
    else:  # pragma: no cover - Windows / macOS without forkserver
        ctx = mp.get_context("spawn")
    return cf.ProcessPoolExecutor(max_workers=workers, mp_context=ctx)


_POOLS: dict[tuple[int, tuple[str, ...]], Any] = {}


def _shared_pool(workers: int, preload: Sequence[str]) -> Any:
    """One pool per (size, preload), kept for the life of the process: a pool costs seconds to start (a fork
    server, then the workers' imports), so the demo's several styles, or a benchmark's rounds, pay it once. Shut
    down at exit."""
    key = (workers, tuple(preload))
    pool = _POOLS.get(key)
    if pool is None or getattr(pool, "_broken", False):
        if not _POOLS:
            import atexit

            atexit.register(shutdown_pools)
        pool = _POOLS[key] = process_pool(workers, preload)
    return pool


def shutdown_pools() -> None:
    """Stop the worker processes of :func:`run_calls_in_processes` (also done at interpreter exit)."""
    while _POOLS:
        _, pool = _POOLS.popitem()
        pool.shutdown(wait=True, cancel_futures=True)


def run_calls_in_processes(fn: Callable[..., Any], calls: Sequence[dict[str, Any]], *, workers: int,
                           preload: Sequence[str] = (), done: Callable[[int], None] | None = None) -> list[Any]:
    """``[fn(**kw) for kw in calls]`` on a shared :func:`process_pool` of ``workers``; results in call order.

    ``fn`` and the arguments must be picklable (module-level functions, no lambdas). The pool stays up for the
    next call (:func:`shutdown_pools` stops it).
    """
    import concurrent.futures as cf

    pool = _shared_pool(workers, preload)
    futures = [pool.submit(fn, **kw) for kw in calls]
    index = {f: i for i, f in enumerate(futures)}
    for f in cf.as_completed(futures):
        if done:
            done(index[f])
    return [f.result() for f in futures]
