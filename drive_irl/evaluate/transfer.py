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

import hashlib
import json
import math
import os
import shutil
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.evaluate.bc import fit_bc
from drive_irl.features.driving import DEFAULT_FEATURES, HEADWAY_CLIP, step_features
from drive_irl.parallel import run_calls
from drive_irl.reward import Reward, _jsonable
from drive_irl.schema import ACTIONS, coerce, set_meta, write_table
from drive_irl.sources.highway import (
    ExpertPolicy,
    Scenario,
    Style,
    load_scenario,
    load_style,
    make_env,
    observe,
    world_model,
)

__all__ = [
    "DRIVERS",
    "NetworkDriver",
    "TransferError",
    "check_reward_features",
    "drive",
    "episode_metrics",
    "episode_returns",
    "evaluate_transfer",
    "install_idm_ego",
    "learned_driver",
    "markdown_table",
    "network_policy",
    "transfer_targets",
]

DRIVERS: tuple[str, ...] = ("expert", "learned", "bc", "default")
METRICS: tuple[str, ...] = ("evd", "return", "collision_rate", "mean_speed", "headway_w1", "lane_occupancy_tv",
                            "lane_change_rate")
SEED_BASE = 900_000  # traffic seeds of the evaluation: far from the exploration (10_000+) and demo seeds


class TransferError(DriveIRLError):
    """A reward that cannot be planned in the scenario (features, kind), or no true reward to compare with."""


# ------------------------------------------------------------------------------------------------ checks


def check_reward_features(reward: Reward, features: Sequence[str], *, name: str = "reward", scenario: str = "") -> None:
    """Refuse a reward that is not a linear driving reward over exactly the scenario's features, or a deep one
    (``network``, ``kind`` driving or tabular, e.g. from ``drive-irl fit --method deep``) whose network inputs
    the scenario does not all compute.

    Raises
    ------
    TransferError
        Naming the features the reward lacks and those the scenario does not compute.
    """
    where = f" of scenario '{scenario}'" if scenario else ""
    if reward.network:
        from drive_irl.export import network_inputs

        if reward.kind not in ("driving", "tabular"):
            raise TransferError(f"{name}: kind is '{reward.kind}', expected a 'driving' reward")
        missing = [f for f in network_inputs(reward) if f not in features]
        if missing:
            raise TransferError(f"{name}: field 'network.inputs' has {missing}, not in the feature set{where} "
                                f"{list(features)}")
        return
    if reward.kind != "driving":
        raise TransferError(f"{name}: kind is '{reward.kind}', expected a 'driving' reward")
    have = list(reward.feature_names)
    missing = [f for f in features if f not in have]
    extra = [f for f in have if f not in features]
    if missing or extra:
        parts = []
        if missing:
            parts.append(f"missing feature(s) {missing}")
        if extra:
            parts.append(f"feature(s) {extra} not in the scenario")
        raise TransferError(f"{name}: features do not match the feature set{where} {list(features)}: "
                            + "; ".join(parts))


class NetworkDriver:
    """A deep reward as a world-model refinement driver (:func:`~drive_irl.sources.highway.estimate_world_model`):
    its refinement episodes are driven by the network's soft-optimal policy on the first model, as a linear
    learned reward's are by its :class:`ExpertPolicy`. The network file's contents identify it in the cache.
    """

    def __init__(self, reward: Reward, name: str = "deep reward"):
        from drive_irl.export import network_inputs

        path = (reward.network or {}).get("resolved_path") or (reward.network or {}).get("path")
        if not path or not Path(path).exists():
            raise TransferError(f"{name}: field 'network.path' names no network file ({path!r}); save the reward "
                                "with drive_irl.export.save_deep_reward")
        self.reward, self.name = reward, name
        self._key = {"network": hashlib.sha1(Path(path).read_bytes()).hexdigest(), "inputs": network_inputs(reward),
                     "format": reward.network.get("format")}

    def refine_key(self) -> dict[str, Any]:
        return self._key

    def refine_policy(self, model: Any):
        return network_policy(self.reward, model)


def learned_driver(reward: Reward, label: str) -> Style | NetworkDriver:
    """The refinement driver of a learned reward's world model: its :class:`NetworkDriver` for a deep reward,
    else the :class:`Style` of its linear weights (named ``"<label> (learned)"``)."""
    if reward.network:
        return NetworkDriver(reward, name=f"reward '{label}'")
    return Style(f"{label} (learned)", reward.weight_dict())


