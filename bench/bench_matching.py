"""Map-matching accuracy on real GPS: drive_irl's robust HMM against sumolib's mapTrace and leuvenmapmatching.

Data (``../shared/data/real``, or ``--data``):

- ``kubicka-dev``: 20 real 1 Hz tracks, each with its OpenStreetMap graph and a hand-checked route (arc ids);
- ``beijing-taxi``: the manually matched sets ``beijing_set60`` and ``beijing_sparse`` on the Beijing graph.
  Their timestamps are placeholders (0, 1, 2, ...: the data set's README), so the fixes get a nominal 10 s
  interval (the median step between fixes is 76 m, 27 km/h at 10 s, a taxi's urban speed); "30 s" and "60 s"
  keep every 3rd and 6th fix (and the last).

Every matcher gets the same fixes in the same projected frame (kubicka: a local azimuthal equidistant
projection of each track's graph) and the same graph; for sumolib the link/node tables are written as plain
SUMO XML and built with ``netconvert`` (edge ids kept; its junction geometry shortens the edges a little, which
is sumolib's normal input). Parameters are each matcher's defaults or the paper's estimates, the same for every
track: drive_irl estimates sigma/beta/radius per trace (Newson & Krumm); mapTrace gets ``delta`` 50 m (its
candidate radius, the same as drive_irl's minimum) and ``fillGaps`` 5000 m; leuvenmapmatching's
DistanceMatcher gets ``max_dist`` 50 m, ``obs_noise`` 10 m, non-emitting states on.

Columns: mean edge-set Jaccard, exact-route share, Newson & Krumm's route mismatch fraction ((length added +
length missed) / true length, in metres of the drawn links: Beijing's ``length`` column is "scaled by some
parameter" (its README) and a quarter of its links are shorter than the straight line between their nodes, so
the links' polyline lengths are used, for every matcher alike), rejected (traces with no route), traces per second (matching only; building
the matcher's network is timed apart, ``build s``; ``cpu s`` is the process CPU time of the matching, which
shared cores inflate less than wall time). A trace a matcher rejects or fails on counts as Jaccard 0,
mismatch 1; so does a peer taking longer on one trace than the larger of ``--peer-timeout`` seconds and
``--peer-per-fix`` seconds per fix (counted apart as
"timeouts": sumolib's path search is pure Python and slow on the 70,000-edge Beijing graph).

    nice .venv/bin/python bench/bench_matching.py [--quick] [--sets GLOB] [--no-leuven] [--no-sumolib]

Writes bench/results/bench_matching.{json,md}.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import os
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.sources.beijing import read_beijing_network, read_beijing_paths, read_beijing_trajectories
from drive_irl.sources.kubicka import read_kubicka
from drive_irl.sources.road_geometry import network_from_tables, write_sumo_net
from drive_irl.sources.traces import MapMatcher, route_accuracy

ROOT = Path(__file__).resolve().parents[1]
NOMINAL_DT = 10.0  # [s] Beijing fixes (placeholder timestamps), see the docstring


# --------------------------------------------------------------------------------------------------- data


def _xy_links_nodes(links: pd.DataFrame, nodes: pd.DataFrame, traces: pd.DataFrame):
    """Project lon/lat tables to one metric frame (the one drive_irl's adapter picks) for every matcher."""
    net = network_from_tables(links, nodes)
    if "lon" in nodes.columns:
        x, y = net.proj(nodes["lon"].to_numpy(), nodes["lat"].to_numpy())
        nodes = pd.DataFrame({"id": nodes["id"], "x": x, "y": y})
        tx, ty = net.proj(traces["lon"].to_numpy(), traces["lat"].to_numpy())
        traces = pd.DataFrame({"trace": traces["trace"], "t": traces["t"], "x": tx, "y": ty})
    return links, nodes, traces


def kubicka_cases(data: Path, quick: bool, n_quick: int = 4) -> list[dict]:
    tracks = read_kubicka(data / "kubicka-dev")
    if quick:
        tracks = sorted(tracks, key=lambda k: len(k.trace))[:n_quick]
    out = []
    for k in tracks:
        links, nodes, traces = _xy_links_nodes(k.links, k.nodes, k.trace)
        out.append({"set": "kubicka 1 Hz", "key": k.name, "links": links, "nodes": nodes, "traces": traces,
                    "truth": {k.name: k.truth["edges"].iloc[0].split()}})
    return out


def beijing_cases(data: Path, quick: bool, every: list[int]) -> list[dict]:
    net = read_beijing_network(data / "beijing-taxi")
    links = net.links[["id", "from_node", "to_node", "length"]]
    out = []
    for s in ("set60", "sparse"):
        mm = data / "beijing-taxi" / "manual_matched"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the published point counts are off by one in places (reader warns)
            tr = read_beijing_trajectories(mm / f"beijing_{s}.coor.txt")
        routes, _ = read_beijing_paths(mm / f"beijing_{s}.txt", net, trajectories=tr)
        truth = {r.id: r.edges.split() for r in routes.itertuples()}
        tr = tr[tr["trace"].isin(truth)]
        if quick:
            keep = sorted(truth)[:3]
            tr, truth = tr[tr["trace"].isin(keep)], {k: truth[k] for k in keep}
        tr = tr.assign(t=tr.groupby("trace").cumcount() * NOMINAL_DT)
        for k in every:
            step = max(1, round(k / NOMINAL_DT))
            pos = tr.groupby("trace").cumcount()
            last = ~tr["trace"].duplicated(keep="last")
            th = tr[(pos % step == 0) | last]
            out.append({"set": f"beijing {s} {k} s", "key": "beijing", "links": links, "nodes": net.nodes[["id", "x", "y"]],
                        "traces": th[["trace", "t", "x", "y"]], "truth": truth})
    return out


# --------------------------------------------------------------------------------------------------- matchers

PEER_TIMEOUT = [30.0, 0.15]  # [s] per trace, and [s] per fix, for the pure-Python peers (the larger applies)
TIMEOUTS: dict[str, int] = {}
# --peer-budget: [s] of wall time per peer and set (matching, and building the per-track networks of kubicka);
# traces left when it is spent are not run and count as rejected ("skipped"). None: no budget.
PEER_BUDGET: list = [None]
SPENT: dict[str, float] = {}
SKIPPED: dict[str, int] = {}


def _left(key: str) -> float:
    """Seconds of the peer's budget left for this set (inf without a budget)."""
    return float("inf") if PEER_BUDGET[0] is None else PEER_BUDGET[0] - SPENT.get(key, 0.0)


def _skip(key: str) -> bool:
    """True (and the trace counted as skipped) when the budget of ``key`` (set|peer) is spent."""
    if _left(key) > 0:
        return False
    SKIPPED[key] = SKIPPED.get(key, 0) + 1
    return True


class _Timeout(Exception):
    pass


def _limit(n_fixes: int, key: str = "") -> int:
    """Per-trace time limit [s]: the larger of the two limits, within what is left of the budget (>= 1 s)."""
    lim = max(PEER_TIMEOUT[0], PEER_TIMEOUT[1] * n_fixes)
    return max(1, math.ceil(min(lim, _left(key))))


@contextlib.contextmanager
def _time_limit(seconds: int):
    import signal

    def raise_(*_):
        raise _Timeout

    old = signal.signal(signal.SIGALRM, raise_)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def _lengths(case: dict, cache: dict) -> dict[str, float]:
    """Edge id -> length [m] of the drawn link (see the module docstring), the same for every matcher."""
    if case["key"] not in cache:
        net = network_from_tables(case["links"], case["nodes"], name=case["key"])
        cache[case["key"]] = dict(zip(net.edge_ids, net.length.tolist()))
    return cache[case["key"]]


def run_ours(case: dict, cache: dict) -> tuple[dict, float, float]:
    t0 = time.perf_counter()
    if case["key"] not in cache:
        cache[case["key"]] = MapMatcher.from_tables(case["links"], case["nodes"], name=case["key"])
    m = cache[case["key"]]
    t1 = time.perf_counter()
    routes, _ = m.match_many(case["traces"])
    pred = {r.id: r.edges.split() for r in routes.itertuples()}
    return pred, t1 - t0, time.perf_counter() - t1


def _sumo_net(case: dict, tmp: Path, cache: dict):
    if case["key"] in cache:
        return cache[case["key"]]
    import sumolib

    out = write_sumo_net(case["links"], case["nodes"], tmp / f"{case['key']}.net.xml", name=case["key"])
    with contextlib.redirect_stderr(io.StringIO()):
        net = sumolib.net.readNet(str(out))
    cache[case["key"]] = net
    return net


def run_sumolib(case: dict, cache: dict, tmp: Path) -> tuple[dict, float, float]:
    from sumolib.route import mapTrace

    key = case["set"] + "|sumolib mapTrace"
    pred: dict = {}
    if case["key"] not in cache and _left(key) <= 0:
        SKIPPED[key] = SKIPPED.get(key, 0) + case["traces"]["trace"].nunique()
        return pred, 0.0, 0.0
    t0 = time.perf_counter()
    shared = case["key"] == "beijing"  # one network for every Beijing set: built once, outside the budget
    net = _sumo_net(case, tmp, cache)
    t1 = time.perf_counter()
    if not shared:
        SPENT[key] = SPENT.get(key, 0.0) + t1 - t0
    for tid, g in case["traces"].groupby("trace", sort=False):
        pts = list(zip(g["x"].to_numpy(), g["y"].to_numpy()))
        if _skip(key):
            continue
        s0 = time.perf_counter()
        try:
            with contextlib.redirect_stdout(io.StringIO()), _time_limit(_limit(len(pts), key)):
                edges = mapTrace(pts, net, 50.0, fillGaps=5000.0)
        except _Timeout:
            TIMEOUTS[case["set"] + "|sumolib mapTrace"] = TIMEOUTS.get(case["set"] + "|sumolib mapTrace", 0) + 1
            continue
        except Exception:  # a peer's crash on one trace counts as a rejection
            continue
        finally:
            SPENT[key] = SPENT.get(key, 0.0) + time.perf_counter() - s0
        if edges:
            pred[str(tid)] = [e.getID() for e in edges]
    return pred, t1 - t0, time.perf_counter() - t1


def run_leuven(case: dict, cache: dict) -> tuple[dict, float, float]:
    from leuvenmapmatching.map.inmem import InMemMap
    from leuvenmapmatching.matcher.distance import DistanceMatcher

    key = case["set"] + "|leuvenmapmatching"
    if case["key"] not in cache and _left(key) <= 0:
        SKIPPED[key] = SKIPPED.get(key, 0) + case["traces"]["trace"].nunique()
        return {}, 0.0, 0.0
    t0 = time.perf_counter()
    if case["key"] not in cache:
        m = InMemMap(case["key"], use_latlon=False, use_rtree=True, index_edges=True)
        num = {str(n): i for i, n in enumerate(case["nodes"]["id"])}  # its R-tree wants integer node keys
        for r in case["nodes"].itertuples():
            m.add_node(num[str(r.id)], (float(r.y), float(r.x)))
        for r in case["links"].itertuples():
            if r.from_node != r.to_node:
                m.add_edge(num[str(r.from_node)], num[str(r.to_node)])
        arc = {(num[str(a)], num[str(b)]): str(i) for i, a, b in zip(case["links"]["id"], case["links"]["from_node"],
                                                                    case["links"]["to_node"])}
        cache[case["key"]] = (m, arc)
    m, arc = cache[case["key"]]
    t1 = time.perf_counter()
    if case["key"] != "beijing":
        SPENT[key] = SPENT.get(key, 0.0) + t1 - t0
    pred = {}
    import logging

    logging.getLogger("be.kuleuven.cs.dtai.mapmatching").setLevel(logging.ERROR)
    for tid, g in case["traces"].groupby("trace", sort=False):
        path = list(zip(g["y"].to_numpy(), g["x"].to_numpy()))
        if _skip(key):
            continue
        matcher = DistanceMatcher(m, max_dist=50, obs_noise=10, obs_noise_ne=10, non_emitting_states=True,
                                  max_lattice_width=8)
        s0 = time.perf_counter()
        try:
            with _time_limit(_limit(len(path), key)):
                matcher.match(path)
                nodes = matcher.path_pred_onlynodes
        except _Timeout:
            TIMEOUTS[case["set"] + "|leuvenmapmatching"] = TIMEOUTS.get(case["set"] + "|leuvenmapmatching", 0) + 1
            continue
        except Exception:
            continue
        finally:
            SPENT[key] = SPENT.get(key, 0.0) + time.perf_counter() - s0
        edges = [arc.get((a, b)) for a, b in zip(nodes, nodes[1:])]
        edges = [e for e in edges if e is not None]
        if edges:
            pred[str(tid)] = edges
    return pred, t1 - t0, time.perf_counter() - t1


# --------------------------------------------------------------------------------------------------- main


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="4 kubicka tracks, 3 Beijing traces per set at 10 and 30 s")
    ap.add_argument("--smoke", action="store_true",
                    help="make bench-quick's run: drive_irl's matcher alone on the 2 shortest kubicka tracks (the "
                         "peers take 10-12 CPU s per track); writes only bench/results/quick/matching.json")
    ap.add_argument("--data", default=str(ROOT.parent / "shared" / "data" / "real"), help="real data folder")
    ap.add_argument("--no-leuven", action="store_true", help="leave leuvenmapmatching out")
    ap.add_argument("--no-sumolib", action="store_true", help="leave sumolib's mapTrace out")
    ap.add_argument("--peer-timeout", type=float, default=30.0,
                    help="peers' time limit per trace [s] (default 30), or --peer-per-fix times its fixes if more")
    ap.add_argument("--peer-per-fix", type=float, default=0.15, help="peers' time limit per fix [s] (default 0.15)")
    ap.add_argument("--peer-budget", type=float, default=None,
                    help="peers' wall-time budget per set [s] (matching, and building kubicka's per-track networks); "
                    "traces left when it is spent are not run and count as rejected ('skipped'). Default: none")
    ap.add_argument("--sets", default="*", help="only the sets whose name matches this glob, e.g. 'beijing * 30 s' "
                    "(default: all)")
    ap.add_argument("--out", default="bench_matching", help="result name under bench/results")
    args = ap.parse_args()
    if args.smoke:  # no Beijing: its graph alone (70,000 edges) takes minutes to build
        if args.quick or args.sets != "*":
            ap.error("--smoke runs 2 kubicka tracks: it takes no --quick or --sets")
        args.quick, args.sets, args.no_sumolib, args.no_leuven = True, "kubicka 1 Hz", True, True
    PEER_TIMEOUT[:] = [args.peer_timeout, args.peer_per_fix]
    PEER_BUDGET[0] = args.peer_budget
    data = Path(args.data)
    if not data.is_dir():
        data = Path("/work/shared/data/real")
    import fnmatch

    every = [10, 30] if args.quick else [10, 30, 60]
    want = lambda s: fnmatch.fnmatch(s, args.sets)
    cases = ((kubicka_cases(data, args.quick, 2 if args.smoke else 4) if want("kubicka 1 Hz") else [])
             + [c for c in (beijing_cases(data, args.quick, every) if any(want(f"beijing {k} {e} s") for k in
                ("set60", "sparse") for e in every) else []) if want(c["set"])])
    if not cases:
        raise SystemExit(f"--sets {args.sets!r} matches no set")
    matchers = [("drive_irl", "ours")]
    if not args.no_sumolib:
        matchers.append(("sumolib mapTrace", "sumolib"))
    if not args.no_leuven:
        try:
            import leuvenmapmatching  # noqa: F401

            matchers.append(("leuvenmapmatching", "leuven"))
        except ImportError:
            print("leuvenmapmatching is not installed: left out", file=sys.stderr)
    caches: dict[str, dict] = {k: {} for _, k in matchers}
    length_cache: dict[str, dict] = {}
    acc: dict[tuple[str, str], dict] = {}
    res = ROOT / "bench" / "results"
    res.mkdir(parents=True, exist_ok=True)
    name = args.out + ("_quick" if args.quick else "") + ("_ours" if args.no_leuven and args.no_sumolib else "")
    with tempfile.TemporaryDirectory() as tmpd:
        tmp = Path(tmpd)
        for case in cases:
            lengths = _lengths(case, length_cache)
            for label, key in matchers:
                c0 = time.process_time()
                if key == "ours":
                    pred, build, match = run_ours(case, caches[key])
                elif key == "sumolib":
                    pred, build, match = run_sumolib(case, caches[key], tmp)
                else:
                    pred, build, match = run_leuven(case, caches[key])
                cpu = time.process_time() - c0
                a = acc.setdefault((case["set"], label), {"J": [], "exact": [], "mis": [], "rejected": 0, "n": 0,
                                                          "build": 0.0, "match": 0.0, "cpu": 0.0})
                for tid, truth in case["truth"].items():
                    r = route_accuracy({tid: pred[tid]} if tid in pred else {}, {tid: truth}, lengths=lengths)
                    a["J"].append(r["jaccard"])
                    a["exact"].append(r["exact"])
                    a["mis"].append(r["mismatch"])
                    a["rejected"] += int(tid not in pred)
                    a["n"] += 1
                a["build"] += build
                a["match"] += match
                a["cpu"] += cpu
                print(f"{case['set']:<22} {case['key']:<9} {label:<18} J={np.mean(a['J']):.3f} "
                      f"({a['n']} traces so far) {match:.1f} s", file=sys.stderr, flush=True)
            if not args.smoke:
                _write(acc, args, res, name, partial=True)  # a long run leaves what it has measured so far
    if args.smoke:
        sys.path.insert(0, str(ROOT / "bench"))
        from quick import write_quick

        m = {}
        for r in _rows(acc):
            k = r["matcher"].split()[0]
            m |= {f"{k}.traces_per_s": r["traces_per_s"], f"{k}.cpu_s_per_trace": r["cpu_s"] / r["traces"],
                  f"{k}.jaccard": r["jaccard"]}
        write_quick("matching", m, lower_is_better={k: k.endswith("cpu_s_per_trace") for k in m},
                    settings={"sets": args.sets, "kubicka_tracks": 2, "matchers": ["drive_irl"]})
        print(_headline(acc))
        return
    md = _write(acc, args, res, name, partial=False)
    print(md)
    print(_headline(acc))


