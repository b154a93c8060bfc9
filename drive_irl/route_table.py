"""Route tables: one row per trip with its ordered road edges; read and write SUMO route files, CSV and Parquet.

A route table is a :class:`pandas.DataFrame` with these columns (all ``string`` dtype, missing values allowed
where noted):

=============  =========  ====================================================================================
column         nullable   meaning
=============  =========  ====================================================================================
id             no         trip / vehicle id (unique, except in the one-row-per-alternative form, see below)
edges          yes        the route: space-separated SUMO edge ids in driving order; missing for a bare trip
depart         yes        SUMO ``depart`` attribute exactly as given (seconds, or ``triggered``, ``now``, ...)
from           yes        origin edge of a trip (``<trip from=...>``); see :func:`endpoints` for routes
to             yes        destination edge of a trip
via            yes        space-separated intermediate edges of a trip
type           yes        SUMO vehicle type id
attributes     yes        every other attribute of the ``<vehicle>``/``<trip>`` element, as a JSON object
=============  =========  ====================================================================================

SUMO elements understood (``.rou.xml``, ``.rou.alt.xml``, ``.trips.xml``):

* ``<vehicle id depart><route edges="a b c"/></vehicle>``, and ``<vehicle route="r1">`` referring to a top-level
  ``<route id="r1" edges=...>``;
* ``<trip id depart from to [via]>``;
* ``<routeDistribution>`` inside a vehicle (duarouter's ``.rou.alt.xml``) or top-level and referred to by
  ``route=``: by default the chosen route is kept (the ``last`` attribute, else the most probable one);
  ``distributions="all"`` gives one row per alternative with two more columns, ``alternative`` (Int64, index in
  the distribution) and ``probability`` (float64), and :func:`write_routes` writes such a table back as
  ``<routeDistribution>`` elements.

``<flow>`` elements are refused (expand them with ``duarouter`` first) rather than silently dropped; ``<vType>``,
``<person>`` and similar elements carry no car route and are skipped. XML errors name the file and the line.

:func:`validate_routes` checks a table against a network: every edge known, every consecutive pair connected;
the error names the vehicle and the edge pair.

Example
-------
>>> import pandas as pd
>>> from drive_irl.route_table import coerce_routes, format_routes_xml
>>> t = coerce_routes(pd.DataFrame({"id": ["v0"], "edges": ["a b"], "depart": ["0.00"]}))
>>> print(format_routes_xml(t, header=False, footer=False).strip())
<vehicle id="v0" depart="0.00"><route edges="a b"/></vehicle>
"""

from __future__ import annotations

import json
import os
import xml.parsers.expat
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.lazy import lazy_module
from drive_irl.schema import atomic_write

pd = lazy_module("pandas")

__all__ = [
    "ROUTE_COLUMNS",
    "RouteFileError",
    "RouteGapError",
    "coerce_routes",
    "depart_seconds",
    "edge_lists",
    "endpoints",
    "format_routes_xml",
    "read_route_records",
    "read_routes",
    "successor_map",
    "validate_routes",
    "write_routes",
]

#: The route table's columns in order (all pandas ``string`` dtype).
ROUTE_COLUMNS: tuple[str, ...] = ("id", "edges", "depart", "from", "to", "via", "type", "attributes")
_OPTIONAL = ROUTE_COLUMNS[1:]
_KNOWN_ATTRS = {"id", "depart", "from", "to", "via", "type", "route"}


class RouteFileError(DriveIRLError):
    """A route file or route table is malformed; the message names the file, the line or row, and the field."""


class RouteGapError(RouteFileError):
    """A route has two consecutive edges that the network does not connect (or an edge it does not have)."""


# ------------------------------------------------------------------------------------------------ table


