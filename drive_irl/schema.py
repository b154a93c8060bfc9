"""The trajectory table: the one contract between sources and everything downstream.

One row per vehicle per time step. Every source (highway-env, SUMO, FCD files, traces) returns this table and
every consumer (features, MDPs, IRL, evaluation) reads it. ``validate`` checks it and raises a
:class:`TrajectoryError` naming the column, the row and the problem.

Columns (units in brackets; *nullable* columns may hold missing values where a source does not know):

============  ==========  =========  ==============================================================
column        dtype       nullable   meaning
============  ==========  =========  ==============================================================
episode       int64       no         episode (or simulation run) index
vehicle       str         no         vehicle id, unique within an episode
t             float64     no         time since the episode start [s]; strictly increasing per vehicle
x, y          float64     no         position [m] in the simulator's frame
speed         float64     no         speed [m/s], >= 0
accel         float64     yes        longitudinal acceleration [m/s^2]
heading       float64     yes        heading [rad]
lane          Int64       yes        lane index, 0 = rightmost lane (SUMO's convention)
lanes         Int64       yes        number of lanes of the road at this row; ``0 <= lane < lanes``
edge          str         yes        road edge id (SUMO); missing for highway-env
gap           float64     yes        bumper-to-bumper gap to the leader in the same lane [m]; NaN: none
leader_speed  float64     yes        speed of that leader [m/s]; NaN: none
crashed       bool        no         the vehicle is in a collision at this step
action        str         yes        meta-action taken at this step: one of :data:`ACTIONS`
style         str         no         driver style (highway-env expert name or SUMO vType id)
============  ==========  =========  ==============================================================

Optional columns (cast and checked when present; tables without them are valid):

================  ========  ==================================================================================
left_lead_gap     float64   gap to the leader in the lane to the left [m]; NaN: no such lane or none in range
left_follow_gap   float64   gap to the follower in the lane to the left [m]
right_lead_gap    float64   gap to the leader in the lane to the right [m]
right_follow_gap  float64   gap to the follower in the lane to the right [m]
================  ========  ==================================================================================

Metadata (for example the true weights of the experts that made the demonstrations) travels with the table in
``df.attrs["drive_irl"]`` and is stored in the Parquet schema metadata, or in a ``<file>.meta.json`` sidecar
for CSV.
"""

from __future__ import annotations

from drive_irl.errors import DriveIRLError

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

__all__ = [
    "ACTIONS",
    "COLUMNS",
    "TrajectoryError",
    "empty_table",
    "validate",
    "read_table",
    "write_table",
    "atomic_write",
]

#: The five meta-actions of highway-env's ``DiscreteMetaAction``, in its index order.
ACTIONS: tuple[str, ...] = ("LANE_LEFT", "IDLE", "LANE_RIGHT", "FASTER", "SLOWER")


@dataclass(frozen=True)
class Column:
    name: str
    dtype: str  # pandas dtype name
    nullable: bool
    unit: str
    doc: str


COLUMNS: tuple[Column, ...] = (
    Column("episode", "int64", False, "", "episode index"),
    Column("vehicle", "str", False, "", "vehicle id"),
    Column("t", "float64", False, "s", "time since episode start"),
    Column("x", "float64", False, "m", "position x"),
    Column("y", "float64", False, "m", "position y"),
    Column("speed", "float64", False, "m/s", "speed"),
    Column("accel", "float64", True, "m/s^2", "longitudinal acceleration"),
    Column("heading", "float64", True, "rad", "heading"),
    Column("lane", "Int64", True, "", "lane index, 0 = rightmost"),
    Column("lanes", "Int64", True, "", "number of lanes of the road"),
    Column("edge", "str", True, "", "road edge id"),
    Column("gap", "float64", True, "m", "gap to the leader in the same lane"),
    Column("leader_speed", "float64", True, "m/s", "speed of the leader"),
    Column("crashed", "bool", False, "", "in a collision at this step"),
    Column("action", "str", True, "", "meta-action taken"),
    Column("style", "str", False, "", "driver style / vType"),
)
#: Optional columns: cast and checked when present, never required. The side-lane gaps let the driving MDP see
#: whether a lane change is possible (:class:`drive_irl.mdp.driving.Discretisation` ``side_lanes``).
SIDE_COLUMNS: tuple[Column, ...] = (
    Column("left_lead_gap", "float64", True, "m", "gap to the leader in the lane to the left; NaN: none or no lane"),
    Column("left_follow_gap", "float64", True, "m", "gap to the follower in the lane to the left; NaN: none or no lane"),
    Column("right_lead_gap", "float64", True, "m", "gap to the leader in the lane to the right; NaN: none or no lane"),
    Column("right_follow_gap", "float64", True, "m", "gap to the follower in the lane to the right; NaN: none or no lane"),
)
OPTIONAL_COLUMNS: tuple[Column, ...] = SIDE_COLUMNS
_BY_NAME = {c.name: c for c in COLUMNS}
_OPTIONAL = {c.name: c for c in OPTIONAL_COLUMNS}
META_KEY = "drive_irl"


