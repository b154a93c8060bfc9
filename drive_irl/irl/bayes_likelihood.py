"""The Boltzmann likelihood of Bayesian IRL: demonstrated actions given Q* of a reward (hard or soft), its exact
gradient through Q* by one adjoint solve, and the posterior model that the samplers draw from."""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import bicgstab, spsolve

from drive_irl.irl.bayes_priors import (
    AlphaPrior,
    BayesianError,
    Prior,
)
from drive_irl.mdp.demonstrations import Demonstrations
from drive_irl.mdp.tabular import (
    DENSE_MAX_STATES,
    TabularMDP,
    policy_evaluation,
    policy_iteration,
    soft_value_iteration,
)


# ================================================================================================== model
def log_softmax(x: np.ndarray) -> np.ndarray:
    """Row-wise log-softmax of (S, A), ``-inf`` entries (masked actions) allowed (scipy's is slower here)."""
    mx = np.max(x, axis=1, keepdims=True)
    with np.errstate(invalid="ignore"):
        z = x - mx
        return z - np.log(np.sum(np.exp(z), axis=1, keepdims=True))


class Solution:
    """The optimal plan at one reward: policy ``pi[s]``, values ``V[s]``, action values ``Q[s, a]``."""

    __slots__ = ("theta", "policy", "V", "Q", "r")

    def __init__(self, theta: np.ndarray, policy: np.ndarray, V: np.ndarray, Q: np.ndarray, r: np.ndarray):
        self.theta, self.policy, self.V, self.Q, self.r = theta, policy, V, Q, r


