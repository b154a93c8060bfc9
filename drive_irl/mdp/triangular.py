"""Sparse triangular solves of dense blocks of right-hand sides, compiled with numba (optional).

The recursive logit (:mod:`drive_irl.mdp.recursive_logit`) solves ``A X = B`` and ``A^T X = B`` with one sparse LU
factor of ``A`` for thousands of right-hand-side columns per iteration (two per destination). Why not
``SuperLU.solve``: on road networks its supernodes are single columns and it loops over right-hand sides one at
a time (about 10x slower than the kernels here on a 7,600-link city, measured in ``bench/bench_routes_scale.py``).
Why numba and not scipy alone: the scipy-only path (level-scheduled CSR products, kept as the fallback in
:mod:`drive_irl.mdp.recursive_logit`) pays Python and temporary-array overhead per dependency level; these
kernels run the plain row-by-row substitution in compiled code, in parallel over chunks of columns, and skip
the leading rows of a chunk that are still zero (a right-hand side ``e_d`` is zero above the position of ``d``,
so a forward substitution starts there). The permutations of the factor are applied inside the kernel, while
a chunk's columns are copied into (and out of) a contiguous buffer.

Array conventions: a triangular matrix is given as CSR arrays *without its diagonal* (``indptr (n + 1,)``,
``indices``, ``data``) plus ``inv_diag (n,)``, the reciprocals of its diagonal; ``X`` is a C-ordered (n, M) float64
block, overwritten by the solution. ``lower=True`` solves rows 0 .. n-1 (entries ``j < i``), ``lower=False`` rows
n-1 .. 0 (entries ``j > i``).

Install with ``pip install drive_irl[fast]`` (numba). Without numba :data:`HAVE_NUMBA` is False and callers use
their scipy path.
"""

from __future__ import annotations

import itertools
import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

__all__ = ["CHUNK", "HAVE_NUMBA", "THREADS", "solve_lu_block", "solve_triangular_block", "threads", "turn_products"]

#: Columns per parallel task (compiled in): 64 float64 columns of one row are 512 bytes (8 cache lines, 8 AVX-512
#: vectors). Measured on the 7,600-link city (bench/bench_routes_scale.py): 16 and 32 were 1.7-2x slower, 128 alike.
CHUNK = 64

try:  # numba is an optional extra; the import is the only way to know
    import numba as _nb

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised where numba is not installed
    _nb = None
    HAVE_NUMBA = False


