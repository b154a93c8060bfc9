"""drive_irl: learn what drivers want -- their reward function -- from how they drive.

The public API in one place; see the README for a five-minute tour.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .errors import DriveIRLError
from .version import __version__

if TYPE_CHECKING:  # pragma: no cover
    from .reward import FeatureSpec, Reward, RewardFormatError, load_reward
    from .schema import TrajectoryError, read_table, validate, write_table

# Imported on first use (PEP 562): ``import drive_irl`` -- which every ``drive-irl`` command does -- then costs no
# pandas import, and a command that needs neither module (``--help``) starts in a fraction of the time.
_LAZY = {"FeatureSpec": "reward", "Reward": "reward", "RewardFormatError": "reward", "load_reward": "reward",
         "TrajectoryError": "schema", "read_table": "schema", "validate": "schema", "write_table": "schema"}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = [
    "__version__",
    "DriveIRLError",
    "FeatureSpec",
    "Reward",
    "RewardFormatError",
    "TrajectoryError",
    "load_reward",
    "read_table",
    "validate",
    "write_table",
]
