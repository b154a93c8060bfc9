"""Model comparison of Bayesian-IRL fits with ArviZ's PSIS-LOO (``az.compare``): two priors, two feature sets.

One random 60-state MDP (4 actions, 3 successors per pair, 6 Gaussian state features; ``bayes_common``), 40
Boltzmann demonstrations of 20 steps (alpha 2) by a reward that uses all six features. Four fits of the same
decisions, alpha fixed at 2, HMC with 8 leapfrog steps (2 chains):

* prior ``gaussian:0,1`` vs ``laplace:0,1`` on all six features;
* all six features vs only the first three (the reward the demonstrator used cannot be expressed).

``az.compare`` ranks them by expected log predictive density per decision (elpd_loo); ``BayesResult
.to_inference_data()`` provides the pointwise log-likelihood (one value per demonstrated decision).

    nice .venv/bin/python bench/bayes_compare.py [--quick]

Writes bench/results/bayes_compare.{json,md}; ``--quick`` (30 draws per chain) writes only
bench/results/quick/bayes_compare.json.
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np
from bayes_common import boltzmann, machine, optimal, random_mdp, rollouts, write_result

from drive_irl.irl.bayes_arviz import require_arviz
from drive_irl.irl.bayesian import fit_bayesian
from drive_irl.mdp.tabular import TabularMDP


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="30 draws per chain; writes only bench/results/quick/bayes_compare.json")
    ap.add_argument("--samples", type=int, default=200, help="kept draws per chain")
    args = ap.parse_args()
    az = require_arviz()
    n = 30 if args.quick else args.samples
    t0, c0 = time.time(), time.process_time()
    mdp = random_mdp(60, n_features=6, seed=5)
    rng = np.random.default_rng(5)
    theta = rng.normal(size=6)
    _, _, Q = optimal(mdp, mdp.reward(theta))
    demos = rollouts(mdp, boltzmann(Q, 2.0), n=40, T=20, seed=6)
    sub = TabularMDP(mdp.P, mdp.n_actions, mdp.features[..., :3], mdp.p0, mdp.feature_names[:3],
                     discount=mdp.discount)
    fits = {"6 features, gaussian:0,1": (mdp, "gaussian:0,1"), "6 features, laplace:0,1": (mdp, "laplace:0,1"),
            "3 features, gaussian:0,1": (sub, "gaussian:0,1")}
    idata, rows = {}, {}
    for name, (m, prior) in fits.items():
        res = fit_bayesian(m, demos, prior=prior, chains=2, samples=n, warmup=n // 2, alpha=2.0, n_leapfrog=8,
                           seed=1, compute_map=False)
        idata[name] = res.to_inference_data()
        rows[name] = {"seconds": res.summary["seconds"], "max_rhat": res.summary["max_rhat"],
                      "min_ess": res.summary["min_ess"]}
        print(name, rows[name], flush=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # Pareto-k warnings are reported in the table instead
        cmp = az.compare(idata, ic="loo")
        k_bad = {nm: int((az.loo(d, pointwise=True).pareto_k > 0.7).sum()) for nm, d in idata.items()}
    n_dec = int(sum(len(a) for a in demos.actions))
    lines = [("| model | rank | elpd_loo | SE | elpd difference to best | SE of difference | p_loo | Pareto k > 0.7 | "
              "max R-hat | min bulk ESS |"), "|---|---|---|---|---|---|---|---|---|---|"]
    for name, r in cmp.iterrows():
        lines.append(f"| {name} | {int(r['rank'])} | {r['elpd_loo']:.1f} | {r['se']:.1f} | {r['elpd_diff']:.1f} | "
                     f"{r['dse']:.1f} | {r['p_loo']:.1f} | {k_bad[name]} | {rows[name]['max_rhat']:.3f} | "
                     f"{rows[name]['min_ess']:.0f} |")
    out = {"compare": cmp.reset_index().to_dict(orient="records"), "fits": rows, "n_decisions": n_dec,
           "theta_true": theta.tolist(), "samples": n, "wall_seconds": time.time() - t0, "machine": machine()}
    md = ("# Bayesian IRL model comparison (PSIS-LOO, az.compare)\n\n"
          f"`bench/bayes_compare.py{' --quick' if args.quick else ''}` on {out['machine']['machine']} "
          f"({out['machine']['date']}, git {out['machine']['git']}); {n_dec} decisions, 2 chains x {n} draws each.\n\n"
          + "\n".join(lines) + "\n")
    print(md)
    if args.quick:
        from quick import write_quick

        best = cmp.index[0]
        m = {"wall_s": out["wall_seconds"], "cpu_s": time.process_time() - c0,
             # the headline: the 3-feature model (which cannot express the reward) ranks last, this far behind
             "elpd_diff_3_features": float(cmp.loc["3 features, gaussian:0,1", "elpd_diff"]),
             "best_is_6_features": float(best.startswith("6 features")),
             "max_rhat": max(r["max_rhat"] for r in rows.values())}
        write_quick("bayes_compare", m, lower_is_better={"wall_s": True, "cpu_s": True, "max_rhat": True,
                                                          "elpd_diff_3_features": False, "best_is_6_features": False},
                    settings={"samples": n})
    else:
        write_result("bayes_compare", out, md)


if __name__ == "__main__":
    main()
