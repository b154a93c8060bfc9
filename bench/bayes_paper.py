"""Ramachandran & Amir (2007), Sec. 6: BIRL against Ng & Russell's LP IRL on random MDPs.

Random MDPs with N states (4 actions, 3 random successors per pair, discount 0.9), true rewards i.i.d. N(0, 1)
per state. Two experts: a partially trained Q-learner (synchronous Q-learning stopped after a few sweeps) and a
k-step greedy planner (k slightly below the horizon time 1 / (1 - gamma) = 10). Each method is given the
expert's action in every state. BIRL: per-state rewards, Gaussian N(0, 1) prior (the generating prior), alpha
inferred, HMC with the analytic gradient (PolicyWalk does not mix in 100-1000 dimensions within this budget:
see bench_bayesian.py); its estimate is the posterior mean (the Bayes estimate under squared loss, as in the
paper). LP IRL: drive_irl.irl.lp.fit_lp with lam = 0, r_max = 1.

Metrics, both as defined in bayes_common: *reward loss* -- L2 distance between true and learned rewards after
each is standardised (mean 0, sd 1 over states; rewards are only identified up to a positive affine map);
*policy loss* -- L1 norm over states of V*(s) - V^pi(s) under the true reward, pi optimal for the learned one.

    nice .venv/bin/python bench/bayes_paper.py [--sizes 10 100 1000] [--repeats 5 3 1]
    nice .venv/bin/python bench/bayes_paper.py --quick   # N = 10 and 30, one repeat each, 30 draws

Writes bench/results/bayes_paper.{json,md} (and its rows file); ``--quick`` writes only
bench/results/quick/bayes_paper.json and leaves the rows file alone.
"""

from __future__ import annotations

import argparse
import json
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from bayes_common import (RESULTS, k_step_planner, machine, paper_problem, policy_demos, policy_loss, q_learner,
                          standardised_l2, state_reward, write_result)

