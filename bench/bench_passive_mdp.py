"""Can the MDP route order the SUMO vTypes' speed preferences from a passive recording? (issue 18, part 2)

``collect sumo`` of the shipped motorway (speedy / cautious / keep-right; speedFactor 1.25 / 0.85 / 1.0, tau 0.6 /
2.2 / 1.2, lcKeepRight 0.2 / 1.0 / 30), ``fit --method maxent --group-by style`` with transitions from every
vehicle, in variants that each address one suspected cause of the reversed speed weights:

* ``baseline``: 1 s decisions, 5 speed bins between the 5th and 95th speed percentiles (what ``fit`` does);
* ``intended``: SLOWER steps forced by the leader (``drive_irl.mdp.passive.forced_mask``: < 2 s headway, not
  slower than the leader by > 1 m/s) relabelled IDLE, the driver's intention; the deceleration then is the
  world's stochastic outcome of IDLE in the estimated transitions;
* ``closing``: the closing-on-the-leader flag in the state;
* ``bins N``: N speed bins (a FASTER step changes the speed by ~1 m/s, a 5-bin grid step is ~5 m/s);
* ``period P``: decisions every P s (rows subsampled, actions re-derived over P s), so one step moves a bin;
* combinations.

For each: do the speed, headway and right-lane weights order the styles as the vTypes do?

    nice .venv/bin/python bench/bench_passive_mdp.py            # bench/results/passive_mdp.{json,md}
    nice .venv/bin/python bench/bench_passive_mdp.py --quick    # the 95-vehicle test slice, four variants
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from drive_irl.features.driving import DEFAULT_FEATURES, preferred_speed
from drive_irl.fitting import fit_table
from drive_irl.mdp.driving import Discretisation, build_driving_mdp, long_run_speed
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.mdp.passive import forced_mask
from drive_irl.schema import read_table, write_table
from drive_irl.sources.sumo import infer_actions

RESULTS = ROOT / "bench" / "results"


def recording(quick: bool) -> pd.DataFrame:
    if quick:
        return read_table(ROOT / "tests" / "data" / "motorway_slice_sumo.parquet")
    from drive_irl.sources.sumo import run_sumo

    cache = ROOT / "runs" / "bench_real" / "motorway.parquet"
    if cache.exists():
        return read_table(cache)
    df = run_sumo(ROOT / "scenarios" / "sumo" / "motorway" / "motorway.sumocfg")
    write_table(df, cache)
    return df


def variant(df: pd.DataFrame, *, period: int = 1, bins: int = 5, intended: bool = False, closing: bool = False,
            quadratic: bool = False, free: bool = False, speed_by_headway: bool = False):
    d = df
    if period > 1:
        d = df[np.round(df["t"].to_numpy(float)).astype(int) % period == 0].copy()
        d["action"] = infer_actions(d)
    if intended:
        d = d.copy()
        a = d["action"].astype("string")
        d["action"] = a.mask((a == "SLOWER").fillna(False) & forced_mask(d), "IDLE")
    lo, hi = np.nanpercentile(df["speed"].to_numpy(float), [5, 95])
    disc = Discretisation(speeds=tuple(float(v) for v in np.round(np.linspace(lo, hi, bins), 1)),
                          lanes=int(df["lanes"].max()), decision_period=float(period), closing=closing)
    feats = DEFAULT_FEATURES + (("speed_sq",) if quadratic else ())
    model = build_driving_mdp([d], disc=disc, features=feats, speed_by_headway=speed_by_headway)
    demo = d
    if free:  # decisions taken behind a close leader are not the driver's to choose: condition them out
        demo = d.copy()
        demo["action"] = demo["action"].astype("string").mask(forced_mask(d), pd.NA)
    fits, _ = fit_table(demo, method="maxent", group_by="style", model=model)
    ref = float(np.nanmedian(df["speed"].to_numpy(float)))
    out = {}
    for k, f in fits.items():
        w = f.reward.weight_dict()
        p = preferred_speed(w, reference=ref)
        plan = soft_value_iteration(model.mdp, model.mdp.reward(f.reward.weights))
        out[k] = {**w, "v_pref": p["preferred_speed_m_s"], "slope": p["slope_per_m_s"],
                  "v_drive": long_run_speed(model, plan.pi)["mean_m_s"]}
    return out


def orders(w: dict) -> dict:
    return {"speed": bool(w["speedy"]["speed"] > w["keep-right"]["speed"] > w["cautious"]["speed"]),
            "speedy speed highest": bool(w["speedy"]["speed"] > max(w["keep-right"]["speed"], w["cautious"]["speed"])),
            "slope": bool(w["speedy"]["slope"] > w["keep-right"]["slope"] > w["cautious"]["slope"]),
            "long-run speed": bool(w["speedy"]["v_drive"] > w["keep-right"]["v_drive"] > w["cautious"]["v_drive"]),
            "preferred speed": bool(w["speedy"]["v_pref"] > w["keep-right"]["v_pref"] > w["cautious"]["v_pref"]),
            "headway": bool(w["cautious"]["headway"] > w["keep-right"]["headway"] > w["speedy"]["headway"]),
            "right_lane": bool(w["keep-right"]["right_lane"] > max(w["speedy"]["right_lane"],
                                                                   w["cautious"]["right_lane"]))}


VARIANTS = [("baseline", {}), ("intended", {"intended": True}), ("closing", {"closing": True}),
            ("bins 9", {"bins": 9}), ("bins 15", {"bins": 15}), ("intended, bins 15", {"intended": True, "bins": 15}),
            ("period 3", {"period": 3}), ("period 5", {"period": 5}),
            ("period 2, intended, bins 9", {"period": 2, "intended": True, "bins": 9}),
            ("period 3, intended, bins 7", {"period": 3, "intended": True, "bins": 7}),
            ("period 3, intended, bins 9", {"period": 3, "intended": True, "bins": 9}),
            ("period 3, intended, bins 11", {"period": 3, "intended": True, "bins": 11}),
            ("period 4, intended, bins 9", {"period": 4, "intended": True, "bins": 9}),
            ("period 5, intended", {"period": 5, "intended": True})]
QUICK = ["baseline", "intended", "period 3", "period 3, intended, bins 9"]
#: ``--smoke`` (``make bench-quick``; ``--quick``'s table is cited by docs/real_recordings.md): the test slice, one
#: variant (the fit of every style), only bench/results/quick/passive_mdp.json
SMOKE = ["baseline"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="the 95-vehicle test slice, four variants")
    ap.add_argument("--smoke", action="store_true",
                    help=f"make bench-quick's run: the test slice, variants {SMOKE}; writes only "
                         "bench/results/quick/passive_mdp.json")
    a = ap.parse_args()
    df = recording(a.quick or a.smoke)
    res = {"vehicles": int(df["vehicle"].nunique()), "variants": {}}
    for name, kw in VARIANTS:
        if (a.quick and name not in QUICK) or (a.smoke and name not in SMOKE):
            continue
        t, c = time.perf_counter(), time.process_time()
        w = variant(df, **kw)
        res["variants"][name] = {"weights": {k: {n: round(v, 3) for n, v in x.items()} for k, x in w.items()},
                                 "order": orders(w), "wall_s": round(time.perf_counter() - t, 1),
                                 "cpu_s": round(time.process_time() - c, 1)}
        print(name, res["variants"][name]["order"], flush=True)
    lines = [(f"MDP route (maxent, transitions from all {res['vehicles']} vehicles), weights speed / headway / "
              "right_lane per style, and whether they order the styles as the vTypes do:\n"),
             ("| variant | speedy | keep-right | cautious | speed order | speedy speed highest | headway order | "
              "right_lane order |"), "|---|---|---|---|---|---|---|---|"]
    for name, v in res["variants"].items():
        w = v["weights"]
        cell = lambda s, w=w: f"{w[s]['speed']:+.2f} / {w[s]['headway']:+.2f} / {w[s]['right_lane']:+.2f}"
        o = v["order"]
        lines.append(f"| {name} | {cell('speedy')} | {cell('keep-right')} | {cell('cautious')} | "
                     + " | ".join("yes" if o[k] else "no" for k in ("speed", "speedy speed highest", "headway",
                                                                     "right_lane")) + " |")
    n = len(res["variants"])
    if a.smoke:
        sys.path.insert(0, str(ROOT / "bench"))
        from quick import write_quick

        m = {}
        for name, v in res["variants"].items():
            k = name.replace(", ", "_").replace(" ", "")
            m[f"{k}.cpu_s"] = v["cpu_s"]
            m[f"{k}.orders_met"] = sum(v["order"][o] for o in ("speed", "headway", "right_lane"))
        write_quick("passive_mdp", m, lower_is_better={k: not k.endswith("orders_met") for k in m},
                    settings={"vehicles": res["vehicles"], "variants": SMOKE})
        print("\n".join(lines))
        return
    lines.append("")
    lines.append(f"all three orders in {sum(all(v['order'][k] for k in ('speed', 'headway', 'right_lane')) for v in res['variants'].values())} "
                 f"of {n} variants; speed in {sum(v['order']['speed'] for v in res['variants'].values())} of {n}")
    md = "\n".join(lines) + "\n"
    RESULTS.mkdir(parents=True, exist_ok=True)
    stem = "passive_mdp" + ("_quick" if a.quick else "")
    (RESULTS / f"{stem}.json").write_text(json.dumps(res, indent=1))
    (RESULTS / f"{stem}.md").write_text(md)
    print(md)


if __name__ == "__main__":
    main()
