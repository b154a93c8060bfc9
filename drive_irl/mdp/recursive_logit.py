"""Exact MaxEnt route choice on a road network as a sparse linear system: the recursive logit.

Paper: Fosgerau, Frejinger & Karlstrom (2013), "A link based network route choice model with unrestricted
choice set", Transportation Research Part B 56, 70-80 (https://doi.org/10.1016/j.trb.2013.07.012).

Infinite-horizon MaxEnt (Ziebart et al. 2008) on a deterministic road network is the recursive logit: with
``z_d(s) = exp(-V(s; d))`` the Bellman equation ``V(s) = -log sum_t exp(-c_t - V(to_t))`` becomes *linear*,

    z_d = M_d z_d + e_d,        M[s, b] = exp(-c(s -> b)),

where ``M_d`` is ``M`` with the row of the destination ``d`` removed (a trip ends when it enters ``d``). One
matrix per destination would need one factorisation per destination; it does not, because ``I - M_d`` is a
rank-one change of ``A = I - M``. With ``y_d = A^{-1} e_d`` (Sherman-Morrison, using ``(M y_d)(d) = y_d(d) - 1``)

    z_d = y_d / y_d(d),

so one sparse LU of ``A`` (``scipy.sparse.linalg.splu``, SuperLU with a COLAMD ordering) per cost vector
serves every destination: the right-hand sides are columns of the identity, solved in batches (by a
level-scheduled triangular solve over all columns at once, see :class:`_LevelTriangular`). ``y_d(s)`` sums
the weights of all paths from ``s`` to ``d``; dividing by ``y_d(d)`` (the loops through ``d``) keeps only the
paths that stop at their first arrival.

Gradient (adjoint): for the trips to ``d`` from origins ``o_i``, the expected number of times turn
``t = (s -> b)`` (``s != d``) is taken is ``w_d(s) exp(-c_t) z_d(b)``, where ``w_d = (I - M_d)^{-T} q_d`` and
``q_d = sum_i e_{o_i} / z_d(o_i)``. Again by Sherman-Morrison, ``w_d = A^{-T} q_d - n_d A^{-T} e_d`` off
``d`` (``n_d`` trips), i.e. ``w_d = A^{-T} (q_d - n_d e_d)``: one more column per destination, solved with the
same factor transposed. Per iteration: one factorisation and ``2 M`` solves for ``M`` destinations.

Why not the soft value iteration of :mod:`drive_irl.mdp.roads` (kept as ``solver="value-iteration"``): its
number of sweeps grows with the network's diameter in turns divided by how fast the soft values contract, which on
city networks with small costs per turn is hundreds of dense (S, M) sweeps; the linear system is solved exactly
in one factorisation whatever the costs.

Divergence: the path sums are finite only if the spectral radius of ``M_d`` is below 1 (costs large enough for
the network's cycles). Otherwise the linear solution is not a path sum: it has negative or non-finite entries,
and :class:`PathSumDivergence` is raised (checked on every solution, so nothing wrong is returned silently).

Index conventions as in :mod:`drive_irl.mdp.roads`: ``s`` edge (state), ``t`` turn, ``m`` column of a
destination batch; ``Z[s, m] = z_{dests[m]}(s)`` (0 where ``dests[m]`` cannot be reached from ``s``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import spilu, splu

from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork, RouteError
from drive_irl.mdp.triangular import HAVE_NUMBA, solve_lu_block, solve_triangular_block, turn_products

__all__ = [
    "PathSumDivergence",
    "RecursiveLogit",
    "batch_gradient_terms",
    "factorize",
    "log_partition",
]

#: Relative tolerance below zero for an entry of ``z`` before the solution is declared divergent.
NEGATIVE_TOL = 1e-9


class PathSumDivergence(RouteError):
    """The MaxEnt path sums diverge (spectral radius of ``M`` >= 1): the costs are too small for the cycles."""


class _LevelTriangular:
    """Solve ``T X = B`` for a sparse triangular ``T`` (CSR) and a dense (S, M) block ``B``, level by level.

    Why not ``SuperLU.solve``: on road networks its supernodes are single columns and its triangular solves run
    at a few tens of Mflop/s, one right-hand side at a time (about 50 ms per column on a 70,000-link city), while
    a fit needs thousands of columns per iteration. Rows are grouped into levels (a row depends only on rows of
    earlier levels: Kahn's topological sort, vectorised); each level is one scipy CSR x dense product over all M
    columns, so the work is ``nnz(T) * M`` in C and the Python overhead is per level (hundreds), not per row.
    """

    def __init__(self, T: sp.csr_matrix, levels: list[np.ndarray] | None = None):
        T = T.tocsr()
        self.n = T.shape[0]
        diag = T.diagonal()
        off = (T - sp.diags(diag)).tocsr()
        off.eliminate_zeros()
        self.levels = levels if levels is not None else _levels(off)
        # rows and columns in level order: each level is then a contiguous block that depends on the rows
        # before it only, so a solve is slices and products, no fancy indexing per level
        self.order = np.concatenate(self.levels)
        bounds = np.cumsum([0] + [len(r) for r in self.levels])
        Tp = off[self.order][:, self.order].tocsr()
        self.blocks = [(int(a), int(b), Tp[a:b, :a] if a else None) for a, b in itertools.pairwise(bounds)]
        self.inv_diag = (1.0 / diag[self.order])[:, None]

    def solve(self, B: np.ndarray) -> np.ndarray:
        X = B[self.order]
        for a, b, blk in self.blocks:
            if blk is not None and blk.nnz:
                X[a:b] -= blk @ X[:a]
            X[a:b] *= self.inv_diag[a:b]
        out = np.empty_like(X)
        out[self.order] = X
        return out


def _levels(off: sp.csr_matrix) -> list[np.ndarray]:
    """Rows of a triangular matrix's off-diagonal pattern grouped into dependency levels (Kahn's algorithm)."""
    n = off.shape[0]
    cnt = np.diff(off.indptr).astype(np.int64)
    dep = off.tocsc()  # column j lists the rows that depend on row j
    ready = np.flatnonzero(cnt == 0)
    out = []
    done = 0
    while len(ready):
        out.append(ready)
        done += len(ready)
        starts, ends = dep.indptr[ready], dep.indptr[ready + 1]
        total = int((ends - starts).sum())
        if total == 0:
            break
        idx = np.repeat(starts - np.concatenate([[0], np.cumsum(ends - starts)[:-1]]), ends - starts) + np.arange(total)
        rows, dec = np.unique(dep.indices[idx], return_counts=True)  # O(work of this level), not O(n)
        cnt[rows] -= dec
        ready = rows[cnt[rows] == 0]
    if done != n:
        raise RouteError("internal error: the LU factor is not triangular")
    return out


class _Triangular:
    """One triangular factor as the arrays :func:`drive_irl.mdp.triangular.solve_triangular_block` takes."""

    def __init__(self, T: sp.spmatrix, *, lower: bool):
        T = T.tocsr()
        off = (sp.tril(T, k=-1) if lower else sp.triu(T, k=1)).tocsr()
        self.indptr = off.indptr.astype(np.int64)
        self.indices = off.indices.astype(np.int64)
        self.data = off.data.astype(np.float64)
        self.inv_diag = 1.0 / T.diagonal()
        self.lower = lower
        self.arrays = (self.indptr, self.indices, self.data, self.inv_diag)

    def solve(self, X: np.ndarray) -> np.ndarray:
        return solve_triangular_block(*self.arrays, X, lower=self.lower)


class _CompiledFactor:
    """``A = Pr^T L U Pc^T`` from SuperLU, solved with the compiled kernels of :mod:`drive_irl.mdp.triangular`."""

    def __init__(self, lu):
        self.perm_r, self.perm_c = lu.perm_r.astype(np.int64), lu.perm_c.astype(np.int64)
        L, U = lu.L.tocsr(), lu.U.tocsr()
        self.nnz = int(L.nnz + U.nnz)
        self.L, self.U = _Triangular(L, lower=True), _Triangular(U, lower=False)
        self.Ut, self.Lt = _Triangular(U.T, lower=True), _Triangular(L.T, lower=False)

    def solve(self, B: np.ndarray, trans: str = "N") -> np.ndarray:
        B = np.asarray(B, dtype=float)
        if B.ndim == 1:
            return self.solve(B[:, None], trans)[:, 0]
        if trans == "N":  # L U (Pc^T x) = Pr b
            return solve_lu_block(B, self.L.arrays, self.U.arrays, self.perm_r, self.perm_c)
        return solve_lu_block(B, self.Ut.arrays, self.Lt.arrays, self.perm_c, self.perm_r)  # U^T L^T (Pr x) = Pc^T b


class _Factor:
    """``A = Pr^T L U Pc^T`` from SuperLU, with level-scheduled solves of ``A X = B`` and ``A^T X = B``.

    The scipy-only path (numba not installed, or ``backend="levels"``).
    """

    def __init__(self, lu, *, levels: bool = True):
        self.perm_r, self.perm_c = lu.perm_r, lu.perm_c
        self.superlu = None if levels else lu
        L, U = lu.L.tocsr(), lu.U.tocsr()
        self.nnz = int(L.nnz + U.nnz)
        if not levels:  # a few columns only (one destination): SuperLU's own solve, no level structure to build
            return
        self.L = _LevelTriangular(L)
        self.U = _LevelTriangular(U)
        self.Ut = _LevelTriangular(U.T.tocsr())
        self.Lt = _LevelTriangular(L.T.tocsr())

    def solve(self, B: np.ndarray, trans: str = "N") -> np.ndarray:
        B = np.asarray(B, dtype=float)
        if B.ndim == 1 and self.superlu is None:
            return self.solve(B[:, None], trans)[:, 0]
        if self.superlu is not None:
            return self.superlu.solve(B, trans=trans)
        if trans == "N":  # L U (Pc^T x) = Pr b
            pb = np.empty_like(B)
            pb[self.perm_r] = B
            return self.U.solve(self.L.solve(pb))[self.perm_c]
        v = np.empty_like(B)  # U^T L^T (Pr x) = Pc^T b
        v[self.perm_c] = B
        return self.Lt.solve(self.Ut.solve(v))[self.perm_r]


class _IterativeFactor:
    """Solves of ``A X = B`` and ``A^T X = B`` without a full factor: an incomplete LU ``P ~ A`` (``spilu``) and
    preconditioned iterative refinement ``X <- X + P^{-1} (B - A X)`` over all columns of the block at once.

    For the large networks where the complete factor's fill does not fit (a 10^6-link grid: ~2.4e8 non-zeros
    extrapolated, against ~1e7 for the ILU). Why refinement and not GMRES: ``A = I - M`` is a non-singular
    M-matrix exactly when the path sums converge, and the incomplete LU of an M-matrix is a regular splitting
    (Meijerink & van der Vorst 1977), so ``rho(I - P^{-1} A) < 1`` and the plain iteration converges -- one sparse
    product and one block solve with the compiled kernels per sweep, for every column together (scipy's GMRES
    runs one column at a time). An error that grows, or does not shrink in :data:`STALL_SWEEPS` sweeps, means the
    splitting is not convergent, i.e. (up to the ILU's dropping) the path sums diverge: :class:`PathSumDivergence`.

    Stopping: the componentwise backward error ``|B - A X| <= rtol * (|A| |X| + |B|)`` in every entry (Oettli &
    Prager 1964): a normwise one would leave the tiny path sums of far-away edges (1e-20 of the largest) with large
    relative errors, and ``V = -log z`` needs each to relative accuracy (down to :data:`UNDERFLOW_FLOOR` of the
    column's largest entry). At most ``max_iter`` sweeps; ``sweeps``
    records the sweeps of each solve.
    """

    def __init__(self, A: sp.csc_matrix, *, drop_tol: float, fill_factor: float, rtol: float, max_iter: int):
        self.A = A.tocsr()
        self.At = A.T.tocsr()
        self.absA, self.absAt = abs(self.A), abs(self.At)
        ilu = spilu(A, drop_tol=drop_tol, fill_factor=fill_factor, diag_pivot_thresh=0.0)
        self.P = _CompiledFactor(ilu) if HAVE_NUMBA else _Factor(ilu)
        self.nnz = self.P.nnz
        self.rtol, self.max_iter = rtol, max_iter
        self.sweeps: list[int] = []

    def solve(self, B: np.ndarray, trans: str = "N") -> np.ndarray:
        B = np.asarray(B, dtype=float)
        if B.ndim == 1:
            return self.solve(B[:, None], trans)[:, 0]
        Aop, absA = (self.A, self.absA) if trans == "N" else (self.At, self.absAt)
        X = self.P.solve(B, trans)
        absB = np.abs(B)
        best, best_sweep = np.inf, 0
        for sweep in range(1, self.max_iter + 1):
            R = B - Aop @ X
            # componentwise (Oettli-Prager) backward error: path sums span hundreds of orders of magnitude and
            # V = -log z needs each entry to relative accuracy, which a normwise residual does not give
            # entries below UNDERFLOW_FLOOR of their column's largest (V over 460 nats above it) get that
            # absolute accuracy: near the double range's end relative accuracy is not representable
            scale = absA @ np.abs(X) + absB
            err = np.abs(R) / (self.rtol * np.maximum(scale, UNDERFLOW_FLOOR * scale.max(axis=0)) + 1e-300)
            worst = float(err.max())
            if worst <= 1.0 or not np.isfinite(worst):
                break
            # the error of an entry the ILU dropped stays near 1 until the corrections reach it (a few sweeps per
            # hop), so stalls are judged over a window: growth, or no progress in STALL_SWEEPS sweeps
            if worst < best:
                best, best_sweep = worst, sweep
            elif worst > 1e3 * best or sweep - best_sweep >= STALL_SWEEPS:
                break
            X += self.P.solve(R, trans)
        self.sweeps.append(sweep)
        if not worst <= 1.0:
            raise PathSumDivergence(
                f"ILU-preconditioned refinement did not converge ({sweep} sweeps, backward error {worst * self.rtol:.2e}): "
                "I - exp(-cost) is not a convergent splitting, i.e. route costs are too small for the network's "
                "cycles; raise the weights or use a finite RHIP horizon")
        return X


@dataclass
class RecursiveLogit:
    """A factorised ``A = I - M`` for one cost vector.

    Attributes
    ----------
    net : RoadNetwork
    costs : numpy.ndarray, shape (T,)
        Turn costs (>= :data:`~drive_irl.mdp.roads.COST_FLOOR`).
    expc : numpy.ndarray, shape (T,)
        ``exp(-costs)``, the non-zeros of ``M``.
    lu : _Factor
        The LU factor of ``A`` (SuperLU), with ``solve(B, trans="N" | "T")`` for dense (S, M) blocks.
    """

    net: RoadNetwork
    costs: np.ndarray
    expc: np.ndarray
    lu: object

    @property
    def factor_nnz(self) -> int:
        """Non-zeros of L + U (the memory of the factor is about 12 bytes each)."""
        return self.lu.nnz

    def solve_z(self, dests: np.ndarray) -> np.ndarray:
        """``Z[s, m] = z_{dests[m]}(s)``, shape (S, M): the path sums to each destination.

        Raises
        ------
        PathSumDivergence
            If a solution has a negative or non-finite entry (spectral radius >= 1).
        """
        dests = np.asarray(dests, dtype=np.int64)
        S, M = self.net.n_states, len(dests)
        E = np.zeros((S, M))
        E[dests, np.arange(M)] = 1.0
        with np.errstate(all="ignore"):
            Y = self.lu.solve(E)
            Z = Y / Y[dests, np.arange(M)][None, :]
        _check(Z, dests, self.net)
        np.maximum(Z, 0.0, out=Z)  # round-off below zero on edges that cannot reach the destination
        return Z


def _check(Z: np.ndarray, dests: np.ndarray, net: RoadNetwork) -> None:
    # two reductions along rows (min and max propagate NaN, so a non-finite column fails `isfinite`); a column is
    # divergent when it has an entry below -NEGATIVE_TOL * max(1, max |Z|)
    mn, mx = Z.min(axis=0, initial=np.inf), Z.max(axis=0, initial=-np.inf)
    ok_finite = np.isfinite(mn) & np.isfinite(mx)
    with np.errstate(invalid="ignore"):
        ok_sign = mn >= -NEGATIVE_TOL * np.maximum(1.0, np.maximum(mx, -mn))
    bad = ~(ok_finite & ok_sign)
    if bad.any():
        m = int(np.flatnonzero(bad)[0])
        raise PathSumDivergence(
            f"MaxEnt path sums to destination edge {net.edge_ids[int(dests[m])]!r} diverge (the spectral radius of "
            f"exp(-cost) over the turns is >= 1: route costs are too small for the network's cycles); raise the "
            f"weights / start from larger ones, or use a finite RHIP horizon"
        )


#: Block-solve backends of :func:`factorize`: compiled kernels (numba), scipy level scheduling, "auto", or
#: "iterative" (incomplete LU + refinement, for networks whose complete factor does not fit in memory).
BACKENDS = ("auto", "numba", "levels", "iterative")
#: ``spilu`` options of the "iterative" backend. On the 99k-link grid (8 destinations): drop tolerance 1e-4 /
#: fill cap 10 gave 2.7M non-zeros and 70 sweeps (14 CPU s), 1e-6 / 30 4.3M and 18 sweeps (3.9 CPU s), 1e-8 / 50
#: 5.7M and 13 sweeps (3.8 CPU s); the complete LU has 12.2M.
ILU_DROP_TOL = 1e-6
ILU_FILL_FACTOR = 30.0
#: Normwise backward error at which the "iterative" backend stops, and its sweep limit.
ITERATIVE_RTOL = 1e-13
ITERATIVE_MAX_ITER = 500
#: Path sums below this fraction of their column's largest are solved by the "iterative" backend to absolute
#: (not relative) accuracy: ``exp(-460)``, far beyond any route's likelihood that matters.
UNDERFLOW_FLOOR = 1e-200
#: The "iterative" backend gives up (path sums divergent) after this many sweeps without a smaller error.
STALL_SWEEPS = 20


def factorize(net: RoadNetwork, costs: np.ndarray, *, many_columns: bool = True,
              backend: str = "auto") -> RecursiveLogit:
    """Build ``A = I - M`` with ``M[s, b] = exp(-c(s -> b))`` and factorise it once (sparse LU).

    Parameters
    ----------
    costs : numpy.ndarray, shape (T,)
        Turn costs; floored at :data:`~drive_irl.mdp.roads.COST_FLOOR`.
    many_columns : bool
        Prepare block solves (many destinations); False for one or two columns (SuperLU's own solve).
    backend : {"auto", "numba", "levels", "iterative"}
        How block solves run: ``"numba"`` the compiled kernels of :mod:`drive_irl.mdp.triangular` (parallel over
        columns; needs the ``fast`` extra), ``"levels"`` level-scheduled scipy CSR products, ``"auto"`` numba when
        it is installed. Both give the same numbers (to round-off). ``"iterative"``: no complete factor; an
        incomplete LU (``spilu``, :data:`ILU_DROP_TOL`, :data:`ILU_FILL_FACTOR`) preconditions iterative
        refinement to a backward error of :data:`ITERATIVE_RTOL` (see :class:`_IterativeFactor`) -- for networks
        whose complete LU fill does not fit in memory (10^6 links); it agrees with the LU to about 1e-10.

    Raises
    ------
    PathSumDivergence
        If ``A`` is singular (spectral radius exactly 1).
    ValueError
        For an unknown backend, or ``"numba"`` without numba installed.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: expected one of {list(BACKENDS)}, got {backend!r}")
    if backend == "numba" and not HAVE_NUMBA:
        raise ValueError("backend='numba' needs numba: pip install 'drive_irl[fast]'")
    costs = np.maximum(np.asarray(costs, dtype=float), COST_FLOOR)
    S = net.n_states
    expc = np.exp(-costs)
    Mm = sp.csr_matrix((expc, net.turn_to, net.out_ptr), shape=(S, S))
    A = (sp.identity(S, format="csr") - Mm).tocsc()
    try:
        if backend == "iterative":
            return RecursiveLogit(net, costs, expc, _IterativeFactor(
                A, drop_tol=ILU_DROP_TOL, fill_factor=ILU_FILL_FACTOR, rtol=ITERATIVE_RTOL, max_iter=ITERATIVE_MAX_ITER))
        # diagonal pivots: I - M is a non-singular M-matrix wherever the path sums converge, whose LU needs no
        # pivoting (and keeps the factor as sparse as the ordering makes it)
        lu = splu(A, diag_pivot_thresh=0.0)
    except RuntimeError as exc:  # "Factor is exactly singular"
        raise PathSumDivergence(f"I - exp(-cost) is singular ({exc}): route costs are too small for the network's "
                                "cycles; raise the weights or use a finite RHIP horizon") from None
    if many_columns and backend != "levels" and HAVE_NUMBA:
        return RecursiveLogit(net, costs, expc, _CompiledFactor(lu))
    return RecursiveLogit(net, costs, expc, _Factor(lu, levels=many_columns))


def log_partition(net: RoadNetwork, costs: np.ndarray, dests: np.ndarray, *, batch_size: int = 256,
                  rl: RecursiveLogit | None = None) -> np.ndarray:
    """MaxEnt soft cost-to-go ``V[s, m] = -log z_{dests[m]}(s)``, shape (S, M) (inf where unreachable).

    The same values as ``rhip_backward(net, costs, dests, horizon=None).V_soft``, without iterating.
    """
    rl = rl or factorize(net, costs)
    dests = np.asarray(dests, dtype=np.int64)
    out = np.empty((net.n_states, len(dests)))
    for b0 in range(0, len(dests), batch_size):
        with np.errstate(divide="ignore"):
            out[:, b0:b0 + batch_size] = -np.log(rl.solve_z(dests[b0:b0 + batch_size]))
    return out


def batch_gradient_terms(rl: RecursiveLogit, dests: np.ndarray, origins: np.ndarray, cols: np.ndarray, *,
                         per_destination: bool = False) -> tuple[float, np.ndarray]:
    """For one batch of destinations: ``sum_i V(o_i; d_i)`` and the expected turn visits (T,) of its trips.

    Parameters
    ----------
    rl : RecursiveLogit
        The factor of this iteration's costs.
    dests : numpy.ndarray of int, shape (M,)
        Distinct destination edges of the batch.
    origins, cols : numpy.ndarray of int, shape (N,)
        Origin edge of each trip and the column of its destination in ``dests``.
    per_destination : bool
        Return the visits as (T, M), per destination, instead of their sum (T,).

    Raises
    ------
    RouteError
        If a trip's destination cannot be reached from its origin (or its path sum underflows to 0).
    PathSumDivergence
        If the path sums diverge.
    """
    net = rl.net
    dests = np.asarray(dests, dtype=np.int64)
    origins = np.asarray(origins, dtype=np.int64)
    cols = np.asarray(cols, dtype=np.int64)
    S, M = net.n_states, len(dests)
    ar = np.arange(M)
    unsort = None
    if isinstance(rl.lu, _CompiledFactor):
        # destinations in the order of their rows in L: each chunk of columns e_d then starts its forward
        # substitution near its own first non-zero row (about half of L's rows skipped on average)
        order = np.argsort(rl.lu.perm_r[dests], kind="stable")
        unsort = np.empty_like(order)
        unsort[order] = ar
        dests, cols = dests[order], unsort[cols]
    Z = rl.solve_z(dests)
    zo = Z[origins, cols]
    if not (zo > 0).all():
        i = int(np.flatnonzero(~(zo > 0))[0])
        raise RouteError(f"destination edge {net.edge_ids[int(dests[cols[i]])]!r} is unreachable from origin edge "
                         f"{net.edge_ids[int(origins[i])]!r} under the model (or its path sum exp(-cost) underflows: "
                         "costs of thousands of nats; rescale the features)")
    vsum = float(-np.log(zo).sum())
    # adjoint: w_d = A^{-T} q_d - n_d A^{-T} e_d = A^{-T} (q_d - n_d e_d), one column per destination
    Q = np.zeros((S, M))
    np.add.at(Q, (origins, cols), 1.0 / zo)
    Q[dests, ar] -= np.bincount(cols, minlength=M).astype(float)
    with np.errstate(all="ignore"):
        W = rl.lu.solve(Q, trans="T")
    W[dests, ar] = 0.0  # a trip at its destination takes no further turn
    if not np.isfinite(W).all():
        raise PathSumDivergence("MaxEnt adjoint solution is not finite: route costs are too small for the cycles")
    # expected visits of turn t = (s -> b): exp(-c_t) * sum_m W[s, m] Z[b, m]; row blocks bound the memory
    if per_destination:
        out = rl.expc[:, None] * W[net.turn_from] * Z[net.turn_to]
        return vsum, out if unsort is None else out[:, unsort]
    if HAVE_NUMBA and isinstance(rl.lu, (_CompiledFactor, _IterativeFactor)):
        return vsum, turn_products(rl.expc, net.turn_from, net.turn_to, W, Z)
    D = np.empty(net.n_turns)
    step = max(1, 4_000_000 // max(M, 1))
    for t0 in range(0, net.n_turns, step):
        sl = slice(t0, t0 + step)
        D[sl] = rl.expc[sl] * np.einsum("tm,tm->t", W[net.turn_from[sl]], Z[net.turn_to[sl]])
    return vsum, D
