"""Driver preferences from passive recordings (issue 18): sampled-trajectory MaxEnt against the driving MDP.

1. ``sumo``: ``collect sumo`` of the shipped motorway (vTypes speedy / cautious / keep-right; no exploration), fit
   per style with ``--method maxent`` (transitions from every vehicle, shared), with ``maxent`` in the passive
   configuration (``PASSIVE_MDP``, ``fit --passive``: ``--objective visitation --closing --open-speed-ends --l2
   auto``) and with
   ``--method sampled``; do the
   weights order the styles as their vTypes do (speed: speedy > keep-right > cautious by speedFactor 1.25 / 1.0 /
   0.85; headway: cautious > keep-right > speedy by tau 2.2 / 1.2 / 0.6; right_lane: keep-right highest)?
2. ``highway``: a highway-env recording of IDM/MOBIL vehicles with two parameter sets (``hurried``: target speed
   30 m/s, time headway 0.8 s, politeness 0; ``calm``: 22 m/s, 2.0 s, 0.5), every vehicle recorded once per
   second; same fits (and ``--open-speed-ends``), same question (speed: hurried higher; headway: calm higher).
3. ``real``: the CommonRoad NGSIM / A9 scenes (``../shared/data/real/commonroad-ngsim/``), one table, held-out
   vehicles (``--holdout 0.3``, seeds 0-9): log-likelihood per decision of learned / BC / marginal and, for
   sampled, FDE [m] of learned / constant velocity / IDM, mean over seeds (sampled, maxent, maxent passive); the paired differences learned - BC
   and learned - marginal with a 95% t-interval over the seeds (the seeds' test sets overlap: the interval is
   if anything too narrow).
4. ``reall2``: ``sampled`` on the real scenes with ``--l2 auto`` (per split, cross-validated on the training
   vehicles) and a fixed 1e-2 for reference.
5. ``realmdp``: why the MDP route stays below BC on the real scenes: per discretisation of the driving MDP
   (default; closing flag; 3, 9, 15 speed bins), built from the training vehicles only, the held-out
   log-likelihood of maxent, BC, the marginal and ``state_freq`` -- the training vehicles' action frequencies in
   each discretised state (one pseudo-count per action spread as the marginal), i.e. the best stationary policy
   this state space can estimate from these vehicles, whatever the reward; and the share of test decisions in
   states no training vehicle visited.
6. ``headway``: why ``sampled`` once ordered the highway-env styles' headway wrongly: per headway clip (the
   headway feature is ``min(gap / v, clip) / clip``), on the highway-env recording and the 95-vehicle motorway
   slice, each style's headway weight with its standard error and its correlation with the ttc and speed
   weights (from the inverse Fisher information at the optimum: the Laplace posterior), and the summed
   log-likelihood per decision that ``--headway-clip auto`` maximises.
7. ``bayes``: the MDP route's ``--method bayesian`` beside ``maxent`` on the 95-vehicle motorway slice
   (``tests/data/motorway_slice_sumo.parquet``): posterior-mean weights, orders, and the passive-data flags
   (``passive``, ``unsupported_weights``) of each.

    nice .venv/bin/python bench/bench_real_recordings.py             # bench/results/real_recordings.{json,md}
    nice .venv/bin/python bench/bench_real_recordings.py --quick     # tiny motorway, fewer episodes and seeds
    nice .venv/bin/python bench/bench_real_recordings.py --part real
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from drive_irl.fitting import fit_table  # noqa: E402
from drive_irl.schema import coerce, complete, read_table, validate, write_table  # noqa: E402

RESULTS = ROOT / "bench" / "results"
REAL = ROOT.parent / "shared" / "data" / "real" / "commonroad-ngsim"
if not REAL.exists():
    REAL = Path("/work/shared/data/real/commonroad-ngsim")

HIGHWAY_STYLES = {
    "hurried": {"target_speed": 30.0, "TIME_WANTED": 0.8, "DISTANCE_WANTED": 3.0, "POLITENESS": 0.0},
    "calm": {"target_speed": 22.0, "TIME_WANTED": 2.0, "DISTANCE_WANTED": 8.0, "POLITENESS": 0.5},
}


def record_highway_traffic(*, episodes: int, seed: int = 0, steps: int = 40, vehicles: int = 30) -> pd.DataFrame:
    """Every IDM/MOBIL vehicle of highway-env episodes, once per second, styles drawn 50/50 per vehicle.

    The ego (style ``ego``, driving IDLE) is traffic only; its rows are dropped from the demonstrations by the
    caller. Lanes renumbered to 0 = rightmost, y flipped so that it grows to the left.
    """
    import gymnasium as gym
    import highway_env  # noqa: F401

    rows = []
    for ep in range(episodes):
        env = gym.make("highway-fast-v0", config={"lanes_count": 3, "vehicles_count": vehicles,
                                                  "vehicles_density": 1.2, "duration": steps,
                                                  "policy_frequency": 1, "simulation_frequency": 5})
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            env.reset(seed=seed + ep)
        u = env.unwrapped
        rng = np.random.default_rng(seed + ep)
        style = {}
        for v in u.road.vehicles:
            if v is u.vehicle:
                style[id(v)] = "ego"
                continue
            name = "hurried" if rng.random() < 0.5 else "calm"
            for k, val in HIGHWAY_STYLES[name].items():
                setattr(v, k, val)
            style[id(v)] = name
        names = {id(v): f"v{i}" for i, v in enumerate(u.road.vehicles)}
        for step in range(steps):
            for v in u.road.vehicles:
                lanes = len(u.road.network.all_side_lanes(v.lane_index))
                rows.append({"episode": ep, "vehicle": names.get(id(v), f"x{id(v)}"), "t": float(step),
                             "x": float(v.position[0]), "y": -float(v.position[1]), "speed": float(v.speed),
                             "heading": float(v.heading), "lane": int(lanes - 1 - v.lane_index[2]), "lanes": lanes,
                             "length": float(v.LENGTH), "crashed": bool(v.crashed),
                             "style": style.get(id(v), "calm")})
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                _, _, term, trunc, _ = env.step(1)  # IDLE
            if term or trunc:
                break
        env.close()
    return coerce(complete(pd.DataFrame(rows)))


#: the MDP route's configuration for passive recordings (``docs/real_recordings.md``): Ziebart's feature matching
#: from each vehicle's own start, the closing flag in the state, open speed-grid ends, L2 by cross-validation
PASSIVE_MDP = {"objective": "visitation", "closing": True, "open_speed_ends": True, "l2": "auto"}
#: bench method name -> (fit_table method, keyword arguments)
CONFIGS = {"maxent": ("maxent", {}), "maxent_open": ("maxent", {"open_speed_ends": True}),
           "maxent_passive": ("maxent", PASSIVE_MDP), "sampled": ("sampled", {})}


def method_label(method: str) -> str:
    if method.endswith("_passive"):
        return f"`{method.split('_')[0]}`, `--passive` (`--objective visitation --closing --open-speed-ends --l2 auto`)"
    return f"`{method.split('_')[0]}`" + (", `--open-speed-ends`" if method.endswith("_open") else "")


def weights(fits) -> dict:
    return {k: {n: round(v, 3) for n, v in f.reward.weight_dict().items()} for k, f in fits.items()}


def mdp_checks(fits) -> dict:
    """The MDP route's passive-data verdicts per group: speed_check (long-run speeds) and unsupported_weights."""
    out = {}
    for k, f in fits.items():
        if "speed_check" in f.extra:
            out[k] = {**f.extra["speed_check"], "unsupported_weights": f.extra.get("unsupported_weights", [])}
    return out


