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

Bring your own table: :func:`complete` is the one place where missing columns are derived (``read_table`` calls
it), so a table needs only ``vehicle, t, speed, lane`` and either ``gap`` or positions ``x, y``:

============  =====================================================================================================
column        derivation when missing
============  =====================================================================================================
episode       0 (one recording); non-integer ids (strings) become codes 0, 1, ... in sorted order, the originals
              kept in the extra column ``episode_id``
x, y          x: the distance driven (speed integrated over t per vehicle), y: ``lane * 3.5`` m -- not a map position;
              only allowed with ``gap`` given
accel         the time derivative of ``speed`` per vehicle (central differences, ``numpy.gradient``) [m/s^2]
heading       ``atan2(dy/dt, dx/dt)`` of the positions per vehicle [rad]; missing when the positions are derived
lanes         per ``edge`` when the table has edges, else per episode: the largest lane index seen + 1
edge          missing
gap,          from the positions: the nearest vehicle ahead in the same lane at the same ``t`` (same episode), along
leader_speed  the episode's main direction of travel (:func:`road_frame`); gap = centre distance minus half of both
              lengths (column ``length`` [m] if present, else 4.5 m each), clipped at 0; NaN without a leader
crashed       False
action        from consecutive rows of each vehicle (:func:`infer_actions`, the rule of the SUMO source)
style         ``"recorded"``
============  =====================================================================================================

Speeds are checked for their unit: a 99th percentile above 50 m/s (180 km/h) warns (:class:`DriveIRLWarning`)
that the column is probably in km/h or ft/s. The derived column names are listed in the metadata (``derived``).

