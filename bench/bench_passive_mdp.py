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
* ``quadratic``: ``speed_sq`` beside ``speed``, so that a reward can prefer a speed (its peak,
  ``drive_irl.features.driving.preferred_speed``, is the reported preference);
* ``free``: the decisions taken behind a close leader (``forced_mask``) left out of the likelihood (their rows
  still count for the transitions);
* ``speed by headway``: the world model's speed outcome of an action depends on the headway bin
  (``build_driving_mdp(speed_by_headway=True)``): a forced deceleration is the world's, not the driver's;
* ``margin M``: M more speed bins beyond each end of the percentile grid, at the same step, so that the end bins
  hold (almost) no recorded speed and no decision meets the grid's end (speedy sits in the top bin in 34% of its
  steps on the default grid, in 2% with one bin of margin);
* ``split accel``: separate costs for FASTER (``speed_up``) and SLOWER (``brake``) instead of one ``accel``, so
  that frequent forced braking can be cheap braking rather than a low speed weight;
* ``visitation``: Ziebart's own objective (``fit_maxent(objective="visitation")``, ``fit --objective
  visitation``): the reward matches each style's feature counts from every vehicle's own start over its own track,
  instead of maximising the likelihood of its decisions -- the level a style drives at enters the fit; ``l2 X``:
  the L2 penalty (default 1e-3), which keeps the weights finite where no policy of the shared world model
  reaches a style's counts; ``--cv``: the penalty chosen per style as ``fit --l2 auto`` does (5-fold
  cross-validation over its vehicles, held-out decision likelihood), and ``--bootstrap N`` resamples of each
  style's vehicles at that penalty for the closing-flag grids;
* ``open ends``: the lowest and highest speed bins are open (``Discretisation.open_ends``, ``fit
  --open-speed-ends``): a recorded FASTER in the top bin (SLOWER in the bottom) still costs an acceleration;
  ``open top only`` / ``open bottom only``: one end (a diagnostic: which end moves which weight);
* combinations.

For each: do the speed, headway and right-lane weights order the styles as the vTypes do? And where does each
learned policy drive in the shared world model in the long run (``drive_irl.mdp.driving.long_run_speed``)? The
row ``own decisions`` is no fit: each style's recorded action frequencies per state
(``drive_irl.mdp.passive.empirical_policy``) run in the same world model -- whether the decisions carry the
speed level at all.

    nice .venv/bin/python bench/bench_passive_mdp.py            # bench/results/passive_mdp.{json,md}
    nice .venv/bin/python bench/bench_passive_mdp.py --quick    # the 95-vehicle test slice, thirteen variants
    nice .venv/bin/python bench/bench_passive_mdp.py --only 'visitation*' --cv --bootstrap 20 --out passive_mdp_visitation
    nice .venv/bin/python bench/bench_passive_mdp.py --recording highway --only 'visitation*' --cv \
        --out passive_mdp_visitation_highway                     # highway-env IDM/MOBIL, two parameter sets
"""

from __future__ import annotations

import argparse
import fnmatch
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
from drive_irl.mdp.passive import forced_mask
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.schema import read_table, write_table
from drive_irl.sources.sumo import infer_actions

RESULTS = ROOT / "bench" / "results"


def recording(quick: bool, name: str = "sumo") -> pd.DataFrame:
    if name == "highway":  # bench_real_recordings' highway-env recording: 12 episodes, hurried / calm IDM/MOBIL
        cache = ROOT / "runs" / "bench_real" / "highway.parquet"
        if cache.exists():
            return read_table(cache)
        sys.path.insert(0, str(ROOT / "bench"))
        from bench_real_recordings import record_highway_traffic

        df = record_highway_traffic(episodes=12, seed=0)
        write_table(df, cache)
        return df
    if quick:
        return read_table(ROOT / "tests" / "data" / "motorway_slice_sumo.parquet")
    from drive_irl.sources.sumo import run_sumo

    cache = ROOT / "runs" / "bench_real" / "motorway.parquet"
    if cache.exists():
        return read_table(cache)
    df = run_sumo(ROOT / "scenarios" / "sumo" / "motorway" / "motorway.sumocfg")
    write_table(df, cache)
    return df


def speed_grid(df: pd.DataFrame, *, bins: int = 5, margin: int = 0, period: int = 1, closing: bool = False,
               open_ends: bool = False) -> Discretisation:
    """The variants' state grid: ``bins`` speeds between the recording's 5th and 95th speed percentiles (``margin``
    more at the same step beyond each end), the recording's lanes, decisions every ``period`` s."""
    lo, hi = np.nanpercentile(df["speed"].to_numpy(float), [5, 95])
    step = (hi - lo) / (bins - 1)
    lo, hi = lo - margin * step, hi + margin * step
    return Discretisation(speeds=tuple(float(v) for v in np.round(np.linspace(lo, hi, bins + 2 * margin), 1)),
                          lanes=int(df["lanes"].max()), decision_period=float(period), closing=closing,
                          open_ends=open_ends)