from drive_irl.irl.bayesian import fit_bayesian
from drive_irl.irl.lp import fit_lp
from drive_irl.mdp.tabular import policy_evaluation


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--repeats", type=int, nargs="+", default=[5, 3, 1])
    ap.add_argument("--sweeps", type=int, default=20, help="Q-learner sweeps")
    ap.add_argument("--k", type=int, default=6, help="k of the k-step planner")
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--leapfrog", type=int, default=10)
    ap.add_argument("--target-accept", type=float, default=0.75, help="HMC step-size adaptation target")
    ap.add_argument("--trajectory-length", type=float, default=None,
                    help="HMC integration time instead of --leapfrog steps (fit_bayesian's trajectory_length)")
    ap.add_argument("--samples-large", type=int, default=100, help="BIRL draws (= warm-up) per chain when N > 100")
    ap.add_argument("--warmup-large", type=int, default=None,
                    help="BIRL warm-up draws per chain when N > 100 (default: --samples-large)")
    ap.add_argument("--experts", nargs="+", default=["q-learner", "k-step"], choices=["q-learner", "k-step"])
    ap.add_argument("--first-repeat", type=int, default=0, help="index of the first repeat (to add repeats)")
    ap.add_argument("--reuse-lp", action="store_true",
                    help="take LP IRL's losses from an earlier row of the same (N, repeat, expert) in the rows file "
                         "(LP is deterministic given the MDP and the expert, and costs 5-10 min at N = 1000)")
    ap.add_argument("--append", action="store_true",
                    help="keep the rows already in bench/results/bayes_paper.rows.jsonl (other sizes, earlier runs)")
    ap.add_argument("--table-only", action="store_true",
                    help="fit nothing: rebuild bayes_paper.{json,md} from bench/results/bayes_paper.rows.jsonl")
    ap.add_argument("--quick", action="store_true",
                    help="N = 10 and 30, one repeat each, 30 draws per chain; writes only "
                         "bench/results/quick/bayes_paper.json (the rows file is not touched)")
    args = ap.parse_args()
    if args.quick and (args.table_only or args.append or args.reuse_lp):
        ap.error("--quick runs its own tiny sizes: it takes no --table-only, --append or --reuse-lp")
    if args.table_only:
        args.append, args.sizes, args.repeats = True, [], []
    rows_file = RESULTS / "bayes_paper.rows.jsonl"
    if args.quick:  # the same experiment on tiny settings; its rows go to a temporary file, not the cited one
        args.sizes, args.repeats, args.samples = [10, 30], [1, 1], 30
        rows_file = Path(tempfile.mkdtemp(prefix="bayes_paper_quick_")) / "rows.jsonl"
    old = [json.loads(x) for x in rows_file.read_text().splitlines()] if args.append and rows_file.exists() else []
    if not args.append:
        rows_file.unlink(missing_ok=True)
    rows = []
    t0, c0 = time.time(), time.process_time()
    lp_cache = {(r["N"], r["repeat"], r["expert"]): r for r in old}
    for N, reps in zip(args.sizes, args.repeats):
        for rep in range(args.first_repeat, args.first_repeat + reps):
            mdp, r, rsa, pol, V = paper_problem(N, rep)
            experts = {"q-learner": q_learner(mdp, rsa, sweeps=args.sweeps, seed=rep),
                       "k-step": k_step_planner(mdp, rsa, args.k)}
            for ename, epol in experts.items():
                if ename not in args.experts:
                    continue
                demos = policy_demos(epol)
                t = time.time()
                samples = args.samples if N <= 100 else args.samples_large
                warmup = samples if N <= 100 or args.warmup_large is None else args.warmup_large
                res = fit_bayesian(mdp, demos, prior="gaussian:0,1", parameterization="state", chains=2,
                                   samples=samples, warmup=warmup, sampler="hmc", n_leapfrog=args.leapfrog,
                                   trajectory_length=args.trajectory_length, target_accept=args.target_accept,
                                   seed=rep)
                t_birl = time.time() - t
                row = {"N": N, "repeat": rep, "expert": ename, "expert_agreement": float((epol == pol).mean()),
                       "expert_policy_loss": float(np.abs(V - policy_evaluation(mdp, rsa, epol)).sum())}
                for mname, rhat in (("birl_mean", res.reward.weights), ("birl_map", res.map_weights)):
                    row[f"{mname}_reward_loss"] = standardised_l2(r, rhat)
                    row[f"{mname}_policy_loss"] = policy_loss(mdp, rsa, V, state_reward(mdp, rhat))
                prev = lp_cache.get((N, rep, ename))
                if args.reuse_lp and prev is not None and "lp_reward_loss" in prev:
                    row.update({k: prev[k] for k in ("lp_reward_loss", "lp_policy_loss", "lp_seconds")})
                    row["lp_source"] = "reused from the earlier row of this (N, repeat, expert)"
                    # 1e-3: the N = 10 and 100 rows were kept from a log that rounded to 3 decimals
                    assert abs(prev["expert_policy_loss"] - row["expert_policy_loss"]) < 1e-3 + 1e-6 * row["expert_policy_loss"], \
                        "the earlier row is not the same MDP / expert"
                else:
                    t = time.time()
                    lp = fit_lp(mdp, epol, lam=0.0, r_max=1.0)
                    row["lp_seconds"] = time.time() - t
                    row["lp_reward_loss"] = standardised_l2(r, lp.r)
                    row["lp_policy_loss"] = policy_loss(mdp, rsa, V, state_reward(mdp, lp.r))
                row.update({"birl_seconds": t_birl, "birl_max_rhat": res.summary["max_rhat"],
                            "birl_min_ess": res.summary["min_ess"], "birl_alpha": res.summary["alpha"]["mean"],
                            "birl_samples": samples, "birl_warmup": warmup,
                            "birl_leapfrog": [c["n_leapfrog"] for c in res.summary["chain_info"]],
                            "birl_step_size": [c["step_size"] for c in res.summary["chain_info"]],
                            "birl_trajectory_length": args.trajectory_length,
                            "birl_target_accept": args.target_accept,
                            "birl_excluded": res.summary["excluded"]})
                rows.append(row)
                with rows_file.open("a") as fh:  # one line per fit, so an interrupted run keeps what it did
                    fh.write(json.dumps(row) + "\n")
                print({k: (round(v, 3) if isinstance(v, float) else v) for k, v in row.items()}, flush=True)
    if args.append:
        # the file as it is now, not as it was at the start: rows another run appended meanwhile are kept; per
        # (N, repeat, expert) the last line wins, and this run's own rows win over all
        on_file = [json.loads(x) for x in rows_file.read_text().splitlines()] if rows_file.exists() else []
        merged = {(r["N"], r["repeat"], r["expert"]): r for r in old + on_file + rows}
        rows = sorted(merged.values(), key=lambda r: (r["N"], r["repeat"], r["expert"] != "q-learner"))
        tmp = rows_file.with_suffix(".jsonl.tmp")
        tmp.write_text("".join(json.dumps(r) + "\n" for r in rows))
        tmp.replace(rows_file)
    sizes = sorted({r["N"] for r in rows})
    keys = ["expert_agreement", "expert_policy_loss", "birl_mean_reward_loss", "birl_mean_policy_loss",
            "birl_map_reward_loss", "birl_map_policy_loss", "lp_reward_loss", "lp_policy_loss", "birl_seconds",
            "birl_max_rhat", "birl_min_ess"]
    agg = {}
    for N in sizes:
        for e in ("q-learner", "k-step"):
            rs = [x for x in rows if x["N"] == N and x["expert"] == e]
            if rs:
                # a missing R-hat (a chain excluded as divergent) shows as nan, not as a mean of the others
                agg[f"{N}/{e}"] = {k: float(np.mean([np.nan if x[k] is None else x[k] for x in rs])) for k in keys
                                   } | {"repeats": len(rs)}
    lines = ["| N | expert | repeats | expert agrees with optimal | reward loss BIRL (mean) | BIRL (MAP) | LP IRL "
             "| policy loss BIRL (mean) | BIRL (MAP) | LP IRL | expert's own policy loss | BIRL s | max R-hat "
             "| min bulk ESS | HMC per chain |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def hmc_setting(r: dict) -> str:
        t = r.get("birl_trajectory_length")
        steps = (f"T = {t:g}, accept {r.get('birl_target_accept', 0.75):g}" if t is not None
                 else "fixed leapfrog steps")
        return f"{r['birl_warmup']} + {r['birl_samples']} draws, {steps}"
    for key, a in agg.items():
        N, e = key.split("/")
        hmc = "; ".join(sorted({hmc_setting(x) for x in rows if x["N"] == int(N) and x["expert"] == e}))
        lines.append(f"| {N} | {e} | {a['repeats']} | {a['expert_agreement']:.2f} | {a['birl_mean_reward_loss']:.2f} | "
                     f"{a['birl_map_reward_loss']:.2f} | {a['lp_reward_loss']:.2f} | {a['birl_mean_policy_loss']:.2f} | "
                     f"{a['birl_map_policy_loss']:.2f} | {a['lp_policy_loss']:.2f} | {a['expert_policy_loss']:.2f} | "
                     f"{a['birl_seconds']:.0f} | {a['birl_max_rhat']:.2f} | {a['birl_min_ess']:.0f} | {hmc} |")
    out = {"settings": vars(args), "summary": agg, "rows": rows, "wall_seconds": time.time() - t0,
           "machine": machine()}
    command = (
          f"`bench/bayes_paper.py --sizes {' '.join(map(str, args.sizes))} --repeats {' '.join(map(str, args.repeats))} "
          f"--sweeps {args.sweeps} --k {args.k} --samples {args.samples} --samples-large {args.samples_large} "
          + (f"--leapfrog {args.leapfrog}" if args.trajectory_length is None
             else f"--trajectory-length {args.trajectory_length:g}")
          + (f" --target-accept {args.target_accept:g}" if args.target_accept != 0.75 else "")
          + (f" --warmup-large {args.warmup_large}" if args.warmup_large is not None else "")
          + (f" --experts {' '.join(args.experts)}" if len(args.experts) < 2 else "")
          + (f" --first-repeat {args.first_repeat}" if args.first_repeat else "")
          + (" --reuse-lp" if args.reuse_lp else "")
          + f"{' --append' if args.append else ''}` (rows of earlier runs kept with --append "
          "are in bench/results/bayes_paper.rows.jsonl, each with its source)")
    if args.table_only:
        command = ("Rebuilt from bench/results/bayes_paper.rows.jsonl by `bench/bayes_paper.py --table-only`; each "
                   "row there keeps its sampler settings (last column)")
    md = ("# Bayesian IRL vs LP IRL on random MDPs (Ramachandran & Amir 2007, Sec. 6)\n\n" + command + "\n\n"
          "Reward loss: L2 distance of standardised rewards (an uncorrelated guess scores sqrt(2N): 4.5, 14.1, 44.7 "
          "for N = 10, 100, 1000). Policy loss: sum over states of V* - V^pi under the true reward.\n\n"
          + "\n".join(lines) + ("\n" if args.table_only else f"\n\nWall time {out['wall_seconds']:.0f} s.\n"))
    print(md)
    if args.quick:
        from quick import write_quick

        m = {"wall_s": out["wall_seconds"], "cpu_s": time.process_time() - c0}
        for key, a in agg.items():
            tag = key.replace("/", "_")
            m |= {f"{tag}_birl_reward_loss": a["birl_mean_reward_loss"], f"{tag}_lp_reward_loss": a["lp_reward_loss"],
                  f"{tag}_birl_policy_loss": a["birl_mean_policy_loss"], f"{tag}_lp_policy_loss": a["lp_policy_loss"],
                  f"{tag}_birl_max_rhat": a["birl_max_rhat"]}
        write_quick("bayes_paper", m, settings={"sizes": [10, 30], "samples": 30})  # every metric here (seconds, losses, R-hat) is better lower
        shutil.rmtree(rows_file.parent, ignore_errors=True)
    else:
        write_result("bayes_paper", out, md)


if __name__ == "__main__":
    main()