def check_order(w: dict, orders: list[tuple[str, list[str]]]) -> dict:
    """For each (feature, styles from highest to lowest expected), whether the weights are in that order."""
    out = {}
    for feat, styles in orders:
        vals = [w[s][feat] for s in styles]
        out[f"{feat}: {' > '.join(styles)}"] = bool(all(a > b for a, b in zip(vals, vals[1:])))
    return out


def part_sumo(quick: bool, *, cached: bool = True,
              methods: tuple[str, ...] = ("maxent", "maxent_passive", "sampled")) -> dict:
    from drive_irl.sources.sumo import run_sumo

    name = "tiny_motorway" if quick else "motorway"
    cache = ROOT / "runs" / "bench_real" / f"{name}.parquet"
    if not cached:  # --smoke: the recording is part of what is timed
        df = run_sumo(ROOT / "scenarios" / "sumo" / name / f"{name}.sumocfg")
    elif cache.exists():
        df = read_table(cache)
    else:
        df = run_sumo(ROOT / "scenarios" / "sumo" / name / f"{name}.sumocfg")
        write_table(df, cache)
    orders = [("speed", ["speedy", "keep-right", "cautious"]), ("headway", ["cautious", "keep-right", "speedy"]),
              ("right_lane", ["keep-right", "cautious"]), ("right_lane", ["keep-right", "speedy"])]
    res = {"scenario": name, "rows": len(df), "vehicles": int(df["vehicle"].nunique())}
    for method in methods:
        t = time.perf_counter()
        c = time.process_time()
        fits, model = fit_table(df, method=CONFIGS[method][0], group_by="style", **CONFIGS[method][1])
        w = weights(fits)
        res[method] = {"weights": w, "order": check_order(w, orders), "seconds": round(time.perf_counter() - t, 1),
                       "cpu_seconds": round(time.process_time() - c, 1),
                       "dynamics_from": next(iter(fits.values())).extra.get("dynamics_from")}
        if method != "sampled":
            res[method]["checks"] = mdp_checks(fits)
        if "headway_clip" in next(iter(fits.values())).extra:
            res[method]["headway_clip"] = next(iter(fits.values())).extra["headway_clip"]
        if method.endswith("_passive"):
            res[method]["l2_chosen"] = {k: f.extra["l2"]["chosen"] for k, f in fits.items()}
    return res


