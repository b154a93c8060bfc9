"""Does an off-the-shelf RL agent trained on a learned reward drive like that style's expert (issue 20)?

Stable-Baselines3's DQN on highway-env, trained with (a) each demo style's *learned* reward through
:class:`drive_irl.envs.LearnedReward`, (b) highway-env's default reward; same budget, same seeds. Every trained
agent is then driven (greedy) on the same held-out seeds and scored under each style's *true* reward (return per
episode), with its collision rate, mean speed and share of time on the rightmost lane. The experts' own
demonstrations, scored the same way, give the reference row.

The learned rewards come from the project's own commands (``drive-irl collect highway`` + ``drive-irl fit
--method maxent``), run here unless ``--rewards DIR`` names an existing fit folder (``<style>.json`` per style).

DQN settings are those of highway-env's own SB3 example (``scripts/sb3_highway_dqn.py``), with a smaller
buffer for the short budget. ``--vehicles`` thins the traffic of the training scenario (the simulator dominates
run time); the rewards are still learned on the unmodified scenario.

Run (the numbers in docs/integrations.md)::

    nice .venv/bin/python bench/bench_sb3.py --vehicles 10 --timesteps 1000 --eval-episodes 4
    nice .venv/bin/python bench/bench_sb3.py --quick          # a smoke run of the whole pipeline (minutes)
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np
import pandas as pd

from drive_irl.cli import main as cli
from drive_irl.envs import LearnedReward
from drive_irl.reward import _jsonable, load_reward
from drive_irl.schema import read_table
from drive_irl.sources.highway import load_scenario, load_style, make_env

STYLES = ("speedy", "cautious", "keep-right")


def fit_rewards(out: Path, *, scenario: str, episodes: int, explore: int | None, seed: int) -> Path:
    """``drive-irl collect highway`` + ``drive-irl fit --method maxent`` into ``out``; returns the fit folder."""
    demos = out / "demos.parquet"
    if not demos.exists():
        args = ["collect", "highway", "--scenario", scenario, "--style", ",".join(STYLES), "--episodes",
                str(episodes), "--seed", str(seed), "--out", str(demos)]
        if explore:
            args += ["--explore-episodes", str(explore)]
        assert cli(args) == 0
    fit = out / "fit"
    if not (fit / "summary.json").exists():
        assert cli(["fit", "--demos", str(demos), "--group-by", "style", "--method", "maxent", "--out", str(fit)]) == 0
    return fit


def make_train_env(scenario, reward):
    """The training environment: the learned reward, or (``reward=None``) highway-env's own."""
    env = make_env(scenario)
    return env if reward is None else LearnedReward(env, reward)


def train(scenario, reward, *, timesteps: int, seed: int):
    try:
        from stable_baselines3 import DQN
    except ImportError:
        raise SystemExit("bench_sb3 needs Stable-Baselines3: install the 'rl' extra (pip install 'drive_irl[rl]')")
    from stable_baselines3.common.env_util import make_vec_env

    venv = make_vec_env(lambda: make_train_env(scenario, reward), n_envs=1, seed=seed)
    model = DQN("MlpPolicy", venv, policy_kwargs={"net_arch": [256, 256]}, learning_rate=5e-4,
                buffer_size=min(15000, timesteps), learning_starts=min(200, timesteps // 5), batch_size=32,
                gamma=0.8, train_freq=1, gradient_steps=1, target_update_interval=50,
                exploration_fraction=0.7, seed=seed, device="cpu", verbose=0)
    t0 = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    secs = time.perf_counter() - t0
    venv.close()
    return model, secs


def drive(scenario, policy, *, seeds: list[int], label: str) -> pd.DataFrame:
    """Greedy episodes of ``policy(obs) -> action`` on ``seeds``; the ego rows as a trajectory table."""
    from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
    from drive_irl.reward import Reward

    zero = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(len(DEFAULT_FEATURES)))
    env = LearnedReward(make_env(scenario), zero, keep_row=True)  # zero reward: only the recorded rows matter
    rows = []
    for ep, s in enumerate(seeds):
        obs, _ = env.reset(seed=s)
        t = 0
        while True:
            obs, _, term, trunc, info = env.step(policy(obs))
            rows.append(dict(info["ego_row"], episode=ep, vehicle="ego", t=float(t), agent=label))
            t += 1
            if term or trunc:
                rows.append(dict(info["final_row"], episode=ep, vehicle="ego", t=float(t), agent=label))
                break
    env.close()
    return pd.DataFrame(rows)


def score(df: pd.DataFrame, true: dict) -> dict:
    """Per-episode true returns by style, collision rate, mean speed, rightmost-lane share."""
    by_ep = df.groupby("episode")
    out = {"episodes": int(by_ep.ngroups), "steps": float(by_ep.size().mean()),
           "collision_rate": float(by_ep["crashed"].max().astype(float).mean()),
           "speed": float(df["speed"].mean()), "right_lane": float((df["lane"] == 0).mean())}
    for s, r in true.items():
        ret = r.score_table(df.assign(accel=df["accel"].astype(float))).groupby(df["episode"]).sum()
        out[f"return_{s}"] = float(ret.mean())
        out[f"return_{s}_se"] = float(ret.std(ddof=1) / np.sqrt(len(ret))) if len(ret) > 1 else 0.0
    return out


