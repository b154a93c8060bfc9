"""fit_bayesian(sampler="nuts"): nutpie's NUTS on the library's posterior (drive_irl/irl/bayes_nuts.py)."""

import importlib.util
import os
import sys

import numpy as np
import pytest

for _extra in ("nutpie", "arviz"):  # found, not imported: collection stays quick on every worker
    if importlib.util.find_spec(_extra) is None:
        pytest.skip(f"the 'bayes' extra ({_extra}) is not installed", allow_module_level=True)

from test_bayesian import random_setup

from drive_irl.cli import main
from drive_irl.irl.bayes_arviz import MissingExtraError
from drive_irl.irl.bayesian import BayesianError, BayesResult, fit_bayesian

KW = {"prior": "gaussian:0,1", "chains": 2, "alpha": 2.0, "compute_map": False}
N = 120  # draws per chain


@pytest.fixture(scope="module")
def setup():
    return random_setup(S=8, K=2, seed=5, n_demos=10, T=8)


@pytest.fixture(scope="module")
def fits(setup):
    """NUTS and HMC on the same small posterior (alpha fixed), 2 chains of 120 draws each."""
    mdp, demos, _ = setup
    return {s: fit_bayesian(mdp, demos, sampler=s, samples=N, warmup=N // 2, seed=1, **KW) for s in ("nuts", "hmc")}


def test_nuts_and_hmc_agree_on_the_posterior_within_monte_carlo_error(fits):
    nuts, hmc = fits["nuts"].summary["weights"], fits["hmc"].summary["weights"]
    for name in nuts:
        a, b = nuts[name], hmc[name]
        mcse = np.hypot(a["sd"] / np.sqrt(a["ess_bulk"]), b["sd"] / np.sqrt(b["ess_bulk"]))
        assert abs(a["mean"] - b["mean"]) < 4 * mcse, (name, a["mean"], b["mean"], mcse)
        assert 0.6 < a["sd"] / b["sd"] < 1.6, (name, a["sd"], b["sd"])
        assert a["rhat"] < 1.05 and a["ess_bulk"] > 40
    assert fits["nuts"].summary["excluded"] == []


def test_nuts_returns_the_same_result_type_and_arviz_fields(fits, setup):
    res = fits["nuts"]
    assert isinstance(res, BayesResult) and res.summary["sampler"] == "nuts"
    assert list(res.samples.columns[:2]) == ["chain", "draw"] and len(res.samples) == 2 * N
    assert res.reward.provenance["settings"]["sampler"] == "nuts"
    idata = res.to_inference_data()
    ss = idata.sample_stats
    for k in ("step_size", "tree_depth", "n_steps", "diverging", "energy", "acceptance_rate", "lp", "loglik"):
        assert k in ss and ss[k].shape == (2, N), k
    assert ss["diverging"].dtype == bool
    assert int(ss["diverging"].sum()) == sum(c["divergent"] for c in res.summary["chain_info"])
    depth, steps = ss["tree_depth"].values, ss["n_steps"].values
    # nutpie counts the depth from 0 for the first doubling: a tree of depth d has at most 2^(d+1) - 1 steps
    assert np.all(steps >= 1) and np.all(steps <= 2.0 ** (depth + 1) - 1) and depth.max() <= 10
    assert np.all(ss["step_size"].values > 0)
    # the per-decision log-likelihood sums to each draw's log-likelihood (so az.loo is about the same model)
    ll = idata.log_likelihood["actions"].values
    assert ll.shape[-1] == int(sum((np.asarray(a) >= 0).sum() for a in setup[1].actions))
    np.testing.assert_allclose(ll.sum(axis=-1), ss["loglik"].values, rtol=1e-9)
    np.testing.assert_allclose(idata.posterior["theta"].values[0], res.samples[res.samples.chain == 0][["f0", "f1"]])
    # the posterior predictive is a distribution per state
    np.testing.assert_allclose(res.predictive.sum(axis=1), 1.0)


def test_nuts_draws_are_reproducible_per_seed(setup):
    """nutpie gives identical draws for the same seed and start; another seed gives other draws; a chain's draws
    do not depend on how many chains run (each is its own nutpie call seeded by [seed, chain])."""
    mdp, demos, _ = setup
    one = lambda seed: fit_bayesian(mdp, demos, sampler="nuts", samples=20, warmup=20, seed=seed,
                                    require_rhat=False, **dict(KW, chains=1))
    two = fit_bayesian(mdp, demos, sampler="nuts", samples=20, warmup=20, seed=3, **KW)
    a, c = one(3), one(4)
    np.testing.assert_array_equal(a.samples[["f0", "f1"]], two.samples[two.samples.chain == 0][["f0", "f1"]])
    assert not np.allclose(a.samples["f0"], c.samples["f0"])
    assert not np.allclose(two.samples[two.samples.chain == 1]["f0"], a.samples["f0"])


def test_missing_nutpie_is_one_clear_error_naming_the_extra(setup, monkeypatch, tmp_path, capsys):
    mdp, demos, _ = setup
    monkeypatch.setitem(sys.modules, "nutpie", None)  # import nutpie -> ImportError
    with pytest.raises(MissingExtraError, match=r"nutpie.*'bayes' extra.*drive_irl\[bayes\]"):
        fit_bayesian(mdp, demos, sampler="nuts", samples=10, **KW)
    out = tmp_path / "out"
    rc = main(["fit", "--demos", str(tmp_path / "demos.parquet"), "--method", "bayesian", "--sampler", "nuts",
               "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and err[0].startswith("drive-irl: error: ") and "'bayes' extra" in err[0]
    assert not out.exists()


def test_nuts_options_checked_before_sampling(setup):
    mdp, demos, _ = setup
    with pytest.raises(BayesianError, match="step_size is an HMC / MALA setting"):
        fit_bayesian(mdp, demos, sampler="nuts", step_size=0.1, **KW)
    with pytest.raises(BayesianError, match="trajectory_length is an HMC setting"):
        fit_bayesian(mdp, demos, sampler="nuts", trajectory_length=1.0, **KW)
    with pytest.raises(BayesianError, match="'nuts'"):
        fit_bayesian(mdp, demos, sampler="nope", **KW)


def test_the_rust_stack_size_is_set_before_nutpie_starts(monkeypatch):
    """nutpie's sampler thread needs more than Rust's default 2 MiB stack for LAPACK; the library sets it."""
    from drive_irl.irl.bayes_nuts import RUST_STACK_BYTES, require_nutpie

    monkeypatch.delenv("RUST_MIN_STACK", raising=False)
    require_nutpie()
    assert os.environ["RUST_MIN_STACK"] == str(RUST_STACK_BYTES) and RUST_STACK_BYTES >= 2 ** 26
    monkeypatch.setenv("RUST_MIN_STACK", str(2 ** 27))  # a user's own (larger) choice is kept
    require_nutpie()
    assert os.environ["RUST_MIN_STACK"] == str(2 ** 27)
