"""Maximum-entropy IRL with linear rewards.

Paper: Ziebart, Maas, Bagnell & Dey, "Maximum Entropy Inverse Reinforcement Learning", AAAI 2008; the causal
(stochastic-dynamics) form follows Ziebart, Bagnell & Dey, ICML 2010.

The algorithm, as the seeds give it, on a :class:`~drive_irl.mdp.tabular.TabularMDP`:

1. **Backward pass** -- soft value iteration for ``r = features @ theta`` (:func:`soft_value_iteration`).
2. **Local action probabilities** -- ``pi(a|s) = exp(Q(s, a) - V(s))``.
3. **Forward pass** -- propagate a start distribution through ``pi`` and ``P`` (:func:`occupancy`).
4. **Expected state(-action) frequencies** ``D[s, a]``; expected feature counts ``sum D * features``.
5. **Gradient** = empirical feature counts - expected feature counts (- L2 term); ascend.

The objective is the (discounted) causal log-likelihood of the demonstrated decisions,
``L(theta) = 1/N sum_i sum_t gamma^t log pi_t(a_it | s_it) - l2/2 |theta|^2``. Its exact gradient is still
"empirical minus expected counts", with the forward pass started from the demonstrations' own state flow
(``W_s - gamma P^T W_sa``: where demonstrations start, minus where the model says they go) instead of the
start distribution alone. With a full-horizon demonstration set the two coincide in expectation; the exact
form also holds for truncated and crashed episodes and lets L-BFGS do line searches on the true objective.
``gradient="ziebart"`` gives the classic form (start distribution, fixed horizon) for comparison.

``fit_maxent(objective="visitation")`` fits Ziebart et al. (2008)'s own objective instead: the dual of matching
the demonstrations' feature counts, each demonstration from its own first state over its own length,
``theta . f(tau) - V_T(s_0)`` (:func:`visitation_objective`). It differs from the decision likelihood by
``sum_t gamma^(t+1) (V(s_t+1) - E[V(s') | s_t, a_t])``: it credits the reward with where a demonstration's
states actually went, beyond what the world model expects of its decisions. On a passive recording, where the
meta-actions are coarse labels of the drivers' own control and the world model is shared by every driver, that
credit is how the *level* a group drives at (its speed, its headway) enters the fit (``docs/real_recordings.md``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.mdp.demonstrations import Demonstrations
from drive_irl.mdp.tabular import SoftPlan, TabularMDP, occupancy, soft_value_iteration
from drive_irl.reward import FeatureSpec, Reward

__all__ = ["Demonstrations", "MaxEntResult", "fit_maxent", "maxent_objective", "reward_gradient", "ziebart_gradient",
           "empirical_counts", "visitation_objective", "OBJECTIVES", "L2_GRID", "choose_l2"]

#: ``fit_maxent(objective=...)``: the causal log-likelihood of the decisions, or Ziebart's feature matching from
#: each demonstration's own start
OBJECTIVES = ("decisions", "visitation")

#: The L2 penalties ``choose_l2`` (``fit --l2 auto``) chooses among
L2_GRID = (0.003, 0.01, 0.03, 0.1, 0.3, 1.0)


def empirical_counts(mdp: TabularMDP, demos: Demonstrations, *, horizon: int | None = None) -> np.ndarray:
    """Mean discounted feature counts of the demonstrated decisions, shape (K,)."""
    W_sa, _ = demos.weights(mdp, horizon)
    return _counts(W_sa, mdp.features)


def _counts(W_sa: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Feature counts of visit weights (S, A) or (H, S, A) -> (K,)."""
    return np.einsum("sa,sak->k", W_sa.reshape((-1,) + f.shape[:2]).sum(axis=0), f)


def _plan(mdp: TabularMDP, theta: np.ndarray, horizon: int | None, V0: np.ndarray | None) -> SoftPlan:
    return soft_value_iteration(mdp, mdp.reward(theta), horizon=horizon, V0=V0 if horizon is None else None)


