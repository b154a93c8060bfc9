"""A closed-loop SUMO ego driven by meta-actions, its world model and experts (transfer to new traffic, issue 7).

The highway-env side (:mod:`drive_irl.sources.highway`) drives an ego by meta-actions once per decision period;
this module does the same in SUMO through libsumo, so that the same planner (:class:`ExpertPolicy` on a driving
MDP estimated from exploratory runs) drives in SUMO traffic and the same transfer evaluation
(:mod:`drive_irl.evaluate.transfer`) compares learned rewards, experts, behavioural cloning and SUMO's own driver.

An *ego scenario* is a TOML file in ``scenarios/sumo_transfer/`` (see :func:`load_sumo_scenario`): a ``.sumocfg``
(the surrounding traffic, SUMO's vTypes of ``scenarios/sumo/``), the ego's route, warm-up, episode length and
vehicle parameters, and the discretisation of the driving MDP. Referred to as ``sumo:NAME`` on the command line.

The episode, per traffic seed (SUMO's ``--seed``):

1. SUMO starts the scenario and runs ``depart`` seconds of warm-up so that the road fills with traffic.
2. The ego (vType ``ego``: a copy of SUMO's default passenger car with the scenario's ``[ego]`` parameters and no
   dawdling, ``sigma = 0``) is inserted at the start of its route; insertion waits (up to ``insert_timeout``
   seconds) until SUMO finds room.
3. Once per decision period (one SUMO step of the shipped configs, 1 s) the ego's row is recorded (same columns
   as highway-env's :func:`~drive_irl.sources.highway.observe`, see :meth:`SumoEgo.observe`) and the policy's
   meta-action applied: ``FASTER`` / ``SLOWER`` move the target speed one step on the discretisation's speed
   grid (``vehicle.setSpeed``; the ego reaches it within its ``accel`` / ``decel`` limits, 5 / 7.5 m/s^2 by
   default, i.e. one grid step of 5 m/s within one period), ``LANE_LEFT`` / ``LANE_RIGHT`` request the adjacent
   lane with ``vehicle.changeLane(ego, lane, period)`` (ignored where there is no such lane, as in highway-env).
4. The episode ends when the ego collides, leaves the network, or after ``duration`` seconds.

**Why the ego's decisions matter (speed / lane-change modes).** SUMO's car-following and lane-change models
are collision-free by construction; a TraCI ego under the default modes would brake for every leader and refuse
every unsafe lane change, so every policy would be crash-free. As in highway-env, where the ego tracks its
target speed without braking for the leader and changes lane on request, the ego here runs with
``speedMode = 6`` (respect its own maximum acceleration and deceleration, *not* the safe speed to the leader, nor
junction right of way: the motorways have none) and ``laneChangeMode = 0`` (no lane change of its own; a TraCI
request is executed without regard to the other drivers). SUMO runs with ``--collision.action warn`` (the
shipped configs) and ``--collision.mingap-factor 0`` (a collision is a physical overlap, not an intrusion into
the minGap), and a step in which the ego is in ``simulation.getCollidingVehiclesIDList()`` -- as collider or
victim, e.g. cut in behind a follower that cannot stop -- is recorded as ``crashed``.

**Default driver.** The same ego vehicle with SUMO's default modes (speedMode 31, laneChangeMode 1621): SUMO's
car-following (Krauss) and lane-change (LC2013) models drive it, as they drive the traffic. Its recorded action
is ``LANE_LEFT`` / ``LANE_RIGHT`` on a step where its lane index on the same edge went up / down, else ``IDLE``
(the convention of highway-env's default driver in :mod:`drive_irl.evaluate.transfer`).
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import os
import tempfile
import tomllib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.features.driving import DEFAULT_FEATURES
from drive_irl.mdp.driving import DISCRETISATION_KEYS, Discretisation, DrivingMDP
from drive_irl.schema import ACTIONS, coerce, empty_table, set_meta, validate
from drive_irl.sources.highway import (
    EXPLORE_EPISODE_BASE,
    SENSE_RANGE,
    ScenarioError,
    Style,
    estimate_world_model,
    explore_policy,
    scenario_dir,
)
from drive_irl.sources.sumo import (
    SumoError,
    check_xml,
    config_files,
    lane_counts,
    start_sumo,
    sumo_backend,
    sumo_binary,
)

__all__ = [
    "EGO_ID",
    "SumoEgo",
    "SumoScenario",
    "collect_sumo",
    "drive_sumo",
    "explore_sumo",
    "is_sumo_scenario",
    "list_sumo_scenarios",
    "load_sumo_scenario",
    "rollout_sumo",
    "world_model_sumo",
]

EGO_ID = "ego"
EGO_TYPE = "ego"
#: speedMode of the controlled ego: bit 1 (max accel) + bit 2 (max decel); the safe speed is not enforced.
EGO_SPEED_MODE = 6
#: laneChangeMode of the controlled ego: no lane change of its own, TraCI requests regardless of others.
EGO_LANE_CHANGE_MODE = 0
PREFIX = "sumo:"

_TOP_KEYS = {"name", "description", "sumocfg", "explore_episodes", "ego", "discretisation"}
_EGO_KEYS = {"route", "depart", "depart_lane", "depart_speed", "duration", "insert_timeout", "accel", "decel",
             "length", "min_gap", "max_speed", "speed_mode", "lane_change_mode"}


@dataclass
class SumoScenario:
    """A SUMO scenario with a closed-loop ego (a ``scenarios/sumo_transfer/*.toml`` file).

    Attributes
    ----------
    name : str
    sumocfg : str
        The ``.sumocfg`` of the surrounding traffic (absolute path).
    route : list of str
        The ego's route (edge ids).
    disc : Discretisation
        Discretisation of the driving MDP; its speeds are the ego's target speeds [m/s].
    depart : float
        Warm-up before the ego is inserted [s].
    depart_lane : str
        SUMO ``departLane`` of the ego (``"random"``, ``"best"``, ``"free"`` or a lane index).
    depart_speed : float
        The ego's insertion speed [m/s] (its first target speed is the grid speed nearest to it).
    duration : float
        Episode length from the ego's insertion [s].
    insert_timeout : float
        Seconds to wait for SUMO to find room for the ego; then the episode fails.
    ego : dict
        vType parameters of the ego: ``accel`` / ``decel`` [m/s^2], ``length`` / ``min_gap`` [m], ``max_speed``
        [m/s], and ``speed_mode`` / ``lane_change_mode`` of the controlled ego.
    explore_episodes : int
        Exploratory episodes for the world model.
    """

    name: str
    sumocfg: str
    route: list[str]
    disc: Discretisation
    depart: float = 60.0
    depart_lane: str = "random"
    depart_speed: float = 25.0
    duration: float = 30.0
    insert_timeout: float = 30.0
    ego: dict[str, float] = field(default_factory=dict)
    explore_episodes: int = 30
    description: str = ""
    path: str = ""

    @property
    def env_id(self) -> str:
        return "sumo"

    @property
    def config(self) -> dict[str, Any]:
        """What the transfer report prints as the scenario's config."""
        return {"sumocfg": os.path.relpath(self.sumocfg, Path(self.path).parent) if self.path else self.sumocfg,
                "route": list(self.route), "depart": self.depart, "depart_lane": self.depart_lane,
                "depart_speed": self.depart_speed, "duration": self.duration, "ego": dict(self.ego)}

    def fingerprint(self) -> str:
        """Hash of the settings and the content of the SUMO files (a rebuilt scenario gets new world models)."""
        h = hashlib.sha1(json.dumps({"cfg": self.config, "disc": self.disc.to_dict()}, sort_keys=True).encode())
        cfg = Path(self.sumocfg)
        for p in [cfg] + [p for _, p in config_files(cfg)]:
            with contextlib.suppress(OSError):
                h.update(p.read_bytes())
        return h.hexdigest()[:12]

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "env_id": "sumo", "config": self.config, "discretisation": self.disc.to_dict()}


def _sumo_dir() -> Path:
    return scenario_dir() / "sumo_transfer"


def list_sumo_scenarios() -> list[str]:
    """Names of the shipped ego scenarios (``scenarios/sumo_transfer/NAME.toml``)."""
    return sorted(p.stem for p in _sumo_dir().glob("*.toml"))


def is_sumo_scenario(x: Any) -> bool:
    """Whether ``x`` names an ego scenario: a :class:`SumoScenario`, ``"sumo:NAME"``, or a TOML with ``sumocfg``."""
    if isinstance(x, SumoScenario):
        return True
    if isinstance(x, (str, os.PathLike)):
        s = str(x)
        if s.startswith(PREFIX):
            return True
        p = Path(s)
        if p.suffix == ".toml" and p.exists():
            with contextlib.suppress(Exception):
                return "sumocfg" in tomllib.loads(p.read_text())
    return False


def load_sumo_scenario(name_or_path: str | os.PathLike) -> SumoScenario:
    """Load an ego scenario: ``"sumo:NAME"`` / ``"NAME"`` (``scenarios/sumo_transfer/NAME.toml``) or a TOML file.

    Raises
    ------
    ScenarioError
        Unknown name, invalid TOML, an unknown key (named with its table), a missing ``sumocfg`` or route, a
        ``.sumocfg`` or network that is missing or not valid XML, a route edge that is not in the network.
    """
    s = str(name_or_path)
    s = s.removeprefix(PREFIX)
    p = Path(s)
    if p.suffix != ".toml":
        p = _sumo_dir() / f"{s}.toml"
        if not p.exists():
            raise ScenarioError(f"unknown SUMO scenario '{s}'; known: {list_sumo_scenarios()} (or give a .toml file)")
    elif not p.exists():
        raise ScenarioError(f"{p}: no such scenario file")
    try:
        d = tomllib.loads(p.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{p}: not valid TOML: {exc}") from None
    for where, got, known in (("the top level", d, _TOP_KEYS), ("[ego]", d.get("ego", {}), _EGO_KEYS),
                              ("[discretisation]", d.get("discretisation", {}), DISCRETISATION_KEYS)):
        bad = sorted(set(got) - known)
        if bad:
            raise ScenarioError(f"{p}: unknown key(s) {bad} in {where}; known: {sorted(known)}")
    if "sumocfg" not in d:
        raise ScenarioError(f"{p}: missing key 'sumocfg' (the SUMO configuration of the traffic, relative to the file)")
    cfg = (p.parent / d["sumocfg"]).resolve()
    try:
        check_xml(cfg, what="SUMO config")
        files = config_files(cfg)
        for kind, f in files:
            check_xml(f, what=kind)
    except SumoError as exc:
        raise ScenarioError(f"{p}: key 'sumocfg': {exc}") from None
    nets = [f for kind, f in files if kind == "network"]
    if not nets:
        raise ScenarioError(f"{p}: {cfg} names no network (net-file)")
    lanes_of = lane_counts(nets[0])
    e = dict(d.get("ego", {}))
    route = e.get("route")
    if not isinstance(route, list) or not route or not all(isinstance(x, str) for x in route):
        raise ScenarioError(f"{p}: [ego] route must be a non-empty list of edge ids")
    bad_edges = [x for x in route if x not in lanes_of]
    if bad_edges:
        raise ScenarioError(f"{p}: [ego] route: edge(s) {bad_edges} not in the network {nets[0].name}")
    dd = d.get("discretisation", {})
    try:
        disc = Discretisation.from_dict(dd, lanes=max(lanes_of[x] for x in route), side_lanes=True)
    except (TypeError, ValueError) as exc:
        raise ScenarioError(f"{p}: a value in [discretisation] has the wrong type: {exc}") from None
    ego = {"accel": 5.0, "decel": 7.5, "length": 5.0, "min_gap": 2.5, "max_speed": max(disc.speeds) + 5.0,
           "speed_mode": EGO_SPEED_MODE, "lane_change_mode": EGO_LANE_CHANGE_MODE}
    try:
        ego.update({k: float(v) for k, v in e.items() if k in ego})
        sc = SumoScenario(
            name=str(d.get("name", p.stem)), sumocfg=str(cfg), route=list(route), disc=disc,
            depart=float(e.get("depart", 60.0)), depart_lane=str(e.get("depart_lane", "random")),
            depart_speed=float(e.get("depart_speed", 25.0)), duration=float(e.get("duration", 30.0)),
            insert_timeout=float(e.get("insert_timeout", 30.0)), ego=ego,
            explore_episodes=int(d.get("explore_episodes", 30)), description=str(d.get("description", "")),
            path=str(p))
    except (TypeError, ValueError) as exc:
        raise ScenarioError(f"{p}: a value in [ego] or at the top level has the wrong type: {exc}") from None
    nums = {"depart": sc.depart, "depart_speed": sc.depart_speed, "duration": sc.duration,
            "insert_timeout": sc.insert_timeout, **{k: v for k, v in ego.items() if isinstance(v, float)}}
    bad = [k for k, v in nums.items() if not math.isfinite(v)]
    if bad or sc.explore_episodes < 1:
        raise ScenarioError(f"{p}: [ego] {bad or 'explore_episodes'}: expected finite numbers (explore_episodes >= 1)")
    if sc.duration <= 0 or sc.depart < 0 or disc.decision_period <= 0:
        raise ScenarioError(f"{p}: [ego] duration and [discretisation] decision_period must be > 0, depart >= 0")
    return sc


# ------------------------------------------------------------------------------------------------ the ego


class SumoEgo:
    """One libsumo simulation at a time with a meta-action ego (see the module docstring).

    Parameters
    ----------
    scenario : SumoScenario
    default_driver : bool
        Leave the ego to SUMO's own models (speed / lane-change modes untouched, actions ignored).
    """

    def __init__(self, scenario: SumoScenario, *, default_driver: bool = False):
        self.sc = scenario
        self.default_driver = default_driver
        self.ts = sumo_backend()
        self.running = False
        self.target = 0
        self.t = 0.0
        self.crashed = False
        self.gone = False
        self._lanes: dict[str, int] = {}

    # -- lifecycle
    def reset(self, seed: int) -> None:
        """Start the scenario with SUMO seed ``seed``, warm up, insert the ego.

        Raises
        ------
        SumoError
            SUMO cannot load the scenario (SUMO's message), or no room for the ego within ``insert_timeout``.
        """
        self.close()
        ts, sc = self.ts, self.sc
        cmd = [sumo_binary("sumo"), "-c", sc.sumocfg, "--seed", str(int(seed)), "--collision.action", "warn",
               "--collision.mingap-factor", "0", "--no-step-log", "true", "--no-warnings", "true",
               "--duration-log.disable", "true"]
        fd, log = tempfile.mkstemp(prefix="drive_irl_ego_", suffix=".log")
        os.close(fd)
        try:
            start_sumo(ts, cmd, log)
        except SumoError as exc:
            raise SumoError(f"{sc.path or sc.name}: {exc}") from None
        finally:
            with contextlib.suppress(OSError):
                os.unlink(log)
        self.running = True
        dt = ts.simulation.getDeltaT()
        self.steps_per_decision = max(round(self.sc.disc.decision_period / dt), 1)
        while ts.simulation.getTime() < sc.depart - 1e-9:
            ts.simulationStep()
        e = sc.ego
        ts.route.add("drive_irl_ego_route", list(sc.route))
        ts.vehicletype.copy("DEFAULT_VEHTYPE", EGO_TYPE)
        ts.vehicletype.setAccel(EGO_TYPE, e["accel"])
        ts.vehicletype.setDecel(EGO_TYPE, e["decel"])
        ts.vehicletype.setEmergencyDecel(EGO_TYPE, max(e["decel"], 9.0))
        ts.vehicletype.setLength(EGO_TYPE, e["length"])
        ts.vehicletype.setMinGap(EGO_TYPE, e["min_gap"])
        ts.vehicletype.setMaxSpeed(EGO_TYPE, e["max_speed"])
        ts.vehicletype.setImperfection(EGO_TYPE, 0.0)
        ts.vehicletype.setSpeedFactor(EGO_TYPE, 1.0)
        ts.vehicle.add(EGO_ID, "drive_irl_ego_route", typeID=EGO_TYPE, depart="now", departLane=sc.depart_lane,
                       departSpeed=f"{sc.depart_speed:g}")
        waited = 0.0
        while EGO_ID not in ts.vehicle.getIDList():
            if waited >= sc.insert_timeout:
                raise SumoError(f"{sc.path or sc.name}: SUMO found no room to insert the ego within "
                                f"{sc.insert_timeout:g} s after the warm-up")
            ts.simulationStep()
            waited += dt
        if not self.default_driver:
            ts.vehicle.setSpeedMode(EGO_ID, int(e["speed_mode"]))
            ts.vehicle.setLaneChangeMode(EGO_ID, int(e["lane_change_mode"]))
        speeds = np.asarray(self.sc.disc.speeds)
        self.target = np.abs(speeds - ts.vehicle.getSpeed(EGO_ID)).argmin().item()
        self.t = 0.0
        self.crashed = EGO_ID in set(ts.simulation.getCollidingVehiclesIDList())
        self.gone = False

    def close(self) -> None:
        if self.running:
            with contextlib.suppress(Exception):
                self.ts.close()
            self.running = False

    # -- observation
    def _lane_count(self, edge: str) -> int:
        if edge not in self._lanes:
            self._lanes[edge] = int(self.ts.edge.getLaneNumber(edge))
        return self._lanes[edge]

    def _side(self, neighbours, follower: bool) -> float:
        """Nearest bumper-to-bumper gap [m] among ``(id, dist)`` neighbours (NaN: none within SENSE_RANGE).

        libsumo's neighbour distance leaves out the follower's minGap (for leaders: the ego's), as getLeader does.
        """
        best = np.nan
        for vid, dist in neighbours or ():
            mg = self.ts.vehicle.getMinGap(vid) if follower else self.sc.ego["min_gap"]
            g = max(float(dist) + mg, 0.0)
            if g <= SENSE_RANGE and not (g >= best):
                best = g
        return best

    def observe(self) -> dict[str, Any]:
        """The ego's row (without t, episode, action, style): the columns of highway-env's ``observe``.

        x, y [m]; speed [m/s]; heading [rad]; lane (SUMO's index, 0 = rightmost), lanes (of the current edge);
        edge; gap [m] bumper-to-bumper to the leader within 200 m and its speed (NaN: none); crashed; the side
        gaps ``left_lead_gap``, ``left_follow_gap``, ``right_lead_gap``, ``right_follow_gap`` [m] (NaN: no such
        lane or no vehicle within 200 m).
        """
        v, ego = self.ts.vehicle, EGO_ID
        x, y = v.getPosition(ego)
        edge = v.getRoadID(ego)
        lane = int(v.getLaneIndex(ego))
        lanes = self._lane_count(edge)
        gap = leader_speed = np.nan
        lead = v.getLeader(ego, SENSE_RANGE)
        if lead and lead[0]:
            g = float(lead[1]) + self.sc.ego["min_gap"]
            if g <= SENSE_RANGE:
                gap, leader_speed = max(g, 0.0), float(v.getSpeed(lead[0]))
        sides: dict[str, float] = {}
        if lane < lanes - 1:
            sides["left_lead_gap"] = self._side(v.getLeftLeaders(ego), False)
            sides["left_follow_gap"] = self._side(v.getLeftFollowers(ego), True)
        else:
            sides["left_lead_gap"] = sides["left_follow_gap"] = np.nan
        if lane > 0:
            sides["right_lead_gap"] = self._side(v.getRightLeaders(ego), False)
            sides["right_follow_gap"] = self._side(v.getRightFollowers(ego), True)
        else:
            sides["right_lead_gap"] = sides["right_follow_gap"] = np.nan
        return {"x": float(x), "y": float(y), "speed": max(float(v.getSpeed(ego)), 0.0),
                "heading": float(np.radians(90.0 - v.getAngle(ego))), "lane": lane, "lanes": lanes, "edge": edge,
                "gap": gap, "leader_speed": leader_speed, "crashed": bool(self.crashed), **sides}

    # -- acting
    def step(self, action: int) -> bool:
        """Apply a meta-action (index into :data:`drive_irl.schema.ACTIONS`) for one decision period.

        Returns
        -------
        bool
            The episode is over: the ego crashed, left the network, or ``duration`` is reached.
        """
        ts, ego = self.ts, EGO_ID
        a = ACTIONS[int(action)]
        period = self.steps_per_decision * ts.simulation.getDeltaT()
        if not self.default_driver:
            lane = int(ts.vehicle.getLaneIndex(ego))
            lanes = self._lane_count(ts.vehicle.getRoadID(ego))
            if a == "LANE_LEFT" and lane < lanes - 1:
                ts.vehicle.changeLane(ego, lane + 1, period)
            elif a == "LANE_RIGHT" and lane > 0:
                ts.vehicle.changeLane(ego, lane - 1, period)
            elif a == "FASTER":
                self.target = min(self.target + 1, self.sc.disc.n_speeds - 1)
            elif a == "SLOWER":
                self.target = max(self.target - 1, 0)
            ts.vehicle.setSpeed(ego, float(self.sc.disc.speeds[self.target]))
        for _ in range(self.steps_per_decision):
            ts.simulationStep()
            if ego not in ts.vehicle.getIDList():
                self.gone = True
                break
            if ego in set(ts.simulation.getCollidingVehiclesIDList()):
                self.crashed = True
                break
        self.t += period
        return self.gone or self.crashed or self.t >= self.sc.duration - 1e-9


Policy = Callable[[dict[str, Any], np.random.Generator], int]


def rollout_sumo(ego: SumoEgo, policy: Policy | None, *, seed: int, episode: int, style: str,
                 action_seed: int = 0, rows: list[dict] | None = None) -> list[dict]:
    """Run one episode; return its rows (the last one without an action, unless the ego left the network).

    ``policy=None`` drives the default driver (``ego`` must have ``default_driver=True``); its actions are
    inferred from lane changes. Rows are appended to ``rows`` as they are recorded, so that a caller keeps those
    of an episode that fails halfway.
    """
    rows = [] if rows is None else rows
    ego.reset(seed)
    rng = np.random.default_rng([int(seed), 1_000_003, action_seed])
    dt = ego.sc.disc.decision_period
    k = 0
    while True:
        row = ego.observe()
        row.update(episode=episode, vehicle="ego", t=k * dt, style=style)
        a = ACTIONS.index("IDLE") if policy is None else int(policy(row, rng))
        row["action"] = ACTIONS[a]
        rows.append(row)
        done = ego.step(a)
        k += 1
        if policy is None and not ego.gone:
            edge, lane = ego.ts.vehicle.getRoadID(EGO_ID), ego.ts.vehicle.getLaneIndex(EGO_ID)
            if edge == row["edge"] and lane != row["lane"]:
                row["action"] = "LANE_LEFT" if lane > row["lane"] else "LANE_RIGHT"
        if done:
            break
    if not ego.gone:
        row = ego.observe()
        row.update(episode=episode, vehicle="ego", t=k * dt, style=style, action=None)
        rows.append(row)
    return rows


def rollout_table(rows: list[dict]) -> pd.DataFrame:
    if not rows:
        return empty_table()
    df = pd.DataFrame(rows)
    df = df.sort_values(["episode", "vehicle", "t"], kind="stable").reset_index(drop=True)
    nxt = df.groupby(["episode", "vehicle"])["speed"].shift(-1)
    nt = df.groupby(["episode", "vehicle"])["t"].shift(-1)
    df["accel"] = (nxt - df["speed"]) / (nt - df["t"])
    return validate(coerce(df, source="SUMO ego rollout"), source="SUMO ego rollout")


def collect_sumo(scenario: SumoScenario, policy: Policy, *, episodes: int, seed: int = 0, style: str = "expert",
                 first_episode: int = 0, progress: Callable[[int], None] | None = None,
                 action_seed: int = 0) -> pd.DataFrame:
    """Roll out ``episodes`` seeded episodes (SUMO seeds ``seed + i``) and return the trajectory table.

    An episode that SUMO cannot run raises (:class:`~drive_irl.sources.sumo.SumoError`): demonstrations and
    world-model data are not silently thinned; the evaluation's :func:`drive_sumo` records failures instead.
    """
    ego = SumoEgo(scenario)
    rows: list[dict] = []
    try:
        for i in range(episodes):
            rollout_sumo(ego, policy, seed=seed + i, episode=first_episode + i, style=style,
                         action_seed=action_seed, rows=rows)
            if progress:
                progress(1)
    finally:
        ego.close()
    return set_meta(rollout_table(rows), scenario=scenario.to_dict(), seed=seed, episodes=episodes)


def explore_sumo(scenario: SumoScenario, *, episodes: int | None = None, seed: int = 10_000,
                 progress=None) -> pd.DataFrame:
    """Exploratory runs (random meta-actions, :func:`~drive_irl.sources.highway.explore_policy`)."""
    return collect_sumo(scenario, explore_policy, episodes=episodes or scenario.explore_episodes, seed=seed,
                        style="explore", first_episode=EXPLORE_EPISODE_BASE, progress=progress)


def world_model_sumo(
    scenario: SumoScenario,
    *,
    seed: int = 10_000,
    episodes: int | None = None,
    refine_styles: Sequence[Style] = (),
    refine_episodes: int = 8,
    features: Sequence[str] = DEFAULT_FEATURES,
    discount: float = 0.9,
    cache: bool = True,
    progress=None,
) -> tuple[DrivingMDP, pd.DataFrame]:
    """The driving MDP of an ego scenario, as :func:`drive_irl.sources.highway.world_model` builds it for
    highway-env: exploration with random meta-actions, then ``refine_episodes`` episodes per style in
    ``refine_styles`` planned on the first model; cached under ``$DRIVE_IRL_CACHE`` by fingerprint and seed."""
    base = {"v": 1, "sim": "sumo", "sc": scenario.fingerprint(), "seed": seed,
            "ep": episodes or scenario.explore_episodes}
    return estimate_world_model(
        scenario, base=base, cache_prefix=f"world-sumo-{scenario.name}",
        explore_fn=lambda: explore_sumo(scenario, episodes=episodes, seed=seed, progress=progress),
        collect_fn=collect_sumo, seed=seed, refine_styles=refine_styles, refine_episodes=refine_episodes,
        features=features, discount=discount, cache=cache, progress=progress)


def drive_sumo(
    scenario: SumoScenario,
    policy: Policy | None,
    *,
    seeds: Sequence[int],
    style: str,
    driver: str,
    first_episode: int = 0,
    idm: bool = False,
    progress: Callable[[int], None] | None = None,
) -> tuple[pd.DataFrame, list[dict[str, Any]]]:
    """:func:`drive_irl.evaluate.transfer.drive` for an ego scenario (``idm=True``: SUMO's default driver).

    Returns the trajectory table (extra column ``driver``) and one record per episode ``{driver, style, seed,
    episode, status ("ok" | "failed"), error, rows}``; a failed episode (SUMO or the policy raised) keeps the
    rows recorded before the failure.
    """
    ego = SumoEgo(scenario, default_driver=idm)
    rows: list[dict] = []
    records: list[dict[str, Any]] = []
    try:
        for i, seed in enumerate(seeds):
            ep = first_episode + i
            ep_rows: list[dict] = []
            status, error = "ok", None
            try:
                rollout_sumo(ego, None if idm else policy, seed=int(seed), episode=ep, style=style, rows=ep_rows)
            except Exception as exc:  # noqa: BLE001 - a simulator or policy failure is a result, not a reason to stop
                status, error = "failed", f"{type(exc).__name__}: {' '.join(str(exc).split())}"
                ego.close()
            rows += ep_rows
            records.append({"driver": driver, "style": style, "seed": int(seed), "episode": ep, "status": status,
                            "error": error, "rows": len(ep_rows)})
            if progress:
                progress(1)
    finally:
        ego.close()
    table = rollout_table(rows)
    table["driver"] = driver
    return table, records
