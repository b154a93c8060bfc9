"""Network weights on disk: written reproducibly, read without running code.

A deep reward is a JSON (architecture, inputs, scaling) plus a file of tensors beside it. The tensors are a torch
state dict saved with :func:`torch.save` and read back with ``torch.load(weights_only=True)``: the restricted
unpickler of torch only rebuilds tensors and plain containers, so a hostile file cannot run code (a TorchScript
archive, by contrast, carries code and is only loaded behind an explicit ``trust_code``; see
:func:`drive_irl.export.load_network_module`).

Why not plain ``torch.save(state, path)``: torch names the zip's top folder after the file, so writing through
the temporary name of :func:`~drive_irl.schema.atomic_write` stored that random name inside the archive and the
same fit gave different bytes. Serialising to memory first gives the fixed folder name ``archive`` and
byte-identical files for identical tensors.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
from typing import Any

from drive_irl.errors import DriveIRLError
from drive_irl.schema import atomic_write

__all__ = ["WeightsError", "load_state_dict", "save_state_dict", "state_dict_bytes"]


class WeightsError(DriveIRLError):
    """A network weights file is missing, not a torch weights file, or holds something other than tensors."""


def state_dict_bytes(state: dict[str, Any]) -> bytes:
    """The bytes :func:`save_state_dict` writes: a deterministic function of the tensors (names, dtypes, values)."""
    import torch

    buf = io.BytesIO()
    torch.save({k: v.detach().cpu().contiguous() for k, v in state.items()}, buf)
    return buf.getvalue()


def save_state_dict(state: dict[str, Any], path: str | os.PathLike, *, force: bool = True) -> Path:
    """Write a state dict atomically and reproducibly (see the module docstring).

    Raises
    ------
    FileExistsError
        If ``path`` exists and ``force`` is False.
    """
    data = state_dict_bytes(state)
    return atomic_write(path, lambda tmp: Path(tmp).write_bytes(data), force=force)


def load_state_dict(path: str | os.PathLike, *, source: str | None = None) -> dict[str, Any]:
    """Read a state dict with ``torch.load(weights_only=True)`` (tensors only, never code).

    Raises
    ------
    WeightsError
        Missing file, not a torch weights file (a TorchScript archive or a pickle with objects included), or not
        a mapping of names to tensors; the message names the file.
    """
    import torch

    p = Path(path)
    where = f"{source}: network file {p}" if source else str(p)
    try:
        found = p.is_file()
    except OSError as exc:  # a name too long for the file system, ...
        raise WeightsError(f"{where}: {exc.strerror or exc}") from None
    if not found:
        raise WeightsError(f"{where}: no such file (it belongs beside the reward JSON)")
    try:
        state = torch.load(p, weights_only=True, map_location="cpu")
    except Exception as exc:  # UnpicklingError, RuntimeError (not a zip), EOFError, ... : all mean "not weights"
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise WeightsError(f"{where}: not a torch weights file (state dict) that loads without code: {msg}") from None
    if not isinstance(state, dict) or not all(isinstance(k, str) and isinstance(v, torch.Tensor)
                                              for k, v in state.items()):
        raise WeightsError(f"{where}: expected a state dict (names -> tensors), got {type(state).__name__}")
    return state
