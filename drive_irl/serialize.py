"""Turning library values (numpy arrays and scalars, paths, tuples) into plain JSON types."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["jsonable"]


def jsonable(o: Any) -> Any:
    """``o`` with numpy scalars/arrays, tuples and paths turned into JSON types (dict keys as str), recursively."""
    if isinstance(o, dict):
        return {str(k): jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return jsonable(o.tolist())
    if isinstance(o, (float, np.floating)):
        # JSON has no NaN / infinity (drive_irl's readers refuse them): an undefined number is written as null
        return float(o) if math.isfinite(o) else None
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.bool_,)):
        return bool(o)
    if isinstance(o, Path):
        return str(o)
    return o
