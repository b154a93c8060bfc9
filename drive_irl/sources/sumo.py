"""SUMO as a source of demonstrations: run a scenario with libsumo, or read SUMO's FCD output, into the
trajectory table (:mod:`drive_irl.schema`).

SUMO is behind this one adapter: the rest of drive_irl never imports libsumo, traci or sumolib for running a
simulation. libsumo (SUMO in-process, per-call getters: ~50k vehicle-rows/s) is used when installed; traci (a
socket per call, ~20x slower) is the fallback.

Conventions of the table this module writes
-------------------------------------------
- ``t`` is SUMO's simulation time as SUMO's own outputs label it (FCD, ``depart``): a vehicle inserted at time 0
  has its first row at ``t = 0``. libsumo's ``simulation.getTime()`` after a step is one step later than that
  label, so the recorder uses ``getTime() - deltaT`` and a libsumo run and the FCD file of the same run give
  the same rows (tested).
- ``lane`` is SUMO's lane index, 0 = rightmost; ``lanes`` the lane count of the edge the vehicle is on (internal
  junction edges, ids starting with ``:``, included as SUMO reports them).
- ``gap`` is the bumper-to-bumper distance to the leader on the vehicle's lanes ahead [m]: libsumo's
  ``getLeader`` distance plus the follower's ``minGap`` (``getLeader`` leaves the minGap out; FCD's ``leaderGap``
  includes it, so FCD values are taken as they are). NaN when SUMO sees no leader within the look-ahead.
- ``crashed``: the vehicle is in SUMO's list of colliding vehicles at this step (collision detection as
  configured, e.g. ``--collision.action warn`` in the shipped scenarios keeps them driving).
- ``teleported`` (extra column, bool): SUMO teleports the vehicle (jam / collision teleport) at this step.
- ``style`` is the vehicle's vType id; ``episode`` the run index given by the caller; ``vehicle`` SUMO's id.
- ``action`` (see :func:`infer_actions`) is the meta-action between this row and the vehicle's next row.

Example
-------
>>> from drive_irl.sources.sumo import run_sumo
>>> df = run_sumo("scenarios/sumo/tiny_motorway/tiny_motorway.sumocfg", end=30)  # doctest: +SKIP
>>> sorted(df["style"].unique())  # doctest: +SKIP
['cautious', 'keep-right', 'speedy']
"""

from __future__ import annotations

import contextlib
import io
import itertools
import math
import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl import schema
from drive_irl.safe_files import iterparse_xml, parse_xml
from drive_irl.sources.sumo_base import SumoError, check_xml, sumo_home

__all__ = [
    "ACCEL_THRESHOLD",
    "SumoError",
    "check_xml",
    "infer_actions",
    "read_fcd",
    "run_sumo",
    "sumo_binary",
    "sumo_home",
]

#: |mean acceleration| over a step above which the step is FASTER / SLOWER rather than IDLE [m/s^2].
#: 0.5 m/s^2 sits above Krauss's dawdling noise at cruising speed for the shipped vTypes' sigma (<= 0.5) on
#: most steps, and below any deliberate speed change.
ACCEL_THRESHOLD = 0.5

#: Look-ahead for ``getLeader`` [m]; SUMO looks at least as far as the vehicle's braking distance anyway.
LEADER_LOOKAHEAD = 150.0


# --------------------------------------------------------------------------------------------------- setup