def soft_policy_iteration(mdp: TabularMDP, r: np.ndarray, *, V0: np.ndarray | None = None, tol: float = 1e-10,
                          max_iter: int = 100) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Discounted soft (temperature 1) Bellman fixed point by Newton's method, for small (dense) MDPs.

    The Newton step on ``V = logsumexp_a(r + gamma P V)`` is exactly soft policy iteration: evaluate the soft
    policy ``pi = exp(Q - V)`` of the current ``V`` (one dense solve of ``(I - gamma P_pi) V' = r_pi + H(pi)``).
    It converges monotonically and quadratically near the fixed point, so a warm-started solve takes 1-3
    dense solves where soft value iteration (a gamma-contraction) took ~200 sweeps at gamma = 0.9.

    Same conventions as :func:`drive_irl.mdp.tabular.soft_value_iteration`: terminal states have ``V = 0``,
    masked actions ``Q = -inf``.

    Returns
    -------
    (pi, V, Q) with shapes (S, A), (S,), (S, A), or ``None`` when the MDP is too large for dense solves or the
    iteration did not reach ``tol`` (sup-norm Bellman residual, reward units) in ``max_iter`` steps -- the
    caller then falls back to soft value iteration.
    """
    S, A = mdp.n_states, mdp.n_actions
    if S > DENSE_MAX_STATES:
        return None
    g = mdp.discount
    P3 = mdp.dense_P().reshape(S, A, S)
    keep = None if mdp.terminal is None else (~mdp.terminal).astype(float)
    V = np.zeros(S) if V0 is None else np.asarray(V0, dtype=float).copy()
    eye = np.eye(S)
    for _ in range(max_iter):
        Vn = V if keep is None else V * keep
        Q = r + g * (P3 @ Vn)
        if mdp.action_mask is not None:
            Q = np.where(mdp.action_mask, Q, -np.inf)
        m = Q.max(axis=1)
        TV = m + np.log(np.exp(Q - m[:, None]).sum(axis=1))
        if keep is not None:
            TV = TV * keep
        res = TV - V
        if not np.all(np.isfinite(res)):
            return None
        if np.max(np.abs(res)) < tol:
            return np.exp(Q - TV[:, None]), TV, Q
        pi = np.exp(Q - TV[:, None])
        J = g * np.einsum("sa,sat->st", pi, P3)
        if keep is not None:
            J = keep[:, None] * J * keep[None, :]  # terminal rows: V = 0 exactly; terminal columns: no value
        V = V + np.linalg.solve(eye - J, res)
    return None


class BoltzmannModel:
    """Boltzmann-rational demonstrator on a discounted TabularMDP: likelihood, prior, MDP solves, gradients.

    Parameters
    ----------
    mdp : TabularMDP
        Discounted (``discount < 1``): ``Q*`` is the infinite-horizon optimal action value.
    demos : Demonstrations
        Demonstrated decisions; steps with action ``-1`` carry no decision and are skipped.
    prior : Prior
    parameterization : {"linear", "state"}
        ``linear``: ``r = features @ theta`` (K = mdp.n_features); ``state``: ``r[s, a] = theta[s]`` (K = S).
    alpha : float, optional
        Fixed confidence; ``None`` infers it under ``alpha_prior``.
    alpha_prior : AlphaPrior

    Attributes
    ----------
    N : numpy.ndarray, shape (S, A)
        Counts of demonstrated pairs.
    n_solves, n_evaluations : int
        Policy-iteration runs and linear solves (policy evaluations and adjoint solves) done so far: the cost
        measure of the benchmark.
    """

    def __init__(self, mdp: TabularMDP, demos: Demonstrations, *, prior: Prior, parameterization: str = "linear",
                 alpha: float | None = None, alpha_prior: AlphaPrior | None = None, q: str = "hard"):
        if q not in ("hard", "soft"):
            raise BayesianError(f"q {q!r}: expected 'hard' (the paper's optimal Q*) or 'soft' (MaxEnt soft Q)")
        self.q = q
        if parameterization not in ("linear", "state"):
            raise BayesianError(f"parameterization {parameterization!r}: expected 'linear' or 'state'")
        if mdp.discount >= 1.0:
            raise BayesianError(
                f"Bayesian IRL needs a discounted MDP (discount < 1) for the optimal Q*; got discount {mdp.discount}")
        if alpha is not None and not (np.isfinite(alpha) and alpha > 0):
            raise BayesianError(f"alpha (the demonstrator's confidence) must be a finite number > 0, got {alpha}")
        demos.check(mdp)
        S, A = mdp.n_states, mdp.n_actions
        N = np.zeros((S, A))
        for s, a in zip(demos.states, demos.actions):
            keep = a >= 0
            np.add.at(N, (s[keep], a[keep]), 1.0)
        if N.sum() == 0:
            raise BayesianError("the demonstrations contain no decision (every action is -1): nothing to learn from")
        self.mdp, self.prior, self.parameterization = mdp, prior, parameterization
        self.alpha_fixed = None if alpha is None else float(alpha)
        self.alpha_prior = alpha_prior or AlphaPrior()
        self.N = N
        self.N_s = N.sum(axis=1)
        # the distinct demonstrated (state, action) pairs, for the pointwise log-likelihood (LOO / WAIC)
        self.pairs = np.argwhere(N > 0)
        self.pair_counts = N[self.pairs[:, 0], self.pairs[:, 1]].astype(int)
        self.K = mdp.n_features if parameterization == "linear" else S
        self.keep = None if mdp.terminal is None else (~mdp.terminal).astype(float)
        self.n_solves = 0
        self.n_evaluations = 0
        self._lam: np.ndarray | None = None  # warm start of the adjoint solve

    def reset_warm_start(self) -> None:
        """Forget the adjoint solve's warm start, so that a chain's numbers do not depend on what ran before."""
        self._lam = None

    @property
    def infer_alpha(self) -> bool:
        return self.alpha_fixed is None

    @property
    def names(self) -> list[str]:
        if self.parameterization == "state":
            sn = self.mdp.state_names
            return list(sn) if sn is not None else [f"r[{s}]" for s in range(self.mdp.n_states)]
        return list(self.mdp.feature_names)

    def reward(self, theta: np.ndarray) -> np.ndarray:
        """``r[s, a]``, shape (S, A)."""
        theta = np.asarray(theta, dtype=float)
        if self.parameterization == "state":
            return np.repeat(theta[:, None], self.mdp.n_actions, axis=1)
        return self.mdp.reward(theta)

    def _q(self, r: np.ndarray, V: np.ndarray) -> np.ndarray:
        mdp = self.mdp
        Vn = V if self.keep is None else V * self.keep
        Q = r + mdp.discount * mdp.expected_next(Vn)
        if mdp.action_mask is not None:
            Q = np.where(mdp.action_mask, Q, -np.inf)
        return Q

    def q_of_policy(self, theta: np.ndarray, policy: np.ndarray, V0: np.ndarray | None = None
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(Q^pi[s, a], V^pi[s], r[s, a])`` of a fixed deterministic policy under ``theta`` (one linear solve)."""
        r = self.reward(theta)
        V = policy_evaluation(self.mdp, r, policy, V0=V0)
        self.n_evaluations += 1
        return self._q(r, V), V, r

    def solve(self, theta: np.ndarray, warm: Solution | None = None) -> Solution:
        """Optimal plan under ``theta`` by policy iteration, warm-started from ``warm``'s policy and values.

        With ``q="soft"``: soft value iteration (temperature 1) warm-started from ``warm.V``; ``policy`` is then
        the soft policy ``pi[s, a] = exp(Q_soft - V_soft)`` of shape (S, A).
        """
        r = self.reward(theta)
        if self.q == "soft":
            self.n_solves += 1
            self.n_evaluations += 1
            V0 = None if warm is None else warm.V
            fast = soft_policy_iteration(self.mdp, r, V0=V0, tol=1e-10)
            if fast is not None:
                return Solution(np.asarray(theta, dtype=float).copy(), *fast, r)
            plan = soft_value_iteration(self.mdp, r, V0=V0, tol=1e-10)
            return Solution(np.asarray(theta, dtype=float).copy(), plan.pi, plan.V, plan.Q, r)
        pol, V, it = policy_iteration(self.mdp, r, policy0=None if warm is None else warm.policy,
                                      V0=None if warm is None else warm.V)
        self.n_solves += 1
        self.n_evaluations += it
        return Solution(np.asarray(theta, dtype=float).copy(), pol, V, self._q(r, V), r)

    def loglik(self, Q: np.ndarray, alpha: float) -> float:
        """``sum N[s, a] log softmax(alpha Q[s, :])[a]``."""
        with np.errstate(invalid="ignore"):  # 0 * -inf for disallowed, undemonstrated actions: masked below
            return float(np.sum(np.where(self.N > 0, self.N * log_softmax(alpha * Q), 0.0)))

    def action_probs(self, Q: np.ndarray, alpha: float) -> np.ndarray:
        """Boltzmann policy ``softmax(alpha Q[s, :])``, shape (S, A)."""
        return np.exp(log_softmax(alpha * Q))

    def pair_loglik(self, Q: np.ndarray, alpha: float) -> np.ndarray:
        """``log P(a | s)`` of each demonstrated pair of :attr:`pairs`, shape (P,): the pointwise log-likelihood
        (each of a pair's ``pair_counts`` decisions has this value)."""
        return log_softmax(alpha * Q)[self.pairs[:, 0], self.pairs[:, 1]]

    def _grad_from_G(self, sol: Solution, G: np.ndarray) -> np.ndarray:
        """Chain rule from ``dL/dQ[s, a]`` to ``dL/dtheta`` through ``Q* = r + gamma P V^pi`` (pi held fixed).

        ``V = M^-1 keep * r_pi`` with ``M = I - gamma keep P_pi keep``, so ``dL/dr_pi = keep * M^-T (gamma keep
        P^T G)``: one transposed linear solve, warm-started from the previous adjoint.
        """
        mdp = self.mdp
        S, A = mdp.n_states, mdp.n_actions
        g = mdp.discount
        G0 = np.where(np.isfinite(sol.Q), G, 0.0)
        b = g * (mdp.PT @ G0.ravel())
        if self.keep is not None:
            b = b * self.keep
        lam = None
        if S <= DENSE_MAX_STATES:  # dense LU, as policy_evaluation does for small MDPs
            if sol.policy.ndim == 2:  # soft policy: P_pi = sum_a pi(a|s) P(.|s, a)
                P_pi = np.einsum("sa,sat->st", sol.policy, mdp.dense_P().reshape(S, A, S))
            else:
                P_pi = mdp.dense_P()[np.arange(S) * A + sol.policy]
            if self.keep is not None:
                P_pi = self.keep[:, None] * P_pi * self.keep[None, :]
            lam = np.linalg.solve((np.eye(S) - g * P_pi).T, b)
        else:
            if sol.policy.ndim == 2:
                agg = sp.kron(sp.eye(S), np.ones((1, A)), format="csr")
                P_pi = agg @ (sp.diags(sol.policy.ravel()) @ mdp.P)
            else:
                P_pi = mdp.P[np.arange(S) * A + sol.policy]
            if self.keep is not None:
                K = sp.diags(self.keep)
                P_pi = K @ P_pi @ K
            MT = sp.csr_matrix((sp.eye(S, format="csr") - g * P_pi).T)
        if lam is None and self._lam is not None and self._lam.shape == (S,):
            lam, info = bicgstab(MT, b, x0=self._lam, rtol=1e-12, atol=0.0)
            if info != 0 or not np.all(np.isfinite(lam)):
                lam = None
        if lam is None:
            lam = np.asarray(spsolve(sp.csc_matrix(MT), b))
        self._lam = lam
        self.n_evaluations += 1
        if self.keep is not None:
            lam = lam * self.keep
        dr = G0.copy()
        if sol.policy.ndim == 2:  # soft: dV/dQ = pi, so each action's reward gets pi(a|s) of the state adjoint
            dr += sol.policy * lam[:, None]
        else:
            dr[np.arange(S), sol.policy] += lam
        if self.parameterization == "state":
            return dr.sum(axis=1)
        return np.einsum("sa,sak->k", dr, mdp.features)

    def loglik_grad(self, sol: Solution, alpha: float) -> tuple[float, np.ndarray, float]:
        """Log-likelihood, its gradient in ``theta`` (shape (K,)) and its derivative in ``alpha``."""
        Q = sol.Q
        pi = self.action_probs(Q, alpha)
        ll = self.loglik(Q, alpha)
        Qf = np.where(np.isfinite(Q), Q, 0.0)
        G = alpha * (self.N - self.N_s[:, None] * pi)
        d_alpha = float(np.sum(self.N * Qf) - np.sum(self.N_s * np.sum(pi * Qf, axis=1)))
        return ll, self._grad_from_G(sol, G), d_alpha

    def log_prior(self, theta: np.ndarray, alpha: float | None) -> float:
        """Prior of ``theta`` plus -- when alpha is inferred -- that of ``log alpha``."""
        lp = self.prior.logpdf(theta)
        if self.infer_alpha and alpha is not None:
            lp += self.alpha_prior.logpdf_log(math.log(alpha))[0]
        return lp