def reward_gradient(
    mdp: TabularMDP, demos: Demonstrations, reward: np.ndarray, *, horizon: int | None = None,
    V0: np.ndarray | None = None,
) -> tuple[float, np.ndarray, SoftPlan]:
    """Causal log-likelihood per demonstration of a tabular reward and its exact gradient per state-action.

    The gradient w.r.t. ``r[s, a]`` is "empirical minus expected visitation" of the pair: the demonstrations'
    discounted visits ``W_sa`` minus the visitation the soft-optimal policy predicts from the demonstrations'
    own state flow (see the module docstring). Linear MaxEnt chains it through ``features`` (one implementation:
    :func:`maxent_objective` calls this); deep MaxEnt back-propagates it through a network.

    Parameters
    ----------
    reward : numpy.ndarray, shape (S, A)
        Reward per step ``r[s, a]``.
    horizon : int, optional
        Finite horizon H (time-indexed policy); ``None``: discounted, stationary (``mdp.discount < 1``).
    V0 : numpy.ndarray, optional
        Warm start of the discounted backward pass.

    Returns
    -------
    (value, d value / d r of shape (S, A), the backward-pass plan)
    """
    plan = soft_value_iteration(mdp, reward, horizon=horizon, V0=V0 if horizon is None else None)
    W_sa, W_s = demos.weights(mdp, horizon)
    g = mdp.discount
    if horizon is None:
        value = float((W_sa * np.where(W_sa > 0, plan.log_pi, 0.0)).sum())
        pi = plan.pi
        source = g * (mdp.PT @ W_sa.ravel()) - W_s
        if mdp.terminal is not None:
            source = np.where(mdp.terminal, 0.0, source)
        # D is the (signed) expected visitation with a minus sign folded in: grad = W_sa + D
        grad = W_sa + occupancy(mdp, pi, p0=source)
    else:
        # time-indexed adjoint: z_0 = W_s[0], z_t = W_s[t] - g P^T W_sa[t-1] + g P_pi^T z_{t-1}; the plan's
        # log-policy is streamed one step at a time (memory O(S*A), not H x S x A)
        H = horizon
        keep = None if mdp.terminal is None else ~mdp.terminal
        z = np.zeros(mdp.n_states)
        grad = W_sa.sum(axis=0)
        prev_sa = np.zeros_like(W_sa[0])
        value = 0.0
        for t in range(H):
            lp_t = plan.step_log_pi(t)
            value += float((W_sa[t] * np.where(W_sa[t] > 0, lp_t, 0.0)).sum())
            z = W_s[t] - g * (mdp.PT @ prev_sa.ravel()) + g * z
            if keep is not None:
                z = z * keep
            sa = z[:, None] * np.exp(lp_t)
            grad = grad - sa
            z = mdp.PT @ sa.ravel()
            prev_sa = W_sa[t]
    return value, grad, plan


def maxent_objective(
    mdp: TabularMDP, demos: Demonstrations, theta: np.ndarray, *, horizon: int | None = None, l2: float = 0.0,
    V0: np.ndarray | None = None,
) -> tuple[float, np.ndarray, SoftPlan]:
    """Causal log-likelihood per demonstration and its exact gradient.

    Parameters
    ----------
    theta : numpy.ndarray, shape (K,)
    horizon : int, optional
        Finite horizon H (time-indexed policy; demonstrations longer than H are cut). ``None``: discounted,
        stationary policy (``mdp.discount < 1``).
    l2 : float
        L2 penalty coefficient (on the per-demonstration objective).

    Returns
    -------
    (value, gradient of shape (K,), the backward-pass plan)
    """
    theta = np.asarray(theta, dtype=float)
    value, grad_r, plan = reward_gradient(mdp, demos, mdp.reward(theta), horizon=horizon, V0=V0)
    value -= 0.5 * l2 * float(theta @ theta)
    grad = np.einsum("sa,sak->k", grad_r, mdp.features) - l2 * theta
    return value, grad, plan