def sumo_binary(name: str = "sumo") -> str:
    """Path of a SUMO binary (``sumo``, ``netconvert``, ``duarouter``, ...)."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise SumoError(f"SUMO binary '{name}' not found in {path.parent}")
    return str(path)


def sumo_backend() -> Any:
    """libsumo if importable, else traci. libsumo's pyarrow version warning (a version-string check only) is
    swallowed."""
    sumo_home()
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            import libsumo
        return libsumo
    except ImportError:  # pragma: no cover - libsumo is a dependency
        import traci

        return traci


#: Root element each kind of SUMO input has (a route file given as --net is caught before SUMO starts).
def config_files(cfg: Path) -> list[tuple[str, Path]]:
    """(kind, path) of the net, route and additional files named in a ``.sumocfg``, resolved against it."""
    root = parse_xml(cfg, error=SumoError)
    out = []
    for tag, kind in (("net-file", "network"), ("route-files", "route file"), ("additional-files", "additional file")):
        for el in root.iter(tag):
            for name in (el.get("value") or "").split(","):
                if name.strip():
                    out.append((kind, (cfg.parent / name.strip()).resolve()))
    return out


# --------------------------------------------------------------------------------------------------- running


def run_sumo(
    sumocfg: str | os.PathLike | None = None,
    *,
    net: str | os.PathLike | None = None,
    routes: str | os.PathLike | Sequence[str | os.PathLike] | None = None,
    additional: Sequence[str | os.PathLike] = (),
    begin: float | None = None,
    end: float | None = None,
    vehicles: Iterable[str] | None = None,
    vtypes: Iterable[str] | None = None,
    episode: int = 0,
    seed: int | None = None,
    step_length: float | None = None,
    sumo_args: Sequence[str] = (),
    heading: bool = True,
    actions: bool = True,
    accel_threshold: float = ACCEL_THRESHOLD,
    skip_bad_routes: bool = False,
) -> pd.DataFrame:
    """Run a SUMO scenario and record vehicles per step into a trajectory table.

    Parameters
    ----------
    sumocfg : path, optional
        A ``.sumocfg``; or give ``net`` and ``routes`` instead (both may be combined with a config to override).
    net, routes, additional : paths, optional
        Network (``.net.xml``), route file(s) and additional files (vTypes, detectors, ...).
    begin, end : float, optional
        Simulation begin / end time [s]; default: the config's (SUMO's default end: when all vehicles left).
    vehicles, vtypes : iterable of str, optional
        Record only these vehicle ids / vehicles of these vType ids (both given: either matches). Default: all.
    episode : int
        Written into the ``episode`` column.
    seed : int, optional
        SUMO's random seed (``--seed``); default the config's.
    step_length : float, optional
        Simulation step [s]; default the config's (1 s in the shipped scenarios).
    sumo_args : sequence of str
        Further SUMO command-line options.
    heading : bool
        Record ``heading`` (one more getter per vehicle and step); NaN otherwise.
    actions : bool
        Fill ``action`` with :func:`infer_actions`.
    accel_threshold : float
        See :func:`infer_actions` [m/s^2].
    skip_bad_routes : bool
        Run the vehicles with valid routes and list the others (an edge not in the network, two unconnected
        edges) in ``attrs["drive_irl"]["skipped"]`` as ``{"vehicle", "reason"}`` (SUMO's
        ``--ignore-route-errors``). Default: the first bad route is an error.

    Returns
    -------
    pandas.DataFrame
        The trajectory table (coerced and validated) with the extra bool column ``teleported``, sorted by
        ``vehicle`` then ``t``. ``attrs["drive_irl"]`` holds the source, files, SUMO version and step length.

    Raises
    ------
    SumoError
        A file is missing or not well-formed XML (file and line named), or SUMO refuses to load the scenario
        (SUMO's own message), or nothing was given to run.
    """
    from drive_irl.validate import finite_float, optional, positive_float

    # times are checked here: SUMO itself only answers "Process Error" for a negative or reversed interval
    optional(finite_float, "begin", begin, min=0.0)
    optional(finite_float, "end", end, min=0.0)
    if begin is not None and end is not None and end <= begin:
        raise SumoError(f"end ({end} s) must be after begin ({begin} s)")
    optional(positive_float, "step_length", step_length)
    sumo_home()
    cmd = [sumo_binary("sumo")]
    files: list[tuple[str, Path]] = []
    if sumocfg is not None:
        cfg = check_xml(sumocfg, what="SUMO config")
        cmd += ["-c", str(cfg)]
        files += config_files(cfg)
    elif net is None or routes is None:
        raise SumoError("give a .sumocfg, or a network and route file(s)")
    if net is not None:
        cmd += ["-n", str(net)]
        files = [f for f in files if f[0] != "network"] + [("network", Path(net))]
    if routes is not None:
        rlist = [routes] if isinstance(routes, (str, os.PathLike)) else list(routes)
        cmd += ["-r", ",".join(str(r) for r in rlist)]
        files = [f for f in files if f[0] != "route file"] + [("route file", Path(r)) for r in rlist]
    if additional:
        cmd += ["-a", ",".join(str(a) for a in additional)]
        files += [("additional file", Path(a)) for a in additional]
    for kind, path in files:
        check_xml(path, what=kind)
    if begin is not None:
        cmd += ["-b", str(begin)]
    if end is not None:
        cmd += ["-e", str(end)]
    if seed is not None:
        cmd += ["--seed", str(seed)]
    if step_length is not None:
        cmd += ["--step-length", str(step_length)]
    cmd += ["--no-step-log", "true", "--duration-log.disable", "true", *map(str, sumo_args)]

    keep_ids = set(vehicles) if vehicles is not None else None
    keep_types = set(vtypes) if vtypes is not None else None
    skipped: list[dict[str, str]] = []
    tmpdir = tempfile.TemporaryDirectory(prefix="drive_irl_routes_") if skip_bad_routes else None
    if skip_bad_routes:
        net_path = next((p for kind, p in files if kind == "network"), None)
        route_paths = [p for kind, p in files if kind == "route file"]
        if net_path is None or not route_paths:
            raise SumoError("skip_bad_routes needs a network and route files")
        clean, skipped = _filter_routes(route_paths, net_path, Path(tmpdir.name))
        if "-r" in cmd:
            i = cmd.index("-r")
            del cmd[i:i + 2]
        cmd += ["-r", ",".join(str(c) for c in clean)]  # overrides the config's route-files
    ts = sumo_backend()
    fd, log_path = tempfile.mkstemp(prefix="drive_irl_sumo_", suffix=".log")
    os.close(fd)
    try:
        start_sumo(ts, cmd, log_path)
        try:
            cols = _record(ts, keep_ids, keep_types, heading)
        except SumoError:
            raise
        except Exception as exc:  # routes are loaded incrementally: a bad route surfaces during the run
            if type(exc).__name__ not in ("TraCIException", "FatalTraCIError"):
                raise
            raise SumoError(f"SUMO stopped: {' '.join(str(exc).split())}") from None
        version = ts.getVersion()[1] if hasattr(ts, "getVersion") else "?"
        dt = ts.simulation.getDeltaT()
    finally:
        with contextlib.suppress(Exception):
            ts.close()
        with contextlib.suppress(OSError):
            os.unlink(log_path)
        if tmpdir is not None:
            tmpdir.cleanup()
    df = _columns_to_table(cols, episode, accel_threshold if actions else None)
    df = schema.validate(schema.coerce(df, source="SUMO run"), source="SUMO run")
    # a requested id or vType that never drove is an error, not an empty table
    if keep_ids is not None or keep_types is not None:
        seen_ids = set(df["vehicle"].astype(str))
        seen_types = set(df["style"].astype(str))
        gone = sorted((keep_ids or set()) - seen_ids)
        gone_t = sorted((keep_types or set()) - seen_types)
        if (keep_ids is not None and keep_types is None and gone) or \
                (keep_types is not None and keep_ids is None and gone_t) or df.empty:
            what = f"vehicle id(s) {gone[:5]}" if gone else f"vType(s) {gone_t[:5]}"
            raise SumoError(f"--vehicles/--vtypes: {what} never drove in this run (the table would be empty "
                            "or miss them); check the ids against the route files")
    schema.set_meta(
        df,
        source="sumo",
        sumo_version=str(version),
        step_length=float(dt),
        files={str(p): kind for kind, p in files},
        accel_threshold=accel_threshold,
        gap="bumper-to-bumper (getLeader + minGap)",
        skipped=skipped,
    )
    return df


def start_sumo(ts: Any, cmd: list[str], log_path: str) -> None:
    """Start SUMO with its warnings and errors going to ``log_path``; turn load failures into SumoError."""
    try:
        ts.start(cmd + ["--error-log", log_path])
    except Exception as exc:  # libsumo raises TraCIException / FatalTraCIError, traci may raise others
        msg = Path(log_path).read_text(errors="replace").strip() if Path(log_path).exists() else ""
        lines = [ln for ln in msg.splitlines() if ln.startswith("Error")] or msg.splitlines()[-3:]
        text = " ".join((" ".join(lines) or str(exc)).split())
        raise SumoError("SUMO could not load the scenario: " + text.removeprefix("Error: ")) from None


def _filter_routes(route_files: list[Path], net: Path, out_dir: Path) -> tuple[list[Path], list[dict[str, str]]]:
    """Copies of the route files without the vehicles whose routes SUMO would refuse, and those vehicles.

    A ``<vehicle>``, ``<trip>`` or ``<flow>`` is left out when its route (inner ``<route>``, a referenced
    top-level ``<route>``, every route of a ``<routeDistribution>``, or a trip's ``from``/``to``/``via``) names
    an edge that is not in the network, or has two consecutive edges that the network does not connect
    (:func:`drive_irl.route_table.successor_map`). Everything else in the files is kept as it is.

    Returns
    -------
    (paths, skipped)
        The filtered files in ``out_dir``, and ``[{"vehicle", "file", "reason"}]``.
    """
    from drive_irl.route_table import successor_map
    from drive_irl.sources.sumo_base import read_sumolib_net

    succ = successor_map(read_sumolib_net(net, internal=False), vclass=None)
    skipped: list[dict[str, str]] = []
    out: list[Path] = []

    def problem(edges: list[str]) -> str | None:
        for k, e in enumerate(edges):
            if e not in succ:
                return f"edge {e!r} (position {k}) is not in the network {net.name}"
        for a, b in zip(edges[:-1], edges[1:]):
            if b not in succ[a]:
                return f"edge {a!r} is not connected to edge {b!r} in the network {net.name}"
        return None

    for k, path in enumerate(route_files):
        root = parse_xml(path, error=SumoError)
        tree = ET.ElementTree(root)
        named: dict[str, list[list[str]]] = {}
        for el in root:
            if el.tag == "route" and el.get("id"):
                named[el.get("id")] = [el.get("edges", "").split()]
            elif el.tag == "routeDistribution" and el.get("id"):
                named[el.get("id")] = [r.get("edges", "").split() for r in el.iter("route") if r.get("edges")]
        bad_named = {rid: p for rid, rs in named.items() for p in [next((q for q in map(problem, rs) if q), None)] if p}
        for el in list(root):
            if el.tag not in ("vehicle", "trip", "flow"):
                continue
            why = None
            inner = [r.get("edges", "").split() for r in el.iter("route") if r.get("edges")]
            for r in inner:
                why = why or problem(r)
            ref = el.get("route")
            if why is None and ref in bad_named:
                why = f"route {ref!r}: {bad_named[ref]}"
            if why is None and not inner and ref is None:
                ends = [el.get("from"), *(el.get("via") or "").split(), el.get("to")]
                for e in ends:
                    if e and e not in succ:
                        why = f"edge {e!r} is not in the network {net.name}"
                        break
            if why:
                root.remove(el)
                skipped.append({"vehicle": el.get("id", "?"), "file": str(path), "reason": why})
        dst = out_dir / f"{k}_{path.name}"
        tree.write(dst, encoding="UTF-8", xml_declaration=True)
        out.append(dst)
    return out, skipped


def _record(ts: Any, keep_ids: set[str] | None, keep_types: set[str] | None, heading: bool) -> dict[str, Any]:
    """Step the simulation to its end, recording one row per vehicle and step.

    Per step, each getter is mapped over all recorded vehicles; the table is assembled with numpy afterwards.
    """
    V, sim = ts.vehicle, ts.simulation
    get_pos, get_speed, get_lane_id, get_leader, get_angle = (
        V.getPosition, V.getSpeed, V.getLaneID, V.getLeader, V.getAngle)
    subset = keep_ids is not None or keep_types is not None
    info: dict[str, tuple[str, float, bool]] = {}  # vehicle -> (vType, minGap, recorded?)
    lanes: dict[str, tuple[str, int, int]] = {}  # lane id -> (edge id, lane index, lane count of the edge)
    c_vid: list = []
    c_pos: list = []
    c_speed: list = []
    c_angle: list = []
    c_lane: list = []
    c_lead: list = []
    step_t: list[float] = []
    step_n: list[int] = []
    events: list[tuple[float, str, int]] = []  # (t, vehicle, 0 collision | 1 teleport)
    dt = sim.getDeltaT()
    look = itertools.repeat(LEADER_LOOKAHEAD)
    # libsumo does not stop by itself at the configured end; -1 means "until every vehicle has arrived".
    end = sim.getEndTime() if hasattr(sim, "getEndTime") else -1.0
    while sim.getMinExpectedNumber() > 0 and (end < 0 or sim.getTime() < end - 1e-9):
        ts.simulationStep()
        t = sim.getTime() - dt
        ids = V.getIDList()
        if not ids:
            continue
        for vid in sim.getCollidingVehiclesIDList():
            events.append((t, vid, 0))
        for vid in sim.getStartingTeleportIDList():
            events.append((t, vid, 1))
        for vid in ids:
            if vid not in info:
                vt = V.getTypeID(vid)
                rec = not subset or (keep_ids is not None and vid in keep_ids) or (
                    keep_types is not None and vt in keep_types)
                info[vid] = (vt, V.getMinGap(vid), rec)
        if subset:
            ids = tuple(v for v in ids if info[v][2])
            if not ids:
                continue
        # One getter at a time over all vehicles (map runs the loop in C): the Python around the calls costs
        # about as much as the calls themselves when written as a per-vehicle loop.
        lane = list(map(get_lane_id, ids))
        for ln in set(lane).difference(lanes):
            edge = ts.lane.getEdgeID(ln)
            lanes[ln] = (edge, int(ln.rsplit("_", 1)[1]), ts.edge.getLaneNumber(edge))
        lead = list(map(get_leader, ids, look))
        if subset:  # the leader may not be recorded: its speed now
            lead = [(ld[0], ld[1], get_speed(ld[0])) if ld and ld[0] else ld for ld in lead]
        c_vid.append(ids)
        c_pos.append(list(map(get_pos, ids)))
        c_speed.append(list(map(get_speed, ids)))
        c_angle.append(list(map(get_angle, ids)) if heading else [0.0] * len(ids))
        c_lane.append(lane)
        c_lead.append(lead)
        step_t.append(t)
        step_n.append(len(ids))
    chain = itertools.chain.from_iterable
    rows = {"vid": list(chain(c_vid)), "pos": list(chain(c_pos)), "speed": list(chain(c_speed)),
            "angle": list(chain(c_angle)), "lane": list(chain(c_lane)), "lead": list(chain(c_lead))}
    return {"rows": rows, "step_t": step_t, "step_n": step_n, "events": events, "info": info, "lanes": lanes,
            "heading": heading, "subset": subset}


def _accel(t: np.ndarray, v: np.ndarray, veh: np.ndarray) -> np.ndarray:
    """SUMO's acceleration from rows sorted by vehicle then time: ``(v[t] - v[t - dt]) / dt``, 0 on a
    vehicle's first row.

    This is exactly what ``vehicle.getAcceleration`` returns (equal to the last bit on the shipped scenarios,
    and the FCD ``acceleration`` agrees in ``tests/test_sumo_source.py``); computing it saves one getter per
    row, ~10% of the recording time.
    """
    a = np.zeros(len(t))
    if len(t) > 1:
        same = veh[1:] == veh[:-1]
        dt = np.where(same, t[1:] - t[:-1], 1.0)
        a[1:] = np.where(same, (v[1:] - v[:-1]) / dt, 0.0)
    return a


def _columns_to_table(rec: dict[str, Any], episode: int, accel_threshold: float | None = None) -> pd.DataFrame:
    """The recorded columns as a table sorted by vehicle then time; with ``accel_threshold`` also the actions
    (:func:`infer_actions` on integer codes: the rows are sorted already)."""
    rows = rec["rows"]
    vid, pos, speed, angle, lane, lead = (rows[k] for k in ("vid", "pos", "speed", "angle", "lane", "lead"))
    n = len(vid)
    vid_arr = np.asarray(vid, dtype=object)
    step_idx = np.repeat(np.arange(len(rec["step_n"])), np.asarray(rec["step_n"], dtype=int))
    t = np.asarray(rec["step_t"], dtype=float)[step_idx]
    xy = np.asarray(pos, dtype=float).reshape(n, 2)
    speed = np.asarray(speed, dtype=float)
    info = rec["info"]
    lane_info = rec["lanes"]
    # Per-vehicle and per-lane facts through integer codes, not per-row dict lookups.
    code, uniq = pd.factorize(vid_arr)
    min_gap = np.array([info[v][1] for v in uniq], dtype=float)[code]
    lcode, luniq = pd.factorize(np.asarray(lane, dtype=object))
    lane_idx = np.array([lane_info[ln][1] for ln in luniq], dtype=np.int64)[lcode]
    n_lanes = np.array([lane_info[ln][2] for ln in luniq], dtype=np.int64)[lcode]
    has_lead = np.fromiter((bool(ld) and bool(ld[0]) for ld in lead), dtype=bool, count=n)
    gap = np.full(n, np.nan)
    lspeed = np.full(n, np.nan)
    n_veh = max(len(uniq), 1)
    row_key = step_idx.astype(np.int64) * n_veh + code  # unique per row: (step, vehicle)
    if has_lead.any():
        li = np.flatnonzero(has_lead)
        # overlapping vehicles (a collision) have gap 0, not a negative one (the schema's gap is >= 0)
        gap[li] = np.maximum(np.array([lead[i][1] for i in li], dtype=float) + min_gap[li], 0.0)
        if rec["subset"]:
            lspeed[li] = np.array([lead[i][2] for i in li], dtype=float)
        else:
            # Every leader is a recorded vehicle at the same step: look its speed up in this table.
            lc = pd.Index(uniq).get_indexer(np.array([lead[i][0] for i in li], dtype=object))
            want = step_idx[li].astype(np.int64) * n_veh + lc
            order = np.argsort(row_key, kind="stable")
            at = np.clip(np.searchsorted(row_key[order], want), 0, n - 1)
            ok = (lc >= 0) & (row_key[order][at] == want)
            lspeed[li[ok]] = speed[order[at[ok]]]
    crashed = np.zeros(n, dtype=bool)
    teleported = np.zeros(n, dtype=bool)
    if rec["events"] and n:
        step_of = {tt: k for k, tt in enumerate(rec["step_t"])}
        upos = {v: k for k, v in enumerate(uniq)}
        for kind, flag in ((0, crashed), (1, teleported)):
            keys = [step_of[et] * n_veh + upos[ev_] for et, ev_, k in rec["events"]
                    if k == kind and et in step_of and ev_ in upos]
            if keys:
                flag |= np.isin(row_key, np.asarray(keys, dtype=np.int64))
    heading = np.radians(90.0 - np.asarray(angle, dtype=float)) if rec["heading"] else np.full(n, np.nan)
    # One vehicle's rows together, in time order (what per-vehicle consumers expect): sort once, by the rank of
    # the vehicle id and the step, and build string columns from their few distinct values (Arrow take).
    rank = np.empty(len(uniq), dtype=np.int64)
    rank[np.argsort(np.asarray(uniq, dtype=str), kind="stable")] = np.arange(len(uniq))
    o = np.lexsort((step_idx, rank[code])) if n else np.arange(0)

    def strings(values: np.ndarray, codes: np.ndarray) -> Any:
        return pd.array(values, dtype="string").take(codes[o]) if n else pd.array([], dtype="string")

    actions = pd.array(np.full(n, None, dtype=object), dtype="string")
    if accel_threshold is not None and n:
        lane_edge = pd.factorize(np.array([lane_info[ln][0] for ln in luniq], dtype=object))[0]
        vs, es = code[o], lane_edge[lcode[o]]  # edge codes: lanes of one edge share one
        ac = np.full(n, -1, dtype=np.int64)
        if n > 1:
            ac[:-1] = _action_codes(vs[1:] == vs[:-1], t[o], speed[o], lane_idx[o].astype(float), es[1:] == es[:-1],
                                    accel_threshold)
        actions = _action_strings(ac)
    vtypes = np.array([info[v][0] for v in uniq], dtype=object)
    ledges = np.array([lane_info[ln][0] for ln in luniq], dtype=object)
    df = pd.DataFrame(
        {
            "episode": np.full(n, episode, dtype=np.int64),
            "vehicle": strings(np.asarray(uniq, dtype=object), code),
            "t": t[o],
            "x": xy[o, 0],
            "y": xy[o, 1],
            "speed": np.maximum(speed[o], 0.0),
            "accel": _accel(t[o], speed[o], code[o]),
            "heading": heading[o],
            "lane": pd.array(lane_idx[o], dtype="Int64"),
            "lanes": pd.array(n_lanes[o], dtype="Int64"),
            "edge": strings(ledges, lcode),
            "gap": gap[o],
            "leader_speed": lspeed[o],
            "crashed": crashed[o],
            "action": actions,
            "style": strings(vtypes, code),
            "teleported": teleported[o],
        }
    )
    return df


# --------------------------------------------------------------------------------------------------- actions


def infer_actions(df: pd.DataFrame, *, accel_threshold: float = ACCEL_THRESHOLD) -> pd.Series:
    """Infer the meta-action of each row from the vehicle's next row.

    Rules, for consecutive rows of one vehicle (same ``episode``, ``vehicle``; sorted by ``t``):

    1. same edge and the lane index went up: ``LANE_LEFT``; went down: ``LANE_RIGHT`` (lane 0 = rightmost).
       Lane indices on different edges are not comparable (a lane added on the right shifts them), so a step
       across an edge boundary is never a lane change.
    2. otherwise the mean acceleration over the step, ``(speed[t+1] - speed[t]) / (t[t+1] - t[t])``:
       above ``+accel_threshold``: ``FASTER``; below ``-accel_threshold``: ``SLOWER``; else ``IDLE``.

    The last row of each vehicle has no next row: its action is missing (NA).

    Parameters
    ----------
    df : pandas.DataFrame
        A trajectory table (any order).
    accel_threshold : float
        [m/s^2], default :data:`ACCEL_THRESHOLD`.

    Returns
    -------
    pandas.Series
        string dtype, aligned with ``df.index``.
    """
    order = np.lexsort((df["t"].to_numpy(dtype=float), df["vehicle"].astype(str).to_numpy(),
                        df["episode"].to_numpy()))
    key_e = df["episode"].to_numpy()[order]
    key_v = df["vehicle"].astype(str).to_numpy()[order]
    t = df["t"].to_numpy(dtype=float)[order]
    v = df["speed"].to_numpy(dtype=float)[order]
    lane = df["lane"].to_numpy(dtype=float, na_value=np.nan)[order]
    edge = df["edge"].astype(str).to_numpy()[order]
    n = len(df)
    codes = np.full(n, -1, dtype=np.int64)
    if n > 1:
        has_next = (key_e[1:] == key_e[:-1]) & (key_v[1:] == key_v[:-1])
        codes[:-1] = _action_codes(has_next, t, v, lane, edge[1:] == edge[:-1], accel_threshold)
    res = np.full(n, -1, dtype=np.int64)
    res[order] = codes
    return pd.Series(_action_strings(res), index=df.index, name="action")


def _action_codes(has_next: np.ndarray, t: np.ndarray, v: np.ndarray, lane: np.ndarray, same_edge: np.ndarray,
                  thr: float) -> np.ndarray:
    """Index into ``schema.ACTIONS`` of each row but the last (-1: no next row), rows sorted by vehicle, time."""
    dt = np.where(has_next, t[1:] - t[:-1], 1.0)
    acc = (v[1:] - v[:-1]) / np.where(dt > 0, dt, 1.0)
    dl = lane[1:] - lane[:-1]
    A = {a: i for i, a in enumerate(schema.ACTIONS)}
    c = np.where(acc > thr, A["FASTER"], np.where(acc < -thr, A["SLOWER"], A["IDLE"]))
    c = np.where(same_edge & (dl > 0), A["LANE_LEFT"], c)
    c = np.where(same_edge & (dl < 0), A["LANE_RIGHT"], c)
    return np.where(has_next, c, -1)


def _action_strings(codes: np.ndarray) -> Any:
    """String array of action names from codes (-1: missing)."""
    names = pd.array(list(schema.ACTIONS) + [None], dtype="string")
    return names.take(np.where(codes < 0, len(schema.ACTIONS), codes))


# --------------------------------------------------------------------------------------------------- FCD files


_FCD_XML = {"id": "vehicle", "x": "x", "y": "y", "speed": "speed", "acceleration": "accel", "angle": "angle",
            "lane": "lane_id", "type": "style", "leaderGap": "gap", "leaderSpeed": "leader_speed", "leaderID": "leader"}


def read_fcd(
    path: str | os.PathLike,
    *,
    net: str | os.PathLike | None = None,
    episode: int = 0,
    actions: bool = True,
    accel_threshold: float = ACCEL_THRESHOLD,
) -> pd.DataFrame:
    """Read a SUMO FCD output file (``--fcd-output``, XML or CSV) into the trajectory table.

    Best written with ``--fcd-output.attributes x,y,angle,type,speed,acceleration,lane,leaderID,leaderSpeed,
    leaderGap`` (what a :func:`run_sumo` table holds). Missing attributes become missing values (``accel``,
    ``gap``, ``leader_speed``); FCD's ``leaderGap`` already includes the minGap, i.e. is bumper-to-bumper.
    Collisions are not in FCD: ``crashed`` is False and ``teleported`` is not written.

    Parameters
    ----------
    path : path
        ``.xml`` (optionally ``.gz``) or ``.csv`` (SUMO's ``;``-separated CSV output).
    net : path, optional
        The network, for ``lanes`` (lane count per edge); without it ``lanes`` is missing.
    episode : int
        Written into ``episode``.

    Raises
    ------
    SumoError
        The file is missing, not valid XML (line named) or has no ``lane``/``x``/``y``/``speed``.
    """
    p = Path(path)
    if not p.exists():
        raise SumoError(f"{p}: no such FCD file")
    if p.suffix == ".csv":
        raw = pd.read_csv(p, sep=";")
        raw.columns = [c.split("_", 1)[1] if c.startswith(("vehicle_", "timestep_")) else c for c in raw.columns]
        if "time" not in raw.columns:
            raise SumoError(f"{p}: not a SUMO FCD CSV (no 'timestep_time' column); columns: {list(raw.columns)}")
        raw = raw[raw["id"].notna()] if "id" in raw.columns else raw
        rows = raw.rename(columns={k: v for k, v in _FCD_XML.items()} | {"time": "t"})
    else:
        recs: dict[str, list] = {k: [] for k in ["t", *_FCD_XML.values()]}
        n_steps = 0
        t = math.nan
        opener = _open_maybe_gz(p)
        with opener as fh:
            for ev, el in iterparse_xml(fh, ("start", "end"), error=SumoError, source=str(p)):
                if ev == "start" and el.tag == "timestep":
                    raw_t = el.get("time")
                    try:
                        t = float(raw_t)
                    except (TypeError, ValueError):
                        t = math.nan
                    if not math.isfinite(t):
                        raise SumoError(f"{p}: <timestep> number {n_steps + 1}: field 'time' is {raw_t!r}, "
                                        "expected a finite number [s]")
                    n_steps += 1
                elif ev == "end" and el.tag == "vehicle":
                    a = el.attrib
                    recs["t"].append(t)
                    for k, col in _FCD_XML.items():
                        recs[col].append(a.get(k))
                    el.clear()
                elif ev == "end" and el.tag == "timestep":
                    el.clear()
        rows = pd.DataFrame(recs)
    for need in ("vehicle", "x", "y", "speed", "lane_id"):
        if need not in rows.columns or (len(rows) and rows[need].isna().all()):
            what = {"lane_id": "lane", "vehicle": "id"}.get(need, need)
            raise SumoError(f"{p}: FCD records have no '{what}' attribute; write them with --fcd-output.attributes "
                            "x,y,angle,type,speed,acceleration,lane,leaderID,leaderSpeed,leaderGap")
    lane_id = rows["lane_id"].astype(str)
    edge = lane_id.str.rsplit("_", n=1).str[0]
    lane = pd.to_numeric(lane_id.str.rsplit("_", n=1).str[1], errors="coerce").astype("Int64")
    num = lambda c: pd.to_numeric(rows[c], errors="coerce").astype(float) if c in rows.columns else np.nan
    if net is not None:
        counts = lane_counts(net)
        lanes = pd.array([counts.get(e) for e in edge], dtype="Int64")
    else:
        lanes = pd.array([None] * len(rows), dtype="Int64")
    angle = num("angle")
    leader = rows["leader"] if "leader" in rows.columns else pd.Series([None] * len(rows))
    no_leader = leader.isna().to_numpy() | (leader.astype(str).to_numpy() == "")
    gap = np.where(no_leader, np.nan, np.maximum(num("gap"), 0.0))  # overlap (collision): gap 0
    lspeed = np.where(no_leader, np.nan, num("leader_speed"))
    df = pd.DataFrame({
        "episode": np.full(len(rows), episode, dtype=np.int64),
        "vehicle": rows["vehicle"].astype(str).to_numpy(),
        "t": num("t"),
        "x": num("x"),
        "y": num("y"),
        "speed": num("speed"),
        "accel": num("accel"),
        "heading": np.radians(90.0 - angle) if isinstance(angle, pd.Series) else np.nan,
        "lane": lane.to_numpy(),
        "lanes": lanes,
        "edge": edge.to_numpy(),
        "gap": gap,
        "leader_speed": lspeed,
        "crashed": np.zeros(len(rows), dtype=bool),
        "action": pd.array([None] * len(rows), dtype="string"),
        "style": (rows["style"].astype(str) if "style" in rows.columns else pd.Series(["unknown"] * len(rows))).to_numpy(),
    })
    df = df.sort_values(["episode", "vehicle", "t"], kind="stable").reset_index(drop=True)
    if actions:
        df["action"] = infer_actions(df, accel_threshold=accel_threshold)
    df = schema.validate(schema.coerce(df, source=str(p)), source=str(p))
    schema.set_meta(df, source="sumo-fcd", file=str(p), accel_threshold=accel_threshold)
    return df


def _open_maybe_gz(p: Path) -> Any:
    if p.suffix == ".gz":
        import gzip

        return gzip.open(p, "rb")
    return open(p, "rb")


def lane_counts(net: str | os.PathLike) -> dict[str, int]:
    """Lane count per edge id (internal edges included) from a .net.xml, without sumolib's full net build."""
    p = check_xml(net, what="network")
    counts: dict[str, int] = {}
    for _, el in iterparse_xml(p, ("end",), error=SumoError):
        if el.tag == "edge":
            counts[el.get("id")] = sum(1 for c in el if c.tag == "lane")
            el.clear()
    return counts