def network_policy(reward: Reward, model: Any):
    """Soft-optimal driver of a deep reward on a driving world model: the network's reward table
    (:func:`~drive_irl.evaluate.metrics.reward_table`), planned like :class:`ExpertPolicy`."""
    from drive_irl.evaluate.metrics import TablePolicy, reward_table

    return TablePolicy(model, reward_table(reward, model))


# ------------------------------------------------------------------------------------------------ driving


def install_idm_ego(env) -> Any:
    """Replace the ego of a freshly reset highway-env environment by an IDM/MOBIL vehicle; return it.

    The new vehicle is ``IDMVehicle.create_from(ego)`` (same position, heading, speed, lane, target speed, route)
    and takes the ego's place in ``road.vehicles`` and ``controlled_vehicles``, so that collisions, termination
    and :func:`~drive_irl.sources.highway.observe` follow it. It ignores the meta-actions given to ``env.step``.
    """
    from highway_env.vehicle.behavior import IDMVehicle

    u = env.unwrapped
    ego = u.vehicle
    idm = IDMVehicle.create_from(ego)
    idm.check_collisions = True
    vs = u.road.vehicles
    vs[vs.index(ego)] = idm
    u.controlled_vehicles = [idm]
    return idm


def _lane_from_right(env, lane_index) -> int:
    side = env.unwrapped.road.network.all_side_lanes(lane_index)
    return len(side) - 1 - lane_index[2]


Policy = Callable[[dict[str, Any], np.random.Generator], int]


def drive(
    scenario: Scenario,
    policy: Policy | None,
    *,
    seeds: Sequence[int],
    style: str,
    driver: str,
    first_episode: int = 0,
    idm: bool = False,
    progress: Callable[[int], None] | None = None,
) -> tuple[pd.DataFrame, list[dict[str, Any]]]:
    """Drive one policy on the given traffic seeds; return the trajectory table and one record per episode.

    Parameters
    ----------
    policy : callable or None
        ``policy(row, rng) -> action index``; ``None`` with ``idm=True`` (the default driver).
    seeds : sequence of int
        Traffic seeds, one episode each; episode ``first_episode + i`` uses ``seeds[i]``. The policy's random
        draws come from ``numpy.random.default_rng([seed, 1_000_003, 0])``, as in
        :func:`drive_irl.sources.highway.rollout`.
    idm : bool
        Drive the ego by highway-env's IDM/MOBIL model (:func:`install_idm_ego`).

    Returns
    -------
    (table, records)
        ``table``: trajectory table (``drive_irl.schema``) with column ``style`` = ``style`` and the extra
        column ``driver``. ``records``: ``{driver, style, seed, episode, status ("ok" | "failed"), error,
        rows}``; a failed episode keeps the rows recorded before the failure.
    """
    from drive_irl.sources.highway import _to_table

    env = make_env(scenario)
    u = env.unwrapped
    pf = float(u.config.get("policy_frequency", 1))
    dt = 1.0 / pf
    steps = int(u.config.get("duration", 40) * pf)
    rows: list[dict] = []
    records: list[dict[str, Any]] = []
    try:
        for i, seed in enumerate(seeds):
            ep = first_episode + i
            ep_rows: list[dict] = []
            status, error = "ok", None
            try:
                env.reset(seed=int(seed))
                if idm:
                    install_idm_ego(env)
                rng = np.random.default_rng([int(seed), 1_000_003, 0])
                for k in range(steps):
                    row = observe(env)
                    row.update(episode=ep, vehicle="ego", t=k * dt, style=style)
                    if idm:
                        before = _lane_from_right(env, env.unwrapped.vehicle.target_lane_index)
                        seg = env.unwrapped.vehicle.target_lane_index[:2]
                        a = ACTIONS.index("IDLE")
                    else:
                        a = int(policy(row, rng))
                    row["action"] = ACTIONS[a]
                    ep_rows.append(row)
                    _, _, term, trunc, _ = env.step(a)
                    if idm:
                        tl = env.unwrapped.vehicle.target_lane_index
                        if tl[:2] == seg:
                            after = _lane_from_right(env, tl)
                            row["action"] = "LANE_LEFT" if after > before else "LANE_RIGHT" if after < before else "IDLE"
                    if term or trunc:
                        break
                row = observe(env)
                row.update(episode=ep, vehicle="ego", t=len(ep_rows) * dt, style=style, action=None)
                ep_rows.append(row)
            except Exception as exc:  # a simulator or policy failure is a result, not a reason to stop
                status, error = "failed", f"{type(exc).__name__}: {exc}"
                try:
                    env.close()
                finally:
                    env = make_env(scenario)
            rows += ep_rows
            records.append({"driver": driver, "style": style, "seed": int(seed), "episode": ep, "status": status,
                            "error": error, "rows": len(ep_rows)})
            if progress:
                progress(1)
    finally:
        env.close()
    if rows:
        table = _to_table(rows)
    else:
        from drive_irl.schema import empty_table

        table = empty_table()
    table["driver"] = driver
    return table, records


