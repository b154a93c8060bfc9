"""Per-style posteriors on highway-env demonstrations, and their calibration against the styles' known weights.

The experts of ``drive_irl.sources.highway`` (``ExpertPolicy``: soft-optimal drivers of each style's known
linear reward, pi = exp(Q_soft - V_soft), planning on the scenario's *world model* -- the driving MDP estimated
from exploration runs refined by the styles' own episodes) drive highway-env; their trajectory tables become
demonstrations on the driving MDP (``to_demonstrations``), and Bayesian IRL (HMC, alpha inferred) gives a
posterior per style. Reported: posterior mean and 90 % interval of every weight normalised to unit length
(each draw is normalised, then the quantiles are taken), and how often those intervals contain the style's
true normalised weights over repeats with fresh traffic.

Several *fit configurations* run on the same demonstrations, so that they differ only in the model:

* ``mdp``: ``world`` -- the world model the experts planned on; ``explore`` -- the driving MDP estimated from
  the exploration table alone (what a user without the experts' model would estimate);
* ``q``: ``hard`` (the paper's Boltzmann over Q*) or ``soft`` (Boltzmann over the soft Q; with alpha = 1 this
  is the experts' own model);
* ``prior``: on the weights, e.g. ``gaussian:0,1`` or ``gaussian:0,10``. The styles' weights reach |w| = 8
  (collision), far in the tail of N(0, 1);
* optional ``alpha=A``: alpha fixed at A (the experts' own value is exactly 1 on the soft Q), else inferred.

``world/soft/<a prior that contains the truth>/alpha=1`` is the correctly specified model: only then is 90 %
coverage what a calibrated posterior must give (approximately, as the truth is fixed, not drawn from the prior).

    nice .venv/bin/python bench/bayes_highway.py --repeats 3 --fits world/soft/gaussian:0,10 explore/soft/gaussian:0,10/alpha=1

Writes bench/results/<out>.{json,md}.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from bayes_common import machine, write_result

from drive_irl.irl.bayesian import fit_bayesian
from drive_irl.mdp.driving import to_demonstrations
from drive_irl.reward import cosine
from drive_irl.sources.highway import ExpertPolicy, collect, list_styles, load_scenario, load_style, world_model


def _se(p: float, n: int) -> float:
    return float(np.sqrt(p * (1 - p) / n)) if n else float("nan")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--scenario", default="default")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--episodes", type=int, default=8)
    ap.add_argument("--samples", type=int, default=300)
    ap.add_argument("--warmup", type=int, default=None, help="warm-up draws per chain (default samples / 2)")
    ap.add_argument("--fits", nargs="+", default=["world/soft/gaussian:0,10"],
                    help="fit configurations MDP/Q/PRIOR[/alpha=A] with MDP in {world, explore}, Q in {hard, soft}; "
                         "alpha=A fixes alpha (the experts' true value is 1 on the soft Q), default: inferred")
    ap.add_argument("--out", default="bayes_highway")
    args = ap.parse_args()
    fits = []
    for f in args.fits:
        parts = f.split("/")
        mdp_kind, q, prior = parts[:3]
        alpha = None if len(parts) < 4 or parts[3] == "infer" else float(parts[3].removeprefix("alpha="))
        if len(parts) not in (3, 4) or mdp_kind not in ("world", "explore") or q not in ("hard", "soft"):
            raise SystemExit(f"bad fit configuration {f!r}: expected world|explore / hard|soft / PRIOR [/ alpha=A]")
        fits.append((f, mdp_kind, q, prior, alpha))
    warmup = args.warmup if args.warmup is not None else args.samples // 2
    t0 = time.time()
    sc = load_scenario(args.scenario)
    styles = [load_style(n) for n in list_styles()]
    world, _ = world_model(sc, refine_styles=styles)  # what ExpertPolicy plans on
    models = {"world": world}
    if any(f[1] == "explore" for f in fits):
        models["explore"], _ = world_model(sc)  # exploration table only (shared cache with the world model)
    names = list(world.feature_names)
    rows: list[dict] = []
    # repeat-major, and the report rewritten after every repeat: an interrupted run leaves complete repeats
    for rep in range(args.repeats):
        for st in styles:
            w = np.array([st.weights.get(n, 0.0) for n in names])
            u_true = w / np.linalg.norm(w)
            df = collect(sc, ExpertPolicy(world, st.weights), episodes=args.episodes, seed=50_000 + 100 * rep,
                         style=st.name)
            for fname, mdp_kind, q, prior, alpha in fits:
                model = models[mdp_kind]
                demos = to_demonstrations(df, model.disc)
                res = fit_bayesian(model.mdp, demos, prior=prior, chains=2, samples=args.samples, warmup=warmup,
                                   sampler="hmc", seed=rep, compute_map=False, q=q, alpha=alpha)
                W = res.samples[names].to_numpy()
                U = W / np.linalg.norm(W, axis=1, keepdims=True)  # per draw: the interval is of the unit vector
                lo, hi = np.quantile(U, [0.05, 0.95], axis=0)
                raw_lo = np.array([res.summary["weights"][n]["lo"] for n in names])
                raw_hi = np.array([res.summary["weights"][n]["hi"] for n in names])
                a = res.summary["alpha"] if alpha is None else {"mean": alpha, "lo": alpha, "hi": alpha}
                row = {"fit": fname, "style": st.name, "repeat": rep,
                       "n_decisions": int(sum((x >= 0).sum() for x in demos.actions)),
                       "true_unit": u_true.tolist(), "mean_unit": U.mean(axis=0).tolist(), "lo": lo.tolist(),
                       "hi": hi.tolist(), "cover": [bool(lo[k] <= u_true[k] <= hi[k]) for k in range(len(names))],
                       "cover_raw": [bool(raw_lo[k] <= w[k] <= raw_hi[k]) for k in range(len(names))],
                       "cosine": cosine(res.reward.weights, w), "alpha": a["mean"], "alpha_lo": a["lo"],
                       "alpha_hi": a["hi"], "norm_mean": float(np.linalg.norm(W, axis=1).mean()),
                       "max_rhat": res.summary["max_rhat"], "min_ess": res.summary["min_ess"],
                       "excluded": res.summary["excluded"], "seconds": res.summary["seconds"]}
                rows.append(row)
                print(fname, st.name, rep, "cover", row["cover"], "cos", round(row["cosine"], 3), "alpha",
                      round(a["mean"], 2), "|w|", round(row["norm_mean"], 2), "rhat", round(row["max_rhat"], 3),
                      f"{row['seconds']:.0f}s", flush=True)
        report(args, fits, styles, names, models, rows, rep + 1, warmup, t0)


def report(args: argparse.Namespace, fits: list, styles: list, names: list[str], models: dict, rows: list[dict],
           repeats_done: int, warmup: int, t0: float) -> None:
    """Coverage tables over the repeats done so far; writes bench/results/<out>.{json,md}."""
    summary = {}
    for fname, mdp_kind, q, prior, alpha in fits:
        rs = [r for r in rows if r["fit"] == fname]
        cov = np.array([r["cover"] for r in rs])
        cov_raw = np.array([r["cover_raw"] for r in rs])
        summary[fname] = {
            "mdp": mdp_kind, "q": q, "prior": prior, "alpha_fixed": alpha, "n_intervals": int(cov.size),
            "coverage_unit": float(cov.mean()), "se_unit": _se(float(cov.mean()), cov.size),
            "coverage_raw": float(cov_raw.mean()), "se_raw": _se(float(cov_raw.mean()), cov_raw.size),
            "coverage_by_feature": dict(zip(names, cov.mean(axis=0).tolist())),
            "alpha_covers_1": float(np.mean([r["alpha_lo"] <= 1.0 <= r["alpha_hi"] for r in rs])),
            "alpha_mean": float(np.mean([r["alpha"] for r in rs])),
            "cosine_by_style": {st.name: float(np.mean([r["cosine"] for r in rs if r["style"] == st.name]))
                                for st in styles},
            "max_rhat": float(max(r["max_rhat"] for r in rs)), "median_min_ess": float(np.median([r["min_ess"] for r in rs])),
            "fits_with_excluded_chains": int(sum(bool(r["excluded"]) for r in rs)),
        }
    out = {"settings": vars(args), "repeats_done": repeats_done, "features": names, "rows": rows, "summary": summary,
           "wall_seconds": time.time() - t0, "machine": machine(),
           "mdp": {k: m.describe() for k, m in models.items()}}
    cmd = (f"bench/bayes_highway.py --scenario {args.scenario} --repeats {args.repeats} --episodes {args.episodes} "
           f"--samples {args.samples}" + (f" --warmup {args.warmup}" if args.warmup is not None else "")
           + f" --fits {' '.join(args.fits)} --out {args.out}")
    lines = ["| fit (MDP / Q / prior) | coverage of unit weights | s.e. | intervals | coverage of raw weights | "
             "alpha (mean) | alpha's interval covers 1 | cosine cautious / keep-right / speedy | max R-hat |",
             "|---|---|---|---|---|---|---|---|---|"]
    for fname, s in summary.items():
        cs = " / ".join(f"{v:.2f}" for v in s["cosine_by_style"].values())
        lines.append(f"| {fname} | **{s['coverage_unit']:.3f}** | {s['se_unit']:.3f} | {s['n_intervals']} | "
                     f"{s['coverage_raw']:.3f} | "
                     + (f"fixed {s['alpha_fixed']:g} | - | " if s["alpha_fixed"] is not None else
                        f"{s['alpha_mean']:.2f} | {s['alpha_covers_1']:.2f} | ") + f"{cs} | "
                     f"{s['max_rhat']:.3f} |")
    feat = ["| fit | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for fname, s in summary.items():
        feat.append(f"| {fname} | " + " | ".join(f"{s['coverage_by_feature'][n]:.2f}" for n in names) + " |")
    first = fits[0][0]
    ex = ["| style | weight | true (unit) | posterior mean (unit) | 90 % interval | covered |",
          "|---|---|---|---|---|---|"]
    for r in (r for r in rows if r["repeat"] == 0 and r["fit"] == first):
        for k, n in enumerate(names):
            ex.append(f"| {r['style']} | {n} | {r['true_unit'][k]:+.3f} | {r['mean_unit'][k]:+.3f} | "
                      f"[{r['lo'][k]:+.3f}, {r['hi'][k]:+.3f}] | {'yes' if r['cover'][k] else 'no'} |")
    desc = {k: f"{m.mdp.n_states} states" for k, m in models.items()}
    md = (f"# Bayesian IRL on highway-env experts: per-style posteriors and calibration\n\n`{cmd}`\n\n"
          f"Scenario `{args.scenario}`; driving MDPs: " + ", ".join(f"{k} {v}" for k, v in desc.items()) +
          f". {args.episodes} expert episodes per style and repeat ({len(styles)} styles x {repeats_done} repeats"
          + (f" of the {args.repeats} asked for" if repeats_done < args.repeats else "") + ", "
          f"the same demonstrations for every fit); HMC 2 chains x {args.samples} draws after {warmup} warm-up, "
          "alpha inferred (log-normal prior) unless the fit fixes it (`alpha=1`). MDP `world`: the model the experts planned on; `explore`: estimated "
          "from the exploration table only.\n\n" + "\n".join(lines) +
          "\n\nCoverage per feature (unit-normalised weights):\n\n" + "\n".join(feat) +
          f"\n\nRepeat 0 of `{first}`, weights normalised to unit length:\n\n" + "\n".join(ex) +
          f"\n\nWall time {out['wall_seconds']:.0f} s.\n")
    write_result(args.out, out, md)
    print(md, flush=True)


if __name__ == "__main__":
    main()
