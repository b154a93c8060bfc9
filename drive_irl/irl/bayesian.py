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

import math
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import pandas as pd
import scipy.optimize
import scipy.sparse as sp
from scipy.sparse.linalg import bicgstab, spsolve
from scipy.special import expit

from drive_irl.errors import DriveIRLError
from drive_irl.irl.maxent import Demonstrations
from drive_irl.mdp.tabular import (
    DENSE_MAX_STATES,
    TabularMDP,
    policy_evaluation,
    policy_iteration,
    soft_value_iteration,
)
from drive_irl.reward import FeatureSpec, Reward
from drive_irl.schema import atomic_write

__all__ = [
    "BayesianError",
    "Prior",
    "parse_prior",
    "AlphaPrior",
    "BoltzmannModel",
    "soft_policy_iteration",
    "Solution",
    "ChainResult",
    "policy_walk",
    "hmc",
    "log_posterior",
    "map_estimate",
    "auto_delta",
    "ess",
    "rhat",
    "summarize",
    "BayesResult",
    "fit_bayesian",
]

_RESERVED = ("chain", "draw", "alpha", "log_posterior", "log_likelihood", "accepted", "divergent")


class BayesianError(DriveIRLError):
    """Improper Bayesian-IRL settings or inputs, refused before any sampling starts."""