def variant(df: pd.DataFrame, *, period: int = 1, bins: int = 5, intended: bool = False, closing: bool = False,
            quadratic: bool = False, free: bool = False, speed_by_headway: bool = False, open_ends: bool | str = False,
            margin: int = 0, split_accel: bool = False, objective: str = "decisions", l2: float = 1e-3):
    d = df
    if period > 1:
        d = df[np.round(df["t"].to_numpy(float)).astype(int) % period == 0].copy()
        d["action"] = infer_actions(d)
    if intended:
        d = d.copy()
        a = d["action"].astype("string")
        d["action"] = a.mask((a == "SLOWER").fillna(False) & forced_mask(d), "IDLE")
    disc = speed_grid(df, bins=bins, margin=margin, period=period, closing=closing, open_ends=open_ends is True)
    feats = DEFAULT_FEATURES + (("speed_sq",) if quadratic else ())
    model = build_driving_mdp([d], disc=disc, features=feats, speed_by_headway=speed_by_headway)
    if open_ends in ("top", "bottom"):  # diagnostic: open one end only (FASTER in the top / SLOWER in the bottom bin)
        from dataclasses import replace

        from drive_irl.mdp.driving import state_features

        opened = state_features(replace(disc, open_ends=True), feats)
        v = np.array([disc.unravel(x)[0] for x in range(disc.n_states - 1)] + [-1])
        rows, act = (v == disc.n_speeds - 1, 3) if open_ends == "top" else (v == 0, 4)
        F = model.mdp.features.copy()
        F[rows, act] = opened[rows, act]
        model = replace(model, mdp=replace(model.mdp, features=F))
    if split_accel:  # separate costs for FASTER (speed_up) and SLOWER (brake): forced braking need not be "slow"
        from dataclasses import replace

        from drive_irl.mdp.driving import A_FASTER, A_SLOWER

        names = list(model.feature_names)
        k = names.index("accel")
        F = model.mdp.features
        up, brake = F[:, :, k].copy(), F[:, :, k].copy()
        up[:, [a for a in range(F.shape[1]) if a != A_FASTER]] = 0.0
        brake[:, [a for a in range(F.shape[1]) if a != A_SLOWER]] = 0.0
        F2 = np.concatenate([F[:, :, :k], up[:, :, None], brake[:, :, None], F[:, :, k + 1:]], axis=2)
        names = names[:k] + ["speed_up", "brake"] + names[k + 1:]
        from drive_irl.features.driving import DRIVING_FEATURES
        from drive_irl.reward import FeatureSpec

        acc = DRIVING_FEATURES["accel"]  # a diagnostic only: the two features exist on this MDP, not in the library
        DRIVING_FEATURES.setdefault("speed_up", FeatureSpec("speed_up", acc.unit, acc.normalisation, "FASTER only"))
        DRIVING_FEATURES.setdefault("brake", FeatureSpec("brake", acc.unit, acc.normalisation, "SLOWER only"))
        model = replace(model, mdp=replace(model.mdp, features=F2, feature_names=tuple(names)),
                        feature_names=tuple(names))
    demo = d
    if free:  # decisions taken behind a close leader are not the driver's to choose: condition them out
        demo = d.copy()
        demo["action"] = demo["action"].astype("string").mask(forced_mask(d), pd.NA)
    fits, _ = fit_table(demo, method="maxent", group_by="style", model=model, objective=objective, l2=l2)
    fits.pop("ego", None)  # the highway-env ego is traffic, not a demonstrator
    return {k: learned(df, model, f.reward.weights) for k, f in fits.items()}


