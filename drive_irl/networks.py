"""The network of a deep reward: its architectures and how a reward file's network is loaded.

A deep reward file names its network's architecture (``network.format``, ``hidden``, ``inputs``, ...) and a weights
file beside it; loading rebuilds the architecture from the JSON and reads the weights as plain tensors
(``torch.load(weights_only=True)``, :mod:`drive_irl.weights`), so nothing in a file runs. TorchScript, which is
code, is read only with ``trust_code=True``. This module sits below :mod:`drive_irl.reward` and
:mod:`drive_irl.irl` (both use it), and imports neither.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError, RewardFormatError

__all__ = ["ExportError", "MAX_HIDDEN_LAYERS", "MAX_HIDDEN_WIDTH", "TorchScriptAdapter", "load_network_module",
           "network_file", "network_inputs", "network_path", "route_mlp", "torch_wrappers"]


class ExportError(DriveIRLError):
    """A reward cannot be exported as asked (wrong kind, missing network, a network of another map)."""


def network_path(reward: Any) -> str:
    path = network_file(reward)
    try:
        found = path.is_file()
    except OSError as exc:  # a name too long for the file system, ...
        raise ExportError(f"reward: field 'network.path': {exc.strerror or exc}") from None
    if not found:
        raise ExportError(f"reward: field 'network.path': network file {path} not found (it belongs beside the JSON)")
    return str(path)


def network_inputs(reward: Any) -> list[str]:
    """Names of the raw features a reward's network (or linear weights) takes, in input order."""
    info = reward.network or {}
    if info.get("inputs"):
        return list(info["inputs"])
    return reward.feature_names


def torch_wrappers():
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


def load_network_module(reward: Any, *, trust_code: bool | None = None):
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

    ExportedReward, Linear, RouteMLP = torch_wrappers()
    floor = -math.inf
    output = "cost" if reward.kind == "route" else "reward"
    if reward.kind == "route":
        floor = float((reward.mdp or {}).get("cost_floor", 1e-6))
    info = reward.network or {}
    if not reward.is_deep:
        return ExportedReward(Linear(reward.weights), reward.feature_names, output, floor)
    fmt = info.get("format")
    path = network_path(reward)
    inputs = network_inputs(reward)
    trusted = reward.trust_code if trust_code is None else trust_code
    if fmt == "torchscript":
        if not trusted:
            raise ExportError(f"{path}: field 'network.format' is 'torchscript': loading it runs code stored in the "
                              "file, so it is refused by default; pass --trust-code (trust_code=True) only for a "
                              "file you trust, or store the network as weights (format 'torch.state_dict')")
        import torch

        try:
            return TorchScriptAdapter(torch.jit.load(path, map_location="cpu"), inputs, output)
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
        from drive_irl.reward_net import RewardNet

        net = RewardNet(len(inputs), _hidden(info))
        _load_state(net, state, path)
        return ExportedReward(net, inputs, output, floor)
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


class TorchScriptAdapter:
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


def network_file(reward: Any) -> Path:
    """Where a deep reward's network file is: the path :func:`load_reward` checked, else ``network.path``
    (a reward built in this process). Raises :class:`RewardFormatError` when the reward has none."""
    info = reward.network or {}
    p = info.get("resolved_path") or info.get("path")
    if not p:
        raise RewardFormatError("reward: field 'network.path' is missing: the reward has no network weights")
    return Path(p)


def route_mlp(k: int, hidden: int):
    """The deep route cost network: Linear(k, hidden) - Tanh - Linear(hidden, 1) - Softplus (costs >= 0)."""
    import torch

    return torch.nn.Sequential(torch.nn.Linear(k, hidden), torch.nn.Tanh(), torch.nn.Linear(hidden, 1), torch.nn.Softplus())
