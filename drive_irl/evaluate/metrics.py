"""Closed-loop driving with one reward, and its driving metrics: what ``drive-irl drive`` reports.

One function, :func:`closed_loop`, plans with a reward exactly as the library's transfer evaluation plans its
``learned`` driver (:func:`drive_irl.evaluate.transfer.evaluate_transfer`): the soft-optimal
:class:`~drive_irl.sources.highway.ExpertPolicy` of the reward on the scenario's world model, estimated from
exploratory runs and refined with episodes driven by that reward (``learned_model="refined"``), on the traffic
seeds ``seed .. seed + episodes - 1``; episodes are driven and scored by the same functions
(:func:`~drive_irl.evaluate.driving.drive`, :func:`~drive_irl.evaluate.driving.episode_metrics`,
:func:`~drive_irl.evaluate.driving.episode_returns`), so the numbers equal that evaluation's for the same seeds.

Deep driving rewards (a network over driving features, :mod:`drive_irl.export`) and tabular rewards of the
driving MDP are planned the same way with their reward table ``r[s, a]`` on the world model (which is then not
refined: refinement drives linear styles); the transfer evaluation has no such driver to compare with.

Metrics (means over episodes):

* ``mean_speed`` [m/s]: mean ego speed over an episode's rows;
* ``collision_rate``: share of episodes with a collision (or a failure);
* ``lane_change_rate`` [changes per minute]: new lane index on a road with the same number of lanes;
* ``mean_time_headway`` [s]: mean over rows of ``min(gap / speed, 4)``, 4 s without a leader (the ``headway``
  feature times 4);
* ``learned_return`` / ``true_return``: discounted return ``sum_t gamma^t w . phi_t`` under the reward driven /
  the true reward (when known), a crash being absorbing (see :func:`~drive_irl.evaluate.driving.episode_returns`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.evaluate.driving import SEED_BASE, TablePolicy, reward_table, table_features
from drive_irl.features.driving import HEADWAY_CLIP, step_features
from drive_irl.reward import Reward

__all__ = ["ClosedLoop", "closed_loop", "summarise", "reward_table", "TablePolicy", "SEED_BASE"]



@dataclass
class ClosedLoop:
    """What :func:`closed_loop` returns.

    Attributes
    ----------
    table : DataFrame
        The driven trajectory table (``drive_irl.schema``, plus column ``driver``).
    episodes : DataFrame
        One row per episode: seed, failed, crashed, mean_speed [m/s], lane_change_rate [1/min], steps,
        mean_time_headway [s], learned_return, true_return (NaN without a true reward).
    metrics : dict
        Means over episodes (see the module docstring) plus ``episodes`` and ``failed`` counts.
    settings : dict
        Scenario, seeds, world model, discount: what it takes to repeat the run.
    """

    table: pd.DataFrame
    episodes: pd.DataFrame
    metrics: dict[str, Any]
    settings: dict[str, Any] = field(default_factory=dict)


def summarise(per_episode: pd.DataFrame) -> dict[str, Any]:
    """Means over episodes of :attr:`ClosedLoop.episodes` (NaNs skipped; collision rate counts failures)."""
    def mean(c: str) -> float:
        x = per_episode[c].to_numpy(dtype=float) if c in per_episode else np.array([])
        x = x[~np.isnan(x)]
        return float(x.mean()) if len(x) else float("nan")

    return {
        "episodes": int(len(per_episode)),
        "failed": int(per_episode["failed"].sum()),
        "collision_rate": float(per_episode["crashed"].mean()) if len(per_episode) else float("nan"),
        "mean_speed": mean("mean_speed"),
        "lane_change_rate": mean("lane_change_rate"),
        "mean_time_headway": mean("mean_time_headway"),
        "learned_return": mean("learned_return"),
        "true_return": mean("true_return"),
    }


def closed_loop(
    reward: Reward,
    scenario: Any,
    *,
    episodes: int,
    seed: int = SEED_BASE,
    explore_episodes: int | None = None,
    refine_episodes: int = 8,
    learned_model: str = "refined",
    discount: float | None = None,
    true_weights: Mapping[str, float] | None = None,
    name: str = "reward",
    progress: Callable[[int], None] | None = None,
) -> ClosedLoop:
    """Drive a reward in a highway-env scenario and measure how it drives.

    Parameters
    ----------
    reward : Reward
        ``kind="driving"`` over features the driving MDP computes: linear (planned as the transfer evaluation's
        ``learned`` driver) or deep (network over driving features); or ``kind="tabular"`` of the scenario's
        driving MDP. A deep reward's world model is refined with its own episodes like a linear one's
        (:class:`~drive_irl.evaluate.transfer.NetworkDriver`); tabular rewards use the exploration-only one.
    scenario : str, path or Scenario
    episodes : int
        Seeded episodes (traffic seeds ``seed + i``).
    explore_episodes, refine_episodes, learned_model
        The world model, as in :func:`~drive_irl.evaluate.transfer.evaluate_transfer`.
    discount : float, optional
        Planning and return discount (default: the reward's ``mdp.discount``, else 0.9).
    true_weights : mapping, optional
        The true reward, for ``true_return``.

    Raises
    ------
    drive_irl.evaluate.transfer.TransferError
        A reward whose features the scenario does not compute, or a tabular reward of other states.
    DriveIRLError
        ``episodes < 1``, an unknown ``learned_model``.
    """
    from drive_irl.evaluate.driving import (
        check_reward_features,
        drive,
        episode_metrics,
        episode_returns,
        learned_driver,
    )
    from drive_irl.sources.highway import ExpertPolicy, Scenario, load_scenario, world_model

    if episodes < 1:
        raise DriveIRLError(f"episodes must be >= 1, got {episodes}")
    if learned_model not in ("refined", "explore"):
        raise DriveIRLError(f"learned_model must be 'refined' or 'explore', got {learned_model!r}")
    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    if discount is None:
        discount = float((reward.mdp or {}).get("discount", 0.9))
    E = explore_episodes or sc.explore_episodes
    linear = reward.kind == "driving" and not reward.network
    w = None
    if linear:
        features = tuple(reward.feature_names)
        check_reward_features(reward, features, name=name, scenario=sc.name)
        w = reward.weight_dict()
    else:
        features = table_features(reward, sc, name)
        if not reward.network:  # a tabular reward of the scenario's own states: no weights to refine with
            learned_model = "explore"
    refine = [learned_driver(reward, name)] if learned_model == "refined" else []
    model, _ = world_model(sc, episodes=E, refine_styles=refine, refine_episodes=refine_episodes,
                           features=features, discount=discount, progress=progress)
    if linear:
        policy = ExpertPolicy(model, w)
    else:
        r_sa = reward_table(reward, model)
        policy = TablePolicy(model, r_sa)
    seeds = [seed + i for i in range(episodes)]
    table, records = drive(sc, policy, seeds=seeds, style=name, driver="learned", progress=progress)
    dt = 1.0 / float(sc.config.get("policy_frequency", 1))
    per = episode_metrics(table, records, dt=dt)
    fails = [r["episode"] for r in records if r["status"] == "failed"]
    if len(table):
        thw = step_features(table, ["headway"])["headway"].to_numpy() * HEADWAY_CLIP
        per["mean_time_headway"] = pd.Series(thw, index=table.index).groupby(table["episode"]).mean().reindex(per.index)
    else:
        per["mean_time_headway"] = np.nan
    if linear:
        per["learned_return"] = episode_returns(table, w, discount=discount, failed=fails).reindex(per.index)
    else:
        crash = float(r_sa[model.disc.crashed, 0])
        per["learned_return"] = _row_returns(table, reward.score_table(table).to_numpy(float), crash, discount,
                                             fails).reindex(per.index)
    per["true_return"] = (episode_returns(table, dict(true_weights), discount=discount, failed=fails).reindex(per.index)
                          if true_weights else np.nan)
    settings = {"scenario": sc.name, "episodes": episodes, "seeds": [seeds[0], seeds[-1]], "explore_episodes": E,
                "refine_episodes": refine_episodes, "learned_model": learned_model, "discount": discount,
                "features": list(features), "world_model": model.describe(),
                "true_weights": dict(true_weights) if true_weights else None}
    return ClosedLoop(table, per, summarise(per), settings)


def _row_returns(table: pd.DataFrame, r: np.ndarray, crash_reward: float, discount: float, failed) -> pd.Series:
    """Discounted return per episode from per-row rewards (see :func:`~drive_irl.evaluate.driving.discounted_returns`)."""
    from drive_irl.evaluate.driving import discounted_returns

    return discounted_returns(table, r, crash_reward, discount=discount, failed=failed)
