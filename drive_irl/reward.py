"""Reward: the one object every IRL algorithm returns and every exporter and evaluator reads.

A reward is data: named, unit-carrying features, a weight per feature (linear rewards), optionally a pointer to
network weights (deep rewards), a posterior summary (Bayesian IRL), the MDP discretisation it was learned on, and
the provenance of the fit. ``Reward.save`` writes the versioned JSON format (JSON Schema in
``drive_irl/resources/reward.schema.json``, described in the README); :func:`load_reward` reads it back exactly,
migrating older versions and refusing newer ones, unknown feature names and malformed fields with a message that
names the file and the field. A loaded reward scores a trajectory table (:meth:`Reward.score_table`), a single
state (:meth:`Reward.score_state`) or a route (:meth:`Reward.score_route`) without any training code.
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from drive_irl.errors import RewardFormatError
from drive_irl.networks import network_file
from drive_irl.serialize import jsonable
from drive_irl.specs import FeatureSpec

from .schema import atomic_write

__all__ = [
    "FeatureSpec",
    "Reward",
    "RewardFormatError",
    "load_reward",
    "migrate",
    "validate_reward_dict",
    "known_feature_check",
    "FORMAT_VERSION",
    "KINDS",
    "SCHEMA_PATH",
    "cosine",
    "network_file",
]

#: Version of the reward JSON format written by this release. Readers accept this and older versions.
#: Version 0 (before the format had a name) is a flat ``{"weights": {feature: weight}}`` object, optionally with
#: ``"kind"``, ``"name"`` and ``"description"``; it is migrated on load (see :func:`migrate`).
FORMAT_VERSION = 1

#: What a reward's features describe; the loader knows the feature names of ``driving`` and ``route`` rewards
#: (``tabular`` rewards are one weight per MDP state or basis function, named by the MDP).
KINDS = ("driving", "route", "tabular")

#: The JSON Schema of the current format version.
SCHEMA_PATH = Path(__file__).resolve().parent / "resources" / "reward.schema.json"


@dataclass
class Reward:
    """A learned (or true) reward over named features.

    Attributes
    ----------
    kind : str
        What the features describe: ``"driving"`` (per step of a vehicle), ``"route"`` (per road edge / turn,
        a cost) or ``"tabular"`` (one weight per state).
    features : list of FeatureSpec
    weights : numpy.ndarray, shape (K,)
        Reward per unit of each feature (per step); for ``kind="route"`` cost per unit (reward = -cost).
    provenance : dict
        Data, method, settings, library version, date.
    posterior : dict, optional
        Bayesian summary: mean, sd, intervals, ESS, R-hat (per feature).
    mdp : dict, optional
        The discretisation of the MDP the reward was learned on.
    network : dict, optional
        For deep rewards: ``{"path": ..., "format": ...}`` relative to the JSON file (see :mod:`drive_irl.export`).
    extra : dict
        Anything else a method wants to keep (JSON-serialisable).
    trust_code : bool
        Not stored: whether this process may run code from the reward's network file (a TorchScript network;
        ``load_reward(..., trust_code=True)``, the CLI's ``--trust-code``). False: weights files only.
    """

    kind: str
    features: list[FeatureSpec]
    weights: np.ndarray
    provenance: dict[str, Any] = field(default_factory=dict)
    posterior: dict[str, Any] | None = None
    mdp: dict[str, Any] | None = None
    network: dict[str, Any] | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    trust_code: bool = field(default=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        self.weights = np.asarray(self.weights, dtype=float)
        self.features = [f if isinstance(f, FeatureSpec) else FeatureSpec(**f) for f in self.features]
        if self.weights.shape != (len(self.features),):
            raise RewardFormatError(
                f"weights has shape {self.weights.shape}, expected ({len(self.features)},) for features {self.feature_names}"
            )

    @property
    def feature_names(self) -> list[str]:
        return [f.name for f in self.features]

    def weight_dict(self) -> dict[str, float]:
        return {f.name: float(w) for f, w in zip(self.features, self.weights)}

    def normalised(self) -> np.ndarray:
        """Weights scaled to unit L2 norm (rewards are identifiable only up to scale)."""
        n = np.linalg.norm(self.weights)
        return self.weights / n if n > 0 else self.weights

    @property
    def is_deep(self) -> bool:
        """True when the reward is a network (``network`` names its weights) rather than the linear weights."""
        return bool(self.network and (self.network.get("path") or self.network.get("resolved_path")))

    def score_features(self, phi: np.ndarray) -> np.ndarray:
        """Reward of feature vectors ``phi[..., K]`` (any leading shape)."""
        phi = np.asarray(phi, dtype=float)
        if phi.shape[-1] != len(self.features):
            raise RewardFormatError(f"feature array has {phi.shape[-1]} columns, reward has {len(self.features)} features")
        return phi @ self.weights

    # ------------------------------------------------------------------------------------------- scoring
    def score_table(self, df: Any, *, trust_code: bool | None = None) -> Any:
        """Per-row reward of a trajectory table (:mod:`drive_irl.schema`), a pandas Series indexed like ``df``.

        ``kind="driving"``: ``step_features(df) @ weights`` (:func:`drive_irl.features.driving.step_features`), or
        the reward network on those features for a deep reward (also a deep ``tabular`` reward of
        :mod:`drive_irl.irl.deep` whose network inputs are driving features). ``kind="tabular"`` rewards learned on the driving
        MDP (``mdp["type"] == "driving"``, features ``state_<s>``) look up each row's discrete state.

        ``trust_code`` (default: the reward's own :attr:`trust_code`) is passed to
        :func:`drive_irl.export.load_network_module`: a network stored as TorchScript runs code from its file and
        is refused unless it is True.

        Raises
        ------
        RewardFormatError
            For a route reward (use :meth:`score_route`) or a tabular reward without a driving discretisation.
        drive_irl.export.ExportError
            A TorchScript network without ``trust_code``, or network weights that do not load.

        Examples
        --------
        >>> r = load_reward("runs/demo/rewards/speedy.json")  # doctest: +SKIP
        >>> df["reward"] = r.score_table(df)  # doctest: +SKIP
        """
        import pandas as pd

        from drive_irl.features.driving import step_features

        if self.kind == "driving" or (self.kind == "tabular" and self.is_deep and self._driving_inputs()):
            if self.is_deep:
                from drive_irl.networks import load_network_module, network_inputs

                inputs = network_inputs(self)
                phi = step_features(df, inputs).to_numpy(dtype=float)
                vals = load_network_module(self, trust_code=trust_code).values(phi)
            else:
                phi = step_features(df, self.feature_names).to_numpy(dtype=float)
                vals = phi @ self.weights
            return pd.Series(vals, index=df.index, name="reward")
        if self.kind == "tabular" and (self.mdp or {}).get("type") == "driving" and "discretisation" in self.mdp:
            from drive_irl.mdp.driving import Discretisation

            disc = Discretisation.from_dict(self.mdp["discretisation"])
            s = disc.encode_table(df)
            table = self._state_table(disc.n_states)
            if table.ndim == 1:
                return pd.Series(table[s], index=df.index, name="reward")
            from drive_irl.schema import ACTIONS

            # state-action rewards: a row without an action (an episode's last) has no reward
            a = df["action"].map({n: i for i, n in enumerate(ACTIONS)}).to_numpy(dtype=float, na_value=np.nan)
            ok = ~np.isnan(a)
            vals = np.full(len(df), np.nan)
            vals[ok] = table[s[ok], a[ok].astype(int)]
            return pd.Series(vals, index=df.index, name="reward")
        raise RewardFormatError(
            f"cannot score a trajectory table with a {self.kind!r} reward"
            + (" (use score_route)" if self.kind == "route" else " without a driving discretisation in field 'mdp'")
        )

    def _driving_inputs(self) -> bool:
        from drive_irl.networks import network_inputs

        return all(n in _driving_specs() for n in network_inputs(self))

    def _state_table(self, n_states: int) -> np.ndarray:
        """Weights as a reward per state (S,) or per state-action pair (S, A) of the driving MDP."""
        from drive_irl.schema import ACTIONS

        names = self.feature_names
        if names == [f"state_{s}" for s in range(n_states)]:
            return self.weights
        A = len(ACTIONS)
        if names == [f"state_{s}_action_{a}" for s in range(n_states) for a in range(A)]:
            return self.weights.reshape(n_states, A)
        raise RewardFormatError(f"tabular reward: field 'features' must be state_0 .. state_{n_states - 1} (or "
                                f"state_<s>_action_<a>) for its driving discretisation ({n_states} states), got "
                                f"{names[:3]}...")

    def score_state(self, state: dict[str, Any], *, action: str | None = None) -> float:
        """Reward of one step of one vehicle, ``state`` a dict with the trajectory table's columns.

        Needed keys: ``speed`` [m/s], ``lane`` (0 = rightmost), ``lanes``, ``gap`` [m] (None/NaN: no leader),
        ``crashed``, ``accel`` [m/s^2] and the meta-action (``action`` argument or key; None for no action).

        Raises
        ------
        RewardFormatError
            Naming the missing key.

        Examples
        --------
        >>> r.score_state({"speed": 25.0, "lane": 0, "lanes": 2, "gap": 40.0, "crashed": False,
        ...                "accel": 0.0, "action": "IDLE"})  # doctest: +SKIP
        """
        import pandas as pd

        row = dict(state)
        if action is not None:
            row["action"] = action
        need = ("speed", "lane", "lanes", "gap", "crashed", "accel")
        missing = [k for k in need if k not in row]
        if missing:
            raise RewardFormatError(f"score_state: state is missing key(s) {missing}; needed: {list(need)} (+ action)")
        row.setdefault("action", None)
        row.setdefault("episode", 0)
        row.setdefault("vehicle", "ego")
        row.setdefault("t", 0.0)
        df = pd.DataFrame([row])
        for c in ("gap", "accel", "lane", "lanes"):
            df[c] = pd.to_numeric(df[c], errors="coerce").astype(float)
        c = row["crashed"]
        if not isinstance(c, (bool, np.bool_)) and c not in (0, 1):
            # astype(bool) would make any non-empty word True, "no" included
            raise RewardFormatError(f"score_state: key 'crashed' is {c!r}, expected True/False")
        df["crashed"] = bool(c)
        return float(self.score_table(df).iloc[0])

    def route_cost(self, edges: Sequence[str], net: Any) -> float:
        """Learned cost of a route (edge ids, origin first) on a network; ``kind="route"`` only.

        The cost is the sum over the route's turns of the cost of the turn (the edge entered plus the turn
        itself), as in :mod:`drive_irl.mdp.roads`: the origin edge is not counted. ``net`` is a
        :class:`~drive_irl.mdp.roads.RoadNetwork` or the path of a SUMO ``.net.xml`` (built with the reward's
        road classes, see :func:`drive_irl.export.road_network_for`).
        """
        from drive_irl.route_costs import road_network_for, turn_costs

        if self.kind != "route":
            raise RewardFormatError(f"route_cost: reward kind is {self.kind!r}, expected 'route'")
        rn = road_network_for(self, net)
        _, t = rn.encode_route(list(edges), source="score_route")
        return float(turn_costs(self, rn)[t].sum())

    def score_route(self, edges: Sequence[str], net: Any) -> float:
        """Reward of a route: minus :meth:`route_cost` (route weights are costs)."""
        return -self.route_cost(edges, net)

    # ---------------------------------------------------------------------------------------------- I/O
    def to_dict(self) -> dict[str, Any]:
        from drive_irl.version import __version__

        prov = {"drive_irl_version": __version__, "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")}
        prov.update(self.provenance)
        return {
            "format": "drive_irl.reward",
            "format_version": FORMAT_VERSION,
            "kind": self.kind,
            "features": [asdict(f) for f in self.features],
            "weights": {f.name: float(w) for f, w in zip(self.features, self.weights)},
            "posterior": self.posterior,
            "mdp": self.mdp,
            "network": _network_for_file(self.network),
            "provenance": prov,
            "extra": self.extra,
        }

    def save(self, path: str | os.PathLike, *, force: bool = True) -> Path:
        """Write the reward JSON atomically (``force=False`` refuses to overwrite).

        Raises
        ------
        RewardFormatError
            If a weight is not finite (JSON has no NaN or infinity that other readers accept).
        FileExistsError
            If ``path`` exists and ``force`` is False.
        """
        bad = [n for n, w in zip(self.feature_names, self.weights) if not math.isfinite(w)]
        if bad:
            raise RewardFormatError(f"{path}: field 'weights': not finite for feature(s) {bad}; refusing to write")
        text = json.dumps(jsonable(self.to_dict()), indent=2, allow_nan=False)
        return atomic_write(path, lambda tmp: Path(tmp).write_text(text), force=force)

    @classmethod
    def from_dict(cls, d: dict[str, Any], *, source: str = "reward", check_features: bool = True,
                  schema_checked: bool = False) -> "Reward":
        """Build a reward from a parsed reward file of any version up to :data:`FORMAT_VERSION`.

        Older versions are migrated (:func:`migrate`), the result is checked against the JSON Schema and, with
        ``check_features``, every feature name against the library's definitions (:func:`known_feature_check`).
        ``schema_checked=True`` skips those two checks, for content that passed them before (see
        :func:`load_reward`); the other checks always run.
        """
        from drive_irl.safe_files import check_json_tree

        check_json_tree(d, source=source, error=RewardFormatError)
        d = migrate(d, source=source)
        if not schema_checked:
            validate_reward_dict(d, source=source)
        _check_network_field(d.get("network"), source)
        feats = [FeatureSpec(**f) for f in d["features"]]
        w = d["weights"]
        names = [f.name for f in feats]
        if len(set(names)) != len(names):
            dup = sorted({n for n in names if names.count(n) > 1})
            raise RewardFormatError(f"{source}: field 'features': duplicate feature name(s) {dup}")
        if set(w) != set(names):
            raise RewardFormatError(f"{source}: field 'weights': expected one weight per feature {names}, got {sorted(w)} "
                                    f"(missing {sorted(set(names) - set(w))}, extra {sorted(set(w) - set(names))})")
        if check_features and not schema_checked:
            known_feature_check(d["kind"], feats, d.get("mdp"), source=source)
        return cls(
            kind=d["kind"],
            features=feats,
            weights=np.array([float(w[n]) for n in names]),
            provenance=dict(d.get("provenance") or {}),
            posterior=d.get("posterior"),
            mdp=d.get("mdp"),
            network=d.get("network"),
            extra=dict(d.get("extra") or {}),
        )


def _network_for_file(network: dict[str, Any] | None) -> dict[str, Any] | None:
    # ``resolved_path`` is where load_reward found the file on this machine; it is not part of the format
    if not network:
        return network
    return {k: v for k, v in network.items() if k != "resolved_path"}


# ------------------------------------------------------------------------------------------- versions


def _version_of(d: dict[str, Any], source: str) -> int:
    if "format" not in d and "format_version" not in d:
        if isinstance(d.get("weights"), dict):
            return 0
        raise RewardFormatError(f"{source}: field 'format': missing (expected 'drive_irl.reward'), and no 'weights' "
                                "object of a version-0 file either")
    if d.get("format") != "drive_irl.reward":
        raise RewardFormatError(f"{source}: field 'format': expected 'drive_irl.reward', got {d.get('format')!r}")
    ver = d.get("format_version")
    if not isinstance(ver, int) or isinstance(ver, bool) or ver < 0:
        raise RewardFormatError(f"{source}: field 'format_version': expected a non-negative integer, got {ver!r}")
    return ver


def _migrate_v0(d: dict[str, Any], source: str) -> dict[str, Any]:
    """Version 0 -> 1: a flat ``{"weights": {...}}`` gets the library's feature definitions and a kind."""
    w = d.get("weights")
    if not isinstance(w, dict) or not w:
        raise RewardFormatError(f"{source}: field 'weights': a version-0 file needs an object of feature -> weight")
    for key in ("provenance", "extra", "mdp", "posterior"):
        if d.get(key) is not None and not isinstance(d[key], dict):
            raise RewardFormatError(f"{source}: field '{key}': expected an object, got {type(d[key]).__name__}")
    names = list(w)
    kind = d.get("kind") or _infer_kind(names)
    if kind is None:
        raise RewardFormatError(f"{source}: field 'weights': cannot tell the kind of a version-0 reward from its "
                                f"feature names {names}; add \"kind\" ('driving' or 'route')")
    try:
        specs = _library_specs(kind, names, d.get("mdp"))
    except RewardFormatError as exc:
        raise RewardFormatError(f"{source}: field 'weights': {exc}") from None
    prov = dict(d.get("provenance") or {})
    prov.setdefault("migrated_from_version", 0)
    for k in ("name", "description"):
        if k in d:
            prov.setdefault(k, d[k])
    return {"format": "drive_irl.reward", "format_version": 1, "kind": kind,
            "features": [asdict(s) for s in specs], "weights": w, "posterior": d.get("posterior"),
            "mdp": d.get("mdp"), "network": d.get("network"), "provenance": prov, "extra": dict(d.get("extra") or {})}


