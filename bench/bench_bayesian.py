"""Benchmark: effective samples per second of PolicyWalk and of the gradient samplers on the same posterior.

Two posteriors, both with linear rewards and alpha fixed at the demonstrator's value:

* a random 1000-state MDP (4 actions, 3 successors per pair, 6 Gaussian state features), 60 Boltzmann
  demonstrations of 20 steps;
* the driving MDP of highway-env scenario ``tiny`` (``drive_irl.sources.highway.world_model``: transitions
  estimated from exploratory highway-env runs), 60 Boltzmann demonstrations of 20 steps sampled on that MDP
  for the ``cautious`` style's weights (skipped with a message if highway-env cannot run).

Every sampler runs 2 chains from the same prior draws; time counts warm-up and sampling (not the MAP polish).
ESS is the smallest bulk ESS over the weights (rank-normalised, split chains). The ratio is gradient sampler
ESS/s over PolicyWalk ESS/s, measured in this one run on this machine.

``--nuts`` adds ``fit_bayesian(sampler="nuts")`` (nutpie's NUTS, https://github.com/pymc-devs/nutpie, on the same
log posterior as HMC; :mod:`drive_irl.irl.bayes_nuts`), same chains, draws, warm-up and seed as HMC (warm-up = its
tuning); it needs nutpie (the ``bayes`` extra). ``--samplers hmc`` with ``--nuts`` runs only HMC and NUTS, the
ratios then being NUTS over HMC. Every row has wall *and* CPU seconds (``time.process_time`` of this process,
nutpie's sampler thread included) and ESS per each, since wall time on a shared machine says little.
``--states N`` sizes the random MDP (default 1000).

The HMC vs NUTS comparison in docs/bayesian.md and docs/integrations.md::

    nice .venv/bin/python bench/bench_bayesian.py --part samplers --nuts --samplers hmc --states 50 --scale 0.5

    nice .venv/bin/python bench/bench_bayesian.py [--quick] [--part samplers|parallel|all] [--nuts] [--samplers LIST] [--states N] [--skip-driving]

Parallel chains (``--part parallel``, issue 21): the random-1000 posterior, HMC, 2 chains, run with
``workers=1`` (one after the other) and ``workers=2`` (two processes), interleaved and repeated; wall seconds
(pool start-up included), the speed-up, whether the draws are identical, and the worst ESS per second.

Writes bench/results/bench_bayesian.{json,md} (samplers), bench/results/bayes_parallel.{json,md} (parallel), or
only bench/results/quick/bayesian.json with ``--quick``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bayes_common import ROOT, boltzmann, machine, optimal, random_mdp, rollouts, write_result

from drive_irl.irl.bayesian import fit_bayesian


def run_case(name: str, mdp, demos, theta_true, *, alpha: float, pw_samples: int, hmc_samples: int,
             mala_samples: int, nuts: bool = False, samplers: tuple[str, ...] = ("policywalk", "hmc", "mala")) -> dict:
    out = {"case": name, "n_states": mdp.n_states, "n_features": mdp.n_features,
           "n_decisions": int(sum(len(a) for a in demos.actions)), "samplers": {}}
    configs = [("policywalk", dict(sampler="policywalk", samples=pw_samples, warmup=pw_samples // 3)),
               ("hmc", dict(sampler="hmc", samples=hmc_samples, warmup=hmc_samples // 2, n_leapfrog=8)),
               ("mala", dict(sampler="mala", samples=mala_samples, warmup=mala_samples // 2)),
               # fit_bayesian(sampler="nuts"): nutpie on the same posterior, chains, draws, warm-up and seed as HMC
               ("nuts (nutpie)", dict(sampler="nuts", samples=hmc_samples, warmup=hmc_samples // 2))]
    configs = [c for c in configs if c[0].split()[0] in samplers or (nuts and c[0].startswith("nuts"))]
    means = {}
    for label, kw in configs:
        c0 = time.process_time()
        res = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=2, alpha=alpha, seed=11, compute_map=False,
                           **kw)
        cpu = time.process_time() - c0  # this process's CPU (nutpie's thread included): fair on a loaded machine
        s = res.summary
        secs = s["seconds"]
        ess = s["min_ess"] or 0.0
        means[label] = res.reward.weights
        info = s["chain_info"]
        out["samplers"][label] = {
            "draws_per_chain": kw["samples"], "warmup": kw["warmup"], "seconds": secs, "cpu_seconds": cpu,
            "min_ess": ess, "ess_per_second": ess / secs, "ess_per_cpu_second": ess / cpu,
            "divergent": int(sum(c.get("divergent", 0) for c in info)),
            "mean_tree_size": float(np.mean([c["mean_tree_size"] for c in info])) if label.startswith("nuts") else None,
            "mdp_solves": s["mdp_solves"], "linear_solves": s["evaluations"],
            "ess_per_1000_solves": 1000 * ess / max(s["mdp_solves"], 1), "max_rhat": s["max_rhat"],
            "accept_rate": [c["accept_rate"] for c in s["chain_info"]], "excluded": s["excluded"],
            "delta": s["chain_info"][0].get("delta"), "step_size": s["chain_info"][0].get("step_size"),
            "mean": res.reward.weights.tolist(),
            "sd": [s["weights"][n]["sd"] for n in mdp.feature_names]}
        print(name, label, {k: v for k, v in out["samplers"][label].items() if k not in ("mean", "sd")}, flush=True)
    # ratios against the first sampler run (PolicyWalk in the full bench, HMC with --samplers hmc --nuts)
    base_label = next(iter(out["samplers"]))
    pw = out["samplers"][base_label]
    out["baseline"] = base_label
    for label in [k for k in out["samplers"] if k != base_label]:
        g = out["samplers"][label]
        g["ratio_ess_per_second_vs_baseline"] = g["ess_per_second"] / pw["ess_per_second"] if pw["ess_per_second"] else None
        g["ratio_ess_per_cpu_second_vs_baseline"] = (g["ess_per_cpu_second"] / pw["ess_per_cpu_second"]
                                                     if pw["ess_per_cpu_second"] else None)
        # same posterior? difference of means in units of the baseline's posterior sd
        g["max_mean_diff_in_sd"] = float(np.max(np.abs(np.array(g["mean"]) - np.array(pw["mean"])) / np.array(pw["sd"])))
    out["theta_true"] = list(map(float, theta_true))
    return out


def driving_case(args) -> tuple:
    from drive_irl.sources.highway import load_scenario, load_style, world_model

    sc = load_scenario("tiny")
    model, _ = world_model(sc, discount=0.9)
    style = load_style("cautious")
    w = np.array([style.weights.get(n, 0.0) for n in model.feature_names])
    mdp = model.mdp
    _, _, Q = optimal(mdp, mdp.reward(w))
    demos = rollouts(mdp, boltzmann(Q, 1.0), n=args.demos, T=args.steps, seed=3)
    return mdp, demos, w


def parallel_case(samples: int, repeats: int, demos: int, steps: int, warmup: int | None = None,
                  n_states: int = 1000) -> dict:
    """Wall time of 2 HMC chains serially and in 2 processes, interleaved; identical draws checked."""
    mdp = random_mdp(n_states, n_features=6, seed=5)
    rng = np.random.default_rng(5)
    theta = rng.normal(size=6)
    _, _, Q = optimal(mdp, mdp.reward(theta))
    dem = rollouts(mdp, boltzmann(Q, 2.0), n=demos, T=steps, seed=6)
    warmup = samples // 2 if warmup is None else warmup
    kw = dict(prior="gaussian:0,1", chains=2, alpha=2.0, seed=11, compute_map=False, sampler="hmc",
              samples=samples, warmup=warmup, n_leapfrog=8)
    walls: dict[int, list[float]] = {1: [], 2: []}
    res = {}
    for _ in range(repeats):
        for w in (1, 2):
            t = time.perf_counter()
            res[w] = fit_bayesian(mdp, dem, workers=w, **kw)
            walls[w].append(time.perf_counter() - t)
            print(f"workers={w}: {walls[w][-1]:.1f} s wall", flush=True)
    s1, s2 = min(walls[1]), min(walls[2])
    ess = res[2].summary["min_ess"] or 0.0
    same = bool(res[1].samples.equals(res[2].samples))
    info1, info2 = res[1].summary["chain_info"], res[2].summary["chain_info"]
    # pool overhead: the 2-process wall time beyond its slower chain (start-up, pickling, result transfer)
    overhead = s2 - max(c["seconds"] for c in info2)
    r = {"case": f"random-{n_states} hmc", "draws_per_chain": samples, "warmup": warmup, "repeats": repeats,
         "serial_wall_s": walls[1], "parallel_wall_s": walls[2], "speedup": s1 / s2, "identical_draws": same,
         "min_ess": ess, "ess_per_s_serial": ess / s1, "ess_per_s_parallel": ess / s2,
         "chain_seconds": [c["seconds"] for c in info2],
         "chain_cpu_seconds_serial": [c.get("cpu_seconds") for c in info1],
         "chain_cpu_seconds_parallel": [c.get("cpu_seconds") for c in info2],
         "pool_overhead_s": overhead, "load_average": os.getloadavg()[0]}
    cpu1, cpu2 = sum(r["chain_cpu_seconds_serial"]), sum(r["chain_cpu_seconds_parallel"])
    print(f"parallel chains: {r['speedup']:.2f}x wall (1 process {s1:.1f} s, 2 processes {s2:.1f} s; chains' CPU "
          f"{cpu1:.1f} s vs {cpu2:.1f} s; pool overhead {overhead:.2f} s), identical draws: {'yes' if same else 'NO'}, "
          f"load {r['load_average']:.1f}", flush=True)
    return r


def pool_startup(repeats: int, trees: dict[str, Path] | None = None) -> dict:
    """Seconds from creating a 2-process pool to both workers answering, in a fresh interpreter each time.

    forkserver with the sampler module preloaded (what ``fit_bayesian`` uses) against spawn (each worker imports
    the sampler module itself); the task is a function of the sampler module, so both import the same code.
    """
    import subprocess

    code = ("import time, concurrent.futures as cf, multiprocessing as mp\n"
            "from drive_irl.irl import bayes_samplers as bs\n"
            "method = {m!r}\n"
            "t = time.perf_counter()\n"
            "ctx = mp.get_context(method)\n"
            "if method == 'forkserver': ctx.set_forkserver_preload([bs.__name__])\n"
            "with cf.ProcessPoolExecutor(max_workers=2, mp_context=ctx, initializer=bs._worker_init, initargs=(None,)) as p:\n"
            "    list(p.map(bs._worker_init, [None, None]))\n"
            "    t1 = time.perf_counter() - t\n"
            "    t = time.perf_counter(); list(p.map(bs._worker_init, [None, None])); t2 = time.perf_counter() - t\n"
            "print(t1, t2)\n")
    out: dict[str, dict[str, list[float]]] = {}
    trees = trees or {"this tree": ROOT}
    for _ in range(repeats):
        for label, tree in trees.items():
            env = dict(os.environ, PYTHONPATH=str(tree))
            for m in ("forkserver", "spawn"):
                t1, t2 = map(float, subprocess.run([sys.executable, "-c", code.format(m=m)], capture_output=True,
                                                    text=True, check=True, env=env, cwd=tree).stdout.split())
                d = out.setdefault(m if len(trees) == 1 else f"{m}, {label}", {"first_answer_s": [], "next_task_s": []})
                d["first_answer_s"].append(t1)
                d["next_task_s"].append(t2)
    for m, d in out.items():
        print(f"pool start-up ({m}): {min(d['first_answer_s']):.2f} s to the first answers of 2 workers, "
              f"{1e3 * min(d['next_task_s']):.1f} ms per later round trip", flush=True)
    return out


def parallel_md(r: dict, m: dict) -> str:
    return ("# Bayesian IRL: 2 chains one after the other vs in 2 processes\n\n"
            f"`bench/bench_bayesian.py --part parallel` on {m['machine']} ({m['date']}, git {m['git']}), "
            f"{r['case']}, {r['draws_per_chain']} draws + {r['warmup']} warm-up per chain, best of {r['repeats']} "
            "interleaved runs (wall time includes the process pool's start-up).\n\n"
            "| workers | wall [s] (each run) | speed-up | identical draws | worst bulk ESS | worst ESS / s |\n"
            "|---|---|---|---|---|---|\n"
            f"| 1 | {', '.join(f'{x:.1f}' for x in r['serial_wall_s'])} | 1.00x | - | {r['min_ess']:.1f} | "
            f"{r['ess_per_s_serial']:.2f} |\n"
            f"| 2 | {', '.join(f'{x:.1f}' for x in r['parallel_wall_s'])} | {r['speedup']:.2f}x | "
            f"{'yes' if r['identical_draws'] else 'NO'} | {r['min_ess']:.1f} | {r['ess_per_s_parallel']:.2f} |\n")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true",
                    help="the parallel part on 200 states with 10 draws per chain, one round (about 14 CPU s, 6 of "
                         "them importing ArviZ); writes only bench/results/quick/bayesian.json")
    ap.add_argument("--demos", type=int, default=60)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--skip-driving", action="store_true")
    ap.add_argument("--scale", type=float, default=1.0, help="multiply every chain length (0.1 = --quick)")
    ap.add_argument("--nuts", action="store_true", help="also nutpie's NUTS on the same posteriors (needs nutpie)")
    ap.add_argument("--states", type=int, default=1000, help="states of the random MDP (default 1000)")
    ap.add_argument("--samplers", default="policywalk,hmc,mala",
                    help="comma-separated samplers of the samplers part (policywalk, hmc, mala; --nuts adds nuts); "
                         "ratios are against the first")
    ap.add_argument("--part", choices=["samplers", "parallel", "startup", "all"], default="all",
                    help="samplers: ESS/s of PolicyWalk, HMC, MALA; parallel: 2 chains serial vs 2 processes; "
                         "startup: a 2-worker pool's start-up, forkserver vs spawn")
    ap.add_argument("--repeats", type=int, default=2, help="parallel part: interleaved repetitions")
    ap.add_argument("--baseline-tree", type=Path, metavar="DIR",
                    help="startup part: also time the pool of another checkout (e.g. `git archive` of an older "
                         "commit), interleaved with this one")
    args = ap.parse_args()
    samplers = tuple(x.strip() for x in args.samplers.split(",") if x.strip())
    bad = sorted(set(samplers) - {"policywalk", "hmc", "mala", "nuts"})
    if bad or not samplers:
        ap.error(f"--samplers: unknown sampler(s) {bad}; expected some of policywalk, hmc, mala, nuts")
    if args.nuts or "nuts" in samplers:
        from drive_irl.irl.bayes_nuts import require_nutpie

        require_nutpie()  # nutpie missing: say so before minutes of sampling
    if args.quick:
        from quick import write_quick

        # the parallel part (random MDP, HMC, 2 chains, workers 1 then 2) on 200 states instead of 1000, 10 draws
        # after 20 warm-up iterations per chain (fewer and the step size is not adapted: most transitions
        # diverge): about 2 CPU s per chain, so the pool's start-up weighs more than in the full run
        samples, warmup, states = 10, 20, 200
        r = parallel_case(samples, 1, args.demos, args.steps, warmup=warmup, n_states=states)
        print(parallel_md(r, machine()))
        iters = 2 * (samples + warmup)  # HMC iterations of both chains
        write_quick("bayesian", {"serial_wall_s": min(r["serial_wall_s"]), "parallel_wall_s": min(r["parallel_wall_s"]),
                                 "chain_cpu_ms_per_iteration": 1e3 * sum(r["chain_cpu_seconds_serial"]) / iters,
                                 "speedup": r["speedup"], "identical_draws": float(r["identical_draws"])},
                    lower_is_better={"speedup": False, "identical_draws": False},
                    settings={"states": states, "draws_per_chain": samples, "warmup": warmup, "chains": 2})
        return
    if args.part == "startup":
        trees = {"this tree": ROOT, "baseline": args.baseline_tree.resolve()} if args.baseline_tree else None
        r = pool_startup(args.repeats, trees)
        m = machine()
        write_result("bayes_pool_startup", dict(r, machine=m), "".join(
            f"pool start-up ({k}): {min(d['first_answer_s']):.2f} s to the first answers of 2 workers, "
            f"{1e3 * min(d['next_task_s']):.1f} ms per later round trip\n" for k, d in r.items()))
        return
    if args.part in ("parallel", "all"):
        r = parallel_case(int(200 * args.scale), args.repeats, args.demos, args.steps)
        m = machine()
        write_result("bayes_parallel", dict(r, machine=m), parallel_md(r, m))
        print(parallel_md(r, m))
        if args.part == "parallel":
            return
    f = args.scale
    cases = []
    t0 = time.time()
    mdp = random_mdp(args.states, n_features=6, seed=5)
    rng = np.random.default_rng(5)
    theta = rng.normal(size=6)
    _, _, Q = optimal(mdp, mdp.reward(theta))
    demos = rollouts(mdp, boltzmann(Q, 2.0), n=args.demos, T=args.steps, seed=6)
    cases.append(run_case(f"random-{args.states}", mdp, demos, theta, alpha=2.0, pw_samples=int(1200 * f),
                          hmc_samples=int(200 * f), mala_samples=int(800 * f), nuts=args.nuts,
                          samplers=samplers))
    driving_note = ""
    if not args.skip_driving:
        try:
            dmdp, ddemos, w = driving_case(args)
            cases.append(run_case("driving-tiny", dmdp, ddemos, w, alpha=1.0, pw_samples=int(4000 * f),
                                  hmc_samples=int(200 * f), mala_samples=int(800 * f), nuts=args.nuts,
                                  samplers=samplers))
        except Exception as exc:  # highway-env missing or failing: say so, do not hide the random-MDP result
            driving_note = f"driving MDP skipped: {type(exc).__name__}: {exc}"
            print(driving_note)
    lines = ["| posterior | sampler | draws/chain | seconds | CPU seconds | min bulk ESS | ESS/s | ESS per CPU s "
             "| MDP solves | ESS per 1000 solves | divergent | max R-hat | ratio ESS/s (per CPU s) vs first "
             "| mean differs from the first's by (sd) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        for label, s in c["samplers"].items():
            ratio, rcpu = s.get("ratio_ess_per_second_vs_baseline"), s.get("ratio_ess_per_cpu_second_vs_baseline")
            rtxt = "" if ratio is None else f"{ratio:.2f}x ({rcpu:.2f}x)"
            lines.append(f"| {c['case']} (S={c['n_states']}, K={c['n_features']}) | {label} | {s['draws_per_chain']} | "
                         f"{s['seconds']:.1f} | {s['cpu_seconds']:.1f} | {s['min_ess']:.1f} | {s['ess_per_second']:.2f} | "
                         f"{s['ess_per_cpu_second']:.2f} | {s['mdp_solves']} | "
                         f"{s['ess_per_1000_solves']:.1f} | {s['divergent']} | {s['max_rhat']:.3f} | {rtxt} | "
                         f"{format(s['max_mean_diff_in_sd'], '.2f') if 'max_mean_diff_in_sd' in s else ''} |")
    out = {"cases": cases, "driving_note": driving_note, "wall_seconds": time.time() - t0, "machine": machine(),
           "quick": args.quick}
    md = ("# Bayesian IRL samplers: effective samples per second\n\n"
          f"`bench/bench_bayesian.py{' --quick' if args.quick else f' --scale {args.scale}'}"
          f"{' --nuts' if args.nuts else ''}{f' --states {args.states}' if args.states != 1000 else ''}"
          f"{f' --samplers {args.samplers}' if args.samplers != 'policywalk,hmc,mala' else ''}"
          f"{' --skip-driving' if args.skip_driving else ''}` on {out['machine']['machine']} "
          f"({out['machine']['date']}, git {out['machine']['git']}); 2 chains each, times include warm-up.\n\n"
          + "\n".join(lines) + ("\n\n" + driving_note if driving_note else "") + "\n")
    write_result("bench_bayesian" + ("_nuts" if args.nuts else ""), out, md)
    print(md)


if __name__ == "__main__":
    main()
