"""A learned driving reward as a gymnasium reward: :class:`LearnedReward` wraps a highway-env environment.

The wrapper replaces the environment's reward by the learned one, computed from the *same* per-step features
the library learns from (:func:`drive_irl.features.driving.step_features`) on the *same* ego row that a
recording would hold (:func:`drive_irl.sources.highway.observe`). The step that takes action ``a_t`` in state
``s_t`` is paid the reward of the trajectory-table row ``t``: the ego's state before the step, the meta-action
``a_t`` and the acceleration over the step ``(v_{t+1} - v_t) / dt`` -- exactly ``Reward.score_state`` of that
row. The last step of an episode (terminated *or* truncated) is also paid the reward of the final row, the
state the episode ends in, with no action; that is where a recording puts a collision. The return of an
episode therefore equals ``reward.score_table(table).sum()`` of its recording.

This mirrors imitation's reward wrappers (``imitation.rewards.reward_wrapper``), with the reward read from a
drive_irl reward file (units, features, provenance) rather than a pickled network.

The environment's own reward stays in ``info["env_reward"]``; ``info["learned_reward"]`` repeats the learned
one. Works inside gymnasium's vector environments (``gymnasium.vector.SyncVectorEnv`` /
``AsyncVectorEnv``) and Stable-Baselines3's ``DummyVecEnv``, since each copy wraps its own environment.

Example
-------
>>> from drive_irl import load_reward
>>> from drive_irl.envs import LearnedReward, make_learned_env
>>> env = make_learned_env("default", load_reward("runs/demo/rewards/speedy.json"))  # doctest: +SKIP
>>> obs, info = env.reset(seed=0)  # doctest: +SKIP
>>> obs, r, terminated, truncated, info = env.step(1)  # r: learned reward; info["env_reward"]: highway-env's
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.reward import Reward, load_reward

__all__ = ["EnvWrapperError", "LearnedReward", "RewardScorer", "env_factory", "make_learned_env"]

#: Row keys that ``Reward.score_state`` needs (see :meth:`drive_irl.reward.Reward.score_state`).
_STATE_KEYS = ("speed", "lane", "lanes", "gap", "crashed", "accel")


class EnvWrapperError(DriveIRLError):
    """The wrapped environment is not a highway-env environment, or the reward cannot score driving states."""


class RewardScorer:
    """Scores one ego row like :meth:`Reward.score_state`, with a deep reward's network loaded once.

    ``Reward.score_state`` reads a deep reward's network file on every call (fine for a table, one read per
    table); an RL loop scores one row per step, so the network is loaded once here. Linear and deep ``driving``
    rewards go through :func:`~drive_irl.features.driving.step_features` exactly as ``score_table`` does; other
    rewards (tabular rewards over the driving MDP's states) are delegated to ``score_state`` itself.

    Parameters
    ----------
    reward : Reward
        A reward that can score a driving state: ``kind="driving"`` (linear or deep), or ``kind="tabular"``
        with a driving discretisation or a network over driving features.
    """

    def __init__(self, reward: Reward):
        from drive_irl.export import load_network_module, network_inputs
        from drive_irl.features.driving import DRIVING_FEATURES

        self.reward = reward
        self._module = None
        self._names: list[str] | None = None
        deep_driving = reward.is_deep and all(n in DRIVING_FEATURES for n in network_inputs(reward))
        if reward.kind == "driving" and not reward.is_deep:
            self._names = reward.feature_names
        elif deep_driving and reward.kind in ("driving", "tabular"):
            self._names = network_inputs(reward)
            self._module = load_network_module(reward)
        elif reward.kind == "route" or not (reward.kind == "tabular" and (reward.mdp or {}).get("type") == "driving"):
            raise EnvWrapperError(f"LearnedReward: a {reward.kind!r} reward cannot score a driving state "
                                  "(expected a 'driving' reward, or a 'tabular' one learned on the driving MDP)")

    def __call__(self, row: dict[str, Any]) -> float:
        """Reward of one ego row (a dict with :data:`_STATE_KEYS` and ``action``)."""
        if self._names is None:
            return self.reward.score_state(row)
        from drive_irl.features.driving import step_features

        # the same one-row frame score_state builds, so that the features are those of a recording
        df = pd.DataFrame([{"episode": 0, "vehicle": "ego", "t": 0.0, **row}])
        for c in ("gap", "accel", "lane", "lanes"):
            df[c] = pd.to_numeric(df[c], errors="coerce").astype(float)
        df["crashed"] = df["crashed"].astype(bool)
        phi = step_features(df, self._names).to_numpy(dtype=float)
        if self._module is not None:
            return float(self._module.values(phi)[0])
        return float(phi[0] @ self.reward.weights)


class LearnedReward(gym.Wrapper):
    """Replace a highway-env environment's reward with a learned drive_irl reward.

    Parameters
    ----------
    env : gymnasium.Env
        A highway-env environment (``env.unwrapped`` has ``vehicle`` and ``road``) with a discrete
        meta-action space (``DiscreteMetaAction``, the default of ``highway-v0`` / ``highway-fast-v0``).
    reward : Reward or path
        A reward object or a reward JSON file (:func:`drive_irl.load_reward`).

    Notes
    -----
    ``step`` returns the learned reward of the step (see the module docstring); ``info["env_reward"]`` holds
    highway-env's reward, ``info["learned_reward"]`` the learned one, ``info["ego_row"]`` the scored row.
    Per step the reward is in the reward file's units (reward per decision step).

    Raises
    ------
    EnvWrapperError
        If ``env`` is not a highway-env environment or the reward cannot score a driving state.
    """

    def __init__(self, env: gym.Env, reward: Reward | str, *, keep_row: bool = False):
        super().__init__(env)
        if not isinstance(reward, Reward):
            reward = load_reward(reward)
        u = env.unwrapped
        if not (hasattr(u, "road") and hasattr(u, "action_type") and hasattr(u, "config")):
            raise EnvWrapperError(f"LearnedReward: {type(u).__name__} is not a highway-env environment "
                                  "(no road / action_type / config)")
        self.reward = reward
        self.scorer = RewardScorer(reward)
        self.keep_row = keep_row
        self._row: dict[str, Any] | None = None

    # highway-env knows its actions by name; the features know them by the same names (drive_irl.schema.ACTIONS)
    def _action_name(self, action: Any) -> str | None:
        actions = getattr(self.env.unwrapped.action_type, "actions", None)
        if actions is None:
            return None
        return str(actions[int(np.asarray(action).item())])

    def _observe(self) -> dict[str, Any]:
        from drive_irl.sources.highway import observe

        row = observe(self.env)
        return {k: row[k] for k in _STATE_KEYS if k != "accel"}

    @property
    def dt(self) -> float:
        """Decision period [s]: 1 / policy_frequency."""
        return 1.0 / float(self.env.unwrapped.config.get("policy_frequency", 1))

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        obs, info = self.env.reset(seed=seed, options=options)
        self._row = self._observe()
        return obs, info

    def step(self, action: Any):
        if self._row is None:
            raise gym.error.ResetNeeded("LearnedReward: call reset() before step()")
        before = self._row
        name = self._action_name(action)
        obs, env_reward, terminated, truncated, info = self.env.step(action)
        after = self._observe()
        accel = (after["speed"] - before["speed"]) / self.dt
        row = dict(before, accel=accel, action=name)
        r = self.scorer(row)
        info = dict(info)
        if terminated or truncated:
            # the final row of a recording: the end state, no action, no acceleration measured after it
            final = dict(after, accel=math.nan, action=None)
            r += self.scorer(final)
            if self.keep_row:
                info["final_row"] = final
            self._row = None
        else:
            self._row = after
        info["env_reward"] = float(env_reward)
        info["learned_reward"] = float(r)
        if self.keep_row:
            info["ego_row"] = row
        return obs, float(r), terminated, truncated, info


def make_learned_env(scenario: Any, reward: Reward | str, **wrapper_kwargs: Any) -> LearnedReward:
    """A scenario's highway-env environment (:func:`drive_irl.sources.highway.make_env`) with a learned reward.

    ``scenario`` is a scenario name, a TOML path or a :class:`~drive_irl.sources.highway.Scenario`. Use it as
    the environment factory of a vector environment::

        gymnasium.vector.SyncVectorEnv([lambda: make_learned_env("default", r) for _ in range(4)])
    """
    from drive_irl.sources.highway import Scenario, load_scenario, make_env

    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    return LearnedReward(make_env(sc), reward, **wrapper_kwargs)


def env_factory(scenario: Any, reward: Reward | str, **wrapper_kwargs: Any) -> Callable[[], LearnedReward]:
    """A zero-argument factory of :func:`make_learned_env` (for vector environments)."""
    return lambda: make_learned_env(scenario, reward, **wrapper_kwargs)