class TrajectoryError(DriveIRLError):
    """A trajectory table (or file) does not follow the schema.

    The message names the file (when known), the column, the row and what was expected.
    """


def empty_table() -> pd.DataFrame:
    """Return an empty trajectory table with the schema's columns and dtypes."""
    return pd.DataFrame({c.name: pd.Series([], dtype=_pandas_dtype(c)) for c in COLUMNS})


def _pandas_dtype(c: Column) -> Any:
    if c.dtype == "str":
        return pd.StringDtype()
    return c.dtype


def coerce(df: pd.DataFrame, *, source: str = "table") -> pd.DataFrame:
    """Return ``df`` with the schema's columns in order and dtypes cast; extra columns are kept after them.

    Raises
    ------
    TrajectoryError
        If a column is missing or cannot be cast to its dtype.
    """
    missing = [c.name for c in COLUMNS if c.name not in df.columns]
    if missing:
        raise TrajectoryError(f"{source}: missing column(s) {missing}; expected the columns {[c.name for c in COLUMNS]}")
    out = {}
    for c in COLUMNS:
        s = df[c.name]
        try:
            if c.dtype == "str":
                s = s.astype(pd.StringDtype())
            elif c.dtype == "bool":
                s = _bool_column(s, c.name, source)
            elif c.dtype == "Int64":
                s = pd.to_numeric(s, errors="raise").astype("Int64")
            else:
                s = pd.to_numeric(s, errors="raise").astype(c.dtype)
        except TrajectoryError:
            raise
        except (ValueError, TypeError, OverflowError) as exc:
            raise TrajectoryError(f"{source}: column '{c.name}' cannot be read as {c.dtype}: {exc}") from None
        out[c.name] = s
    for c in OPTIONAL_COLUMNS:
        if c.name in df.columns:
            try:
                out[c.name] = pd.to_numeric(df[c.name], errors="raise").astype(c.dtype)
            except (ValueError, TypeError, OverflowError) as exc:
                raise TrajectoryError(f"{source}: column '{c.name}' cannot be read as {c.dtype}: {exc}") from None
    extra = [k for k in df.columns if k not in _BY_NAME and k not in _OPTIONAL]
    res = pd.DataFrame(out, index=df.index)
    for k in extra:
        res[k] = df[k]
    res.attrs = dict(df.attrs)
    return res.reset_index(drop=True)


def _bool_column(s: pd.Series, name: str, source: str) -> pd.Series:
    """A bool column from bools, 0/1 numbers or the words true/false/yes/no/1/0 (any case).

    Decided by the values, not by ``dtype == object``: pandas 3 reads text as the ``str`` dtype, and
    ``astype(bool)`` would make every non-empty word -- ``"no"`` included -- True.
    """
    na = s.isna().to_numpy()
    if na.any():
        row = int(np.flatnonzero(na)[0])
        raise TrajectoryError(f"{source}: column '{name}' row {row}: missing value, expected true/false")
    if pd.api.types.is_bool_dtype(s.dtype):
        return s.astype(bool)
    if pd.api.types.is_numeric_dtype(s.dtype):
        v = s.to_numpy(dtype=float)
        bad = ~np.isin(v, (0.0, 1.0))
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            raise TrajectoryError(f"{source}: column '{name}' row {row}: {s.iloc[row]!r} is not a boolean, "
                                  "expected true/false, yes/no or 1/0")
        return pd.Series(v == 1.0, index=s.index, name=s.name)
    out = np.empty(len(s), dtype=bool)
    for i, v in enumerate(s.tolist()):
        try:
            out[i] = _parse_bool(v)
        except ValueError:
            raise TrajectoryError(f"{source}: column '{name}' row {i}: {v!r} is not a boolean, expected "
                                  "true/false, yes/no or 1/0") from None
    return pd.Series(out, index=s.index, name=s.name)


def _parse_bool(v: Any) -> bool:
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    s = str(v).strip().lower()
    if s in ("true", "1", "yes"):
        return True
    if s in ("false", "0", "no"):
        return False
    raise ValueError(f"not a boolean: {v!r}")