def ziebart_gradient(
    mdp: TabularMDP, theta: np.ndarray, empirical: np.ndarray, *, horizon: int | None = None,
    p0: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The classic MaxEnt gradient: empirical counts minus counts expected from the start distribution.

    One backward pass (soft value iteration) and one forward pass (:func:`occupancy` from ``p0`` over
    ``horizon`` steps). Returns ``(gradient (K,), D (S, A))``.
    """
    plan = _plan(mdp, theta, horizon, None)
    D = occupancy(mdp, plan, horizon=horizon, p0=p0)  # streams a finite-horizon plan
    return empirical - np.einsum("sa,sak->k", D, mdp.features), D


@dataclass(frozen=True)
class OwnStarts:
    """Demonstrations as runs from their own first states: what :func:`visitation_objective` matches.

    A demonstration is cut at every step without a recorded decision (action ``-1``); each run of decisions is
    one segment, started at its first state, lasting its own number of decisions.

    Attributes
    ----------
    counts : numpy.ndarray, shape (S, A)
        Discounted visits ``sum_t gamma^t`` of the segments' decisions (``t`` from each segment's start), per
        demonstration.
    starts : numpy.ndarray, shape (H, S)
        ``starts[H - T, s]``: segments of length ``T`` that start in ``s``, per demonstration -- a segment of
        ``T`` decisions enters a finite-horizon plan of ``H`` steps with ``T`` steps to go.
    horizon : int
        ``H``, the longest segment.
    """

    counts: np.ndarray
    starts: np.ndarray
    horizon: int

    @classmethod
    def of(cls, mdp: TabularMDP, demos: Demonstrations) -> "OwnStarts":
        S, A = mdp.n_states, mdp.n_actions
        segments: list[tuple[np.ndarray, np.ndarray]] = []
        for s, a in zip(demos.states, demos.actions):
            cuts = np.flatnonzero(a < 0)
            for part in np.split(np.arange(len(s)), cuts):
                part = part[a[part] >= 0]
                if len(part):
                    segments.append((s[part], a[part]))
        if not segments:
            raise DriveIRLError("visitation objective: no demonstration has a recorded decision")
        H = max(len(seg[0]) for seg in segments)
        counts = np.zeros((S, A))
        starts = np.zeros((H, S))
        for s, a in segments:
            np.add.at(counts, (s, a), mdp.discount ** np.arange(len(s)))
            starts[H - len(s), s[0]] += 1.0
        n = len(demos)
        return cls(counts / n, starts / n, H)


def visitation_objective(
    mdp: TabularMDP, demos: Demonstrations | OwnStarts, theta: np.ndarray, *, l2: float = 0.0,
) -> tuple[float, np.ndarray, SoftPlan]:
    """Ziebart et al. (2008)'s MaxEnt objective: feature matching from each demonstration's own start.

    ``L(theta) = 1/N sum_i [theta . f_i - V_(T_i)(s_i0)] - l2/2 |theta|^2``, with ``f_i`` the discounted feature
    counts of demonstration ``i``'s ``T_i`` decisions and ``V_T`` the soft value with ``T`` steps to go (one
    finite-horizon backward pass serves every length). It is concave (``V`` is convex in ``theta``); its gradient
    is the demonstrations' feature counts minus the counts the soft-optimal policy is expected to collect from
    the same starts over the same lengths in the MDP's world model, so at the optimum (``l2 = 0``) the two match.
    Where no policy of the world model can reach a demonstration set's counts the weights diverge, and the L2
    penalty is what keeps them finite.

    Returns
    -------
    (value, gradient of shape (K,), the backward-pass plan of horizon ``H``, the longest demonstration)
    """
    own = demos if isinstance(demos, OwnStarts) else OwnStarts.of(mdp, demos)
    theta = np.asarray(theta, dtype=float)
    r = mdp.reward(theta)
    H = own.horizon
    plan = soft_value_iteration(mdp, r, horizon=H)
    value = float((own.counts * np.where(own.counts > 0, r, 0.0)).sum()) - float((own.starts * plan.V).sum())
    # forward pass: segments enter at their own step, z_t+1 = gamma P_pi^T z_t (discount from each segment's start)
    keep = None if mdp.terminal is None else ~mdp.terminal
    D = np.zeros_like(own.counts)
    z = np.zeros(mdp.n_states)
    for t in range(H):
        z = z + own.starts[t]
        if keep is not None:
            z = z * keep
        sa = z[:, None] * plan.step_pi(t)
        D += sa
        z = mdp.discount * (mdp.PT @ sa.ravel())
    grad = _counts(own.counts - D, mdp.features) - l2 * theta
    return value - 0.5 * l2 * float(theta @ theta), grad, plan


@dataclass
class MaxEntResult:
    """What :func:`fit_maxent` returns.

    Attributes
    ----------
    reward : Reward
    curve : list of dict
        Per iteration: ``iteration``, ``loglik`` (per demonstration), ``grad_norm``, ``feature_gap`` (L2 norm of
        empirical minus expected counts).
    plan : SoftPlan
        Backward pass at the learned weights.
    empirical, expected : numpy.ndarray, shape (K,)
        Discounted feature counts of the demonstrations and expected under the learned reward.
    converged : bool
    """

    reward: Reward
    curve: list[dict[str, float]]
    plan: SoftPlan
    empirical: np.ndarray
    expected: np.ndarray
    converged: bool
    message: str = ""
    diagnostics: dict[str, Any] = field(default_factory=dict)

    @property
    def weights(self) -> np.ndarray:
        return self.reward.weights


def fit_maxent(
    mdp: TabularMDP,
    demos: Demonstrations,
    *,
    horizon: int | None = None,
    l2: float = 1e-3,
    max_iter: int = 200,
    tol: float = 1e-6,
    theta0: np.ndarray | None = None,
    feature_specs: Sequence[FeatureSpec] | None = None,
    provenance: dict[str, Any] | None = None,
    kind: str | None = None,
    progress: Any = None,
    objective: str = "decisions",
) -> MaxEntResult:
    """Fit linear reward weights by maximum (causal) entropy IRL.

    Parameters
    ----------
    mdp : TabularMDP
        Dynamics and features ``(S, A, K)``.
    demos : Demonstrations
    horizon : int, optional
        Finite horizon; ``None`` for the discounted formulation.
    l2 : float
        L2 regularisation of the weights.
    max_iter, tol : int, float
        Stopping rule: L-BFGS stops when the projected gradient's sup-norm falls below ``tol`` or after
        ``max_iter`` iterations.
    theta0 : numpy.ndarray, optional
        Start weights (zeros by default).
    feature_specs : sequence of FeatureSpec, optional
        Names/units for the Reward (default: ``mdp.feature_names`` without units).
    kind : str, optional
        ``Reward.kind``; default ``"driving"`` when every feature is a driving feature, else ``"tabular"``.
    progress : callable, optional
        Called with each curve entry (e.g. to update a progress bar).
    objective : {"decisions", "visitation"}
        ``"decisions"``: the discounted causal log-likelihood of the demonstrated decisions (the default).
        ``"visitation"``: Ziebart et al. (2008)'s feature matching from each demonstration's own start over its
        own length (:func:`visitation_objective`; ``horizon`` must be ``None``); ``curve``'s ``loglik`` then holds
        that objective.

    Returns
    -------
    MaxEntResult

    Raises
    ------
    DriveIRLError
        If the demonstrations do not fit the MDP.

    Examples
    --------
    >>> res = fit_maxent(mdp, demos, l2=1e-2)  # doctest: +SKIP
    >>> res.reward.weight_dict()  # doctest: +SKIP
    """
    from drive_irl.validate import finite_float, optional, positive_int

    # a NaN or negative l2 would make soft value iteration diverge (NaN never converges) or the weights explode
    finite_float("l2", l2, min=0.0)
    positive_int("max_iter", max_iter)
    finite_float("tol", tol, min=0.0, min_open=True)
    optional(positive_int, "horizon", horizon)
    if objective not in OBJECTIVES:
        raise DriveIRLError(f"fit_maxent: unknown objective {objective!r}; known: {list(OBJECTIVES)}")
    if objective == "visitation" and horizon is not None:
        raise DriveIRLError("fit_maxent: the visitation objective runs each demonstration over its own length; "
                            "give horizon=None")
    demos.check(mdp)
    if horizon is None and mdp.discount >= 1.0:
        raise DriveIRLError("fit_maxent: an undiscounted MDP needs a finite horizon")
    K = mdp.n_features
    theta = np.zeros(K) if theta0 is None else np.asarray(theta0, dtype=float).copy()
    curve: list[dict[str, float]] = []
    cache: dict[str, Any] = {"V": None}
    if objective == "visitation":
        own = OwnStarts.of(mdp, demos)
        emp = _counts(own.counts, mdp.features)

        def evaluate(th: np.ndarray) -> tuple[float, np.ndarray, SoftPlan]:
            return visitation_objective(mdp, own, th, l2=l2)
    else:
        emp = empirical_counts(mdp, demos, horizon=horizon)

        def evaluate(th: np.ndarray) -> tuple[float, np.ndarray, SoftPlan]:
            val, grad, plan = maxent_objective(mdp, demos, th, horizon=horizon, l2=l2, V0=cache["V"])
            if horizon is None:
                cache["V"] = plan.V  # warm start the next backward pass
            return val, grad, plan

    def fun(th: np.ndarray) -> tuple[float, np.ndarray]:
        val, grad, plan = evaluate(th)
        cache["last"] = (th.copy(), val, grad, plan)
        return -val, -grad

    def callback(xk: np.ndarray) -> None:
        th, val, grad, _ = cache["last"]
        entry = {
            "iteration": len(curve) + 1,
            "loglik": float(val),
            "grad_norm": float(np.linalg.norm(grad)),
            "feature_gap": float(np.linalg.norm(grad + l2 * th)),
        }
        curve.append(entry)
        if progress is not None:
            progress(entry)

    import scipy.optimize  # here: Bayesian IRL's chain workers import this module's neighbours, not the fit

    opt = scipy.optimize.minimize(fun, theta, jac=True, method="L-BFGS-B", callback=callback,
                                  options={"maxiter": max_iter, "gtol": tol})
    theta = opt.x
    val, grad, plan = evaluate(theta)
    expected = emp - (grad + l2 * theta)
    if objective == "visitation":  # callers read a stationary policy off the plan: the discounted one
        plan = soft_value_iteration(mdp, mdp.reward(theta))
    specs = list(feature_specs) if feature_specs is not None else [FeatureSpec(n) for n in mdp.feature_names]
    prov = {"method": "maxent", "settings": {"l2": l2, "horizon": horizon, "discount": mdp.discount,
                                             "max_iter": max_iter, "tol": tol, "objective": objective},
            "n_demonstrations": len(demos)}
    prov.update(provenance or {})
    if kind is None:  # driving features are checked by name when the reward is loaded; anything else is tabular
        from drive_irl.features.driving import DRIVING_FEATURES

        kind = "driving" if all(f.name in DRIVING_FEATURES for f in specs) else "tabular"
    reward = Reward(kind=kind, features=specs, weights=theta, provenance=prov)
    return MaxEntResult(reward, curve, plan, emp, expected, bool(opt.success), str(opt.message),
                        {"loglik": val, "iterations": int(opt.nit)})


def choose_l2(
    mdp: TabularMDP, demos: Demonstrations, *, objective: str = "decisions", grid: Sequence[float] = L2_GRID,
    folds: int = 5, seed: int = 0,
) -> tuple[float, dict[float, float]]:
    """The L2 penalty under which held-out demonstrations' decisions are most likely.

    Cross-validation over the demonstrations (one per vehicle in a trajectory table): they are split into
    ``folds`` groups at random (``seed``); for each penalty of ``grid`` the weights are fitted with ``objective``
    on all groups but one, and the held-out group's decisions are scored by their mean log-probability under the
    learned soft-optimal (discounted, stationary) policy -- the measure ``fit --test`` reports.

    Returns
    -------
    (l2, {l2: held-out log-likelihood per decision})

    Raises
    ------
    DriveIRLError
        With fewer than two demonstrations (nothing to hold out).
    """
    n = len(demos)
    if n < 2:
        raise DriveIRLError(f"choose_l2 needs at least 2 demonstrations to cross-validate, got {n}")
    k = min(folds, n)
    fold = np.random.default_rng(seed).permutation(n) % k
    totals = {float(l2): 0.0 for l2 in grid}
    count = 0
    for f in range(k):
        train = Demonstrations([s for s, g in zip(demos.states, fold) if g != f],
                               [a for a, g in zip(demos.actions, fold) if g != f])
        held = [(s, a) for s, a, g in zip(demos.states, demos.actions, fold) if g == f]
        count += sum(int((a >= 0).sum()) for _, a in held)
        theta0 = None
        for l2 in sorted(totals, reverse=True):  # strongest penalty first: each fit warm-starts the next
            res = fit_maxent(mdp, train, l2=l2, objective=objective, theta0=theta0)
            theta0 = res.weights
            for s, a in held:
                m = a >= 0
                totals[l2] += float(res.plan.log_pi[s[m], a[m]].sum())
    scores = {l2: totals[l2] / max(count, 1) for l2 in map(float, grid)}
    return max(scores, key=scores.get), scores
