"""The road-network options shared by ``routes fit | predict | evaluate`` and ``export``.

A network is either a SUMO ``--net NET.net.xml`` or tables ``--links LINKS --turns TURNS [--nodes NODES]``
(CSV or Parquet, see :mod:`drive_irl.features.road_tables`) with ``--features a,b,c``. Checked before any
output is created: exactly one of the two forms.
"""

from __future__ import annotations

import argparse
from typing import Any

from drive_irl.errors import DriveIRLError

__all__ = ["add_network_options", "check_network_options", "load_network", "network_label"]


def add_network_options(p: argparse.ArgumentParser, *, sumo_help: str = "SUMO network .net.xml") -> None:
    """Add ``--net`` and ``--links/--turns/--nodes/--features`` to a parser (one form required at run time)."""
    p.add_argument("--net", help=f"{sumo_help} (or give the network as tables with --links/--turns)")
    p.add_argument("--links", metavar="LINKS", help="link table, CSV or Parquet: id [, from_node, to_node, length, "
                   "speed, numeric cost columns; units in headers like travel_time[min]]")
    p.add_argument("--turns", metavar="TURNS", help="turn table, CSV or Parquet: from, to (link ids) [, numeric "
                   "per-turn cost columns]; default: every pair of links meeting at a node")
    p.add_argument("--nodes", metavar="NODES", help="node table, CSV or Parquet: id, x, y [m] (or lon, lat)")
    p.add_argument("--features", metavar="A,B,C", help="table networks: cost features (column names, comma-separated; "
                   "default: every numeric column but speed, plus link_constant)")


def check_network_options(args: argparse.Namespace) -> None:
    """Raise unless exactly one network form is given (``--net`` or ``--links``)."""
    if bool(args.net) == bool(args.links):
        raise DriveIRLError("give the network either as --net NET.net.xml or as --links LINKS [--turns TURNS] "
                            "[--nodes NODES], not both or neither")
    if args.net and (args.turns or args.nodes or args.features):
        raise DriveIRLError("--turns, --nodes and --features describe a table network; use them with --links")


def network_label(args: argparse.Namespace) -> str:
    """How the network is named in provenance: the SUMO file, or the link table."""
    return str(args.net) if args.net else str(args.links)


def load_network(args: argparse.Namespace, *, model: Any = None) -> Any:
    """The :class:`~drive_irl.mdp.roads.RoadNetwork` of the options (a table network takes the model's features)."""
    from drive_irl.mdp.road_cache import cached_road_network
    from drive_irl.mdp.roads import road_network_from_tables

    check_network_options(args)
    if args.links:
        feats = [f for f in args.features.split(",") if f.strip()] if args.features else None
        if feats is None and model is not None and model.mdp and model.mdp.get("features"):
            feats = list(model.mdp["features"])
        return road_network_from_tables(args.links, args.turns, args.nodes, features=feats)
    vclass = getattr(args, "vclass", None)
    kw: dict[str, Any] = {}
    vc: str | None = "passenger" if vclass is None else (None if vclass.lower() in ("all", "none") else vclass)
    if model is not None and model.mdp:
        kw = {"classes": model.mdp.get("classes"), "junction_types": model.mdp.get("junction_types")}
        if vclass is None:
            vc = model.mdp.get("vclass")
    # parsed once per file content, then loaded from $DRIVE_IRL_CACHE/roads (arrays, no pickle)
    return cached_road_network(args.net, vclass=vc, edge_csv=getattr(args, "edge_features", None), **kw)
