"""The samplers of Bayesian IRL: PolicyWalk as in the paper, HMC with the exact gradient (fixed steps or an
integration time), MAP starts, and running chains here or in worker processes (identical draws either way)."""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from drive_irl.irl.bayes_likelihood import (
    BoltzmannModel,
    Solution,
    log_softmax,
)
from drive_irl.irl.bayes_priors import (
    BayesianError,
)

#: a progress callback: receives {"chain", "draw", "of", "warmup", ...} every few draws
Progress = Callable[[dict[str, Any]], None]


def one_blas_thread() -> Any:
    """Limit BLAS to one thread while sampling: the solves are small and many, and threaded BLAS on small
    matrices spends its time spinning (25x slower measured on a loaded 2-core machine)."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - optional speed-up
        import contextlib

        return contextlib.nullcontext()
    return threadpool_limits(limits=1, user_api="blas")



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
    t0, c0 = time.perf_counter(), time.process_time()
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
            logp = log_softmax(alpha * Q)
            pred += np.exp(logp)
            out_pll[k] = logp[model.pairs[:, 0], model.pairs[:, 1]]
        _report(progress, chain, i, n_total, acc_total, n_warmup)
    return ChainResult(out_theta, out["alpha"], out["lpost"], out["ll"], out_acc, np.zeros(n_samples, dtype=bool),
                       pred / max(n_samples, 1), model.n_solves - s0, model.n_evaluations - e0,
                       time.perf_counter() - t0, {"sampler": "policywalk", "delta": delta,
                                                  "cpu_seconds": time.process_time() - c0,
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
    t0, c0 = time.perf_counter(), time.process_time()  # CPU: the chain's own, wherever it runs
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
            logp = log_softmax(alpha * sol.Q)
            pred += np.exp(logp)
            out_pll[k] = logp[m.pairs[:, 0], m.pairs[:, 1]]
            st["step_size"][k], st["acceptance_rate"][k] = eps_i, accept_prob
            st["n_steps"][k], st["energy"][k] = n_steps(eps_i), H_kept
        _report(progress, chain, i, n_total, acc_total, n_warmup)
    return ChainResult(out_theta, out["alpha"], out["lpost"], out["ll"], out_acc, out_div, pred / max(n_samples, 1),
                       m.n_solves - s0, m.n_evaluations - e0, time.perf_counter() - t0,
                       {"sampler": "mala" if n_leapfrog == 1 and trajectory_length is None else "hmc",
                        "cpu_seconds": time.process_time() - c0,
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
        # here, not at the top: the chains' worker processes import this module and never need the optimiser
        import scipy.optimize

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