#: ``MIGRATIONS[v]`` turns a version-``v`` dict into a version-``v + 1`` dict.
MIGRATIONS: dict[int, Callable[[dict[str, Any], str], dict[str, Any]]] = {0: _migrate_v0}


def migrate(d: Any, *, source: str = "reward") -> dict[str, Any]:
    """Bring a parsed reward file to :data:`FORMAT_VERSION` (a newer version is an error: upgrade drive_irl).

    Raises
    ------
    RewardFormatError
        Not an object, unknown ``format``, a non-integer or newer ``format_version``, or an unmigratable file.
    """
    if not isinstance(d, dict):
        raise RewardFormatError(f"{source}: expected a JSON object at the top level, got {type(d).__name__}")
    ver = _version_of(d, source)
    if ver > FORMAT_VERSION:
        raise RewardFormatError(
            f"{source}: field 'format_version' is {ver}, newer than this drive_irl reads ({FORMAT_VERSION}); "
            "upgrade drive_irl to read it"
        )
    while ver < FORMAT_VERSION:
        d = MIGRATIONS[ver](d, source)
        ver += 1
    return d


@lru_cache(maxsize=1)
def _schema() -> dict[str, Any]:
    return json.loads(SCHEMA_PATH.read_text())


#: Optional format-checking libraries that ``jsonschema`` imports when it finds them (``jsonschema._format``).
_JSONSCHEMA_FORMAT_MODULES = ("rfc3987_syntax", "isoduration", "webcolors", "uri_template", "jsonpointer",
                              "rfc3339_validator", "rfc3986_validator", "rfc3987", "fqdn", "idna")


