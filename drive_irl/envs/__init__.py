"""Integrations with reinforcement-learning tooling (gymnasium wrappers); see :mod:`.learned_reward`."""

from drive_irl.envs.learned_reward import (
    EnvWrapperError,
    LearnedReward,
    RewardScorer,
    env_factory,
    make_learned_env,
)

__all__ = ["EnvWrapperError", "LearnedReward", "RewardScorer", "env_factory", "make_learned_env"]
