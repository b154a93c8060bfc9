"""Export a learned reward for planners: the reward JSON, SUMO edge-weight files, TorchScript networks.

Every export is a view of one :class:`~drive_irl.reward.Reward`; none needs the training code to be used.

* **JSON** (:func:`export_json`): the versioned reward format (``drive_irl/resources/reward.schema.json``, README
  section "Reward file format and export"). A deep reward's network file is copied beside the JSON and pointed
  to by ``network.path`` (relative to the JSON).
* **SUMO edge weights** (:func:`write_sumo_weights`): the learned route costs of a ``kind="route"`` reward as a
  SUMO edge-data file (``<meandata><interval><edge id=... effort=... traveltime=.../>``) for
  ``duarouter --weight-files W.xml --weight-attribute effort`` and the rerouting devices of ``sumo``. How the
  library's per-*turn* costs become per-edge values is explained at :func:`sumo_edge_values`.
* **TorchScript** (:func:`export_torchscript`): a module ``forward(x: float64 (N, K)) -> (N,)`` of the raw
  feature values in the order of its ``feature_names`` attribute, loadable with ``torch.jit.load`` alone; the
  reward JSON travels inside the archive (``_extra_files["reward.json"]``).

How a deep reward is stored: the JSON's ``network`` field is ``{"format": "torch.state_dict" | "torchscript",
"path": "<file beside the JSON>", "architecture": ..., "hidden": ..., "inputs": [feature names]}``.
``torch.state_dict`` files are rebuilt with the architecture of :class:`drive_irl.irl.deep.RewardNet`
(``"mlp-relu"``, driving / tabular rewards) or of the deep route model of :mod:`drive_irl.irl.routes`
(``"torch_state_dict"``, Linear-Tanh-Linear-Softplus with ``feature_scale`` and ``cost_scale``): the file holds
tensors only and is read with ``torch.load(weights_only=True)`` (:mod:`drive_irl.weights`), the architecture
comes from the JSON. ``torchscript`` network files carry code: they are loaded with ``torch.jit.load`` only
when the caller opts in (``trust_code=True``, ``--trust-code``) and refused otherwise. TorchScript stays an
*output* format (:func:`export_torchscript`). :func:`save_deep_reward` writes both files atomically.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.reward import Reward, _jsonable, network_file
from drive_irl.safe_files import iterparse_xml, parse_xml
from drive_irl.schema import atomic_write
from drive_irl.validate import check_output

__all__ = [
    "ExportError",
    "FORMATS",
    "export_json",
    "export_torchscript",
    "save_deep_reward",
    "network_inputs",
    "load_network_module",
    "road_network_for",
    "turn_costs",
    "SumoEdgeValues",
    "sumo_edge_values",
    "write_sumo_weights",
    "read_sumo_weights",
    "DUAROUTER_OPTIONS",
]

#: The formats of ``drive-irl export --format``.
FORMATS = ("json", "sumo-weights", "torchscript")

#: duarouter options that make it route exactly by the exported costs (the ``effort`` attribute).
DUAROUTER_OPTIONS = ("--weight-attribute", "effort")


class ExportError(DriveIRLError):
    """A reward cannot be exported as asked (wrong kind, missing network, a network of another map)."""


# ---------------------------------------------------------------------------------------------------- JSON


def export_json(reward: Reward, out: str | os.PathLike, *, force: bool = False) -> Path:
    """Write the reward JSON; a deep reward's network file is copied beside it (``network.path`` relative).

    Both outputs are checked before either is written, so a refused overwrite leaves nothing new behind.

    Raises
    ------
    FileExistsError
        If ``out`` (or the network file beside it) exists and ``force`` is False.
    """
    out = Path(out)
    r = Reward(reward.kind, list(reward.features), reward.weights.copy(), dict(reward.provenance), reward.posterior,
               reward.mdp, dict(reward.network) if reward.network else None, dict(reward.extra))
    check_output(out, force=force)
    if reward.is_deep:
        src = Path(_network_path(reward))
        dst = out.with_name(out.stem + (".ts.pt" if reward.network.get("format") == "torchscript" else ".pt"))
        same = src.resolve() == dst.resolve()
        if not same:
            check_output(dst, force=force)
        r.network = {k: v for k, v in reward.network.items() if k != "resolved_path"}
        r.network["path"] = dst.name
        if not same:
            data = src.read_bytes()
            atomic_write(dst, lambda tmp: Path(tmp).write_bytes(data), force=force)
    try:
        return r.save(out, force=force)
    except BaseException:
        if reward.is_deep and not same:
            dst.unlink(missing_ok=True)
        raise


# ------------------------------------------------------------------------------------------------ networks


def _network_path(reward: Reward) -> str:
    path = network_file(reward)
    try:
        found = path.is_file()
    except OSError as exc:  # a name too long for the file system, ...
        raise ExportError(f"reward: field 'network.path': {exc.strerror or exc}") from None
    if not found:
        raise ExportError(f"reward: field 'network.path': network file {path} not found (it belongs beside the JSON)")
    return str(path)


def network_inputs(reward: Reward) -> list[str]:
    """Names of the raw features a reward's network (or linear weights) takes, in input order."""
    info = reward.network or {}
    if info.get("inputs"):
        return list(info["inputs"])
    return reward.feature_names