def _jsonschema() -> Any:
    """``import jsonschema`` without its optional format-checking libraries.

    jsonschema imports every format checker it finds; ``rfc3987_syntax`` alone compiles 38 lark grammars at
    import (5 CPU-seconds), ``isoduration`` pulls in ``arrow``'s locales -- most of a ``drive-irl routes predict``
    run's start-up (issue 21, ``python -X importtime``). The reward schema uses no ``format`` keyword and the
    validator checks none, so those modules are hidden for that one import (and importable normally afterwards).
    """
    import sys

    if "jsonschema" in sys.modules:
        import jsonschema

        return jsonschema
    hidden = [m for m in _JSONSCHEMA_FORMAT_MODULES if m not in sys.modules]
    for m in hidden:
        sys.modules[m] = None  # type: ignore[assignment]  # makes `import m` raise ImportError
    try:
        import jsonschema
    finally:
        for m in hidden:
            del sys.modules[m]
    return jsonschema


def validate_reward_dict(d: dict[str, Any], *, source: str = "reward") -> None:
    """Check a current-version reward dict against the JSON Schema; the error names the first bad field.

    Raises
    ------
    RewardFormatError
        ``"<source>: field 'features[2].unit': 3 is not of type 'string'"`` and the like.
    """
    jsonschema = _jsonschema()
    validator = jsonschema.Draft202012Validator(_schema())
    errors = sorted(validator.iter_errors(d), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    if errors:
        e = errors[0]
        where = _json_path(e.absolute_path) or "(top level)"
        raise RewardFormatError(f"{source}: field '{where}': {e.message}")


def _json_path(path: Sequence[Any]) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


# ------------------------------------------------------------------------------------ known features


def _driving_specs() -> dict[str, FeatureSpec]:
    from drive_irl.features.driving import DRIVING_FEATURES

    return DRIVING_FEATURES


def route_feature_specs(classes: Sequence[str], junction_types: Sequence[str],
                        user_columns: Sequence[str] = ()) -> list[FeatureSpec]:
    """The route-cost features :func:`drive_irl.features.roads.cost_features` makes for these road classes,
    junction types and user edge columns (in its order)."""
    import pandas as pd

    from drive_irl.features.roads import cost_features

    edges = pd.DataFrame({"length": [], "free_flow_time": [], "type": [], "priority": [], "lanes": [], "tls_end": []})
    edges.attrs["user_columns"] = list(user_columns)
    for c in user_columns:
        edges[c] = []
    turns = pd.DataFrame({"direction": [], "minor": [], "junction_type": []})
    return cost_features(edges, turns, classes=list(classes), junction_types=list(junction_types)).specs


def _route_specs(names: Sequence[str], mdp: dict[str, Any] | None) -> dict[str, FeatureSpec]:
    mdp = mdp if isinstance(mdp, dict) else {}
    extra: dict[str, FeatureSpec] = {}
    if mdp.get("link_size"):
        from drive_irl.features.road_tables import LINK_SIZE_SPEC

        extra[LINK_SIZE_SPEC.name] = LINK_SIZE_SPEC
    if mdp.get("network") == "tables":  # a network from tables: its features are the columns it records
        from drive_irl.features.road_tables import table_feature_spec

        src = mdp.get("feature_sources") or []
        return {s["name"]: table_feature_spec(s["name"], s.get("unit", ""), s["table"], s["column"])
                for s in src if isinstance(s, dict) and {"name", "table", "column"} <= set(s)} | extra
    if mdp.get("classes") is not None:
        classes, jts, user = mdp.get("classes") or [], mdp.get("junction_types") or [], mdp.get("user_columns") or []
        for key, v in (("classes", classes), ("junction_types", jts), ("user_columns", user)):
            if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
                raise RewardFormatError(f"field 'mdp.{key}': expected a list of names, got {v!r}")
    else:
        # no record of the network's classes (a version-0 file): take them from the names themselves
        fixed = {s.name for s in route_feature_specs([], [], [])}
        classes = [n[len("length_"):] for n in names if n.startswith("length_") and n not in fixed]
        jts = [n[len("junction_"):] for n in names if n.startswith("junction_")]
        user = []
    return {s.name: s for s in route_feature_specs(classes, jts, user)} | extra


def _infer_kind(names: Sequence[str]) -> str | None:
    if all(n in _driving_specs() for n in names):
        return "driving"
    if all(n in _route_specs(names, None) for n in names):
        return "route"
    return None


def _library_specs(kind: str, names: Sequence[str], mdp: dict[str, Any] | None) -> list[FeatureSpec]:
    known = _driving_specs() if kind == "driving" else _route_specs(names, mdp) if kind == "route" else None
    if known is None:
        return [FeatureSpec(n) for n in names]
    unknown = [n for n in names if n not in known]
    if unknown:
        raise RewardFormatError(f"unknown {kind} feature(s) {unknown}; known: {sorted(known)}")
    return [known[n] for n in names]


def known_feature_check(kind: str, features: Sequence[FeatureSpec], mdp: dict[str, Any] | None, *,
                        source: str = "reward") -> None:
    """Every feature of a driving or route reward must be one this drive_irl computes, with the same unit and
    normalisation (a reward would otherwise score with a definition it was not learned with).

    Driving features come from :data:`drive_irl.features.driving.DRIVING_FEATURES`; route features from
    :func:`drive_irl.features.roads.cost_features` for the road classes, junction types and user columns the
    reward's ``mdp`` records. Tabular rewards are named by their MDP and not checked.

    Raises
    ------
    RewardFormatError
        Naming the field (``features[i].name`` / ``.unit`` / ``.normalisation``), the value and what is known.
    """
    if kind not in ("driving", "route"):
        return
    names = [f.name for f in features]
    try:
        known = _driving_specs() if kind == "driving" else _route_specs(names, mdp)
    except RewardFormatError as exc:
        raise RewardFormatError(f"{source}: {exc}") from None
    for i, f in enumerate(features):
        if f.name not in known:
            hint = ("" if kind == "driving" else
                    " (road classes and junction types come from field 'mdp': classes, junction_types, user_columns)")
            raise RewardFormatError(f"{source}: field 'features[{i}].name': unknown {kind} feature {f.name!r}; "
                                    f"known: {sorted(known)}{hint}")
        lib = known[f.name]
        for attr in ("unit", "normalisation"):
            mine, theirs = getattr(f, attr), getattr(lib, attr)
            if mine and mine != theirs:
                raise RewardFormatError(f"{source}: field 'features[{i}].{attr}' of {f.name!r} is {mine!r}, but this "
                                        f"drive_irl computes the feature with {attr} {theirs!r}")


def load_reward(path: str | os.PathLike, *, check_features: bool = True, trust_code: bool = False) -> Reward:
    """Load a reward JSON written by :meth:`Reward.save` (any format version up to this release's).

    Loading only reads data: JSON is parsed strictly (no NaN / infinity, bounded nesting,
    :mod:`drive_irl.safe_files`), and a deep reward's ``network.path`` must name a file inside the JSON's folder
    (no absolute path, no ``..``, symbolic links resolved). The network itself is read later, when the reward is
    used, as weights only (:func:`drive_irl.export.load_network_module`); ``trust_code=True`` also allows a
    TorchScript network, which **runs code from the file** -- only for files you trust.

    Raises
    ------
    RewardFormatError
        If the file is missing, not JSON (truncated files included), has a non-finite number or absurd nesting,
        of a newer version, malformed (checked against the JSON Schema), names a feature this drive_irl does not
        know, or a network file outside its folder; the message names the file and the field.

    Examples
    --------
    >>> r = load_reward("runs/demo/rewards/speedy.json")  # doctest: +SKIP
    >>> r.weight_dict()  # doctest: +SKIP
    """
    from drive_irl.safe_files import read_json

    path = Path(path)
    d = read_json(path, error=RewardFormatError)
    mark = _checked_mark(path, check_features)
    seen = mark is not None and mark.exists()
    r = Reward.from_dict(d, source=str(path), check_features=check_features, schema_checked=seen)
    if mark is not None and not seen:
        try:
            mark.parent.mkdir(parents=True, exist_ok=True)
            atomic_write(mark, lambda tmp: Path(tmp).write_text(str(path)))
        except OSError:
            pass  # an unwritable cache only costs the check next time
    r.trust_code = bool(trust_code)
    if r.network and "path" in r.network:
        r.network = dict(r.network, resolved_path=str(_confined_network_path(path, r.network["path"])))
    return r


def _checked_mark(path: Path, check_features: bool) -> Path | None:
    """The cache file that records that these exact bytes passed the JSON Schema and the feature check.

    Both checks depend only on the file's bytes and on this drive_irl release, so their outcome is kept under
    ``$DRIVE_IRL_CACHE/rewards`` keyed by the SHA-256 of both: a second ``drive-irl routes predict`` with the
    same model then imports neither jsonschema nor pandas (issue 21). None where the file cannot be read.
    """
    import hashlib

    from drive_irl.version import __version__

    try:
        data = path.read_bytes()
    except OSError:
        return None
    key = hashlib.sha256(data + f"\0{__version__}\0{FORMAT_VERSION}\0{bool(check_features)}".encode()).hexdigest()
    root = Path(os.environ.get("DRIVE_IRL_CACHE", Path.home() / ".cache" / "drive_irl"))
    return root / "rewards" / f"checked-{key[:32]}"


def _check_network_field(network: Any, source: str) -> None:
    """What a file's ``network`` may say: a relative ``path`` with no ``..`` and no ``resolved_path`` (that key
    is this machine's lookup result, set by :func:`load_reward`, never read from a file)."""
    if not isinstance(network, dict):
        return  # the JSON Schema names the type error
    if "resolved_path" in network:
        raise RewardFormatError(f"{source}: field 'network.resolved_path' is not part of the reward format "
                                "(the network file is named by 'network.path', relative to the JSON)")
    p = network.get("path")
    if isinstance(p, str):
        pure = Path(p)
        if pure.is_absolute() or p.startswith(("/", "\\")) or (len(p) > 1 and p[1] == ":") or ".." in pure.parts \
                or "\x00" in p:
            raise RewardFormatError(f"{source}: field 'network.path' is {p!r}: it must be a file name relative to "
                                    "the reward JSON's folder, without '..' (absolute paths are refused)")


def _confined_network_path(json_path: Path, rel: str) -> Path:
    """``json_path.parent / rel``, refused when it resolves (symbolic links followed) outside that folder."""
    base = json_path.parent.resolve()
    target = (base / rel).resolve()
    if not target.is_relative_to(base):
        raise RewardFormatError(f"{json_path}: field 'network.path' is {rel!r}, which resolves to a file outside "
                                f"the reward's folder {base}; refused (network files must sit beside the JSON)")
    return json_path.parent / rel


def cosine(a: np.ndarray, b: np.ndarray) -> float:
    """Cosine similarity of two weight vectors (0 when either is zero)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    return float(a @ b / (na * nb)) if na > 0 and nb > 0 else 0.0