def coerce_routes(df: pd.DataFrame, *, source: str = "route table") -> pd.DataFrame:
    """Return a route table with the standard columns (missing optional ones added as all-missing), cast to strings.

    Extra columns (``alternative``, ``probability`` or a user's own) are kept after the standard ones.
    Whitespace inside ``edges``/``via`` is normalised to single spaces.

    Raises
    ------
    RouteFileError
        If ``id`` is missing or has a missing value, or ids repeat outside the one-row-per-alternative form.
    """
    if "id" not in df.columns:
        raise RouteFileError(f"{source}: missing column 'id'; a route table needs 'id' and 'edges' (or 'from' and 'to')")
    out = pd.DataFrame(index=range(len(df)))
    for c in ROUTE_COLUMNS:
        if c in df.columns:
            s = df[c].reset_index(drop=True)
            if c == "depart" and pd.api.types.is_numeric_dtype(s.dtype):
                v = s.to_numpy(dtype=float, na_value=np.nan)
                if np.isinf(v).any():
                    row = int(np.flatnonzero(np.isinf(v))[0])
                    raise RouteFileError(f"{source}: row {row}: column 'depart' is {v[row]}, expected a finite time [s]")
                s = s.map(lambda v: None if pd.isna(v) else _fmt_num(float(v)))
            s = s.astype(pd.StringDtype())
            if c in ("edges", "via"):
                s = s.str.split().str.join(" ")
                s = s.mask(s == "")
        else:
            s = pd.Series(pd.NA, index=out.index, dtype=pd.StringDtype())
        out[c] = s
    ids = out["id"]
    na = ids.isna().to_numpy()
    if na.any():
        raise RouteFileError(f"{source}: row {int(np.flatnonzero(na)[0])}: missing value in column 'id'")
    for k in df.columns:
        if k not in ROUTE_COLUMNS:
            out[k] = df[k].reset_index(drop=True)
    if "alternative" in out.columns:
        for c, dtype in (("alternative", "Int64"), ("probability", "float64")):
            if c not in out.columns:
                continue
            v = pd.to_numeric(out[c], errors="coerce")
            bad = (v.isna() & out[c].notna()).to_numpy() | ~np.isfinite(v.to_numpy(dtype=float, na_value=0.0))
            if c == "alternative":
                bad |= (v.notna() & ((v < 0) | (v != v.round()))).to_numpy()
            else:  # SUMO's route probabilities are weights: any finite number >= 0
                bad |= (v.notna() & (v < 0)).to_numpy()
            if bad.any():
                row = int(np.flatnonzero(bad)[0])
                want = "an integer >= 0" if c == "alternative" else "a finite number >= 0"
                raise RouteFileError(f"{source}: row {row}: column '{c}' is {out[c].iloc[row]!r}, expected {want}")
            out[c] = v.astype(dtype)
        key = ids.astype(str) + "\x00" + out["alternative"].astype(str)
        dup = key.duplicated().to_numpy()
    else:
        dup = ids.duplicated().to_numpy()
    if dup.any():
        row = int(np.flatnonzero(dup)[0])
        raise RouteFileError(f"{source}: row {row}: id {ids.iloc[row]!r} appears more than once; ids must be unique")
    missing = out["edges"].isna() & (out["from"].isna() | out["to"].isna())
    if missing.any():
        row = int(np.flatnonzero(missing.to_numpy())[0])
        raise RouteFileError(
            f"{source}: row {row} (id {ids.iloc[row]!r}): neither 'edges' nor both 'from' and 'to' are given"
        )
    out.attrs = dict(df.attrs)
    return out


def quoteattr(value: str) -> str:
    """:func:`xml.sax.saxutils.quoteattr`, the same text: that module imports ``urllib.request`` (and ``http``,
    ``email``), a tenth of a second of ``drive-irl routes predict``'s start-up, for these few replacements."""
    v = value.replace("&", "&amp;").replace(">", "&gt;").replace("<", "&lt;")
    v = v.replace("\n", "&#10;").replace("\r", "&#13;").replace("\t", "&#9;")
    if '"' in v:
        return '"{}"'.format(v.replace('"', "&quot;")) if "'" in v else f"'{v}'"
    return f'"{v}"'