def _module_class():
    """The TorchScript-able wrappers, imported lazily so that importing export.py does not import torch."""
    from drive_irl.export_torch import ExportedReward, Linear, RouteMLP

    return ExportedReward, Linear, RouteMLP


#: Largest hidden-layer width and number of layers a reward file may ask for (a hostile file could otherwise
#: make the loader allocate gigabytes before the weights are even compared with the architecture).
MAX_HIDDEN_WIDTH = 4096
MAX_HIDDEN_LAYERS = 16


def _hidden(info: dict[str, Any]) -> list[int]:
    h = info.get("hidden")
    hidden = [] if h is None else h if isinstance(h, list) else [h]
    if (not all(isinstance(x, int) and not isinstance(x, bool) and 1 <= x <= MAX_HIDDEN_WIDTH for x in hidden)
            or len(hidden) > MAX_HIDDEN_LAYERS):
        raise ExportError(f"reward: field 'network.hidden' is {h!r}: expected at most {MAX_HIDDEN_LAYERS} layer "
                          f"widths, each an integer in [1, {MAX_HIDDEN_WIDTH}]")
    return hidden


def load_network_module(reward: Reward, *, trust_code: bool | None = None):
    """The reward as a torch module (``ExportedReward``): deep networks rebuilt from their weights files, linear
    rewards as a dot product. ``module.values(x)`` evaluates numpy features ``x`` (N, K).

    Weights files (``torch.state_dict``, ``torch_state_dict``) are read with ``torch.load(weights_only=True)``
    and the architecture from the JSON: nothing in them runs. A ``torchscript`` network file is code; it is
    loaded only with ``trust_code=True`` (default: the reward's :attr:`~drive_irl.reward.Reward.trust_code`,
    set by ``load_reward(..., trust_code=True)`` / ``--trust-code``).

    Raises
    ------
    ExportError
        Unknown ``network.format`` / architecture, a missing or unloadable network file, weights that do not fit
        the architecture, or a TorchScript network without ``trust_code`` (field named).
    """
    from drive_irl.weights import WeightsError, load_state_dict

    ExportedReward, Linear, RouteMLP = _module_class()
    floor = -math.inf
    output = "cost" if reward.kind == "route" else "reward"
    if reward.kind == "route":
        floor = float((reward.mdp or {}).get("cost_floor", 1e-6))
    info = reward.network or {}
    if not reward.is_deep:
        return ExportedReward(Linear(reward.weights), reward.feature_names, output, floor)
    fmt = info.get("format")
    path = _network_path(reward)
    inputs = network_inputs(reward)
    trusted = reward.trust_code if trust_code is None else trust_code
    if fmt == "torchscript":
        if not trusted:
            raise ExportError(f"{path}: field 'network.format' is 'torchscript': loading it runs code stored in the "
                              "file, so it is refused by default; pass --trust-code (trust_code=True) only for a "
                              "file you trust, or store the network as weights (format 'torch.state_dict')")
        import torch

        try:
            return _TorchScriptAdapter(torch.jit.load(path, map_location="cpu"), inputs, output)
        except Exception as exc:
            raise ExportError(f"{path}: not a loadable TorchScript file: {str(exc).strip().splitlines()[0]}") from None
    if fmt not in ("torch.state_dict", "torch_state_dict"):
        raise ExportError(f"reward: field 'network.format': unknown network format {fmt!r}; known: "
                          "torch.state_dict, torch_state_dict, torchscript")
    try:
        state = load_state_dict(path, source="reward")
    except WeightsError as exc:
        raise ExportError(str(exc)) from None
    bad = [k for k, v in state.items() if v.is_floating_point() and not bool(v.isfinite().all())]
    if bad:  # a NaN network scores every row NaN: planners then fail far from the cause
        raise ExportError(f"{path}: network weights {bad[:3]} hold NaN or infinite values")
    if fmt == "torch.state_dict":
        from drive_irl.irl.deep import RewardNet

        net = RewardNet(len(inputs), _hidden(info))
        _load_state(net, state, path)
        return ExportedReward(net, inputs, output, floor)
    from drive_irl.irl.routes import route_mlp

    for key in ("hidden", "feature_scale"):
        if key not in info:
            raise ExportError(f"reward: field 'network.{key}' is missing (needed to rebuild the route network)")
    hidden = _hidden(info)
    scale = np.asarray(info["feature_scale"], dtype=float) if isinstance(info["feature_scale"], list) else None
    if len(hidden) != 1 or scale is None or scale.shape != (len(inputs),) or not np.all(np.isfinite(scale)) \
            or np.any(scale <= 0):
        raise ExportError(f"reward: field 'network': a route network needs one 'hidden' width and a "
                          f"'feature_scale' of {len(inputs)} positive numbers")
    mlp = route_mlp(len(inputs), hidden[0])
    _load_state(mlp, state, path)
    return ExportedReward(RouteMLP(mlp, scale, float(info.get("cost_scale", 1.0))), inputs, output, floor)


