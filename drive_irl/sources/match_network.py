"""The road network as the map matcher sees it: edges, their lengths, the edge graph and lane geometry as arrays
(:class:`Network`), read from a SUMO network (:func:`load_network`) or built from link/node tables
(:func:`drive_irl.sources.road_geometry.network_from_tables`).
"""

from __future__ import annotations

import contextlib
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse as sp
import shapely

from drive_irl.errors import DriveIRLError
from drive_irl.sources.sumo_base import SumoError, read_sumolib_net


class TraceError(DriveIRLError):
    """A trace is malformed or cannot be matched (the message names the trace and the point)."""


@dataclass
class Network:
    """A SUMO network reduced to what matching needs (arrays; built once per file).

    Attributes
    ----------
    path : Path
    edge_ids : list of str, length E
        Non-internal edges that the vehicle class may use; the edge index of everything below.
    length : ndarray, shape (E,)
        Edge length [m].
    graph : scipy.sparse.csr_matrix, shape (E, E)
        ``graph[e, f]`` = length of the shortest junction connection from ``e`` to ``f`` plus ``length[f]`` [m]
        (so a path's weight is the distance from the end of its first edge to the end of its last).
    seg : ndarray, shape (M, 4)
        Lane segments ``x0, y0, x1, y1`` [m]; ``seg_edge`` (M,) their edge index, ``seg_offset`` (M,) the lane
        position [m] at the segment start, ``seg_scale`` (M,) edge length / lane length (lanes of one edge
        differ slightly in length).
    proj : pyproj.Proj or None
        The network's projection (None for a Cartesian network); ``offset`` (2,) SUMO's netOffset [m].
    reverse : ndarray, shape (E,), optional
        Index of each edge's reverse (the edge between the same two nodes the other way; -1 for none): turns
        onto it are U-turns, which the matcher penalises.
    length_source : str
        Where ``length`` comes from: ``"lanes"`` (SUMO), ``"column"`` or ``"geometry"`` (table networks, see
        :func:`drive_irl.sources.road_geometry.network_from_tables`).
    """

    path: Path
    edge_ids: list[str]
    length: np.ndarray
    graph: sp.csr_matrix
    seg: np.ndarray
    seg_edge: np.ndarray
    seg_offset: np.ndarray
    seg_scale: np.ndarray
    proj: Any
    offset: np.ndarray
    index: dict[str, int] = field(default_factory=dict)
    reverse: np.ndarray | None = None
    length_source: str = "lanes"
    _tree: Any = None
    _sumolib_net: Any = None

    def __post_init__(self) -> None:
        self.index = {e: i for i, e in enumerate(self.edge_ids)}

    def segments_near(self, xy: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
        """All (fix, lane segment) pairs within ``radius`` [m]: ``(fix index (N,), segment index (N,))``.

        An R-tree over the segments themselves (shapely's ``STRtree``, built lazily once per network): exact
        distances, and built in a tenth of the time of a KD-tree over points sampled along the lanes (0.16 s
        against 1.5 s for the 70,000-link Beijing graph), which matching a few traces used to spend mostly on.
        """
        fix, seg = self._index().query(shapely.points(np.asarray(xy, dtype=float)), predicate="dwithin",
                                       distance=float(radius))
        return fix.astype(np.int64), seg.astype(np.int64)

    def nearest_distance(self, xy: np.ndarray) -> np.ndarray:
        """Distance [m] of each point (P, 2) to the nearest lane segment, shape (P,)."""
        _, dist = self._index().query_nearest(shapely.points(np.asarray(xy, dtype=float)), return_distance=True,
                                              all_matches=False)
        return np.asarray(dist, dtype=float)

    def _index(self) -> Any:
        if self._tree is None:
            self._tree = shapely.STRtree(shapely.linestrings(np.stack([self.seg[:, :2], self.seg[:, 2:]], axis=1)))
        return self._tree

    @property
    def sumolib_net(self) -> Any:
        """The sumolib Net (for sumolib's own tools, e.g. the mapTrace baseline), read lazily."""
        if self._sumolib_net is None:
            self._sumolib_net = read_sumolib_net(self.path, internal=False)
        return self._sumolib_net

    def xy_to_lonlat(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Network x/y [m] to lon/lat [deg]; arrays of the same shape."""
        if self.proj is None:
            raise TraceError(f"{self.path}: the network has no projection, so there is no lon/lat")
        return self.proj(np.asarray(x) - self.offset[0], np.asarray(y) - self.offset[1], inverse=True)

    def lonlat_to_xy(self, lon: np.ndarray, lat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """lon/lat [deg] to network x/y [m]."""
        if self.proj is None:
            raise TraceError(f"{self.path}: the network has no projection; give traces in x/y, not lon/lat")
        x, y = self.proj(np.asarray(lon, dtype=float), np.asarray(lat, dtype=float))
        return np.asarray(x) + self.offset[0], np.asarray(y) + self.offset[1]


_NET_CACHE: dict[tuple[str, float, str | None], Network] = {}


def load_network(path: str | os.PathLike, *, vclass: str | None = "passenger") -> Network:
    """Read a SUMO ``.net.xml`` into a :class:`Network` (cached per file and modification time).

    Raises
    ------
    SumoError
        The file is missing, not valid XML (line named), or not a SUMO network.
    """
    p = Path(path)
    if not p.exists():
        raise SumoError(f"{p}: no such network")
    key = (str(p.resolve()), p.stat().st_mtime, vclass)
    if key in _NET_CACHE:
        return _NET_CACHE[key]
    net = read_sumolib_net(p, internal=True)
    edges = [e for e in net.getEdges(withInternal=False) if vclass is None or e.allows(vclass)]
    if not edges:
        raise SumoError(f"{p}: the network has no edges that {vclass or 'vehicles'} may use")
    ids = [e.getID() for e in edges]
    idx = {e: i for i, e in enumerate(ids)}
    length = np.array([e.getLength() for e in edges], dtype=float)
    rows, cols, w = [], [], []
    segs, seg_edge, seg_off, seg_scale = [], [], [], []
    for i, e in enumerate(edges):
        best: dict[int, float] = {}
        for to, conns in e.getOutgoing().items():
            j = idx.get(to.getID())
            if j is None:
                continue
            for c in conns:
                if vclass is not None and not (c.getFromLane().allows(vclass) and c.getToLane().allows(vclass)):
                    continue
                via = c.getViaLaneID()
                vlen = 0.0
                if via:
                    with contextlib.suppress(Exception):
                        vlen = net.getLane(via).getLength()
                best[j] = min(best.get(j, math.inf), vlen)
        for j, vlen in best.items():
            rows.append(i)
            cols.append(j)
            w.append(vlen + length[j] + 1e-6)  # csgraph treats explicit 0 as "no arc"
        for lane in e.getLanes():
            if vclass is not None and not lane.allows(vclass):
                continue
            shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
            if len(shape) < 2:
                continue
            d = np.hypot(*np.diff(shape, axis=0).T)
            lane_len = max(float(d.sum()), 1e-9)
            segs.append(np.column_stack([shape[:-1], shape[1:]]))
            seg_edge.append(np.full(len(d), i))
            seg_off.append(np.concatenate([[0.0], np.cumsum(d)[:-1]]))
            seg_scale.append(np.full(len(d), length[i] / lane_len))
    E = len(ids)
    graph = sp.csr_matrix((w, (rows, cols)), shape=(E, E))
    loc = getattr(net, "_location", {}) or {}
    proj = None
    offset = np.zeros(2)
    if net.hasGeoProj():
        import pyproj

        proj = pyproj.Proj(loc["projParameter"])
        offset = np.asarray(net.getLocationOffset(), dtype=float)
    ends = {(e.getFromNode().getID(), e.getToNode().getID()): i for i, e in enumerate(edges)}
    reverse = np.array([ends.get((e.getToNode().getID(), e.getFromNode().getID()), -1) for e in edges])
    out = Network(p, ids, length, graph, np.concatenate(segs), np.concatenate(seg_edge), np.concatenate(seg_off),
                  np.concatenate(seg_scale), proj, offset, reverse=reverse)
    _NET_CACHE[key] = out
    return out