# ------------------------------------------------------------------------------------------------ metrics


def episode_returns(table: pd.DataFrame, weights: Mapping[str, float], *, discount: float,
                    failed: Sequence[int] = ()) -> pd.Series:
    """Discounted true-reward return of each episode of a trajectory table, indexed by episode.

    ``G = sum_t gamma^t w . phi_t`` over the rows in time order up to the first crashed row, which stands for
    the absorbing crashed state of the driving MDP: it contributes ``gamma^t w_collision / (1 - gamma)`` (the
    crashed state's only feature is ``collision``). An episode in ``failed`` gets the same collision tail at the
    step after its last recorded row.
    """
    names = list(weights)
    w = np.array([weights[n] for n in names])
    d = table.sort_values(["episode", "t"], kind="stable")  # step_features' accel fallback differences rows in time order
    r = step_features(d, names).to_numpy() @ w if len(d) else np.zeros(0)
    return discounted_returns(d, r, float(weights.get("collision", 0.0)), discount=discount, failed=failed)


def discounted_returns(table: pd.DataFrame, r: np.ndarray, crash_reward: float, *, discount: float,
                       failed: Sequence[int] = ()) -> pd.Series:
    """Discounted return per episode from per-row rewards ``r`` (in ``table``'s row order).

    Rows count in time order up to the first crashed row, which stands for the absorbing crashed state: it adds
    ``gamma^t crash_reward / (1 - gamma)``; a failed episode gets that tail after its last row. Shared by
    :func:`episode_returns` and the planner-side metrics in :mod:`drive_irl.evaluate.metrics`.
    """
    tail = crash_reward / (1.0 - discount)
    out: dict[int, float] = {}
    if len(table):
        order = np.lexsort((table["t"].to_numpy(float), table["episode"].to_numpy()))
        ep = table["episode"].to_numpy()[order]
        rr_all = np.nan_to_num(np.asarray(r, dtype=float)[order])  # a row without an action has no (s, a) reward
        cc_all = table["crashed"].to_numpy(bool)[order]
        failed_set = {int(e) for e in failed}
        for e in np.unique(ep):
            idx = ep == e
            rr, cc = rr_all[idx], cc_all[idx]
            hit = np.flatnonzero(cc)
            n = hit[0] if len(hit) else len(rr)
            g = float((discount ** np.arange(n)) @ rr[:n])
            if len(hit) or int(e) in failed_set:
                g += discount ** n * tail
            out[int(e)] = g
    for e in failed:  # a failure before the first row
        out.setdefault(int(e), tail)
    return pd.Series(out, name="return", dtype=float).sort_index()