def _load_state(module, state: dict[str, Any], path: str) -> None:
    try:
        module.load_state_dict(state)
    except (RuntimeError, KeyError, ValueError) as exc:
        msg = str(exc).strip().splitlines()[0]
        raise ExportError(f"{path}: network weights do not fit the architecture in field 'network': {msg}") from None


class _TorchScriptAdapter:
    """A loaded TorchScript reward with the ``values`` helper of ExportedReward."""

    def __init__(self, module, feature_names: list[str], output: str):
        self.module = module
        self.feature_names = feature_names
        self.output = output

    def __call__(self, x):
        return self.module(x)

    def values(self, x: np.ndarray) -> np.ndarray:
        import torch

        with torch.no_grad():
            return self.module(torch.from_numpy(np.array(x, dtype=np.float64))).numpy()


def export_torchscript(reward: Reward, out: str | os.PathLike, *, force: bool = False,
                       trust_code: bool | None = None) -> Path:
    """Write the reward as a TorchScript file that ``torch.jit.load`` alone evaluates.

    The module maps raw features ``x`` (N, K) float64 -- ``module.feature_names`` gives their order, the
    definitions are those of the reward JSON -- to values (N,): reward per step, or cost per turn for route
    rewards (``module.output``). The reward JSON is stored in the archive as ``reward.json``
    (``torch.jit.load(path, _extra_files={"reward.json": ""})``).

    Raises
    ------
    FileExistsError
        If ``out`` exists and ``force`` is False.
    ExportError
        If the network cannot be rebuilt (see :func:`load_network_module`; a TorchScript network is read only
        with ``trust_code``).
    """
    import torch

    check_output(out, force=force)
    mod = load_network_module(reward, trust_code=trust_code)
    if isinstance(mod, _TorchScriptAdapter):
        scripted = mod.module
    else:
        mod.eval()
        scripted = _script(mod)
    meta = json.dumps(_jsonable(reward.to_dict()), indent=2)
    return atomic_write(out, lambda tmp: torch.jit.save(scripted, tmp, _extra_files={"reward.json": meta}), force=force)