def part_highway(quick: bool) -> dict:
    df = record_highway_traffic(episodes=3 if quick else 12, seed=0)
    demos = df[df["style"] != "ego"]
    # the ego is traffic for the candidates, not a demonstrator: give it its own group and drop that group
    res = {"episodes": int(df["episode"].nunique()), "vehicles": int(demos.groupby(["episode", "vehicle"]).ngroups),
           "styles": HIGHWAY_STYLES}
    orders = [("speed", ["hurried", "calm"]), ("headway", ["calm", "hurried"])]
    for method in ("maxent", "maxent_open", "maxent_passive", "sampled"):
        t = time.perf_counter()
        c = time.process_time()
        fits, _ = fit_table(df, method=CONFIGS[method][0], group_by="style", **CONFIGS[method][1])
        fits.pop("ego", None)
        w = weights(fits)
        res[method] = {"weights": w, "order": check_order(w, orders), "seconds": round(time.perf_counter() - t, 1),
                       "cpu_seconds": round(time.process_time() - c, 1)}
        if method != "sampled":
            res[method]["checks"] = mdp_checks(fits)
        if "headway_clip" in next(iter(fits.values())).extra:
            res[method]["headway_clip"] = next(iter(fits.values())).extra["headway_clip"]
        if method.endswith("_passive"):
            res[method]["l2_chosen"] = {k: f.extra["l2"]["chosen"] for k, f in fits.items()}
    return res


def paired_interval(d: np.ndarray) -> dict:
    """Mean of paired differences ``d`` (one per seed) with its 95% t-interval and two-sided p-value."""
    from scipy import stats

    n = len(d)
    se = float(d.std(ddof=1) / np.sqrt(n)) if n > 1 else float("nan")
    half = float(stats.t.ppf(0.975, n - 1) * se) if n > 1 else float("nan")
    p = float(2 * stats.t.sf(abs(d.mean()) / se, n - 1)) if n > 1 and se > 0 else float("nan")
    return {"mean": round(float(d.mean()), 3), "ci95": [round(float(d.mean()) - half, 3),
                                                        round(float(d.mean()) + half, 3)], "p": round(p, 3)}


