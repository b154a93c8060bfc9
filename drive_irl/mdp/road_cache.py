"""A cache of parsed SUMO road networks as plain arrays, so that a second run skips the XML parsing.

Reading a ``.net.xml`` with sumolib builds a Python object per edge, lane and connection: about a second for a
small city, most of ``drive-irl routes predict``'s start-up (issue 21). :func:`cached_road_network` keys the
:class:`~drive_irl.mdp.roads.RoadNetwork` built from a file by the SHA-256 of the file's bytes (and of the edge
CSV's, and the reader's options), and keeps it as one ``.npz`` of arrays under ``$DRIVE_IRL_CACHE/roads``
(default ``~/.cache/drive_irl/roads``), written atomically. Loading it never runs code: ``numpy.load`` with
``allow_pickle=False`` (strings are stored as fixed-width unicode arrays, the rest as JSON text). A cache file
that does not load is ignored and rewritten; an unwritable cache directory only costs the parse.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.mdp.roads import RoadNetwork, road_network

__all__ = ["cached_road_network", "file_digest", "network_cache_dir"]

#: Bump when RoadNetwork's fields or the SUMO reader change meaning: old cache files are then not used.
CACHE_VERSION = 1


def network_cache_dir() -> Path:
    """``$DRIVE_IRL_CACHE/roads`` (default ``~/.cache/drive_irl/roads``)."""
    return Path(os.environ.get("DRIVE_IRL_CACHE", Path.home() / ".cache" / "drive_irl")) / "roads"


def file_digest(path: str | os.PathLike) -> str:
    """SHA-256 of a file's bytes (hex), read in 1 MiB blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _key(path: Path, *, vclass: str | None, edge_csv: str | os.PathLike | None, classes: list[str] | None,
         junction_types: list[str] | None) -> str:
    from drive_irl import __version__

    doc = {"v": CACHE_VERSION, "drive_irl": __version__, "net": file_digest(path), "vclass": vclass,
           "edge_csv": None if edge_csv is None else file_digest(edge_csv),
           "classes": None if classes is None else list(classes),
           "junction_types": None if junction_types is None else list(junction_types)}
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()[:32]


#: The RoadNetwork fields the cache stores. A network class with other public fields (a later version's) is not
#: cached at all, rather than cached without them.
_STORED = frozenset({"edge_ids", "turn_from", "turn_to", "features", "feature_specs", "n_edge_features",
                     "edge_features", "length", "free_flow_time", "meta"})


def _cacheable() -> bool:
    from dataclasses import fields

    return {f.name for f in fields(RoadNetwork) if not f.name.startswith("_")} == _STORED


def _to_arrays(net: RoadNetwork) -> dict[str, np.ndarray]:
    from dataclasses import asdict

    return {
        "edge_ids": np.array(net.edge_ids, dtype=str),
        "turn_from": net.turn_from, "turn_to": net.turn_to, "features": net.features,
        "edge_features": np.asarray(net.edge_features, dtype=float), "length": net.length,
        "free_flow_time": net.free_flow_time,
        "n_edge_features": np.array(net.n_edge_features),
        "feature_specs": np.array(json.dumps([asdict(s) for s in net.feature_specs])),
        "meta": np.array(json.dumps(net.meta)),
    }


def _from_arrays(z: Any) -> RoadNetwork:
    from drive_irl.specs import FeatureSpec

    return RoadNetwork(
        edge_ids=z["edge_ids"].tolist(), turn_from=z["turn_from"], turn_to=z["turn_to"], features=z["features"],
        feature_specs=[FeatureSpec(**d) for d in json.loads(str(z["feature_specs"]))],
        n_edge_features=int(z["n_edge_features"]), edge_features=z["edge_features"], length=z["length"],
        free_flow_time=z["free_flow_time"], meta=json.loads(str(z["meta"])))


def cached_road_network(
    path: str | os.PathLike,
    *,
    vclass: str | None = "passenger",
    edge_csv: str | os.PathLike | None = None,
    classes: list[str] | None = None,
    junction_types: list[str] | None = None,
    cache: bool = True,
) -> RoadNetwork:
    """:func:`drive_irl.mdp.roads.road_network` of a SUMO network file, through the array cache.

    Same arguments and the same network (arrays equal, same ids, features, metadata) as ``road_network(path,
    ...)``; the first call for a file's content parses it and stores the arrays, later calls load them.
    ``cache=False`` always parses (and writes nothing).

    Raises
    ------
    drive_irl.features.roads.NetworkError
        As :func:`road_network` (the file is parsed, and its errors raised, whenever it is not in the cache).

    Examples
    --------
    >>> net = cached_road_network("scenarios/routes/grid.net.xml")  # doctest: +SKIP
    """
    p = Path(path)
    opts = dict(vclass=vclass, edge_csv=edge_csv, classes=classes, junction_types=junction_types)
    if not cache or not p.is_file() or not _cacheable():
        return road_network(p, **opts)  # a missing file: road_network's own error
    f = network_cache_dir() / f"net-{_key(p, **opts)}.npz"
    if f.exists():
        try:
            with np.load(f, allow_pickle=False) as z:
                net = _from_arrays(z)
            net.meta["net"] = str(p)  # the same content may sit at another path
            return net
        except Exception:  # noqa: BLE001, S110 - a truncated or foreign file: parse again and overwrite it
            pass
    net = road_network(p, **opts)
    try:
        from drive_irl.schema import atomic_write

        f.parent.mkdir(parents=True, exist_ok=True)

        def write(tmp: str) -> None:
            with open(tmp, "wb") as fh:
                np.savez(fh, **_to_arrays(net))

        atomic_write(f, write)
    except OSError:
        pass  # a read-only cache directory is not an error: the network is parsed again next time
    return net