def _fmt_num(v: float) -> str:
    return f"{v:.2f}" if abs(v - round(v, 2)) < 1e-9 else repr(v)


def edge_lists(df: pd.DataFrame) -> list[list[str]]:
    """The routes as lists of edge ids (``[]`` for rows without ``edges``), in table order."""
    return [[] if pd.isna(e) else str(e).split() for e in df["edges"]]


def endpoints(df: pd.DataFrame) -> tuple[list[str | None], list[str | None]]:
    """Origin and destination edge of every row: ``from``/``to`` when given, else the route's first/last edge."""
    orig: list[str | None] = []
    dest: list[str | None] = []
    for e, f, t in zip(df["edges"], df["from"], df["to"]):
        r = [] if pd.isna(e) else str(e).split()
        orig.append(str(f) if not pd.isna(f) else (r[0] if r else None))
        dest.append(str(t) if not pd.isna(t) else (r[-1] if r else None))
    return orig, dest


def depart_seconds(df: pd.DataFrame) -> np.ndarray:
    """``depart`` as float seconds, shape (N,); NaN where missing or not a number (``triggered``, ``now``...)."""
    return pd.to_numeric(df["depart"], errors="coerce").to_numpy(dtype=float)


# ------------------------------------------------------------------------------------------------ reading


def read_routes(path: str | os.PathLike, *, distributions: str = "chosen") -> pd.DataFrame:
    """Read a route table from a SUMO route file (``.xml``), ``.csv`` or ``.parquet``.

    Parameters
    ----------
    path : path-like
        The file. ``.xml`` (``.rou.xml``, ``.trips.xml``, ``.rou.alt.xml``), ``.csv`` or ``.parquet``; CSV and
        Parquet need an ``id`` column and either ``edges`` (space-separated) or ``from`` and ``to``.
    distributions : {"chosen", "all"}
        For ``<routeDistribution>``: keep the chosen route only, or one row per alternative (adds the columns
        ``alternative`` and ``probability``).

    Returns
    -------
    pandas.DataFrame
        The route table (see the module docstring), rows in file order; ``df.attrs["source"]`` is the path.

    Raises
    ------
    RouteFileError
        For a missing file, an unknown suffix, malformed XML (file and line named), a ``<flow>``, a vehicle whose
        ``route=`` names no known route, a vehicle without a route, or a table without the needed columns.

    Examples
    --------
    >>> df = read_routes("scenarios/routes/grid.rou.xml")  # doctest: +SKIP
    """
    path = Path(path)
    if distributions not in ("chosen", "all"):
        raise ValueError(f"distributions must be 'chosen' or 'all', got {distributions!r}")
    if not path.exists():
        raise RouteFileError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".xml":
        df = _read_xml(path, distributions)
    elif suffix in (".csv", ".parquet"):
        try:
            if suffix == ".csv":
                df = pd.read_csv(path, dtype=str, keep_default_na=True)
            else:
                df = pd.read_parquet(path)
        except Exception as exc:  # pandas/pyarrow raise many types
            raise RouteFileError(f"{path}: cannot read table: {exc}") from None
        df = coerce_routes(df, source=str(path))
    else:
        raise RouteFileError(f"{path}: unknown route file format '{suffix}', expected .xml (.rou.xml), .csv or .parquet")
    df.attrs["source"] = str(path)
    return df


def _read_xml(path: Path, distributions: str) -> pd.DataFrame:
    """The route table of a SUMO XML file (:func:`_xml_rows` wrapped as a checked DataFrame)."""
    src = str(path)
    rows = _xml_rows(path, distributions)
    df = pd.DataFrame(rows, columns=list(ROUTE_COLUMNS) + (["alternative", "probability"] if rows and "alternative" in rows[0] else []))
    return coerce_routes(df, source=src)


