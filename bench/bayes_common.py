"""Shared pieces of the Bayesian-IRL experiments (bench/bayes_*.py, bench/bench_bayesian.py).

Random MDPs in the style of Ramachandran & Amir (2007, Sec. 6): N states, 4 actions, each state-action pair
leading to a few random successor states; rewards i.i.d. Gaussian per state (or linear in random features).
Demonstrators: Boltzmann-rational, epsilon-random, a partially trained Q-learner and a k-step greedy planner.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # many small solves: threaded BLAS only spins
os.environ.setdefault("OMP_NUM_THREADS", "1")

import json
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from drive_irl.irl.maxent import Demonstrations  # noqa: E402
from drive_irl.mdp.tabular import TabularMDP, greedy_policy, policy_evaluation, policy_iteration  # noqa: E402

RESULTS = ROOT / "bench" / "results"


def random_mdp(n_states: int, *, n_actions: int = 4, n_successors: int = 3, n_features: int = 0,
               discount: float = 0.9, seed: int = 0) -> TabularMDP:
    """Random sparse MDP: each (s, a) moves to ``n_successors`` random states with Dirichlet(1) probabilities.

    ``n_features = 0`` gives a single all-zero feature (for per-state rewards); otherwise i.i.d. N(0, 1) state
    features, shape (S, K), broadcast over actions.
    """
    rng = np.random.default_rng(seed)
    S, A, b = n_states, n_actions, min(n_successors, n_states)
    rows = np.repeat(np.arange(S * A), b)
    cols = np.concatenate([rng.choice(S, b, replace=False) for _ in range(S * A)])
    vals = rng.dirichlet(np.ones(b), S * A).ravel()
    P = sp.csr_matrix((vals, (rows, cols)), shape=(S * A, S))
    if n_features:
        feats = rng.normal(size=(S, n_features))
        names = [f"f{k}" for k in range(n_features)]
    else:
        feats, names = np.zeros((S, 1)), ["none"]
    return TabularMDP(P, A, feats, np.ones(S) / S, names, discount=discount)


def state_reward(mdp: TabularMDP, r: np.ndarray) -> np.ndarray:
    return np.repeat(np.asarray(r, dtype=float)[:, None], mdp.n_actions, axis=1)


def optimal(mdp: TabularMDP, r_sa: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(policy, V, Q) of the optimal plan."""
    pol, V, _ = policy_iteration(mdp, r_sa)
    Vn = V if mdp.terminal is None else np.where(mdp.terminal, 0.0, V)
    Q = r_sa + mdp.discount * mdp.expected_next(Vn)
    if mdp.action_mask is not None:
        Q = np.where(mdp.action_mask, Q, -np.inf)  # disallowed actions never demonstrated
    return pol, V, Q