def learned(df: pd.DataFrame, model, weights: np.ndarray, pi: np.ndarray | None = None) -> dict:
    """A style's row: its weights by name, the preferred speed and slope of its speed reward (at the recording's
    median speed) and the long-run speed [m/s] of its soft-optimal policy ``pi`` (solved here if not given)."""
    w = dict(zip(model.feature_names, (float(x) for x in weights)))
    p = preferred_speed(w, reference=float(np.nanmedian(df["speed"].to_numpy(float))))
    if pi is None:
        pi = soft_value_iteration(model.mdp, model.mdp.reward(weights)).pi
    return {**w, "v_pref": p["preferred_speed_m_s"], "slope": p["slope_per_m_s"],
            "v_drive": long_run_speed(model, pi)["mean_m_s"]}


def own_decisions(df: pd.DataFrame) -> dict:
    """Long-run speed [m/s] of each style's own action frequencies in the shared world model (no reward)."""
    from drive_irl.fitting import discretisation_for
    from drive_irl.mdp.driving import to_demonstrations
    from drive_irl.mdp.passive import empirical_policy

    disc = discretisation_for(df)
    model = build_driving_mdp([df], disc=disc)
    return {k: {"own_long_run": round(long_run_speed(model, empirical_policy(model, to_demonstrations(part, disc)))
                                      ["mean_m_s"], 2), "recorded_mean": round(float(part["speed"].mean()), 2)}
            for k, part in df.groupby("style")}


def profile(df: pd.DataFrame, grid: tuple[float, ...], *, open_ends: bool = False) -> dict:
    """Profile log-likelihood of each style's speed weight on the baseline MDP: the weight fixed at each grid
    value, every other weight re-fitted (L-BFGS-B with the speed weight's bounds pinned). Reported as the drop
    [nats, summed over the style's demonstrations] below the unconstrained maximum: a drop above 1.92 (chi-square,
    1 degree of freedom, 95%) rejects that value of the weight *under this model*."""
    import scipy.optimize

    from drive_irl.fitting import discretisation_for
    from drive_irl.irl.maxent import maxent_objective
    from drive_irl.mdp.driving import to_demonstrations

    disc = discretisation_for(df, open_speed_ends=open_ends)
    model = build_driving_mdp([df], disc=disc)
    mdp = model.mdp
    k_speed = list(mdp.feature_names).index("speed")
    out = {}
    for style, part in df.groupby("style"):
        demos = to_demonstrations(part, disc)
        n = len(demos)

        def best(fixed: float | None, demos=demos, n=n) -> tuple[float, float]:
            bounds = [(None, None)] * mdp.n_features
            x0 = np.zeros(mdp.n_features)
            if fixed is not None:
                bounds[k_speed] = (fixed, fixed)
                x0[k_speed] = fixed

            def f(th: np.ndarray) -> tuple[float, np.ndarray]:
                val, grad, _ = maxent_objective(mdp, demos, th, l2=1e-3)
                return -val, -grad

            r = scipy.optimize.minimize(f, x0, jac=True, method="L-BFGS-B", bounds=bounds,
                                        options={"maxiter": 300, "gtol": 1e-7})
            return -float(r.fun) * n, float(r.x[k_speed])

        top, w_hat = best(None)
        out[style] = {"speed_weight": round(w_hat, 3), "demonstrations": n,
                      "drop_nats": {f"{g:g}": round(top - best(g)[0], 2) for g in grid}}
    return out


def visitation_bootstrap(df: pd.DataFrame, cv: dict, *, n: int, seed: int = 0) -> dict:
    """How often the orders survive resampling: each style's vehicles drawn with replacement ``n`` times, every
    style refitted with the visitation objective at its cross-validated penalty (kept fixed), orders counted."""
    from drive_irl.irl.maxent import Demonstrations, fit_maxent
    from drive_irl.mdp.driving import to_demonstrations

    disc = speed_grid(df, open_ends=cv["open_ends"], closing=cv["closing"])
    model = build_driving_mdp([df], disc=disc)
    demos = {st: to_demonstrations(part, disc) for st, part in df[df["style"] != "ego"].groupby("style")}
    rng = np.random.default_rng(seed)
    counts: dict[str, int] = {}
    for _ in range(n):
        w = {}
        for st, d in demos.items():
            pick = rng.integers(0, len(d), len(d))
            res = fit_maxent(model.mdp, Demonstrations([d.states[i] for i in pick], [d.actions[i] for i in pick]),
                             l2=cv["chosen_l2"][st], objective="visitation")
            w[st] = learned(df, model, res.weights, res.plan.pi)
        for k, ok in orders(w).items():
            counts[k] = counts.get(k, 0) + int(ok)
    return {"resamples": n, "orders_held": counts}


