"""Suboptimal demonstrators: epsilon-random experts and the inferred confidence alpha.

Random 50-state MDPs with 4 state features and fixed true weights; the expert takes the optimal action with
probability 1 - epsilon and a uniformly random one otherwise (epsilon = 0, 0.1, 0.3). The posterior (HMC,
alpha inferred, Gaussian prior) should keep its mean close to the true weights (cosine) while the inferred
alpha -- and alpha * |theta|, the product the data identify -- falls as epsilon rises.

    nice .venv/bin/python bench/bayes_suboptimal.py [--repeats 5]
    nice .venv/bin/python bench/bayes_suboptimal.py --quick   # 1 repeat, 20 states, epsilon 0 and 0.3, 60 draws

Writes bench/results/bayes_suboptimal.{json,md}; ``--quick`` writes only bench/results/quick/bayes_suboptimal.json.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from bayes_common import epsilon_greedy, machine, optimal, random_mdp, rollouts, write_result

from drive_irl.irl.bayesian import fit_bayesian
from drive_irl.reward import cosine


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--states", type=int, default=50)
    ap.add_argument("--features", type=int, default=4)
    ap.add_argument("--demos", type=int, default=40)
    ap.add_argument("--steps", type=int, default=15)
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--eps", type=float, nargs="+", default=[0.0, 0.1, 0.3])
    ap.add_argument("--quick", action="store_true",
                    help="1 repeat, 20 states, 20 x 10-step demonstrations, epsilon 0 and 0.3, 60 draws per chain; "
                         "writes only bench/results/quick/bayes_suboptimal.json")
    args = ap.parse_args()
    if args.quick:  # the same experiment on tiny settings
        args.repeats, args.states, args.demos, args.steps, args.samples, args.eps = 1, 20, 20, 10, 60, [0.0, 0.3]
    rows = []
    t0, c0 = time.time(), time.process_time()
    for rep in range(args.repeats):
        rng = np.random.default_rng([7, rep])
        mdp = random_mdp(args.states, n_features=args.features, seed=int(rng.integers(1 << 30)))
        theta = rng.normal(size=args.features)
        theta /= np.linalg.norm(theta)
        _, _, Q = optimal(mdp, mdp.reward(theta))
        for eps in args.eps:
            demos = rollouts(mdp, epsilon_greedy(Q, eps), n=args.demos, T=args.steps, seed=int(rng.integers(1 << 30)))
            res = fit_bayesian(mdp, demos, prior="gaussian:0,1", chains=2, samples=args.samples,
                               warmup=args.samples // 2, sampler="hmc", seed=rep)
            s = res.summary
            mean = res.reward.weights
            row = {"repeat": rep, "eps": eps, "cosine_mean": cosine(mean, theta),
                   "cosine_map": cosine(res.map_weights, theta),
                   "alpha_mean": s["alpha"]["mean"], "alpha_lo": s["alpha"]["lo"], "alpha_hi": s["alpha"]["hi"],
                   "alpha_norm_mean": s["alpha_times_norm"]["mean"], "max_rhat": s["max_rhat"],
                   "min_ess": s["min_ess"], "excluded": s["excluded"], "seconds": s["seconds"]}
            rows.append(row)
            print({k: (round(v, 3) if isinstance(v, float) else v) for k, v in row.items()}, flush=True)
    agg = {}
    for eps in args.eps:
        rs = [r for r in rows if r["eps"] == eps]
        agg[str(eps)] = {k: float(np.mean([r[k] for r in rs])) for k in
                         ("cosine_mean", "cosine_map", "alpha_mean", "alpha_norm_mean", "max_rhat")}
        agg[str(eps)]["cosine_min"] = float(np.min([r["cosine_mean"] for r in rs]))
    out = {"settings": vars(args), "by_eps": agg, "rows": rows, "wall_seconds": time.time() - t0,
           "machine": machine()}
    lines = ["| epsilon | cosine(posterior mean, true) | min over repeats | cosine(MAP, true) | alpha (posterior mean) "
             "| alpha * abs(theta) | mean max R-hat |", "|---|---|---|---|---|---|---|"]
    for eps in args.eps:
        a = agg[str(eps)]
        lines.append(f"| {eps} | {a['cosine_mean']:.3f} | {a['cosine_min']:.3f} | {a['cosine_map']:.3f} | "
                     f"{a['alpha_mean']:.2f} | {a['alpha_norm_mean']:.2f} | {a['max_rhat']:.3f} |")
    md = (f"# Bayesian IRL: epsilon-random demonstrators\n\n`bench/bayes_suboptimal.py --repeats {args.repeats}`\n\n"
          f"{args.repeats} random {args.states}-state MDPs with {args.features} features, unit-norm true weights, "
          f"{args.demos} x {args.steps}-step demonstrations per epsilon, HMC 2 chains x {args.samples} draws, "
          f"alpha inferred (log-normal prior mu=0, sigma=1.5), Gaussian N(0,1) prior on the weights.\n\n"
          + "\n".join(lines) + f"\n\nWall time {out['wall_seconds']:.0f} s.\n")
    print(md)
    if args.quick:
        from quick import write_quick

        m = {"wall_s": out["wall_seconds"], "cpu_s": time.process_time() - c0}
        for eps in args.eps:
            m[f"cosine_mean_eps{eps:g}"] = agg[str(eps)]["cosine_mean"]
            m[f"alpha_mean_eps{eps:g}"] = agg[str(eps)]["alpha_mean"]
            m[f"max_rhat_eps{eps:g}"] = agg[str(eps)]["max_rhat"]
        # the headline: alpha falls as epsilon rises (ratio of the smallest to the largest epsilon's alpha)
        m["alpha_ratio_eps_max_over_min"] = agg[str(max(args.eps))]["alpha_mean"] / agg[str(min(args.eps))]["alpha_mean"]
        write_quick("bayes_suboptimal", m, lower_is_better={
            k: k.startswith(("wall", "cpu", "max_rhat", "alpha_ratio")) for k in m})
    else:
        write_result("bayes_suboptimal", out, md)


if __name__ == "__main__":
    main()