def _script(module):
    """``torch.jit.script``; torch >= 2.10 flags TorchScript as deprecated in favour of torch.export, but
    ``torch.jit.load`` is what planners without Python packages beyond torch (and libtorch in C++) can load."""
    import warnings

    import torch

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        return torch.jit.script(module)


def save_deep_reward(reward: Reward, module, json_path: str | os.PathLike, *, fmt: str = "state_dict",
                     force: bool = True) -> Path:
    """Save a deep reward as a JSON plus its network file beside it (``<stem>.pt`` or ``<stem>.ts.pt``).

    ``fmt="state_dict"`` (default) stores the weights only (:mod:`drive_irl.weights`, byte-identical for the same
    tensors) and the architecture in the JSON: a :class:`drive_irl.irl.deep.RewardNet` gets ``format
    "torch.state_dict"``, ``architecture "mlp-relu"``, its ``hidden`` widths and ``inputs`` filled in when
    ``reward.network`` lacks them. ``fmt="torchscript"`` stores any module mapping raw features (N, K) float64
    to (N,) as TorchScript: such a file carries code and is read back only with ``trust_code=True``.
    ``reward.network`` is updated to point at the file. Both outputs are checked before either is written.

    Raises
    ------
    FileExistsError
        An output exists and ``force`` is False.
    ExportError
        An unknown ``fmt``.
    """
    from drive_irl.weights import save_state_dict

    json_path = Path(json_path)
    if fmt not in ("torchscript", "state_dict"):
        raise ExportError(f"save_deep_reward: fmt must be 'state_dict' or 'torchscript', got {fmt!r}")
    pt = json_path.with_name(json_path.stem + (".ts.pt" if fmt == "torchscript" else ".pt"))
    check_output(json_path, force=force)
    check_output(pt, force=force)
    if fmt == "torchscript":
        import torch

        ExportedReward, _, _ = _module_class()
        inputs = network_inputs(reward)
        wrapped = ExportedReward(module, inputs, "cost" if reward.kind == "route" else "reward")
        scripted = _script(wrapped.eval())
        atomic_write(pt, lambda tmp: torch.jit.save(scripted, tmp), force=force)
        reward.network = {"format": "torchscript", "path": pt.name, "inputs": inputs}
    else:
        from drive_irl.irl.deep import RewardNet

        info = dict(reward.network or {})
        if isinstance(module, RewardNet):
            info.setdefault("format", "torch.state_dict")
            info.setdefault("architecture", "mlp-relu")
            info.setdefault("hidden", list(module.hidden))
            info.setdefault("inputs", network_inputs(reward))
        save_state_dict(module.state_dict(), pt, force=force)
        reward.network = dict(info, path=pt.name)
    reward.network.pop("resolved_path", None)
    try:
        out = reward.save(json_path, force=force)
    except BaseException:
        pt.unlink(missing_ok=True)
        raise
    reward.network["resolved_path"] = str(pt)
    return out


# ------------------------------------------------------------------------------------------------- routes