if HAVE_NUMBA:
    # Full chunks run with the compile-time width CHUNK: with a fixed trip count LLVM unrolls and vectorises the
    # inner loops, 2-4x faster than a run-time width (measured on the 7,600-link city). A last partial chunk, or
    # a block of few columns, runs with its own width (no padding: a 10^6-row chunk of 64 would be 512 MB).

    @_nb.njit(inline="always", fastmath={"contract"})
    def _row_w(indptr, indices, data, inv_diag, X, acc, i, w):  # pragma: no cover - compiled
        for m in range(w):  # a local accumulator: X[i] and X[j] could alias as far as LLVM knows
            acc[m] = X[i, m]
        for k in range(indptr[i], indptr[i + 1]):
            j = indices[k]
            v = data[k]
            for m in range(w):
                acc[m] -= v * X[j, m]
        d = inv_diag[i]
        for m in range(w):
            X[i, m] = acc[m] * d

    @_nb.njit(inline="always")
    def _row(indptr, indices, data, inv_diag, X, acc, i, w):  # pragma: no cover - compiled
        if w == CHUNK:  # the literal width: the loops are unrolled and vectorised
            _row_w(indptr, indices, data, inv_diag, X, acc, i, CHUNK)
        else:
            _row_w(indptr, indices, data, inv_diag, X, acc, i, w)

    @_nb.njit(inline="always")
    def _substitute(indptr, indices, data, inv_diag, X, acc, lower):  # pragma: no cover - compiled
        n, w = X.shape
        if lower:
            first = n  # rows above the chunk's first non-zero stay zero
            for i in range(n):
                nz = False
                for m in range(w):
                    nz |= X[i, m] != 0.0
                if nz:
                    first = i
                    break
            for i in range(first, n):
                _row(indptr, indices, data, inv_diag, X, acc, i, w)
        else:
            for i in range(n - 1, -1, -1):
                _row(indptr, indices, data, inv_diag, X, acc, i, w)

    @_nb.njit(cache=True, nogil=True)
    def _solve(indptr, indices, data, inv_diag, X, lower):  # pragma: no cover - compiled
        n, M = X.shape
        nch = (M + CHUNK - 1) // CHUNK
        for c in range(nch):
            m0 = c * CHUNK
            w = min(M, m0 + CHUNK) - m0
            buf = np.zeros((n, w))  # the chunk's columns, contiguous: a chunk-local working set
            for i in range(n):
                for m in range(w):
                    buf[i, m] = X[i, m0 + m]
            acc = np.empty(w)
            _substitute(indptr, indices, data, inv_diag, buf, acc, lower)
            for i in range(n):
                for m in range(w):
                    X[i, m0 + m] = buf[i, m]

    @_nb.njit(cache=True, nogil=True)
    def _lu_solve(B, pos_in, pos_out, p1, i1, v1, d1, p2, i2, v2, d2, out, c0, step):  # pragma: no cover
        # out[pos_out^-1] = T2^{-1} T1^{-1} (B permuted by pos_in) for the column chunks c0, c0 + step, ...;
        # T1 lower, T2 upper. Releases the GIL: interleaved chunk sets run in parallel Python threads (interleaved
        # because sorted columns make early chunks costlier).
        n, M = B.shape
        nch = (M + CHUNK - 1) // CHUNK
        for c in range(c0, nch, step):
            m0 = c * CHUNK
            w = min(M, m0 + CHUNK) - m0
            buf = np.zeros((n, w))
            for s in range(n):
                ps = pos_in[s]
                for m in range(w):
                    buf[ps, m] = B[s, m0 + m]
            acc = np.empty(w)
            _substitute(p1, i1, v1, d1, buf, acc, True)
            _substitute(p2, i2, v2, d2, buf, acc, False)
            for s in range(n):
                ps = pos_out[s]
                for m in range(w):
                    out[s, m0 + m] = buf[ps, m]

    @_nb.njit(cache=True, nogil=True)
    def _turn_products(expc, tfrom, tto, W, Z, out, t0, t1):  # pragma: no cover - compiled
        M = W.shape[1]
        for t in range(t0, t1):
            a = tfrom[t]
            b = tto[t]
            acc = 0.0
            for m in range(M):
                acc += W[a, m] * Z[b, m]
            out[t] = expc[t] * acc


def solve_triangular_block(indptr: np.ndarray, indices: np.ndarray, data: np.ndarray, inv_diag: np.ndarray,
                           X: np.ndarray, *, lower: bool) -> np.ndarray:
    """Solve ``T X = B`` in place for a sparse triangular ``T`` and a dense (n, M) block ``X`` (holding ``B``).

    Parameters
    ----------
    indptr, indices, data : numpy.ndarray
        CSR arrays of ``T`` without its diagonal (int64 / int64 / float64).
    inv_diag : numpy.ndarray, shape (n,)
        ``1 / diag(T)``.
    X : numpy.ndarray, shape (n, M), C-ordered float64
        Right-hand sides on entry, the solution on return (the same array).
    lower : bool
        True for a lower, False for an upper triangular ``T``.

    Raises
    ------
    RuntimeError
        If numba is not installed (check :data:`HAVE_NUMBA` first).
    """
    if not HAVE_NUMBA:
        raise RuntimeError("numba is not installed: pip install 'drive_irl[fast]'")
    if not (X.flags.c_contiguous and X.dtype == np.float64):
        raise ValueError("X must be a C-ordered float64 array")
    _solve(indptr, indices, data, inv_diag, X, lower)
    return X


