"""Bayesian IRL with ArviZ: diagnostics agree with the library's own, InferenceData conversion, NetCDF, LOO."""

import importlib.util

import numpy as np
import pytest

if importlib.util.find_spec("arviz") is None:
    pytest.skip("the 'bayes' extra (arviz) is not installed", allow_module_level=True)

import reference_diagnostics as own
from test_bayesian import random_setup

from drive_irl.irl.bayesian import ess, fit_bayesian, rhat


@pytest.fixture(scope="module")
def az():
    """ArviZ, imported by the tests that use it (6 s of import; collection stays quick on every worker)."""
    import arviz

    return arviz


@pytest.fixture(scope="module")
def fits():
    """Chains of the library's three samplers on a small random MDP (alpha inferred for HMC)."""
    mdp, demos, _ = random_setup(S=8, K=2, seed=5, n_demos=10, T=8)
    out = {}
    out["hmc"] = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=3, samples=120, warmup=60, seed=1,
                              compute_map=False)
    out["policywalk"] = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=2, samples=300, warmup=60, compute_map=False,
                                     sampler="policywalk", alpha=3.0, seed=2)
    return out


def _draws(res, name):
    s = res.samples
    return np.stack([g[name].to_numpy() for _, g in s.groupby("chain")])


def test_own_ess_and_rhat_agree_with_arviz_on_the_samplers_chains(fits, az):
    """Rank-normalised split R-hat (max of bulk and folded) and bulk ESS as in Vehtari et al. 2021: the
    library's retired implementation (tests/reference_diagnostics.py) against ArviZ, and the library's public
    ``ess`` / ``rhat`` (now ArviZ) against ArviZ called directly."""
    checked = 0
    for res in fits.values():
        for name in [*res.reward.feature_names, "alpha"]:
            x = _draws(res, name)
            if np.ptp(x) == 0:
                continue
            assert own.rhat(x) == pytest.approx(float(az.rhat(x, method="rank")), rel=1e-6), name
            assert own.ess(x) == pytest.approx(float(az.ess(x, method="bulk")), rel=0.03), name
            assert rhat(x) == pytest.approx(float(az.rhat(x, method="rank")), rel=1e-9), name
            assert ess(x) == pytest.approx(float(az.ess(x, method="bulk")), rel=1e-9), name
            s = res.summary["weights"].get(name) or res.summary.get("alpha")
            assert s["rhat"] == pytest.approx(rhat(x), rel=1e-9) and s["ess_bulk"] == pytest.approx(ess(x), rel=1e-9)
            assert s["ess_tail"] == pytest.approx(float(az.ess(x, method="tail")), rel=1e-9)
            checked += 1
    assert checked >= 4


@pytest.mark.parametrize("sampler", ["hmc", "policywalk"])
def test_inference_data_holds_draws_stats_and_pointwise_loglik(fits, sampler, az):
    res = fits[sampler]
    idata = res.to_inference_data()
    post = idata.posterior
    assert list(post["theta"].dims) == ["chain", "draw", "feature"]
    assert list(post["feature"].values) == res.reward.feature_names
    assert post.sizes["chain"] == res.summary["chains_used"]
    # the draws are the sampler's, chain by chain
    for c in range(post.sizes["chain"]):
        np.testing.assert_array_equal(post["theta"].values[c], res.chains[c].theta)
    assert ("alpha" in post) == (res.summary.get("alpha") is not None)
    stats = idata.sample_stats
    assert {"lp", "loglik", "accepted"} <= set(stats)
    if sampler == "hmc":
        assert {"step_size", "acceptance_rate", "n_steps", "diverging", "energy"} <= set(stats)
        assert stats["diverging"].dtype == bool and (stats["step_size"] > 0).all()
        assert ((stats["acceptance_rate"] >= 0) & (stats["acceptance_rate"] <= 1)).all()
        assert np.isfinite(az.bfmi(idata)).all()
    # one log-likelihood per demonstrated decision, summing to the sampler's log-likelihood of each draw
    ll = idata.log_likelihood["actions"]
    n_dec = int(res.pair_counts.sum())
    assert ll.shape[-1] == n_dec and ll.sizes["decision"] == n_dec
    np.testing.assert_allclose(ll.sum("decision").values, stats["loglik"].values, rtol=1e-9, atol=1e-9)
    assert (ll.values <= 0).all()
    loo = az.loo(idata)
    assert np.isfinite(loo.elpd_loo) and loo.n_data_points == n_dec
    summ = az.summary(idata, var_names=["theta"])
    assert len(summ) == len(res.reward.feature_names)


def test_netcdf_round_trip(fits, tmp_path, az):
    res = fits["hmc"]
    path = res.save_netcdf(tmp_path / "post.nc")
    back = az.from_netcdf(path)
    np.testing.assert_array_equal(back.posterior["theta"].values, res.to_inference_data().posterior["theta"].values)
    assert list(back.posterior["feature"].values) == res.reward.feature_names
    assert back.log_likelihood["actions"].sizes["decision"] == int(res.pair_counts.sum())
    with pytest.raises(FileExistsError):
        res.save_netcdf(path, force=False)


def test_missing_arviz_is_one_clear_error(fits, monkeypatch):
    import sys

    from drive_irl.irl.bayes_arviz import MissingExtraError

    monkeypatch.setitem(sys.modules, "arviz", None)  # import arviz now raises ImportError
    with pytest.raises(MissingExtraError, match=r"drive_irl\[bayes\]"):
        fits["hmc"].to_inference_data()
    with pytest.raises(MissingExtraError, match="bayes"):
        ess(np.random.default_rng(0).normal(size=(2, 100)))


def test_compare_two_priors_with_loo(fits, az):
    """What notebook 04 and docs/bayesian.md do: ``az.compare`` (PSIS-LOO) of the same data under two priors.

    The ranking is not asserted (both priors fit this small case about equally); what is checked is that the
    comparison runs on the library's InferenceData, covers both models, and that its elpd is each model's LOO."""
    mdp, demos, _ = random_setup(S=8, K=2, seed=5, n_demos=10, T=8)
    laplace = fit_bayesian(mdp, demos, prior="laplace:0,1", chains=3, samples=120, warmup=60, seed=1,
                           compute_map=False)
    idata = {"gaussian:0,1": fits["hmc"].to_inference_data(), "laplace:0,1": laplace.to_inference_data()}
    cmp = az.compare(idata)
    assert set(cmp.index) == set(idata) and "elpd_loo" in cmp.columns
    for name, d in idata.items():
        assert cmp.loc[name, "elpd_loo"] == pytest.approx(float(az.loo(d).elpd_loo), rel=1e-9)
    assert (cmp["rank"].sort_values().to_numpy() == [0, 1]).all()
