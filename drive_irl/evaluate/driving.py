"""Closed-loop drives in highway-env: the drivers of an evaluation (a reward's soft-optimal planner, a deep
reward's reward table, IDM/MOBIL) and the per-episode numbers computed from their recorded trajectories
(discounted returns under a reward, collision, speed, lane changes, time headways).

Used by the transfer evaluation (:mod:`drive_irl.evaluate.transfer`) and by ``drive-irl drive``
(:mod:`drive_irl.evaluate.metrics`).
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import DEFAULT_FEATURES, HEADWAY_CLIP, step_features
from drive_irl.reward import Reward
from drive_irl.schema import ACTIONS
from drive_irl.sources.highway import (
    ExpertPolicy,
    Policy,
    Scenario,
    Style,
    make_env,
    observe,
)


class TransferError(DriveIRLError):
    """A reward that cannot be planned in the scenario (features, kind), or no true reward to compare with."""


DRIVERS: tuple[str, ...] = ("expert", "learned", "bc", "default")
SEED_BASE = 900_000  # traffic seeds of the evaluation: far from the exploration (10_000+) and demo seeds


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
        from drive_irl.networks import network_inputs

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
        from drive_irl.networks import network_inputs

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
    (:func:`reward_table`), planned like :class:`ExpertPolicy`."""
    return TablePolicy(model, reward_table(reward, model))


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


def lane_from_right(env, lane_index) -> int:
    side = env.unwrapped.road.network.all_side_lanes(lane_index)
    return len(side) - 1 - lane_index[2]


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
    from drive_irl.sources.highway import rollout_table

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
                        before = lane_from_right(env, env.unwrapped.vehicle.target_lane_index)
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
                            after = lane_from_right(env, tl)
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
        table = rollout_table(rows)
    else:
        from drive_irl.schema import empty_table

        table = empty_table()
    table["driver"] = driver
    return table, records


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


def time_headways(table: pd.DataFrame) -> np.ndarray:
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


def _table_policy_class():
    from drive_irl.mdp.tabular import soft_value_iteration

    class TablePolicy(ExpertPolicy):
        """The soft-optimal driver of a reward table ``r[s, a]`` (ExpertPolicy's action choice, another reward)."""

        def __init__(self, model: Any, r: np.ndarray):
            self.model = model
            self.weights = None
            self.greedy = False
            self.epsilon = 0.0
            plan = soft_value_iteration(model.mdp, np.asarray(r, dtype=float))
            self.pi = plan.pi
            self.Q = plan.Q

    return TablePolicy


def TablePolicy(model: Any, r: np.ndarray):
    """Soft-optimal policy of a reward table ``r`` (S, A) on a driving MDP, used like ExpertPolicy."""
    return _table_policy_class()(model, r)


def table_features(reward: Reward, sc: Any, name: str) -> tuple[str, ...]:
    """Driving features of the world model for a deep or tabular reward (raises when it cannot be planned)."""
    from drive_irl.features.driving import DRIVING_FEATURES
    from drive_irl.mdp.driving import Discretisation
    from drive_irl.networks import network_inputs

    if reward.network and reward.kind in ("driving", "tabular"):
        inputs = tuple(network_inputs(reward))
        unknown = [f for f in inputs if f not in DRIVING_FEATURES]
        if unknown:
            raise TransferError(f"{name}: field 'network.inputs' has {unknown}, not driving features; cannot plan it")
        return inputs
    mdp = reward.mdp or {}
    if reward.kind == "tabular" and mdp.get("type") == "driving" and "discretisation" in mdp:
        disc = Discretisation.from_dict(mdp["discretisation"])
        if disc != sc.disc:
            raise TransferError(f"{name}: field 'mdp.discretisation' {disc.to_dict()} is not scenario "
                                f"'{sc.name}''s {sc.disc.to_dict()}; a tabular reward plans only on its own states")
        return tuple(mdp.get("features") or DEFAULT_FEATURES)
    raise TransferError(f"{name}: kind is '{reward.kind}', expected a 'driving' reward (or a tabular one of the "
                        "driving MDP)")


def reward_table(reward: Reward, model: Any) -> np.ndarray:
    """A deep or tabular reward on a driving MDP's state-action pairs, shape (S, A).

    A network gets each pair's features in the order of its inputs (``network.inputs``), whatever the order of
    the MDP's ``feature_names``."""
    S, A, K = model.mdp.features.shape
    if reward.network:
        from drive_irl.networks import load_network_module, network_inputs

        cols = [list(model.feature_names).index(f) for f in network_inputs(reward)]
        X = model.mdp.features.reshape(S * A, K)[:, cols]
        return load_network_module(reward).values(X).reshape(S, A)
    t = reward._state_table(S)
    return np.repeat(t[:, None], A, axis=1) if t.ndim == 1 else t
