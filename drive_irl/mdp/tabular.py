"""Finite MDPs as arrays, and the numerics every IRL algorithm shares.

An MDP here is data, not behaviour: a sparse transition matrix ``P`` of shape ``(S*A, S)`` whose row
``s*A + a`` is the distribution of the next state after action ``a`` in state ``s``; a feature array; an initial
distribution. The functions below are written once and reused by MaxEnt (Ziebart et al. 2008), deep MaxEnt,
Bayesian IRL and the classic baselines:

* :func:`soft_value_iteration` -- the MaxEnt "backward pass" in log space (logsumexp, never ``exp`` of large
  numbers), finite horizon (time-indexed) or discounted (stationary).
* :func:`occupancy` -- the "forward pass": expected state-action visitation frequencies.
* :func:`value_iteration`, :func:`policy_evaluation`, :func:`policy_iteration` -- hard planning.

Index conventions: ``V[s]`` or ``V[t, s]``; ``Q[s, a]`` or ``Q[t, s, a]``; policies ``pi[s, a]`` or
``pi[t, s, a]``; ``D[s, a]`` is the (discounted) number of times the pair is visited. Rewards are per
state-action, ``r[s, a]``, in reward units per step.

States flagged ``terminal`` end the episode on arrival: their value is 0 and no visitation flows out of them
(the road MDP's destinations). An *absorbing* state with a reward (a crash that keeps costing) is modelled
instead by a self-loop in ``P``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from drive_irl.errors import DriveIRLError

__all__ = [
    "TabularMDP",
    "SoftPlan",
    "soft_value_iteration",
    "occupancy",
    "long_run_distribution",
    "value_iteration",
    "policy_evaluation",
    "policy_iteration",
    "greedy_policy",
    "MDPError",
]


class MDPError(DriveIRLError):
    """A malformed MDP: the message carries the shapes it got and what it expected."""


@dataclass
class TabularMDP:
    """A finite MDP with sparse transitions.

    Attributes
    ----------
    P : scipy.sparse.csr_matrix, shape (S*A, S)
        ``P[s*A + a, s2]`` = probability of ``s2`` after action ``a`` in ``s``. Rows sum to 1 (rows of terminal
        states are ignored).
    n_actions : int
        A.
    features : numpy.ndarray, shape (S, A, K)
        Feature vector of each state-action pair (state features are broadcast over actions).
    p0 : numpy.ndarray, shape (S,)
        Initial state distribution.
    feature_names : list of str
        K names.
    discount : float
        gamma in (0, 1]; 1 means undiscounted (finite horizon required).
    terminal : numpy.ndarray of bool, shape (S,), optional
        States where the episode ends.
    action_mask : numpy.ndarray of bool, shape (S, A), optional
        Allowed actions; disallowed ones get probability 0 in every policy.
    state_names : list of str, optional
        Human-readable names of the states (for reports).
    """

    P: sp.csr_matrix
    n_actions: int
    features: np.ndarray
    p0: np.ndarray
    feature_names: list[str]
    discount: float = 1.0
    terminal: np.ndarray | None = None
    action_mask: np.ndarray | None = None
    state_names: list[str] | None = None
    _PT: sp.csr_matrix | None = field(default=None, repr=False)
    _Pdense: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self.P = sp.csr_matrix(self.P)
        S = self.P.shape[1]
        A = self.n_actions
        if self.P.shape != (S * A, S):
            raise MDPError(f"Malformed P: P.shape: {self.P.shape}, expected (S*A, S) = ({S * A}, {S}) with A={A}")
        f = np.asarray(self.features, dtype=float)
        if f.ndim == 2:
            f = np.repeat(f[:, None, :], A, axis=1)
        if f.shape[:2] != (S, A):
            raise MDPError(f"Malformed features: features.shape: {np.shape(self.features)}, expected (S, A, K) = ({S}, {A}, K)")
        self.features = f
        if len(self.feature_names) != f.shape[2]:
            raise MDPError(f"feature_names has {len(self.feature_names)} names for {f.shape[2]} features")
        self.p0 = np.asarray(self.p0, dtype=float)
        if self.p0.shape != (S,) or not np.isclose(self.p0.sum(), 1.0):
            raise MDPError(f"Malformed p0: shape {self.p0.shape}, sum {self.p0.sum():.6g}; expected shape ({S},), sum 1")
        if not 0.0 < self.discount <= 1.0:
            raise MDPError(f"discount {self.discount} outside (0, 1]")
        if self.terminal is not None:
            self.terminal = np.asarray(self.terminal, dtype=bool)
        if self.action_mask is not None:
            self.action_mask = np.asarray(self.action_mask, dtype=bool)
            if self.action_mask.shape != (S, A):
                raise MDPError(f"Malformed action_mask: shape {self.action_mask.shape}, expected ({S}, {A})")
            if not self.action_mask.any(axis=1).all():
                raise MDPError(f"action_mask: state {int(np.flatnonzero(~self.action_mask.any(axis=1))[0])} has no allowed action")

    @property
    def n_states(self) -> int:
        return self.P.shape[1]

    @property
    def n_features(self) -> int:
        return self.features.shape[2]

    @property
    def PT(self) -> sp.csr_matrix:
        """``P`` transposed, as CSR (built lazily: only the forward pass needs it)."""
        if self._PT is None:
            self._PT = sp.csr_matrix(self.P.T)
        return self._PT

    def dense_P(self) -> np.ndarray:
        """``P`` as a dense (S*A, S) array, built lazily and cached (only small MDPs' solvers use it)."""
        if self._Pdense is None:
            self._Pdense = self.P.toarray()
        return self._Pdense

    def reward(self, weights: np.ndarray) -> np.ndarray:
        """Linear reward ``r[s, a] = features[s, a] @ weights``, shape (S, A)."""
        return self.features @ np.asarray(weights, dtype=float)

    def expected_next(self, V: np.ndarray) -> np.ndarray:
        """``E[V(s') | s, a]`` as an (S, A) array; ``V`` of shape (S,) or (S, M) gives (S, A) or (S, A, M)."""
        out = self.P @ V
        return out.reshape((self.n_states, self.n_actions) + np.shape(V)[1:])


class SoftPlan:
    """Result of :func:`soft_value_iteration`.

    ``V`` is indexed ``V[s]`` (discounted) or ``V[t, s]`` (finite horizon, t = 0..H-1), ``Q`` likewise with a
    trailing action axis, ``log_pi`` has the shape of ``Q``. ``iterations`` is the number of sweeps done.

    A finite-horizon plan keeps only ``V`` (shape (H, S)): the per-step ``Q[t]`` and ``log_pi[t]`` (shape
    (S, A)) are recomputed from ``V[t + 1]`` by :meth:`step_log_pi` / :meth:`step_pi` with the very operations
    of the backward pass, so they are bit-identical to storing them, while the plan's memory is H x S instead of
    3 x H x S x A doubles (the forward pass, :func:`occupancy`, streams them one step at a time). The full
    (H, S, A) arrays ``Q``, ``log_pi`` and ``pi`` are built on first access (and cached) for callers that
    want them whole.
    """

    def __init__(self, V: np.ndarray, Q: np.ndarray | None, log_pi: np.ndarray | None, iterations: int, *,
                 mdp: TabularMDP | None = None, reward: np.ndarray | None = None, temperature: float = 1.0) -> None:
        self.V = V
        self.iterations = iterations
        self._Q = Q
        self._log_pi = log_pi
        self._pi: np.ndarray | None = None
        self._mdp = mdp  # what a finite-horizon plan recomputes Q[t] from (plain data: the plan pickles)
        self._reward = reward
        self._temperature = temperature

    @property
    def horizon(self) -> int | None:
        """H for a time-indexed plan, None for a stationary (discounted) one."""
        return self.V.shape[0] if self.V.ndim == 2 else None

    def step_Q(self, t: int) -> np.ndarray:
        """``Q[t]``, shape (S, A) (the stationary ``Q`` for a discounted plan)."""
        if self._Q is not None:
            return self._Q if self.horizon is None else self._Q[t]
        assert self._mdp is not None and self._reward is not None
        H = self.V.shape[0]
        Vn = self.V[t + 1] if t + 1 < H else np.zeros(self.V.shape[1])
        return _soft_backup(self._mdp, self._reward, Vn, self._temperature)[1]

    def step_log_pi(self, t: int) -> np.ndarray:
        """``log_pi[t] = (Q[t] - V[t]) / T``, shape (S, A) (the stationary one for a discounted plan)."""
        if self._log_pi is not None:
            return self._log_pi if self.horizon is None else self._log_pi[t]
        lp = self.step_Q(t) - self.V[t][:, None]
        return lp if self._temperature == 1.0 else lp / self._temperature

    def step_pi(self, t: int) -> np.ndarray:
        """``pi[t] = exp(log_pi[t])``, shape (S, A)."""
        if self._pi is not None:
            return self._pi if self.horizon is None else self._pi[t]
        return np.exp(self.step_log_pi(t))

    @property
    def Q(self) -> np.ndarray:
        if self._Q is None:
            self._Q = np.stack([self.step_Q(t) for t in range(self.V.shape[0])])
        return self._Q

    @property
    def log_pi(self) -> np.ndarray:
        if self._log_pi is None:
            self._log_pi = np.stack([self.step_log_pi(t) for t in range(self.V.shape[0])])
        return self._log_pi

    @property
    def pi(self) -> np.ndarray:
        if self._pi is None:
            self._pi = np.exp(self.log_pi)
        return self._pi


def _masked(mdp: TabularMDP, Q: np.ndarray) -> np.ndarray:
    if mdp.action_mask is not None:
        Q = np.where(mdp.action_mask, Q, -np.inf)
    return Q


def _logsumexp_rows(Q: np.ndarray) -> np.ndarray:
    """``log sum_a exp(Q[..., a])`` over the last axis, stable; -inf entries (masked actions) contribute 0.

    Same values as ``scipy.special.logsumexp(Q, axis=-1)`` at a fraction of its per-call overhead (the backward
    pass calls it once per sweep, hundreds of times per gradient). Every row has a finite entry (the action
    mask allows at least one action per state).

    The max and the sum run as a loop over the (few) actions: numpy's reductions along a short last axis cost
    4-5x more than A whole-column operations (measured at S = 4096, A = 5), and the left-to-right column sum
    is the order numpy uses for fewer than 8 terms, so the values are bit-identical.
    """
    A = Q.shape[-1]
    if A > 16:
        m = Q.max(axis=-1)
        return m + np.log(np.exp(Q - m[..., None]).sum(axis=-1))
    m = Q[..., 0].copy()
    for a in range(1, A):
        np.maximum(m, Q[..., a], out=m)
    E = np.exp(Q - m[..., None])
    tot = E[..., 0].copy()
    for a in range(1, A):
        tot += E[..., a]
    return m + np.log(tot)


def _soft_backup(mdp: TabularMDP, r: np.ndarray, Vn: np.ndarray, temperature: float) -> tuple[np.ndarray, np.ndarray]:
    """One soft Bellman backup: ``(V[s], Q[s, a])`` from the next step's values ``Vn[s]``."""
    term, g = mdp.terminal, mdp.discount
    if term is not None:
        Vn = np.where(term, 0.0, Vn)
    Q = _masked(mdp, r + (mdp.expected_next(Vn) if g == 1.0 else g * mdp.expected_next(Vn)))
    # x * 1.0 and x / 1.0 are exact: skipping them changes no value, only saves two passes over (S, A)
    V = _logsumexp_rows(Q) if temperature == 1.0 else temperature * _logsumexp_rows(Q / temperature)
    if term is not None:
        V = np.where(term, 0.0, V)
    return V, Q


def soft_value_iteration(
    mdp: TabularMDP,
    reward: np.ndarray,
    *,
    horizon: int | None = None,
    temperature: float = 1.0,
    tol: float = 1e-8,
    max_iter: int = 10_000,
    V0: np.ndarray | None = None,
) -> SoftPlan:
    """Soft (MaxEnt) value iteration: ``Q = r + gamma * P V``, ``V = T * logsumexp(Q / T)``.

    Parameters
    ----------
    mdp : TabularMDP
    reward : numpy.ndarray, shape (S, A)
        Reward per step.
    horizon : int, optional
        Finite horizon H: returns time-indexed arrays of length H (the policy at ``t`` has ``H - t`` steps to
        go). ``None``: discounted, iterate to the fixed point (requires ``mdp.discount < 1``).
    temperature : float
        Boltzmann temperature T (T -> 0 gives hard value iteration).
    tol : float
        Stop when the sup-norm change of V is below ``tol`` (discounted case).
    V0 : numpy.ndarray, optional
        Warm start for the discounted iteration.

    Returns
    -------
    SoftPlan
        ``log_pi = (Q - V) / T`` (the local action probabilities of Ziebart's algorithm, in log space).
    """
    S, A = mdp.n_states, mdp.n_actions
    r = np.asarray(reward, dtype=float)
    if r.shape != (S, A):
        raise MDPError(f"Malformed reward: shape {r.shape}, expected (S, A) = ({S}, {A})")
    g = mdp.discount

    def backup(Vn: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return _soft_backup(mdp, r, Vn, temperature)

    if horizon is not None:
        H = int(horizon)
        # Only V is kept (H x S): Q[t] and log_pi[t] are recomputed from V[t + 1] when the forward pass needs
        # them (see SoftPlan), instead of holding three (H, S, A) arrays (4 GB at 256x256 states, H = 512).
        Vs = np.empty((H, S))
        Vn = np.zeros(S)
        for t in range(H - 1, -1, -1):
            Vn, _ = backup(Vn)
            Vs[t] = Vn
        return SoftPlan(Vs, None, None, H, mdp=mdp, reward=r, temperature=temperature)
    if g >= 1.0:
        raise MDPError("discounted soft value iteration needs mdp.discount < 1 (or give a horizon)")
    V = np.zeros(S) if V0 is None else np.asarray(V0, dtype=float).copy()
    for it in range(1, max_iter + 1):
        Vn, Q = backup(V)
        delta = np.max(np.abs(Vn - V))
        V = Vn
        if delta < tol:
            break
    return SoftPlan(V, Q, (Q - V[:, None]) / temperature, it, temperature=temperature)


def occupancy(
    mdp: TabularMDP,
    pi: np.ndarray,
    *,
    horizon: int | None = None,
    p0: np.ndarray | None = None,
    tol: float = 1e-10,
    max_iter: int = 100_000,
    per_step: bool = False,
) -> np.ndarray:
    """Forward pass: expected (discounted) state-action visitation ``D[s, a]``.

    ``D[s, a] = sum_t gamma^t P(s_t = s, a_t = a)`` for ``t < horizon`` (or to convergence when ``horizon`` is
    None and ``gamma < 1``). Its total is ``sum_t gamma^t`` -- the horizon when undiscounted -- less the mass
    absorbed by terminal states.

    Parameters
    ----------
    pi : numpy.ndarray, shape (S, A) or (H, S, A), or SoftPlan
        Stationary or time-indexed policy. A finite-horizon :class:`SoftPlan` is streamed: its per-step policy
        is recomputed one step at a time (memory O(S*A) beyond the plan's V), with the same values.
    p0 : numpy.ndarray, shape (S,), optional
        Start distribution; defaults to ``mdp.p0``.
    per_step : bool
        Also return the time-indexed state visitation, ``d[t, s]``.

    Returns
    -------
    numpy.ndarray, shape (S, A)
        (and ``d`` of shape (H, S) when ``per_step``).
    """
    S, A = mdp.n_states, mdp.n_actions
    g = mdp.discount
    d = (mdp.p0 if p0 is None else np.asarray(p0, dtype=float)).copy()
    plan = pi if isinstance(pi, SoftPlan) else None
    if plan is not None and plan.horizon is None:  # stationary plan: its (S, A) policy
        pi, plan = plan.pi, None
    timed = plan is not None or np.ndim(pi) == 3
    n_steps = plan.horizon if plan is not None else (pi.shape[0] if timed else 0)
    if horizon is None:
        if timed:
            horizon = n_steps
        elif g >= 1.0:
            raise MDPError("occupancy needs a horizon when the MDP is undiscounted")
    H = horizon if horizon is not None else max_iter
    if timed and n_steps < H:
        raise MDPError(f"time-indexed policy has {n_steps} steps, horizon {H}")
    keep = None if mdp.terminal is None else ~mdp.terminal
    D = np.zeros((S, A))
    steps = [] if per_step else None
    w = 1.0
    for t in range(H):
        p = plan.step_pi(t) if plan is not None else (pi[t] if timed else pi)
        if steps is not None:
            steps.append(d.copy())
        if keep is not None:
            d = d * keep  # terminal states absorb: nothing is done in them
        sa = d[:, None] * p
        D += w * sa
        d = mdp.PT @ sa.ravel()
        w *= g
        if horizon is None and w * np.abs(d).sum() < tol:  # abs: p0 may be a signed source (adjoint use)
            break
    if per_step:
        return D, np.array(steps)
    return D


def long_run_distribution(
    mdp: TabularMDP, pi: np.ndarray, *, p0: np.ndarray | None = None, exclude: np.ndarray | None = None,
    tol: float = 1e-10, max_iter: int = 10_000,
) -> np.ndarray:
    """Long-run state distribution of a stationary policy, conditional on staying out of ``exclude``.

    Power iteration of ``d <- d P_pi`` from ``p0``, the mass that enters an ``exclude`` state (e.g. an absorbing
    crashed state) dropped and the rest renormalised at every step: the quasi-stationary distribution of the
    chain on the other states (Darroch & Seneta 1965), i.e. where the policy's vehicles are in the long run among
    those still driving. Unlike :func:`occupancy` it does not depend on the discount: it says where a policy
    *goes*, not where it starts.

    Parameters
    ----------
    pi : numpy.ndarray, shape (S, A)
        Stationary policy.
    p0 : numpy.ndarray, shape (S,), optional
        Start of the iteration (default ``mdp.p0``); it matters only if the chain has several closed classes.
    exclude : numpy.ndarray of bool, shape (S,), optional
        States whose mass is dropped.

    Returns
    -------
    numpy.ndarray, shape (S,)
        Sums to 1 (0 on ``exclude``). Iterates of a periodic chain are averaged (Cesaro) so that it converges.
    """
    S = mdp.n_states
    keep = np.ones(S, bool) if exclude is None else ~np.asarray(exclude, bool)
    d = (mdp.p0 if p0 is None else np.asarray(p0, dtype=float)) * keep
    if d.sum() <= 0:
        raise MDPError("long_run_distribution: the start distribution lies entirely on excluded states")
    d = d / d.sum()
    avg = d.copy()
    for i in range(1, max_iter + 1):
        nxt = (mdp.PT @ (d[:, None] * pi).ravel()) * keep
        if nxt.sum() <= 0:
            raise MDPError("long_run_distribution: every trajectory of the policy ends in an excluded state")
        nxt /= nxt.sum()
        new_avg = avg + (nxt - avg) / (i + 1)
        if np.abs(nxt - d).sum() < tol or np.abs(new_avg - avg).sum() < tol:
            return nxt if np.abs(nxt - d).sum() < tol else new_avg
        d, avg = nxt, new_avg
    return avg


def value_iteration(
    mdp: TabularMDP, reward: np.ndarray, *, tol: float = 1e-10, max_iter: int = 100_000, V0: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Hard (Bellman-optimal) discounted value iteration. Returns ``(V[s], Q[s, a])``."""
    if mdp.discount >= 1.0:
        raise MDPError("value_iteration needs mdp.discount < 1")
    r = np.asarray(reward, dtype=float)
    V = np.zeros(mdp.n_states) if V0 is None else np.asarray(V0, dtype=float).copy()
    term = mdp.terminal
    for _ in range(max_iter):
        Vn = V if term is None else np.where(term, 0.0, V)
        Q = _masked(mdp, r + mdp.discount * mdp.expected_next(Vn))
        Vnew = Q.max(axis=1)
        if term is not None:
            Vnew = np.where(term, 0.0, Vnew)
        if np.max(np.abs(Vnew - V)) < tol:
            V = Vnew
            break
        V = Vnew
    return V, Q


def greedy_policy(Q: np.ndarray, *, tie_tol: float = 1e-9) -> np.ndarray:
    """Deterministic policy (one action per state, the lowest index among ties within ``tie_tol``), shape (S,)."""
    return np.argmax(Q >= Q.max(axis=-1, keepdims=True) - tie_tol, axis=-1)


#: Up to this many states :func:`policy_evaluation` solves densely.
DENSE_MAX_STATES = 400


def policy_evaluation(
    mdp: TabularMDP, reward: np.ndarray, policy: np.ndarray, *, V0: np.ndarray | None = None
) -> np.ndarray:
    """Exact value ``V[s]`` of a policy (deterministic (S,) of action indices, or stochastic (S, A)).

    Solves ``(I - gamma P_pi) V = r_pi`` densely for small MDPs (S <= 400), else with a sparse direct solver,
    or -- when a warm start ``V0`` (shape (S,)) is given -- with BiCGSTAB from ``V0`` to a relative residual of 1e-12 (falling back to the direct
    solver if it does not converge). The warm start is what makes MCMC over rewards affordable: a sparse LU of
    a random transition graph fills in badly, while a nearby reward's values are a few Krylov steps away.
    """
    S, A = mdp.n_states, mdp.n_actions
    if mdp.discount >= 1.0:
        raise MDPError("policy_evaluation needs mdp.discount < 1")
    pol = np.asarray(policy)
    r = np.asarray(reward, dtype=float)
    if pol.ndim == 1:
        if pol.shape != (S,):
            raise MDPError(f"policy has shape {pol.shape}, expected ({S},): one action for every state")
        pol = pol.astype(int)
        r_pi = r[np.arange(S), pol]
        if S <= DENSE_MAX_STATES:  # small systems: a dense LU beats any sparse or iterative solver's overhead
            P_pi = mdp.dense_P()[np.arange(S) * A + pol]
            if mdp.terminal is not None:
                keep = (~mdp.terminal).astype(float)
                P_pi = keep[:, None] * P_pi * keep[None, :]
                r_pi = np.where(mdp.terminal, 0.0, r_pi)
            return np.linalg.solve(np.eye(S) - mdp.discount * P_pi, r_pi)
        P_pi = mdp.P[np.arange(S) * A + pol]  # row selection: no (S*A)-sized products for a deterministic policy
    else:
        pmat = pol
        r_pi = np.where(pmat > 0, r * pmat, 0.0).sum(axis=1)  # 0 * -inf must not make NaN
        rows = sp.diags(pmat.ravel()) @ mdp.P  # (S*A, S), rows weighted by pi(a|s)
        agg = sp.kron(sp.eye(S), np.ones((1, A)), format="csr")  # sums the A rows of each state
        P_pi = agg @ rows
    M = sp.eye(S, format="csr") - mdp.discount * P_pi
    if mdp.terminal is not None:
        keep = sp.diags((~mdp.terminal).astype(float))
        M = sp.eye(S, format="csr") - mdp.discount * (keep @ P_pi @ keep)
        r_pi = np.where(mdp.terminal, 0.0, r_pi)
    from scipy.sparse.linalg import bicgstab, spsolve

    if S <= DENSE_MAX_STATES:
        return np.linalg.solve(M.toarray(), r_pi)
    if V0 is not None:
        x, info = bicgstab(sp.csr_matrix(M), r_pi, x0=np.asarray(V0, dtype=float), rtol=1e-12, atol=0.0)
        if info == 0 and np.all(np.isfinite(x)):
            return np.asarray(x)
    return np.asarray(spsolve(sp.csc_matrix(M), r_pi))


def policy_iteration(
    mdp: TabularMDP, reward: np.ndarray, *, policy0: np.ndarray | None = None, max_iter: int = 1000,
    V0: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, int]:
    """Howard's policy iteration, optionally warm-started from ``policy0`` (and values ``V0``, shape (S,)).

    With ``V0`` every policy evaluation is an iterative solve started from the previous values (see
    :func:`policy_evaluation`); without it, each is a direct sparse solve.

    Returns
    -------
    (policy[s], V[s], iterations)
    """
    S = mdp.n_states
    pol = np.zeros(S, dtype=int) if policy0 is None else np.asarray(policy0, dtype=int).copy()
    if mdp.action_mask is not None:
        bad = ~mdp.action_mask[np.arange(S), pol]
        pol[bad] = np.argmax(mdp.action_mask[bad], axis=1)
    r = np.asarray(reward, dtype=float)
    V = V0
    for it in range(1, max_iter + 1):
        V = policy_evaluation(mdp, r, pol, V0=V)
        Q = _masked(mdp, r + mdp.discount * mdp.expected_next(V if mdp.terminal is None else np.where(mdp.terminal, 0, V)))
        # keep the current action unless another is strictly better: guarantees termination
        cur = Q[np.arange(S), pol]
        best = greedy_policy(Q)
        improve = Q[np.arange(S), best] > cur + 1e-10 * (1 + np.abs(cur))
        if not improve.any():
            return pol, V, it
        pol = np.where(improve, best, pol)
    return pol, V, max_iter
