"""``drive-irl collect ngsim | highd | commonroad``: recorded real traffic into the trajectory table.

Thin wrappers over :mod:`drive_irl.sources.ngsim`, :mod:`drive_irl.sources.highd` and
:mod:`drive_irl.sources.commonroad`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

__all__ = ["register"]


def _check(a: argparse.Namespace) -> Path:
    from drive_irl.errors import DriveIRLError

    out = Path(a.out)
    if out.suffix not in (".parquet", ".csv"):
        raise DriveIRLError(f"{out}: output must end in .parquet or .csv")
    if a.period <= 0:
        raise DriveIRLError(f"--period must be > 0 s, got {a.period}")
    if a.smooth < 0:
        raise DriveIRLError(f"--smooth must be >= 0 s, got {a.smooth}")
    if out.exists() and not a.force:
        raise FileExistsError(f"{out}: exists; pass --force to overwrite")
    return out


def _write(df, out: Path) -> int:
    from drive_irl.schema import write_table

    write_table(df, out)
    lanes = ", ".join(f"{k}: {v}" for k, v in df["lane"].value_counts().sort_index().items())
    print(f"wrote {out}: {len(df)} rows, {df.groupby(['episode', 'vehicle']).ngroups} vehicles, lanes (0 = rightmost) "
          f"{{{lanes}}}, {df['action'].notna().sum()} decisions")
    return 0


def _ngsim(a: argparse.Namespace) -> int:
    from drive_irl.sources.ngsim import read_ngsim

    out = _check(a)
    return _write(read_ngsim(a.trajectories, period=a.period, smooth=a.smooth, episode=a.episode), out)


def _highd(a: argparse.Namespace) -> int:
    from drive_irl.sources.highd import read_highd

    out = _check(a)
    return _write(read_highd(a.tracks, period=a.period, smooth=a.smooth), out)


def _commonroad(a: argparse.Namespace) -> int:
    import pandas as pd

    from drive_irl.schema import coerce
    from drive_irl.sources.commonroad import read_commonroad

    out = _check(a)
    parts = [read_commonroad(f, period=a.period, smooth=a.smooth, episode=a.episode + i)
             for i, f in enumerate(a.scenario)]
    df = parts[0] if len(parts) == 1 else coerce(pd.concat(parts, ignore_index=True))
    if len(parts) > 1:
        df.attrs = {"drive_irl": {"source": [p.attrs["drive_irl"]["source"] for p in parts]}}
    return _write(df, out)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--period", type=float, default=1.0, metavar="S",
                   help="decision period to resample to [s] (default 1)")
    p.add_argument("--smooth", type=float, default=1.0, metavar="S",
                   help="Savitzky-Golay window for the speeds [s] (default 1; 0: none)")
    p.add_argument("--out", required=True, metavar="T.parquet", help="output table (.parquet or .csv)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output")


def register(reg) -> None:
    p = reg.collect.add_parser("ngsim", help="read NGSIM trajectories (CSV as downloaded: feet, 10 Hz)",
                               description="NGSIM vehicle trajectories into a trajectory table: metres, lanes "
                                           "renumbered to 0 = rightmost, speeds smoothed, resampled.")
    p.add_argument("--trajectories", required=True, metavar="FILE.csv", help="NGSIM trajectory CSV")
    p.add_argument("--episode", type=int, default=0, help="value of the episode column (default 0)")
    _common(p)
    p.set_defaults(func=_ngsim)

    p = reg.collect.add_parser("highd", help="read a highD recording (XX_tracks.csv with its meta files beside it)",
                               description="highD tracks into a trajectory table: both driving directions (episode "
                                           "= 10 * recording + direction), lanes from the lane markings.")
    p.add_argument("--tracks", required=True, metavar="XX_tracks.csv", help="highD tracks file")
    _common(p)
    p.set_defaults(func=_highd)

    p = reg.collect.add_parser("commonroad", help="read CommonRoad scenario(s) (XML: lanelets and dynamic obstacles)",
                               description="CommonRoad dynamic obstacles into a trajectory table: lane index from "
                                           "the nearest lanelet (0 = rightmost); one episode per scenario.")
    p.add_argument("--scenario", required=True, nargs="+", metavar="FILE.xml", help="CommonRoad XML file(s)")
    p.add_argument("--episode", type=int, default=0, help="episode of the first scenario (default 0)")
    _common(p)
    p.set_defaults(func=_commonroad)