def paper_problem(n_states: int, repeat: int) -> tuple[TabularMDP, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Repeat ``repeat`` of the random-MDP experiment at ``n_states`` states (Ramachandran & Amir, Sec. 6):
    ``(mdp, r, r_sa, optimal policy, V*)``, the true per-state rewards i.i.d. N(0, 1), all seeded by
    ``(n_states, repeat)``."""
    rng = np.random.default_rng([n_states, repeat])
    mdp = random_mdp(n_states, seed=int(rng.integers(1 << 30)))
    r = rng.normal(size=n_states)
    r_sa = state_reward(mdp, r)
    pol, V, _ = optimal(mdp, r_sa)
    return mdp, r, r_sa, pol, V


def q_learner(mdp: TabularMDP, r_sa: np.ndarray, *, sweeps: int, lr: float = 0.5, seed: int = 0) -> np.ndarray:
    """Greedy policy of a partially trained Q-learner.

    Synchronous Q-learning with a generative model: every sweep samples one successor per state-action pair and
    moves ``Q`` a step ``lr`` towards ``r + gamma max Q(s')``. Stopped after ``sweeps`` sweeps, before it has
    converged (the paper's "learning rate controlled so that the agent was not allowed to converge").
    """
    rng = np.random.default_rng(seed)
    S, A = mdp.n_states, mdp.n_actions
    Q = np.zeros((S, A))
    nnz = np.diff(mdp.P.indptr)
    if not np.all(nnz == nnz[0]):
        raise ValueError("q_learner expects the same number of successors in every row (random_mdp)")
    idx = mdp.P.indices.reshape(S * A, nnz[0])
    cdf = np.cumsum(mdp.P.data.reshape(S * A, nnz[0]), axis=1)
    for _ in range(sweeps):
        u = rng.random((S * A, 1)) * cdf[:, -1:]
        pick = np.minimum((cdf < u).sum(axis=1), nnz[0] - 1)
        nxt = idx[np.arange(S * A), pick]
        target = r_sa.ravel() + mdp.discount * Q.max(axis=1)[nxt]
        Q = (1 - lr) * Q + lr * target.reshape(S, A)
    return greedy_policy(Q)


def k_step_planner(mdp: TabularMDP, r_sa: np.ndarray, k: int) -> np.ndarray:
    """Policy maximising the expected discounted reward over the next ``k`` steps (k-step lookahead)."""
    V = np.zeros(mdp.n_states)
    for _ in range(k):
        Q = r_sa + mdp.discount * mdp.expected_next(V)
        V = Q.max(axis=1)
    return greedy_policy(Q)


def policy_demos(policy: np.ndarray, repeats: int = 1) -> Demonstrations:
    """The policy itself as evidence: every state once (or ``repeats`` times) with its action."""
    S = len(policy)
    s = np.tile(np.arange(S), repeats)
    return Demonstrations([s], [np.asarray(policy)[s]])


def rollouts(mdp: TabularMDP, pi: np.ndarray, *, n: int, T: int, seed: int) -> Demonstrations:
    """``n`` trajectories of ``T`` steps of a stochastic policy ``pi[s, a]`` from ``mdp.p0``."""
    rng = np.random.default_rng(seed)
    S, A = mdp.n_states, mdp.n_actions
    P = mdp.dense_P() if S <= 2000 else None
    states, actions = [], []
    for _ in range(n):
        s = int(rng.choice(S, p=mdp.p0))
        ss, aa = [], []
        for _ in range(T):
            a = int(rng.choice(A, p=pi[s]))
            ss.append(s)
            aa.append(a)
            row = P[s * A + a] if P is not None else mdp.P[s * A + a].toarray().ravel()
            s = int(rng.choice(S, p=row / row.sum()))
        states.append(np.array(ss))
        actions.append(np.array(aa))
    return Demonstrations(states, actions)


def boltzmann(Q: np.ndarray, alpha: float) -> np.ndarray:
    z = alpha * (Q - Q.max(axis=1, keepdims=True))
    p = np.exp(z)
    return p / p.sum(axis=1, keepdims=True)


def epsilon_greedy(Q: np.ndarray, eps: float) -> np.ndarray:
    S, A = Q.shape
    pi = np.full((S, A), eps / A)
    pi[np.arange(S), greedy_policy(Q)] += 1 - eps
    return pi


def standardised_l2(r_true: np.ndarray, r_hat: np.ndarray) -> float:
    """L2 distance of the two rewards after each is shifted to mean 0 and scaled to unit sd per state.

    Rewards are identified only up to a positive affine map, so raw L2 distances compare scales, not rewards;
    0 is perfect, sqrt(2N) is an uncorrelated guess, 2 sqrt(N) the negated reward.
    """
    def z(x: np.ndarray) -> np.ndarray:
        sd = x.std()
        return (x - x.mean()) / sd if sd > 0 else np.zeros_like(x)

    return float(np.linalg.norm(z(np.asarray(r_true, float)) - z(np.asarray(r_hat, float))))


def policy_loss(mdp: TabularMDP, r_true_sa: np.ndarray, V_opt: np.ndarray, r_hat_sa: np.ndarray) -> float:
    """L1 norm over states of ``V*(s) - V^pi_hat(s)`` under the true reward, ``pi_hat`` optimal for ``r_hat``."""
    pol_hat, _, _ = optimal(mdp, r_hat_sa)
    return float(np.abs(V_opt - policy_evaluation(mdp, r_true_sa, pol_hat)).sum())


def machine() -> dict:
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, cwd=ROOT).stdout.strip()
    except OSError:
        rev = "?"
    return {"python": platform.python_version(), "machine": platform.machine(), "processor": platform.processor(),
            "git": rev, "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}


def write_result(name: str, payload: dict, markdown: str) -> tuple[Path, Path]:
    RESULTS.mkdir(parents=True, exist_ok=True)
    from drive_irl.schema import atomic_write
    from drive_irl.serialize import jsonable

    j = atomic_write(RESULTS / f"{name}.json", lambda t: Path(t).write_text(json.dumps(jsonable(payload), indent=1)))
    m = atomic_write(RESULTS / f"{name}.md", lambda t: Path(t).write_text(markdown))
    return j, m