def _rows(acc: dict) -> list[dict]:
    return [{"set": s, "matcher": label, "traces": a["n"], "jaccard": float(np.mean(a["J"])),
             "exact": float(np.mean(a["exact"])), "mismatch": float(np.mean(a["mis"])), "rejected": a["rejected"],
             "timeouts": TIMEOUTS.get(f"{s}|{label}", 0), "skipped": SKIPPED.get(f"{s}|{label}", 0),
             # traces/s over the traces it ran (skipped ones took no time)
             "traces_per_s": (a["n"] - SKIPPED.get(f"{s}|{label}", 0)) / max(a["match"], 1e-9),
             "build_s": a["build"], "cpu_s": a["cpu"], "per_trace_jaccard": [float(v) for v in a["J"]]}
            for (s, label), a in acc.items()]


def _write(acc: dict, args: argparse.Namespace, res: Path, name: str, *, partial: bool) -> str:
    rows = _rows(acc)
    lines = [("| set | matcher | traces | mean Jaccard | exact | mismatch | rejected (timeouts, skipped) | traces/s | "
              "cpu s | build s |"), "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['set']} | {r['matcher']} | {r['traces']} | {r['jaccard']:.3f} | {r['exact']:.2f} | "
                     f"{r['mismatch']:.3f} | {r['rejected']} ({r['timeouts']}, {r['skipped']}) | {r['traces_per_s']:.2f} | "
                     f"{r['cpu_s']:.1f} | {r['build_s']:.1f} |")
    cmd = "bench/bench_matching.py" + (" --quick" if args.quick else "") + (f" --sets '{args.sets}'" if args.sets != "*" else "") + (" --no-leuven" if args.no_leuven else "") + (" --no-sumolib" if args.no_sumolib else "") + (f" --peer-budget {args.peer_budget:g}" if args.peer_budget is not None else "") + (f" --peer-timeout {args.peer_timeout:g} --peer-per-fix {args.peer_per_fix:g}" if (args.peer_timeout, args.peer_per_fix) != (30.0, 0.15) else "")
    md = "\n".join([f"Command: `nice .venv/bin/python {cmd}` (peer time limit per trace: the larger of "
                    f"{args.peer_timeout:g} s and {args.peer_per_fix:g} s per fix)"
                    + (" -- PARTIAL: the run has not finished" if partial else ""), "", *lines, ""])
    (res / f"{name}.md").write_text(md)
    (res / f"{name}.json").write_text(json.dumps({"quick": args.quick, "partial": partial,
                                                  "nominal_dt_beijing_s": NOMINAL_DT, "rows": rows}, indent=1))
    return md


