"""Shared checks of numeric options and of output paths, used by the CLI and the public Python functions alike.

The convention every command and public function follows (new code too):

* **Numbers.** Check each numeric option / keyword *before* any work or output, with one of
  :func:`positive_int`, :func:`nonneg_int`, :func:`int_range`, :func:`finite_float`, :func:`positive_float`,
  :func:`optional` (``None`` allowed). ``name`` is what the user typed: ``"--l2"`` in the CLI, ``"l2"`` in Python.
  They return the value (cast to int / float) and raise :class:`OptionError`, e.g.
  ``"--l2: expected a finite number >= 0, got nan"``. NaN and infinity are never accepted by ``finite_float``.
* **Outputs.** Every command that writes files calls :func:`check_output` (a file) or :func:`check_output_dir`
  (a folder) for each output *before* computing anything, and has a ``--force`` flag: an existing output is
  refused unless ``--force`` is given. The files themselves are then written with
  :func:`drive_irl.schema.atomic_write` (temporary name in the same folder, renamed on success), so a failure
  leaves nothing behind.

The checks are written by hand rather than with argparse ``type=`` callables so that the same function, with the
same message, guards the Python API as well as the command line (argparse's errors also print a usage block; the
CLI's contract is one line ``drive-irl: error: ...`` and exit 2).
"""

from __future__ import annotations

import math
import numbers
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from drive_irl.errors import DriveIRLError

__all__ = [
    "OptionError",
    "OutputExistsError",
    "check_output",
    "check_output_dir",
    "finite_float",
    "int_range",
    "nonneg_int",
    "optional",
    "positive_float",
    "positive_int",
]

T = TypeVar("T")


class OptionError(DriveIRLError):
    """A numeric option or keyword argument is not finite, out of range or of the wrong type."""


class OutputExistsError(DriveIRLError, FileExistsError):
    """An output exists and ``--force`` (``force=True``) was not given."""


def _as_int(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if isinstance(value, float) and math.isfinite(value) and value == int(value):
            return int(value)
        raise OptionError(f"{name}: expected an integer, got {value!r}")
    return int(value)


def int_range(name: str, value: Any, *, min: int | None = None, max: int | None = None) -> int:
    """``value`` as an int in ``[min, max]`` (either bound optional).

    Raises
    ------
    OptionError
        ``"<name>: expected an integer >= 1, got 0"``.
    """
    v = _as_int(name, value)
    if (min is not None and v < min) or (max is not None and v > max):
        raise OptionError(f"{name}: expected an integer {_bounds(min, max)}, got {v}")
    return v


def positive_int(name: str, value: Any) -> int:
    """``value`` as an int >= 1 (counts: episodes, iterations, chunk sizes, workers)."""
    return int_range(name, value, min=1)


def nonneg_int(name: str, value: Any) -> int:
    """``value`` as an int >= 0 (optional counts: samples, seeds)."""
    return int_range(name, value, min=0)


def finite_float(name: str, value: Any, *, min: float | None = None, max: float | None = None,
                 min_open: bool = False, max_open: bool = False) -> float:
    """``value`` as a finite float in ``[min, max]`` (``min_open`` / ``max_open``: exclusive bound).

    Raises
    ------
    OptionError
        ``"--l2: expected a finite number >= 0, got nan"`` for NaN, infinity, a non-number or a value out of range.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise OptionError(f"{name}: expected a number, got {value!r}")
    v = float(value)
    lo = "> " if min_open else ">= "
    hi = "< " if max_open else "<= "
    ok = math.isfinite(v)
    if ok and min is not None:
        ok = v > min if min_open else v >= min
    if ok and max is not None:
        ok = v < max if max_open else v <= max
    if not ok:
        raise OptionError(f"{name}: expected a finite number {_bounds(min, max, lo, hi)}, got {v!r}".replace("  ", " "))
    return v


def positive_float(name: str, value: Any) -> float:
    """``value`` as a finite float > 0 (scales, noise levels, periods)."""
    return finite_float(name, value, min=0.0, min_open=True)


def optional(check: Callable[..., T], name: str, value: Any, **kw: Any) -> T | None:
    """``None`` passes unchanged; anything else goes through ``check(name, value, **kw)``."""
    return None if value is None else check(name, value, **kw)


def _bounds(min: Any, max: Any, lo: str = ">= ", hi: str = "<= ") -> str:
    if min is not None and max is not None:
        return f"in [{min}, {max}]" if (lo, hi) == (">= ", "<= ") else f"{lo}{min} and {hi}{max}"
    if min is not None:
        return f"{lo}{min}"
    if max is not None:
        return f"{hi}{max}"
    return ""


# ------------------------------------------------------------------------------------------------ outputs


def check_output(path: str | os.PathLike, *, force: bool, option: str = "--out") -> Path:
    """Refuse an output file that exists (unless ``force``) or that is a folder; return it as a Path.

    Call this for every output of a command before computing anything.

    Raises
    ------
    OutputExistsError
        ``"<path>: exists; pass --force to overwrite"``.
    OptionError
        The path is an existing folder, or its parent is an existing file.
    """
    p = Path(path)
    if p.is_dir():
        raise OptionError(f"{option} {p}: is a folder, expected a file name")
    parent = p.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if parent.exists() and not parent.is_dir():
        raise OptionError(f"{option} {p}: {parent} is a file, not a folder")
    if p.exists() and not force:
        raise OutputExistsError(f"{p}: exists; pass --force to overwrite")
    return p


def check_output_dir(path: str | os.PathLike, *, force: bool, option: str = "--out") -> Path:
    """Refuse an output folder that is a file, or that exists and is not empty (unless ``force``).

    Raises
    ------
    OutputExistsError
        ``"<path>: exists and is not empty; pass --force to overwrite its files"``.
    OptionError
        The path is an existing file.
    """
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise OptionError(f"{option} {p}: is a file, expected a folder")
    if p.is_dir() and any(p.iterdir()) and not force:
        raise OutputExistsError(f"{p}: exists and is not empty; pass --force to overwrite its files")
    return p