def _thw(table: pd.DataFrame) -> np.ndarray:
    speed = table["speed"].to_numpy(float)
    gap = table["gap"].to_numpy(dtype=float, na_value=np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        thw = np.where(np.isnan(gap), HEADWAY_CLIP, gap / np.maximum(speed, 0.1))
    return np.clip(thw, 0.0, HEADWAY_CLIP)


def episode_metrics(table: pd.DataFrame, records: Sequence[Mapping[str, Any]], *, dt: float) -> pd.DataFrame:
    """Per-episode metrics: crashed (a failure counts), mean speed [m/s], lane changes per minute, steps."""
    rec = pd.DataFrame(list(records)).set_index("episode")
    out = pd.DataFrame(index=rec.index)
    out["seed"] = rec["seed"]
    out["failed"] = rec["status"] == "failed"
    g = table.sort_values(["episode", "t"], kind="stable").groupby("episode", sort=True)
    crashed = g["crashed"].any() if len(table) else pd.Series(dtype=bool)
    out["crashed"] = crashed.reindex(out.index).fillna(False).astype(bool) | out["failed"]
    out["mean_speed"] = g["speed"].mean().reindex(out.index) if len(table) else np.nan

    def changes(d: pd.DataFrame) -> float:
        lane = d["lane"].to_numpy(dtype=float, na_value=np.nan)
        lanes = d["lanes"].to_numpy(dtype=float, na_value=np.nan)
        same = lanes[1:] == lanes[:-1]
        n = int(((lane[1:] != lane[:-1]) & same).sum())
        minutes = (len(d) - 1) * dt / 60.0
        return n / minutes if minutes > 0 else np.nan

    out["lane_change_rate"] = (g[["lane", "lanes"]].apply(changes).reindex(out.index) if len(table) else np.nan)
    out["steps"] = rec["rows"]
    return out


def _wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float, float]:
    if n == 0:
        return (math.nan, math.nan, math.nan)
    p = k / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (p, max(0.0, c - h), min(1.0, c + h))


def _boot_mean(x: np.ndarray, rng: np.random.Generator, B: int) -> dict[str, float]:
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) == 0:
        return {"mean": math.nan, "lo": math.nan, "hi": math.nan, "n": 0}
    bs = rng.choice(x, size=(B, len(x)), replace=True).mean(axis=1)
    return {"mean": float(x.mean()), "lo": float(np.quantile(bs, 0.025)), "hi": float(np.quantile(bs, 0.975)),
            "n": len(x)}


def _boot_distance(dist: Callable[[np.ndarray], float], n: int, rng: np.random.Generator, B: int) -> dict[str, float]:
    """A distance between two sets of episodes paired by seed, and a bootstrap over seed indices."""
    if n == 0:
        return {"mean": math.nan, "lo": math.nan, "hi": math.nan, "n": 0}
    full = dist(np.arange(n))
    bs = np.array([dist(rng.integers(0, n, n)) for _ in range(B)])
    bs = bs[~np.isnan(bs)]
    lo, hi = (np.quantile(bs, [0.025, 0.975]) if len(bs) else (math.nan, math.nan))
    return {"mean": float(full), "lo": float(lo), "hi": float(hi), "n": int(n)}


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

    return {"headway_w1": _boot_distance(w1, n, rng, B), "lane_occupancy_tv": _boot_distance(tv, n, rng, B)}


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
        per[(s, d)] = {"metrics": m, "episodes": eps, "thw": _per_episode(tab, _thw(tab), eps),
                       "lane": _per_episode(tab, tab["lane"].to_numpy(dtype=float, na_value=0).astype(int), eps),
                       "speed": tab["speed"].to_numpy(float)}
        for e, row in m.iterrows():
            ep_rows.append({"style": s, "driver": d, "episode": int(e), **{c: _jsonable(v) for c, v in row.items()}})
    for s in styles:
        ex = per[(s, "expert")]
        summary[s] = {}
        for d in drivers:
            p = per[(s, d)]
            m = p["metrics"]
            k_c = int(m["crashed"].sum())
            cr, lo, hi = _wilson(k_c, len(m))
            entry: dict[str, Any] = {
                "return": _boot_mean(m["return"].to_numpy(), rng, bootstrap),
                "collision_rate": {"mean": cr, "lo": lo, "hi": hi, "n": len(m)},
                "mean_speed": _boot_mean(m["mean_speed"].to_numpy(), rng, bootstrap),
                "lane_change_rate": _boot_mean(m["lane_change_rate"].to_numpy(), rng, bootstrap),
                "failed": int(m["failed"].sum()),
                "episodes": len(m),
            }
            diff = ex["metrics"]["return"].to_numpy() - m["return"].to_numpy()
            entry["evd"] = _boot_mean(diff, rng, bootstrap)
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
        _write(Path(out), res, all_tab, per, styles, drivers)
        say(f"      transfer report: {out}/report.md")
    return res


