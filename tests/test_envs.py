"""drive_irl.envs: the learned reward as a gymnasium reward (linear and deep), vector envs, a short SB3 run."""

import math

import gymnasium as gym
import numpy as np
import pytest

from drive_irl.envs import EnvWrapperError, LearnedReward, env_factory, make_learned_env
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.reward import FeatureSpec, Reward, load_reward
from drive_irl.schema import ACTIONS
from drive_irl.sources.highway import collect, load_scenario, make_env

# a fixed meta-action sequence that changes lanes, speeds up and slows down (indices into ACTIONS)
PLAN = [3, 3, 0, 1, 4, 2, 3, 1, 0, 4]


def linear() -> Reward:
    return Reward("driving", feature_specs(DEFAULT_FEATURES), np.array([3.0, 0.5, 0.3, -6.0, -0.2, -0.4]))


def deep(tmp_path) -> Reward:
    import torch

    from drive_irl.export import save_deep_reward
    from drive_irl.irl.deep import RewardNet

    torch.manual_seed(0)
    net = RewardNet(6, (8,), mean=np.full(6, 0.5), scale=np.full(6, 0.3))
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6),
               network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [8],
                        "inputs": list(DEFAULT_FEATURES)})
    save_deep_reward(r, net, tmp_path / "deep.json", fmt="state_dict")
    return load_reward(tmp_path / "deep.json")


def run_episode(env: LearnedReward, seed: int):
    """Drive PLAN from ``seed``; per step (learned reward, info)."""
    env.reset(seed=seed)
    out = []
    for k in range(50):
        _, r, term, trunc, info = env.step(PLAN[k % len(PLAN)])
        out.append((r, info))
        if term or trunc:
            return out
    raise AssertionError("episode did not end")


@pytest.mark.parametrize("kind", ["linear", "deep"])
def test_reward_is_score_state_of_the_ego_row_at_every_step(kind, tmp_path):
    reward = linear() if kind == "linear" else deep(tmp_path)
    env = make_learned_env("tiny", reward, keep_row=True)
    steps = run_episode(env, seed=3)
    assert len(steps) >= 3
    for k, (r, info) in enumerate(steps):
        row = info["ego_row"]
        assert row["action"] == ACTIONS[PLAN[k % len(PLAN)]]
        expected = reward.score_state(row)
        if k == len(steps) - 1:  # the final step is also paid the end state's reward (no action)
            expected += reward.score_state(info["final_row"])
            assert info["final_row"]["action"] is None
        assert r == pytest.approx(expected, rel=1e-12, abs=1e-12)
        assert info["learned_reward"] == r
    # rewards vary along the episode: the wrapper does not return a constant
    assert np.ptp([r for r, _ in steps]) > 1e-3


def test_episode_return_equals_the_recordings_score_table(tmp_path):
    """The same seed and actions recorded by sources.highway.collect score to the same return."""
    sc = load_scenario("tiny")
    for reward in (linear(), deep(tmp_path)):
        env = make_learned_env(sc, reward)
        for seed in (4,):
            ret = sum(r for r, _ in run_episode(env, seed))
            df = collect(sc, lambda row, rng: PLAN[int(row["t"]) % len(PLAN)], episodes=1, seed=seed)
            assert ret == pytest.approx(reward.score_table(df).sum(), rel=1e-9)


def test_env_reward_is_kept_in_info():
    sc = load_scenario("tiny")
    wrapped, plain = make_learned_env(sc, linear()), make_env(sc)
    steps = run_episode(wrapped, seed=5)
    plain.reset(seed=5)
    for k, (r, info) in enumerate(steps):
        _, env_r, *_ = plain.step(PLAN[k % len(PLAN)])
        assert info["env_reward"] == pytest.approx(float(env_r))
    # the learned reward is not highway-env's
    assert not np.allclose([r for r, _ in steps], [i["env_reward"] for _, i in steps])


def test_vector_env_steps_each_copy_with_the_learned_reward():
    reward = linear()
    venv = gym.vector.SyncVectorEnv([env_factory("tiny", reward, keep_row=True) for _ in range(2)])
    try:
        venv.reset(seed=[1, 2])
        for _ in range(4):
            _, r, term, trunc, info = venv.step(np.array([1, 3]))
            assert r.shape == (2,)
            for i in range(2):
                if info["_learned_reward"][i]:
                    assert r[i] == pytest.approx(info["learned_reward"][i])
                    if not (term[i] or trunc[i]):
                        row = {k: info["ego_row"][k][i] for k in info["ego_row"]}
                        assert r[i] == pytest.approx(reward.score_state(row))
    finally:
        venv.close()


def test_bad_rewards_and_environments_are_refused():
    route = Reward("route", [FeatureSpec("length", "m")], np.array([1.0]))
    with pytest.raises(EnvWrapperError, match="route"):
        make_learned_env("tiny", route)
    with pytest.raises(EnvWrapperError, match="not a highway-env"):
        LearnedReward(gym.make("CartPole-v1"), linear())
    env = make_learned_env("tiny", linear())
    with pytest.raises(gym.error.ResetNeeded):
        env.step(1)


@pytest.mark.slow  # about 14 s idle (SB3 import and training); the wrapper's own tests above stay fast
def test_a_few_hundred_sb3_steps_run_through_the_wrapper():
    sb3 = pytest.importorskip("stable_baselines3", reason="the 'rl' extra (stable-baselines3) is not installed")
    from stable_baselines3.common.env_util import make_vec_env

    reward = linear()
    venv = make_vec_env(env_factory("tiny", reward), n_envs=2, seed=0)
    model = sb3.DQN("MlpPolicy", venv, learning_starts=50, buffer_size=1000, train_freq=4, batch_size=16,
                    policy_kwargs={"net_arch": [16]}, seed=0, device="cpu")
    model.learn(total_timesteps=300)
    assert model.num_timesteps >= 300
    # the replay buffer holds the learned rewards, not highway-env's (which lie in [0, 1])
    rewards = model.replay_buffer.rewards[: model.replay_buffer.size()].ravel()
    assert rewards.size >= 100 and np.all(np.isfinite(rewards))
    assert rewards.max() > 1.0 or rewards.min() < 0.0
    venv.close()
    assert math.isfinite(float(rewards.mean()))
