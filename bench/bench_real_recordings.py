"""Driver preferences from passive recordings (issue 18): sampled-trajectory MaxEnt against the driving MDP.

1. ``sumo``: ``collect sumo`` of the shipped motorway (vTypes speedy / cautious / keep-right; no exploration), fit
   per style with ``--method maxent`` (transitions from every vehicle, shared) and ``--method sampled``; do the
   weights order the styles as their vTypes do (speed: speedy > keep-right > cautious by speedFactor 1.25 / 1.0 /
   0.85; headway: cautious > keep-right > speedy by tau 2.2 / 1.2 / 0.6; right_lane: keep-right highest)?
2. ``highway``: a highway-env recording of IDM/MOBIL vehicles with two parameter sets (``hurried``: target speed
   30 m/s, time headway 0.8 s, politeness 0; ``calm``: 22 m/s, 2.0 s, 0.5), every vehicle recorded once per
   second; same fits, same question (speed: hurried higher; headway: calm higher).
3. ``real``: the CommonRoad NGSIM / A9 scenes (``../shared/data/real/commonroad-ngsim/``), one table, held-out
   vehicles (``--holdout 0.3``, seeds 0-9): log-likelihood per decision of learned / BC / marginal and, for
   sampled, FDE [m] of learned / constant velocity / IDM, mean over seeds.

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


def weights(fits) -> dict:
    return {k: {n: round(v, 3) for n, v in f.reward.weight_dict().items()} for k, f in fits.items()}


def check_order(w: dict, orders: list[tuple[str, list[str]]]) -> dict:
    """For each (feature, styles from highest to lowest expected), whether the weights are in that order."""
    out = {}
    for feat, styles in orders:
        vals = [w[s][feat] for s in styles]
        out[f"{feat}: {' > '.join(styles)}"] = bool(all(a > b for a, b in zip(vals, vals[1:])))
    return out


def part_sumo(quick: bool, *, cached: bool = True, methods: tuple[str, ...] = ("maxent", "sampled")) -> dict:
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
        fits, model = fit_table(df, method=method, group_by="style")
        w = weights(fits)
        res[method] = {"weights": w, "order": check_order(w, orders), "seconds": round(time.perf_counter() - t, 1),
                       "dynamics_from": next(iter(fits.values())).extra.get("dynamics_from")}
    return res


def part_highway(quick: bool) -> dict:
    df = record_highway_traffic(episodes=3 if quick else 12, seed=0)
    demos = df[df["style"] != "ego"]
    # the ego is traffic for the candidates, not a demonstrator: give it its own group and drop that group
    res = {"episodes": int(df["episode"].nunique()), "vehicles": int(demos.groupby(["episode", "vehicle"]).ngroups),
           "styles": HIGHWAY_STYLES}
    orders = [("speed", ["hurried", "calm"]), ("headway", ["calm", "hurried"])]
    for method in ("maxent", "sampled"):
        t = time.perf_counter()
        fits, _ = fit_table(df, method=method, group_by="style")
        fits.pop("ego", None)
        w = weights(fits)
        res[method] = {"weights": w, "order": check_order(w, orders), "seconds": round(time.perf_counter() - t, 1)}
    return res


def part_real(quick: bool, *, seeds: int | None = None, methods: tuple[str, ...] = ("sampled", "maxent")) -> dict:
    from drive_irl.sources.commonroad import read_commonroad

    files = sorted(REAL.glob("*.xml"))
    parts = [read_commonroad(f, period=0.5, episode=i) for i, f in enumerate(files)]
    df = validate(coerce(pd.concat(parts, ignore_index=True)))
    seeds = range(seeds or (2 if quick else 10))
    res = {"scenes": [f.name for f in files], "vehicles": int(df.groupby(["episode", "vehicle"]).ngroups),
           "rows": len(df), "period_s": 0.5, "holdout": 0.3, "seeds": list(seeds), "per_seed": {}}
    for method in methods:
        rows = []
        for s in seeds:
            fits, _ = fit_table(df, method=method, group_by=None, holdout=0.3, split_seed=s)
            t = fits["all"].extra["test"]
            row = {"seed": s, "decisions": t["decisions"], "vehicles": t["vehicles"],
                   **{f"ll_{k}": v for k, v in t["loglik_per_decision"].items()}}
            if "fde_m" in t:
                row.update({f"fde_{k}": v for k, v in t["fde_m"].items() if k != "horizon_s"})
            rows.append(row)
        tab = pd.DataFrame(rows)
        res["per_seed"][method] = rows
        res[method] = {c: round(float(tab[c].mean()), 3) for c in tab.columns if c != "seed"}
        res[method]["learned_ge_bc_seeds"] = int((tab["ll_learned"] >= tab["ll_bc"]).sum())
        res[method]["learned_gt_marginal_seeds"] = int((tab["ll_learned"] > tab["ll_marginal"]).sum())
        if "fde_learned" in tab:
            res[method]["fde_learned_lt_cv_seeds"] = int((tab["fde_learned"] < tab["fde_constant_velocity"]).sum())
            res[method]["fde_learned_lt_idm_seeds"] = int((tab["fde_learned"] < tab["fde_idm"]).sum())
    return res


def markdown(r: dict) -> str:
    lines = []
    for key, title in (("sumo", "SUMO"), ("highway", "highway-env IDM/MOBIL")):
        if key not in r:
            continue
        p = r[key]
        lines.append(f"### {title} ({p.get('scenario', '')} {p.get('vehicles', '')} vehicles)\n")
        for method in ("maxent", "sampled"):
            w = p[method]["weights"]
            feats = list(next(iter(w.values())))
            lines.append(f"`{method}` ({p[method]['seconds']} s):\n")
            lines.append("| style | " + " | ".join(feats) + " |")
            lines.append("|---|" + "---|" * len(feats))
            for s, ws in sorted(w.items()):
                lines.append(f"| {s} | " + " | ".join(f"{ws[f]:+.2f}" for f in feats) + " |")
            lines.append("")
            lines.append("order as the parameters say: " + "; ".join(f"{k} {'yes' if v else 'NO'}"
                                                                      for k, v in p[method]["order"].items()))
            lines.append("")
    if "real" in r:
        p = r["real"]
        lines.append(f"### Real: CommonRoad NGSIM US-101 + A9 ({p['vehicles']} vehicles, holdout {p['holdout']}, "
                     f"{len(p['seeds'])} seeds)\n")
        lines.append("| method | test decisions | loglik learned | loglik bc | loglik marginal | FDE learned [m] | "
                     "FDE const. velocity [m] | FDE IDM [m] |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for m in ("sampled", "maxent"):
            q = p[m]
            f = lambda k: f"{q[k]:.2f}" if k in q else "-"  # noqa: E731
            lines.append(f"| {m} | {q['decisions']:.0f} | {q['ll_learned']:.3f} | {q['ll_bc']:.3f} | "
                         f"{q['ll_marginal']:.3f} | {f('fde_learned')} | {f('fde_constant_velocity')} | {f('fde_idm')} |")
        lines.append("")
        for m in ("sampled", "maxent"):
            q = p[m]
            extra = (f", FDE below constant velocity in {q['fde_learned_lt_cv_seeds']}, below IDM in "
                     f"{q['fde_learned_lt_idm_seeds']}" if "fde_learned_lt_cv_seeds" in q else "")
            lines.append(f"- {m}: learned > marginal in {q['learned_gt_marginal_seeds']} of {len(p['seeds'])} seeds, "
                         f">= BC in {q['learned_ge_bc_seeds']}{extra}")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="tiny motorway, 3 highway-env episodes, 2 seeds")
    ap.add_argument("--smoke", action="store_true",
                    help="make bench-quick's run: the tiny motorway recorded and fitted by maxent, and the real part "
                         "with 1 seed, sampled; writes only bench/results/quick/real_recordings.json")
    ap.add_argument("--part", choices=["sumo", "highway", "real"], action="append", help="run only these parts")
    a = ap.parse_args()
    if a.smoke:
        return smoke()
    parts = a.part or ["sumo", "highway", "real"]
    res = {}
    for p in parts:
        t = time.perf_counter()
        res[p] = {"sumo": part_sumo, "highway": part_highway, "real": part_real}[p](a.quick)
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