def laplace(cands, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Standard errors (K,) and correlations (K, K) of the weights from the inverse Fisher information
    ``sum_d Cov_P(f[d, .])`` at ``theta`` (the Laplace approximation of the posterior; L2 penalty included)."""
    from drive_irl.irl.sampled import candidate_probabilities

    p = candidate_probabilities(cands, theta)
    F = np.where(cands.valid[..., None], cands.features, 0.0)
    Fc = F - np.einsum("dc,dck->dk", p, F)[:, None]
    H = np.einsum("dc,dck,dcl->kl", p, Fc, Fc) + 1e-3 * len(F) * np.eye(len(theta))
    cov = np.linalg.inv(H)
    sd = np.sqrt(np.diag(cov))
    return sd, cov / np.outer(sd, sd)


def part_reall2(quick: bool) -> dict:
    """``sampled`` on the real scenes with ``l2="auto"`` (cross-validated on the training vehicles) and, for
    reference only (chosen with the test vehicles in view, so not a method), a fixed 1e-2."""
    df = real_table()
    seeds = range(2 if quick else 10)
    out: dict = {"seeds": list(seeds)}
    for l2 in ("auto", 1e-2):
        rows = []
        for s in seeds:
            fits, _ = fit_table(df, method="sampled", group_by=None, holdout=0.3, split_seed=s, l2=l2)
            f = fits["all"]
            rows.append({**f.extra["test"]["loglik_per_decision"],
                         "chosen": f.extra["l2"]["chosen"] if "l2" in f.extra else l2})
        tab = pd.DataFrame(rows)
        out[str(l2)] = {"chosen": [r["chosen"] for r in rows],
                        **{c: round(float(tab[c].mean()), 3) for c in ("learned", "bc", "marginal")},
                        "diff_bc": paired_interval((tab["learned"] - tab["bc"]).to_numpy()),
                        "diff_marginal": paired_interval((tab["learned"] - tab["marginal"]).to_numpy()),
                        "learned_ge_bc_seeds": int((tab["learned"] >= tab["bc"]).sum()),
                        "learned_gt_marginal_seeds": int((tab["learned"] > tab["marginal"]).sum())}
    return out


def part_headway(quick: bool) -> dict:
    from drive_irl.features.candidates import CandidateConfig, candidate_sets
    from drive_irl.irl.sampled import fit_sampled

    hw = record_highway_traffic(episodes=3 if quick else 12, seed=0)
    sumo = read_table(ROOT / "tests" / "data" / "motorway_slice_sumo.parquet")
    out = {}
    for name, df, styles, every in (("highway-env", hw, ["calm", "hurried"], 1.0),
                                    ("motorway slice", sumo, ["cautious", "keep-right", "speedy"], 2.0)):
        cands = candidate_sets(df, config=CandidateConfig(decision_every=every, headway_clip="auto"))
        feats = list(cands.config.features)
        h, t, v = feats.index("headway"), feats.index("ttc"), feats.index("speed")
        style = cands.rows["style"].astype(str).to_numpy()
        rows = []
        for clip in cands.config.clips():
            c = cands.with_headway_clip(clip)
            row: dict = {"clip_s": clip, "loglik": 0.0}
            for st in styles:
                sub = c.subset(style == st)
                r = fit_sampled(sub)
                sd, corr = laplace(sub, r.weights)
                row["loglik"] += r.diagnostics["loglik"] * len(sub)
                row[st] = {"headway": round(float(r.weights[h]), 2), "se": round(float(sd[h]), 2),
                           "corr_ttc": round(float(corr[h, t]), 2), "corr_speed": round(float(corr[h, v]), 2)}
            row["loglik"] = round(row["loglik"] / int(np.isin(style, styles).sum()), 4)
            row["order"] = bool(all(row[a]["headway"] > row[b]["headway"] for a, b in zip(styles, styles[1:])))
            rows.append(row)
        thw = (pd.to_numeric(df["gap"], errors="coerce") / df["speed"].clip(lower=0.1))
        out[name] = {"styles": styles, "by_clip": rows,
                     "median_headway_s": {st: round(float(thw[df["style"] == st].median()), 2) for st in styles},
                     "share_above_4s": {st: round(float((thw[df["style"] == st].fillna(np.inf) > 4).mean()), 2)
                                        for st in styles}}
    return out


def part_bayes(quick: bool) -> dict:
    df = read_table(ROOT / "tests" / "data" / "motorway_slice_sumo.parquet")
    orders = [("speed", ["speedy", "keep-right", "cautious"]), ("headway", ["cautious", "keep-right", "speedy"]),
              ("right_lane", ["keep-right", "cautious"]), ("right_lane", ["keep-right", "speedy"])]
    res = {"scenario": "motorway slice", "vehicles": int(df["vehicle"].nunique())}
    chain = {"samples": 200 if quick else 1000, "chains": 2}
    for method, kw in (("maxent", {}), ("bayesian", chain), ("maxent_open", {"open_speed_ends": True}),
                       ("bayesian_open", {**chain, "open_speed_ends": True})):
        t, c = time.perf_counter(), time.process_time()
        fits, _ = fit_table(df, method=method.split("_")[0], group_by="style", **kw)
        w = weights(fits)
        res[method] = {"weights": w, "order": check_order(w, orders), "seconds": round(time.perf_counter() - t, 1),
                       "cpu_seconds": round(time.process_time() - c, 1), "settings": kw,
                       "unsupported_weights": {k: f.extra.get("unsupported_weights", []) for k, f in fits.items()},
                       "forced_share_of_slower": {k: round(f.extra["passive"]["forced_share_of_slower"], 3)
                                                  for k, f in fits.items()},
                       "checks": mdp_checks(fits)}
    return res


def real_table() -> pd.DataFrame:
    from drive_irl.sources.commonroad import read_commonroad

    files = sorted(REAL.glob("*.xml"))
    return validate(coerce(pd.concat([read_commonroad(f, period=0.5, episode=i) for i, f in enumerate(files)],
                                     ignore_index=True)))


def part_realmdp(quick: bool) -> dict:
    from dataclasses import replace

    from drive_irl.evaluate.heldout import split_by_vehicle
    from drive_irl.fitting import discretisation_for
    from drive_irl.mdp.driving import build_driving_mdp
    from drive_irl.schema import ACTIONS

    df = real_table()
    idx = {a: i for i, a in enumerate(ACTIONS)}
    A = len(ACTIONS)
    base = discretisation_for(df)
    lo, hi = np.nanpercentile(df["speed"].to_numpy(float), [5, 95])

    def grid(n: int) -> tuple[float, ...]:
        return tuple(float(v) for v in np.round(np.linspace(lo, hi, n), 1))

    variants = {"default (5 speed bins)": {}, "closing flag": {"closing": True}, "3 speed bins": {"speeds": grid(3)},
                "9 speed bins": {"speeds": grid(9)}, "15 speed bins": {"speeds": grid(15)}}
    seeds = range(2 if quick else 10)
    out = {"seeds": list(seeds), "variants": {}}
    for name, kw in variants.items():
        rows = []
        for s in seeds:
            tr, te = split_by_vehicle(df, frac=0.3, seed=s)
            model = build_driving_mdp([tr], disc=replace(base, **kw))
            fits, _ = fit_table(tr, method="maxent", group_by=None, test=te, model=model)
            d_tr, d_te = (d[d["action"].notna() & ~d["crashed"].astype(bool)] for d in (tr, te))
            s_tr, s_te = model.disc.encode_table(d_tr), model.disc.encode_table(d_te)
            y_tr, y_te = (d["action"].map(idx).to_numpy(int) for d in (d_tr, d_te))
            m = (np.bincount(y_tr, minlength=A) + 1.0) / (len(y_tr) + A)
            cnt = np.zeros((int(max(s_tr.max(), s_te.max())) + 1, A))
            np.add.at(cnt, (s_tr, y_tr), 1.0)
            p = (cnt + A * m) / (cnt.sum(axis=1, keepdims=True) + A)
            q = np.maximum(p[s_te, y_te], 1e-6)
            rows.append({**fits["all"].extra["test"]["loglik_per_decision"], "state_freq": float(np.log(q).mean()),
                         "unseen_test_states": float((~np.isin(s_te, s_tr)).mean()),
                         "states_visited": int(len(np.unique(s_tr))), "states": int(model.mdp.n_states)})
        tab = pd.DataFrame(rows)
        out["variants"][name] = {**{c: round(float(tab[c].mean()), 3) for c in tab.columns},
                                 "learned_ge_bc_seeds": int((tab["learned"] >= tab["bc"]).sum()),
                                 "learned_gt_marginal_seeds": int((tab["learned"] > tab["marginal"]).sum())}
    return out


def part_real(quick: bool, *, seeds: int | None = None,
              methods: tuple[str, ...] = ("sampled", "maxent", "maxent_passive")) -> dict:
    files = sorted(REAL.glob("*.xml"))
    df = real_table()
    seeds = range(seeds or (2 if quick else 10))
    res = {"scenes": [f.name for f in files], "vehicles": int(df.groupby(["episode", "vehicle"]).ngroups),
           "rows": len(df), "period_s": 0.5, "holdout": 0.3, "seeds": list(seeds), "per_seed": {}}
    for method in methods:
        rows = []
        for s in seeds:
            fits, _ = fit_table(df, method=CONFIGS[method][0], group_by=None, holdout=0.3, split_seed=s,
                                **CONFIGS[method][1])
            t = fits["all"].extra["test"]
            row = {"seed": s, "decisions": t["decisions"], "vehicles": t["vehicles"],
                   **{f"ll_{k}": v for k, v in t["loglik_per_decision"].items()}}
            if "fde_m" in t:
                row.update({f"fde_{k}": v for k, v in t["fde_m"].items() if k != "horizon_s"})
            rows.append(row)
        tab = pd.DataFrame(rows)
        res["per_seed"][method] = rows
        res[method] = {c: round(float(tab[c].mean()), 3) for c in tab.columns if c != "seed"}
        for b in ("bc", "marginal"):
            res[method][f"diff_{b}"] = paired_interval((tab["ll_learned"] - tab[f"ll_{b}"]).to_numpy())
        res[method]["learned_ge_bc_seeds"] = int((tab["ll_learned"] >= tab["ll_bc"]).sum())
        res[method]["learned_gt_marginal_seeds"] = int((tab["ll_learned"] > tab["ll_marginal"]).sum())
        if "fde_learned" in tab:
            res[method]["fde_learned_lt_cv_seeds"] = int((tab["fde_learned"] < tab["fde_constant_velocity"]).sum())
            res[method]["fde_learned_lt_idm_seeds"] = int((tab["fde_learned"] < tab["fde_idm"]).sum())
    return res


def markdown(r: dict) -> str:
    lines = []
    for key, title in (("sumo", "SUMO"), ("highway", "highway-env IDM/MOBIL"), ("bayes", "MDP route, maxent and bayesian")):
        if key not in r:
            continue
        p = r[key]
        lines.append(f"### {title} ({p.get('scenario', '')} {p.get('vehicles', '')} vehicles)\n")
        for method in ("maxent", "maxent_open", "maxent_passive", "sampled", "bayesian", "bayesian_open"):
            if method not in p:
                continue
            w = p[method]["weights"]
            feats = list(next(iter(w.values())))
            label = method_label(method)
            lines.append(f"{label} ({p[method]['seconds']} s wall, {p[method].get('cpu_seconds', '?')} CPU s):\n")
            lines.append("| style | " + " | ".join(feats) + " |")
            lines.append("|---|" + "---|" * len(feats))
            for s, ws in sorted(w.items()):
                lines.append(f"| {s} | " + " | ".join(f"{ws[f]:+.2f}" for f in feats) + " |")
            lines.append("")
            lines.append("order as the parameters say: " + "; ".join(f"{k} {'yes' if v else 'NO'}"
                                                                      for k, v in p[method]["order"].items()))
            if "l2_chosen" in p[method]:
                lines.append("\nL2 penalty chosen by cross-validation: " + ", ".join(
                    f"{k} {v:g}" for k, v in sorted(p[method]["l2_chosen"].items())))
            if "headway_clip" in p[method]:
                lines.append(f"\nheadway clip chosen: {p[method]['headway_clip']['chosen_s']:g} s (mean log-likelihood "
                             "per decision by clip: " + ", ".join(f"{k} s {v:.4f}" for k, v in
                                                                  p[method]["headway_clip"]["loglik_per_decision_by_clip"].items()) + ")")
            if p[method].get("checks"):
                lines.append("\nspeed_check, long-run speed [m/s] in the shared world model of the learned policy / of "
                             "the group's own decisions (supported?); unsupported_weights: " + "; ".join(
                                 f"{k} {c['learned_long_run_m_s']:.1f} / {c['empirical_long_run_m_s']:.1f} "
                                 f"({'yes' if c['supported'] else 'NO'}) {c['unsupported_weights']}"
                                 for k, c in sorted(p[method]["checks"].items())))
            if "forced_share_of_slower" in p[method]:
                lines.append("\nforced share of SLOWER: " + ", ".join(
                    f"{k} {v:.0%}" for k, v in p[method]["forced_share_of_slower"].items()))
            lines.append("")
    if "headway" in r:
        for name, p in r["headway"].items():
            st = p["styles"]
            lines.append(f"### headway weight by clip, `sampled`, {name} (styles by desired headway, longest first)\n")
            lines.append("median time headway [s]: " + ", ".join(f"{s} {p['median_headway_s'][s]:.2f}" for s in st)
                         + "; share of rows above 4 s or without a leader: "
                         + ", ".join(f"{s} {p['share_above_4s'][s]:.0%}" for s in st) + "\n")
            lines.append("| clip [s] | loglik per decision | " + " | ".join(
                f"{s}: headway ± se (corr ttc, speed)" for s in st) + " | ordered |")
            lines.append("|---|---|" + "---|" * len(st) + "---|")
            for row in p["by_clip"]:
                lines.append(f"| {row['clip_s']:g} | {row['loglik']:.4f} | " + " | ".join(
                    f"{row[s]['headway']:+.2f} ± {row[s]['se']:.2f} ({row[s]['corr_ttc']:+.2f}, {row[s]['corr_speed']:+.2f})"
                    for s in st) + f" | {'yes' if row['order'] else 'NO'} |")
            lines.append("")
    if "reall2" in r:
        p = r["reall2"]
        lines.append(f"### sampled on the real scenes by L2 penalty ({len(p['seeds'])} seeds)\n")
        lines.append("| l2 | chosen per seed | loglik learned | bc | marginal | learned - bc [95% CI] | "
                     "learned - marginal [95% CI] | >= bc | > marginal |")
        lines.append("|---|---|---|---|---|---|---|---|---|")
        for k in ("auto", "0.01"):
            q = p[k]
            ci = lambda d: f"{d['mean']:+.3f} [{d['ci95'][0]:+.3f}, {d['ci95'][1]:+.3f}]"  # noqa: E731
            lines.append(f"| {k} | {', '.join(f'{c:g}' for c in q['chosen'])} | {q['learned']:.3f} | {q['bc']:.3f} | "
                         f"{q['marginal']:.3f} | {ci(q['diff_bc'])} | {ci(q['diff_marginal'])} | "
                         f"{q['learned_ge_bc_seeds']} | {q['learned_gt_marginal_seeds']} |")
        lines.append("")
    if "realmdp" in r:
        p = r["realmdp"]
        lines.append(f"### MDP route on the real scenes, by discretisation ({len(p['seeds'])} seeds, mean)\n")
        lines.append("| discretisation | states (visited in training) | unseen test states | loglik learned | "
                     "loglik state_freq | loglik marginal | loglik bc | learned >= bc | learned > marginal |")
        lines.append("|---|---|---|---|---|---|---|---|---|")
        for name, q in p["variants"].items():
            lines.append(f"| {name} | {q['states']:.0f} ({q['states_visited']:.0f}) | {q['unseen_test_states']:.0%} | "
                         f"{q['learned']:.3f} | {q['state_freq']:.3f} | {q['marginal']:.3f} | {q['bc']:.3f} | "
                         f"{q['learned_ge_bc_seeds']} | {q['learned_gt_marginal_seeds']} |")
        lines.append("")
    if "real" in r:
        p = r["real"]
        lines.append(f"### Real: CommonRoad NGSIM US-101 + A9 ({p['vehicles']} vehicles, holdout {p['holdout']}, "
                     f"{len(p['seeds'])} seeds)\n")
        lines.append("| method | test decisions | loglik learned | loglik bc | loglik marginal | FDE learned [m] | "
                     "FDE const. velocity [m] | FDE IDM [m] |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for m in (m for m in ("sampled", "maxent", "maxent_passive") if m in p):
            q = p[m]
            f = lambda k: f"{q[k]:.2f}" if k in q else "-"  # noqa: E731
            lines.append(f"| {method_label(m)} | {q['decisions']:.0f} | {q['ll_learned']:.3f} | {q['ll_bc']:.3f} | "
                         f"{q['ll_marginal']:.3f} | {f('fde_learned')} | {f('fde_constant_velocity')} | {f('fde_idm')} |")
        lines.append("")
        for m in (m for m in ("sampled", "maxent", "maxent_passive") if m in p):
            q = p[m]
            extra = (f", FDE below constant velocity in {q['fde_learned_lt_cv_seeds']}, below IDM in "
                     f"{q['fde_learned_lt_idm_seeds']}" if "fde_learned_lt_cv_seeds" in q else "")
            lines.append(f"- {m}: learned > marginal in {q['learned_gt_marginal_seeds']} of {len(p['seeds'])} seeds, "
                         f">= BC in {q['learned_ge_bc_seeds']}{extra}")
            for b in ("bc", "marginal"):
                d = q.get(f"diff_{b}")
                if d:
                    lines.append(f"  - learned - {b}: {d['mean']:+.3f} per decision, 95% CI [{d['ci95'][0]:+.3f}, "
                                 f"{d['ci95'][1]:+.3f}] over seeds, p = {d['p']:.3f}")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="tiny motorway, 3 highway-env episodes, 2 seeds")
    ap.add_argument("--smoke", action="store_true",
                    help="make bench-quick's run: the tiny motorway recorded and fitted by maxent, and the real part "
                         "with 1 seed, sampled; writes only bench/results/quick/real_recordings.json")
    ap.add_argument("--part", choices=["sumo", "highway", "real", "reall2", "realmdp", "headway", "bayes"], action="append",
                    help="run only these parts")
    a = ap.parse_args()
    if a.smoke:
        return smoke()
    parts = a.part or ["sumo", "highway", "real", "reall2", "realmdp", "headway", "bayes"]
    res = {}
    for p in parts:
        t = time.perf_counter()
        res[p] = {"sumo": part_sumo, "highway": part_highway, "real": part_real, "realmdp": part_realmdp,
                  "headway": part_headway, "bayes": part_bayes,
                  "reall2": part_reall2}[p](a.quick)
        print(f"{p}: {time.perf_counter() - t:.0f} s", flush=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    stem = "real_recordings" + ("_quick" if a.quick else "") + ("" if a.part is None else "_" + "_".join(parts))
    (RESULTS / f"{stem}.json").write_text(json.dumps(res, indent=1))
    md = markdown(res)
    (RESULTS / f"{stem}.md").write_text(md)
    print(md)


def smoke() -> None:
    """``--smoke``: CPU seconds of the tiny motorway's recording + fits and of one real-data split; quick JSON only."""
    sys.path.insert(0, str(ROOT / "bench"))
    from quick import write_quick

    m, low = {}, {}
    c = time.process_time()
    r = part_sumo(True, cached=False, methods=("maxent",))
    m["sumo.cpu_s"] = time.process_time() - c
    m["sumo.orders_met_maxent"] = sum(r["maxent"]["order"].values())
    c = time.process_time()
    r = part_real(True, seeds=1, methods=("sampled",))
    m["real.cpu_s"] = time.process_time() - c
    m["real.sampled_ll_learned"] = r["sampled"]["ll_learned"]
    low = {k: k.endswith("cpu_s") for k in m}
    print(m)
    write_quick("real_recordings", m, lower_is_better=low,
                settings={"sumo": "tiny_motorway, maxent", "real": "1 seed, sampled"})


if __name__ == "__main__":
    main()