def learned_minus_bc(episodes: Sequence[Mapping[str, Any]], style: str, *, bootstrap: int = 400,
                     seed: int = 0) -> dict[str, float] | None:
    """EVD of the learned reward minus that of BC, paired by episode seed, with a 95% bootstrap interval.

    ``EVD_learned - EVD_bc = mean over seeds of (G_bc - G_learned)``: negative means the learned reward earns more
    of the true reward than BC on the same traffic. ``None`` without both drivers.
    """
    diff = _paired_bc_gaps(episodes, [style])
    return None if diff is None else _boot_mean(diff, np.random.default_rng([seed, 7]), bootstrap)


def scenario_learned_minus_bc(episodes: Sequence[Mapping[str, Any]], *, bootstrap: int = 400,
                              seed: int = 0) -> dict[str, float] | None:
    """:func:`learned_minus_bc` over all styles of a scenario: per seed the mean over styles, then the bootstrap.

    Every style drives the same traffic seeds, so the styles' differences are averaged per seed before resampling
    seeds (a style-balanced mean with its interval). ``None`` unless every style has both drivers on a seed.
    """
    styles = sorted({r["style"] for r in episodes if r.get("driver") == "learned"})
    diff = _paired_bc_gaps(episodes, styles)
    return None if diff is None else _boot_mean(diff, np.random.default_rng([seed, 8]), bootstrap)


def _paired_bc_gaps(episodes: Sequence[Mapping[str, Any]], styles: Sequence[str]) -> np.ndarray | None:
    """Per traffic seed common to every style: the mean over ``styles`` of ``G_bc - G_learned`` (rows are paired
    by ``seed``; ``episode`` numbers differ between drivers)."""
    per = []
    for st in styles:
        g = {d: {int(r.get("seed", r["episode"])): float(r["return"]) for r in episodes
                 if r.get("style") == st and r.get("driver") == d and r.get("return") is not None}
             for d in ("learned", "bc")}
        per.append({e: g["bc"][e] - g["learned"][e] for e in set(g["learned"]) & set(g["bc"])})
    common = sorted(set.intersection(*(set(p) for p in per))) if per else []
    if not common:
        return None
    return np.array([np.mean([p[e] for p in per]) for e in common])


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


#: Header of the targets table rendered by :func:`target_rows` (after the optional prefix columns).
TARGETS_HEADER = ("learned beats BC on EVD | learned − BC EVD [95%] | collision rate expert / learned | "
                  "within 10 points | not worse by > 10 points |")


# ------------------------------------------------------------------------------------------------ report


LABELS = {"expert": "expert (true reward)", "learned": "learned reward", "bc": "behavioural cloning",
          "default": "default driver (IDM/MOBIL)"}
COLORS = {"expert": "#4c72b0", "learned": "#55a868", "bc": "#c44e52", "default": "#8c8c8c"}


def _label(res: Mapping[str, Any], driver: str) -> str:
    """Legend label of a driver (the SUMO default driver is not IDM/MOBIL)."""
    if driver == "default" and res.get("settings", {}).get("default_label"):
        return str(res["settings"]["default_label"])
    return LABELS[driver]


def _fmt(e: Mapping[str, Any] | None, digits: int = 2) -> str:
    if not e or "mean" not in e or e["mean"] is None or (isinstance(e["mean"], float) and math.isnan(e["mean"])):
        return "–"
    return f"{e['mean']:.{digits}f} [{e['lo']:.{digits}f}, {e['hi']:.{digits}f}]"


def target_rows(targets: Mapping[str, Mapping[str, Any]], *, prefix: str = "") -> list[str]:
    """Markdown rows of the targets table, one per style (columns: :data:`TARGETS_HEADER`)."""
    rows = []
    for s, t in targets.items():
        b = t.get("learned_beats_bc_on_evd")
        diff = t.get("evd_learned_minus_bc")
        rows.append(f"| {prefix}{s} | {'–' if b is None else ('yes' if b else 'no')} | "
                    f"{_fmt(diff, 1)}{' (' + t['learned_vs_bc'] + ')' if diff else ''} | "
                    f"{t.get('collision_rate_expert', float('nan')):.2f} / {t.get('collision_rate_learned', float('nan')):.2f} | "
                    f"{'yes' if t.get('collision_within_10pts') else 'no'} | "
                    f"{'yes' if t.get('collision_not_worse_10pts') else 'no'} |")
    return rows


