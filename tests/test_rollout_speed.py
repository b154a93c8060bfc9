"""Faster highway-env rollouts give the same trajectories (issue 21): the skipped env observation, and
episodes split over local processes."""

import numpy as np
import pandas as pd
import pytest

from drive_irl.parallel import shutdown_pools
from drive_irl.schema import get_meta
from drive_irl.sources.highway import (
    ExpertPolicy,
    collect,
    collect_chunked,
    explore_policy,
    load_scenario,
    load_style,
    make_env,
    rollout,
    world_model,
)


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))


@pytest.fixture(scope="module")
def tiny():
    return load_scenario("tiny")


def test_skipping_the_env_observation_changes_no_row(tiny):
    env = make_env(tiny)
    try:
        for seed in (3, 4):
            full = rollout(env, explore_policy, seed=seed, episode=0, style="explore", env_observation=True)
            fast = rollout(env, explore_policy, seed=seed, episode=0, style="explore")
            assert type(env.unwrapped.observation_type).__name__ == "_UnusedObservation"
            pd.testing.assert_frame_equal(pd.DataFrame(fast), pd.DataFrame(full))
            assert len(full) > 2
    finally:
        env.close()


def test_collect_in_two_processes_equals_one_loop(tiny):
    model, _ = world_model(tiny, episodes=2)
    pol = ExpertPolicy(model, load_style("cautious").weights)
    one = collect(tiny, pol, episodes=3, seed=5, style="cautious", first_episode=10)
    seen = []
    try:
        two = collect_chunked(tiny, pol, episodes=3, seed=5, style="cautious", first_episode=10, workers=2,
                              progress=seen.append)
    finally:
        shutdown_pools()  # no worker processes outlive the test
    pd.testing.assert_frame_equal(two, one)
    assert get_meta(two) == get_meta(one)
    assert sum(seen) == 3 and np.unique(two["episode"]).tolist() == [10, 11, 12]
