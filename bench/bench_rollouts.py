"""highway-env rollout throughput: ego steps per second, today's loop against the faster one, 1 and 2 workers.

Three ways to collect the same episodes (an expert of the ``cautious`` style on a world model of the scenario):

* ``baseline``: :func:`drive_irl.sources.highway.collect` with ``env_observation=True`` -- highway-env computes
  its own observation every step, as before issue 21 (drive_irl never reads it);
* ``fast-1``: the default loop (the unused observation skipped), one process;
* ``fast-2``: the same on 2 local processes (:func:`drive_irl.parallel.collect_chunked`, ``workers=2``; pool
  start-up included).

All three must give the same table (checked). Rounds are interleaved (baseline, fast-1, fast-2, repeat) and the
best of each is reported. A per-step breakdown (one process, this loop's own calls timed with perf_counter) shows
where a step's time goes: the simulator (``env.step``), drive_irl's row read-out (``observe``) and the expert's
planner (discretisation + sampling an action).

Run: ``nice python bench/bench_rollouts.py [--scenario default] [--episodes 6] [--repeats 2] [--quick]``; writes
bench/results/rollouts.{json,md}, or only bench/results/quick/rollouts.json with ``--quick``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))


def breakdown(sc, pol, *, seeds: list[int]) -> dict:
    """Seconds per step in env.step / observe / policy, with and without the env's observation."""
    from drive_irl.sources.highway import _skip_env_observation, make_env, observe

    out = {}
    for label, skip in (("with_env_observation", False), ("without", True)):
        env = make_env(sc)
        t_step = t_obs = t_pol = 0.0
        n = 0
        for seed in seeds:
            env.reset(seed=seed)
            if skip:
                _skip_env_observation(env)
            rng = np.random.default_rng(seed)
            for _ in range(1000):
                t0 = time.perf_counter()
                row = observe(env)
                t1 = time.perf_counter()
                a = pol(row, rng)
                t2 = time.perf_counter()
                _, _, term, trunc, _ = env.step(a)
                t3 = time.perf_counter()
                t_obs, t_pol, t_step = t_obs + t1 - t0, t_pol + t2 - t1, t_step + t3 - t2
                n += 1
                if term or trunc:
                    break
        env.close()
        tot = t_step + t_obs + t_pol
        out[label] = {"steps": n, "ms_per_step": 1e3 * tot / n, "env_step_ms": 1e3 * t_step / n,
                      "observe_ms": 1e3 * t_obs / n, "policy_ms": 1e3 * t_pol / n,
                      "policy_share": t_pol / tot, "observe_share": t_obs / tot}
    return out


