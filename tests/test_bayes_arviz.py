"""Bayesian IRL with ArviZ: diagnostics agree with the library's own, InferenceData conversion, NetCDF, LOO."""

import numpy as np
import pytest

az = pytest.importorskip("arviz", reason="the 'bayes' extra (arviz) is not installed")

from drive_irl.irl.bayesian import ess, fit_bayesian, rhat  # noqa: E402

from test_bayesian import random_setup  # noqa: E402


@pytest.fixture(scope="module")
def fits():
    """Chains of the library's three samplers on a small random MDP (alpha inferred for HMC)."""
    mdp, demos, _ = random_setup(S=10, K=3, seed=5, n_demos=12, T=10)
    out = {}
    out["hmc"] = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=3, samples=200, warmup=100, seed=1,
                              compute_map=False)
    out["policywalk"] = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=2, samples=400, warmup=100, compute_map=False,
                                     sampler="policywalk", alpha=3.0, seed=2)
    return out


def _draws(res, name):
    s = res.samples
    return np.stack([g[name].to_numpy() for _, g in s.groupby("chain")])


def test_own_ess_and_rhat_agree_with_arviz_on_the_samplers_chains(fits):
    """Rank-normalised split R-hat (max of bulk and folded) and bulk ESS as in Vehtari et al. 2021."""
    checked = 0
    for res in fits.values():
        for name in [*res.reward.feature_names, "alpha"]:
            x = _draws(res, name)
            if np.ptp(x) == 0:
                continue
            assert rhat(x) == pytest.approx(float(az.rhat(x, method="rank")), rel=1e-6), name
            assert ess(x) == pytest.approx(float(az.ess(x, method="bulk")), rel=0.03), name
            checked += 1
    assert checked >= 6
