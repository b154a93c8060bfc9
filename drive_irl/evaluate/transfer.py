"""Transfer to new traffic: does a learned reward drive like the expert where it was never shown?

The seeds' claim -- "the reward function is the most succinct, robust and transferable definition of the task"
(Ng & Russell 2000; Abbeel & Ng 2004), while behavioural cloning "at best duplicates the expert" -- is measured
here in closed loop. In a *new* highway-env scenario (denser traffic, more lanes, aggressive surrounding drivers,
another road) four drivers are driven on the same seeded traffic:

``expert``
    The style's true reward, planned by :class:`~drive_irl.sources.highway.ExpertPolicy` on the new scenario's
    world model refined with the true styles (exactly how the experts of the training data were made).
``learned``
    The learned reward, planned by the same planner on a world model of the NEW scenario estimated from its
    exploratory runs and refined with the learned rewards only (``learned_model="refined"``, the default) or not
    refined (``"explore"``). The expert demonstrations never enter it.
``bc``
    Behavioural cloning (:mod:`drive_irl.evaluate.bc`) fitted on the same demonstrations the reward was learned
    from (the training scenario's), applied unchanged.
``default``
    highway-env's own driver: after each reset the ego vehicle is replaced by an
    :class:`highway_env.vehicle.behavior.IDMVehicle` created from it (same position, speed, lane and target speed),
    so that IDM (longitudinal) and MOBIL (lane changes) drive it exactly as they drive the surrounding traffic of
    the default scenarios; the meta-action passed to ``env.step`` is ignored by that vehicle. Its recorded action is
    ``LANE_LEFT`` / ``LANE_RIGHT`` on a step where its target lane moved left / right, else ``IDLE``.

Metrics, per style and driver, each with a 95% interval over episodes:

* **EVD** (expected value difference) under the style's TRUE reward: mean over seeds of ``G_expert - G_driver``,
  where ``G`` is the discounted true-reward return ``sum_t gamma^t w . phi_t`` of the recorded trajectory
  (features of :mod:`drive_irl.features.driving`, ``gamma`` the planner's discount). A crash is absorbing, as in
  the driving MDP the planners use: the first crashed row contributes ``gamma^t w_collision / (1 - gamma)``.
  Paired bootstrap over seeds.
* **collision rate**: share of episodes with a collision (Wilson interval).
* **mean speed** [m/s] and **lane-change rate** [changes per minute; a change is a new lane index on a road
  with the same number of lanes] (bootstrap over episodes).
* **headway distance**: 1-Wasserstein distance [s] between the driver's and the expert's pooled time headways
  (``gap / speed`` clipped to [0, 4] s, 4 s without a leader); **lane-occupancy distance**: total variation
  between the shares of steps spent in each lane (paired bootstrap over seeds; resampled distances are biased
  upwards, so read the interval as a spread).

**SUMO.** The same evaluation runs in SUMO ego scenarios (``scenarios/sumo_transfer/NAME.toml``, given as
``sumo:NAME``; :mod:`drive_irl.sources.sumo_ego`): a libsumo ego driven by the same meta-actions, its world model
estimated the same way (:func:`~drive_irl.sources.sumo_ego.world_model_sumo`), and as ``default`` driver the ego
left to SUMO's own car-following and lane-change models.

An episode that raises inside the simulator or a policy is recorded as ``failed`` with its seed and the error;
it is kept in every statistic: its recorded rows are scored and the failure counts as a collision at the step
it happened (the conservative reading).
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.evaluate.bc import fit_bc
from drive_irl.evaluate.driving import (
    DRIVERS,
    SEED_BASE,
    NetworkDriver,
    TransferError,
    check_reward_features,
    drive,
    episode_metrics,
    episode_returns,
    install_idm_ego,
    learned_driver,
    network_policy,
    time_headways,
)
from drive_irl.evaluate.stats import (
    bootstrap_distance,
    bootstrap_mean,
    learned_minus_bc,
    scenario_learned_minus_bc,
    wilson_interval,
)
from drive_irl.evaluate.transfer_report import (
    markdown_table,
    target_rows,
    targets_tables,
    write_outputs,
)
from drive_irl.features.driving import DEFAULT_FEATURES
from drive_irl.parallel import run_calls
from drive_irl.reward import Reward
from drive_irl.schema import coerce
from drive_irl.serialize import jsonable
from drive_irl.sources.highway import (
    ExpertPolicy,
    Scenario,
    Style,
    load_scenario,
    load_style,
    world_model,
)

# The evaluation lives here; its drivers and per-episode numbers in evaluate.driving, its statistics in
# evaluate.stats and its outputs in evaluate.transfer_report. Their public names are re-exported.
__all__ = [
    "DRIVERS",
    "SEED_BASE",
    "NetworkDriver",
    "TransferError",
    "check_reward_features",
    "drive",
    "episode_metrics",
    "episode_returns",
    "evaluate_transfer",
    "install_idm_ego",
    "learned_driver",
    "learned_minus_bc",
    "markdown_table",
    "network_policy",
    "scenario_learned_minus_bc",
    "target_rows",
    "targets_tables",
    "transfer_targets",
]

METRICS: tuple[str, ...] = ("evd", "return", "collision_rate", "mean_speed", "headway_w1", "lane_occupancy_tv",
                            "lane_change_rate")


# ------------------------------------------------------------------------------------------------ checks


# ------------------------------------------------------------------------------------------------ driving


Policy = Callable[[dict[str, Any], np.random.Generator], int]


# ------------------------------------------------------------------------------------------------ metrics


def _per_episode(table: pd.DataFrame, values: np.ndarray, episodes: Sequence[int]) -> list[np.ndarray]:
    ep = table["episode"].to_numpy()
    return [values[ep == e] for e in episodes]


def _compare(expert: dict, other: dict, lanes: int, rng: np.random.Generator, B: int) -> dict[str, dict]:
    """Distances between a driver's and the expert's episodes (lists aligned by seed)."""
    from scipy.stats import wasserstein_distance

    n = len(expert["episodes"])

    def w1(idx: np.ndarray) -> float:
        a = np.concatenate([expert["thw"][i] for i in idx])
        b = np.concatenate([other["thw"][i] for i in idx])
        return float(wasserstein_distance(a, b)) if len(a) and len(b) else math.nan

    def tv(idx: np.ndarray) -> float:
        a = np.concatenate([expert["lane"][i] for i in idx])
        b = np.concatenate([other["lane"][i] for i in idx])
        if not len(a) or not len(b):
            return math.nan
        ha = np.bincount(np.clip(a, 0, lanes - 1), minlength=lanes) / len(a)
        hb = np.bincount(np.clip(b, 0, lanes - 1), minlength=lanes) / len(b)
        return float(0.5 * np.abs(ha - hb).sum())

    return {"headway_w1": bootstrap_distance(w1, n, rng, B), "lane_occupancy_tv": bootstrap_distance(tv, n, rng, B)}


# ------------------------------------------------------------------------------------------------ the evaluation


def _bar(total: int, desc: str, enabled: bool):
    from tqdm.auto import tqdm

    return tqdm(total=total, desc=desc, leave=False, dynamic_ncols=True, disable=None if enabled else True)


def evaluate_transfer(
    rewards: Mapping[str, Reward],
    scenario_name: str | os.PathLike | Scenario,
    *,
    episodes: int = 10,
    out: str | os.PathLike | None = None,
    true_styles: Mapping[str, Style] | None = None,
    train_demos: pd.DataFrame | None = None,
    seed: int = SEED_BASE,
    explore_episodes: int | None = None,
    refine_episodes: int = 8,
    learned_model: str = "refined",
    features: Sequence[str] = DEFAULT_FEATURES,
    discount: float = 0.9,
    drivers: Sequence[str] = DRIVERS,
    bootstrap: int = 400,
    progress: bool = True,
    log: Callable[[str], None] | None = None,
    client: Any = None,
) -> dict[str, Any]:
    """Closed-loop evaluation of learned rewards in a new scenario; write the report folder when ``out`` is given.

    Parameters
    ----------
    rewards : mapping style name -> Reward
        Learned linear driving rewards, one per style.
    scenario_name : str, path, Scenario or SumoScenario
        The new scenario: a highway-env one (``scenarios/highway/NAME.toml``), or a SUMO ego scenario
        (``"sumo:NAME"`` for ``scenarios/sumo_transfer/NAME.toml``, or such a TOML file).
    episodes : int
        Seeded episodes per driver and style (seeds ``seed .. seed + episodes - 1``, the same for every driver).
    true_styles : mapping style name -> Style, optional
        The true rewards (default: ``load_style(name)`` for each reward's style name).
    train_demos : DataFrame, optional
        The demonstrations the rewards were learned from (rows of style ``"explore"`` are ignored); behavioural
        cloning is fitted per style on them. Without them the ``bc`` driver is skipped (and the summary says so).
    explore_episodes : int, optional
        Exploratory episodes for the new scenario's world models (default: the scenario's ``explore_episodes``).
    learned_model : {"refined", "explore"}
        The learned rewards' world model: refined with the learned rewards, or from exploration only.
    drivers : sequence of str
        Subset of :data:`DRIVERS` (``expert`` is always driven: EVD and the distances need it).
    bootstrap : int
        Bootstrap resamples for the intervals.
    client : dask.distributed.Client, optional
        Run the world models' refinements and the drivers' episodes on this cluster (the numbers do not change:
        every episode is seeded on its own); default: in this process.

    Returns
    -------
    dict
        ``{"scenario", "settings", "summary": {style: {driver: {metric: {mean, lo, hi, n}}}}, "targets",
        "failed": [episode records], "episodes": [per-episode rows], "elapsed_s"}``.

    Raises
    ------
    TransferError
        A reward whose features do not match the scenario's (naming the missing ones), no true reward for a
        style, an unknown driver or world-model option.
    ScenarioError
        A scenario that cannot be loaded or built (naming the file and the config key).
    """
    t0 = time.time()
    say = log or (lambda s: None)
    from drive_irl.sources import sumo_ego

    is_sumo = sumo_ego.is_sumo_scenario(scenario_name)
    if is_sumo:
        sc = (scenario_name if isinstance(scenario_name, sumo_ego.SumoScenario)
              else sumo_ego.load_sumo_scenario(scenario_name))
        world_model_fn, drive_fn = sumo_ego.world_model_sumo, sumo_ego.drive_sumo
    else:
        sc = scenario_name if isinstance(scenario_name, Scenario) else load_scenario(scenario_name)
        world_model_fn, drive_fn = world_model, drive
    features = tuple(features)
    bad = [d for d in drivers if d not in DRIVERS]
    if bad:
        raise TransferError(f"unknown driver(s) {bad}; known: {list(DRIVERS)}")
    if learned_model not in ("refined", "explore"):
        raise TransferError(f"learned_model must be 'refined' or 'explore', got {learned_model!r}")
    if episodes < 1:
        raise TransferError(f"episodes must be >= 1, got {episodes}")
    if not rewards:
        raise TransferError("no reward to evaluate")
    for name, r in rewards.items():
        check_reward_features(r, features, name=f"reward '{name}'", scenario=sc.name)
    truth: dict[str, Style] = {}
    for name in rewards:
        if true_styles and name in true_styles:
            truth[name] = true_styles[name]
        else:
            try:
                truth[name] = load_style(name)
            except DriveIRLError:
                raise TransferError(f"no true reward for style '{name}': pass true_styles (CLI: --true-style "
                                    f"{name}=FILE or a demonstrations table with true weights)") from None
        unknown = sorted(set(truth[name].weights) - set(features))
        if unknown:
            raise TransferError(f"true style '{name}': feature(s) {unknown} not in the scenario's feature set {list(features)}")
    drivers = ["expert"] + [d for d in drivers if d != "expert"]
    bc_note = None
    if "bc" in drivers and train_demos is None:
        drivers.remove("bc")
        bc_note = "skipped: no training demonstrations given"

    # world models of the NEW scenario
    E = explore_episodes or sc.explore_episodes
    say(f"      world models of '{sc.name}': {E} exploratory episodes, refined with the true styles (experts)"
        f" / {'the learned rewards' if learned_model == 'refined' else 'nothing'} (learned)")
    styles = list(rewards)
    learned_styles = [learned_driver(rewards[s], s) for s in styles] if learned_model == "refined" else []
    wm = dict(scenario=sc, episodes=E, refine_episodes=refine_episodes, features=features, discount=discount)
    if client is None:
        bar = _bar(2 * E + refine_episodes * len(styles) * (2 if learned_model == "refined" else 1), "world models",
                   progress)
        m_expert, _ = world_model_fn(refine_styles=[truth[s] for s in styles], progress=bar.update, **wm)
        m_learned, _ = world_model_fn(refine_styles=learned_styles, progress=bar.update, **wm)
        bar.close()
    else:
        # the shared exploration first (cached; highway-env's on the workers), then both refinements side by side
        world_model_fn(**wm, **({} if is_sumo else {"client": client}))
        (m_expert, _), (m_learned, _) = run_calls(world_model_fn, [
            dict(refine_styles=[truth[s] for s in styles], **wm), dict(refine_styles=learned_styles, **wm)], client)

    seeds = [seed + i for i in range(episodes)]
    n_runs = len(styles) * sum(d != "default" for d in drivers) + ("default" in drivers)
    bar = _bar(n_runs * episodes, f"drive {sc.name}", progress)
    tables: list[pd.DataFrame] = []
    records: list[dict] = []
    runs: dict[tuple[str, str], tuple[pd.DataFrame, list]] = {}
    bc_info: dict[str, Any] = {}
    jobs: list[tuple[tuple[str, ...], dict[str, Any]]] = []
    k = 0
    for s in styles:
        for d in drivers:
            if d == "default":
                continue
            if d == "expert":
                pol = ExpertPolicy(m_expert, truth[s].weights)
            elif d == "learned" and rewards[s].network:
                pol = network_policy(rewards[s], m_learned)
            elif d == "learned":
                pol = ExpertPolicy(m_learned, rewards[s].weight_dict())
            else:
                demos = train_demos[train_demos["style"].astype(str) == s]
                pol = fit_bc(demos, source=f"training demonstrations of style '{s}'")
                bc_info[s] = pol.info
            jobs.append(((s, d), dict(scenario=sc, policy=pol, seeds=seeds, style=s, driver=d,
                                      first_episode=k * episodes)))
            k += 1
    if "default" in drivers:
        jobs.append((tuple(styles), dict(scenario=sc, policy=None, seeds=seeds, style="default", driver="default",
                                         idm=True, first_episode=k * episodes)))
    if client is None:
        for j in jobs:
            j[1]["progress"] = bar.update
    driven = run_calls(drive_fn, [j[1] for j in jobs], client,
                       done=(lambda i: bar.update(episodes)) if client is not None else None)
    for (key, kw), result in zip(jobs, driven):
        if kw["driver"] == "default":
            for s in key:
                runs[(s, "default")] = result
        else:
            runs[key] = result
    bar.close()

    # metrics
    dt = sc.disc.decision_period if is_sumo else 1.0 / float(sc.config.get("policy_frequency", 1))
    lanes = sc.disc.lanes
    rng = np.random.default_rng(seed)
    summary: dict[str, Any] = {}
    ep_rows: list[dict] = []
    failed: list[dict] = []
    seen_tables: set[int] = set()
    for (s, d), (tab, rec) in runs.items():
        if id(tab) not in seen_tables:
            seen_tables.add(id(tab))
            tables.append(tab)
            records += rec
            failed += [r for r in rec if r["status"] == "failed"]
    per: dict[tuple[str, str], dict] = {}
    for (s, d), (tab, rec) in runs.items():
        eps = [r["episode"] for r in rec]
        fails = [r["episode"] for r in rec if r["status"] == "failed"]
        m = episode_metrics(tab, rec, dt=dt)
        m["return"] = episode_returns(tab, truth[s].weights, discount=discount, failed=fails).reindex(m.index)
        per[(s, d)] = {"metrics": m, "episodes": eps, "thw": _per_episode(tab, time_headways(tab), eps),
                       "lane": _per_episode(tab, tab["lane"].to_numpy(dtype=float, na_value=0).astype(int), eps),
                       "speed": tab["speed"].to_numpy(float)}
        for e, row in m.iterrows():
            ep_rows.append({"style": s, "driver": d, "episode": int(e), **{c: jsonable(v) for c, v in row.items()}})
    for s in styles:
        ex = per[(s, "expert")]
        summary[s] = {}
        for d in drivers:
            p = per[(s, d)]
            m = p["metrics"]
            k_c = int(m["crashed"].sum())
            cr, lo, hi = wilson_interval(k_c, len(m))
            entry: dict[str, Any] = {
                "return": bootstrap_mean(m["return"].to_numpy(), rng, bootstrap),
                "collision_rate": {"mean": cr, "lo": lo, "hi": hi, "n": len(m)},
                "mean_speed": bootstrap_mean(m["mean_speed"].to_numpy(), rng, bootstrap),
                "lane_change_rate": bootstrap_mean(m["lane_change_rate"].to_numpy(), rng, bootstrap),
                "failed": int(m["failed"].sum()),
                "episodes": len(m),
            }
            diff = ex["metrics"]["return"].to_numpy() - m["return"].to_numpy()
            entry["evd"] = bootstrap_mean(diff, rng, bootstrap)
            entry.update(_compare(ex, p, lanes, rng, bootstrap))
            summary[s][d] = entry
        if bc_note:
            summary[s]["bc"] = {"note": bc_note}
    targets = transfer_targets(summary, ep_rows, bootstrap=bootstrap)

    res: dict[str, Any] = {
        "scenario": sc.to_dict(),
        "settings": {"episodes": episodes, "seeds": [seeds[0], seeds[-1]], "explore_episodes": E,
                     "refine_episodes": refine_episodes, "learned_model": learned_model, "discount": discount,
                     "features": list(features), "drivers": list(drivers), "bootstrap": bootstrap,
                     "default_driver": "highway_env.vehicle.behavior.IDMVehicle.create_from(ego) (IDM + MOBIL)",
                     "world_models": {"expert": m_expert.describe(), "learned": m_learned.describe()}},
        "true_weights": {s: truth[s].weights for s in styles},
        "learned_weights": {s: None if rewards[s].network else rewards[s].weight_dict() for s in styles},
        "bc": bc_info,
        "summary": summary,
        "targets": targets,
        "failed": failed,
        "episodes": ep_rows,
    }
    if is_sumo:
        res["settings"]["default_driver"] = (
            "the ego vType left to SUMO's own models (Krauss car following, LC2013 lane changing; default "
            "speed / lane-change modes)")
        res["settings"]["default_label"] = "default driver (SUMO)"
        res["settings"]["ego"] = {"speed_mode": int(sc.ego["speed_mode"]),
                                  "lane_change_mode": int(sc.ego["lane_change_mode"]),
                                  "collision": "--collision.action warn --collision.mingap-factor 0"}
    res["elapsed_s"] = round(time.time() - t0, 1)
    if out is not None:
        all_tab = coerce(pd.concat(tables, ignore_index=True)) if tables else None
        write_outputs(Path(out), res, all_tab, per, styles, drivers)
        say(f"      transfer report: {out}/report.md")
    return res


def transfer_targets(summary: Mapping[str, Any], episodes: Sequence[Mapping[str, Any]] | None = None,
                     *, bootstrap: int = 400) -> dict[str, dict[str, Any]]:
    """The issue's targets per style: learned beats BC on EVD; collision rate within 10 points of the expert's.

    ``collision_within_10pts`` is two-sided (``|c_learned - c_expert| <= 0.10``); ``collision_not_worse_10pts``
    one-sided (``c_learned <= c_expert + 0.10``: no more dangerous than the expert by more than 10 points). With the
    per-episode rows, ``evd_learned_minus_bc`` is the paired difference (:func:`learned_minus_bc`) and
    ``learned_vs_bc`` says whether its interval lies below 0 (``"better"``), above (``"worse"``) or covers it
    (``"tie"``).
    """
    targets: dict[str, dict[str, Any]] = {}
    for s, by in summary.items():
        t: dict[str, Any] = {}
        if "learned" in by and isinstance(by.get("bc"), dict) and "evd" in by["bc"]:
            t["learned_beats_bc_on_evd"] = bool(by["learned"]["evd"]["mean"] < by["bc"]["evd"]["mean"])
            diff = learned_minus_bc(episodes, s, bootstrap=bootstrap) if episodes else None
            if diff is not None:
                t["evd_learned_minus_bc"] = diff
                t["learned_vs_bc"] = "better" if diff["hi"] < 0 else "worse" if diff["lo"] > 0 else "tie"
        if "learned" in by:
            ce = by["expert"]["collision_rate"]["mean"]
            cl = by["learned"]["collision_rate"]["mean"]
            t["collision_rate_expert"] = ce
            t["collision_rate_learned"] = cl
            t["collision_within_10pts"] = bool(abs(cl - ce) <= 0.10 + 1e-12)
            t["collision_not_worse_10pts"] = bool(cl <= ce + 0.10 + 1e-12)
        targets[s] = t
    return targets