def solve_lu_block(B: np.ndarray, first: tuple, second: tuple, pos_in: np.ndarray,
                   pos_out: np.ndarray) -> np.ndarray:
    """``X`` with ``X[pos_out] = T2^{-1} T1^{-1} V`` where ``V[pos_in] = B``: one LU solve of an (n, M) block.

    Parameters
    ----------
    B : numpy.ndarray, shape (n, M)
        Right-hand sides (not modified).
    first, second : tuple of numpy.ndarray
        ``(indptr, indices, data, inv_diag)`` of the lower ``T1`` and the upper ``T2`` (diagonals removed).
    pos_in, pos_out : numpy.ndarray of int64, shape (n,)
        Row ``s`` of ``B`` is row ``pos_in[s]`` of the permuted system; row ``s`` of the result is row
        ``pos_out[s]`` of its solution. For ``A = Pr^T L U Pc^T`` (SuperLU): ``A X = B`` is ``T1 = L``,
        ``T2 = U``, ``pos_in = perm_r``, ``pos_out = perm_c``; ``A^T X = B`` is ``T1 = U^T``, ``T2 = L^T``,
        ``pos_in = perm_c``, ``pos_out = perm_r``.

    Notes
    -----
    The columns are processed in chunks of :data:`CHUNK` (in parallel); a chunk's forward substitution starts at
    its first non-zero row (``B = e_d`` is zero above ``d``'s position), so callers with sparse right-hand sides
    should order the columns by that position (:func:`drive_irl.mdp.recursive_logit.batch_gradient_terms` does).
    """
    if not HAVE_NUMBA:
        raise RuntimeError("numba is not installed: pip install 'drive_irl[fast]'")
    B = np.ascontiguousarray(B, dtype=np.float64)
    out = np.empty_like(B)
    nch = -(-B.shape[1] // CHUNK)
    _in_threads(lambda k, K: _lu_solve(B, pos_in, pos_out, *first, *second, out, k, K), nch, B.size,
                interleaved=True)
    return out


def turn_products(expc: np.ndarray, turn_from: np.ndarray, turn_to: np.ndarray, W: np.ndarray,
                  Z: np.ndarray) -> np.ndarray:
    """``D[t] = expc[t] * sum_m W[turn_from[t], m] * Z[turn_to[t], m]``, shape (T,): expected turn visits.

    ``W`` and ``Z`` are C-ordered (S, M) float64 blocks (adjoint and path sums of M destinations).
    """
    if not HAVE_NUMBA:
        raise RuntimeError("numba is not installed: pip install 'drive_irl[fast]'")
    out = np.empty(len(expc))
    W, Z = np.ascontiguousarray(W), np.ascontiguousarray(Z)
    _in_threads(lambda a, b: _turn_products(expc, turn_from, turn_to, W, Z, out, a, b), len(expc), W.size)
    return out


#: Threads for the kernels: the CPUs this process may run on (``threads(n)`` changes it).
THREADS = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
#: Below this many array elements a block is solved in the calling thread (thread start-up costs more).
MIN_PARALLEL_SIZE = 200_000
_POOL: dict[int, ThreadPoolExecutor] = {}


def threads(n: int) -> None:
    """Set how many threads the kernels use (1: no threads)."""
    global THREADS
    THREADS = max(1, int(n))


def _in_threads(fn, n_items: int, size: int, *, interleaved: bool = False) -> None:
    """``fn(a, b)`` over ``range(n_items)`` split into :data:`THREADS` contiguous parts ``[a, b)``, in a thread
    pool; ``interleaved``: ``fn(k, K)`` for thread ``k`` of ``K`` (items ``k, k + K, ...``).

    Why Python threads, not ``numba.prange``: the kernels release the GIL, and a plain pool neither spins
    worker threads between calls (numba's workqueue layer does, which starves other processes on a shared
    machine) nor clashes with torch's OpenMP runtime in the same process.
    """
    k = min(THREADS, n_items)
    if k <= 1 or size < MIN_PARALLEL_SIZE:
        fn(0, 1) if interleaved else fn(0, n_items)
        return
    pool = _POOL.get(k)
    if pool is None:
        pool = _POOL[k] = ThreadPoolExecutor(max_workers=k, thread_name_prefix="drive_irl_tri")
    if interleaved:
        parts = [(i, k) for i in range(k)]
    else:
        bounds = np.linspace(0, n_items, k + 1).astype(int)
        parts = [(int(a), int(b)) for a, b in itertools.pairwise(bounds)]
    for f in [pool.submit(fn, a, b) for a, b in parts]:
        f.result()