def read_route_records(path: str | os.PathLike) -> list[dict[str, str | None]]:
    """The rows of a SUMO route or trip file as dicts (keys :data:`ROUTE_COLUMNS`), without pandas.

    The same parse and the same checks as :func:`read_routes` (ids unique, each row with a route or both
    ``from`` and ``to``; a vehicle's route distribution reduced to its chosen route), for the fast path of
    ``drive-irl routes predict``, which would otherwise spend most of its start-up importing pandas.

    Raises
    ------
    RouteFileError
        As :func:`read_routes`, naming the file and the line or row.
    """
    path = Path(path)
    if path.suffix.lower() != ".xml":
        raise RouteFileError(f"{path}: read_route_records reads SUMO XML (.xml) only")
    if not path.is_file():
        raise RouteFileError(f"{path}: no such file")
    src = str(path)
    rows = _xml_rows(path, "chosen")
    for r in rows:  # coerce_routes' normalisation: single spaces, an empty list is missing
        for c in ("edges", "via"):
            if r[c] is not None:
                r[c] = " ".join(r[c].split()) or None
    seen: set[str] = set()
    for k, r in enumerate(rows):  # the checks of coerce_routes, in its order and with its messages
        if r["id"] in seen:
            raise RouteFileError(f"{src}: row {k}: id {r['id']!r} appears more than once; ids must be unique")
        seen.add(r["id"])
    for k, r in enumerate(rows):
        if r["edges"] is None and (r["from"] is None or r["to"] is None):
            raise RouteFileError(f"{src}: row {k} (id {r['id']!r}): neither 'edges' nor both 'from' and 'to' are given")
    return rows


