"""Reader for the Beijing taxi benchmark of Li, Kerber, Zhang & Guibas (ACM SIGSPATIAL GIS 2013).

The data set ("Joint map matching for large-scale GPS trajectories", benchmark trajectories) holds a road
network from OpenStreetMap and taxi GPS trajectories with manually matched paths. Its folder layout:

- ``map/vertexMap.txt``: one node per row, ``node_id osm_id x y`` (a projected plane; see ``unit_m``);
- ``map/adjacentList.txt``: first row the node count, then one directed edge per row,
  ``src_node dst_node length`` (the row index after the first row is the edge id);
- ``map/osm_data/beijing.waynodes.txt`` and ``beijing.highway.txt``: the OSM ways (node osm ids per row; tab
  separated ``n_nodes way_type is_one_way name speed_limit[km/h]`` per row), used for each edge's road type and
  speed limit where the edge's two end nodes are consecutive nodes of a way;
- ``manual_matched/*.coor.txt``: trajectories, ``<count>`` then per trajectory ``<id> <car> <n_points>`` and
  ``n_points`` rows ``<t> <x> <y>``; ``manual_matched/*.txt``: one matched path per row, as *node* ids (checked on
  the data: consecutive ids are edges of ``adjacentList.txt`` for ``beijing_set60`` and ``beijing_sparse``; the
  published README calls them edge ids, which they are not).

Everything is returned in the project's table formats (see :func:`drive_irl.mdp.roads` and the route-table
docs): links ``id, from_node, to_node, length [m], speed [m/s], ...``, nodes ``id, x, y [m]``, traces
``trace, t [s], x, y [m]``, routes ``id, edges``. Coordinates and lengths are in the file's unit times ``unit_m``
(default 1000: the file's unit is about a kilometre -- edge lengths agree with the node coordinates' Euclidean
distance, median ratio 0.98, and a median edge is then 96 m; the data set does not state it). Hand-written:
no library reads this layout.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError

DEFAULT_UNIT_M = 1000.0
#: km/h assumed where an edge belongs to no way with a speed limit (OSM's ``-1``), by road type
FALLBACK_SPEED_KMH = {"motorway": 100.0, "trunk": 80.0, "primary": 60.0, "secondary": 60.0, "tertiary": 50.0}
DEFAULT_FALLBACK_KMH = 40.0
MAJOR_TYPES = ("motorway", "trunk", "primary")
MINOR_TYPES = ("residential", "service", "unclassified", "living_street", "footway", "track", "path")


class BeijingFormatError(DriveIRLError):
    """A file of the Beijing benchmark layout does not read as documented."""


@dataclass(frozen=True)
class BeijingNetwork:
    """The Beijing road network as tables.

    Attributes
    ----------
    links : DataFrame
        One row per directed edge: ``id`` (str, the edge's row index), ``from_node``, ``to_node`` (str),
        ``length`` [m], ``speed`` [m/s] (the way's limit, or a fallback by road type), ``travel_time`` [s],
        ``major`` (1 for motorway/trunk/primary and their links), ``minor`` (1 for residential, service and
        smaller), ``road_type`` (str, ``unknown`` where no way matches), ``speed_source`` (``osm`` or
        ``fallback``) and ``length_source`` (``file``, or ``coordinates`` for the edges whose file length is
        negative: the straight-line distance between their nodes is used).
    nodes : DataFrame
        ``id`` (str), ``x``, ``y`` [m], ``osm_id``.
    """

    links: pd.DataFrame
    nodes: pd.DataFrame

    def turns(self) -> pd.DataFrame:
        """Every turn between consecutive links (``from``, ``to`` link ids; U-turns onto the reverse edge
        included, with ``uturn`` = 1), as the table network of :func:`road_network_from_tables` expects."""
        links = self.links
        by_from = links.groupby("from_node").indices
        src, dst = [], []
        to_nodes = links["to_node"].to_numpy()
        from_nodes = links["from_node"].to_numpy()
        for i, node in enumerate(to_nodes):
            nxt = by_from.get(node)
            if nxt is not None:
                src.append(np.full(len(nxt), i))
                dst.append(nxt)
        s = np.concatenate(src) if src else np.empty(0, int)
        d = np.concatenate(dst) if dst else np.empty(0, int)
        ids = links["id"].to_numpy()
        uturn = (to_nodes[d] == from_nodes[s]) & (from_nodes[d] == to_nodes[s])
        return pd.DataFrame({"from": ids[s], "to": ids[d], "uturn": uturn.astype(float)})


def _rows(path: Path, *, min_fields: int) -> list[list[str]]:
    if not path.is_file():
        raise BeijingFormatError(f"{path}: no such file")
    rows = []
    with open(path, encoding="utf-8") as fh:
        for n, line in enumerate(fh, 1):
            parts = line.split()
            if not parts:
                continue
            if len(parts) < min_fields:
                raise BeijingFormatError(f"{path}: line {n}: expected at least {min_fields} fields, got {len(parts)}")
            rows.append(parts)
    return rows


def _floats(path: Path, rows: list[list[str]], cols: slice, first_line: int = 1) -> np.ndarray:
    try:
        out = np.array([[float(x) for x in r[cols]] for r in rows], dtype=float)
    except ValueError as exc:
        raise BeijingFormatError(f"{path}: a field is not a number ({exc})") from None
    bad = ~np.isfinite(out).all(axis=1) if len(out) else np.zeros(0, bool)
    if bad.any():
        raise BeijingFormatError(f"{path}: line {int(np.argmax(bad)) + first_line}: non-finite number")
    return out


def read_beijing_network(folder: str | os.PathLike, *, unit_m: float = DEFAULT_UNIT_M) -> BeijingNetwork:
    """Read ``map/`` of the Beijing benchmark (``folder`` is the data set's root or its ``map`` folder).

    Parameters
    ----------
    folder : path
        The data set root (holding ``map/``) or the ``map`` folder itself.
    unit_m : float
        Metres per unit of the file's coordinates and lengths (see the module docstring).

    Raises
    ------
    BeijingFormatError
        A file is missing or a row does not parse; the message names the file and line.
    """
    if not (np.isfinite(unit_m) and unit_m > 0):
        raise BeijingFormatError(f"unit_m: expected a positive finite number, got {unit_m!r}")
    root = Path(folder)
    mdir = root / "map" if (root / "map").is_dir() else root
    vpath, apath = mdir / "vertexMap.txt", mdir / "adjacentList.txt"
    vrows = _rows(vpath, min_fields=4)
    v = _floats(vpath, vrows, slice(0, 4))
    node_ids = v[:, 0].astype(np.int64)
    if len(np.unique(node_ids)) != len(node_ids):
        raise BeijingFormatError(f"{vpath}: duplicate node ids")
    arows = _rows(apath, min_fields=1)
    if not arows or len(arows[0]) != 1:
        raise BeijingFormatError(f"{apath}: line 1: expected the node count alone")
    edges = arows[1:]
    if any(len(r) < 3 for r in edges):
        raise BeijingFormatError(f"{apath}: every edge row needs 'src dst length'")
    e = _floats(apath, edges, slice(0, 3), first_line=2)
    src, dst = e[:, 0].astype(np.int64), e[:, 1].astype(np.int64)
    for col, arr in (("src", src), ("dst", dst)):
        missing = ~np.isin(arr, node_ids)
        if missing.any():
            i = int(np.argmax(missing))
            raise BeijingFormatError(f"{apath}: line {i + 2}: {col} node {arr[i]} is not in {vpath.name}")
    if not np.isfinite(e[:, 2]).all():
        raise BeijingFormatError(f"{apath}: non-finite edge length")
    order = np.argsort(node_ids)
    si = order[np.searchsorted(node_ids, src, sorter=order)]
    di = order[np.searchsorted(node_ids, dst, sorter=order)]
    # 374 edges of the published file carry the length -0.00330082 (a sentinel, not a length): those take the
    # straight-line distance between their nodes, and ``length_source`` says so.
    negative = e[:, 2] < 0
    euclid = np.hypot(v[si, 2] - v[di, 2], v[si, 3] - v[di, 3])
    e[:, 2] = np.where(negative, euclid, e[:, 2])
    osm = v[:, 1].astype(np.int64)
    osm_src, osm_dst = osm[si], osm[di]
    road_type, speed_kmh = _way_attributes(mdir / "osm_data", osm_src, osm_dst)
    source = np.where(np.isfinite(speed_kmh) & (speed_kmh > 0), "osm", "fallback")
    base = pd.Series(road_type).str.replace("_link", "", regex=False)
    fallback = base.map(FALLBACK_SPEED_KMH).fillna(DEFAULT_FALLBACK_KMH).to_numpy()
    kmh = np.where(source == "osm", speed_kmh, fallback)
    length = e[:, 2] * unit_m
    speed = kmh / 3.6
    links = pd.DataFrame(
        {
            "id": np.arange(len(e)).astype(str),
            "from_node": src.astype(str),
            "to_node": dst.astype(str),
            "length": length,
            "speed": speed,
            "travel_time": length / speed,
            "major": base.isin(MAJOR_TYPES).astype(float).to_numpy(),
            "minor": base.isin(MINOR_TYPES).astype(float).to_numpy(),
            "road_type": road_type,
            "speed_source": source,
            "length_source": np.where(negative, "coordinates", "file"),
        }
    )
    nodes = pd.DataFrame(
        {"id": node_ids.astype(str), "x": v[:, 2] * unit_m, "y": v[:, 3] * unit_m, "osm_id": osm}
    )
    return BeijingNetwork(links=links, nodes=nodes)


def _way_attributes(osm_dir: Path, osm_src: np.ndarray, osm_dst: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Road type and speed limit [km/h] per edge from the OSM ways (``unknown`` / NaN where none matches)."""
    n = len(osm_src)
    road_type = np.full(n, "unknown", dtype=object)
    speed = np.full(n, np.nan)
    wpath, hpath = osm_dir / "beijing.waynodes.txt", osm_dir / "beijing.highway.txt"
    if not (wpath.is_file() and hpath.is_file()):
        return road_type.astype(str), speed
    with open(hpath, encoding="utf-8") as fh:
        meta = [line.rstrip("\n").split("\t") for line in fh if line.strip()]
    with open(wpath, encoding="utf-8") as fh:
        ways = [line.split() for line in fh if line.strip()]
    if len(meta) != len(ways):
        raise BeijingFormatError(f"{hpath}: {len(meta)} ways, but {wpath.name} has {len(ways)}")
    pair: dict[tuple[int, int], int] = {}
    for w, nodes in enumerate(ways):
        ids = [int(x) for x in nodes]
        for a, b in zip(ids, ids[1:]):
            pair[(a, b)] = w
            pair.setdefault((b, a), w)
    for i, (a, b) in enumerate(zip(osm_src.tolist(), osm_dst.tolist())):
        w = pair.get((a, b))
        if w is None:
            continue
        fields = meta[w]
        if len(fields) < 5:
            raise BeijingFormatError(f"{hpath}: line {w + 1}: expected 5 tab-separated fields")
        road_type[i] = fields[1] or "unknown"
        try:
            speed[i] = float(fields[4])
        except ValueError:
            raise BeijingFormatError(f"{hpath}: line {w + 1}: speed limit {fields[4]!r} is not a number") from None
    return road_type.astype(str), speed


def read_beijing_trajectories(path: str | os.PathLike, *, unit_m: float = DEFAULT_UNIT_M) -> pd.DataFrame:
    """Read a ``*.coor.txt`` file into a traces table: ``trace`` (str, the file's stem and the trajectory's
    position in the file, ``set60/0``...), ``car``, ``t`` [s], ``x``, ``y`` [m].

    The file's trajectory ids and timestamps "may be placeholders" (its README): trajectories are numbered by
    their position, which is also the row of their matched path; timestamps are kept as given.
    """
    path = Path(path)
    rows = _rows(path, min_fields=1)
    if not rows or len(rows[0]) != 1:
        raise BeijingFormatError(f"{path}: line 1: expected the trajectory count alone")
    count = int(rows[0][0])
    stem = path.name.split(".")[0].removeprefix("beijing_")
    # A header is three integers (``<id> <car> <n_points>``); a point row has decimal coordinates. The announced
    # point counts are not reliable in the published files (``beijing_sparse``'s third trajectory announces 119
    # points and has 118), so rows are split at headers and a count that disagrees is only warned about.
    headers = [i for i, r in enumerate(rows[1:], 1) if len(r) == 3 and all(x.isdigit() for x in r)]
    if len(headers) != count:
        warnings.warn(f"{path}: line 1 announces {count} trajectories, the file has {len(headers)}", stacklevel=2)
    out = []
    for k, (h, nxt) in enumerate(zip(headers, headers[1:] + [len(rows)])):
        body = rows[h + 1 : nxt]
        if int(rows[h][2]) != len(body):
            warnings.warn(f"{path}: trajectory {k}: {rows[h][2]} points announced, {len(body)} present", stacklevel=2)
        if any(len(r) != 3 for r in body):
            raise BeijingFormatError(f"{path}: trajectory {k}: every point row needs '<t> <x> <y>'")
        a = _floats(path, body, slice(0, 3))
        out.append(pd.DataFrame({"trace": f"{stem}/{k}", "car": rows[h][1], "t": a[:, 0], "x": a[:, 1] * unit_m,
                                 "y": a[:, 2] * unit_m}))
    if not out:
        return pd.DataFrame({"trace": pd.Series(dtype=str), "car": pd.Series(dtype=str), "t": [], "x": [], "y": []})
    return pd.concat(out, ignore_index=True)


def read_beijing_paths(
    path: str | os.PathLike,
    network: BeijingNetwork,
    *,
    trajectories: pd.DataFrame | None = None,
    max_pair_m: float = 150.0,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Read a matched-path file (node ids per row) as a route table of link ids.

    The rows of a path file are not in one-to-one order with the trajectories of its ``.coor.txt`` (in
    ``beijing_set60`` row 10 is a one-node path with no trajectory, and every later row belongs to the previous
    trajectory). With ``trajectories`` given, each path is therefore paired with the trajectory it lies on: an
    optimal assignment (``scipy.optimize.linear_sum_assignment``) on the median distance [m] from the
    trajectory's fixes to the path's polyline, accepted where that median is at most ``max_pair_m``.

    Returns
    -------
    routes : DataFrame
        ``id`` (the paired trajectory's ``trace``; without ``trajectories``, ``<set>/<row>``), ``edges``
        (space-separated link ids), ``row`` (the path's row in the file, from 0).
    errors : DataFrame
        ``row``, ``reason``: rows with a node pair that is no edge of the network, with fewer than two nodes,
        or (with ``trajectories``) with no trajectory near them. Every row of the file is in one of the tables.
    """
    path = Path(path)
    stem = path.name.split(".")[0].removeprefix("beijing_")
    links = network.links
    edge_of = dict(zip(zip(links["from_node"], links["to_node"]), links["id"]))
    if not path.is_file():
        raise BeijingFormatError(f"{path}: no such file")
    with open(path, encoding="utf-8") as fh:
        lines = [ln for ln in fh if ln.strip()]
    ok: list[tuple[int, list[str], list[str]]] = []
    bad: list[tuple[int, str]] = []
    for k, line in enumerate(lines):
        nodes = line.split()
        ids = []
        for a, b in zip(nodes, nodes[1:]):
            e = edge_of.get((a, b))
            if e is None:
                bad.append((k, f"nodes {a} -> {b} are not joined by an edge"))
                break
            ids.append(e)
        else:
            if ids:
                ok.append((k, nodes, ids))
            else:
                bad.append((k, "fewer than two nodes"))
    names = {k: f"{stem}/{k}" for k, _, _ in ok}
    if trajectories is not None and ok:
        names, unpaired = _pair(ok, network, trajectories, max_pair_m)
        bad.extend((k, f"no trajectory within {max_pair_m:g} m (median distance of its fixes)") for k in unpaired)
        ok = [r for r in ok if r[0] in names]
    routes = pd.DataFrame(
        {"id": [names[k] for k, _, _ in ok], "edges": [" ".join(ids) for _, _, ids in ok],
         "row": [k for k, _, _ in ok]}
    )
    errors = pd.DataFrame({"row": [k for k, _ in bad], "reason": [r for _, r in bad]})
    return routes.astype({"id": str, "edges": str}), errors.sort_values("row", ignore_index=True)


def _pair(ok, network: BeijingNetwork, trajectories: pd.DataFrame, max_pair_m: float):
    from scipy.optimize import linear_sum_assignment

    xy = dict(zip(network.nodes["id"], network.nodes[["x", "y"]].to_numpy()))
    traces = list(trajectories.groupby("trace", sort=False))
    cost = np.full((len(ok), len(traces)), np.inf)
    for i, (_, nodes, _) in enumerate(ok):
        poly = np.array([xy[n] for n in nodes])
        a, b = poly[:-1], poly[1:]
        ab = b - a
        denom = np.maximum((ab**2).sum(1), 1e-12)
        for j, (_, g) in enumerate(traces):
            p = g[["x", "y"]].to_numpy()
            u = np.clip(((p[:, None, :] - a[None]) * ab[None]).sum(2) / denom[None], 0.0, 1.0)
            near = a[None] + u[..., None] * ab[None]
            d = np.sqrt(((p[:, None, :] - near) ** 2).sum(2)).min(1)
            cost[i, j] = np.median(d)
    big = 1e12
    rows, cols = linear_sum_assignment(np.where(np.isfinite(cost), cost, big))
    names = {}
    for r, c in zip(rows, cols):
        if cost[r, c] <= max_pair_m:
            names[ok[r][0]] = str(traces[c][0])
    unpaired = [k for k, _, _ in ok if k not in names]
    return names, unpaired