# ================================================================================================== priors
@dataclass(frozen=True)
class Prior:
    """Independent prior on each reward weight.

    Attributes
    ----------
    kind : {"gaussian", "laplace", "beta", "uniform"}
        ``gaussian``: N(loc, scale^2). ``laplace``: density ``exp(-|theta - loc| / scale) / (2 scale)`` (the
        paper shows Ng & Russell's LP IRL is BIRL with this prior). ``beta``: Beta(a, b) stretched onto
        ``[low, high]`` (the paper's prior for rewards with a few large values). ``uniform``: the box
        ``[low, high]``.
    loc, scale : float
        Gaussian/Laplace location and scale (scale > 0).
    a, b : float
        Beta shape parameters (> 0).
    low, high : float
        Support of the bounded priors (low < high).
    """

    kind: str = "gaussian"
    loc: float = 0.0
    scale: float = 1.0
    a: float = 0.5
    b: float = 0.5
    low: float = -1.0
    high: float = 1.0

    def __post_init__(self) -> None:
        if self.kind not in ("gaussian", "laplace", "beta", "uniform"):
            raise BayesianError(f"prior kind {self.kind!r}: expected one of gaussian, laplace, beta, uniform")
        vals = [self.loc, self.scale, self.a, self.b, self.low, self.high]
        if not all(np.isfinite(v) for v in vals):
            raise BayesianError(f"prior {self.kind}: parameters must be finite, got {self.describe()}")
        if self.kind in ("gaussian", "laplace") and self.scale <= 0:
            raise BayesianError(f"prior {self.kind}: scale must be > 0, got {self.scale}")
        if self.kind == "beta" and (self.a <= 0 or self.b <= 0):
            raise BayesianError(f"prior beta: shape parameters a, b must be > 0, got a={self.a}, b={self.b}")
        if self.bounded and not self.low < self.high:
            raise BayesianError(f"prior {self.kind}: need low < high, got low={self.low}, high={self.high}")

    @property
    def bounded(self) -> bool:
        return self.kind in ("beta", "uniform")

    @property
    def bounds(self) -> tuple[float, float]:
        return (self.low, self.high) if self.bounded else (-np.inf, np.inf)

    def describe(self) -> dict[str, Any]:
        if self.kind in ("gaussian", "laplace"):
            return {"kind": self.kind, "loc": self.loc, "scale": self.scale}
        if self.kind == "beta":
            return {"kind": "beta", "a": self.a, "b": self.b, "low": self.low, "high": self.high}
        return {"kind": "uniform", "low": self.low, "high": self.high}

    def in_support(self, theta: np.ndarray) -> np.ndarray:
        """Boolean array: which components lie in the support (open interval for bounded priors)."""
        theta = np.asarray(theta, dtype=float)
        if self.bounded:
            return (theta > self.low) & (theta < self.high)
        return np.isfinite(theta)

    def logpdf(self, theta: np.ndarray) -> float:
        """Sum of the component log-densities; ``-inf`` outside the support."""
        th = np.asarray(theta, dtype=float)
        if not self.in_support(th).all():
            return -np.inf
        if self.kind == "gaussian":
            z = (th - self.loc) / self.scale
            return float(np.sum(-0.5 * z * z - math.log(self.scale) - 0.5 * math.log(2 * math.pi)))
        if self.kind == "laplace":
            return float(np.sum(-np.abs(th - self.loc) / self.scale - math.log(2 * self.scale)))
        w = self.high - self.low
        if self.kind == "uniform":
            return float(-th.size * math.log(w))
        x = (th - self.low) / w
        lb = math.lgamma(self.a) + math.lgamma(self.b) - math.lgamma(self.a + self.b)
        return float(np.sum((self.a - 1) * np.log(x) + (self.b - 1) * np.log1p(-x) - lb - math.log(w)))

    def grad_logpdf(self, theta: np.ndarray) -> np.ndarray:
        """Gradient of :meth:`logpdf` inside the support, shape of ``theta`` (Laplace: a subgradient, 0 at loc)."""
        th = np.asarray(theta, dtype=float)
        if self.kind == "gaussian":
            return -(th - self.loc) / self.scale**2
        if self.kind == "laplace":
            return -np.sign(th - self.loc) / self.scale
        if self.kind == "uniform":
            return np.zeros_like(th)
        w = self.high - self.low
        x = (th - self.low) / w
        return ((self.a - 1) / x - (self.b - 1) / (1 - x)) / w

    def sample(self, rng: np.random.Generator, size: int) -> np.ndarray:
        if self.kind == "gaussian":
            return rng.normal(self.loc, self.scale, size)
        if self.kind == "laplace":
            return rng.laplace(self.loc, self.scale, size)
        if self.kind == "uniform":
            return rng.uniform(self.low, self.high, size)
        return self.low + (self.high - self.low) * rng.beta(self.a, self.b, size)

    # Unconstrained coordinates for gradient samplers: bounded priors through theta = low + w * sigmoid(u).
    def to_theta(self, u: np.ndarray) -> np.ndarray:
        if not self.bounded:
            return np.asarray(u, dtype=float)
        return self.low + (self.high - self.low) * expit(u)

    def to_u(self, theta: np.ndarray) -> np.ndarray:
        th = np.asarray(theta, dtype=float)
        if not self.bounded:
            return th
        x = (th - self.low) / (self.high - self.low)
        return np.log(x) - np.log1p(-x)

    def logpdf_u(self, u: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """Log-density of the prior in ``u`` coordinates (Jacobian included), its gradient, and dtheta/du."""
        u = np.asarray(u, dtype=float)
        if not self.bounded:
            return self.logpdf(u), self.grad_logpdf(u), np.ones_like(u)
        w = self.high - self.low
        s = expit(u)
        log_s, log_1ms = -np.logaddexp(0, -u), -np.logaddexp(0, u)  # log sigmoid(u), log(1 - sigmoid(u))
        a, b = (1.0, 1.0) if self.kind == "uniform" else (self.a, self.b)
        lb = math.lgamma(a) + math.lgamma(b) - math.lgamma(a + b)
        # Beta(a, b) density in x = sigmoid(u) times dx/du = x (1 - x): x^a (1-x)^b / B(a, b)
        lp = float(np.sum(a * log_s + b * log_1ms - lb))
        return lp, a * (1 - s) - b * s, w * s * (1 - s)


def parse_prior(spec: str | Prior | dict[str, Any] | None) -> Prior:
    """A :class:`Prior` from a short string (the CLI's ``--prior``), a dict or a Prior.

    Strings: ``"gaussian[:loc,scale]"``, ``"laplace[:loc,scale]"``, ``"beta[:a,b[,low,high]]"``,
    ``"uniform[:low,high]"``. Example: ``parse_prior("beta:0.5,0.5,-1,1")``.

    Raises
    ------
    BayesianError
        Unknown kind, wrong number of parameters, or parameters out of range.
    """
    if spec is None:
        return Prior()
    if isinstance(spec, Prior):
        return spec
    if isinstance(spec, dict):
        try:
            return Prior(**spec)
        except TypeError as exc:
            raise BayesianError(f"prior {spec}: {exc}") from None
    text = str(spec).strip().lower()
    kind, _, rest = text.partition(":")
    names = {"gaussian": ("loc", "scale"), "normal": ("loc", "scale"), "laplace": ("loc", "scale"),
             "beta": ("a", "b", "low", "high"), "uniform": ("low", "high"), "box": ("low", "high")}
    if kind not in names:
        raise BayesianError(f"prior {spec!r}: unknown kind {kind!r}; expected gaussian, laplace, beta or uniform "
                            "(e.g. 'gaussian:0,1', 'beta:0.5,0.5,-1,1', 'uniform:-1,1')")
    try:
        vals = [float(v) for v in rest.split(",")] if rest else []
    except ValueError:
        raise BayesianError(f"prior {spec!r}: parameters must be numbers separated by commas") from None
    keys = names[kind]
    if len(vals) > len(keys) or (kind == "beta" and len(vals) not in (0, 2, 4)) or (
            kind not in ("beta",) and len(vals) not in (0, len(keys))):
        raise BayesianError(f"prior {spec!r}: expected parameters {','.join(keys)}, got {len(vals)} values")
    kind = {"normal": "gaussian", "box": "uniform"}.get(kind, kind)
    return Prior(kind, **dict(zip(keys, vals)))


@dataclass(frozen=True)
class AlphaPrior:
    """Log-normal prior on the demonstrator's confidence: ``log alpha ~ N(mu, sigma^2)``."""

    mu: float = 0.0
    sigma: float = 1.5

    def __post_init__(self) -> None:
        if not (np.isfinite(self.mu) and np.isfinite(self.sigma) and self.sigma > 0):
            raise BayesianError(f"alpha prior: need finite mu and sigma > 0, got mu={self.mu}, sigma={self.sigma}")

    def logpdf_log(self, log_alpha: float) -> tuple[float, float]:
        """Density of ``log alpha`` (the coordinate the samplers move in) and its derivative."""
        z = (log_alpha - self.mu) / self.sigma
        return -0.5 * z * z - math.log(self.sigma) - 0.5 * math.log(2 * math.pi), -z / self.sigma

    def logpdf(self, alpha: float) -> tuple[float, float]:
        """Density of ``alpha`` itself (for MAP) and its derivative in ``alpha``."""
        la = math.log(alpha)
        lp, g = self.logpdf_log(la)
        return lp - la, (g - 1.0) / alpha


# ================================================================================================== model
def _log_softmax(x: np.ndarray) -> np.ndarray:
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
            return float(np.sum(np.where(self.N > 0, self.N * _log_softmax(alpha * Q), 0.0)))

    def action_probs(self, Q: np.ndarray, alpha: float) -> np.ndarray:
        """Boltzmann policy ``softmax(alpha Q[s, :])``, shape (S, A)."""
        return np.exp(_log_softmax(alpha * Q))

    def pair_loglik(self, Q: np.ndarray, alpha: float) -> np.ndarray:
        """``log P(a | s)`` of each demonstrated pair of :attr:`pairs`, shape (P,): the pointwise log-likelihood
        (each of a pair's ``pair_counts`` decisions has this value)."""
        return _log_softmax(alpha * Q)[self.pairs[:, 0], self.pairs[:, 1]]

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


# ================================================================================================== chains
@dataclass
class ChainResult:
    """One chain's kept draws and bookkeeping.

    Attributes
    ----------
    theta : numpy.ndarray, shape (n, K)
    alpha : numpy.ndarray, shape (n,)
    log_posterior, log_likelihood : numpy.ndarray, shape (n,)
    accepted, divergent : numpy.ndarray of bool, shape (n,)
    predictive : numpy.ndarray, shape (S, A)
        Mean over kept draws of ``softmax(alpha Q*(theta))``.
    solves, evaluations : int
        Policy-iteration runs and linear solves spent by this chain (warm-up included).
    seconds : float
        Wall time of the chain [s].
    info : dict
        Sampler settings reached (step size, ...).
    pair_loglik : numpy.ndarray, shape (n, P), optional
        ``log P(a | s)`` per kept draw of each demonstrated pair (:attr:`BoltzmannModel.pairs`).
    stats : dict of numpy.ndarray, shape (n,) each
        Per-draw sampler statistics in ArviZ's names: HMC/MALA ``step_size``, ``acceptance_rate``, ``n_steps``
        (leapfrog steps), ``diverging``, ``energy``; PolicyWalk ``acceptance_rate`` (0/1 per move).
    """

    theta: np.ndarray
    alpha: np.ndarray
    log_posterior: np.ndarray
    log_likelihood: np.ndarray
    accepted: np.ndarray
    divergent: np.ndarray
    predictive: np.ndarray
    solves: int
    evaluations: int
    seconds: float
    info: dict[str, Any] = field(default_factory=dict)
    pair_loglik: np.ndarray | None = None
    stats: dict[str, np.ndarray] = field(default_factory=dict)

    def problem(self) -> str | None:
        """Why this chain must not be averaged in (``None`` if it is fine)."""
        if not (np.all(np.isfinite(self.theta)) and np.all(np.isfinite(self.log_posterior))):
            return "non-finite draws"
        n = len(self.accepted)
        if n and self.divergent.mean() > 0.25:
            return f"{int(self.divergent.sum())} of {n} transitions divergent"
        if n > 1 and not self.accepted.any():
            return "no move accepted after warm-up (stuck)"
        return None


Progress = Callable[[dict[str, Any]], None]


def _report(progress: Progress | None, chain: int, i: int, n_total: int, acc: int, warmup: int) -> None:
    if progress is not None and (i + 1 == n_total or (i + 1) % max(1, n_total // 50) == 0):
        progress({"chain": chain, "draw": i + 1, "of": n_total, "warmup": i < warmup,
                  "accept_rate": acc / (i + 1)})


def policy_walk(
    model: BoltzmannModel,
    *,
    n_samples: int,
    n_warmup: int,
    delta: float,
    theta0: np.ndarray,
    alpha0: float | None = None,
    alpha_step: float = 0.1,
    rng: np.random.Generator,
    chain: int = 0,
    progress: Progress | None = None,
) -> ChainResult:
    """PolicyWalk (Ramachandran & Amir 2007, Fig. 2) for ``n_warmup + n_samples`` steps; keeps the last ``n_samples``.

    Parameters
    ----------
    delta : float
        Grid step (reward units per feature unit). The grid is ``delta * Z^K`` for unbounded priors and the
        cell centres ``low + delta (k + 1/2)`` for bounded ones; ``theta0`` is snapped to the nearest grid point.
    alpha_step : float
        Step of the random walk on ``log alpha`` (when alpha is inferred).
    """
    K = model.K
    prior = model.prior
    origin = prior.low + 0.5 * delta if prior.bounded else 0.0
    theta = origin + np.round((np.asarray(theta0, dtype=float) - origin) / delta) * delta
    if prior.bounded:
        theta = np.clip(theta, origin, origin + np.floor((prior.high - origin) / delta - 1e-9) * delta)
    alpha = model.alpha_fixed if model.alpha_fixed is not None else float(alpha0 if alpha0 is not None else 1.0)
    s0, e0 = model.n_solves, model.n_evaluations
    t0 = time.perf_counter()
    sol = model.solve(theta)  # step 2: pi := PolicyIteration(M, R)
    Q, pol, V = sol.Q, sol.policy, sol.V
    ll = model.loglik(Q, alpha)
    lpost = ll + model.log_prior(theta, alpha)
    if not np.isfinite(lpost):
        raise BayesianError(f"chain {chain}: the start point has zero posterior density (log posterior {lpost})")
    n_total = n_warmup + n_samples
    out_theta = np.empty((n_samples, K))
    out = {k: np.empty(n_samples) for k in ("alpha", "lpost", "ll")}
    out_acc = np.zeros(n_samples, dtype=bool)
    out_pll = np.empty((n_samples, len(model.pairs)))
    pred = np.zeros_like(Q)
    acc_total = 0
    S = model.mdp.n_states
    for i in range(n_total):
        # (a) a uniformly chosen grid neighbour of theta
        j = int(rng.integers(K))
        new = theta.copy()
        new[j] += delta if rng.random() < 0.5 else -delta
        accepted = False
        lp_prior_new = model.log_prior(new, alpha)
        if np.isfinite(lp_prior_new):  # outside the support the posterior ratio is 0: reject without solving
            # (b) Q^pi under the proposal, for the current policy
            Qn, Vn, rn = model.q_of_policy(new, pol, V0=V)
            cur = Qn[np.arange(S), pol]
            if np.any(Qn > cur[:, None] + 1e-10 * (1 + np.abs(cur[:, None]))):
                # (c) pi is not optimal under the proposal: policy iteration warm-started from pi
                warm = Solution(theta, pol, Vn, Qn, rn)
                sn = model.solve(new, warm)
                Qn, Vn, pol_n = sn.Q, sn.V, sn.policy
            else:
                pol_n = pol
            ll_n = model.loglik(Qn, alpha)
            lpost_n = ll_n + lp_prior_new
            # Metropolis-Hastings on the posterior ratio P(R~, pi~) / P(R, pi)
            ratio = math.exp(min(0.0, lpost_n - lpost))
            if rng.random() < ratio:
                theta, Q, V, pol, ll, lpost = new, Qn, Vn, pol_n, ll_n, lpost_n
                accepted = True
        if model.infer_alpha:
            # alpha move: Q* is unchanged, so it costs no MDP solve. Symmetric walk in log alpha.
            la_new = math.log(alpha) + (alpha_step if rng.random() < 0.5 else -alpha_step)
            a_new = math.exp(la_new)
            ll_a = model.loglik(Q, a_new)
            lpost_a = ll_a + model.log_prior(theta, a_new)
            if rng.random() < math.exp(min(0.0, lpost_a - lpost)):
                alpha, ll, lpost = a_new, ll_a, lpost_a
        acc_total += accepted
        k = i - n_warmup
        if k >= 0:
            out_theta[k] = theta
            out["alpha"][k], out["lpost"][k], out["ll"][k] = alpha, lpost, ll
            out_acc[k] = accepted
            logp = _log_softmax(alpha * Q)
            pred += np.exp(logp)
            out_pll[k] = logp[model.pairs[:, 0], model.pairs[:, 1]]
        _report(progress, chain, i, n_total, acc_total, n_warmup)
    return ChainResult(out_theta, out["alpha"], out["lpost"], out["ll"], out_acc, np.zeros(n_samples, dtype=bool),
                       pred / max(n_samples, 1), model.n_solves - s0, model.n_evaluations - e0,
                       time.perf_counter() - t0, {"sampler": "policywalk", "delta": delta,
                                                  "accept_rate": float(out_acc.mean()) if n_samples else 0.0},
                       pair_loglik=out_pll, stats={"acceptance_rate": out_acc.astype(float)})


class _Target:
    """Log-posterior in unconstrained coordinates ``z = [u (K), log alpha (if inferred)]`` with gradient."""

    def __init__(self, model: BoltzmannModel):
        self.model = model
        self.warm: Solution | None = None

    def split(self, z: np.ndarray) -> tuple[np.ndarray, float]:
        m = self.model
        theta = m.prior.to_theta(z[: m.K])
        alpha = math.exp(z[m.K]) if m.infer_alpha else m.alpha_fixed
        return theta, alpha

    def __call__(self, z: np.ndarray) -> tuple[float, np.ndarray, float, Solution, float]:
        """``(log target, gradient, log-likelihood, solution, alpha)``."""
        m = self.model
        K = m.K
        if not np.all(np.isfinite(z)) or (m.infer_alpha and abs(z[K]) > 30):
            return -np.inf, np.zeros_like(z), -np.inf, self.warm, float("nan")
        theta, alpha = self.split(z)
        sol = m.solve(theta, self.warm)
        self.warm = sol
        ll, g_theta, g_alpha = m.loglik_grad(sol, alpha)
        lp_u, g_u, dth = m.prior.logpdf_u(z[:K])
        grad = np.empty_like(z)
        grad[:K] = g_theta * dth + g_u
        lp = ll + lp_u
        if m.infer_alpha:
            lpa, ga = m.alpha_prior.logpdf_log(z[K])
            lp += lpa
            grad[K] = g_alpha * alpha + ga
        return lp, grad, ll, sol, alpha


def log_posterior(model: BoltzmannModel) -> Callable[[np.ndarray], tuple[float, np.ndarray]]:
    """The log posterior and its gradient in the samplers' unconstrained coordinates, for external samplers.

    Returns ``f(z) -> (log density, gradient)`` with ``z = [u (K), log alpha (when alpha is inferred)]``, ``u``
    the prior's unconstrained coordinates (``theta`` itself for unbounded priors; Jacobian included), the same
    target :func:`hmc` samples; ``f.to_params(z)`` gives ``(theta, alpha)`` and ``f.dim`` the length of ``z``.
    Each call costs one warm-started policy iteration and one adjoint solve (``model.n_solves`` counts them).
    """
    target = _Target(model)

    def f(z: np.ndarray) -> tuple[float, np.ndarray]:
        lp, grad, *_ = target(np.asarray(z, dtype=float))
        return float(lp), grad

    f.to_params = target.split  # type: ignore[attr-defined]
    f.dim = model.K + (1 if model.infer_alpha else 0)  # type: ignore[attr-defined]
    return f


def hmc(
    model: BoltzmannModel,
    *,
    n_samples: int,
    n_warmup: int,
    theta0: np.ndarray,
    alpha0: float | None = None,
    n_leapfrog: int = 8,
    step_size: float | None = None,
    trajectory_length: float | None = None,
    max_leapfrog: int = 1000,
    target_accept: float = 0.75,
    rng: np.random.Generator,
    chain: int = 0,
    progress: Progress | None = None,
) -> ChainResult:
    """Hamiltonian Monte Carlo on the Bayesian-IRL posterior (``n_leapfrog=1``: MALA).

    Warm-up adapts the step size by dual averaging (Hoffman & Gelman 2014, Alg. 5) and a diagonal mass matrix
    from the draws of the middle of warm-up; the step is jittered by +-20 % so that a fixed trajectory length
    cannot resonate with the posterior. A transition whose energy error exceeds 1000 is *divergent*: rejected and
    flagged. Each leapfrog step costs one warm-started policy iteration and one adjoint solve.

    ``trajectory_length`` (in the mass matrix's units, i.e. posterior standard deviations once the mass matrix is
    adapted): each transition takes ``ceil(trajectory_length / step)`` leapfrog steps (at most ``max_leapfrog``)
    instead of a fixed ``n_leapfrog``, as Stan's static HMC does with its integration time. A fixed step count
    explores less as the adapted step shrinks with the dimension: at N = 100 random-MDP states, 10 steps of
    0.05-0.09 mix badly (R-hat 1.35-1.69), 40 steps well (1.04).
    """
    m = model
    K = m.K
    target = _Target(m)
    z = np.empty(K + (1 if m.infer_alpha else 0))
    z[:K] = m.prior.to_u(theta0)
    if m.infer_alpha:
        z[K] = math.log(alpha0 if alpha0 is not None else 1.0)
    s0, e0 = m.n_solves, m.n_evaluations
    t0 = time.perf_counter()
    lp, grad, ll, sol, alpha = target(z)
    if not np.isfinite(lp):
        raise BayesianError(f"chain {chain}: the start point has zero posterior density (log posterior {lp})")
    D = z.size
    inv_mass = np.ones(D)

    def n_steps(eps: float) -> int:
        if trajectory_length is None:
            return n_leapfrog
        return int(min(max_leapfrog, max(1, math.ceil(trajectory_length / eps))))

    def leapfrog(z: np.ndarray, p: np.ndarray, grad: np.ndarray, eps: float):
        n = n_steps(eps)
        p = p + 0.5 * eps * grad
        out = None
        for step in range(n):
            z = z + eps * inv_mass * p
            out = target(z)
            if not np.isfinite(out[0]):
                return z, p, out
            p = p + (eps if step < n - 1 else 0.5 * eps) * out[1]
        return z, p, out

    def energy(lp: float, p: np.ndarray) -> float:
        return -lp + 0.5 * float(np.sum(inv_mass * p * p))

    # initial step size: double or halve until one leapfrog step's acceptance crosses 1/2 (Hoffman & Gelman, Alg. 4)
    eps = step_size
    if eps is None:
        eps = 0.1
        for _ in range(30):
            p = rng.normal(size=D) / np.sqrt(inv_mass)
            p1 = p + 0.5 * eps * grad
            z1 = z + eps * inv_mass * p1
            o = target(z1)
            target.warm = sol
            logr = -(energy(o[0], p1 + 0.5 * eps * o[1]) - energy(lp, p)) if np.isfinite(o[0]) else -np.inf
            if _ == 0:
                direction = 1.0 if logr > math.log(0.5) else -1.0
            if (direction > 0 and not logr > math.log(0.5)) or (direction < 0 and logr > math.log(0.5)):
                break
            eps *= 2.0 ** direction
        eps = float(np.clip(eps, 1e-6, 10.0))
    adapt = step_size is None
    mu, hbar, log_eps_bar, t_da = math.log(10 * eps), 0.0, 0.0, 0
    window = (int(0.25 * n_warmup), int(0.85 * n_warmup))
    window_draws: list[np.ndarray] = []
    n_total = n_warmup + n_samples
    out_theta = np.empty((n_samples, K))
    out = {k: np.empty(n_samples) for k in ("alpha", "lpost", "ll")}
    out_acc = np.zeros(n_samples, dtype=bool)
    out_div = np.zeros(n_samples, dtype=bool)
    out_pll = np.empty((n_samples, len(m.pairs)))
    st = {k: np.empty(n_samples) for k in ("step_size", "acceptance_rate", "n_steps", "energy")}
    pred = np.zeros((m.mdp.n_states, m.mdp.n_actions))
    acc_total = 0
    for i in range(n_total):
        warming = i < n_warmup
        eps_i = eps * float(rng.uniform(0.8, 1.2))
        p = rng.normal(size=D) / np.sqrt(inv_mass)
        H0 = energy(lp, p)
        zn, pn, o = leapfrog(z, p, grad, eps_i)
        if o is not None and np.isfinite(o[0]):
            dH = energy(o[0], pn) - H0
        else:
            dH = np.inf
        divergent = not np.isfinite(dH) or dH > 1000.0
        accept_prob = 0.0 if divergent else math.exp(min(0.0, -dH))
        accepted = (not divergent) and rng.random() < accept_prob
        H_kept = H0 + dH if accepted else H0  # Stan's energy__: the Hamiltonian of the state kept
        if accepted:
            z, (lp, grad, ll, sol, alpha) = zn, o
        target.warm = sol  # warm start from the current point, not from a rejected trajectory's end
        acc_total += accepted
        if warming and adapt:
            t_da += 1
            hbar += ((target_accept - accept_prob) - hbar) / (t_da + 10)
            log_eps = mu - math.sqrt(t_da) / 0.05 * hbar
            w = t_da ** -0.75
            log_eps_bar = w * log_eps + (1 - w) * log_eps_bar
            eps = math.exp(log_eps)
            if window[0] <= i < window[1]:
                window_draws.append(z.copy())
            if i == window[1] - 1 and len(window_draws) >= 10:
                arr = np.array(window_draws)
                n = len(arr)
                inv_mass = (n / (n + 5.0)) * arr.var(axis=0) + 1e-3 * (5.0 / (n + 5.0))  # Stan's regularisation
                mu, hbar, log_eps_bar, t_da = math.log(10 * eps), 0.0, 0.0, 0
            if i == n_warmup - 1:
                eps = math.exp(log_eps_bar) if t_da else eps
        k = i - n_warmup
        if k >= 0:
            out_theta[k] = m.prior.to_theta(z[:K])
            out["alpha"][k], out["lpost"][k], out["ll"][k] = alpha, m.log_prior(out_theta[k], alpha) + ll, ll
            out_acc[k], out_div[k] = accepted, divergent
            logp = _log_softmax(alpha * sol.Q)
            pred += np.exp(logp)
            out_pll[k] = logp[m.pairs[:, 0], m.pairs[:, 1]]
            st["step_size"][k], st["acceptance_rate"][k] = eps_i, accept_prob
            st["n_steps"][k], st["energy"][k] = n_steps(eps_i), H_kept
        _report(progress, chain, i, n_total, acc_total, n_warmup)
    return ChainResult(out_theta, out["alpha"], out["lpost"], out["ll"], out_acc, out_div, pred / max(n_samples, 1),
                       m.n_solves - s0, m.n_evaluations - e0, time.perf_counter() - t0,
                       {"sampler": "mala" if n_leapfrog == 1 and trajectory_length is None else "hmc",
                        # with trajectory_length: the step count at the final (unjittered) step size
                        "step_size": eps, "n_leapfrog": n_steps(eps), "trajectory_length": trajectory_length,
                        "accept_rate": float(out_acc.mean()) if n_samples else 0.0,
                        "divergent": int(out_div.sum())},
                       pair_loglik=out_pll, stats=dict(st, diverging=out_div.copy()))


def map_estimate(model: BoltzmannModel, starts: Sequence[tuple[np.ndarray, float]], *, max_iter: int = 200
                 ) -> tuple[np.ndarray, float, float]:
    """Maximum a-posteriori ``(theta, alpha, log posterior)`` by L-BFGS-B from each start, best kept.

    The objective is the posterior density in ``(theta, alpha)`` themselves (not in sampler coordinates), so
    this is the MAP of the model as written. ``Q*`` is piecewise linear in ``theta``: the optimiser meets kinks
    where the optimal policy changes, which L-BFGS-B tolerates (the best start is kept).
    """
    m = model
    K = m.K
    lo, hi = m.prior.bounds
    span = hi - lo if m.prior.bounded else 0.0
    bounds = [(lo + 1e-9 * span, hi - 1e-9 * span) if m.prior.bounded else (None, None)] * K
    if m.infer_alpha:
        bounds.append((1e-6, 1e6))
    warm: list[Solution | None] = [None]

    def fun(x: np.ndarray) -> tuple[float, np.ndarray]:
        theta = x[:K]
        alpha = x[K] if m.infer_alpha else m.alpha_fixed
        sol = m.solve(theta, warm[0])
        warm[0] = sol
        ll, g, ga = m.loglik_grad(sol, alpha)
        lp = ll + m.prior.logpdf(theta)
        grad = np.empty_like(x)
        grad[:K] = g + m.prior.grad_logpdf(theta)
        if m.infer_alpha:
            lpa, gpa = m.alpha_prior.logpdf(alpha)
            lp += lpa
            grad[K] = ga + gpa
        if not np.isfinite(lp):
            return 1e300, np.zeros_like(x)
        return -lp, -grad

    best = (None, None, -np.inf)
    for theta0, alpha0 in starts:
        x0 = np.asarray(theta0, dtype=float).copy()
        if m.prior.bounded:
            x0 = np.clip(x0, bounds[0][0], bounds[0][1])
        if m.infer_alpha:
            x0 = np.append(x0, alpha0)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = scipy.optimize.minimize(fun, x0, jac=True, method="L-BFGS-B", bounds=bounds,
                                          options={"maxiter": max_iter})
        if -res.fun > best[2]:
            best = (res.x[:K].copy(), float(res.x[K]) if m.infer_alpha else m.alpha_fixed, float(-res.fun))
    return best


def auto_delta(model: BoltzmannModel, *, max_iter: int = 50) -> float:
    """A PolicyWalk grid step: the median over weights of the conditional posterior sd at the MAP.

    PolicyWalk moves one coordinate by +-delta; a step near the conditional sd keeps acceptance moderate
    (the paper leaves delta to the user). The sd comes from a central difference of the analytic gradient
    along each coordinate (2K extra MDP solves). Capped at a quarter of a bounded prior's range.
    """
    m = model
    lo, hi = m.prior.bounds
    start = np.full(m.K, m.prior.loc if not m.prior.bounded else 0.5 * (lo + hi))
    theta, alpha, _ = map_estimate(m, [(start, math.exp(m.alpha_prior.mu))], max_iter=max_iter)
    if theta is None:
        theta, alpha = start, m.alpha_fixed or 1.0
    base = 1e-3 * (1.0 + np.abs(theta))
    sds = np.empty(m.K)
    for k in range(m.K):
        g = []
        for sign in (1.0, -1.0):
            th = theta.copy()
            th[k] += sign * base[k]
            if m.prior.bounded:
                th[k] = np.clip(th[k], lo + 1e-9, hi - 1e-9)
            sol = m.solve(th)
            gk = m.loglik_grad(sol, alpha)[1][k]
            if np.isfinite(m.prior.logpdf(th)):
                gk += m.prior.grad_logpdf(th)[k]
            g.append(gk)
        curv = -(g[0] - g[1]) / (2 * base[k])
        sds[k] = 1.0 / math.sqrt(curv) if curv > 0 else np.nan
    sd = float(np.nanmedian(sds)) if np.isfinite(sds).any() else (m.prior.scale if not m.prior.bounded else (hi - lo) / 20)
    if m.prior.bounded:
        sd = min(sd, (hi - lo) / 4)
    return sd


# ================================================================================================== summaries
def ess(x: np.ndarray) -> float:
    """Bulk effective sample size of draws ``x`` shaped (chains, draws): rank-normalised, split chains (ArviZ).

    NaN for constant draws (no information about mixing). Needs the ``bayes`` extra (ArviZ).
    """
    from drive_irl.irl.bayes_arviz import ess_bulk

    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    if x.size == 0 or np.ptp(x) == 0 or not np.all(np.isfinite(x)):
        return float("nan")
    return float(ess_bulk(x))


def rhat(x: np.ndarray) -> float:
    """Rank-normalised split R-hat (Vehtari et al. 2021), max of bulk and tail, of draws shaped (chains, draws).

    ArviZ's ``rhat(method="rank")``; NaN with fewer than 2 chains or 4 draws, or for constant draws.
    """
    from drive_irl.irl.bayes_arviz import rhat_rank

    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[0] < 2 or x.shape[1] < 4 or np.ptp(x) == 0:
        return float("nan")
    return float(rhat_rank(x))


def _stats_many(x: np.ndarray, interval: float, map_values: np.ndarray | None, names: Sequence[str]
                ) -> dict[str, dict[str, Any]]:
    """Per-name summaries of draws ``x`` shaped (chains, draws, K); ESS and R-hat from ArviZ in one call."""
    from drive_irl.irl.bayes_arviz import ess_bulk, ess_tail, rhat_rank

    C, n, K = x.shape
    flat = x.reshape(C * n, K)
    lo, hi = np.quantile(flat, [(1 - interval) / 2, (1 + interval) / 2], axis=0)
    const = np.ptp(flat, axis=0) == 0
    bulk, tail = ess_bulk(x), ess_tail(x)
    rh = rhat_rank(x) if C >= 2 else np.full(K, np.nan)
    out = {}
    for k, name in enumerate(names):
        out[name] = {"mean": float(flat[:, k].mean()), "sd": float(flat[:, k].std(ddof=1)) if flat.shape[0] > 1 else 0.0,
                     "median": float(np.median(flat[:, k])), "lo": float(lo[k]), "hi": float(hi[k]),
                     "map": None if map_values is None else float(map_values[k]),
                     "ess_bulk": float("nan") if const[k] else float(bulk[k]),
                     "ess_tail": float("nan") if const[k] else float(tail[k]),
                     "rhat": (float("nan") if const[k] else float(rh[k])) if C >= 2 else None}
    return out


def _stats(x: np.ndarray, interval: float, map_value: float | None) -> dict[str, Any]:
    return _stats_many(x[:, :, None], interval, None if map_value is None else np.array([map_value]), ["x"])["x"]


def summarize(chains: Sequence[ChainResult], names: Sequence[str], *, interval: float = 0.9,
              map_theta: np.ndarray | None = None, map_alpha: float | None = None, alpha_inferred: bool = True
              ) -> dict[str, Any]:
    """JSON-ready posterior summary over the chains that are fine; the others are listed under ``excluded``.

    Returns
    -------
    dict
        ``interval``, ``weights`` (per name: mean, sd, median, lo, hi, map, ess_bulk, ess_tail, rhat; ESS and
        R-hat from ArviZ, see :mod:`drive_irl.irl.bayes_arviz`), ``alpha`` (same
        keys, when inferred), ``normalised_mean`` (mean of ``theta / |theta|``), ``chains_used``,
        ``excluded`` (list of ``{"chain", "reason"}``), ``max_rhat``, ``min_ess``.
    """
    excluded = [{"chain": i, "reason": c.problem()} for i, c in enumerate(chains) if c.problem()]
    good = [c for c in chains if not c.problem()]
    out: dict[str, Any] = {"interval": interval, "chains": len(chains), "chains_used": len(good),
                           "excluded": excluded}
    if not good:
        out["weights"] = None
        return out
    n = min(len(c.alpha) for c in good)
    th = np.stack([c.theta[:n] for c in good])  # (chains, draws, K)
    out["weights"] = _stats_many(th, interval, map_theta, names)
    if alpha_inferred:
        al = np.stack([c.alpha[:n] for c in good])
        out["alpha"] = _stats(al, interval, map_alpha)
        # alpha and the scale of theta trade off under a hard-Q likelihood: the data pin down their product
        scale = al * np.linalg.norm(th, axis=2)
        out["alpha_times_norm"] = _stats(scale, interval, None)
    nrm = np.linalg.norm(th, axis=2, keepdims=True)
    unit = np.where(nrm > 0, th / np.where(nrm > 0, nrm, 1.0), 0.0)
    out["normalised_mean"] = {name: float(unit[:, :, k].mean()) for k, name in enumerate(names)}
    rh = [v["rhat"] for v in out["weights"].values() if v["rhat"] is not None and np.isfinite(v["rhat"])]
    es = [v["ess_bulk"] for v in out["weights"].values() if np.isfinite(v["ess_bulk"])]
    out["max_rhat"] = max(rh) if rh else None
    out["min_ess"] = min(es) if es else None
    return out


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


def _run_chain(model: BoltzmannModel, *, sampler: str, samples: int, warmup: int, delta: float | None,
               n_leapfrog: int, step_size: float | None, trajectory_length: float | None, target_accept: float,
               seed: int, chain: int, theta0: np.ndarray, alpha0: float | None,
               progress: Progress | None = None) -> ChainResult:
    """One chain from a fresh adjoint warm start, drawing from ``default_rng([seed, chain])``."""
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
    with _one_blas_thread():
        return _run_chain(model, **kw, progress=q.put if (report and q is not None) else None)


def run_chains(model: BoltzmannModel, calls: Sequence[dict[str, Any]], *, workers: int = 1, client: Any = None,
               progress: Progress | None = None) -> list[ChainResult]:
    """Run one chain per entry of ``calls`` (keyword arguments of ``_run_chain``), results in order.

    Serially here (``workers=1``), in a process pool (``workers > 1``) or on a Dask ``client``. Each chain gets
    its own copy of ``model`` and its own generator, so the draws do not depend on where it runs. ``progress``
    receives the chains' reports in the parent (from the workers through a queue; not with Dask).
    """
    if client is not None:
        from drive_irl.parallel import run_calls

        return run_calls(_run_chain, [dict(kw, model=model) for kw in calls], client)
    n = min(workers, len(calls))
    if n <= 1:
        return [_run_chain(model, **kw, progress=progress) for kw in calls]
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


def _default_kind(specs: Sequence[FeatureSpec]) -> str:
    """``"driving"`` when every feature is one of drive_irl's driving features (so the JSON loads back as a
    driving reward), else ``"tabular"`` (features named by their MDP)."""
    from drive_irl.reward import RewardFormatError, known_feature_check

    try:
        known_feature_check("driving", specs, None)
    except RewardFormatError:
        return "tabular"
    return "driving"


def _one_blas_thread() -> Any:
    """Limit BLAS to one thread while sampling: the solves are small and many, and threaded BLAS on small
    matrices spends its time spinning (25x slower measured on a loaded 2-core machine)."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - optional speed-up
        import contextlib

        return contextlib.nullcontext()
    return threadpool_limits(limits=1, user_api="blas")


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
    sampler : {"hmc", "mala", "policywalk"}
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
        HMC's (and MALA's) step-size adaptation target, the mean acceptance probability in (0, 1); raise it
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
        unknown sampler or parameterization, non-positive grid step.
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
    if sampler not in ("hmc", "mala", "policywalk"):
        raise BayesianError(f"sampler {sampler!r}: expected 'hmc', 'mala' or 'policywalk'")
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
    with _one_blas_thread():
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