def validate(df: pd.DataFrame, *, source: str = "table") -> pd.DataFrame:
    """Check a trajectory table against the schema and return it (unchanged).

    Parameters
    ----------
    df : pandas.DataFrame
        The table.
    source : str
        What to call the table in error messages (a file name, typically).

    Returns
    -------
    pandas.DataFrame
        ``df`` itself, so that ``validate(coerce(df))`` chains.

    Raises
    ------
    TrajectoryError
        Naming the column, the first offending row (0-based position) and the problem: a missing column, a wrong
        dtype, a missing value in a required column, time not strictly increasing within a vehicle, a negative
        speed, a lane index outside ``[0, lanes)``, or an unknown action.

    Examples
    --------
    >>> from drive_irl.schema import empty_table, validate
    >>> validate(empty_table()).shape[0]
    0
    """
    for c in COLUMNS:
        if c.name not in df.columns:
            raise TrajectoryError(f"{source}: missing column '{c.name}' ({c.doc}, {c.dtype})")
        s = df[c.name]
        if not _dtype_ok(s, c):
            raise TrajectoryError(f"{source}: column '{c.name}' has dtype {s.dtype}, expected {c.dtype}")
        if not c.nullable:
            na = s.isna().to_numpy()
            if na.any():
                raise TrajectoryError(
                    f"{source}: column '{c.name}' row {int(np.flatnonzero(na)[0])}: missing value in a required field"
                )
    for name in ("t", "x", "y", "speed"):
        bad = ~np.isfinite(df[name].to_numpy(dtype=float))
        if bad.any():
            raise TrajectoryError(f"{source}: column '{name}' row {int(np.flatnonzero(bad)[0])}: not a finite number")
    # nullable numbers: missing (NaN) is allowed, infinity never; gaps and the leader's speed are >= 0
    for name, nonneg in (("accel", False), ("heading", False), ("gap", True), ("leader_speed", True)):
        v = df[name].to_numpy(dtype=float, na_value=np.nan)
        bad = np.isinf(v) | ((v < 0) if nonneg else np.zeros(len(v), dtype=bool))
        if bad.any():
            row = int(np.flatnonzero(bad)[0])
            want = "a finite number >= 0 or empty" if nonneg else "a finite number or empty"
            raise TrajectoryError(f"{source}: column '{name}' row {row}: {v[row]}, expected {want}")
    speed = df["speed"].to_numpy(dtype=float)
    if (speed < 0).any():
        row = int(np.flatnonzero(speed < 0)[0])
        raise TrajectoryError(f"{source}: column 'speed' row {row}: negative speed {speed[row]} m/s, expected >= 0")
    lane = df["lane"].to_numpy(dtype=float, na_value=np.nan)
    lanes = df["lanes"].to_numpy(dtype=float, na_value=np.nan)
    bad = (lane < 0) | ((lane >= lanes) & ~np.isnan(lanes))
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise TrajectoryError(
            f"{source}: column 'lane' row {row}: lane index {int(lane[row])} out of range, expected 0 <= lane < "
            f"{'?' if np.isnan(lanes[row]) else int(lanes[row])}"
        )
    for c in OPTIONAL_COLUMNS:
        if c.name in df.columns:
            if not _dtype_ok(df[c.name], c):
                raise TrajectoryError(f"{source}: column '{c.name}' has dtype {df[c.name].dtype}, expected {c.dtype}")
            g = df[c.name].to_numpy(dtype=float)
            bad = (g < 0) | np.isinf(g)
            if bad.any():
                row = int(np.flatnonzero(bad)[0])
                raise TrajectoryError(f"{source}: column '{c.name}' row {row}: gap {g[row]} m, expected >= 0 m or empty")
    act = df["action"]
    bad = act.notna().to_numpy() & ~act.isin(ACTIONS).to_numpy()
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise TrajectoryError(f"{source}: column 'action' row {row}: unknown action {act.iloc[row]!r}, expected one of {list(ACTIONS)}")
    if len(df):
        key = df["episode"].astype(str) + "\x00" + df["vehicle"].astype(str)
        t = df["t"].to_numpy(dtype=float)
        order = np.lexsort((np.arange(len(df)), key.to_numpy()))
        k_sorted = key.to_numpy()[order]
        t_sorted = t[order]
        same = k_sorted[1:] == k_sorted[:-1]
        bad = same & (t_sorted[1:] <= t_sorted[:-1])
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            row = int(order[i + 1])
            raise TrajectoryError(
                f"{source}: column 't' row {row}: time {t[row]} s is not after {t[order[i]]} s (row {int(order[i])}) "
                f"for episode {df['episode'].iloc[row]} vehicle {df['vehicle'].iloc[row]!r}; time must increase within a vehicle"
            )
    return df


