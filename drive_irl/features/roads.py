"""Per-edge and per-turn features of a SUMO road network, read with sumolib, for route-choice IRL.

Ziebart et al. (2008), "Maximum Entropy Inverse Reinforcement Learning" (AAAI), described Pittsburgh road
segments by road type, speed, lanes and turn types; this module computes the same kind of description from a
SUMO ``.net.xml`` and turns it into *cost features*: non-negative quantities that add up along a route (a length,
a time, a count), so that a route's cost is ``sum over its turns of features @ weights`` with weights >= 0 and
Dijkstra stays valid.

Two tables describe the network:

* :func:`edge_table` -- one row per non-internal edge a vehicle class may use: ``length`` [m], ``speed`` (limit)
  [m/s], ``free_flow_time`` [s] (length / speed), ``lanes`` (lanes the class may use), ``priority`` (SUMO
  priority), ``type`` (edge type / road class), ``tls_end`` (the edge ends at a traffic light), plus any user
  columns from a CSV (:func:`add_edge_columns`).
* :func:`turn_table` -- one row per turn (a pair of edges joined by at least one connection the class may use):
  ``direction`` (``straight``, ``left``, ``right``, ``uturn``), ``minor`` (the best connection of the pair is a
  minor link, i.e. must yield), ``junction_type`` (SUMO node type).

:func:`cost_features` makes the (T, K) feature matrix over turns -- a turn's features are those of the edge it
enters plus those of the turn itself -- with a :class:`drive_irl.reward.FeatureSpec` (name, unit) per column.

Network reading errors (a missing file, malformed XML) raise :class:`NetworkError` naming the file and line.
"""

from __future__ import annotations

import os
import xml.sax
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.lazy import lazy_module
from drive_irl.specs import FeatureSpec

pd = lazy_module("pandas")

__all__ = [
    "DIRECTIONS",
    "CostFeatures",
    "NetworkError",
    "add_edge_columns",
    "cost_features",
    "edge_table",
    "read_net",
    "turn_table",
]

#: Turn directions, from SUMO's connection ``dir`` codes (s, l, r, t, L, R; partial turns fold to left/right).
DIRECTIONS: tuple[str, ...] = ("straight", "left", "right", "uturn")
_DIR_CODE = {"s": "straight", "l": "left", "L": "left", "r": "right", "R": "right", "t": "uturn", "invalid": "straight"}


class NetworkError(DriveIRLError):
    """A road network is missing, unreadable or unusable; the message names the file (and XML line)."""


def read_net(path: str | os.PathLike) -> Any:
    """Read a SUMO ``.net.xml`` with sumolib (connections included).

    Raises
    ------
    NetworkError
        If the file is missing or is not well-formed XML (the message names the file and the line), or has no
        edges.
    """
    import sumolib  # heavy import kept local: the route table does not need it

    path = Path(path)
    if not path.exists():
        raise NetworkError(f"{path}: no such network file")
    try:
        net = sumolib.net.readNet(str(path), withConnections=True, withPrograms=False)
    except xml.sax.SAXParseException as exc:
        raise NetworkError(f"{path}: line {exc.getLineNumber()}: malformed network XML: {exc.getMessage()}") from None
    except Exception as exc:  # sumolib fails with KeyError/AttributeError/... on missing attributes
        # sumolib's handler may trip over a missing attribute before the XML error itself; find that line
        where = _xml_error(path)
        if where:
            raise NetworkError(f"{path}: {where}") from None
        raise NetworkError(f"{path}: not a usable SUMO network (sumolib: {exc!r}); line {_sumolib_line(exc)}") from None
    if not net.getEdges(withInternal=False):
        raise NetworkError(f"{path}: network has no edges")
    return net


def _xml_error(path: Path) -> str | None:
    """``"line N: malformed XML: ..."`` if the file is not well-formed XML, else None (expat, streaming)."""
    import xml.parsers.expat

    p = xml.parsers.expat.ParserCreate()
    try:
        with open(path, "rb") as fh:
            p.ParseFile(fh)
    except xml.parsers.expat.ExpatError as exc:
        return f"line {exc.lineno}: malformed network XML: {xml.parsers.expat.ErrorString(exc.code)}"
    return None


def _sumolib_line(exc: BaseException) -> str:
    """The line sumolib's SAX parser had reached, when the traceback holds its locator (else 'unknown')."""
    tb = exc.__traceback__
    while tb is not None:
        loc = tb.tb_frame.f_locals.get("self")
        locator = getattr(loc, "_locator", None)
        if locator is not None and hasattr(locator, "getLineNumber"):
            return str(locator.getLineNumber())
        tb = tb.tb_next
    return "unknown"


