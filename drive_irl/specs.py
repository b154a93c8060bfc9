"""Shared data types below the features and the reward: what a feature *is* (name, unit, normalisation).

``FeatureSpec`` lives here, not in :mod:`drive_irl.reward`, so that :mod:`drive_irl.features` can describe its
features without importing the reward module that consumes them (data flows one way: features -> reward).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["FeatureSpec"]


@dataclass(frozen=True)
class FeatureSpec:
    """One named feature of a linear reward.

    Attributes
    ----------
    name : str
        Identifier, e.g. ``"speed"``.
    unit : str
        Unit of the raw quantity before normalisation, e.g. ``"m/s"``.
    normalisation : str
        How the raw quantity maps to the feature value, e.g. ``"(v - 15) / 20, clipped to [0, 1]"``.
    description : str
        How the feature is computed.
    """

    name: str
    unit: str = ""
    normalisation: str = ""
    description: str = ""