def cv_name(cv: dict) -> str:
    return (", closing" if cv["closing"] else "") + (", open ends" if cv["open_ends"] else "")


def visitation_cv(df: pd.DataFrame, *, open_ends: bool = False, closing: bool = False) -> dict:
    """The visitation objective with its L2 penalty chosen per style as ``fit --l2 auto`` does
    (:func:`drive_irl.irl.maxent.choose_l2`: 5-fold cross-validation over the style's vehicles, scored by the
    held-out decisions' log-likelihood), then every style refitted on all its vehicles at its choice."""
    from drive_irl.irl.maxent import choose_l2, fit_maxent
    from drive_irl.mdp.driving import to_demonstrations

    disc = speed_grid(df, open_ends=open_ends, closing=closing)
    model = build_driving_mdp([df], disc=disc)
    mdp = model.mdp
    by_l2, chosen, w = {}, {}, {}
    for style, part in df[df["style"] != "ego"].groupby("style"):
        demos = to_demonstrations(part, disc)
        best, scores = choose_l2(mdp, demos, objective="visitation")
        res = fit_maxent(mdp, demos, l2=best, objective="visitation")
        by_l2[style], chosen[style] = {f"{k:g}": round(v, 4) for k, v in scores.items()}, best
        w[style] = learned(df, model, res.weights, res.plan.pi)
    return {"open_ends": open_ends, "closing": closing, "heldout_loglik_per_decision_by_l2": by_l2,
            "chosen_l2": chosen, "weights": {k: {n: round(v, 3) for n, v in x.items()} for k, x in w.items()},
            "order": orders(w)}


PROFILE_GRID = (-7.0, -5.0, -3.0, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0)


def orders(w: dict) -> dict:
    if "hurried" in w:  # highway-env: hurried (target 30 m/s, 0.8 s) and calm (22 m/s, 2 s)
        return {"speed": bool(w["hurried"]["speed"] > w["calm"]["speed"]),
                "long-run speed": bool(w["hurried"]["v_drive"] > w["calm"]["v_drive"]),
                "headway": bool(w["calm"]["headway"] > w["hurried"]["headway"])}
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
            ("period 5, intended", {"period": 5, "intended": True}),
            ("quadratic", {"quadratic": True}), ("quadratic, bins 9", {"quadratic": True, "bins": 9}),
            ("quadratic, intended", {"quadratic": True, "intended": True}), ("free", {"free": True}),
            ("quadratic, free", {"quadratic": True, "free": True}), ("speed by headway", {"speed_by_headway": True}),
            ("speed by headway, intended", {"speed_by_headway": True, "intended": True}),
            ("speed by headway, intended, quadratic", {"speed_by_headway": True, "intended": True, "quadratic": True}),
            ("open ends", {"open_ends": True}), ("open ends, intended", {"open_ends": True, "intended": True}),
            ("open ends, bins 9", {"open_ends": True, "bins": 9}), ("open ends, closing", {"open_ends": True, "closing": True}),
            ("open ends, quadratic, intended", {"open_ends": True, "quadratic": True, "intended": True}),
            ("open ends, speed by headway, intended", {"open_ends": True, "speed_by_headway": True, "intended": True}),
            ("open ends, period 3", {"open_ends": True, "period": 3}),
            ("open top only", {"open_ends": "top"}), ("open bottom only", {"open_ends": "bottom"}),
            ("margin 1", {"margin": 1}), ("margin 2", {"margin": 2}), ("margin 1, bins 7", {"margin": 1, "bins": 7}),
            ("margin 1, bins 9", {"margin": 1, "bins": 9}), ("margin 1, intended", {"margin": 1, "intended": True}),
            ("margin 1, open ends", {"margin": 1, "open_ends": True}),
            ("split accel", {"split_accel": True}), ("split accel, margin 1", {"split_accel": True, "margin": 1}),
            ("split accel, open ends", {"split_accel": True, "open_ends": True}),
            ("split accel, intended", {"split_accel": True, "intended": True}),
            *[(f"visitation{grid}{', l2 ' + format(l2, 'g') if l2 != 1e-3 else ''}", {"objective": "visitation", "l2": l2, **kw})
              for grid, kw in (("", {}), (", bins 9", {"bins": 9}), (", open ends", {"open_ends": True}),
                               (", closing", {"closing": True}), (", closing, open ends", {"closing": True, "open_ends": True}),
                               (", closing, bins 9", {"closing": True, "bins": 9}),
                               (", open ends, bins 9", {"open_ends": True, "bins": 9}), (", margin 1", {"margin": 1}))
              for l2 in (1e-3, 0.01, 0.1, 0.3, 1.0)]]
