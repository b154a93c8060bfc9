"""highway-env rollouts into the trajectory table, and experts that plan with a known linear reward.

A *scenario* (TOML in ``scenarios/highway/``) names a highway-env environment and config overrides; a *style*
(TOML in ``scenarios/styles/`` or a weights JSON file) is a linear reward over the driving features of
:mod:`drive_irl.features.driving`. An :class:`ExpertPolicy` drives by the soft-optimal (Boltzmann) policy of
that reward on the scenario's *world model*: the driving MDP (:mod:`drive_irl.mdp.driving`) estimated from
exploratory runs of the same scenario. IRL then learns over exactly the features the expert planned with, so
recovery of the weights is measurable; the true weights travel with the demonstrations in the table's metadata.

Recorded per ego step (see :mod:`drive_irl.schema`): t, x, y, speed, accel (from the next step), heading, lane
(0 = rightmost), lanes, gap to and speed of the leader in the same lane, crashed, the meta-action taken. The
final state of an episode is recorded with no action.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.mdp.driving import DISCRETISATION_KEYS, Discretisation, DrivingMDP, build_driving_mdp
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.reward import Reward, load_reward
from drive_irl.schema import ACTIONS, coerce, set_meta, validate

__all__ = [
    "ScenarioError",
    "Scenario",
    "Style",
    "load_scenario",
    "load_style",
    "list_scenarios",
    "list_styles",
    "make_env",
    "ExpertPolicy",
    "rollout",
    "collect",
    "collect_chunked",
    "explore",
    "world_model",
    "scenario_dir",
]

SENSE_RANGE = 200.0  # [m] leaders further ahead count as "no leader"
#: Episode numbers of exploratory runs start here, so that they never collide with demonstrations' episodes.
EXPLORE_EPISODE_BASE = 1_000_000


class ScenarioError(DriveIRLError):
    """An unknown scenario or style, a malformed scenario file or an unknown config key."""


def scenario_dir() -> Path:
    """Folder of the shipped scenarios: ``$DRIVE_IRL_SCENARIOS`` or ``scenarios/`` beside the package."""
    env = os.environ.get("DRIVE_IRL_SCENARIOS")
    return Path(env) if env else Path(__file__).resolve().parents[2] / "scenarios"


@dataclass
class Scenario:
    """A highway-env scenario.

    Attributes
    ----------
    name : str
    env_id : str
        Gymnasium id, e.g. ``"highway-fast-v0"``.
    config : dict
        Overrides of the environment's ``default_config()`` (checked: unknown keys are refused).
    disc : Discretisation
        Discretisation of the driving MDP (its speeds become the ego's target speeds).
    explore_episodes : int
        Exploratory episodes used to estimate the world model.
    description : str
    path : str
        The file it was read from.
    """

    name: str
    env_id: str
    config: dict[str, Any]
    disc: Discretisation
    explore_episodes: int = 30
    description: str = ""
    path: str = ""

    def env_config(self) -> dict[str, Any]:
        cfg = copy.deepcopy(self.config)
        action = dict(cfg.get("action") or {"type": "DiscreteMetaAction"})
        action["target_speeds"] = list(self.disc.speeds)
        cfg["action"] = action
        return cfg

    def fingerprint(self) -> str:
        blob = json.dumps({"env": self.env_id, "config": self.config, "disc": self.disc.to_dict()}, sort_keys=True)
        return hashlib.sha1(blob.encode()).hexdigest()[:12]

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "env_id": self.env_id, "config": self.config, "discretisation": self.disc.to_dict()}


@dataclass
class Style:
    """A driver style: a linear reward over named driving features (reward per step)."""

    name: str
    weights: dict[str, float]
    description: str = ""

    @property
    def feature_names(self) -> list[str]:
        return list(self.weights)

    def vector(self, names: Sequence[str] = DEFAULT_FEATURES) -> np.ndarray:
        return np.array([self.weights.get(n, 0.0) for n in names])

    def to_reward(self) -> Reward:
        return Reward("driving", feature_specs(self.feature_names), np.array(list(self.weights.values())),
                      provenance={"method": "true", "style": self.name})

    # a world-model refinement driver (see estimate_world_model): these episodes are driven by the style's
    # soft-optimal policy on the first model; the weights identify them in the cache
    def refine_key(self) -> Any:
        return self.weights

    def refine_policy(self, model: DrivingMDP) -> ExpertPolicy:
        return ExpertPolicy(model, self.weights)


def _read_toml(path: Path) -> dict[str, Any]:
    if path.is_dir():
        raise ScenarioError(f"{path}: is a folder, expected a TOML file")
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not a text (TOML) file: {exc}") from None
    except RecursionError:
        raise ScenarioError(f"{path}: not valid TOML: nested too deeply") from None
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot read: {exc.strerror or exc}") from None


def list_scenarios() -> list[str]:
    return sorted(p.stem for p in (scenario_dir() / "highway").glob("*.toml"))


def list_styles() -> list[str]:
    return sorted(p.stem for p in (scenario_dir() / "styles").glob("*.toml"))


def load_scenario(name_or_path: str | os.PathLike) -> Scenario:
    """Load a scenario by name (``scenarios/highway/NAME.toml``) or from a TOML file.

    Raises
    ------
    ScenarioError
        Unknown name, unreadable file, missing ``env_id``, or a config key the environment does not know.
    """
    p = Path(name_or_path)
    if not p.suffix:
        p = scenario_dir() / "highway" / f"{name_or_path}.toml"
        if not p.exists():
            raise ScenarioError(f"unknown scenario '{name_or_path}'; known: {list_scenarios()} (or give a .toml file)")
    elif not p.exists():
        raise ScenarioError(f"{p}: no such scenario file")
    d = _read_toml(p)
    if "env_id" not in d:
        raise ScenarioError(f"{p}: missing key 'env_id' (a highway-env id such as 'highway-fast-v0')")
    for key, typ, what in (("env_id", str, "a string"), ("name", str, "a string"), ("description", str, "a string"),
                           ("discretisation", dict, "a table"), ("config", dict, "a table")):
        if key in d and not isinstance(d[key], typ):
            raise ScenarioError(f"{p}: key '{key}' is {d[key]!r}, expected {what}")
    disc_d = d.get("discretisation", {})
    bad = set(disc_d) - DISCRETISATION_KEYS
    if bad:
        raise ScenarioError(f"{p}: unknown key(s) {sorted(bad)} in [discretisation]; known: {sorted(DISCRETISATION_KEYS)}")
    config = dict(d.get("config", {}))
    _check_config_numbers(p, config)
    explore = _toml_number(p, "explore_episodes", d.get("explore_episodes", 30), integer=True, low=1)
    lanes = _toml_number(p, "discretisation.lanes" if "lanes" in disc_d else "config.lanes_count",
                         disc_d.get("lanes", config.get("lanes_count", 4 if d["env_id"].startswith("highway") else 2)),
                         integer=True, low=1)
    policy_freq = float(config.get("policy_frequency", 1))
    # highway-env rollouts record the side-lane gaps and the leader's speed, so its experts and learners see the
    # adjacent lanes and whether they close on their leader (a planner that only sees the time headway runs into
    # slower leaders)
    try:
        disc = Discretisation.from_dict(disc_d, lanes=lanes, decision_period=1.0 / policy_freq, side_lanes=True,
                                        closing=True)
    except DriveIRLError as exc:
        raise ScenarioError(f"{p}: [discretisation]: {exc}") from None
    except (TypeError, ValueError, KeyError) as exc:
        raise ScenarioError(f"{p}: [discretisation]: bad value ({exc})") from None
    sc = Scenario(name=d.get("name", p.stem), env_id=d["env_id"], config=config, disc=disc,
                  explore_episodes=explore, description=d.get("description", ""), path=str(p))
    _check_config(sc)
    return sc


#: Numeric highway-env config keys checked on load: (integer?, smallest allowed value, exclusive?).
_CONFIG_NUMBERS = {"lanes_count": (True, 1, False), "vehicles_count": (True, 0, False),
                   "controlled_vehicles": (True, 1, False), "duration": (False, 0, True),
                   "policy_frequency": (False, 0, True), "simulation_frequency": (False, 0, True),
                   "vehicles_density": (False, 0, True)}


def _toml_number(p: Path, key: str, v: Any, *, integer: bool, low: float, exclusive: bool = False) -> Any:
    ok = (isinstance(v, int) if integer else isinstance(v, (int, float))) and not isinstance(v, bool)
    ok = ok and math.isfinite(v) and (v > low if exclusive else v >= low)
    if not ok:
        raise ScenarioError(f"{p}: key '{key}' is {v!r}, expected {'an integer' if integer else 'a number'} "
                            f"{'>' if exclusive else '>='} {low}")
    return v


def _check_config_numbers(p: Path, config: dict[str, Any]) -> None:
    for key, (integer, low, exclusive) in _CONFIG_NUMBERS.items():
        if key in config:
            _toml_number(p, f"config.{key}", config[key], integer=integer, low=low, exclusive=exclusive)


def _check_config(sc: Scenario) -> None:
    import gymnasium as gym
    import highway_env  # noqa: F401  (registers the environments)

    try:
        spec = gym.spec(sc.env_id)
    except Exception:
        raise ScenarioError(f"{sc.path}: unknown env_id '{sc.env_id}'") from None
    entry = spec.entry_point
    mod, _, cls = entry.partition(":") if isinstance(entry, str) else (None, None, None)
    if mod:
        import importlib

        env_cls = getattr(importlib.import_module(mod), cls)
        known = set(env_cls.default_config()) | set(spec.kwargs.get("config", {}) or {})
        bad = sorted(set(sc.config) - known)
        if bad:
            raise ScenarioError(f"{sc.path}: unknown config key(s) {bad} for {sc.env_id}")


def load_style(name_or_path: str | os.PathLike) -> Style:
    """Load a style by name (``scenarios/styles/NAME.toml``), or weights from a ``.toml`` / ``.json`` file.

    A JSON file may be a drive_irl reward file or ``{"weights": {feature: weight}}``.
    """
    p = Path(name_or_path)
    if not p.suffix:
        p = scenario_dir() / "styles" / f"{name_or_path}.toml"
        if not p.exists():
            raise ScenarioError(f"unknown style '{name_or_path}'; known: {list_styles()} (or give a weights .json/.toml file)")
    elif not p.exists():
        raise ScenarioError(f"{p}: no such style file")
    if p.suffix == ".json":
        from drive_irl.safe_files import read_json

        d = read_json(p, error=ScenarioError)
        if not isinstance(d, dict):
            raise ScenarioError(f"{p}: expected a JSON object with field 'weights', got {type(d).__name__}")
        if d.get("format") == "drive_irl.reward":
            r = load_reward(p)
            weights = r.weight_dict()
        else:
            weights = d.get("weights")
        prov = d.get("provenance") if isinstance(d.get("provenance"), dict) else {}
        name = d.get("name") or prov.get("style") or p.stem
        desc = d.get("description", "")
    else:
        d = _read_toml(p)
        weights, name, desc = d.get("weights"), d.get("name", p.stem), d.get("description", "")
    if not isinstance(weights, dict) or not weights:
        raise ScenarioError(f"{p}: field 'weights' must map feature names to numbers")
    for k, v in weights.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ScenarioError(f"{p}: field 'weights.{k}' is {v!r}, expected a finite number")
    if not isinstance(name, str) or not isinstance(desc, str):
        raise ScenarioError(f"{p}: fields 'name' and 'description' must be strings")
    try:
        feature_specs(list(weights))
    except DriveIRLError as exc:
        raise ScenarioError(f"{p}: field 'weights': {exc}") from None
    return Style(name=str(name), weights={k: float(v) for k, v in weights.items()}, description=desc)


def make_env(scenario: Scenario):
    """Create the gymnasium environment of a scenario (ego with the discretisation's target speeds)."""
    import gymnasium as gym
    import highway_env  # noqa: F401

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return gym.make(scenario.env_id, config=scenario.env_config())
        except Exception as exc:
            raise ScenarioError(f"{scenario.path}: cannot build {scenario.env_id}: {exc}") from None


# ------------------------------------------------------------------------------------------------ recording


def _side_gaps(u, v, lane_index) -> tuple[float, float]:
    """Bumper-to-bumper gaps [m] to the leader and the follower of ``v`` projected on ``lane_index``.

    NaN where there is none within :data:`SENSE_RANGE`; 0 where a vehicle overlaps ``v`` longitudinally.
    """
    front, rear = u.road.neighbour_vehicles(v, lane_index)
    lane = u.road.network.get_lane(lane_index)
    s = lane.local_coordinates(v.position)[0]
    lead = follow = np.nan
    if front is not None:
        g = lane.local_coordinates(front.position)[0] - s - (front.LENGTH + v.LENGTH) / 2
        if g <= SENSE_RANGE:
            lead = max(float(g), 0.0)
    if rear is not None:
        g = s - lane.local_coordinates(rear.position)[0] - (rear.LENGTH + v.LENGTH) / 2
        if g <= SENSE_RANGE:
            follow = max(float(g), 0.0)
    return lead, follow


def observe(env) -> dict[str, Any]:
    """The ego's row of the trajectory table at the current step (without t, episode, action, style).

    Besides the schema's columns it records the side-lane gaps (:data:`drive_irl.schema.SIDE_COLUMNS`):
    leader and follower gaps [m] in the lanes to the left and right (NaN: no such lane, or no vehicle in range).
    """
    u = env.unwrapped
    v = u.vehicle
    net = u.road.network
    side = net.all_side_lanes(v.lane_index)
    lanes = len(side)
    hw_lane = v.lane_index[2]
    front, _ = u.road.neighbour_vehicles(v, v.lane_index)
    gap = leader_speed = np.nan
    if front is not None:
        lane = net.get_lane(v.lane_index)
        ds = lane.local_coordinates(front.position)[0] - lane.local_coordinates(v.position)[0]
        g = ds - (front.LENGTH + v.LENGTH) / 2
        if ds >= 0 and g <= SENSE_RANGE:
            gap, leader_speed = max(float(g), 0.0), float(front.speed)
    # highway-env numbers lanes from the left: the lane to our left is id - 1
    sides = {}
    for name, j in (("left", hw_lane - 1), ("right", hw_lane + 1)):
        if 0 <= j < lanes:
            sides[f"{name}_lead_gap"], sides[f"{name}_follow_gap"] = _side_gaps(u, v, (*v.lane_index[:2], j))
        else:
            sides[f"{name}_lead_gap"] = sides[f"{name}_follow_gap"] = np.nan
    return {
        "x": float(v.position[0]),
        "y": float(v.position[1]),
        "speed": max(float(v.speed), 0.0),
        "heading": float(v.heading),
        "lane": int(lanes - 1 - hw_lane) if hw_lane < lanes else 0,
        "lanes": lanes,
        "gap": gap,
        "leader_speed": leader_speed,
        "crashed": bool(v.crashed),
        **sides,
    }


Policy = Callable[[dict[str, Any], np.random.Generator], int]


class _UnusedObservation:
    """Stands in for highway-env's own observation while :func:`rollout` drives: drive_irl reads the ego's state
    from the simulator (:func:`observe`) and throws the env's observation away, yet highway-env computes it on
    every step -- the default Kinematics observation builds pandas frames per step and took 70 % of
    ``env.step`` in the profile (``bench/bench_rollouts.py``). Returns a constant array of the right space."""

    def __init__(self, original: Any) -> None:
        self._space = original.space()
        self._obs = np.zeros(self._space.shape, dtype=self._space.dtype)

    def space(self) -> Any:
        return self._space

    def observe(self) -> np.ndarray:
        return self._obs.copy()  # a new array per step, as gymnasium's checker asks (a few bytes)


def _skip_env_observation(env: Any) -> None:
    """Replace the env's observation by :class:`_UnusedObservation` where computing it draws no random numbers
    (so the traffic, and the table, are exactly those of the full env): Kinematics sorted by distance, Lidar."""
    u = env.unwrapped
    ot = getattr(u, "observation_type", None)
    name = type(ot).__name__
    if (name == "KinematicObservation" and getattr(ot, "order", "sorted") == "sorted") or name == "LidarObservation":
        u.observation_type = _UnusedObservation(ot)


def rollout(env, policy: Policy, *, seed: int, episode: int, style: str, max_steps: int | None = None,
            action_seed: int = 0, env_observation: bool = False) -> list[dict]:
    """Run one episode; return its rows (the last one without an action).

    ``seed`` fixes the traffic; the policy's random draws come from a generator seeded by ``seed`` and
    ``action_seed`` (change the latter to re-drive the same traffic with other draws). ``env_observation=True``
    keeps highway-env computing its own (unused) observation every step; by default it is skipped where that
    cannot change the run (see :func:`_skip_env_observation`): same rows, 2-3x fewer seconds per step.
    """
    u = env.unwrapped
    env.reset(seed=seed)
    if not env_observation:
        _skip_env_observation(env)  # after reset: reset builds a new observation object
    rng = np.random.default_rng([seed, 1_000_003, action_seed])
    dt = 1.0 / float(u.config.get("policy_frequency", 1))
    rows: list[dict] = []
    steps = max_steps or int(u.config.get("duration", 40) * u.config.get("policy_frequency", 1))
    done = False
    for k in range(steps):
        row = observe(env)
        row.update(episode=episode, vehicle="ego", t=k * dt, style=style)
        a = int(policy(row, rng))
        row["action"] = ACTIONS[a]
        rows.append(row)
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            done = True
            break
    row = observe(env)
    row.update(episode=episode, vehicle="ego", t=(len(rows)) * dt, style=style, action=None)
    rows.append(row)
    del done
    return rows


def rollout_table(rows: list[dict]) -> pd.DataFrame:
    df = pd.DataFrame(rows)
    df["edge"] = None
    df = df.sort_values(["episode", "vehicle", "t"], kind="stable").reset_index(drop=True)
    nxt = df.groupby(["episode", "vehicle"])["speed"].shift(-1)
    nt = df.groupby(["episode", "vehicle"])["t"].shift(-1)
    df["accel"] = (nxt - df["speed"]) / (nt - df["t"])
    return validate(coerce(df, source="highway-env rollout"), source="highway-env rollout")


class ExpertPolicy:
    """Soft-optimal driver of a linear reward on a world model.

    ``pi(a | s) = exp(Q(s, a) - V(s))`` from discounted soft value iteration of ``features @ weights`` on the
    driving MDP ``model``; ``greedy=True`` takes the arg-max instead.
    """

    def __init__(self, model: DrivingMDP, weights: dict[str, float] | np.ndarray, *, greedy: bool = False,
                 epsilon: float = 0.0):
        names = list(model.feature_names)
        if isinstance(weights, dict):
            unknown = sorted(set(weights) - set(names))
            if unknown:
                raise ScenarioError(f"reward feature(s) {unknown} are not in the driving MDP's features {names}")
            w = np.array([weights.get(n, 0.0) for n in names])
        else:
            w = np.asarray(weights, dtype=float)
        self.model = model
        self.weights = w
        self.greedy = greedy
        self.epsilon = epsilon
        plan = soft_value_iteration(model.mdp, model.mdp.reward(w))
        self.pi = plan.pi
        self.Q = plan.Q

    def action_probabilities(self, row: dict[str, Any]) -> np.ndarray:
        s = self.model.disc.encode_row(row)
        p = self.pi[s]
        if self.greedy:
            p = np.eye(len(p))[int(np.argmax(self.Q[s]))]
        if self.epsilon:
            p = (1 - self.epsilon) * p + self.epsilon / len(p)
        return p / p.sum()

    def __call__(self, row: dict[str, Any], rng: np.random.Generator) -> int:
        return int(rng.choice(len(ACTIONS), p=self.action_probabilities(row)))


def explore_policy(row: dict[str, Any], rng: np.random.Generator) -> int:
    """Random meta-actions with a bias towards keeping lane (else episodes end in a crash within seconds)."""
    return int(rng.choice(5, p=[0.15, 0.3, 0.15, 0.2, 0.2]))


def collect(
    scenario: Scenario,
    policy: Policy,
    *,
    episodes: int,
    seed: int = 0,
    style: str = "expert",
    first_episode: int = 0,
    progress: Callable[[int], None] | None = None,
    action_seed: int = 0,
) -> pd.DataFrame:
    """Roll out ``episodes`` seeded episodes (seeds ``seed + i``) and return the trajectory table."""
    env = make_env(scenario)
    rows: list[dict] = []
    try:
        for i in range(episodes):
            rows += rollout(env, policy, seed=seed + i, episode=first_episode + i, style=style,
                            action_seed=action_seed)
            if progress:
                progress(1)
    finally:
        env.close()
    df = rollout_table(rows)
    return set_meta(df, scenario=scenario.to_dict(), seed=seed, episodes=episodes)


def explore(scenario: Scenario, *, episodes: int | None = None, seed: int = 10_000, progress=None) -> pd.DataFrame:
    """Exploratory runs (random meta-actions) used to estimate a scenario's world model."""
    return collect(scenario, explore_policy, episodes=episodes or scenario.explore_episodes, seed=seed,
                   style="explore", first_episode=EXPLORE_EPISODE_BASE, progress=progress)


def _cache_dir() -> Path:
    return Path(os.environ.get("DRIVE_IRL_CACHE", Path.home() / ".cache" / "drive_irl"))


def world_model(
    scenario: Scenario,
    *,
    seed: int = 10_000,
    episodes: int | None = None,
    refine_styles: Sequence[Style] = (),
    refine_episodes: int = 8,
    features: Sequence[str] = DEFAULT_FEATURES,
    discount: float = 0.9,
    cache: bool = True,
    progress=None,
    client: Any = None,
) -> tuple[DrivingMDP, pd.DataFrame]:
    """The driving MDP a scenario's experts plan on, with the exploratory table it was estimated from.

    Exploration with random meta-actions covers low speeds and crashes; ``refine_styles`` adds episodes driven
    by those styles on the first model, so that the states good drivers reach are covered too. The tables
    are cached under ``$DRIVE_IRL_CACHE`` (default ``~/.cache/drive_irl``) by scenario fingerprint and seed.
    With a dask ``client`` the exploratory and refinement episodes run in chunks on its workers
    (:func:`drive_irl.parallel.collect_chunked`: the same tables, so the same cache entries).
    """
    base = {"v": 3, "sc": scenario.fingerprint(), "seed": seed, "ep": episodes or scenario.explore_episodes}
    if client is None:
        explore_fn = lambda: explore(scenario, episodes=episodes, seed=seed, progress=progress)
        collect_fn: Callable[..., pd.DataFrame] = collect
    else:
        from functools import partial

        collect_fn = partial(collect_chunked, client=client, chunk=4)  # 8 refinement episodes: both workers
        explore_fn = lambda: collect_fn(  # explore() on the workers
            scenario, explore_policy, episodes=episodes or scenario.explore_episodes, seed=seed, style="explore",
            first_episode=EXPLORE_EPISODE_BASE, progress=progress)
    return estimate_world_model(
        scenario, base=base, cache_prefix=f"world-{scenario.name}", explore_fn=explore_fn,
        collect_fn=collect_fn, seed=seed, refine_styles=refine_styles, refine_episodes=refine_episodes,
        features=features, discount=discount, cache=cache, progress=progress)


def estimate_world_model(
    scenario: Any,
    *,
    base: dict[str, Any],
    cache_prefix: str,
    explore_fn: Callable[[], pd.DataFrame],
    collect_fn: Callable[..., pd.DataFrame],
    seed: int,
    refine_styles: Sequence[Any],
    refine_episodes: int,
    features: Sequence[str],
    discount: float,
    cache: bool,
    progress=None,
) -> tuple[DrivingMDP, pd.DataFrame]:
    """The world-model recipe shared by the simulators: exploration, then style refinement, both cached.

    ``explore_fn()`` returns the exploratory table; ``collect_fn(scenario, policy, episodes=, seed=, style=,
    first_episode=, progress=)`` drives the refinement episodes in the simulator. ``base`` identifies the scenario
    and exploration in the cache keys; files are ``<cache_prefix>-<hash>.parquet`` under :func:`_cache_dir`.
    ``refine_styles`` are :class:`Style` objects or any *refinement driver* with ``refine_policy(model)`` (the
    policy that drives the episodes on the first model) and ``refine_key()`` (JSON data identifying it in the
    cache), e.g. :class:`drive_irl.evaluate.transfer.NetworkDriver` for a deep reward.
    """
    from drive_irl.schema import read_table, write_table

    key = json.dumps({**base, "styles": [s.refine_key() for s in refine_styles], "ref": refine_episodes,
                      "f": list(features), "g": discount}, sort_keys=True)

    def cached(k: str, make: Callable[[], pd.DataFrame]) -> pd.DataFrame:
        p = _cache_dir() / f"{cache_prefix}-{hashlib.sha1(k.encode()).hexdigest()[:12]}.parquet"
        if cache and p.exists():
            return read_table(p)
        t = make()
        if cache:
            try:
                write_table(t, p)
            except OSError:
                pass  # a read-only home is not an error: the table is simply rebuilt next time
        return t

    def build() -> pd.DataFrame:
        # the random exploration does not depend on the styles: cached on its own, models refined with
        # different styles (the experts', the learned rewards') share it
        table = cached(json.dumps({**base, "part": "explore"}, sort_keys=True), explore_fn)
        if refine_styles:
            model0 = build_driving_mdp(table, disc=scenario.disc, features=features, discount=discount)
            parts = [table]
            for j, st in enumerate(refine_styles):
                parts.append(collect_fn(scenario, st.refine_policy(model0), episodes=refine_episodes,
                                        seed=seed + 1000 * (j + 1), style="explore",
                                        first_episode=EXPLORE_EPISODE_BASE + 10_000 * (j + 1), progress=progress))
            table = coerce(pd.concat(parts, ignore_index=True))
            table.attrs = {}
            set_meta(table, scenario=scenario.to_dict(), seed=seed)
        return table

    table = cached(key, build) if refine_styles else build()
    model = build_driving_mdp(table, disc=scenario.disc, features=features, discount=discount)
    return model, table


def collect_chunked(scenario: Any, policy: Any, *, episodes: int, seed: int = 0, style: str = "expert",
                    first_episode: int = 0, client: Any = None, chunk: int = 10,
                    progress: Callable[[int], None] | None = None, workers: int = 1) -> pd.DataFrame:
    """:func:`collect` split into chunks of ``chunk`` episodes run on ``client``, or
    on ``workers`` local processes (:func:`process_pool`) when there is no client and ``workers > 1``.

    Episode ``first_episode + i`` uses traffic seed ``seed + i`` in every chunk, so the table equals that of
    one ``collect`` call (same rows, order and metadata).
    """
    from drive_irl.parallel import run_calls, run_calls_in_processes
    from drive_irl.schema import coerce, set_meta

    if client is None and (workers <= 1 or episodes <= 1):
        return collect(scenario, policy, episodes=episodes, seed=seed, style=style, first_episode=first_episode,
                       progress=progress)
    if client is None:  # at least one chunk per worker
        chunk = max(1, min(chunk, -(-episodes // workers)))
    starts = list(range(0, episodes, chunk))
    calls = [dict(scenario=scenario, policy=policy, episodes=min(chunk, episodes - k), seed=seed + k, style=style,
                  first_episode=first_episode + k) for k in starts]
    done = (lambda i: progress(calls[i]["episodes"])) if progress else None
    if client is None:
        parts = run_calls_in_processes(collect, calls, workers=workers,
                                       preload=["drive_irl.sources.highway", "highway_env"], done=done)
    else:
        parts = run_calls(collect, calls, client, done=done)
    df = coerce(pd.concat(parts, ignore_index=True))
    df.attrs = {}
    return set_meta(df, scenario=scenario.to_dict(), seed=seed, episodes=episodes)