def road_network_for(reward: Reward, net: Any, *, edge_csv: str | os.PathLike | None = None):
    """The :class:`~drive_irl.mdp.roads.RoadNetwork` on which a route reward's features are computed.

    ``net`` is a RoadNetwork (returned as is after the feature check) or a SUMO ``.net.xml`` path, read with
    the reward's vehicle class, road classes and junction types (field ``mdp``) so that a reward learned on one
    network applies to another.

    Raises
    ------
    drive_irl.mdp.roads.RouteError
        If the network's features are not the reward's (names the missing ones).
    ExportError
        If the reward needs user edge columns and no ``edge_csv`` is given.
    """
    from drive_irl.irl.routes import check_model_network
    from drive_irl.mdp.roads import RoadNetwork, road_network

    if reward.kind != "route":
        raise ExportError(f"reward: field 'kind' is {reward.kind!r}; SUMO weights and routes need a 'route' reward")
    if not isinstance(net, RoadNetwork):
        mdp = reward.mdp or {}
        if mdp.get("user_columns") and edge_csv is None:
            raise ExportError(f"reward: field 'mdp.user_columns' lists user edge columns {mdp['user_columns']}; "
                              "give the edge-feature CSV of the network")
        net = road_network(net, vclass=mdp.get("vclass", "passenger"), edge_csv=edge_csv,
                           classes=mdp.get("classes"), junction_types=mdp.get("junction_types"))
    check_model_network(reward, net, source="reward")
    return net


def turn_costs(reward: Reward, net, *, trust_code: bool | None = None) -> np.ndarray:
    """Learned cost of each turn of ``net`` (T,), as the library's route prediction uses it (a TorchScript
    network only with ``trust_code``, see :func:`load_network_module`)."""
    from drive_irl.irl.routes import network_costs

    if reward.is_deep and (reward.network or {}).get("format") == "torchscript":
        from drive_irl.mdp.roads import COST_FLOOR

        return np.maximum(load_network_module(reward, trust_code=trust_code).values(net.features), COST_FLOOR)
    return network_costs(reward, net)


@dataclass
class SumoEdgeValues:
    """Per-edge values of a SUMO weight file and how they relate to the library's turn costs.

    Attributes
    ----------
    edges : pandas.Series
        Cost of each (non-internal) edge of the road network, indexed by edge id.
    internal : pandas.Series
        Cost put on SUMO internal (junction) edges, indexed by internal edge id: the part of each turn's cost
        that is not the cost of the edge it enters.
    dropped : float
        Largest turn-cost remainder that could not be carried (the network has no internal edges for that
        turn); 0 when the file reproduces the library's route costs exactly.
    scale : float
        Factor from cost to the ``traveltime`` attribute (see :func:`sumo_edge_values`).
    notes : list of str
    """

    edges: pd.Series
    internal: pd.Series
    dropped: float
    scale: float
    notes: list[str] = field(default_factory=list)


def _internal_chains(net_path: str | os.PathLike) -> dict[tuple[str, str], list[list[str]]]:
    """``{(from edge, to edge): [[internal edge ids in driving order], ...]}`` per lane connection, from the
    ``via`` attributes of the network's connections (streamed: big networks stay cheap)."""
    via_next: dict[str, set[str]] = {}
    first: dict[tuple[str, str], list[str]] = {}
    for _, el in iterparse_xml(str(net_path), ("end",), error=ExportError):
        if el.tag == "connection":
            f, t, via = el.get("from"), el.get("to"), el.get("via")
            if f and f.startswith(":"):
                if via:
                    via_next.setdefault(f, set()).add(via.rsplit("_", 1)[0])
            elif via and f and t:
                first.setdefault((f, t), []).append(via.rsplit("_", 1)[0])
        el.clear()
    out: dict[tuple[str, str], list[list[str]]] = {}
    for key, starts in first.items():
        chains = []
        for s in dict.fromkeys(starts):
            chain, cur = [s], s
            while cur in via_next and len(chain) < 8:
                cur = sorted(via_next[cur])[0]
                chain.append(cur)
            chains.append(chain)
        out[key] = chains
    return out