def _headline(acc: dict) -> str:
    """The issue's targets: kubicka mean Jaccard >= 0.97 with no track rejected; at 30 s better than both peers
    on every column (higher Jaccard and exact share, lower mismatch, more traces/s)."""
    rows = {(r["set"], r["matcher"]): r for r in _rows(acc)}
    out = ["headline:"]
    k = rows.get(("kubicka 1 Hz", "drive_irl"))
    if k:
        ok = k["jaccard"] >= 0.97 and k["rejected"] == 0
        out.append(f"  kubicka 1 Hz: drive_irl mean Jaccard {k['jaccard']:.3f}, {k['rejected']} of {k['traces']} "
                   f"rejected -> target (>= 0.97, none rejected) {'MET' if ok else 'NOT MET'}")
    for s in sorted({s for s, _ in rows if s.endswith(" 30 s")}):
        ours = rows.get((s, "drive_irl"))
        peers = [r for (s2, m), r in rows.items() if s2 == s and m != "drive_irl"]
        if not ours or not peers:
            continue
        cols = []
        for col, better in (("jaccard", max), ("exact", max), ("mismatch", min), ("traces_per_s", max)):
            best_peer = better(r[col] for r in peers)
            won = ours[col] > best_peer if better is max else ours[col] < best_peer
            cols.append(f"{col} {ours[col]:.3f} vs best peer {best_peer:.3f} {'better' if won else 'NOT better'}")
        out.append(f"  {s}: " + "; ".join(cols))
    return "\n".join(out)


if __name__ == "__main__":
    os.environ.setdefault("PYTHONWARNINGS", "ignore")
    main()
