"""Calibration of Bayesian-IRL credible intervals on synthetic MDPs.

Each repeat draws a random 30-state MDP with 3 state features, true weights from the prior (N(0, 1) each) and
the demonstrator's confidence from the alpha prior, lets a Boltzmann-rational demonstrator with exactly that
reward and confidence produce trajectories, and fits the posterior with HMC (alpha inferred). It counts how
often the 90 % intervals contain the true weights -- raw and normalised to unit length (the scale of a reward
is confounded with alpha). A correct sampler gives 90 % coverage up to binomial noise.

    nice .venv/bin/python bench/bayes_calibration.py [--repeats 40] [--sampler hmc]
    nice .venv/bin/python bench/bayes_calibration.py --quick   # 4 repeats of 15 states, 60 draws: under a minute

Writes bench/results/bayes_calibration.{json,md}; ``--quick`` writes only bench/results/quick/bayes_calibration.json.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from bayes_common import boltzmann, machine, optimal, random_mdp, rollouts, write_result

from drive_irl.irl.bayesian import AlphaPrior, fit_bayesian


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=40)
    ap.add_argument("--states", type=int, default=30)
    ap.add_argument("--features", type=int, default=3)
    ap.add_argument("--demos", type=int, default=20)
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--sampler", default="hmc")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--warmup", type=int, default=None, help="warm-up draws per chain (default samples / 2)")
    ap.add_argument("--out", default="bayes_calibration", help="result name under bench/results")
    ap.add_argument("--quick", action="store_true",
                    help="4 repeats, 15 states, 10 x 8-step demonstrations, 60 draws per chain; writes only "
                         "bench/results/quick/bayes_calibration.json")
    args = ap.parse_args()
    if args.quick:  # the same experiment on tiny settings (coverage is then a noisy number: 12 intervals)
        args.repeats, args.states, args.demos, args.steps, args.samples = 4, 15, 10, 8, 60
    aprior = AlphaPrior(mu=0.5, sigma=0.5)
    rows = []
    t0, c0 = time.time(), time.process_time()
    for rep in range(args.repeats):
        rng = np.random.default_rng([args.seed, rep])
        mdp = random_mdp(args.states, n_features=args.features, seed=int(rng.integers(1 << 30)))
        theta = rng.normal(size=args.features)
        alpha = float(np.exp(rng.normal(aprior.mu, aprior.sigma)))
        _, _, Q = optimal(mdp, mdp.reward(theta))
        demos = rollouts(mdp, boltzmann(Q, alpha), n=args.demos, T=args.steps, seed=int(rng.integers(1 << 30)))
        res = fit_bayesian(mdp, demos, prior="gaussian:0,1", alpha_prior=aprior, chains=2, samples=args.samples,
                           warmup=args.warmup if args.warmup is not None else args.samples // 2,
                           sampler=args.sampler, seed=rep, compute_map=False)
        names = mdp.feature_names
        W = res.samples[names].to_numpy()
        U = W / np.linalg.norm(W, axis=1, keepdims=True)
        u_true = theta / np.linalg.norm(theta)
        lo, hi = np.quantile(U, [0.05, 0.95], axis=0)
        s = res.summary
        row = {"repeat": rep, "alpha_true": alpha, "theta_true": theta.tolist(),
               "cover_raw": [bool(s["weights"][n]["lo"] <= theta[k] <= s["weights"][n]["hi"]) for k, n in enumerate(names)],
               "cover_unit": [bool(lo[k] <= u_true[k] <= hi[k]) for k in range(len(names))],
               "cover_alpha": bool(s["alpha"]["lo"] <= alpha <= s["alpha"]["hi"]),
               "max_rhat": s["max_rhat"], "min_ess": s["min_ess"], "excluded": s["excluded"],
               "seconds": s["seconds"]}
        rows.append(row)
        print(f"repeat {rep}: raw {row['cover_raw']} unit {row['cover_unit']} alpha {row['cover_alpha']} "
              f"rhat {s['max_rhat']:.3f} ess {s['min_ess']:.0f} {s['seconds']:.1f}s", flush=True)
    raw = np.array([r["cover_raw"] for r in rows]).ravel()
    unit = np.array([r["cover_unit"] for r in rows]).ravel()
    alp = np.array([r["cover_alpha"] for r in rows])

    def ci(x: np.ndarray) -> tuple[float, float]:
        p = x.mean()
        se = np.sqrt(p * (1 - p) / len(x))
        return float(p), float(se)

    out = {"settings": vars(args), "alpha_prior": {"mu": aprior.mu, "sigma": aprior.sigma},
           "coverage_raw": ci(raw), "coverage_unit": ci(unit), "coverage_alpha": ci(alp),
           "n_intervals": int(raw.size), "max_rhat": max(r["max_rhat"] for r in rows),
           "median_min_ess": float(np.median([r["min_ess"] for r in rows])), "rows": rows,
           "wall_seconds": time.time() - t0, "machine": machine()}
    md = (f"# Bayesian IRL: calibration of 90 % credible intervals\n\n"
          f"`{' '.join(['bench/bayes_calibration.py'] + [f'--{k} {v}' for k, v in vars(args).items() if v is not None and k != 'quick'])}`\n\n"
          f"{args.repeats} repeats, random {args.states}-state MDPs with {args.features} features, truth drawn from "
          f"the prior, Boltzmann demonstrator ({args.demos} x {args.steps} steps), sampler {args.sampler}, "
          f"2 chains x {args.samples} draws.\n\n"
          f"| quantity | coverage of 90 % intervals | binomial s.e. | intervals |\n|---|---|---|---|\n"
          f"| weights (raw) | {out['coverage_raw'][0]:.3f} | {out['coverage_raw'][1]:.3f} | {raw.size} |\n"
          f"| weights (unit-normalised) | {out['coverage_unit'][0]:.3f} | {out['coverage_unit'][1]:.3f} | {unit.size} |\n"
          f"| alpha | {out['coverage_alpha'][0]:.3f} | {out['coverage_alpha'][1]:.3f} | {alp.size} |\n\n"
          f"Worst R-hat over all fits {out['max_rhat']:.3f}; median of the smallest bulk ESS {out['median_min_ess']:.0f}; "
          f"wall time {out['wall_seconds']:.0f} s.\n")
    print(md)
    if args.quick:
        from quick import write_quick

        m = {"wall_s": out["wall_seconds"], "cpu_s": time.process_time() - c0,
             "coverage_raw": out["coverage_raw"][0], "coverage_unit": out["coverage_unit"][0],
             "coverage_alpha": out["coverage_alpha"][0], "max_rhat": out["max_rhat"],
             "median_min_ess": out["median_min_ess"]}
        write_quick("bayes_calibration", m, lower_is_better={k: k in ("wall_s", "cpu_s", "max_rhat") for k in m})
    else:
        write_result(args.out, out, md)


if __name__ == "__main__":
    main()