def _xml_rows(path: Path, distributions: str) -> list[dict[str, Any]]:
    """Streaming expat parse: keeps memory flat on large files and gives line numbers for every error."""
    parser = xml.parsers.expat.ParserCreate()
    routes: dict[str, str] = {}  # top-level <route id=...>
    dists: dict[str, list[tuple[str, float]]] = {}  # top-level <routeDistribution id=...>
    dist_last: dict[str, int | None] = {}
    rows: list[dict[str, Any]] = []
    stack: list[str] = []
    cur: dict[str, Any] | None = None  # the vehicle/trip being read
    cur_dist: list[tuple[str, float]] | None = None
    cur_dist_id: str | None = None
    cur_dist_last: int | None = None
    src = str(path)

    def where() -> str:
        return f"{src}: line {parser.CurrentLineNumber}"

    def start(name: str, a: dict[str, str]) -> None:
        nonlocal cur, cur_dist, cur_dist_id, cur_dist_last
        parent = stack[-1] if stack else None
        stack.append(name)
        if name in ("vehicle", "trip"):
            if cur is not None:
                raise RouteFileError(f"{where()}: <{name}> nested inside another vehicle")
            if "id" not in a:
                raise RouteFileError(f"{where()}: <{name}> without an 'id' attribute")
            if name == "trip" and ("fromTaz" in a or "toTaz" in a) and not ("from" in a and "to" in a):
                raise RouteFileError(f"{where()}: trip {a['id']!r} uses TAZ origins/destinations; map them to edges first")
            extra = {k: v for k, v in a.items() if k not in _KNOWN_ATTRS}
            cur = {
                "id": a["id"],
                "depart": a.get("depart"),
                "from": a.get("from"),
                "to": a.get("to"),
                "via": a.get("via"),
                "type": a.get("type"),
                "attributes": json.dumps(extra) if extra else None,
                "_ref": a.get("route"),
                "_line": parser.CurrentLineNumber,
                "_kind": name,
                "_alts": [],
                "_last": None,
            }
        elif name == "flow":
            raise RouteFileError(
                f"{where()}: <flow id={a.get('id')!r}> is not supported: expand flows into vehicles first "
                "(for example duarouter --route-files FILE -o OUT.rou.xml)"
            )
        elif name == "routeDistribution":
            cur_dist = []
            cur_dist_id = a.get("id")
            cur_dist_last = int(a["last"]) if "last" in a else None
            if cur is None and cur_dist_id is None:
                raise RouteFileError(f"{where()}: top-level <routeDistribution> without an 'id'")
        elif name == "route":
            if "edges" not in a:
                if "refId" in a and cur_dist is not None:
                    ref = a["refId"]
                    if ref not in routes:
                        raise RouteFileError(f"{where()}: <route refId={ref!r}> names no route defined before it")
                    cur_dist.append((routes[ref], float(a.get("probability", 1.0))))
                    return
                raise RouteFileError(f"{where()}: <route> without an 'edges' attribute")
            edges = " ".join(a["edges"].split())
            if cur_dist is not None:
                cur_dist.append((edges, float(a.get("probability", 1.0))))
                if "id" in a:
                    routes[a["id"]] = edges
            elif cur is not None:
                cur["_alts"] = [(edges, 1.0)]
            else:
                if "id" not in a:
                    raise RouteFileError(f"{where()}: top-level <route> without an 'id'")
                routes[a["id"]] = edges
        del parent

    def end(name: str) -> None:
        nonlocal cur, cur_dist, cur_dist_id, cur_dist_last
        stack.pop()
        if name == "routeDistribution":
            if cur is not None:
                cur["_alts"] = cur_dist or []
                cur["_last"] = cur_dist_last
            else:
                dists[cur_dist_id] = cur_dist or []  # type: ignore[index]
                dist_last[cur_dist_id] = cur_dist_last  # type: ignore[index]
            cur_dist = None
            cur_dist_id = None
        elif name in ("vehicle", "trip") and cur is not None:
            v = cur
            cur = None
            if not v["_alts"] and v["_ref"] is not None:
                ref = v["_ref"]
                if ref in routes:
                    v["_alts"] = [(routes[ref], 1.0)]
                elif ref in dists:
                    v["_alts"] = dists[ref]
                    v["_last"] = dist_last[ref]
                else:
                    raise RouteFileError(f"{src}: line {v['_line']}: vehicle {v['id']!r}: route={ref!r} names no route defined before it")
            if not v["_alts"] and v["_kind"] == "vehicle" and not (v["from"] and v["to"]):
                raise RouteFileError(f"{src}: line {v['_line']}: vehicle {v['id']!r} has no route and no from/to")
            base = {k: v[k] for k in ROUTE_COLUMNS if k != "edges"}
            alts = v["_alts"]
            if not alts:
                rows.append(dict(base, edges=None))
            elif distributions == "all" and (len(alts) > 1 or v["_last"] is not None):
                for i, (e, p) in enumerate(alts):
                    rows.append(dict(base, edges=e, alternative=i, probability=p))
            else:
                last = v["_last"]
                if last is not None and 0 <= last < len(alts):
                    e = alts[last][0]
                else:
                    e = max(alts, key=lambda ep: ep[1])[0]
                rows.append(dict(base, edges=e))

    def no_entities(name: str, *_: Any) -> None:
        # entity declarations are how "billion laughs" and external-file tricks start; route files need none
        raise RouteFileError(f"{where()}: forbidden XML construct: entity declaration {name!r} (drive_irl reads "
                             "no DTD entities)")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.EntityDeclHandler = no_entities
    parser.ExternalEntityRefHandler = lambda *a: (_ for _ in ()).throw(
        RouteFileError(f"{where()}: forbidden XML construct: external entity reference"))
    try:
        with open(path, "rb") as fh:
            parser.ParseFile(fh)
    except xml.parsers.expat.ExpatError as exc:
        raise RouteFileError(f"{src}: line {exc.lineno}: malformed XML: {xml.parsers.expat.ErrorString(exc.code)}") from None
    except (ValueError, TypeError) as exc:
        if isinstance(exc, RouteFileError):
            raise
        raise RouteFileError(f"{src}: line {parser.CurrentLineNumber}: {exc}") from None
    if any("alternative" in r for r in rows):
        for r in rows:
            r.setdefault("alternative", 0)
            r.setdefault("probability", 1.0)
    return rows


# ------------------------------------------------------------------------------------------------ writing