def table(rows: dict, styles) -> list[str]:
    head = "| agent trained on | " + " | ".join(f"true return: {s}" for s in styles) + \
        " | collisions | speed [m/s] | right lane | steps/episode | train [s] |"
    lines = [head, "|---" * (len(styles) + 6) + "|"]
    for name, r in rows.items():
        cells = [f"{r[f'return_{s}']:.1f} ± {r[f'return_{s}_se']:.1f}" for s in styles]
        train = f"{r['train_seconds']:.0f}" if r.get("train_seconds") is not None else "–"
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {r['collision_rate']:.2f} | {r['speed']:.1f} | "
                     f"{r['right_lane']:.2f} | {r['steps']:.1f} | {train} |")
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="smoke run: tiny scenario, 200 steps, 2 eval episodes")
    p.add_argument("--scenario", default="default", help="scenario the rewards are learned on and agents trained in")
    p.add_argument("--vehicles", type=int, default=None, help="training/evaluation traffic: vehicles_count override")
    p.add_argument("--rewards", type=Path, default=None, help="existing fit folder with <style>.json (skip the fit)")
    p.add_argument("--demo-episodes", type=int, default=8, help="expert episodes per style for the fit")
    p.add_argument("--timesteps", type=int, default=1000, help="DQN budget per agent and seed [env steps]")
    p.add_argument("--seeds", type=int, default=1, help="training seeds per agent")
    p.add_argument("--eval-episodes", type=int, default=4, help="greedy evaluation episodes per agent and seed")
    p.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "sb3", help="output folder")
    a = p.parse_args(argv)
    if a.quick:
        a.scenario, a.timesteps, a.eval_episodes, a.demo_episodes = "tiny", 200, 2, 2
        a.out = a.out.with_name(a.out.name + "-quick")
    if min(a.timesteps, a.seeds, a.eval_episodes, a.demo_episodes) < 1:
        p.error("--timesteps, --seeds, --eval-episodes and --demo-episodes must be >= 1")
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        p.error("Stable-Baselines3 is missing: install the 'rl' extra (pip install 'drive_irl[rl]')")
    a.out.mkdir(parents=True, exist_ok=True)
    import torch

    torch.set_num_threads(1)  # a 256x256 MLP on batches of 32: threads only contend with the simulator
    t_all = time.perf_counter()
    fit = a.rewards or fit_rewards(a.out / "rewards", scenario=a.scenario, episodes=a.demo_episodes,
                                   explore=4 if a.quick else None, seed=0)
    learned = {s: load_reward(fit / f"{s}.json") for s in STYLES}
    true = {s: load_style(s).to_reward() for s in STYLES}
    sc = load_scenario(a.scenario)
    if a.vehicles:
        sc = dataclasses.replace(sc, config=dict(sc.config, vehicles_count=a.vehicles))
    eval_seeds = [100_000 + i for i in range(a.eval_episodes)]
    rows: dict[str, dict] = {}
    # reference: the experts' own demonstrations (the fit's training episodes), scored the same way
    demos_path = (fit.parent / "demos.parquet")
    if demos_path.exists():
        demos = read_table(demos_path)
        for s in STYLES:
            d = demos[demos["style"] == s].reset_index(drop=True)
            rows[f"expert {s} (its demonstrations)"] = dict(score(d, true), train_seconds=None)
    agents = {f"learned {s}": learned[s] for s in STYLES}
    agents["highway-env default reward"] = None
    frames = []
    for name, reward in agents.items():
        per_seed, secs = [], []
        for seed in range(a.seeds):
            model, t = train(sc, reward, timesteps=a.timesteps, seed=seed)
            secs.append(t)
            df = drive(sc, lambda o, m=model: int(m.predict(o, deterministic=True)[0]), seeds=eval_seeds,
                       label=name)
            df["episode"] += seed * a.eval_episodes
            per_seed.append(df)
            print(f"{name} seed {seed}: trained {a.timesteps} steps in {t:.0f} s", flush=True)
        df = pd.concat(per_seed, ignore_index=True)
        frames.append(df)
        rows[name] = dict(score(df, true), train_seconds=float(np.sum(secs)))
    pd.concat(frames, ignore_index=True).to_parquet(a.out / "episodes.parquet")
    settings = {"scenario": a.scenario, "vehicles": a.vehicles, "timesteps": a.timesteps, "seeds": a.seeds,
                "eval_episodes": a.eval_episodes, "eval_seeds": eval_seeds, "rewards": str(fit),
                "demo_episodes": a.demo_episodes, "algorithm": "DQN (SB3, highway-env example settings)",
                "wall_seconds": time.perf_counter() - t_all}
    (a.out / "sb3.json").write_text(json.dumps(_jsonable({"settings": settings, "rows": rows}), indent=2))
    md = [f"Settings: {json.dumps(_jsonable(settings))}", ""] + table(rows, STYLES)
    (a.out / "sb3.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
