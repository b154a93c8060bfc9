"""The shared validators (drive_irl/validate.py) and the public fit functions that use them.

Each library case here failed before issue 15's fix: ``fit_maxent(l2=nan)`` ran soft value iteration on NaN until
its sweep limit (the CLI's "hang"), ``l2 < 0`` was accepted, ``iter_chunks(size=-1)`` yielded nothing (every
trip silently dropped), ``sample_traces(every=nan)`` and ``MapMatcher(sigma=nan)`` went through.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from random_mdps import random_mdp

from drive_irl.errors import DriveIRLError
from drive_irl.irl.maxent import Demonstrations, fit_maxent
from drive_irl.validate import (
    OptionError,
    OutputExistsError,
    check_output,
    check_output_dir,
    finite_float,
    int_range,
    nonneg_int,
    optional,
    positive_float,
    positive_int,
)


def test_finite_float_refuses_nan_inf_and_out_of_range_and_names_the_option():
    assert finite_float("--l2", 0) == 0.0 and isinstance(finite_float("--l2", 1), float)
    for bad in (math.nan, math.inf, -math.inf, -1e-9, "1", None, True):
        with pytest.raises(OptionError, match="--l2"):
            finite_float("--l2", bad, min=0.0)
    with pytest.raises(OptionError, match=r"--p: expected a finite number > 0.0 and < 1.0, got 1.0"):
        finite_float("--p", 1.0, min=0.0, max=1.0, min_open=True, max_open=True)
    assert positive_float("x", 1e-12) == 1e-12
    with pytest.raises(OptionError, match="> 0"):
        positive_float("x", 0.0)


def test_integer_checks():
    assert positive_int("--n", 3) == 3 and nonneg_int("--n", 0) == 0 and positive_int("--n", np.int64(2)) == 2
    assert positive_int("--n", 2.0) == 2  # an integral float is an integer
    for bad, check in ((0, positive_int), (-1, nonneg_int), (2.5, positive_int), (True, positive_int),
                       ("3", positive_int), (math.nan, positive_int)):
        with pytest.raises(OptionError, match="--n: expected an integer"):
            check("--n", bad)
    with pytest.raises(OptionError, match=r"in \[1, 4\]"):
        int_range("--n", 5, min=1, max=4)
    assert optional(positive_int, "--n", None) is None


def test_output_checks(tmp_path):
    check_output(tmp_path / "new" / "f.json", force=False)  # a new file in a new folder is fine
    (tmp_path / "f.json").write_text("x")
    with pytest.raises(OutputExistsError, match="f.json: exists; pass --force"):
        check_output(tmp_path / "f.json", force=False)
    assert isinstance(OutputExistsError("x"), FileExistsError) and isinstance(OutputExistsError("x"), DriveIRLError)
    check_output(tmp_path / "f.json", force=True)
    with pytest.raises(OptionError, match="is a folder"):
        check_output(tmp_path, force=True)
    with pytest.raises(OptionError, match="is a file, not a folder"):
        check_output(tmp_path / "f.json" / "g.json", force=True)
    check_output_dir(tmp_path / "empty", force=False)
    with pytest.raises(OutputExistsError, match="not empty"):
        check_output_dir(tmp_path, force=False)
    check_output_dir(tmp_path, force=True)
    with pytest.raises(OptionError, match="is a file"):
        check_output_dir(tmp_path / "f.json", force=True)


def _demos(mdp):
    rng = np.random.default_rng(0)
    return Demonstrations([rng.integers(0, mdp.n_states, 5) for _ in range(3)],
                          [rng.integers(0, mdp.n_actions, 5) for _ in range(3)])


@pytest.mark.parametrize("kw", [{"l2": math.nan}, {"l2": -1.0}, {"l2": math.inf}, {"max_iter": 0},
                                {"tol": math.nan}, {"horizon": 0}])
def test_fit_maxent_refuses_bad_numbers_before_any_work(kw):
    mdp = random_mdp()
    with pytest.raises(OptionError, match=next(iter(kw))):
        fit_maxent(mdp, _demos(mdp), **kw)


@pytest.mark.parametrize("kw", [{"weight_decay": math.nan}, {"lr": 0.0}, {"n_iter": 0}, {"hidden": (0,)}])
def test_fit_deep_maxent_refuses_bad_numbers(kw):
    from drive_irl.irl.deep import fit_deep_maxent

    mdp = random_mdp()
    with pytest.raises(OptionError, match=next(iter(kw))):
        fit_deep_maxent(mdp, _demos(mdp), **kw)


@pytest.mark.parametrize("kw", [{"target_accept": 1.0}, {"target_accept": math.nan}, {"trajectory_length": -2.0},
                                {"samples": -3}])
def test_fit_bayesian_refuses_bad_numbers(kw):
    from drive_irl.irl.bayesian import BayesianError, fit_bayesian

    mdp = random_mdp()
    with pytest.raises(BayesianError, match=next(iter(kw))):
        fit_bayesian(mdp, _demos(mdp), **kw)


@pytest.mark.parametrize("kw", [{"l2": math.nan}, {"l2": -1.0}, {"max_iter": 0}, {"batch_size": 0}])
def test_fit_routes_refuses_bad_numbers(kw):
    from drive_irl.irl.routes import RouteFitError, fit_routes
    from tests.test_routes import dag

    with pytest.raises(RouteFitError, match=next(iter(kw))):
        fit_routes(dag(), None, **kw)


def test_fit_table_refuses_bad_discount_and_l2():
    from drive_irl.fitting import fit_table
    from tests.test_reward_format import table

    for kw in ({"discount": 1.0}, {"discount": math.nan}, {"l2": -1.0}):
        with pytest.raises(OptionError, match=next(iter(kw))):
            fit_table(table(), **kw)


def test_chunks_refuse_non_positive_sizes():
    import pandas as pd

    from drive_irl.route_table import iter_chunks

    df = pd.DataFrame({"id": list("abc")})
    assert [len(c) for _, c in iter_chunks(df, 2)] == [2, 1]
    for bad in (0, -1):
        with pytest.raises(OptionError, match="chunk size"):
            list(iter_chunks(df, bad))


def test_traces_and_matcher_refuse_nan_options():
    from drive_irl.sources.traces import MapMatcher, TraceError, sample_traces
    from tests.test_reward_format import table

    for kw in ({"every": math.nan}, {"every": 0.0}, {"every": 1.0, "noise": math.nan}, {"every": 1.0, "noise": -1}):
        with pytest.raises(TraceError, match="every|noise"):
            sample_traces(table(), **kw)
    for kw in ({"sigma": math.nan}, {"sigma": -5.0}, {"max_candidates": 0}, {"max_dropped": math.inf}):
        with pytest.raises(TraceError, match=next(iter(kw))):
            MapMatcher("never-read.net.xml", **kw)  # refused before the network is read


def test_dask_client_refuses_zero_workers():
    from drive_irl.parallel import dask_client

    with pytest.raises(OptionError, match="workers"):
        dask_client(workers=0)


def test_run_sumo_checks_times_before_starting():
    from drive_irl.sources.sumo import SumoError, run_sumo

    with pytest.raises(OptionError, match="end"):
        run_sumo("never-read.sumocfg", end=-5)
    with pytest.raises(SumoError, match="after begin"):
        run_sumo("never-read.sumocfg", begin=50, end=10)


def test_schema_rejects_inf_accel_and_negative_gap():
    from drive_irl.schema import TrajectoryError, validate
    from tests.test_reward_format import table

    df = table()
    df.loc[0, "accel"] = np.inf
    with pytest.raises(TrajectoryError, match="'accel' row 0"):
        validate(df)
    df = table()
    df.loc[3, "gap"] = -1.0
    with pytest.raises(TrajectoryError, match="'gap' row 3.*>= 0"):
        validate(df)