QUICK = ["baseline", "intended", "period 3", "period 3, intended, bins 9", "quadratic", "quadratic, intended",
         "free", "speed by headway, intended, quadratic", "open ends", "open ends, intended", "open ends, closing",
         "open top only", "open bottom only"]
#: ``--smoke`` (``make bench-quick``; ``--quick``'s table is cited by docs/real_recordings.md): the test slice, one
#: variant (the fit of every style), only bench/results/quick/passive_mdp.json
SMOKE = ["baseline"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="the 95-vehicle test slice, thirteen variants")
    ap.add_argument("--smoke", action="store_true",
                    help=f"make bench-quick's run: the test slice, variants {SMOKE}; writes only "
                         "bench/results/quick/passive_mdp.json")
    ap.add_argument("--only", default=None,
                    help="only the variants whose name matches this glob (e.g. 'margin*'); no profile; results "
                         "under --out")
    ap.add_argument("--out", default=None, help="result name under bench/results (default passive_mdp[_quick])")
    ap.add_argument("--recording", choices=("sumo", "highway"), default="sumo",
                    help="sumo (default): the shipped motorway (--quick: its 95-vehicle slice); highway: "
                         "bench_real_recordings' highway-env IDM/MOBIL recording (12 episodes, hurried / calm)")
    ap.add_argument("--bootstrap", type=int, default=0, metavar="N",
                    help="with --cv: N resamples of each style's vehicles for the closing-flag configurations")
    ap.add_argument("--cv", action="store_true",
                    help="also the visitation objective with its L2 penalty chosen per style by cross-validation")
    a = ap.parse_args()
    df = recording(a.quick or a.smoke, a.recording)
    styles = ["hurried", "calm"] if a.recording == "highway" else ["speedy", "keep-right", "cautious"]
    res = {"vehicles": int(df["vehicle"].nunique()), "variants": {}}
    for name, kw in VARIANTS:
        if a.only is not None:
            if not fnmatch.fnmatch(name, a.only):
                continue
        elif (a.quick and name not in QUICK) or (a.smoke and name not in SMOKE):
            continue
        t, c = time.perf_counter(), time.process_time()
        w = variant(df, **kw)
        res["variants"][name] = {"weights": {k: {n: round(v, 3) for n, v in x.items()} for k, x in w.items()},
                                 "order": orders(w), "wall_s": round(time.perf_counter() - t, 1),
                                 "cpu_s": round(time.process_time() - c, 1)}
        print(name, res["variants"][name]["order"], flush=True)
    res["own_decisions"] = own = own_decisions(df)
    if a.cv:
        res["visitation_cv"] = [visitation_cv(df, open_ends=o, closing=c) for c in (False, True) for o in (False, True)]
        for cv in res["visitation_cv"]:
            if a.bootstrap and cv["closing"]:
                cv["bootstrap"] = visitation_bootstrap(df, cv, n=a.bootstrap)
    if not a.smoke and a.only is None and a.recording == "sumo":
        t, c = time.perf_counter(), time.process_time()
        res["profile"] = profile(df, PROFILE_GRID)
        res["profile_open_ends"] = profile(df, PROFILE_GRID, open_ends=True)
        res["profile_wall_s"], res["profile_cpu_s"] = round(time.perf_counter() - t, 1), round(time.process_time() - c, 1)
    ordered = ("speed", "preferred speed", "long-run speed", "headway", "right_lane") if len(styles) == 3 else (
        "speed", "long-run speed", "headway")
    descending = lambda xs: all(x > y for x, y in zip(xs, xs[1:]))
    own_speeds = [own[s_]["own_long_run"] for s_ in styles]
    lines = [(f"MDP route (maxent, transitions from all {res['vehicles']} vehicles), weights speed / headway / "
              "right_lane per style, the long-run speed [m/s] of each learned policy in the shared world model, "
              f"and whether they order the styles as their parameters do"
              + (" (preferred speed: the peak of the quadratic speed reward, quadratic variants only)" if len(styles) == 3 else "")
              + ":\n"),
             (f"| variant | {' | '.join(styles)} | long-run speed {' / '.join(styles)} | "
              + " | ".join(f"{k} order" for k in ordered) + " |"),
             "|---|" + "---|" * (len(styles) + 1 + len(ordered)),
             (f"| own decisions (no reward) |{' |' * len(styles)} {' / '.join(f'{x:.1f}' for x in own_speeds)} | "
              + " | ".join(("yes" if descending(own_speeds) else "no") if k == "long-run speed" else ""
                           for k in ordered) + " |")]

    def row(name: str, w: dict, o: dict) -> str:
        cell = lambda s_: f"{w[s_]['speed']:+.2f} / {w[s_]['headway']:+.2f} / {w[s_]['right_lane']:+.2f}"
        quad = "speed_sq" in w[styles[0]]
        drive = " / ".join(f"{w[s_]['v_drive']:.1f}" for s_ in styles)
        return (f"| {name} | {' | '.join(cell(s_) for s_ in styles)} | {drive} | "
                + " | ".join("-" if (k == "preferred speed" and not quad) else "yes" if o[k] else "no" for k in ordered) + " |")

    for name, v in res["variants"].items():
        lines.append(row(name, v["weights"], v["order"]))
    for cv in res.get("visitation_cv", []):
        picks = ", ".join(f"{s_} {cv['chosen_l2'][s_]:g}" for s_ in styles)
        lines.append(row(f"visitation{cv_name(cv)}, l2 by CV ({picks})", cv["weights"], cv["order"]))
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
    for key, what in (("profile", "baseline MDP"), ("profile_open_ends", "open speed ends")):
        if key not in res:
            continue
        prof = res[key]
        lines.append(f"Profile log-likelihood of the speed weight ({what}): drop [nats, discounted as the fit's "
                     "objective, summed over each style's demonstrations] below the maximum when the speed weight is "
                     "fixed at the column's value and the other weights re-fitted; above 1.92 the value is rejected at "
                     "5% under this model:\n")
        lines.append("| style | demonstrations | fitted speed weight | " + " | ".join(f"{g:+g}" for g in PROFILE_GRID) + " |")
        lines.append("|---|---|---|" + "---|" * len(PROFILE_GRID))
        for st in ("speedy", "keep-right", "cautious"):
            q = prof[st]
            lines.append(f"| {st} | {q['demonstrations']} | {q['speed_weight']:+.2f} | "
                         + " | ".join(f"{q['drop_nats'][f'{g:g}']:.1f}" for g in PROFILE_GRID) + " |")
        lines.append("")
    lines.append("")
    main_orders = [k for k in ("speed", "headway", "right_lane") if k in ordered]
    lines.append(f"all {len(main_orders)} orders in {sum(all(v['order'][k] for k in main_orders) for v in res['variants'].values())} "
                 f"of {n} variants; speed weight in {sum(v['order']['speed'] for v in res['variants'].values())} of {n}; "
                 f"long-run speed in {sum(v['order']['long-run speed'] for v in res['variants'].values())} of {n}; "
                 f"recorded mean speed [m/s]: " + ", ".join(f"{k} {v['recorded_mean']:.1f}" for k, v in sorted(own.items()) if k in styles))
    for cv in res.get("visitation_cv", []):
        lines.append("")
        lines.append(f"Visitation objective{cv_name(cv)}: held-out decision log-likelihood "
                     "per decision by L2 penalty (5-fold cross-validation over each style's vehicles):\n")
        grid = list(next(iter(cv["heldout_loglik_per_decision_by_l2"].values())))
        lines.append("| style | " + " | ".join(grid) + " | chosen |")
        lines.append("|---|" + "---|" * (len(grid) + 1))
        for s_ in styles:
            sc = cv["heldout_loglik_per_decision_by_l2"][s_]
            lines.append(f"| {s_} | " + " | ".join(f"{sc[g]:.4f}" for g in grid) + f" | {cv['chosen_l2'][s_]:g} |")
        if "bootstrap" in cv:
            bs = cv["bootstrap"]
            lines.append("")
            lines.append(f"Orders held in {bs['resamples']} bootstrap resamples of each style's vehicles (penalties as "
                         "chosen): " + ", ".join(f"{k} {bs['orders_held'].get(k, 0)}" for k in ordered
                                                 if k != "preferred speed"))
    md = "\n".join(lines) + "\n"
    RESULTS.mkdir(parents=True, exist_ok=True)
    stem = a.out or ("passive_mdp" + ("_quick" if a.quick else ""))
    (RESULTS / f"{stem}.json").write_text(json.dumps(res, indent=1))
    (RESULTS / f"{stem}.md").write_text(md)
    print(md)


if __name__ == "__main__":
    main()
