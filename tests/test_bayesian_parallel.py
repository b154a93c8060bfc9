"""Bayesian chains in separate processes draw exactly what they draw one after the other (issue 21)."""

import numpy as np
import pandas as pd
import pytest
from test_bayesian import random_setup

from drive_irl.irl.bayesian import BayesianError, fit_bayesian


@pytest.mark.parametrize("sampler,extra", [("mala", {}), ("policywalk", {"alpha": 3.0, "delta": 0.3})])
def test_parallel_chains_give_identical_draws(sampler, extra):
    mdp, demos, _ = random_setup(S=8, K=2, seed=3, n_demos=6, T=6)
    kw = dict(prior="gaussian:0,1", chains=3, samples=16, warmup=6, sampler=sampler, seed=7, compute_map=False,
              **extra)
    serial = fit_bayesian(mdp, demos, workers=1, **kw)
    seen = []
    par = fit_bayesian(mdp, demos, workers=2, progress=seen.append, **kw)
    cols = [c for c in serial.samples.columns]
    pd.testing.assert_frame_equal(serial.samples[cols], par.samples[cols], check_exact=True)
    np.testing.assert_array_equal(serial.reward.weights, par.reward.weights)
    assert par.summary["workers"] == 2 and serial.summary["workers"] == 1
    assert par.summary["mdp_solves"] == serial.summary["mdp_solves"]
    # progress reports come back from the worker processes, for every chain, up to the last draw
    assert {e["chain"] for e in seen} == {0, 1, 2}
    assert max(e["draw"] for e in seen if e["chain"] == 2) == 22


def test_workers_must_be_a_positive_integer():
    mdp, demos, _ = random_setup(S=6, K=2, seed=1, n_demos=3, T=4)
    with pytest.raises(BayesianError, match="workers"):
        fit_bayesian(mdp, demos, chains=2, samples=5, workers=0)
