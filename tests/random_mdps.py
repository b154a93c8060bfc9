"""Small random MDPs shared by the MaxEnt and deep-MaxEnt tests (a helper module, not a test file)."""

import numpy as np
import scipy.sparse as sp

from drive_irl.irl.maxent import reward_gradient
from drive_irl.mdp.tabular import TabularMDP


def random_mdp(S=8, A=3, K=4, discount=0.9, seed=0, terminal=False):
    """Random peaked transitions, Gaussian state-action features, uniform start; the last state terminal if asked."""
    rng = np.random.default_rng(seed)
    P = rng.random((S * A, S)) ** 4
    P /= P.sum(axis=1, keepdims=True)
    feats = rng.normal(size=(S, A, K))
    term = None
    if terminal:
        term = np.zeros(S, bool)
        term[-1] = True
    return TabularMDP(sp.csr_matrix(P), A, feats, np.full(S, 1 / S), [f"f{i}" for i in range(K)],
                      discount=discount, terminal=term)


def assert_reward_gradient_matches_finite_differences(mdp, demos, r, horizon):
    """``reward_gradient``'s d loglik / d r[s, a] equals central finite differences at ``r`` (S, A)."""
    _, g, _ = reward_gradient(mdp, demos, r, horizon=horizon)
    eps = 1e-6
    fd = np.zeros_like(r)
    for s in range(r.shape[0]):
        for a in range(r.shape[1]):
            e = np.zeros_like(r)
            e[s, a] = eps
            fd[s, a] = (reward_gradient(mdp, demos, r + e, horizon=horizon)[0]
                        - reward_gradient(mdp, demos, r - e, horizon=horizon)[0]) / (2 * eps)
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-8)