def edge_table(net: Any, *, vclass: str | None = "passenger") -> pd.DataFrame:
    """One row per non-internal edge that ``vclass`` may use (all edges when ``vclass`` is None).

    Returns
    -------
    pandas.DataFrame
        Columns ``id``, ``length`` [m], ``speed`` [m/s], ``free_flow_time`` [s], ``lanes`` [-], ``priority``
        [-], ``type`` (str), ``tls_end`` (bool), ``from_node``, ``to_node``; in the network's edge order.
    """
    rows = []
    for e in net.getEdges(withInternal=False):
        if e.getFunction() in ("internal", "crossing", "walkingarea", "connector"):
            continue
        if vclass is not None and not e.allows(vclass):
            continue
        lanes = sum(1 for ln in e.getLanes() if vclass is None or ln.allows(vclass))
        speed = float(e.getSpeed())
        length = float(e.getLength())
        rows.append(
            {
                "id": e.getID(),
                "length": length,
                "speed": speed,
                "free_flow_time": length / max(speed, 0.1),
                "lanes": lanes,
                "priority": int(e.getPriority()),
                "type": e.getType() or "",
                "tls_end": "traffic_light" in (e.getToNode().getType() or ""),
                "from_node": e.getFromNode().getID(),
                "to_node": e.getToNode().getID(),
            }
        )
    if not rows:
        raise NetworkError(f"network has no edge that vehicle class {vclass!r} may use")
    return pd.DataFrame(rows)


def turn_table(net: Any, edges: pd.DataFrame, *, vclass: str | None = "passenger") -> pd.DataFrame:
    """One row per turn between two edges of ``edges`` joined by a connection ``vclass`` may use.

    Parallel lane connections between the same two edges are one turn; it is ``minor`` only if all of them are
    (SUMO link states in lower case or ``s``/``w``/``=`` must yield).

    Returns
    -------
    pandas.DataFrame
        Columns ``from``, ``to`` (edge ids), ``direction`` (one of :data:`DIRECTIONS`), ``minor`` (bool),
        ``junction_type`` (str); sorted by the row of ``from`` in ``edges``.
    """
    keep = set(edges["id"])
    rows = []
    for eid in edges["id"]:
        e = net.getEdge(eid)
        for to_edge, conns in e.getOutgoing().items():
            tid = to_edge.getID()
            if tid not in keep:
                continue
            ok = [c for c in conns if vclass is None or (c.getFromLane().allows(vclass) and c.getToLane().allows(vclass))]
            if not ok:
                continue
            major = any(c.getState() in ("M", "O") for c in ok)
            rows.append(
                {
                    "from": eid,
                    "to": tid,
                    "direction": _DIR_CODE.get(ok[0].getDirection(), "straight"),
                    "minor": not major,
                    "junction_type": e.getToNode().getType() or "",
                }
            )
    return pd.DataFrame(rows, columns=["from", "to", "direction", "minor", "junction_type"])


def add_edge_columns(edges: pd.DataFrame, path: str | os.PathLike) -> pd.DataFrame:
    """Join a user's per-edge columns from a CSV with an ``id`` column onto ``edges``.

    Every other column must be numeric and non-negative (it becomes a cost feature per traversal of the edge);
    an edge missing from the CSV gets 0.

    Raises
    ------
    NetworkError
        If the file lacks ``id``, has a non-numeric or negative value (row and column named), or names an edge
        that is not in the network.
    """
    path = Path(path)
    if not path.exists():
        raise NetworkError(f"{path}: no such edge-feature file")
    extra = pd.read_csv(path, dtype={"id": str})
    if "id" not in extra.columns:
        raise NetworkError(f"{path}: missing column 'id' (the SUMO edge id)")
    unknown = sorted(set(extra["id"]) - set(edges["id"]))
    if unknown:
        raise NetworkError(f"{path}: {len(unknown)} edge id(s) not in the network (or not usable by the vehicle class), e.g. {unknown[:3]}")
    cols = [c for c in extra.columns if c != "id"]
    for c in cols:
        v = pd.to_numeric(extra[c], errors="coerce")
        bad = v.isna() | (v < 0)
        if bad.any():
            row = int(np.flatnonzero(bad.to_numpy())[0])
            raise NetworkError(f"{path}: row {row + 2} column {c!r}: {extra[c].iloc[row]!r} is not a non-negative number")
        extra[c] = v.astype(float)
        if c in edges.columns:
            raise NetworkError(f"{path}: column {c!r} clashes with a built-in edge column")
    out = edges.merge(extra, on="id", how="left")
    out[cols] = out[cols].fillna(0.0)
    out.attrs["user_columns"] = cols
    return out


