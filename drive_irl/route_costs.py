"""A route reward's costs on a road network: the check that the network computes the reward's features, and
the per-turn costs of a linear or deep route reward, as route prediction, scoring and export use them.

Below :mod:`drive_irl.reward` (whose :meth:`~drive_irl.reward.Reward.score_route` uses it) and
:mod:`drive_irl.irl.routes` (which fits the rewards): it imports neither.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from drive_irl.features.road_tables import LINK_SIZE_SPEC
from drive_irl.mdp.roads import COST_FLOOR, RoadNetwork, RouteError
from drive_irl.networks import ExportError, load_network_module, network_file, route_mlp

__all__ = ["check_model_network", "network_costs", "road_network_for", "turn_costs"]


def check_model_network(reward: Any, net: RoadNetwork, *, source: str = "model") -> None:
    """Raise :class:`RouteError` unless the network's features are the model's (same names, same order)."""
    if reward.kind != "route":
        raise RouteError(f"{source}: reward kind is {reward.kind!r}, expected 'route'")
    names = reward.feature_names
    if (reward.mdp or {}).get("link_size") and names and names[-1] == LINK_SIZE_SPEC.name:
        names = names[:-1]  # computed per destination, not a column of the network
    if names != net.feature_names:
        missing = [n for n in reward.feature_names if n not in net.feature_names]
        raise RouteError(f"{source}: model features {reward.feature_names} do not match the network's "
                         f"{net.feature_names} (missing here: {missing}); build the network with the model's road classes")


def network_costs(reward: Any, net: RoadNetwork) -> np.ndarray:
    """Turn costs (T,) of a route reward on a network (linear, or the torch network of a deep reward).

    Raises
    ------
    RouteError
        Features that are not the network's, a deep network file that does not load as weights, or a network
        stored as TorchScript (routes read weights only; see :func:`drive_irl.export.turn_costs`).
    """
    check_model_network(reward, net)
    if (reward.mdp or {}).get("link_size"):
        raise RouteError("a link-size model's costs depend on the destination and its trips' origins; use "
                         "drive_irl.irl.routes.link_size_costs (routes evaluate does)")
    fmt = (reward.network or {}).get("format") if reward.is_deep else None
    if fmt == "torch_state_dict":
        return _deep_costs(reward, net)
    if fmt is not None:
        raise RouteError(f"model: field 'network.format' is {fmt!r}; route prediction reads deep route models "
                         "stored as weights ('torch_state_dict', written by 'routes fit --deep')")
    return net.turn_costs(reward.weights)


def _deep_costs(reward: Any, net: RoadNetwork) -> np.ndarray:
    import torch

    from drive_irl.weights import WeightsError, load_state_dict

    info = reward.network or {}
    path = network_file(reward)
    hidden, scale = info.get("hidden"), info.get("feature_scale")
    k = len(reward.features)
    if not (isinstance(hidden, int) and not isinstance(hidden, bool) and 1 <= hidden <= 4096):
        raise RouteError(f"model: field 'network.hidden' is {hidden!r}, expected an integer in [1, 4096]")
    scale = np.asarray(scale, dtype=float) if isinstance(scale, list) else None
    if scale is None or scale.shape != (k,) or not np.all(np.isfinite(scale)) or np.any(scale <= 0):
        raise RouteError(f"model: field 'network.feature_scale' must be {k} positive numbers")
    try:
        state = load_state_dict(path, source="model")
    except WeightsError as exc:
        raise RouteError(str(exc)) from None
    if not all(bool(v.isfinite().all()) for v in state.values() if v.is_floating_point()):
        raise RouteError(f"{path}: network weights hold NaN or infinite values")
    model = route_mlp(k, hidden)
    try:
        model.load_state_dict(state)
    except (RuntimeError, KeyError, ValueError) as exc:
        raise RouteError(f"{path}: network weights do not fit field 'network' of the model: "
                         f"{str(exc).strip().splitlines()[0]}") from None
    with torch.no_grad():
        c = model(torch.as_tensor(net.features / scale, dtype=torch.float32)).squeeze(1).double().numpy()
    return np.maximum(c * float(info.get("cost_scale", 1.0)), COST_FLOOR)


def road_network_for(reward: Any, net: Any, *, edge_csv: str | os.PathLike | None = None):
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


def turn_costs(reward: Any, net, *, trust_code: bool | None = None) -> np.ndarray:
    """Learned cost of each turn of ``net`` (T,), as the library's route prediction uses it (a TorchScript
    network only with ``trust_code``, see :func:`load_network_module`)."""

    if reward.is_deep and (reward.network or {}).get("format") == "torchscript":
        from drive_irl.mdp.roads import COST_FLOOR

        return np.maximum(load_network_module(reward, trust_code=trust_code).values(net.features), COST_FLOOR)
    return network_costs(reward, net)
