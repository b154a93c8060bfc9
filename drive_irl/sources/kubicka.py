"""Reader for the map-matching data set of Kubicka et al. (2015): real 1 Hz GPS tracks with local road graphs.

M. Kubicka, A. Cela, P. Moulin, H. Mounier, S.I. Niculescu, "Dataset for testing and training of map-matching
algorithms", IEEE Intelligent Vehicles Symposium 2015 (Zenodo record 57731). Each track is a folder
``NNNNNNNN/`` holding four whitespace-separated text files named after it:

- ``.nodes``: ``lon lat`` [deg, WGS84] per row; the row index (from 0) is the node id;
- ``.arcs``: ``from to`` node ids per row, one directed arc each; the row index is the arc id;
- ``.track``: ``lon lat t`` per row, ``t`` [s];
- ``.route``: the hand-checked ground-truth route, one arc id per row in driving order.

Each track becomes a table network (links ``id, from_node, to_node, length`` [m, geodesic], nodes
``id, lon, lat``: the input of :func:`drive_irl.sources.road_geometry.network_from_tables`), a traces table
(``trace, t, lon, lat``) and a route table with the ground truth (``id, edges``). Hand-written: no library
reads this layout.

Examples
--------
>>> track = read_kubicka_track("../shared/data/real/kubicka-dev/00000000")  # doctest: +SKIP
>>> matcher = MapMatcher.from_tables(track.links, track.nodes)  # doctest: +SKIP
>>> out = matcher.match_all(track.trace)  # doctest: +SKIP
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError

__all__ = ["KubickaFormatError", "KubickaTrack", "read_kubicka", "read_kubicka_track"]


class KubickaFormatError(DriveIRLError):
    """A file of the kubicka layout does not read as documented (file and line named)."""


@dataclass(frozen=True)
class KubickaTrack:
    """One track of the data set as tables (see the module docstring for the columns)."""

    name: str
    links: pd.DataFrame
    nodes: pd.DataFrame
    trace: pd.DataFrame
    truth: pd.DataFrame


def _read(path: Path, ncols: int, *, integer: bool = False) -> np.ndarray:
    if not path.is_file():
        raise KubickaFormatError(f"{path}: no such file")
    rows = []
    with open(path, encoding="utf-8") as fh:
        for n, line in enumerate(fh, 1):
            parts = line.split()
            if not parts:
                continue
            if len(parts) != ncols:
                raise KubickaFormatError(f"{path}: line {n}: expected {ncols} fields, got {len(parts)}")
            try:
                vals = [int(p) for p in parts] if integer else [float(p) for p in parts]
            except ValueError:
                raise KubickaFormatError(f"{path}: line {n}: {line.strip()!r} is not "
                                         f"{'integers' if integer else 'numbers'}") from None
            if not integer and not np.isfinite(vals).all():
                raise KubickaFormatError(f"{path}: line {n}: non-finite number")
            rows.append(vals)
    return np.array(rows, dtype=np.int64 if integer else float).reshape(-1, ncols)


def read_kubicka_track(folder: str | os.PathLike) -> KubickaTrack:
    """Read one track folder ``NNNNNNNN/`` (its four files named after it).

    Raises
    ------
    KubickaFormatError
        A file is missing, a row does not parse, an arc names a node that does not exist, or the ground truth
        names an arc that does not exist (file and line named).
    """
    from pyproj import Geod

    d = Path(folder)
    name = d.name
    nodes = _read(d / f"{name}.nodes", 2)
    arcs = _read(d / f"{name}.arcs", 2, integer=True)
    track = _read(d / f"{name}.track", 3)
    route = _read(d / f"{name}.route", 1, integer=True)[:, 0]
    bad = (arcs < 0) | (arcs >= len(nodes))
    if bad.any():
        r = int(np.flatnonzero(bad.any(axis=1))[0])
        raise KubickaFormatError(f"{d / (name + '.arcs')}: line {r + 1}: node id out of range 0..{len(nodes) - 1}")
    bad_r = (route < 0) | (route >= len(arcs))
    if bad_r.any():
        r = int(np.flatnonzero(bad_r)[0])
        raise KubickaFormatError(f"{d / (name + '.route')}: line {r + 1}: arc {route[r]} out of range "
                                 f"0..{len(arcs) - 1}")
    lon, lat = nodes[:, 0], nodes[:, 1]
    _, _, length = Geod(ellps="WGS84").inv(lon[arcs[:, 0]], lat[arcs[:, 0]], lon[arcs[:, 1]], lat[arcs[:, 1]])
    links = pd.DataFrame({"id": np.arange(len(arcs)).astype(str), "from_node": arcs[:, 0].astype(str),
                          "to_node": arcs[:, 1].astype(str), "length": np.asarray(length, dtype=float)})
    node_tab = pd.DataFrame({"id": np.arange(len(nodes)).astype(str), "lon": lon, "lat": lat})
    trace = pd.DataFrame({"trace": name, "t": track[:, 2], "lon": track[:, 0], "lat": track[:, 1]})
    truth = pd.DataFrame({"id": [name], "edges": [" ".join(route.astype(str))]})
    return KubickaTrack(name, links, node_tab, trace.astype({"trace": str}), truth)


def read_kubicka(root: str | os.PathLike) -> list[KubickaTrack]:
    """Every track folder under ``root`` (those holding a ``.track`` file named after them), sorted by name."""
    r = Path(root)
    if not r.is_dir():
        raise KubickaFormatError(f"{r}: no such folder")
    folders = sorted(p for p in r.iterdir() if p.is_dir() and (p / f"{p.name}.track").is_file())
    if not folders:
        raise KubickaFormatError(f"{r}: no track folders (NNNNNNNN/NNNNNNNN.track) in it")
    return [read_kubicka_track(p) for p in folders]