def profile_step(sc, pol, *, seeds: list[int], top: int = 8) -> list[dict]:
    """cProfile of the rollout loop (env observation skipped): where a step's time goes, by function."""
    import cProfile
    import pstats

    from drive_irl.sources.highway import _skip_env_observation, make_env, observe

    env = make_env(sc)
    prof = cProfile.Profile()
    for seed in seeds:
        env.reset(seed=seed)
        _skip_env_observation(env)
        rng = np.random.default_rng(seed)
        prof.enable()
        for _ in range(1000):
            _, _, term, trunc, _ = env.step(pol(observe(env), rng))
            if term or trunc:
                break
        prof.disable()
    env.close()
    st = pstats.Stats(prof)
    total = sum(v[3] for k, v in st.stats.items() if k[2] == "step" and k[0].endswith("abstract.py"))
    rows = []
    for (f, line, name), (_, _, tt, ct, _) in sorted(st.stats.items(), key=lambda kv: -kv[1][3]):
        if "highway_env" in f or "drive_irl" in f:
            rows.append({"function": f"{f.split('site-packages/')[-1]}:{line}({name})", "cumulative_s": ct,
                         "share_of_env_step": ct / total if total else float("nan")})
        if len(rows) >= top:
            break
    for r in rows:
        print(f"{100 * r['share_of_env_step']:6.1f} %  {r['function']}", flush=True)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="default", help="highway scenario (default: default, 30 vehicles)")
    ap.add_argument("--episodes", type=int, default=6, help="episodes per measured run")
    ap.add_argument("--repeats", type=int, default=2, help="interleaved rounds; the best of each is reported")
    ap.add_argument("--quick", action="store_true", help="tiny scenario, 4 episodes, 1 round")
    ap.add_argument("--profile", action="store_true",
                    help="only profile the loop (cProfile; shares of env.step by function) and exit")
    args = ap.parse_args()
    if args.quick:
        args.scenario, args.episodes, args.repeats = "tiny", 4, 1
    os.environ.setdefault("DRIVE_IRL_CACHE", str(Path(tempfile.gettempdir()) / "drive_irl_bench_cache"))
    from drive_irl.sources.highway import (
        ExpertPolicy,
        collect,
        collect_chunked,
        load_scenario,
        load_style,
        world_model,
    )

    sc = load_scenario(args.scenario)
    model, _ = world_model(sc, episodes=2)  # the planner's cost does not depend on the model's quality
    pol = ExpertPolicy(model, load_style("cautious").weights)
    if args.profile:
        rows = profile_step(sc, pol, seeds=[101, 102], top=12)
        (ROOT / "bench" / "results" / f"rollouts_profile_{args.scenario}.json").write_text(json.dumps(rows, indent=2))
        return
    kw = dict(episodes=args.episodes, seed=7, style="cautious")
    # the 2-process pool is shared by every later call (as in `drive-irl collect --workers 2`): its start-up (a fork
    # server importing highway-env and pandas, then 2 forks) is measured once here, apart from the rounds
    from drive_irl.parallel import run_calls_in_processes

    t = time.perf_counter()
    run_calls_in_processes(os.getpid, [{}, {}], workers=2, preload=["drive_irl.sources.highway", "highway_env"])
    pool_startup = time.perf_counter() - t
    print(f"2-worker pool start-up: {pool_startup:.2f} s", flush=True)
    runs = {"baseline": [], "fast-1": [], "fast-2": []}
    cpu = {"baseline": [], "fast-1": []}
    tables = {}
    for _ in range(args.repeats):
        for label in runs:
            c = time.process_time()
            t = time.perf_counter()
            if label == "baseline":
                from drive_irl.sources import highway

                # today's loop: the env's own observation computed on every step
                orig = highway.rollout
                highway.rollout = lambda *a, **k: orig(*a, **k, env_observation=True)
                try:
                    df = collect(sc, pol, **kw)
                finally:
                    highway.rollout = orig
            elif label == "fast-1":
                df = collect(sc, pol, **kw)
            else:
                df = collect_chunked(sc, pol, workers=2, **kw)
            runs[label].append(time.perf_counter() - t)
            if label in cpu:  # the 2-worker CPU time is spent in the workers, not measured here
                cpu[label].append(time.process_time() - c)
            tables[label] = df
            print(f"{label}: {len(df)} rows in {runs[label][-1]:.1f} s", flush=True)
    steps = int(tables["baseline"]["action"].notna().sum())
    same = all(tables[k].equals(tables["baseline"]) for k in ("fast-1", "fast-2"))
    best = {k: min(v) for k, v in runs.items()}
    res = {"scenario": args.scenario, "episodes": args.episodes, "ego_steps": steps, "repeats": args.repeats,
           "identical_tables": same, "seconds": runs, "cpu_seconds": cpu, "pool_startup_s": pool_startup,
           "steps_per_s": {k: steps / v for k, v in best.items()},
           "speedup_vs_baseline": {k: best["baseline"] / v for k, v in best.items()},
           "two_workers_vs_one": best["fast-1"] / best["fast-2"],
           "breakdown": breakdown(sc, pol, seeds=[101, 102] if args.quick else [101, 102, 103]),
           "cpus": os.cpu_count(), "load_avg": os.getloadavg()}
    b = res["breakdown"]
    lines = [f"`bench/bench_rollouts.py --scenario {args.scenario} --episodes {args.episodes} --repeats "
             f"{args.repeats}`: {steps} ego steps per run, {os.cpu_count()} CPUs, load average "
             f"{res['load_avg'][0]:.1f} at the end; identical tables: {'yes' if same else 'NO'}; 2-worker pool "
             f"start-up {pool_startup:.2f} s (once per process, not in the rows below).", "",
             "| loop | workers | best wall [s] | CPU [s] | ego steps / s | vs baseline |", "|---|---|---|---|---|---|"]
    for k, w in (("baseline", 1), ("fast-1", 1), ("fast-2", 2)):
        c = f"{min(cpu[k]):.1f}" if k in cpu else "(in workers)"
        lines.append(f"| {k} | {w} | {best[k]:.1f} | {c} | {res['steps_per_s'][k]:.1f} | "
                     f"{res['speedup_vs_baseline'][k]:.2f}x |")
    lines += ["", f"2 workers vs 1: {res['two_workers_vs_one']:.2f}x steps per second (fast-2 against fast-1)."]
    lines += ["", "| per step (1 process) | total [ms] | env.step [ms] | observe [ms] | expert policy [ms] | "
              "policy share |", "|---|---|---|---|---|---|"]
    for k, v in b.items():
        lines.append(f"| {k.replace('_', ' ')} | {v['ms_per_step']:.1f} | {v['env_step_ms']:.1f} | "
                     f"{v['observe_ms']:.2f} | {v['policy_ms']:.2f} | {100 * v['policy_share']:.1f} % |")
    md = "\n".join(lines) + "\n"
    print(md)
    if args.quick:
        from quick import write_quick

        write_quick("rollouts", {**{f"steps_per_s.{k}": v for k, v in res["steps_per_s"].items()},
                                 "two_workers_vs_one": res["two_workers_vs_one"], "pool_startup_s": pool_startup,
                                 "ms_per_step.without_env_observation": b["without"]["ms_per_step"],
                                 "identical_tables": float(same)},
                    lower_is_better={"steps_per_s.baseline": False, "steps_per_s.fast-1": False,
                                     "steps_per_s.fast-2": False, "two_workers_vs_one": False,
                                     "identical_tables": False})
        return
    out = ROOT / "bench" / "results"
    (out / "rollouts.json").write_text(json.dumps(res, indent=2))
    (out / "rollouts.md").write_text(md)


if __name__ == "__main__":
    main()