Metadata (for example the true weights of the experts that made the demonstrations) travels with the table in
``df.attrs["drive_irl"]`` and is stored in the Parquet schema metadata, or in a ``<file>.meta.json`` sidecar
for CSV.
"""

from __future__ import annotations

import json
import os
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError, DriveIRLWarning
from drive_irl.lazy import lazy_module

pd = lazy_module("pandas")

__all__ = [
    "ACTIONS",
    "COLUMNS",
    "TrajectoryError",
    "atomic_write",
    "complete",
    "empty_table",
    "infer_actions",
    "read_table",
    "road_frame",
    "validate",
    "write_table",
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
            # episode ids may be strings: complete() turns them into codes
            dtypes = {c.name: ("string" if c.dtype == "str" else c.dtype) for c in COLUMNS
                      if c.dtype not in ("bool",) and c.name != "episode"}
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
    df = complete(df, source=str(path))
    attrs.update(df.attrs)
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


# --------------------------------------------------------------------------------------------------- derivations

#: Columns a table must bring itself; with them, :func:`complete` derives the rest (``gap`` or ``x, y`` as well).
REQUIRED_INPUT: tuple[str, ...] = ("vehicle", "t", "speed", "lane")
NOMINAL_LENGTH = 4.5  # [m] vehicle length assumed for gaps when the table has no ``length`` column
NOMINAL_LANE_WIDTH = 3.5  # [m] lateral spacing of derived ``y`` values
SPEED_WARN = 50.0  # [m/s] 99th percentile above which a speed column looks like km/h or ft/s
ACCEL_THRESHOLD = 0.5  # [m/s^2] mean acceleration over a step above which it is FASTER (below minus: SLOWER)
DEFAULT_STYLE = "recorded"


def complete(df: pd.DataFrame, *, source: str = "table", accel_threshold: float = ACCEL_THRESHOLD) -> pd.DataFrame:
    """Derive the schema's missing columns of a user table (see the module docstring for each rule).

    A table with every column is returned with its values unchanged (only non-integer ``episode`` ids are
    turned into codes). Run :func:`coerce` and :func:`validate` afterwards (``read_table`` does).

    Parameters
    ----------
    df : pandas.DataFrame
        One row per vehicle per time step; at least ``vehicle, t [s], speed [m/s], lane`` and ``gap [m]`` or
        ``x, y [m]``.
    accel_threshold : float
        [m/s^2] threshold of :func:`infer_actions` when ``action`` is derived.

    Returns
    -------
    pandas.DataFrame
        A copy with every schema column present; ``df.attrs["drive_irl"]["derived"]`` lists the derived ones.

    Raises
    ------
    TrajectoryError
        If a required column is missing (the message says which are required and which derivable).

    Examples
    --------
    >>> import pandas as pd
    >>> t = complete(pd.DataFrame({"vehicle": [1, 1], "t": [0.0, 1.0], "speed": [20.0, 21.0], "lane": [0, 0],
    ...                            "gap": [30.0, 29.0]}))
    >>> t["action"].tolist(), t["lanes"].tolist()
    (['FASTER', <NA>], [1, 1])
    """
    missing = [c for c in REQUIRED_INPUT if c not in df.columns]
    has_pos = "x" in df.columns and "y" in df.columns
    if not has_pos and "gap" not in df.columns:
        missing.append("gap (or positions x, y)")
    if missing:
        raise TrajectoryError(
            f"{source}: missing column(s) {missing}; a table needs {list(REQUIRED_INPUT)} and 'gap' or 'x, y'; "
            f"derivable when missing: {[c.name for c in COLUMNS if c.name not in REQUIRED_INPUT]}")
    if all(c.name in df.columns for c in COLUMNS) and pd.api.types.is_integer_dtype(df["episode"].dtype):
        return df
    out = df.copy()
    out.attrs = dict(df.attrs)
    derived: list[str] = []
    if "episode" not in out.columns:
        out["episode"] = np.zeros(len(out), dtype=np.int64)
        derived.append("episode")
    else:
        ep = out["episode"]
        if not pd.api.types.is_integer_dtype(ep.dtype):
            num = pd.to_numeric(ep, errors="coerce")
            v = num.to_numpy(dtype=float, na_value=np.nan)
            if np.isfinite(v).all() and (v == np.round(v)).all():
                out["episode"] = num.astype(np.int64)
            else:
                if ep.isna().any():
                    row = int(np.flatnonzero(ep.isna().to_numpy())[0])
                    raise TrajectoryError(f"{source}: column 'episode' row {row}: missing value in a required field")
                codes, uniques = pd.factorize(ep.astype(str), sort=True)
                out["episode_id"] = ep.astype(pd.StringDtype())
                out["episode"] = codes.astype(np.int64)
                derived.append("episode (codes of the ids in episode_id)")
    for name in ("t", "speed"):
        try:
            out[name] = pd.to_numeric(out[name], errors="raise").astype(float)
        except (ValueError, TypeError) as exc:
            raise TrajectoryError(f"{source}: column '{name}' cannot be read as float64: {exc}") from None
    if out["vehicle"].isna().any():  # a missing id cannot be joined to its vehicle's other rows
        row = int(np.flatnonzero(out["vehicle"].isna().to_numpy())[0])
        raise TrajectoryError(f"{source}: column 'vehicle' row {row}: missing value in a required field")
    out["vehicle"] = out["vehicle"].astype(str).astype(pd.StringDtype())
    _check_speed_unit(out["speed"].to_numpy(float), source)
    key = out["episode"].astype(str) + "\x00" + out["vehicle"].astype(str)
    order = np.lexsort((out["t"].to_numpy(float), key.to_numpy()))
    k_s = key.to_numpy()[order]
    first = np.r_[True, k_s[1:] != k_s[:-1]][: len(k_s)]  # (an empty table has no first row)
    group = np.cumsum(first) - 1
    t_s = out["t"].to_numpy(float)[order]
    v_s = out["speed"].to_numpy(float)[order]

    def unsort(a: np.ndarray) -> np.ndarray:
        res = np.empty_like(a)
        res[order] = a
        return res

    if not has_pos:
        dt = np.where(first, 0.0, np.diff(t_s, prepend=t_s[:1]))
        vm = np.where(first, 0.0, 0.5 * (v_s + np.roll(v_s, 1)))
        step = dt * vm
        cum = np.cumsum(step)
        start = cum[np.flatnonzero(first)][group] - step[np.flatnonzero(first)][group]
        out["x"] = unsort(cum - start)
        out["y"] = pd.to_numeric(out["lane"], errors="coerce").astype(float).to_numpy() * NOMINAL_LANE_WIDTH
        derived += ["x", "y"]
    if "accel" not in out.columns:
        out["accel"] = unsort(_grouped_gradient(v_s, t_s, group))
        derived.append("accel")
    if "heading" not in out.columns:
        if has_pos:
            x_s = pd.to_numeric(out["x"], errors="coerce").to_numpy(float)[order]
            y_s = pd.to_numeric(out["y"], errors="coerce").to_numpy(float)[order]
            out["heading"] = unsort(np.arctan2(_grouped_gradient(y_s, t_s, group), _grouped_gradient(x_s, t_s, group)))
        else:
            out["heading"] = np.nan
        derived.append("heading")
    if "edge" not in out.columns:
        out["edge"] = pd.array([None] * len(out), dtype=pd.StringDtype())
        derived.append("edge")
    lane_f = pd.to_numeric(out["lane"], errors="coerce").astype(float)
    if "lanes" not in out.columns:
        by = out["edge"].astype(str) if out["edge"].notna().any() else out["episode"]
        out["lanes"] = (lane_f.groupby(by).transform("max") + 1).astype("Int64")
        derived.append("lanes")
    need = [c for c in ("gap", "leader_speed") if c not in out.columns]
    if need:
        if has_pos:
            gap, lspeed = _leaders(out)
        else:
            gap, lspeed = np.full(len(out), np.nan), np.full(len(out), np.nan)
        for c, v in (("gap", gap), ("leader_speed", lspeed)):
            if c in need:
                out[c] = v
                derived.append(c)
    if "crashed" not in out.columns:
        out["crashed"] = False
        derived.append("crashed")
    if "action" not in out.columns:
        out["action"] = infer_actions(out, accel_threshold=accel_threshold)
        derived.append("action")
    if "style" not in out.columns:
        out["style"] = DEFAULT_STYLE
        derived.append("style")
    if derived:
        set_meta(out, derived=get_meta(out).get("derived", []) + derived)
    return out


def _check_speed_unit(speed: np.ndarray, source: str) -> None:
    """Warn when speeds look like km/h or ft/s rather than m/s."""
    if not len(speed) or not np.isfinite(speed).any():
        return
    p99 = float(np.nanpercentile(speed, 99))
    if p99 > SPEED_WARN:
        warnings.warn(f"{source}: column 'speed' has a 99th percentile of {p99:.1f}, implausible for m/s "
                      f"(> {SPEED_WARN:g} m/s = {SPEED_WARN * 3.6:g} km/h): is it in km/h (divide by 3.6) or ft/s "
                      f"(multiply by 0.3048)?", DriveIRLWarning, stacklevel=3)


def _grouped_gradient(v: np.ndarray, t: np.ndarray, group: np.ndarray) -> np.ndarray:
    """d v / d t within each group of consecutive rows (sorted by group, then t): central differences inside,
    one-sided at the ends, NaN for one-row groups."""
    out = np.full(len(v), np.nan)
    if len(v) < 2:
        return out
    same = group[1:] == group[:-1]
    dt = t[1:] - t[:-1]
    with np.errstate(invalid="ignore", divide="ignore"):
        fwd = np.where(same, (v[1:] - v[:-1]) / np.where(dt > 0, dt, np.nan), np.nan)  # slope row i -> i+1
    ahead = np.r_[fwd, np.nan]
    behind = np.r_[np.nan, fwd]
    both = ~np.isnan(ahead) & ~np.isnan(behind)
    out = np.where(both, 0.5 * (ahead + behind), np.where(np.isnan(ahead), behind, ahead))
    return out


def road_frame(df: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Longitudinal and lateral coordinates [m] of every row in its episode's road frame.

    The frame's axis is the episode's main direction of travel: the median heading of the vehicles' displacements
    per step, measured from their summed direction (on a straight road, the road). A median, not the summed
    displacement itself, because a minority driving at an angle -- an on-ramp's vehicles -- tilts a sum: on the
    shipped SUMO motorway (a straight road along x and a ramp joining at 17 degrees) the sum tilted the axis by
    0.3 degrees, 11 m across over the 3.4 km, and the candidates' lateral positions drifted through the lanes
    with it. ``s`` is the position along the axis, ``d`` across it (to the left); origin at the mean position.
    Curved roads are not straightened.

    Returns
    -------
    (s, d) : two arrays of shape (rows,)
    """
    x = df["x"].to_numpy(float)
    y = df["y"].to_numpy(float)
    s = np.full(len(df), np.nan)
    d = np.full(len(df), np.nan)
    ep = df["episode"].to_numpy()
    veh = df["vehicle"].astype(str).to_numpy()
    t = df["t"].to_numpy(float)
    for e in pd.unique(ep):
        m = np.flatnonzero(ep == e)
        P = np.column_stack([x[m], y[m]])
        c = P.mean(axis=0)
        # the mean displacement per step of the vehicles: the direction of travel (not the positions' spread,
        # which a short stretch with several lanes tilts)
        o = np.lexsort((t[m], veh[m]))
        same = veh[m][o][1:] == veh[m][o][:-1]
        steps = np.diff(P[o], axis=0)[same]
        u = steps.sum(axis=0) if len(steps) else np.zeros(2)
        if np.hypot(*u) < 1e-9:
            u = np.array([1.0, 0.0])
        u = u / np.hypot(*u)
        moving = steps[np.hypot(steps[:, 0], steps[:, 1]) > 1e-6]
        if len(moving):
            # angles of the steps relative to u lie in (-pi, pi] without wrap-around for a one-way road
            ang = float(np.median(np.arctan2(moving @ np.array([-u[1], u[0]]), moving @ u)))
            u = np.array([u[0] * np.cos(ang) - u[1] * np.sin(ang), u[0] * np.sin(ang) + u[1] * np.cos(ang)])
        proj = (P - c) @ u
        s[m] = proj
        d[m] = (P - c) @ np.array([-u[1], u[0]])
    return s, d


