"""drive_irl: learn what drivers want -- their reward function -- from how they drive.

The public API in one place; see the README for a five-minute tour.
"""

from __future__ import annotations

from .errors import DriveIRLError
from .reward import FeatureSpec, Reward, RewardFormatError, load_reward
from .schema import TrajectoryError, read_table, validate, write_table
from .version import __version__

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
