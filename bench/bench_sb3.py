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

The run is split into *cells* -- one (agent, training seed) each, plus one cell that drives the three
experts (the soft-optimal planners of the true rewards, on the scenario's world model) on the evaluation seeds
in the evaluation traffic. Each finished cell is written at once (``<out>/cells-<settings>/``, atomically), the
table is rebuilt from the cells present after every cell (marked partial while some are missing), and a rerun
with the same settings skips the finished cells: a run cut off still yields a table, and rerunning resumes it.
Cells are ordered seed-major (every agent's seed 0 before any seed 1) and can run on ``--workers`` processes.
Each cell records wall *and* CPU seconds (``time.process_time``), since wall time on a shared machine says
little.

Run (the numbers in docs/integrations.md)::

    nice .venv/bin/python bench/bench_sb3.py --rewards bench/results/sb3/rewards/fit --vehicles 10 \
        --timesteps 5000 --seeds 2 --eval-episodes 8 --workers 2
    nice .venv/bin/python bench/bench_sb3.py --quick          # a smoke run of the whole pipeline (minutes)
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import multiprocessing as mp
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np
import pandas as pd

from drive_irl.cli import main as cli
from drive_irl.envs import LearnedReward
from drive_irl.reward import load_reward
from drive_irl.serialize import jsonable as _jsonable
from drive_irl.schema import atomic_write, read_table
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
    """DQN with highway-env's example settings; returns ``(model, wall seconds, CPU seconds)``."""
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
    t0, c0 = time.perf_counter(), time.process_time()
    model.learn(total_timesteps=timesteps)
    secs, cpu = time.perf_counter() - t0, time.process_time() - c0
    venv.close()
    return model, secs, cpu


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
    """Per-episode true returns by style (mean and standard error), collision rate, speed, rightmost-lane share."""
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
    head = "| agent | " + " | ".join(f"true return: {s}" for s in styles) + \
        " | collisions | speed [m/s] | right lane | steps/episode | episodes | train CPU [s] |"
    lines = [head, "|---" * (len(styles) + 7) + "|"]
    for name, r in rows.items():
        cells = [f"{r[f'return_{s}']:.1f} ± {r[f'return_{s}_se']:.1f}" for s in styles]
        train = f"{r['train_cpu_seconds']:.0f}" if r.get("train_cpu_seconds") is not None else "–"
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {r['collision_rate']:.2f} | {r['speed']:.1f} | "
                     f"{r['right_lane']:.2f} | {r['steps']:.1f} | {r['episodes']} | {train} |")
    return lines


def seed_table(per_seed: dict, styles) -> list[str]:
    """One row per (agent, training seed): the seed-to-seed spread the pooled standard errors do not show."""
    lines = ["| agent | seed | " + " | ".join(f"true return: {s}" for s in styles) + " | collisions |",
             "|---" * (len(styles) + 3) + "|"]
    for (name, seed), r in per_seed.items():
        lines.append(f"| {name} | {seed} | " + " | ".join(f"{r[f'return_{s}']:.1f}" for s in styles)
                     + f" | {r['collision_rate']:.2f} |")
    return lines


def slug(name: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in name).strip("-")


@dataclasses.dataclass(frozen=True)
class Cell:
    """One unit of work: train + drive one agent for one seed, or drive the experts (``seed=None``)."""

    name: str
    seed: int | None

    @property
    def stem(self) -> str:
        return slug(self.name) if self.seed is None else f"{slug(self.name)}-seed{self.seed}"


def run_cell(job: tuple) -> str:
    """Run one cell and write ``<stem>.parquet`` (its greedy episodes) and ``<stem>.json`` (its timings)."""
    cell, cfg = job
    import torch

    torch.set_num_threads(1)  # a 256x256 MLP on batches of 32: threads only contend with the simulator
    sc = cfg["scenario"]
    eval_seeds = cfg["eval_seeds"]
    meta: dict = {"name": cell.name, "seed": cell.seed}
    t0, c0 = time.perf_counter(), time.process_time()
    if cell.seed is None:  # the experts, planning with the true rewards on the scenario's world model
        from drive_irl.sources.highway import ExpertPolicy, collect, world_model

        styles = [load_style(s) for s in STYLES]
        model, _ = world_model(cfg["model_scenario"], refine_styles=styles)
        frames = []
        for st in styles:
            d = collect(sc, ExpertPolicy(model, st.weights), episodes=len(eval_seeds), seed=eval_seeds[0],
                        style=st.name)
            frames.append(pd.DataFrame(d).assign(agent=f"expert {st.name}"))
        df = pd.concat(frames, ignore_index=True)
        df["t"] = df["t"].astype(float)
    else:
        reward = None if cell.name == DEFAULT_AGENT else load_reward(cfg["rewards"] / f"{cell.name.split()[-1]}.json")
        model, secs, cpu = train(sc, reward, timesteps=cfg["timesteps"], seed=cell.seed)
        meta.update(train_seconds=secs, train_cpu_seconds=cpu, train_steps_per_cpu_second=cfg["timesteps"] / cpu)
        df = drive(sc, lambda o, m=model: int(m.predict(o, deterministic=True)[0]), seeds=eval_seeds, label=cell.name)
    meta.update(wall_seconds=time.perf_counter() - t0, cpu_seconds=time.process_time() - c0)
    keep = ["agent", "episode", "vehicle", "t", "speed", "accel", "lane", "lanes", "gap", "crashed", "action"]
    df = df[[c for c in keep if c in df.columns]].copy()
    df["action"] = df["action"].astype("string")
    atomic_write(cfg["cells"] / f"{cell.stem}.parquet", lambda tmp: df.to_parquet(tmp, engine="pyarrow"))
    atomic_write(cfg["cells"] / f"{cell.stem}.json", lambda tmp: Path(tmp).write_text(json.dumps(meta, indent=2)))
    return cell.stem


DEFAULT_AGENT = "highway-env default reward"


def report(cfg: dict, cells: list[Cell], settings: dict, *, reference: dict) -> list[str]:
    """Rebuild the tables from the cells written so far (marked partial while some are missing)."""
    true = {s: load_style(s).to_reward() for s in STYLES}
    done = [c for c in cells if (cfg["cells"] / f"{c.stem}.json").exists()]
    rows: dict[str, dict] = {}
    per_seed: dict = {}
    frames = []
    groups: dict[str, list[Cell]] = {}
    for c in done:
        groups.setdefault(c.name, []).append(c)
    for name, cs in groups.items():
        parts = []
        cpu = 0.0
        for c in cs:
            df = pd.read_parquet(cfg["cells"] / f"{c.stem}.parquet")
            meta = json.loads((cfg["cells"] / f"{c.stem}.json").read_text())
            cpu += meta.get("train_cpu_seconds", 0.0)
            if c.seed is None:
                for agent, d in df.groupby("agent", sort=False):
                    rows[f"{agent} (planner, eval traffic)"] = dict(score(d, true), train_cpu_seconds=None)
                    frames.append(d)
                continue
            per_seed[(name, c.seed)] = score(df, true)
            df["episode"] += c.seed * len(cfg["eval_seeds"])
            parts.append(df)
        if parts:
            df = pd.concat(parts, ignore_index=True)
            frames.append(df)
            rows[f"{name} ({len(parts)} seed{'s' * (len(parts) > 1)})"] = dict(score(df, true),
                                                                             train_cpu_seconds=cpu)
    rows.update(reference)
    missing = [c.stem for c in cells if c not in done]
    out = cfg["out"]
    if frames:
        all_df = pd.concat(frames, ignore_index=True)
        atomic_write(out / "episodes.parquet", lambda tmp: all_df.to_parquet(tmp))
    result = {"settings": settings, "complete": not missing, "missing_cells": missing, "rows": rows,
              "per_seed": {f"{n} seed {s}": r for (n, s), r in per_seed.items()}}
    atomic_write(out / "sb3.json", lambda tmp: Path(tmp).write_text(json.dumps(_jsonable(result), indent=2)))
    status = "complete" if not missing else f"PARTIAL: {len(missing)} of {len(cells)} cells missing: {missing}"
    md = [f"Settings: {json.dumps(_jsonable(settings))}", "", f"Status: {status}", ""] + table(rows, STYLES) \
        + ["", "Per training seed (mean over the evaluation episodes):", ""] + seed_table(per_seed, STYLES)
    atomic_write(out / "sb3.md", lambda tmp: Path(tmp).write_text("\n".join(md) + "\n"))
    return md


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="smoke run: tiny scenario, 200 steps, 2 eval episodes")
    p.add_argument("--smoke", action="store_true",
                   help="make bench-quick's run: --quick with 32 DQN steps and 1 evaluation episode, in a temporary "
                        "folder; writes only bench/results/quick/sb3.json")
    p.add_argument("--scenario", default="default", help="scenario the rewards are learned on and agents trained in")
    p.add_argument("--vehicles", type=int, default=None, help="training/evaluation traffic: vehicles_count override")
    p.add_argument("--rewards", type=Path, default=None, help="existing fit folder with <style>.json (skip the fit)")
    p.add_argument("--demo-episodes", type=int, default=8, help="expert episodes per style for the fit")
    p.add_argument("--timesteps", type=int, default=1000, help="DQN budget per agent and seed [env steps]")
    p.add_argument("--seeds", type=int, default=1, help="training seeds per agent")
    p.add_argument("--eval-episodes", type=int, default=4, help="greedy evaluation episodes per agent and seed")
    p.add_argument("--workers", type=int, default=1, help="cells run on this many processes at once")
    p.add_argument("--out", type=Path, default=ROOT / "bench" / "results" / "sb3", help="output folder")
    a = p.parse_args(argv)
    smoke_tmp = None
    if a.smoke:  # --quick's pipeline, smaller, in a temporary folder with a fresh world-model cache
        import os
        import tempfile

        smoke_tmp = Path(tempfile.mkdtemp(prefix="sb3_smoke_"))
        os.environ["DRIVE_IRL_CACHE"] = str(smoke_tmp / "cache")
        a.quick, a.out = True, smoke_tmp / "sb3"
    if a.quick:
        a.scenario, a.timesteps, a.eval_episodes, a.demo_episodes = "tiny", 200, 2, 2
        a.out = a.out.with_name(a.out.name + "-quick")
    if a.smoke:
        a.timesteps, a.eval_episodes = 32, 1
    if min(a.timesteps, a.seeds, a.eval_episodes, a.demo_episodes, a.workers) < 1:
        p.error("--timesteps, --seeds, --eval-episodes, --demo-episodes and --workers must be >= 1")
    if a.vehicles is not None and a.vehicles < 1:
        p.error(f"--vehicles must be >= 1, got {a.vehicles}")
    if a.rewards is not None:
        missing = [s for s in STYLES if not (a.rewards / f"{s}.json").is_file()]
        if missing:
            p.error(f"--rewards {a.rewards}: no reward file for style(s) {missing} (expected <style>.json)")
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        p.error("Stable-Baselines3 is missing: install the 'rl' extra (pip install 'drive_irl[rl]')")
    a.out.mkdir(parents=True, exist_ok=True)
    t_all, c_all = time.perf_counter(), time.process_time()
    fit = a.rewards or fit_rewards(a.out / "rewards", scenario=a.scenario, episodes=a.demo_episodes,
                                   explore=4 if a.quick else None, seed=0)
    model_sc = load_scenario(a.scenario)
    sc = model_sc
    if a.vehicles:
        sc = dataclasses.replace(sc, config=dict(sc.config, vehicles_count=a.vehicles))
    eval_seeds = [100_000 + i for i in range(a.eval_episodes)]
    reward_hash = hashlib.sha256(b"".join((fit / f"{s}.json").read_bytes() for s in STYLES)).hexdigest()[:10]
    settings = {"scenario": a.scenario, "vehicles": a.vehicles, "timesteps": a.timesteps, "seeds": a.seeds,
                "eval_episodes": a.eval_episodes, "eval_seeds": eval_seeds, "rewards": str(fit),
                "rewards_sha256": reward_hash, "algorithm": "DQN (SB3, highway-env example settings)"}
    # cells of different settings never mix: the folder name carries everything a cell's result depends on
    key = f"{a.scenario}-v{a.vehicles or 'all'}-t{a.timesteps}-e{a.eval_episodes}-r{reward_hash}"
    cfg = {"scenario": sc, "model_scenario": model_sc, "eval_seeds": eval_seeds, "timesteps": a.timesteps,
           "rewards": fit, "cells": a.out / f"cells-{key}", "out": a.out}
    agents = [f"learned {s}" for s in STYLES] + [DEFAULT_AGENT]
    cells = [Cell("experts", None)] + [Cell(n, seed) for seed in range(a.seeds) for n in agents]
    todo = [c for c in cells if not (cfg["cells"] / f"{c.stem}.json").exists()]
    print(f"{len(cells) - len(todo)} of {len(cells)} cells already done in {cfg['cells']}; running {len(todo)}",
          flush=True)
    # reference: the experts' own demonstrations (the fit's training episodes, unthinned traffic)
    reference: dict[str, dict] = {}
    demos_path = fit.parent / "demos.parquet"
    if demos_path.exists():
        demos = read_table(demos_path)
        true = {s: load_style(s).to_reward() for s in STYLES}
        for s in STYLES:
            d = demos[demos["style"] == s].reset_index(drop=True)
            reference[f"expert {s} (its demonstrations, training traffic)"] = dict(score(d, true),
                                                                                   train_cpu_seconds=None)
    jobs = [(c, cfg) for c in todo]
    if a.workers == 1 or len(jobs) <= 1:
        for j in jobs:
            print(f"done: {run_cell(j)}", flush=True)
            report(cfg, cells, settings, reference=reference)
    else:
        # spawn: fresh interpreters (no forked torch/highway-env state); one cell per child
        with mp.get_context("spawn").Pool(a.workers, maxtasksperchild=1) as pool:
            for stem in pool.imap_unordered(run_cell, jobs):
                print(f"done: {stem}", flush=True)
                report(cfg, cells, settings, reference=reference)
    settings["last_run"] = {"wall_seconds": time.perf_counter() - t_all, "main_cpu_seconds": time.process_time() - c_all,
                            "cells_run": len(todo)}
    md = report(cfg, cells, settings, reference=reference)
    print("\n".join(md))
    if smoke_tmp is not None:
        import resource
        import shutil

        sys.path.insert(0, str(ROOT / "bench"))
        from quick import write_quick

        ch = resource.getrusage(resource.RUSAGE_CHILDREN)
        write_quick("sb3", {"wall_s": time.perf_counter() - t_all,
                            "cpu_s": time.process_time() - c_all + ch.ru_utime + ch.ru_stime},
                    settings={"scenario": a.scenario, "timesteps": a.timesteps, "eval_episodes": a.eval_episodes,
                              "demo_episodes": a.demo_episodes})
        shutil.rmtree(smoke_tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