def _leaders(df: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Gap [m] to and speed [m/s] of the leader of every row: the nearest vehicle ahead in the same lane at the
    same time step (times matched to the millisecond) of the same episode."""
    s, _ = road_frame(df)
    n = len(df)
    length = (pd.to_numeric(df["length"], errors="coerce").to_numpy(float) if "length" in df.columns
              else np.full(n, NOMINAL_LENGTH))
    length = np.where(np.isnan(length), NOMINAL_LENGTH, length)
    lane = pd.to_numeric(df["lane"], errors="coerce").to_numpy(float)
    tk = np.round(df["t"].to_numpy(float) * 1000).astype(np.int64)
    ep = df["episode"].to_numpy()
    order = np.lexsort((s, np.nan_to_num(lane, nan=-1), tk, ep))
    same = ((ep[order][1:] == ep[order][:-1]) & (tk[order][1:] == tk[order][:-1])
            & (lane[order][1:] == lane[order][:-1]))
    gap_s = np.full(n, np.nan)
    ls_s = np.full(n, np.nan)
    so, lo, vo = s[order], length[order], df["speed"].to_numpy(float)[order]
    g = so[1:] - so[:-1] - 0.5 * (lo[1:] + lo[:-1])
    gap_s[:-1] = np.where(same, np.maximum(g, 0.0), np.nan)
    ls_s[:-1] = np.where(same, vo[1:], np.nan)
    gap = np.empty(n)
    lsp = np.empty(n)
    gap[order] = gap_s
    lsp[order] = ls_s
    return gap, lsp


def infer_actions(df: pd.DataFrame, *, accel_threshold: float = ACCEL_THRESHOLD) -> pd.Series:
    """The meta-action of each row from the vehicle's next row (the rule of :func:`drive_irl.sources.sumo.infer_actions`).

    For consecutive rows of one vehicle (same ``episode`` and ``vehicle``, in ``t`` order): on the same edge (or
    without edges) a lane index up is ``LANE_LEFT``, down ``LANE_RIGHT`` (lane 0 = rightmost); otherwise the mean
    acceleration over the step ``(speed[t+1] - speed[t]) / (t[t+1] - t[t])`` above ``+accel_threshold`` [m/s^2] is
    ``FASTER``, below ``-accel_threshold`` ``SLOWER``, else ``IDLE``. The last row of a vehicle gets NA.

    Returns
    -------
    pandas.Series
        string dtype, aligned with ``df.index``.
    """
    ep = df["episode"].astype(str).to_numpy()
    veh = df["vehicle"].astype(str).to_numpy()
    t = df["t"].to_numpy(dtype=float)
    order = np.lexsort((t, veh, ep))
    t = t[order]
    v = df["speed"].to_numpy(dtype=float)[order]
    lane = pd.to_numeric(df["lane"], errors="coerce").to_numpy(dtype=float, na_value=np.nan)[order]
    # missing edges compare equal ("" == ""): pandas 3 keeps NA through astype(str), and NaN != NaN
    edge = (df["edge"].astype(object).where(df["edge"].notna(), "").astype(str).to_numpy()[order]
            if "edge" in df.columns else np.full(len(df), ""))
    n = len(df)
    codes = np.full(n, -1, dtype=np.int64)
    if n > 1:
        has_next = (ep[order][1:] == ep[order][:-1]) & (veh[order][1:] == veh[order][:-1])
        dt = np.where(has_next, t[1:] - t[:-1], 1.0)
        acc = (v[1:] - v[:-1]) / np.where(dt > 0, dt, 1.0)
        dl = lane[1:] - lane[:-1]
        same_edge = edge[1:] == edge[:-1]
        A = {a: i for i, a in enumerate(ACTIONS)}
        c = np.where(acc > accel_threshold, A["FASTER"], np.where(acc < -accel_threshold, A["SLOWER"], A["IDLE"]))
        c = np.where(same_edge & (dl > 0), A["LANE_LEFT"], c)
        c = np.where(same_edge & (dl < 0), A["LANE_RIGHT"], c)
        codes[:-1] = np.where(has_next, c, -1)
    res = np.full(n, -1, dtype=np.int64)
    res[order] = codes
    names = pd.array(list(ACTIONS) + [None], dtype="string")
    return pd.Series(names.take(np.where(res < 0, len(ACTIONS), res)), index=df.index, name="action")
