"""Why the paper experiment's BIRL chains mix slowly: the demonstrator's confidence alpha, fixed or inferred.

The random-MDP experiment of ``bayes_paper.py`` (k-step planner, per-state rewards, N(0, 1) prior, HMC, 2
chains, the hard-Q Boltzmann likelihood) at N = 100, once with alpha inferred (what ``bayes_paper.py`` does)
and once with alpha fixed at each of ``--alphas``. A nearly deterministic expert drives the inferred alpha
high; if the slow mixing comes from the sharp, kinked hard-Q likelihood at high confidence (Q* is piecewise
linear in R, with a kink wherever the optimal policy changes), then fixing alpha at the inferred value mixes
as badly as inferring it, and a small fixed alpha mixes well.

Then the same with the HMC integration time ``--trajectory-lengths`` instead of 10 leapfrog steps (alpha
inferred, and fixed at the largest of ``--alphas``): if the trouble is that 10 steps of the small step the sharp
likelihood forces move too short a distance, a trajectory of about 2 posterior sd mixes at either alpha.

    nice .venv/bin/python bench/bayes_mixing.py [--states 100] [--repeats 3] [--alphas 5,25] [--trajectory-lengths 2]
    nice .venv/bin/python bench/bayes_mixing.py --quick   # 20 states, 1 repeat, alphas 2,25, 30 draws

Writes bench/results/bayes_mixing.{json,md}; ``--quick`` writes only bench/results/quick/bayes_mixing.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from bayes_common import (RESULTS, k_step_planner, paper_problem, policy_demos, policy_loss, standardised_l2,
                          state_reward)

from drive_irl.irl.bayesian import fit_bayesian
from drive_irl.schema import atomic_write


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--states", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--alphas", default="5,25", help="fixed confidences to compare with the inferred one")
    ap.add_argument("--samples", type=int, default=200, help="draws (= warm-up) per chain")
    ap.add_argument("--k", type=int, default=6)
    ap.add_argument("--trajectory-lengths", default="2",
                    help="HMC integration times to compare with 10 fixed leapfrog steps (alpha inferred and at "
                         "the largest --alphas)")
    ap.add_argument("--quick", action="store_true",
                    help="20 states, 1 repeat, alphas 2,25, 30 draws per chain; writes only "
                         "bench/results/quick/bayes_mixing.json")
    args = ap.parse_args(argv)
    if args.quick:  # the same comparison on tiny settings
        args.states, args.repeats, args.alphas, args.samples = 20, 1, "2,25", 30
    alphas = [float(a) for a in args.alphas.split(",") if a]
    lengths = [float(t) for t in args.trajectory_lengths.split(",") if t]
    settings = [(None, None)] + [(a, None) for a in alphas]
    settings += [(a, t) for t in lengths for a in ([None] + alphas[-1:])]
    rows = []
    t0, c0 = time.time(), time.process_time()
    for rep in range(args.repeats):
        N = args.states
        mdp, r, rsa, _, V = paper_problem(N, rep)  # the MDPs and rewards of bayes_paper.py
        demos = policy_demos(k_step_planner(mdp, rsa, args.k))
        for alpha, length in settings:
            t = time.time()
            res = fit_bayesian(mdp, demos, prior="gaussian:0,1", parameterization="state", chains=2,
                               samples=args.samples, warmup=args.samples, sampler="hmc", n_leapfrog=10, seed=rep,
                               alpha=alpha, trajectory_length=length)
            s = res.summary
            rhat = np.array([v["rhat"] for v in s["weights"].values()])
            row = {"N": N, "repeat": rep, "alpha": "inferred" if alpha is None else alpha,
                   "trajectory_length": length,
                   "leapfrog_steps": [c["n_leapfrog"] for c in s["chain_info"]],
                   "gradient_evaluations": int(s["evaluations"]),
                   "alpha_mean": s["alpha"]["mean"] if alpha is None else alpha,
                   "max_rhat": float(s["max_rhat"]), "median_rhat": float(np.median(rhat)),
                   "share_rhat_below_1.1": float((rhat < 1.1).mean()), "min_ess": float(s["min_ess"]),
                   "reward_loss": standardised_l2(r, res.reward.weights),
                   "policy_loss": policy_loss(mdp, rsa, V, state_reward(mdp, res.reward.weights)),
                   "seconds": time.time() - t}
            row["min_ess_per_second"] = row["min_ess"] / row["seconds"]
            rows.append(row)
            print({k: (round(v, 3) if isinstance(v, float) else v) for k, v in row.items()}, flush=True)
    out = {"settings": vars(args), "rows": rows, "seconds": time.time() - t0}
    text = json.dumps(out, indent=2)
    if not args.quick:
        atomic_write(RESULTS / "bayes_mixing.json", lambda tmp: Path(tmp).write_text(text))
    quick_metrics = {"wall_s": out["seconds"], "cpu_s": time.process_time() - c0}
    md = ["# BIRL mixing on random MDPs: alpha inferred or fixed, fixed leapfrog count or integration time", "",
          (f"`bench/bayes_mixing.py --states {args.states} --repeats {args.repeats} --alphas {args.alphas} "
           f"--samples {args.samples} --trajectory-lengths {args.trajectory_lengths}` (k-step expert, HMC, 2 chains "
           f"x {args.samples} draws after as many warm-up draws, 10 leapfrog steps or the integration time T, i.e. "
           "ceil(T / step) steps; means over repeats)"), "",
          "| alpha | HMC steps | alpha (mean) | max R-hat | median R-hat | share of R-hat < 1.1 | min bulk ESS "
          "| min ESS / s | reward loss | policy loss |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for a, length in settings:
        sel = [x for x in rows if x["alpha"] == ("inferred" if a is None else a) and x["trajectory_length"] == length]

        def m(k: str, sel=sel) -> float:
            return float(np.mean([x[k] for x in sel]))
        steps = "10" if length is None else f"T = {length:g} ({np.mean([x['leapfrog_steps'] for x in sel]):.0f})"
        tag = ("inferred" if a is None else f"fixed{a:g}") + ("" if length is None else f"_T{length:g}")
        quick_metrics |= {f"max_rhat_{tag}": m("max_rhat"), f"min_ess_{tag}": m("min_ess"),
                          f"reward_loss_{tag}": m("reward_loss")}
        md.append(f"| {'inferred' if a is None else f'fixed {a:g}'} | {steps} | {m('alpha_mean'):.1f} | "
                  f"{m('max_rhat'):.3f} | {m('median_rhat'):.3f} | {m('share_rhat_below_1.1'):.2f} | "
                  f"{m('min_ess'):.1f} | {m('min_ess_per_second'):.2f} | {m('reward_loss'):.2f} | "
                  f"{m('policy_loss'):.2f} |")
    md += ["", f"Wall time {out['seconds']:.0f} s."]
    print("\n".join(md))
    if args.quick:
        from quick import write_quick

        write_quick("bayes_mixing", quick_metrics,
                    lower_is_better={k: not k.startswith("min_ess") for k in quick_metrics},
                    settings={"states": args.states, "alphas": args.alphas, "samples": args.samples})
    else:
        atomic_write(RESULTS / "bayes_mixing.md", lambda tmp: Path(tmp).write_text("\n".join(md) + "\n"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