def sumo_edge_values(reward: Reward, net_path: str | os.PathLike, *, edge_csv: str | os.PathLike | None = None,
                     net=None) -> SumoEdgeValues:
    """Fold a route reward's turn costs into SUMO per-edge values that sum to the same route costs.

    The library's cost of a route is the sum over its turns ``a -> b`` of ``c[a -> b]`` (entering ``b`` plus the
    turn itself). SUMO routers sum per-edge values along the route *including its internal junction edges*, so:

    * a normal edge ``b`` gets ``e[b]`` = the per-edge part of the learned cost (linear rewards:
      :meth:`~drive_irl.mdp.roads.RoadNetwork.edge_costs`, the edge features only; deep rewards: the smallest
      cost of a turn into ``b``);
    * the first internal edge of every lane connection ``a -> b`` gets ``c[a -> b] - e[b]`` (>= 0), further
      internal edges of the same connection (split left turns) 0.

    A route's SUMO sum then equals its library cost plus ``e[origin]``, the same for every route between an
    origin and a destination, so the least-cost routes agree. Networks built without internal links cannot
    carry the turn part; ``dropped`` then reports the largest remainder lost.

    The ``effort`` attribute carries these costs exactly (``duarouter --weight-attribute effort``). The
    ``traveltime`` attribute carries them times ``scale``, chosen so that every normal edge's value is at least
    its free-flow time: SUMO never takes a loaded travel time below length / speed limit, so unscaled costs
    would be overridden there. Internal edges still get their own free-flow time as a lower bound, so
    ``traveltime`` agrees with the library only with ``--no-internal-links`` and no turn costs (``dropped`` 0
    and every remainder 0); ``effort`` is exact whenever ``dropped`` is 0.

    Raises
    ------
    ExportError
        Not a route reward, or a negative cost (SUMO routers need non-negative values).
    """
    rn = net if net is not None else road_network_for(reward, net_path, edge_csv=edge_csv)
    c = turn_costs(reward, rn)
    S = rn.n_states
    if reward.is_deep:
        e = np.full(S, np.inf)
        np.minimum.at(e, rn.turn_to, c)
        e[~np.isfinite(e)] = 0.0
    else:
        e = np.maximum(rn.edge_costs(reward.weights).to_numpy(float), 0.0)
        if (c - e[rn.turn_to] < -1e-12).any():  # negative turn weights: fall back to the decomposition that is always >= 0
            e = np.full(S, np.inf)
            np.minimum.at(e, rn.turn_to, c)
            e[~np.isfinite(e)] = 0.0
    if (c < 0).any():
        raise ExportError("reward: learned turn costs are negative; SUMO routers need non-negative edge values")
    rest = np.maximum(c - e[rn.turn_to], 0.0)
    chains = _internal_chains(net_path)
    internal: dict[str, float] = {}
    dropped = 0.0
    ids = rn.edge_ids
    notes: list[str] = []
    for t in range(rn.n_turns):
        key = (ids[rn.turn_from[t]], ids[rn.turn_to[t]])
        ch = chains.get(key)
        if not ch:
            dropped = max(dropped, float(rest[t]))
            continue
        for chain in ch:
            for j, iid in enumerate(chain):
                v = float(rest[t]) if j == 0 else 0.0
                if iid in internal and abs(internal[iid] - v) > 1e-12:
                    notes.append(f"internal edge {iid} serves two turns with different costs; kept the larger")
                    v = max(v, internal[iid])
                internal[iid] = v
    if dropped > 0:
        notes.append(f"the network has no internal edges for some turns: turn costs up to {dropped:.6g} are not in "
                     "the file (routes may differ from the library's where those turns matter)")
    ff = np.asarray(rn.free_flow_time, dtype=float)
    pos = e > 0
    scale = float(np.max(ff[pos] / e[pos])) if pos.any() else 1.0
    if (~pos).any():
        notes.append(f"{int((~pos).sum())} edge(s) have zero learned cost; SUMO raises their traveltime to the "
                     "free-flow time (effort keeps 0)")
    return SumoEdgeValues(pd.Series(e, index=pd.Index(ids, name="edge"), name="cost"),
                          pd.Series(internal, name="cost", dtype=float), dropped, max(scale, 1e-300), notes)


