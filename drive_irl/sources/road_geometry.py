"""The map matcher's network geometry from plain link/node tables (any road network, not only SUMO's).

A map matcher needs per link a polyline, a length and which links follow which. SUMO networks give these
through :func:`drive_irl.sources.traces.load_network`; this module builds the same
:class:`~drive_irl.sources.traces.Network` from the tables every other source has:

- ``nodes``: ``id`` and either ``x, y`` [m, a projected frame] or ``lon, lat`` [deg, WGS84];
- ``links``: ``id, from_node, to_node`` and optionally ``length`` [m] (default: the polyline's length) and
  ``shape`` (the link's polyline, ``"x,y x,y ..."`` in the nodes' coordinates, SUMO's notation; default: the
  straight line between its nodes).

The matcher compares driving distances along links with distances between GPS fixes, so both must be metres of
the same frame. A ``length`` column that is not (the Beijing benchmark's lengths are "scaled by some parameter":
a quarter of its links are "shorter" than the straight line between their own end nodes, by up to 50x) would
make the transition model prefer detours whose scaled length happens to match. With ``lengths="auto"`` the
column is used only when it is consistent with the geometry (at most 1% of the links shorter than 95% of their
polyline; a road cannot be shorter than its drawing), else the polyline lengths are used and
``Network.length_source`` says so.

Link ``f`` follows link ``e`` where ``e.to_node == f.from_node`` (the table networks of the route issue, the
Beijing benchmark, OpenStreetMap graphs such as kubicka's). A link whose end nodes are the reverse of ``e``'s is
``e``'s U-turn; the matcher penalises those turns. Networks in lon/lat are projected to a local azimuthal
equidistant frame centred on the nodes (pyproj), in which Euclidean distances are great-circle distances to
better than 0.1% within 100 km of the centre.

Examples
--------
>>> import pandas as pd
>>> nodes = pd.DataFrame({"id": ["a", "b", "c"], "x": [0.0, 100.0, 100.0], "y": [0.0, 0.0, 100.0]})
>>> links = pd.DataFrame({"id": ["ab", "bc"], "from_node": ["a", "b"], "to_node": ["b", "c"]})
>>> net = network_from_tables(links, nodes)
>>> net.edge_ids, net.length.tolist()
(['ab', 'bc'], [100.0, 100.0])
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import scipy.sparse as sp

from drive_irl.errors import DriveIRLError

__all__ = ["NetworkTableError", "local_projection", "network_from_tables", "write_sumo_net"]


class NetworkTableError(DriveIRLError):
    """A link or node table cannot describe a road network (the message names the table, row and column)."""


def local_projection(lon: np.ndarray, lat: np.ndarray):
    """An azimuthal equidistant projection (pyproj.Proj) centred on the mean of ``lon``, ``lat`` [deg]."""
    import pyproj

    return pyproj.Proj(proj="aeqd", lat_0=float(np.mean(lat)), lon_0=float(np.mean(lon)), datum="WGS84",
                       units="m")


def _numeric(df: pd.DataFrame, col: str, what: str) -> np.ndarray:
    v = pd.to_numeric(df[col], errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(v)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise NetworkTableError(f"{what}: row {i} (id {df['id'].iloc[i]!r}): column '{col}' is "
                                f"{df[col].iloc[i]!r}, expected a finite number")
    return v


def network_from_tables(
    links: pd.DataFrame,
    nodes: pd.DataFrame,
    *,
    name: str = "tables",
    proj=None,
    lengths: str = "auto",
):
    """Build the matcher's :class:`~drive_irl.sources.traces.Network` from link and node tables.

    Parameters
    ----------
    links : DataFrame, one row per directed link
        ``id``, ``from_node``, ``to_node``; optional ``length`` [m] and ``shape`` (see the module docstring).
    nodes : DataFrame, one row per node
        ``id`` and ``x, y`` [m] or ``lon, lat`` [deg].
    name : str
        Shown in messages in place of a file name.
    proj : pyproj.Proj, optional
        With ``lon, lat`` nodes: the projection to use (default :func:`local_projection` of the nodes).
    lengths : {"auto", "column", "geometry"}
        Where link lengths [m] come from: the ``length`` column, the polylines, or (``auto``) the column when it
        is consistent with the polylines (see the module docstring) and the polylines otherwise.

    Returns
    -------
    Network
        ``edge_ids`` in the links' row order; ``proj`` set when the nodes are lon/lat (traces may then be given
        in lon/lat), ``reverse`` (E,) the index of each link's U-turn partner (-1 for none).

    Raises
    ------
    NetworkTableError
        A missing column, a node without coordinates (row and id named), a link naming an unknown node, a
        duplicate link id, or no links.
    """
    from drive_irl.sources.match_network import Network

    if lengths not in ("auto", "column", "geometry"):
        raise NetworkTableError(f"{name}: lengths must be 'auto', 'column' or 'geometry', got {lengths!r}")
    for tab, need in (("links", ("id", "from_node", "to_node")), ("nodes", ("id",))):
        df = links if tab == "links" else nodes
        miss = [c for c in need if c not in df.columns]
        if miss:
            raise NetworkTableError(f"{name}: the {tab} table lacks column(s) {miss}; got {list(df.columns)}")
    geo = {"lon", "lat"} <= set(nodes.columns) and not {"x", "y"} <= set(nodes.columns)
    if not geo and not {"x", "y"} <= set(nodes.columns):
        raise NetworkTableError(f"{name}: the nodes have no coordinates: expected columns x, y [m] or lon, lat "
                                f"[deg]; got {list(nodes.columns)}")
    if len(links) == 0:
        raise NetworkTableError(f"{name}: the links table is empty")
    cx, cy = ("lon", "lat") if geo else ("x", "y")
    nx, ny = _numeric(nodes, cx, f"{name}: nodes"), _numeric(nodes, cy, f"{name}: nodes")
    if geo:
        proj = proj if proj is not None else local_projection(nx, ny)
        nx, ny = (np.asarray(a, dtype=float) for a in proj(nx, ny))
    else:
        proj = None
    node_ids = nodes["id"].astype(str).to_numpy()
    if len(set(node_ids)) != len(node_ids):
        dup = pd.Series(node_ids).duplicated()
        raise NetworkTableError(f"{name}: nodes: duplicate node id {node_ids[int(np.argmax(dup))]!r}")
    pos = {n: i for i, n in enumerate(node_ids)}
    ids = links["id"].astype(str).to_numpy()
    if len(set(ids)) != len(ids):
        dup = pd.Series(ids).duplicated()
        raise NetworkTableError(f"{name}: links: duplicate link id {ids[int(np.argmax(dup))]!r}")
    fr, to = links["from_node"].astype(str).to_numpy(), links["to_node"].astype(str).to_numpy()
    fi = np.array([pos.get(n, -1) for n in fr])
    ti = np.array([pos.get(n, -1) for n in to])
    for col, arr, src in (("from_node", fi, fr), ("to_node", ti, to)):
        if (arr < 0).any():
            i = int(np.flatnonzero(arr < 0)[0])
            raise NetworkTableError(f"{name}: links: row {i} (id {ids[i]!r}): {col} {src[i]!r} is not in the "
                                    "nodes table")
    E = len(ids)
    # Polylines: the given shapes, else the straight line between the end nodes (vectorised: OSM graphs hold
    # tens of thousands of straight links).
    shapes = links["shape"].to_numpy() if "shape" in links.columns else np.full(E, None)
    has = np.array([isinstance(v, str) and bool(v.strip()) for v in shapes], dtype=bool)
    straight = np.flatnonzero(~has)
    seg_parts = [np.column_stack([nx[fi[straight]], ny[fi[straight]], nx[ti[straight]], ny[ti[straight]]])]
    edge_parts, off_parts = [straight], [np.zeros(len(straight))]
    poly_len = np.zeros(E)
    poly_len[straight] = np.hypot(nx[ti[straight]] - nx[fi[straight]], ny[ti[straight]] - ny[fi[straight]])
    for i in np.flatnonzero(has):
        try:
            pts = np.array([[float(v) for v in p.split(",")] for p in shapes[i].split()], dtype=float)
        except ValueError:
            pts = None
        if pts is None or pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2 or not np.isfinite(pts).all():
            raise NetworkTableError(f"{name}: links: row {i} (id {ids[i]!r}): shape {shapes[i]!r} is not "
                                    "'x,y x,y ...' with at least two points")
        if geo:
            pts = np.column_stack(proj(pts[:, 0], pts[:, 1]))
        d = np.hypot(*np.diff(pts, axis=0).T)
        poly_len[i] = float(d.sum())
        seg_parts.append(np.column_stack([pts[:-1], pts[1:]]))
        edge_parts.append(np.full(len(d), i))
        off_parts.append(np.concatenate([[0.0], np.cumsum(d)[:-1]]))
    segs, seg_edge, seg_off = seg_parts, edge_parts, off_parts
    source = "geometry"
    if "length" in links.columns and lengths != "geometry":
        length = _numeric(links, "length", f"{name}: links")
        if (length < 0).any():
            i = int(np.flatnonzero(length < 0)[0])
            raise NetworkTableError(f"{name}: links: row {i} (id {ids[i]!r}): length {length[i]:g} m is negative")
        # A road is never shorter than its drawing: many such links mean the column is not metres of this frame
        # (tolerance 5% for rounding and projection; 1% of the links for drawing errors).
        short = float(np.mean(length < 0.95 * poly_len - 1.0))
        if lengths == "column" or short <= 0.01:
            source = "column"
        else:
            length = poly_len.copy()
            source = f"geometry ({short:.0%} of the length column shorter than the drawn links)"
    else:
        length = poly_len.copy()
    length = np.maximum(length, 1e-3)  # a zero-length link (duplicate nodes) still needs a positive weight
    seg_edge_a = np.concatenate(seg_edge)
    seg_scale = (length / np.maximum(poly_len, 1e-9))[seg_edge_a]
    # Successors: f follows e where e ends at f's start node. graph[e, f] = length[f] (as for SUMO networks:
    # a path's weight runs from the end of its first link to the end of its last).
    order = np.argsort(fi, kind="stable")
    starts = np.searchsorted(fi[order], np.arange(len(node_ids) + 1))
    counts = starts[ti + 1] - starts[ti]
    rows = np.repeat(np.arange(E), counts)
    # successors of e: the links starting at e's end node, order[starts[ti[e]] : starts[ti[e] + 1]]
    within = np.arange(len(rows)) - np.repeat(np.cumsum(counts) - counts, counts)
    cols = order[np.repeat(starts[ti], counts) + within] if rows.size else np.empty(0, int)
    graph = sp.csr_matrix((length[cols] + 1e-6, (rows, cols)), shape=(E, E))
    # The U-turn partner: the link from e's end node back to its start node.
    key = {(a, b): i for i, (a, b) in enumerate(zip(fi.tolist(), ti.tolist()))}
    reverse = np.array([key.get((b, a), -1) if a != b else -1 for a, b in zip(fi.tolist(), ti.tolist())])
    out = Network(Path(name), list(ids), length, graph, np.concatenate(segs), seg_edge_a, np.concatenate(seg_off),
                  seg_scale, proj, np.zeros(2), reverse=reverse)
    out.length_source = source
    return out


def write_sumo_net(links: pd.DataFrame, nodes: pd.DataFrame, path, *, speed: float = 13.89,
                   name: str = "tables") -> Path:
    """Build a SUMO ``.net.xml`` from link/node tables with ``netconvert`` (plain nodes/edges XML).

    For SUMO's own tools (sumolib's ``mapTrace``, the road-network MDP of :func:`drive_irl.mdp.roads.road_network`)
    on a table network. Link ids are kept as edge ids; self-loop links (SUMO has none) are left out and
    returned in ``path``'s companion list. Nodes need ``x, y`` [m] (project lon/lat first). Coordinates are kept
    (``--offset.disable-normalization``); no internal links; one lane per edge; ``speed`` [m/s] where the links
    have no ``speed`` column.

    Returns
    -------
    Path
        The network file, written atomically.

    Raises
    ------
    NetworkTableError
        Nodes without ``x, y``, or netconvert failing (its message quoted).
    """
    import subprocess
    import tempfile
    from xml.sax.saxutils import quoteattr

    from drive_irl.schema import atomic_write
    from drive_irl.sources.sumo_base import sumo_home

    if not {"x", "y"} <= set(nodes.columns):
        raise NetworkTableError(f"{name}: netconvert needs node columns x, y [m]; got {list(nodes.columns)}")
    exe = Path(sumo_home()) / "bin" / "netconvert"
    out = Path(path)
    with tempfile.TemporaryDirectory() as tmp:
        nx, ex = Path(tmp) / "n.nod.xml", Path(tmp) / "e.edg.xml"
        with open(nx, "w", encoding="utf-8") as fh:
            fh.write("<nodes>\n")
            fh.writelines(f'  <node id={quoteattr(i)} x="{x:.3f}" y="{y:.3f}"/>\n' for i, x, y in zip(nodes["id"].astype(str), nodes["x"].astype(float), nodes["y"].astype(float)))
            fh.write("</nodes>\n")
        sp_ = links["speed"].astype(float) if "speed" in links.columns else pd.Series(speed, index=links.index)
        with open(ex, "w", encoding="utf-8") as fh:
            fh.write("<edges>\n")
            for i, a, b, v in zip(links["id"].astype(str), links["from_node"].astype(str),
                                  links["to_node"].astype(str), sp_):
                if a != b:
                    fh.write(f'  <edge id={quoteattr(i)} from={quoteattr(a)} to={quoteattr(b)} numLanes="1" '
                             f'speed="{v:.2f}"/>\n')
            fh.write("</edges>\n")

        def build(tmp_out: str) -> None:
            r = subprocess.run([str(exe), "-n", str(nx), "-e", str(ex), "-o", tmp_out, "--offset.disable-normalization",
                                "--no-internal-links", "--no-warnings", "--junctions.join", "false"],
                               capture_output=True, text=True, check=False)
            if r.returncode != 0:
                raise NetworkTableError(f"{name}: netconvert failed: {r.stderr.strip()[-500:]}")

        return atomic_write(out, build)