def targets_tables(results: Mapping[str, Mapping[str, Any]], *, prefix: str = "") -> list[str]:
    """Markdown of the targets over several scenarios (``{name: transfer result}``): one row per scenario and
    style (:func:`target_rows`), then the style-balanced learned-minus-BC EVD per scenario
    (:func:`scenario_learned_minus_bc`). ``prefix`` goes before each scenario name (e.g. ``"sumo:"``)."""
    lines = ["| scenario | style | " + TARGETS_HEADER, "|---" * 7 + "|"]
    for name, res in results.items():
        lines += target_rows(res["targets"], prefix=f"{prefix}{name} | ")
    lines += ["", "| scenario | learned − BC EVD, all styles (paired by seed) [95%] |", "|---|---|"]
    for name, res in results.items():
        d = scenario_learned_minus_bc(res.get("episodes") or [], bootstrap=res["settings"].get("bootstrap", 400))
        lines.append(f"| {prefix}{name} | " + ("–" if d is None else f"{d['mean']:.2f} [{d['lo']:.2f}, {d['hi']:.2f}]")
                     + " |")
    return lines


def markdown_table(res: Mapping[str, Any], *, scenario_column: bool = False) -> list[str]:
    """The report's main table as Markdown lines (one row per style and driver)."""
    head = ("| scenario " if scenario_column else "") + "| style | driver | EVD | collision rate | headway W1 [s] | " \
        "lane-occupancy TV | mean speed [m/s] | lane changes / min | failed |"
    lines = [head, "|---" * (head.count("|") - 1) + "|"]
    for s, by in res["summary"].items():
        for d in DRIVERS:
            e = by.get(d)
            if e is None:
                continue
            pre = f"| {res['scenario']['name']} " if scenario_column else ""
            if "note" in e:
                lines.append(pre + f"| {s} | {d} | {e['note']} |" + " |" * 6)
                continue
            evd = "0 (reference)" if d == "expert" else _fmt(e["evd"])
            lines.append(pre + f"| {s} | {d} | {evd} | {_fmt(e['collision_rate'])} | "
                         f"{'–' if d == 'expert' else _fmt(e['headway_w1'])} | "
                         f"{'–' if d == 'expert' else _fmt(e['lane_occupancy_tv'])} | {_fmt(e['mean_speed'], 1)} | "
                         f"{_fmt(e['lane_change_rate'], 1)} | {e['failed']}/{e['episodes']} |")
    return lines