def format_routes_xml(df: pd.DataFrame | list[dict[str, Any]], *, header: bool = True, footer: bool = True) -> str:
    """The SUMO XML text of a route table (or of rows as from :func:`read_route_records`, one route each).

    Rows with ``edges`` become ``<vehicle id depart [type]><route edges/></vehicle>``; rows with only
    ``from``/``to`` become ``<trip>``; a table in the one-row-per-alternative form becomes vehicles with an inner
    ``<routeDistribution>``. A missing ``depart`` is written as ``0.00`` (SUMO requires one). With
    ``header=False``/``footer=False`` the ``<routes>`` wrapper is left out, for writing large tables in chunks.
    """
    out: list[str] = []
    if header:
        out.append('<?xml version="1.0" encoding="UTF-8"?>\n')
        out.append('<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
                   'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">\n')
    if isinstance(df, list):
        cols = {c: [r.get(c) for r in df] for c in ROUTE_COLUMNS}
        alt, probs = False, [1.0] * len(df)
    else:
        cols = {c: df[c].tolist() if c in df.columns else [None] * len(df) for c in ROUTE_COLUMNS}
        alt = "alternative" in df.columns
        probs = df["probability"].tolist() if "probability" in df.columns else [1.0] * len(df)
    n = len(df)
    i = 0
    while i < n:
        j = i + 1
        if alt:
            while j < n and cols["id"][j] == cols["id"][i]:
                j += 1
        vid = cols["id"][i]
        attrs = [f"id={quoteattr(str(vid))}", f"depart={quoteattr(_s(cols['depart'][i]) or '0.00')}"]
        if _s(cols["type"][i]):
            attrs.append(f"type={quoteattr(str(cols['type'][i]))}")
        extra = _s(cols["attributes"][i])
        if extra:
            for k, v in _extra_attributes(extra, vid).items():
                attrs.append(f"{k}={quoteattr(str(v))}")
        edges = _s(cols["edges"][i])
        if edges is None:
            for k in ("from", "to", "via"):
                if _s(cols[k][i]):
                    attrs.append(f"{k}={quoteattr(str(cols[k][i]))}")
            out.append(f"    <trip {' '.join(attrs)}/>\n")
        elif j - i > 1 or alt:
            out.append(f"    <vehicle {' '.join(attrs)}>\n        <routeDistribution>\n")
            for k in range(i, j):
                out.append(f"            <route probability=\"{float(probs[k]):.6g}\" edges={quoteattr(_s(cols['edges'][k]) or '')}/>\n")
            out.append("        </routeDistribution>\n    </vehicle>\n")
        else:
            out.append(f"    <vehicle {' '.join(attrs)}><route edges={quoteattr(edges)}/></vehicle>\n")
        i = j
    if footer:
        out.append("</routes>\n")
    return "".join(out)


def _extra_attributes(text: str, vid: Any) -> dict[str, Any]:
    """The ``attributes`` column of a row: a JSON object of XML attribute names (checked: a name is written into
    the XML as is, so ``a="1"/><x`` would inject elements) to values (escaped)."""
    import re

    from drive_irl.safe_files import parse_json

    d = parse_json(text, source=f"route table: id {vid!r}: column 'attributes'", error=RouteFileError)
    if not isinstance(d, dict):
        raise RouteFileError(f"route table: id {vid!r}: column 'attributes' must be a JSON object, got {text!r}")
    for k in d:
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.\-]*", k):
            raise RouteFileError(f"route table: id {vid!r}: column 'attributes': {k!r} is not an XML attribute name")
    return d


def _s(v: Any) -> str | None:
    if v is None or (not isinstance(v, str) and pd.isna(v)):
        return None
    return str(v)