@dataclass
class CostFeatures:
    """Route-cost features: per edge (counted when a route enters the edge) and per turn.

    Attributes
    ----------
    edge_values : numpy.ndarray, shape (S, Ke)
        Feature ``k`` of edge ``s`` (row order of the edge table).
    turn_values : numpy.ndarray, shape (T, Kt)
        Feature ``k`` of turn ``t`` (row order of the turn table).
    edge_specs, turn_specs : list of FeatureSpec
        Names and units, Ke and Kt of them. The model's features are ``edge_specs + turn_specs``.
    """

    edge_values: np.ndarray
    turn_values: np.ndarray
    edge_specs: list[FeatureSpec]
    turn_specs: list[FeatureSpec]

    @property
    def specs(self) -> list[FeatureSpec]:
        return list(self.edge_specs) + list(self.turn_specs)

    @property
    def names(self) -> list[str]:
        return [s.name for s in self.specs]

    def on_turns(self, turn_to: np.ndarray) -> np.ndarray:
        """The (T, Ke + Kt) matrix: a turn carries the features of the edge it enters and its own."""
        return np.hstack([self.edge_values[turn_to], self.turn_values])


def cost_features(
    edges: pd.DataFrame, turns: pd.DataFrame, *, classes: list[str] | None = None, junction_types: list[str] | None = None
) -> CostFeatures:
    """Route-cost features of the edges and turns of a network, with names and units.

    A turn ``from -> to`` carries the features of the edge it enters, so a route's feature count is the sum over
    its turns (the origin edge is common to every route between the same pair and does not count). Features:

    * per edge: ``length`` [km], ``free_flow_time`` [min]; ``length_<class>`` [km] for each road class (edge
      ``type``; ``priority_<p>`` when types are empty); ``length_one_lane`` [km]; ``traffic_light`` [count]
      (the edge ends at a traffic light); every user column of :func:`add_edge_columns` (per traversal);
    * per turn: ``turn_left``, ``turn_right``, ``turn_uturn`` [count] (straight is the zero baseline);
      ``minor_link`` [count] (the turn must yield); ``junction_<type>`` [count] for junction types other than
      priority / traffic light (``right_before_left``, ...).

    Parameters
    ----------
    classes, junction_types : list of str, optional
        Road classes / junction types to make features for (default: those present, sorted); a model learned
        on one network is applied to another with the lists stored in the model.
    """
    length_km = edges["length"].to_numpy(float) / 1000.0
    ecols: list[np.ndarray] = [length_km, edges["free_flow_time"].to_numpy(float) / 60.0]
    especs = [
        FeatureSpec("length", "km", "edge length / 1000", "length of the edge entered"),
        FeatureSpec("free_flow_time", "min", "length / speed limit / 60", "free-flow travel time of the edge entered"),
    ]
    cls = road_class(edges)
    if classes is None:
        classes = sorted(set(cls))
    for c in classes:
        ecols.append(np.where(cls == c, length_km, 0.0))
        especs.append(FeatureSpec(f"length_{c}", "km", "edge length / 1000 if the edge is of this class", f"length on road class {c!r}"))
    ecols.append(np.where(edges["lanes"].to_numpy() <= 1, length_km, 0.0))
    especs.append(FeatureSpec("length_one_lane", "km", "edge length / 1000 if it has one usable lane", "length on single-lane roads"))
    ecols.append(edges["tls_end"].to_numpy(bool).astype(float))
    especs.append(FeatureSpec("traffic_light", "count", "1 if the edge entered ends at a traffic light", "traffic lights passed"))
    for c in edges.attrs.get("user_columns", []):
        ecols.append(edges[c].to_numpy(float))
        especs.append(FeatureSpec(c, "user", "as given in the edge-feature CSV, per traversal", f"user column {c!r}"))
    tcols: list[np.ndarray] = []
    tspecs: list[FeatureSpec] = []
    d = turns["direction"].to_numpy()
    for name in ("left", "right", "uturn"):
        tcols.append((d == name).astype(float))
        tspecs.append(FeatureSpec(f"turn_{name}", "count", f"1 for a {name} turn", f"{name} turns"))
    tcols.append(turns["minor"].to_numpy(bool).astype(float))
    tspecs.append(FeatureSpec("minor_link", "count", "1 if the turn's connections all yield", "turns from a minor link"))
    jt = turns["junction_type"].to_numpy()
    if junction_types is None:
        junction_types = sorted(set(jt) - {"priority", "traffic_light", "dead_end", ""})
    for j in junction_types:
        tcols.append((jt == j).astype(float))
        tspecs.append(FeatureSpec(f"junction_{j}", "count", f"1 at a {j} junction", f"turns at {j} junctions"))
    return CostFeatures(np.column_stack(ecols), np.column_stack(tcols) if tcols else np.zeros((len(turns), 0)), especs, tspecs)


def road_class(edges: pd.DataFrame) -> np.ndarray:
    t = edges["type"].fillna("").astype(str).to_numpy()
    pr = edges["priority"].astype(str).to_numpy()
    return np.where(t == "", np.char.add("priority_", pr.astype(str)), t).astype(object)
