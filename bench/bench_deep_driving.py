"""Deep MaxEnt on the highway-env driving MDP against linear MaxEnt: held-out likelihood and closed-loop driving.

Input: a ``make demo`` run (default ``runs/demo``): ``demos.parquet`` (expert episodes per style plus the
exploration rows the dynamics come from) and ``heldout.parquet`` (10 new episodes per style). Per style:

* linear MaxEnt (``drive-irl fit``'s default, L2 1e-3) and deep MaxEnt (MLP 32-32 over the six state-action
  driving features, L-BFGS, at most 200 iterations) for each L2 of ``--l2``, all on the same driving MDP (the
  transitions from the exploration rows);
* **held-out log-likelihood** per decision of the held-out episodes under each reward's soft-optimal policy
  on that MDP (higher is better), with the true reward's as the reference;
* **closed loop**: the true reward, the linear reward and the deep reward with the best held-out likelihood
  drive ``--episodes`` seeded highway-env episodes of the scenario, every one planned (soft-optimal policy) on
  the experts' own world model (exploration refined with the true styles' episodes, the demo's model) and on
  the same traffic seeds: collision rate, mean speed [m/s], lane changes per minute, mean discounted true
  return.

    nice .venv/bin/python bench/bench_deep_driving.py [--run runs/demo] [--episodes 20]   # about 10 minutes
    nice .venv/bin/python bench/bench_deep_driving.py --quick   # its own tiny demo run; about a minute

Writes bench/results/deep_driving.{json,md}. ``--quick`` makes its own run first (``run_demo`` on the ``tiny``
scenario: styles speedy and cautious, 6 training and 3 held-out episodes each, in a temporary folder and a fresh
temporary cache), fits deep MaxEnt (MLP 16-16, at most 50 iterations) at L2 0.01, drives 3 closed-loop episodes
per driver, and writes only bench/results/quick/deep_driving.json.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from drive_irl.evaluate.metrics import SEED_BASE
from drive_irl.evaluate.transfer import drive, episode_metrics, episode_returns, network_policy
from drive_irl.export import save_deep_reward
from drive_irl.fitting import fit_table
from drive_irl.mdp.driving import to_demonstrations
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.reward import load_reward
from drive_irl.schema import atomic_write, get_meta, read_table
from drive_irl.sources.highway import ExpertPolicy, Style, load_scenario, world_model

RESULTS = Path(__file__).parent / "results"


def heldout_loglik(mdp, r_sa: np.ndarray, demos) -> float:
    """Mean log-probability of the demonstrated actions under the soft-optimal policy of ``r_sa``."""
    logpi = np.log(np.clip(soft_value_iteration(mdp, r_sa).pi, 1e-300, None))
    tot, n = 0.0, 0
    for s, a in zip(demos.states, demos.actions):
        ok = a >= 0
        tot += float(logpi[s[ok], a[ok]].sum())
        n += int(ok.sum())
    return tot / max(n, 1)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", default="runs/demo", help="a make-demo output folder")
    ap.add_argument("--l2", default="1e-3,1e-2,1e-1", help="deep MaxEnt L2 penalties to compare")
    ap.add_argument("--episodes", type=int, default=20, help="closed-loop episodes per driver and style")
    ap.add_argument("--out", default="deep_driving", help="result name under bench/results")
    ap.add_argument("--quick", action="store_true",
                    help="make a tiny demo run in a temporary folder, MLP 16-16 (15 L-BFGS iterations), L2 0.01, 1 episode; writes only "
                         "bench/results/quick/deep_driving.json")
    args = ap.parse_args(argv)
    if args.quick:
        return quick()
    run = Path(args.run)
    if not (run / "demos.parquet").exists() or not (run / "heldout.parquet").exists():
        print(f"{run}: needs demos.parquet and heldout.parquet (run `make demo` first)", file=sys.stderr)
        return 2
    out = experiment(run, [float(x) for x in args.l2.split(",")], args.episodes)
    write_full(out, args)
    return 0


#: ``--quick``'s demo run and closed loop
QUICK_RUN = {"scenario": "tiny", "styles": ("speedy",), "episodes": 3, "heldout": 2, "explore_episodes": 3, "closed_loop_episodes": 1,
             "deep_iterations": 15}


def quick() -> int:
    """``--quick``: a tiny demo run of its own, then :func:`experiment` on it; only the quick JSON is written."""
    from quick import cpu_seconds, fresh_cache, write_quick

    from drive_irl.demo import run_demo

    w0, c0 = time.perf_counter(), cpu_seconds()
    with fresh_cache(), tempfile.TemporaryDirectory(prefix="deep_driving_quick_") as tmp:
        run = Path(tmp) / "demo"
        # tests/test_demo.py's tiny run (3 + 2 episodes) for one style, 1 closed-loop episode per driver: the
        # closed loop drives highway-env, most of the cost
        run_demo(run, scenario="tiny", styles=QUICK_RUN["styles"], episodes=QUICK_RUN["episodes"],
                 heldout=QUICK_RUN["heldout"], explore_episodes=QUICK_RUN["explore_episodes"],
                 transfer=None, bayesian=False, workers=1, log=lambda s: None)
        demo_s = time.perf_counter() - w0
        out = experiment(run, [1e-2], QUICK_RUN["closed_loop_episodes"], hidden=(16, 16), n_iter=QUICK_RUN["deep_iterations"])
    m = {"wall_s": time.perf_counter() - w0, "cpu_s": cpu_seconds() - c0, "demo_wall_s": demo_s}
    lib = {}
    for r in out["heldout"]:
        # the headline: deep MaxEnt's held-out likelihood against linear MaxEnt's (higher is better)
        m[f"{r['style']}_loglik_true"] = r["loglik_true"]
        m[f"{r['style']}_loglik_linear"] = r["loglik_linear"]
        m[f"{r['style']}_loglik_deep"] = r["loglik_deep"][str(r["best_l2"])]
        lib |= {f"{r['style']}_loglik_{k}": False for k in ("true", "linear", "deep")}
    for c in out["closed_loop"]:
        m[f"{c['style']}_{c['driver']}_true_return"] = c["true_return"]
        m[f"{c['style']}_{c['driver']}_collision_rate"] = c["collision_rate"]
        lib[f"{c['style']}_{c['driver']}_true_return"] = False
    write_quick("deep_driving", m, lower_is_better=lib, settings=QUICK_RUN)
    print(f"wrote quick metrics ({m['wall_s']:.0f} s wall, {m['cpu_s']:.0f} s CPU)")
    return 0


def experiment(run: Path, l2s: list[float], episodes: int, **deep_kw) -> dict:
    """Held-out likelihood and closed loop of linear and deep MaxEnt fitted on the demo run ``run``."""
    t0 = time.time()
    df, held = read_table(run / "demos.parquet"), read_table(run / "heldout.parquet")
    meta = get_meta(df)
    truth = meta["true_weights"]
    scenario = meta["scenario"]["name"]
    lin, model = fit_table(df, method="maxent", source=str(run / "demos.parquet"))
    mdp, disc = model.mdp, model.disc
    deep = {l2: fit_table(df, method="deep", l2=l2, model=model, **deep_kw)[0] for l2 in l2s}
    rows, loops = [], []
    tmp = tempfile.mkdtemp(prefix="deep_driving_")
    sc = load_scenario(scenario)
    world, _ = world_model(sc, refine_styles=[Style(s, truth[s]) for s in sorted(lin)])
    dt = 1.0 / float(sc.config.get("policy_frequency", 1))
    seeds = [SEED_BASE + i for i in range(episodes)]
    for style in sorted(lin):
        hd = to_demonstrations(held[held["style"] == style], disc)
        w_true = np.array([truth[style].get(n, 0.0) for n in model.feature_names])
        row = {"style": style, "heldout_decisions": int(sum((a >= 0).sum() for a in hd.actions)),
               "loglik_true": heldout_loglik(mdp, mdp.reward(w_true), hd),
               "loglik_linear": heldout_loglik(mdp, mdp.reward(lin[style].reward.weights), hd),
               "loglik_deep": {str(l2): heldout_loglik(mdp, deep[l2][style].result.r, hd) for l2 in l2s},
               "train_loglik_deep": {str(l2): deep[l2][style].result.diagnostics["loglik"] for l2 in l2s}}
        best = max(l2s, key=lambda l2: row["loglik_deep"][str(l2)])
        row["best_l2"] = best
        rows.append(row)
        print(f"{style}: held-out loglik per decision true {row['loglik_true']:.4f}, linear "
              f"{row['loglik_linear']:.4f}, deep " + ", ".join(f"L2 {k} {v:.4f}" for k, v in row["loglik_deep"].items()),
              flush=True)
        w_lin = lin[style].reward.weight_dict()
        # every driver plans on the experts' own world model (refined with the true styles, as in the demo)
        # and drives the same traffic seeds
        for driver in ("true", "linear", "deep"):
            if driver == "true":
                pol = ExpertPolicy(world, truth[style])
            elif driver == "linear":
                pol = ExpertPolicy(world, w_lin)
            else:  # saved and loaded again, as a planner would get it
                path = Path(tmp) / f"{style}.json"
                save_deep_reward(deep[best][style].reward, deep[best][style].result.net, path, fmt="state_dict")
                pol = network_policy(load_reward(path), world)
            table, records = drive(sc, pol, seeds=seeds, style=style, driver=driver)
            per = episode_metrics(table, records, dt=dt)
            fails = [r["episode"] for r in records if r["status"] == "failed"]
            ret = episode_returns(table, truth[style], discount=0.9, failed=fails).reindex(per.index)
            c = {"style": style, "driver": driver, "collision_rate": float(per["crashed"].mean()),
                 "mean_speed": float(per["mean_speed"].mean()), "lane_change_rate": float(per["lane_change_rate"].mean()),
                 "true_return": float(ret.mean())}
            loops.append(c)
            print(f"  {driver:6s} collisions {c['collision_rate']:.2f} speed {c['mean_speed']:.1f} m/s true return "
                  f"{c['true_return']:.2f}", flush=True)
    shutil.rmtree(tmp, ignore_errors=True)  # the saved deep rewards: only the planners needed them
    return {"run": str(run), "scenario": scenario, "episodes": episodes, "l2": l2s,
            "hidden": list(deep_kw.get("hidden", (32, 32))), "heldout": rows, "closed_loop": loops,
            "seconds": time.time() - t0}


def write_full(out: dict, args: argparse.Namespace) -> None:
    """bench/results/<out>.{json,md} of a full run."""
    run, scenario, l2s, rows, loops = Path(args.run), out["scenario"], out["l2"], out["heldout"], out["closed_loop"]
    RESULTS.mkdir(exist_ok=True)
    text = json.dumps(out, indent=2)
    atomic_write(RESULTS / f"{args.out}.json", lambda tmp: Path(tmp).write_text(text))
    md = [f"# Deep vs linear MaxEnt on the driving MDP (`{scenario}`, `{run}`)", "",
          f"`bench/bench_deep_driving.py --run {run} --l2 {args.l2} --episodes {args.episodes}`", "",
          "Held-out log-likelihood per decision (soft-optimal policy on the exploration MDP; higher is better):", "",
          "| style | decisions | true reward | linear | " + " | ".join(f"deep L2 {l2:g}" for l2 in l2s) + " |",
          "|---|---|---|---|" + "---|" * len(l2s)]
    for r in rows:
        md.append(f"| {r['style']} | {r['heldout_decisions']} | {r['loglik_true']:.4f} | {r['loglik_linear']:.4f} | "
                  + " | ".join(f"{r['loglik_deep'][str(l2)]:.4f}" for l2 in l2s) + " |")
    md += ["", (f"Closed loop, {args.episodes} seeded episodes per driver (deep: the L2 with the best held-out "
                "likelihood), all planned on the experts' world model, same traffic seeds:"), "",
           "| style | driver | collision rate | mean speed [m/s] | lane changes / min | true return |",
           "|---|---|---|---|---|---|"]
    for c in loops:
        md.append(f"| {c['style']} | {c['driver']} | {c['collision_rate']:.2f} | {c['mean_speed']:.1f} | "
                  f"{c['lane_change_rate']:.2f} | {c['true_return']:.2f} |")
    md += ["", f"Wall time {out['seconds']:.0f} s."]
    atomic_write(RESULTS / f"{args.out}.md", lambda tmp: Path(tmp).write_text("\n".join(md) + "\n"))
    print(f"wrote {RESULTS / args.out}.{{json,md}}")


if __name__ == "__main__":
    sys.exit(main())