def write_sumo_weights(reward: Reward, net_path: str | os.PathLike, out: str | os.PathLike, *, force: bool = False,
                       begin: float = 0.0, end: float = 1e9, edge_csv: str | os.PathLike | None = None) -> SumoEdgeValues:
    """Write a SUMO edge-data file of a route reward's learned costs on the network ``net_path``.

    Use it with ``duarouter -n NET --weight-files OUT --weight-attribute effort`` (exact least-cost routes by the
    learned costs) or with the ``traveltime`` attribute (see :func:`sumo_edge_values` for when the two agree).
    One interval ``[begin, end)`` [s] covers the simulation.

    Raises
    ------
    FileExistsError
        If ``out`` exists and ``force`` is False.
    ExportError, drive_irl.mdp.roads.RouteError
        Not a route reward; a network whose features are not the reward's.
    """
    from drive_irl import __version__

    vals = sumo_edge_values(reward, net_path, edge_csv=edge_csv)
    k = vals.scale
    comment = (f"drive_irl {__version__}: learned route costs of a {reward.provenance.get('method', '?')} reward on "
               f"{Path(net_path).name}.\n"
               "     effort = learned cost (route with duarouter option weight-attribute = effort);\n"
               f"     traveltime = cost x {k!r} (no normal edge below its free-flow time). Internal (':') edges carry\n"
               f"     the turn part of the cost. Largest turn cost not carried: {vals.dropped!r}.")
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- " + comment.replace("--", "- -") + " -->",
             "<meandata>",
             f'    <interval begin="{begin!r}" end="{end!r}" id="drive_irl">']
    for eid, v in vals.edges.items():
        lines.append(f'        <edge id="{_xml_attr(eid)}" effort="{float(v)!r}" traveltime="{float(v) * k!r}"/>')
    for eid, v in vals.internal.items():
        lines.append(f'        <edge id="{_xml_attr(eid)}" effort="{float(v)!r}" traveltime="{float(v) * k!r}"/>')
    lines += ["    </interval>", "</meandata>", ""]
    text = "\n".join(lines)
    atomic_write(out, lambda tmp: Path(tmp).write_text(text), force=force)
    return vals


def _xml_attr(s: str) -> str:
    return s.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;").replace(">", "&gt;")


def read_sumo_weights(path: str | os.PathLike, net: Any = None, *, attribute: str = "effort") -> pd.Series:
    """Read a SUMO edge-data file's per-edge values (first interval), checked against a network.

    Parameters
    ----------
    net : RoadNetwork or path of a .net.xml, optional
        When given, every edge id of the file must be an edge of this network (internal ``:`` edges included
        for a .net.xml path).

    Raises
    ------
    ExportError
        Missing or malformed file, an ``<edge>`` without ``id`` or with a non-numeric value, or edge ids that the
        network does not have (the error names the field, the first ids and the network).
    """
    path = Path(path)
    if not path.exists():
        raise ExportError(f"{path}: no such weight file")
    root = parse_xml(path, error=ExportError)
    interval = root.find("interval")
    if root.tag != "meandata" or interval is None:
        raise ExportError(f"{path}: expected <meandata><interval>...</interval></meandata>, got <{root.tag}>")
    vals: dict[str, float] = {}
    for i, el in enumerate(interval.iter("edge")):
        eid = el.get("id")
        if not eid:
            raise ExportError(f"{path}: <edge> number {i + 1}: field 'id' is missing")
        raw = el.get(attribute)
        try:
            vals[eid] = float(raw)
        except (TypeError, ValueError):
            raise ExportError(f"{path}: edge {eid!r}: field {attribute!r} is {raw!r}, expected a number") from None
    s = pd.Series(vals, name=attribute, dtype=float)
    if net is not None:
        if isinstance(net, (str, os.PathLike)):
            known = {el.get("id") for _, el in iterparse_xml(str(net), error=ExportError) if el.tag == "edge"}
            where = str(net)
            unknown = [e for e in s.index if e not in known]
        else:  # a RoadNetwork has no internal (':') edges to check against
            known = set(net.edge_ids)
            where = str(net.meta.get("net") or "the network")
            unknown = [e for e in s.index if e not in known and not e.startswith(":")]
        if unknown:
            raise ExportError(f"{path}: field 'edge id': {len(unknown)} of {len(s)} edge id(s) are not in {where} "
                              f"(a weight file for another network?), e.g. {unknown[:3]}")
    return s