def _dtype_ok(s: pd.Series, c: Column) -> bool:
    if c.dtype == "str":
        return pd.api.types.is_string_dtype(s.dtype) or (s.dtype == object and s.dropna().map(type).eq(str).all())
    if c.dtype == "bool":
        return pd.api.types.is_bool_dtype(s.dtype)
    if c.dtype == "Int64":
        return pd.api.types.is_integer_dtype(s.dtype) or (s.isna().all())
    if c.dtype == "int64":
        return pd.api.types.is_integer_dtype(s.dtype)
    return pd.api.types.is_float_dtype(s.dtype)


# --------------------------------------------------------------------------------------------------- files


def atomic_write(path: str | os.PathLike, write: Any, *, force: bool = True) -> Path:
    """Write a file atomically: ``write(tmp_path)`` then rename onto ``path``.

    A crash or an exception leaves no partial file behind. With ``force=False`` an existing file is not
    overwritten (:class:`FileExistsError`).
    """
    path = Path(path)
    if not force and path.exists():
        raise FileExistsError(f"{path}: exists; pass --force to overwrite")
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; outputs get the usual permissions
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_table(df: pd.DataFrame, path: str | os.PathLike, *, check: bool = True, force: bool = True) -> Path:
    """Write a trajectory table to ``.parquet`` or ``.csv`` (atomically), metadata included.

    ``force=False`` refuses to overwrite an existing file (:class:`FileExistsError`).

    Parquet keeps ``df.attrs`` in its schema metadata; CSV writes them to ``<path>.meta.json``. Floats are
    written with 17 significant digits so that a CSV round trip is lossless.
    """
    path = Path(path)
    if check:
        validate(df, source=str(path))
    meta = df.attrs.get(META_KEY)
    if path.suffix == ".parquet":
        def _w(tmp: str) -> None:
            out = df.copy()
            out.attrs = {META_KEY: meta} if meta is not None else {}
            out.to_parquet(tmp, index=False)
        return atomic_write(path, _w, force=force)
    if path.suffix == ".csv":
        side = Path(str(path) + ".meta.json")
        if not force and meta is not None and side.exists():  # both outputs checked before either is written
            raise FileExistsError(f"{side}: exists; pass --force to overwrite")
        atomic_write(path, lambda tmp: df.to_csv(tmp, index=False, float_format="%.17g"), force=force)
        if meta is not None:
            atomic_write(side, lambda tmp: Path(tmp).write_text(json.dumps(meta, indent=1)))
        return path
    raise TrajectoryError(f"{path}: unknown table format '{path.suffix}', expected .parquet or .csv")


def read_table(path: str | os.PathLike, *, check: bool = True) -> pd.DataFrame:
    """Read a trajectory table from ``.parquet`` or ``.csv`` and validate it.

    Raises
    ------
    TrajectoryError
        If the file is missing, unreadable, or fails :func:`validate` (the message names the file).
    """
    path = Path(path)
    if not path.exists():
        raise TrajectoryError(f"{path}: no such file")
    try:
        if path.suffix == ".parquet":
            df = pd.read_parquet(path)
        elif path.suffix == ".csv":
            dtypes = {c.name: ("string" if c.dtype == "str" else c.dtype) for c in COLUMNS if c.dtype not in ("bool",)}
            head = pd.read_csv(path, nrows=0)
            df = pd.read_csv(path, dtype={k: v for k, v in dtypes.items() if k in head.columns}, keep_default_na=True)
            side = Path(str(path) + ".meta.json")
            if side.exists():
                from drive_irl.safe_files import parse_json

                df.attrs[META_KEY] = parse_json(side.read_text(), source=str(side), error=TrajectoryError)
        else:
            raise TrajectoryError(f"{path}: unknown table format '{path.suffix}', expected .parquet or .csv")
    except TrajectoryError:
        raise
    except Exception as exc:  # pyarrow / pandas parse errors have many types
        raise TrajectoryError(f"{path}: cannot read table: {exc}") from None
    attrs = dict(df.attrs)
    df = coerce(df, source=str(path))
    df.attrs = attrs
    if check:
        validate(df, source=str(path))
    return df


def get_meta(df: pd.DataFrame) -> dict:
    """The drive_irl metadata carried by a table (``{}`` when none)."""
    return dict(df.attrs.get(META_KEY) or {})


def set_meta(df: pd.DataFrame, **items: Any) -> pd.DataFrame:
    """Merge ``items`` into the table's drive_irl metadata (JSON-serialisable values) and return ``df``."""
    meta = get_meta(df)
    meta.update(items)
    df.attrs[META_KEY] = meta
    return df
