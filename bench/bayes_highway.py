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

*Data configurations* (``--data SOURCE:TRUTH``) say where the demonstrations come from:

* ``SOURCE``: ``sim`` -- the experts drive highway-env; ``mdp`` -- the experts' soft-optimal policy is rolled out
  *inside* the world model (start states from its ``p0``, next states drawn from its ``P``, an episode ends at
  the crashed state or after the highway-env episode's number of decisions), which separates the sampler and
  likelihood from the simulator;
* ``TRUTH``: ``styles`` -- the three styles' known weights; ``prior`` -- one weight vector per style slot drawn
  from ``--truth-prior`` (default: the first fit's prior). Only with the truth drawn from the very prior the
  fit uses are 90 % intervals guaranteed to cover 90 % of the time (averaged over the prior).

    nice .venv/bin/python bench/bayes_highway.py --repeats 3 --fits world/soft/gaussian:0,10 explore/soft/gaussian:0,10/alpha=1
    nice .venv/bin/python bench/bayes_highway.py --data mdp:prior sim:prior --fits world/soft/gaussian:0,3/alpha=1
    nice .venv/bin/python bench/bayes_highway.py --quick   # scenario tiny, 1 style, 1 repeat, 2 episodes, 12 draws

Writes bench/results/<out>.{json,md}; ``--quick`` writes only bench/results/quick/bayes_highway.json (its world
model explored afresh in a temporary cache, so its time compares between runs).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from bayes_common import machine, write_result

from drive_irl.irl.bayesian import fit_bayesian, parse_prior
from drive_irl.irl.maxent import Demonstrations
from drive_irl.mdp.driving import DrivingMDP, to_demonstrations
from drive_irl.reward import cosine
from drive_irl.sources.highway import (ExpertPolicy, collect, list_styles, load_scenario, load_style, make_env,
                                       world_model)


def _se(p: float, n: int) -> float:
    return float(np.sqrt(p * (1 - p) / n)) if n else float("nan")


class LoggedExpert(ExpertPolicy):
    """An :class:`ExpertPolicy` that records the state index and action of every decision it takes."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.decisions: list[tuple[int, int]] = []

    def __call__(self, row, rng: np.random.Generator) -> int:
        a = super().__call__(row, rng)
        self.decisions.append((self.model.disc.encode_row(row), a))
        return a


def pairing_mismatches(expert: LoggedExpert, demos: Demonstrations) -> int:
    """Decisions whose recorded (state, action) differ from what the expert saw and chose (should be 0).

    The episodes are recorded in the order they were driven, so the demonstrations' decisions (action >= 0), in
    order, must be exactly the expert's log.
    """
    got = [(int(s), int(a)) for ss, aa in zip(demos.states, demos.actions) for s, a in zip(ss, aa) if a >= 0]
    if len(got) != len(expert.decisions):
        return max(len(got), len(expert.decisions))
    return sum(g != e for g, e in zip(got, expert.decisions))


def gaussian_coverage(mdp, w: np.ndarray, demos: Demonstrations, prior_sd: float, prior_loc: float = 0.0,
                      level: float = 0.9) -> tuple[np.ndarray, np.ndarray]:
    """What a 90 % interval of each raw weight covers at the fixed truth ``w`` if the posterior were Gaussian.

    The soft-Q likelihood (alpha = 1) is replaced by its quadratic approximation at the truth: Fisher
    information ``I = sum_s N_s Cov_{pi(.|s)}[dQ_soft(s, .)/dw]`` of the demonstrated states, with
    ``dQ/dw = phi + gamma P Phi_V`` and ``Phi_V = (I - gamma P_pi)^-1 phi_pi`` (the soft policy's discounted
    feature expectations). In that linear-Gaussian model the posterior mean is ``M w_hat + (I + T)^-1 T mu`` with
    ``M = (I + T)^-1 I``, ``T`` the prior precision and ``w_hat ~ N(w, I^-1)``, so the frequentist coverage of
    the equal-tailed interval has a closed form. It shows how far the prior pulls at this truth: a weight whose
    posterior sd is close to the prior's is decided by the prior, and a truth in the prior's tail is then missed.

    Returns
    -------
    (posterior sd, predicted coverage), each of shape (K,).
    """
    from scipy.stats import norm

    from drive_irl.mdp.tabular import soft_value_iteration

    S, A, K = mdp.n_states, mdp.n_actions, mdp.n_features
    P = mdp.dense_P().reshape(S, A, S)
    pi = soft_value_iteration(mdp, mdp.reward(w), tol=1e-12).pi
    phi_v = np.linalg.solve(np.eye(S) - mdp.discount * np.einsum("sa,sat->st", pi, P),
                            np.einsum("sa,sak->sk", pi, mdp.features))
    dq = mdp.features + mdp.discount * np.einsum("sat,tk->sak", P, phi_v)
    n = np.zeros(S)
    for ss, aa in zip(demos.states, demos.actions):
        np.add.at(n, ss[aa >= 0], 1.0)
    d = dq - np.einsum("sa,sak->sk", pi, dq)[:, None, :]
    info = np.einsum("s,sa,sak,sal->kl", n, pi, d, d)
    T = np.eye(K) / prior_sd**2
    post = np.linalg.inv(info + T)
    M = post @ info
    bias = M @ w + post @ T @ np.full(K, prior_loc) - w
    sd_mean = np.sqrt(np.diag(M @ np.linalg.pinv(info) @ M.T))
    sd_post = np.sqrt(np.diag(post))
    h = norm.ppf(0.5 + level / 2) * sd_post
    with np.errstate(divide="ignore", invalid="ignore"):
        cover = np.where(sd_mean > 0, norm.cdf((h - bias) / sd_mean) - norm.cdf((-h - bias) / sd_mean),
                         (np.abs(bias) <= h).astype(float))
    return sd_post, cover


def mdp_demonstrations(model: DrivingMDP, pi: np.ndarray, *, episodes: int, horizon: int,
                       rng: np.random.Generator) -> Demonstrations:
    """Roll a policy out inside a driving MDP, the way highway-env episodes are recorded.

    Parameters
    ----------
    model : DrivingMDP
    pi : numpy.ndarray, shape (S, A)
        Policy (rows sum to 1).
    episodes, horizon : int
        Episodes, and decisions per episode at most; an episode also ends when it reaches the crashed state.
    rng : numpy.random.Generator

    Returns
    -------
    Demonstrations
        One sequence per episode; its last state (crashed, or the state after the last decision) has action -1,
        like the last row of a recorded episode.
    """
    mdp = model.mdp
    S, A = mdp.n_states, mdp.n_actions
    P = mdp.dense_P().reshape(S, A, S)
    states, actions = [], []
    for _ in range(episodes):
        s = int(rng.choice(S, p=mdp.p0))
        ss, aa = [], []
        for _ in range(horizon):
            if s == model.disc.crashed:
                break
            a = int(rng.choice(A, p=pi[s]))
            ss.append(s)
            aa.append(a)
            s = int(rng.choice(S, p=P[s, a]))
        states.append(np.array(ss + [s]))
        actions.append(np.array(aa + [-1]))
    return Demonstrations(states, actions)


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
    ap.add_argument("--data", nargs="+", default=["sim:styles"],
                    help="data configurations SOURCE:TRUTH with SOURCE in {sim, mdp} (highway-env, or rollouts inside "
                         "the world model) and TRUTH in {styles, prior} (the styles' weights, or draws from "
                         "--truth-prior)")
    ap.add_argument("--truth-prior", default=None, help="prior of the drawn truths (default: the first fit's prior)")
    ap.add_argument("--gaussian-only", action="store_true",
                    help="no sampling: only the coverage a Gaussian posterior would have at the truth (fast)")
    ap.add_argument("--out", default="bayes_highway")
    ap.add_argument("--styles", default=None, help="comma-separated style names (default: every shipped style)")
    ap.add_argument("--quick", action="store_true",
                    help="scenario tiny, style cautious, 1 repeat, 2 episodes, 12 draws per "
                         "chain after 12 warm-up, a world model from 4 + 2 episodes, a fresh temporary cache; writes only "
                         "bench/results/quick/bayes_highway.json")
    args = ap.parse_args()
    if args.quick:  # the same pipeline (world model, experts in highway-env, HMC) on tiny settings
        if args.gaussian_only:
            ap.error("--quick samples: it takes no --gaussian-only")
        # 12 draws after 12 warm-up per chain: the chains' MDP solves are nearly all of the quick run's time
        args.scenario, args.styles, args.repeats, args.episodes, args.samples, args.warmup = "tiny", "cautious", 1, 2, 12, 12
        from quick import cpu_seconds, fresh_cache, write_quick

        c0 = cpu_seconds()
        with fresh_cache():
            out = run(args)
        s = next(iter(out["summary"].values()))  # the first (data, fit): sim:styles world/soft/gaussian:0,10
        m = {"wall_s": out["wall_seconds"], "cpu_s": cpu_seconds() - c0, "coverage_unit": s["coverage_unit"],
             "coverage_raw": s["coverage_raw"], "alpha_mean": s["alpha_mean"], "max_rhat": s["max_rhat"],
             "pairing_mismatches": float(s["pairing_mismatches"] or 0)}
        m |= {f"cosine_{k}": v for k, v in s["cosine_by_style"].items()}
        write_quick("bayes_highway", m, lower_is_better={
            k: k in ("wall_s", "cpu_s", "max_rhat", "pairing_mismatches") for k in m},
            settings={"scenario": "tiny", "styles": args.styles, "repeats": 1, "episodes": 2, "samples": 12, "warmup": 12,
                      "world_model": {"episodes": 4, "refine_episodes": 2}})
        return
    run(args)


def run(args: argparse.Namespace) -> dict:
    """The experiment of ``args``; returns the last report's content (written unless ``args.quick``)."""
    data = [tuple(d.split(":")) for d in args.data]
    if any(len(d) != 2 or d[0] not in ("sim", "mdp") or d[1] not in ("styles", "prior") for d in data):
        raise SystemExit(f"bad data configuration in {args.data}: expected sim|mdp : styles|prior")
    fits = []
    for f in args.fits:
        parts = f.split("/")
        mdp_kind, q, prior = parts[:3]
        alpha = None if len(parts) < 4 or parts[3] == "infer" else float(parts[3].removeprefix("alpha="))
        if len(parts) not in (3, 4) or mdp_kind not in ("world", "explore") or q not in ("hard", "soft"):
            raise SystemExit(f"bad fit configuration {f!r}: expected world|explore / hard|soft / PRIOR [/ alpha=A]")
        fits.append((f, mdp_kind, q, prior, alpha))
    warmup = args.warmup if args.warmup is not None else args.samples // 2
    truth_prior = parse_prior(args.truth_prior or fits[0][3])
    t0 = time.time()
    sc = load_scenario(args.scenario)
    styles = [load_style(n) for n in (args.styles.split(",") if args.styles else list_styles())]
    # what ExpertPolicy plans on; --quick: 4 exploratory + 2 refining episodes (the scenario's default exploration
    # and 8 per style were most of the quick run's time)
    wm_kw = {"episodes": 4, "refine_episodes": 2} if args.quick else {}
    world, _ = world_model(sc, refine_styles=styles, **wm_kw)
    models = {"world": world}
    if any(f[1] == "explore" for f in fits):
        models["explore"], _ = world_model(sc, **{k: v for k, v in wm_kw.items() if k == "episodes"})  # exploration table only (shared cache with the world model)
    names = list(world.feature_names)
    u = make_env(sc).unwrapped  # decisions per highway-env episode, for the in-MDP rollouts
    horizon = int(u.config.get("duration", 40) * u.config.get("policy_frequency", 1))
    rows: list[dict] = []
    out: dict = {}
    # repeat-major, and the report rewritten after every repeat: an interrupted run leaves complete repeats
    for rep in range(args.repeats):
        for (source, truth), (j, st) in ((d, js) for d in data for js in enumerate(styles)):
            if truth == "styles":
                w, label = np.array([st.weights.get(n, 0.0) for n in names]), st.name
            else:  # one draw per style slot, the same draws for either source
                w, label = truth_prior.sample(np.random.default_rng([70_000, rep, j]), len(names)), f"prior-{j}"
            u_true = w / np.linalg.norm(w)
            expert = LoggedExpert(world, w)
            if source == "sim":
                df = collect(sc, expert, episodes=args.episodes, seed=50_000 + 100 * rep, style=label)
                mismatches = pairing_mismatches(expert, to_demonstrations(df, world.disc))
            else:
                mdp_demos = mdp_demonstrations(world, expert.pi, episodes=args.episodes, horizon=horizon,
                                               rng=np.random.default_rng([60_000, rep, j, int(truth == "prior")]))
            for fname, mdp_kind, q, prior, alpha in fits:
                model = models[mdp_kind]
                if source == "sim":
                    demos = to_demonstrations(df, model.disc)
                elif mdp_kind == "world":
                    demos = mdp_demos
                else:
                    raise SystemExit("in-MDP data (mdp:...) are states of the world model: fit them with world/...")
                if args.gaussian_only:
                    pr = parse_prior(prior)
                    sd_g, cov_g = gaussian_coverage(model.mdp, w, demos, pr.scale, pr.loc)
                    rows.append({"data": f"{source}:{truth}", "fit": fname, "style": label, "repeat": rep,
                                 "n_decisions": int(sum((x >= 0).sum() for x in demos.actions)), "true": w.tolist(),
                                 "gaussian_sd": sd_g.tolist(), "gaussian_cover_raw": cov_g.tolist()})
                    continue
                res = fit_bayesian(model.mdp, demos, prior=prior, chains=2, samples=args.samples, warmup=warmup,
                                   sampler="hmc", seed=rep, compute_map=False, q=q, alpha=alpha)
                W = res.samples[names].to_numpy()
                U = W / np.linalg.norm(W, axis=1, keepdims=True)  # per draw: the interval is of the unit vector
                lo, hi = np.quantile(U, [0.05, 0.95], axis=0)
                raw_lo = np.array([res.summary["weights"][n]["lo"] for n in names])
                raw_hi = np.array([res.summary["weights"][n]["hi"] for n in names])
                a = res.summary["alpha"] if alpha is None else {"mean": alpha, "lo": alpha, "hi": alpha}
                pr = parse_prior(prior)
                if q == "soft" and pr.kind == "gaussian" and alpha in (None, 1.0):
                    sd_g, cov_g = gaussian_coverage(model.mdp, w, demos, pr.scale, pr.loc)
                else:
                    sd_g = cov_g = np.full(len(names), np.nan)
                row = {"data": f"{source}:{truth}", "fit": fname, "style": label, "repeat": rep,
                       "true": w.tolist(), "gaussian_sd": sd_g.tolist(), "gaussian_cover_raw": cov_g.tolist(),
                       "post_mean_raw": W.mean(axis=0).tolist(), "post_sd_raw": W.std(axis=0).tolist(),
                       "n_decisions": int(sum((x >= 0).sum() for x in demos.actions)),
                       "pairing_mismatches": mismatches if source == "sim" else None,
                       "true_unit": u_true.tolist(), "mean_unit": U.mean(axis=0).tolist(), "lo": lo.tolist(),
                       "hi": hi.tolist(), "cover": [bool(lo[k] <= u_true[k] <= hi[k]) for k in range(len(names))],
                       "cover_raw": [bool(raw_lo[k] <= w[k] <= raw_hi[k]) for k in range(len(names))],
                       "cosine": cosine(res.reward.weights, w), "alpha": a["mean"], "alpha_lo": a["lo"],
                       "alpha_hi": a["hi"], "norm_mean": float(np.linalg.norm(W, axis=1).mean()),
                       "max_rhat": res.summary["max_rhat"], "min_ess": res.summary["min_ess"],
                       "excluded": res.summary["excluded"], "seconds": res.summary["seconds"]}
                rows.append(row)
                print(f"{source}:{truth}", fname, label, rep, "n", row["n_decisions"], "mismatch",
                      row["pairing_mismatches"], "cover", row["cover"], "cos", round(row["cosine"], 3), "alpha",
                      round(a["mean"], 2), "|w|", round(row["norm_mean"], 2), "rhat", round(row["max_rhat"], 3),
                      f"{row['seconds']:.0f}s", flush=True)
        if args.gaussian_only:
            report_gaussian(args, names, rows, rep + 1)
        else:
            out = report(args, data, fits, styles, names, models, rows, rep + 1, warmup, t0, horizon, truth_prior)
    return out


def report_gaussian(args: argparse.Namespace, names: list[str], rows: list[dict], repeats_done: int) -> None:
    """``--gaussian-only``: the coverage a Gaussian posterior would have, per data and fit; no sampling."""
    lines = ["| data | fit | decisions (mean) | " + " | ".join(f"{n} sd / cover" for n in names) + " | all |",
             "|---|---|---|" + "---|" * (len(names) + 1)]
    summary = {}
    for key in dict.fromkeys((r["data"], r["fit"]) for r in rows):
        rs = [r for r in rows if (r["data"], r["fit"]) == key]
        sd, cov = np.mean([r["gaussian_sd"] for r in rs], axis=0), np.mean([r["gaussian_cover_raw"] for r in rs], axis=0)
        summary[" ".join(key)] = {"gaussian_sd": dict(zip(names, sd.tolist())),
                                  "gaussian_cover_raw": dict(zip(names, cov.tolist())), "all": float(cov.mean())}
        lines.append(f"| {key[0]} | {key[1]} | {np.mean([r['n_decisions'] for r in rs]):.0f} | "
                     + " | ".join(f"{a:.2f} / {c:.2f}" for a, c in zip(sd, cov)) + f" | {cov.mean():.3f} |")
    cmd = " ".join(["bench/bayes_highway.py", "--gaussian-only", "--repeats", str(args.repeats), "--episodes",
                    str(args.episodes), "--fits", *args.fits, "--data", *args.data, "--out", args.out])
    md = (f"# Bayesian IRL on highway-env experts: what a Gaussian posterior would cover at the truth\n\n`{cmd}`\n\n"
          f"No sampling: posterior sd of each raw weight from the Fisher information of the demonstrated states at "
          f"the true weights plus the prior, and the frequentist coverage of its 90 % interval at that truth "
          f"(`gaussian_coverage`), averaged over {repeats_done} repeats x the style slots.\n\n" + "\n".join(lines) + "\n")
    write_result(args.out, {"settings": vars(args), "repeats_done": repeats_done, "features": names, "rows": rows,
                            "summary": summary, "machine": machine()}, md)
    print(md, flush=True)


def report(args: argparse.Namespace, data: list, fits: list, styles: list, names: list[str], models: dict,
           rows: list[dict], repeats_done: int, warmup: int, t0: float, horizon: int, truth_prior) -> dict:
    """Coverage tables over the repeats done so far; writes bench/results/<out>.{json,md} (not with ``--quick``)
    and returns the JSON's content."""
    summary = {}
    for (source, truth), (fname, mdp_kind, q, prior, alpha) in ((d, f) for d in data for f in fits):
        key = f"{source}:{truth} {fname}"
        rs = [r for r in rows if r["fit"] == fname and r["data"] == f"{source}:{truth}"]
        if not rs:
            continue
        cov = np.array([r["cover"] for r in rs])
        cov_raw = np.array([r["cover_raw"] for r in rs])
        labels = sorted({r["style"] for r in rs}, key=[r["style"] for r in rs].index)
        summary[key] = {
            "data": f"{source}:{truth}", "n_fits": len(rs), "mdp": mdp_kind, "q": q, "prior": prior, "alpha_fixed": alpha, "n_intervals": int(cov.size),
            "coverage_unit": float(cov.mean()), "se_unit": _se(float(cov.mean()), cov.size),
            "coverage_raw": float(cov_raw.mean()), "se_raw": _se(float(cov_raw.mean()), cov_raw.size),
            "coverage_by_feature": dict(zip(names, cov.mean(axis=0).tolist())),
            "coverage_raw_by_feature": dict(zip(names, cov_raw.mean(axis=0).tolist())),
            "gaussian_cover_raw": float(np.mean([r.get("gaussian_cover_raw", np.nan) for r in rs])),
            "gaussian_cover_raw_by_feature": dict(zip(names, np.mean(
                [r.get("gaussian_cover_raw", [np.nan] * len(names)) for r in rs], axis=0).tolist())),
            "alpha_covers_1": float(np.mean([r["alpha_lo"] <= 1.0 <= r["alpha_hi"] for r in rs])),
            "alpha_mean": float(np.mean([r["alpha"] for r in rs])),
            "cosine_by_style": {lab: float(np.mean([r["cosine"] for r in rs if r["style"] == lab]))
                                for lab in labels},
            "max_rhat": float(max(r["max_rhat"] for r in rs)), "median_min_ess": float(np.median([r["min_ess"] for r in rs])),
            "fits_with_excluded_chains": int(sum(bool(r["excluded"]) for r in rs)),
            "pairing_mismatches": (None if source != "sim" else
                                   int(sum(r.get("pairing_mismatches") or 0 for r in rs))),
        }
    out = {"settings": vars(args), "repeats_done": repeats_done, "features": names, "rows": rows, "summary": summary,
           "wall_seconds": time.time() - t0, "machine": machine(),
           "mdp": {k: m.describe() for k, m in models.items()}}
    cmd = (f"bench/bayes_highway.py --scenario {args.scenario} --repeats {args.repeats} --episodes {args.episodes} "
           f"--samples {args.samples}" + (f" --warmup {args.warmup}" if args.warmup is not None else "")
           + f" --fits {' '.join(args.fits)} --data {' '.join(args.data)}"
           + (f" --truth-prior {args.truth_prior}" if args.truth_prior else "")
           + (f" --styles {args.styles}" if args.styles else "") + f" --out {args.out}")
    lines = ["| data (source:truth) | fit (MDP / Q / prior) | coverage of unit weights | s.e. | intervals | fits | "
             "coverage of raw weights | alpha (mean) | alpha's interval covers 1 | cosine per style slot | max R-hat |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for key, s in summary.items():
        fname = key.split(" ", 1)[1]
        cs = " / ".join(f"{v:.2f}" for v in s["cosine_by_style"].values())
        lines.append(f"| {s['data']} | {fname} | **{s['coverage_unit']:.3f}** | {s['se_unit']:.3f} | "
                     f"{s['n_intervals']} | {s['n_fits']} | "
                     f"{s['coverage_raw']:.3f} | "
                     + (f"fixed {s['alpha_fixed']:g} | - | " if s["alpha_fixed"] is not None else
                        f"{s['alpha_mean']:.2f} | {s['alpha_covers_1']:.2f} | ") + f"{cs} | "
                     f"{s['max_rhat']:.3f} |")
    feat = ["| data | fit | " + " | ".join(names) + " |", "|---|---|" + "---|" * len(names)]
    for key, s in summary.items():
        feat.append(f"| {s['data']} | {key.split(' ', 1)[1]} | " + " | ".join(f"{s['coverage_by_feature'][n]:.2f}" for n in names) + " |")
    raw = ["| data | fit | " + " | ".join(names) + " | all |", "|---|---|" + "---|" * (len(names) + 1)]
    for key, s in summary.items():
        raw.append(f"| {s['data']} | {key.split(' ', 1)[1]} | " + " | ".join(
            f"{s['coverage_raw_by_feature'][n]:.2f} ({s['gaussian_cover_raw_by_feature'][n]:.2f})" for n in names)
            + f" | {s['coverage_raw']:.3f} ({s['gaussian_cover_raw']:.3f}) |")
    first = fits[0][0]
    ex = ["| style | weight | true (unit) | posterior mean (unit) | 90 % interval | covered |",
          "|---|---|---|---|---|---|"]
    first_data = f"{data[0][0]}:{data[0][1]}"
    for r in (r for r in rows if r["repeat"] == 0 and r["fit"] == first and r["data"] == first_data):
        for k, n in enumerate(names):
            ex.append(f"| {r['style']} | {n} | {r['true_unit'][k]:+.3f} | {r['mean_unit'][k]:+.3f} | "
                      f"[{r['lo'][k]:+.3f}, {r['hi'][k]:+.3f}] | {'yes' if r['cover'][k] else 'no'} |")
    desc = {k: f"{m.mdp.n_states} states" for k, m in models.items()}
    sim_rows = [r for r in rows if r.get("pairing_mismatches") is not None and r["fit"] == fits[0][0]]
    n_mis, n_sim = sum(r["pairing_mismatches"] for r in sim_rows), sum(r["n_decisions"] for r in sim_rows)
    md = (f"# Bayesian IRL on highway-env experts: per-style posteriors and calibration\n\n`{cmd}`\n\n"
          f"Scenario `{args.scenario}`; driving MDPs: " + ", ".join(f"{k} {v}" for k, v in desc.items()) +
          f". {args.episodes} expert episodes per style slot and repeat ({len(styles)} slots x {repeats_done} repeats"
          + (f" of the {args.repeats} asked for" if repeats_done < args.repeats else "") + ", "
          f"the same demonstrations for every fit). Data `sim`: driven in highway-env; `mdp`: rolled out inside the "
          f"world model (at most {horizon} decisions per episode). Truth `styles`: the styles' weights; `prior`: drawn "
          f"from {truth_prior.describe()}. HMC 2 chains x {args.samples} draws after {warmup} warm-up, "
          "alpha inferred (log-normal prior) unless the fit fixes it (`alpha=1`). MDP `world`: the model the experts planned on; `explore`: estimated "
          "from the exploration table only.\n\n" + "\n".join(lines) +
          (f"\n\nState-action pairing of the highway-env demonstrations: {n_mis} of {n_sim} recorded decisions differ "
           "from the state index and action the expert used (`pairing_mismatches`)." if n_sim else "") +
          "\n\nCoverage per feature (unit-normalised weights):\n\n" + "\n".join(feat) +
          "\n\nCoverage per feature of the raw weights, measured (in brackets: what a Gaussian posterior would cover "
          "at the truth, from the Fisher information of the demonstrated states, `gaussian_coverage`):\n\n"
          + "\n".join(raw) +
          f"\n\nRepeat 0 of `{first_data} {first}`, weights normalised to unit length:\n\n" + "\n".join(ex) +
          f"\n\nWall time {out['wall_seconds']:.0f} s.\n")
    if not args.quick:
        write_result(args.out, out, md)
    print(md, flush=True)
    return out


if __name__ == "__main__":
    main()