def write_routes(df: pd.DataFrame, path: str | os.PathLike, *, force: bool = True) -> Path:
    """Write a route table atomically as SUMO XML (``.xml``), ``.csv`` or ``.parquet`` (chosen by the suffix).

    Raises
    ------
    RouteFileError
        For an unknown suffix or a malformed table (see :func:`coerce_routes`).
    FileExistsError
        If ``force=False`` and the file exists.
    """
    path = Path(path)
    df = coerce_routes(df, source=str(path))
    suffix = path.suffix.lower()
    if suffix == ".xml":
        text = format_routes_xml(df)
        return atomic_write(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"), force=force)
    if suffix == ".csv":
        return atomic_write(path, lambda tmp: df.to_csv(tmp, index=False), force=force)
    if suffix == ".parquet":
        def _w(tmp: str) -> None:
            d = df.copy()
            d.attrs = {}
            d.to_parquet(tmp, index=False)
        return atomic_write(path, _w, force=force)
    raise RouteFileError(f"{path}: unknown route file format '{suffix}', expected .xml (.rou.xml), .csv or .parquet")


# ------------------------------------------------------------------------------------------------ validation


def successor_map(net: Any, *, vclass: str | None = "passenger") -> dict[str, set[str]]:
    """``{edge id: set of edge ids reachable by one turn}`` for the non-internal edges of a network.

    ``net`` is a sumolib ``Net`` (``sumolib.net.readNet(..., withConnections=True)``), an object with a
    ``successor_map()`` method (:class:`drive_irl.mdp.roads.RoadNetwork`), or already a mapping. With a
    sumolib net and ``vclass`` given, only connections that vehicle class may use count.
    """
    if isinstance(net, Mapping):
        return {str(k): set(v) for k, v in net.items()}
    if hasattr(net, "successor_map"):
        return net.successor_map()
    succ: dict[str, set[str]] = {}
    for e in net.getEdges(withInternal=False):
        s: set[str] = set()
        for to_edge, conns in e.getOutgoing().items():
            for c in conns:
                if vclass is None or (c.getFromLane().allows(vclass) and c.getToLane().allows(vclass)):
                    s.add(to_edge.getID())
                    break
        succ[e.getID()] = s
    return succ


def validate_routes(df: pd.DataFrame, net: Any, *, source: str | None = None, vclass: str | None = "passenger") -> pd.DataFrame:
    """Check every route (and trip endpoint) of a table against a network; return the table unchanged.

    Parameters
    ----------
    df : pandas.DataFrame
        Route table.
    net : sumolib Net, RoadNetwork or mapping
        See :func:`successor_map`.
    source : str, optional
        Name for messages (defaults to ``df.attrs["source"]``).

    Raises
    ------
    RouteGapError
        Naming the vehicle and the edge pair when two consecutive edges are not connected, or the vehicle and
        the edge when an edge (or a trip's ``from``/``to``) is not in the network.
    """
    src = source or df.attrs.get("source", "route table")
    succ = successor_map(net, vclass=vclass)
    for vid, edges, f, t in zip(df["id"], df["edges"], df["from"], df["to"]):
        route = [] if pd.isna(edges) else str(edges).split()
        for k, e in enumerate(route):
            if e not in succ:
                raise RouteGapError(f"{src}: vehicle {vid!r}: edge {e!r} (position {k}) is not in the network")
        for a, b in zip(route[:-1], route[1:]):
            if b not in succ[a]:
                raise RouteGapError(
                    f"{src}: vehicle {vid!r}: route has a gap: edge {a!r} is not connected to edge {b!r}"
                )
        for field_, e in (("from", f), ("to", t)):
            if not pd.isna(e) and str(e) not in succ:
                raise RouteGapError(f"{src}: vehicle {vid!r}: '{field_}' edge {str(e)!r} is not in the network")
    return df


def iter_chunks(df: pd.DataFrame, size: int) -> Iterable[tuple[int, pd.DataFrame]]:
    """``(chunk index, rows)`` for consecutive blocks of ``size`` rows (the CLI writes one file per chunk).

    Raises
    ------
    drive_irl.validate.OptionError
        ``size`` is not an integer >= 1 (a negative size used to yield nothing: every trip silently dropped).
    """
    from drive_irl.validate import positive_int

    size = positive_int("chunk size", size)
    for k, start in enumerate(range(0, len(df), size)):
        yield k, df.iloc[start:start + size]
