"""The base of drive_irl's own exceptions: the CLI turns any of them into one clear line and a non-zero exit."""

from __future__ import annotations


class DriveIRLError(ValueError):
    """Base class of every error drive_irl raises about bad input; the message names the file, field or row."""


class RewardFormatError(DriveIRLError):
    """A reward file is malformed, truncated, of an unknown (newer) version, or names unknown features."""


class DriveIRLWarning(UserWarning):
    """A suspicious but usable input (e.g. speeds that look like km/h): the data is used, the user is told."""
