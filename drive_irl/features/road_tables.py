"""Road networks given as plain tables (links, turns, nodes): reading, checking and cost features.

The format of the route-choice literature (Fosgerau, Frejinger & Karlstrom 2013 and the recursive-logit data
sets that followed) and of GIS exports: a link table, a link-incidence (turn) table and optionally node
coordinates. :func:`drive_irl.mdp.roads.road_network_from_tables` builds the :class:`~drive_irl.mdp.roads.RoadNetwork`
from what this module returns; the SUMO reader (:mod:`drive_irl.features.roads`) is the other front door to
the same builder.

Tables (CSV or Parquet files, or DataFrames):

* links: ``id`` (read as text), optional ``from_node``, ``to_node``, ``length`` [m], ``speed`` [m/s], and any
  further numeric columns -- each a per-link attribute paid when a route *enters* the link;
* turns: ``from``, ``to`` (link ids; only listed turns are allowed) and any numeric columns, each a per-turn
  attribute (a turn angle, a left-turn dummy). Without a turn table every pair of links meeting at a node
  (``to_node`` of one = ``from_node`` of the other) is a turn;
* nodes: ``id`` and ``x``, ``y`` [m] or ``lon``, ``lat`` [deg], for link lengths and geometry.

A column header may carry its unit in brackets, ``travel_time[min]``: the feature is then named ``travel_time``
with unit ``min``. Without brackets ``length`` is in m, ``speed`` in m/s and ``travel_time`` in s. Cost
features must be finite and non-negative (route costs are ``features @ w`` with ``w >= 0``); ``speed`` is a rate,
not something a route adds up, so it is a feature only when asked for by name. Every network also offers
``link_constant`` [count] (1 per link entered, the recursive logit's link constant), a default feature: it
keeps the costs of cycles of very short links away from zero, where MaxEnt's path sums diverge.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.features.roads import CostFeatures
from drive_irl.lazy import lazy_module
from drive_irl.specs import FeatureSpec

pd = lazy_module("pandas")

__all__ = [
    "DEFAULT_UNITS",
    "LINK_SIZE_SPEC",
    "NetworkTableError",
    "RoadTables",
    "read_road_table",
    "road_tables",
    "split_unit",
    "table_feature_spec",
]

#: Units of the standard columns when the header gives none.
DEFAULT_UNITS = {"length": "m", "speed": "m/s", "travel_time": "s", "free_flow_time": "s"}

#: Link columns that are never cost features: identifiers and node references.
_NOT_FEATURES = {"id", "from_node", "to_node", "from", "to"}

#: Seconds per unit of a time header, to derive the fastest-path baseline from ``travel_time``.
_TIME_UNITS = {"s": 1.0, "sec": 1.0, "min": 60.0, "h": 3600.0}
_LENGTH_UNITS = {"m": 1.0, "km": 1000.0, "mi": 1609.344, "ft": 0.3048}
_SPEED_UNITS = {"m/s": 1.0, "km/h": 1 / 3.6, "kmh": 1 / 3.6, "mph": 0.44704}


class NetworkTableError(DriveIRLError):
    """A link, turn or node table is unreadable or inconsistent; the message names the table, row and column."""


#: The link-size cost feature (Fosgerau et al. 2013) of ``fit_routes(..., link_size=True)``: per destination.
LINK_SIZE_SPEC = FeatureSpec("link_size", "entries per trip",
                             "expected entries of the link by a trip to the same destination under the base logit",
                             "link-size attribute (Fosgerau et al. 2013): overlap of the paths to the destination")


def table_feature_spec(name: str, unit: str, table: str, header: str) -> FeatureSpec:
    """The :class:`FeatureSpec` of a table column (the same one the reward loader checks a file against)."""
    return FeatureSpec(name, unit, f"column {header!r} of the {table} table, as given",
                       f"{'per link entered' if table == 'links' else 'per turn'}: {header}")


def split_unit(header: str) -> tuple[str, str]:
    """``"travel_time[min]"`` -> ``("travel_time", "min")``; ``"length"`` -> ``("length", "m")``."""
    m = re.fullmatch(r"\s*(.*?)\s*\[\s*(.*?)\s*\]\s*", str(header))
    if m:
        return m.group(1), m.group(2)
    name = str(header).strip()
    return name, DEFAULT_UNITS.get(name, "")


def read_road_table(table: str | os.PathLike | pd.DataFrame, *, what: str) -> tuple[pd.DataFrame, str]:
    """Read a CSV or Parquet table (or take a DataFrame); returns ``(frame, source name)``.

    Id-like columns (``id``, ``from``, ``to``, ``from_node``, ``to_node``) are read as text, so that ``007``
    stays ``007``.

    Raises
    ------
    NetworkTableError
        If the file is missing, not CSV/Parquet, or does not parse.
    """
    if isinstance(table, pd.DataFrame):
        return table.copy(), f"{what} table"
    path = Path(table)
    if not path.is_file():
        raise NetworkTableError(f"{path}: no such {what} file")
    ids = {c: str for c in _NOT_FEATURES}
    try:
        if path.suffix.lower() in (".parquet", ".pq"):
            df = pd.read_parquet(path)
            for c in _NOT_FEATURES & set(df.columns):
                df[c] = df[c].astype(str)
        elif path.suffix.lower() in (".csv", ".txt", ".gz"):
            df = pd.read_csv(path, dtype=ids, skipinitialspace=True)
        else:
            raise NetworkTableError(f"{path}: {what} table must be .csv or .parquet")
    except NetworkTableError:
        raise
    except Exception as exc:  # pandas / pyarrow parse errors
        raise NetworkTableError(f"{path}: cannot read the {what} table: {exc}") from None
    return df, str(path)


def _row(source: str, i: int) -> str:
    """How to point at data row ``i`` (0-based): the file line for a CSV, the row number otherwise."""
    return f"line {i + 2}" if source.lower().endswith((".csv", ".txt", ".gz")) else f"row {i}"


@dataclass
class RoadTables:
    """Checked network tables and the cost features chosen from them.

    Attributes
    ----------
    link_ids : list of str, length S
    turn_from, turn_to : list of str, length T
        Link ids of each turn (table order).
    features : CostFeatures
        Per-link (entered) and per-turn cost features.
    sources : list of dict
        Per feature: ``name``, ``table`` (``links`` / ``turns``), ``column`` (the header as written), ``unit``.
    length : numpy.ndarray, shape (S,)
        Link length [m] (the ``length`` column, else the nodes' distance, else 1 per link: counts links).
    free_flow_time : numpy.ndarray, shape (S,)
        Fastest-path baseline [s]: ``travel_time``, else length / speed, else length.
    geometry : numpy.ndarray or None, shape (S, 2, 2)
        Start and end point of each link [m] when nodes with coordinates are given.
    meta : dict
        The table sources and what was derived.
    """

    link_ids: list[str]
    turn_from: list[str]
    turn_to: list[str]
    features: CostFeatures
    sources: list[dict[str, Any]]
    length: np.ndarray
    free_flow_time: np.ndarray
    geometry: np.ndarray | None
    meta: dict[str, Any]


def _numeric(df: pd.DataFrame, col: str, source: str, what: str) -> np.ndarray:
    v = pd.to_numeric(df[col], errors="coerce").to_numpy(float)
    bad = ~np.isfinite(v) | (v < 0)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise NetworkTableError(f"{source}: {_row(source, i)}: {what} column {col!r} is {_show(df[col].iloc[i])}; "
                                "cost attributes must be finite numbers >= 0")
    return v


def _show(v: Any) -> str:
    """A cell as the user wrote it (``-1.0``, ``'abc'``), not numpy's repr."""
    return repr(v.item()) if isinstance(v, np.generic) else repr(v)


def _is_numeric(s: pd.Series) -> bool:
    return pd.api.types.is_numeric_dtype(s) or pd.api.types.is_bool_dtype(s)


def _derive_turns(links: pd.DataFrame, source: str) -> pd.DataFrame:
    if not {"from_node", "to_node"} <= set(links.columns):
        raise NetworkTableError(f"{source}: without a turn table the links need 'from_node' and 'to_node'")
    by_from = links.groupby("from_node", sort=False).indices
    ids = links["id"].to_numpy()
    src, dst = [], []
    for i, node in enumerate(links["to_node"].to_numpy()):
        nxt = by_from.get(node)
        if nxt is not None:
            src.append(np.full(len(nxt), i))
            dst.append(nxt)
    s = np.concatenate(src) if src else np.zeros(0, int)
    d = np.concatenate(dst) if dst else np.zeros(0, int)
    fn, tn = links["from_node"].to_numpy(), links["to_node"].to_numpy()
    uturn = (tn[d] == fn[s]) & (fn[d] == tn[s])
    return pd.DataFrame({"from": ids[s], "to": ids[d], "uturn": uturn.astype(float)})


def _node_xy(nodes: pd.DataFrame, source: str) -> tuple[dict[str, np.ndarray], str]:
    if "id" not in nodes.columns:
        raise NetworkTableError(f"{source}: missing column 'id'")
    ids = nodes["id"].astype(str)
    dup = ids.duplicated()
    if dup.any():
        i = int(np.flatnonzero(dup.to_numpy())[0])
        raise NetworkTableError(f"{source}: {_row(source, i)}: duplicate node id {ids.iloc[i]!r}")
    if {"x", "y"} <= set(nodes.columns):
        cols, kind = ["x", "y"], "xy"
    elif {"lon", "lat"} <= set(nodes.columns):
        cols, kind = ["lon", "lat"], "lonlat"
    else:
        raise NetworkTableError(f"{source}: nodes need columns 'x', 'y' [m] or 'lon', 'lat' [deg]")
    xy = np.column_stack([pd.to_numeric(nodes[c], errors="coerce").to_numpy(float) for c in cols])
    bad = ~np.isfinite(xy).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise NetworkTableError(f"{source}: {_row(source, i)}: node coordinates {cols} are not finite numbers")
    if kind == "lonlat":  # local equirectangular projection [m] about the mean latitude: links are short
        lat0 = np.deg2rad(xy[:, 1].mean())
        xy = np.column_stack([np.deg2rad(xy[:, 0]) * 6371008.8 * np.cos(lat0), np.deg2rad(xy[:, 1]) * 6371008.8])
    return dict(zip(ids, xy)), kind


def road_tables(
    links: str | os.PathLike | pd.DataFrame,
    turns: str | os.PathLike | pd.DataFrame | None = None,
    nodes: str | os.PathLike | pd.DataFrame | None = None,
    *,
    features: list[str] | None = None,
) -> RoadTables:
    """Read and check link / turn / node tables and choose the cost features.

    Parameters
    ----------
    links, turns, nodes : path or DataFrame
        See the module docstring; ``turns`` None derives them from the links' nodes.
    features : list of str, optional
        Cost features by name (header without its unit, or the header as written); default every numeric
        link and turn column except ``speed``. A name in both tables is an error (rename one).

    Raises
    ------
    NetworkTableError
        Missing columns, duplicate link ids or turns, a turn naming an unknown link, a feature column that is
        not numeric, negative or not finite (table, row and column named), an unknown feature name.
    """
    L, lsrc = read_road_table(links, what="links")
    if "id" not in L.columns:
        raise NetworkTableError(f"{lsrc}: missing column 'id' (the link id)")
    L["id"] = L["id"].astype(str)
    dup = L["id"].duplicated()
    if dup.any():
        i = int(np.flatnonzero(dup.to_numpy())[0])
        first = int(np.flatnonzero((L["id"] == L["id"].iloc[i]).to_numpy())[0])
        raise NetworkTableError(f"{lsrc}: {_row(lsrc, i)}: duplicate link id {L['id'].iloc[i]!r} "
                                f"(first at {_row(lsrc, first)})")
    if len(L) == 0:
        raise NetworkTableError(f"{lsrc}: no links")
    for c in ("from_node", "to_node"):
        if c in L.columns:
            L[c] = L[c].astype(str)
    if turns is None:
        Tt, tsrc = _derive_turns(L, lsrc), "turns derived from the links' nodes"
    else:
        Tt, tsrc = read_road_table(turns, what="turns")
    for c in ("from", "to"):
        if c not in Tt.columns:
            raise NetworkTableError(f"{tsrc}: missing column {c!r} (link ids of the turn)")
        Tt[c] = Tt[c].astype(str)
    known = pd.Index(L["id"])
    for c in ("from", "to"):
        pos = known.get_indexer(Tt[c])
        if (pos < 0).any():
            i = int(np.flatnonzero(pos < 0)[0])
            raise NetworkTableError(f"{tsrc}: {_row(tsrc, i)}: turn {Tt['from'].iloc[i]!r} -> {Tt['to'].iloc[i]!r}: "
                                    f"link {Tt[c].iloc[i]!r} (column {c!r}) is not in {lsrc}")
    dupt = Tt.duplicated(["from", "to"])
    if dupt.any():
        i = int(np.flatnonzero(dupt.to_numpy())[0])
        raise NetworkTableError(f"{tsrc}: {_row(tsrc, i)}: turn {Tt['from'].iloc[i]!r} -> {Tt['to'].iloc[i]!r} is listed twice")

    # candidate feature columns: (name, unit, table, header)
    cand: dict[str, list[tuple[str, str, str]]] = {}
    numeric_default: list[str] = []
    for table, df in (("links", L), ("turns", Tt)):
        for h in df.columns:
            name, unit = split_unit(h)
            if name in _NOT_FEATURES:
                continue
            cand.setdefault(name, []).append((unit, table, str(h)))
            if _is_numeric(df[h]) and not (table == "links" and name == "speed") and name not in numeric_default:
                numeric_default.append(name)
    # the link constant of the recursive-logit literature (Fosgerau et al. 2013): 1 per link entered. Without it
    # a network of short links has near-zero route costs around its cycles and MaxEnt's path sums diverge.
    if "link_constant" not in cand:
        L["link_constant[count]"] = 1.0
        cand["link_constant"] = [("count", "links", "link_constant[count]")]
        numeric_default.append("link_constant")
    if features is None:
        chosen = numeric_default
    else:
        chosen = [f.strip() for f in features if f.strip()]
        lookup = {split_unit(f)[0]: f for f in chosen}
        unknown = [f for f in lookup if f not in cand]
        if unknown:
            raise NetworkTableError(f"features: {unknown} are not columns of the link or turn table "
                                    f"(numeric columns: {numeric_default})")
        chosen = list(lookup)
    if not chosen:
        raise NetworkTableError(f"{lsrc}: no numeric cost column in the link or turn table (e.g. 'length', "
                                "'travel_time[s]')")
    especs, ecols, tspecs, tcols, sources = [], [], [], [], []
    for name in chosen:
        if len(cand[name]) > 1:
            raise NetworkTableError(f"feature {name!r} is a column of several tables "
                                    f"({', '.join(f'{t}: {h!r}' for _, t, h in cand[name])}); rename one")
        unit, table, header = cand[name][0]
        df, src = (L, lsrc) if table == "links" else (Tt, tsrc)
        if not _is_numeric(df[header]) and pd.to_numeric(df[header], errors="coerce").isna().any():
            raise NetworkTableError(f"{src}: column {header!r} is not numeric; it cannot be a cost feature")
        vals = _numeric(df, header, src, table[:-1])
        spec = table_feature_spec(name, unit, table, header)
        (especs if table == "links" else tspecs).append(spec)
        (ecols if table == "links" else tcols).append(vals)
        sources.append({"name": name, "table": table, "column": header, "unit": unit,
                        "file": src if table == "links" else tsrc})
    # keep the link features first (the builder's layout), in the order asked for within each table
    sources = [s for s in sources if s["table"] == "links"] + [s for s in sources if s["table"] == "turns"]
    S, T = len(L), len(Tt)
    cf = CostFeatures(np.column_stack(ecols) if ecols else np.zeros((S, 0)),
                      np.column_stack(tcols) if tcols else np.zeros((T, 0)), especs, tspecs)

    geometry = None
    derived: dict[str, str] = {}
    if nodes is not None:
        N, nsrc = read_road_table(nodes, what="nodes")
        if not {"from_node", "to_node"} <= set(L.columns):
            raise NetworkTableError(f"{lsrc}: with a node table the links need 'from_node' and 'to_node'")
        xy, _ = _node_xy(N, nsrc)
        for c in ("from_node", "to_node"):
            miss = ~L[c].isin(xy.keys())
            if miss.any():
                i = int(np.flatnonzero(miss.to_numpy())[0])
                raise NetworkTableError(f"{lsrc}: {_row(lsrc, i)}: {c} {L[c].iloc[i]!r} is not in {nsrc}")
        a = np.array([xy[n] for n in L["from_node"]])
        b = np.array([xy[n] for n in L["to_node"]])
        geometry = np.stack([a, b], axis=1)
    length = _standard(L, lsrc, "length", _LENGTH_UNITS)
    if length is None:
        if geometry is not None:
            length = np.hypot(*(geometry[:, 1] - geometry[:, 0]).T)
            derived["length"] = "straight line between the link's nodes"
        else:
            length = np.ones(S)
            derived["length"] = "1 per link (no length column, no nodes): distances count links"
    fft = _standard(L, lsrc, "travel_time", _TIME_UNITS)
    if fft is None:
        speed = _standard(L, lsrc, "speed", _SPEED_UNITS, positive=True)
        if speed is not None:
            fft = length / speed
            derived["free_flow_time"] = "length / speed"
        else:
            fft = length.copy()
            derived["free_flow_time"] = "length (no travel_time or speed column): fastest = shortest"
    meta = {"links": lsrc, "turns": tsrc, "nodes": None if nodes is None else nsrc, "derived": derived}
    return RoadTables(L["id"].tolist(), Tt["from"].tolist(), Tt["to"].tolist(), cf, sources, length, fft,
                      geometry, meta)


def _standard(L: pd.DataFrame, src: str, name: str, units: dict[str, float], *, positive: bool = False) -> np.ndarray | None:
    """A standard link column (``length``, ``speed``, ``travel_time``) in SI units, or None when absent."""
    for h in L.columns:
        n, unit = split_unit(h)
        if n != name:
            continue
        if unit not in units:
            raise NetworkTableError(f"{src}: column {h!r}: unit {unit!r} not understood (expected one of {list(units)})")
        v = _numeric(L, h, src, "link")
        if positive and (v <= 0).any():
            i = int(np.flatnonzero(v <= 0)[0])
            raise NetworkTableError(f"{src}: {_row(src, i)}: link column {h!r} is {_show(L[h].iloc[i])}; expected > 0")
        return v * units[unit]
    return None