def _write(out: Path, res: dict, table: pd.DataFrame | None, per: dict, styles: list[str], drivers: list[str]) -> None:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        (tmp / "transfer.json").write_text(json.dumps(_jsonable(res), indent=2))
        pd.DataFrame(res["episodes"]).to_csv(tmp / "episodes.csv", index=False)
        if table is not None and len(table):
            table = table.copy()
            set_meta(table, scenario=res["scenario"], true_weights=res["true_weights"])
            write_table(table, tmp / "trajectories.parquet")
        _plots(tmp, res, per, styles, drivers)
        _report(tmp, res)
        if out.exists():
            old = out.with_name(f".{out.name}.old-{os.getpid()}")
            os.replace(out, old)
            shutil.rmtree(old, ignore_errors=True)
        os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _plots(tmp: Path, res: dict, per: dict, styles: list[str], drivers: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("evd", "EVD (true reward)"), ("collision_rate", "collision rate"), ("headway_w1", "headway W1 [s]"),
              ("lane_occupancy_tv", "lane-occupancy TV"), ("mean_speed", "mean speed [m/s]"),
              ("lane_change_rate", "lane changes / min")]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.3 * len(panels), 3.4))
    x = np.arange(len(styles))
    wbar = 0.8 / len(drivers)
    for ax, (key, title) in zip(axes, panels):
        for j, d in enumerate(drivers):
            vals, lo, hi = [], [], []
            for s in styles:
                e = res["summary"][s].get(d, {}).get(key) or {}
                m = e.get("mean", np.nan)
                vals.append(m)
                # a resampled distance's interval need not contain the full-sample value (upward bias)
                lo.append(max(m - e.get("lo", m), 0.0))
                hi.append(max(e.get("hi", m) - m, 0.0))
            ax.bar(x + (j - (len(drivers) - 1) / 2) * wbar, vals, wbar, yerr=[lo, hi], capsize=2,
                   color=COLORS[d], label=_label(res, d))
        ax.set_xticks(x, styles, rotation=30, ha="right")
        ax.set_title(title, fontsize=10)
        ax.axhline(0, color="k", lw=0.5)
    # one legend for all panels, below them: inside a panel it covered bars
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(drivers), fontsize=8, frameon=False)
    fig.suptitle(f"transfer to '{res['scenario']['name']}': {res['settings']['episodes']} episodes per driver "
                 "(95% intervals)", fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(tmp / "metrics.png", dpi=110)
    plt.close(fig)
    for key, xlabel, bins in [("thw", "time headway [s] (4 = no leader within range)", np.linspace(0, HEADWAY_CLIP, 21)),
                              ("speed", "speed [m/s]", np.linspace(0, 40, 21))]:
        fig, axes = plt.subplots(1, len(styles), figsize=(4.2 * len(styles), 3.2), sharey=True)
        axes = np.atleast_1d(axes)
        for ax, s in zip(axes, styles):
            for d in drivers:
                p = per[(s, d)]
                v = np.concatenate(p["thw"]) if key == "thw" else p["speed"]
                if len(v):
                    ax.hist(v, bins=bins, histtype="step", density=True, lw=1.5, color=COLORS[d], label=_label(res, d))
            ax.set_title(s)
            ax.set_xlabel(xlabel)
        axes[0].set_ylabel("density")
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(tmp / ("headway_hist.png" if key == "thw" else "speed_hist.png"), dpi=110)
        plt.close(fig)


def _report(tmp: Path, res: dict) -> None:
    st = res["settings"]
    sc = res["scenario"]
    lines = [
        f"# Transfer to new traffic: scenario `{sc['name']}`", "",
        f"{sc['env_id']}, config `{json.dumps(sc['config'])}`. {st['episodes']} seeded episodes per driver and "
        f"style (traffic seeds {st['seeds'][0]}..{st['seeds'][1]}, the same for every driver). World models of this "
        f"scenario from {st['explore_episodes']} exploratory episodes; the experts' refined with the true styles, "
        f"the learned rewards' {'refined with the learned rewards' if st['learned_model'] == 'refined' else 'not refined'}"
        f" ({st['refine_episodes']} episodes per style). Default driver: {st['default_driver']}. Discount "
        f"{st['discount']}; 95% intervals (Wilson for collision rates, bootstrap over seeds otherwise). "
        f"Elapsed {res['elapsed_s']:.0f} s.", "",
        "EVD = mean over seeds of (true-reward discounted return of the expert - that of the driver); lower is "
        "better, 0 is the expert. Headway W1 and lane-occupancy TV are distances to the expert's distributions.", "",
    ]
    lines += markdown_table(res)
    lines += ["", "## Targets", "", "| style | " + TARGETS_HEADER, "|---" * 6 + "|"]
    lines += target_rows(res["targets"])
    overall = scenario_learned_minus_bc(res["episodes"], bootstrap=res["settings"]["bootstrap"])
    if overall is not None:
        lines += ["", f"All styles (mean over styles per seed, paired): learned − BC EVD {_fmt(overall, 2)}."]
    if res["failed"]:
        lines += ["", "## Failed episodes (kept in the statistics as collisions)", ""]
        for r in res["failed"]:
            lines.append(f"- {r['driver']} / {r['style']}: seed {r['seed']}: {r['error']}")
    else:
        lines += ["", "No episode failed."]
    if res.get("bc"):
        lines += ["", "## Behavioural cloning fits (training scenario)", ""]
        for s, info in res["bc"].items():
            lines.append(f"- {s}: {info['rows']} rows, training accuracy {info['train_accuracy']:.3f}")
    lines += ["", "![metrics](metrics.png)", "", "![headway histograms](headway_hist.png)", "",
              "![speed histograms](speed_hist.png)", "",
              "Files: `transfer.json` (every number), `episodes.csv` (per-episode metrics), `trajectories.parquet` "
              "(every recorded step, column `driver`).", ""]
    (tmp / "report.md").write_text("\n".join(lines))
