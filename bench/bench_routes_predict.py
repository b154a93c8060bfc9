"""Route prediction end to end: ``drive-irl routes predict`` against SUMO's ``duarouter`` on the same trips.

Two networks: the shipped small grid (``scenarios/routes/grid.net.xml``, 224 edges) and a ``netgenerate`` grid
(``--grid.number 30``: 3,480 edges); 4,000 trips from SUMO's ``randomTrips.py`` on each. Every run is a fresh
process, timed from the outside (start-up, imports, parsing, routing, writing): duarouter with Dijkstra and with
A*, and drive-irl with the fastest-route model (free-flow time) -- first with an empty network cache
(``DRIVE_IRL_CACHE`` a new folder: the XML is parsed), then warm (the parsed network loaded from the cache).
Rounds are interleaved; the best of each is reported, as routes per second. The cold and warm runs must write
the same routes (checked).

Run: ``nice python bench/bench_routes_predict.py [--trips 4000] [--grid 30] [--repeats 2] [--quick]``; writes
bench/results/routes_predict.{json,md}, or only bench/results/quick/routes_predict.json with ``--quick``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))


def sumo_home() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME)


def timed(cmd: list[str], env: dict | None = None) -> tuple[float, float]:
    """(wall seconds, CPU seconds: user + system of the finished child) of one run."""
    import resource

    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env, cwd=ROOT)
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def make_inputs(tmp: Path, grids: list[int], trips: int) -> dict[str, Path]:
    from drive_irl.irl.routes import make_reward
    from drive_irl.mdp.roads import road_network

    nets = {"small grid": ROOT / "scenarios" / "routes" / "grid.net.xml"}
    for grid in grids:
        big = tmp / f"grid{grid}.net.xml"
        subprocess.run([str(sumo_home() / "bin" / "netgenerate"), "--grid", "--grid.number", str(grid),
                        "--grid.length", "100", "--no-turnarounds", "true", "-o", str(big)], check=True,
                       capture_output=True)
        nets[f"netgenerate {grid}x{grid}"] = big
    out = {}
    for label, netf in nets.items():
        key = label.replace(" ", "_")
        tf = tmp / f"{key}.trips.xml"
        subprocess.run([sys.executable, str(sumo_home() / "tools" / "randomTrips.py"), "-n", str(netf), "-o", str(tf),
                        "-b", "0", "-e", str(trips), "-p", "1", "--seed", "42", "--validate"], check=True,
                       capture_output=True, cwd=tmp)
        net = road_network(netf)
        w = [0.0] * len(net.feature_names)
        w[net.feature_names.index("free_flow_time")] = 1.0
        model = tmp / f"{key}.model.json"
        make_reward(net, w, method="fastest", horizon=None, l2=0.0).save(model)
        out[label] = {"net": netf, "trips": tf, "model": model, "edges": net.n_states}
    return out


def count_trips(path: Path) -> int:
    return path.read_text().count("<trip ")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--trips", type=int, default=4000, help="trips per network (randomTrips.py -e)")
    ap.add_argument("--grid", type=int, nargs="+", default=[30],
                    help="netgenerate --grid.number of the large network(s): 30 = 3,480 edges, 70 = 19,320")
    ap.add_argument("--repeats", type=int, default=2, help="interleaved rounds (best kept)")
    ap.add_argument("--quick", action="store_true",
                    help="1,000 trips on the small grid only, one round (about 11 CPU s); writes only "
                         "bench/results/quick/routes_predict.json")
    ap.add_argument("--part", choices=["end-to-end", "search"], default="end-to-end",
                    help="end-to-end: fresh processes against duarouter; search: in one process, Dijkstra vs A* "
                         "on the same trips (routing only)")
    args = ap.parse_args()
    if args.quick:
        # the small grid only: a run there is mostly start-up (imports, parsing), what the <= 2x duarouter target
        # is about; a 10x10 netgenerate grid (360 edges) measured the same thing again at twice the cost
        args.trips, args.grid, args.repeats = 1000, [], 1
    if args.part == "search":
        return search_part(args)
    dua = str(sumo_home() / "bin" / "duarouter")
    rows = []
    with tempfile.TemporaryDirectory() as tmp_s:
        tmp = Path(tmp_s)
        inputs = make_inputs(tmp, args.grid, args.trips)
        for label, inp in inputs.items():
            n = count_trips(inp["trips"])
            times: dict[str, list[float]] = {"duarouter dijkstra": [], "duarouter astar": [],
                                             "drive-irl cold cache": [], "drive-irl warm cache": [],
                                             "drive-irl warm, A*": []}
            cpu: dict[str, list[float]] = {k: [] for k in times}
            cache = tmp / f"cache-{label.replace(' ', '_')}"
            outs = {}
            for r in range(args.repeats):
                for alg in ("dijkstra", "astar"):
                    w, c = timed([dua, "-n", str(inp["net"]), "--route-files", str(inp["trips"]), "-o",
                                  str(tmp / f"dua-{alg}.rou.xml"), "--routing-algorithm", alg, "--no-step-log",
                                  "--ignore-errors", "--no-warnings"])
                    times[f"duarouter {alg}"].append(w)
                    cpu[f"duarouter {alg}"].append(c)
                for phase in ("cold", "warm", "astar"):
                    if phase == "cold" and cache.exists():
                        shutil.rmtree(cache)
                    outf = tmp / f"pred-{phase}.rou.xml"
                    env = dict(os.environ, DRIVE_IRL_CACHE=str(cache), PYTHONPATH=str(ROOT))
                    key = "drive-irl warm, A*" if phase == "astar" else f"drive-irl {phase} cache"
                    w, c = timed([sys.executable, "-m", "drive_irl", "routes", "predict", "--net", str(inp["net"]),
                                  "--model", str(inp["model"]), "--trips", str(inp["trips"]), "--out", str(outf),
                                  "--quiet", "--force"] + (["--search", "astar"] if phase == "astar" else []), env=env)
                    times[key].append(w)
                    cpu[key].append(c)
                    outs[phase] = outf.read_text()
            row = {"network": label, "edges": inp["edges"], "trips": n, "seconds": times, "cpu_seconds": cpu,
                   "routes_per_s": {k: n / min(v) for k, v in times.items()},
                   "identical_cold_warm": outs["cold"] == outs["warm"] == outs["astar"]}
            best_dua = min(min(times["duarouter dijkstra"]), min(times["duarouter astar"]))
            row["warm_over_best_duarouter_time"] = min(times["drive-irl warm cache"]) / best_dua
            row["warm_over_duarouter_astar_time"] = min(times["drive-irl warm cache"]) / min(times["duarouter astar"])
            row["warm_over_duarouter_astar_cpu"] = min(cpu["drive-irl warm cache"]) / min(cpu["duarouter astar"])
            rows.append(row)
            print(json.dumps(row), flush=True)
    grids = " ".join(map(str, args.grid))
    lines = [f"`bench/bench_routes_predict.py --trips {args.trips} --grid {grids} --repeats {args.repeats}`, "
             f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} at the end (best of the interleaved rounds; "
             "every run a fresh process, end to end; CPU = user + system seconds of the process).", "",
             "| network | edges | trips | duarouter Dijkstra [routes/s] | duarouter A* | drive-irl, cold cache | "
             "drive-irl, warm cache | drive-irl warm, --search astar | wall [s]: duarouter A* / drive-irl warm | "
             "CPU [s]: duarouter A* / drive-irl warm | drive-irl / duarouter A*: wall, CPU | same routes (cold, warm, A*) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        rs = r["routes_per_s"]
        w, c = r["seconds"], r["cpu_seconds"]
        lines.append(f"| {r['network']} | {r['edges']:,} | {r['trips']:,} | {rs['duarouter dijkstra']:,.0f} | "
                     f"{rs['duarouter astar']:,.0f} | {rs['drive-irl cold cache']:,.0f} | "
                     f"{rs['drive-irl warm cache']:,.0f} | {rs['drive-irl warm, A*']:,.0f} | "
                     f"{min(w['duarouter astar']):.2f} / {min(w['drive-irl warm cache']):.2f} | "
                     f"{min(c['duarouter astar']):.2f} / {min(c['drive-irl warm cache']):.2f} | "
                     f"{r['warm_over_duarouter_astar_time']:.2f}x, {r['warm_over_duarouter_astar_cpu']:.2f}x | "
                     f"{'yes' if r['identical_cold_warm'] else 'NO'} |")
        print(f"{r['network']} ({r['edges']:,} edges): drive-irl warm / duarouter A* = "
              f"{r['warm_over_duarouter_astar_time']:.2f}x wall, {r['warm_over_duarouter_astar_cpu']:.2f}x CPU")
    md = "\n".join(lines) + "\n"
    print(md)
    if args.quick:
        from quick import write_quick

        m, low = {}, {}
        for r in rows:
            k = r["network"].replace(" ", "_")
            for name, v in r["routes_per_s"].items():
                m[f"{k}.{name.replace(' ', '_')}.routes_per_s"] = v
                low[f"{k}.{name.replace(' ', '_')}.routes_per_s"] = False
            m[f"{k}.warm_over_best_duarouter_time"] = r["warm_over_best_duarouter_time"]
            m[f"{k}.warm_over_duarouter_astar_cpu"] = r["warm_over_duarouter_astar_cpu"]
        write_quick("routes_predict", m, lower_is_better=low,
                    settings={"trips": args.trips, "grids": args.grid, "repeats": args.repeats})
        return
    res = ROOT / "bench" / "results"
    (res / "routes_predict.json").write_text(json.dumps(rows, indent=2))
    (res / "routes_predict.md").write_text(md)


def search_part(args: argparse.Namespace) -> None:
    """Routing only, in this process: Dijkstra vs A* (landmarks) on the same trips, CPU seconds, same routes."""
    import numpy as np

    from drive_irl.evaluate.routes import encode_trips
    from drive_irl.mdp.road_cache import cached_road_network
    from drive_irl.mdp.route_search import astar_routes, dijkstra_routes
    from drive_irl.reward import load_reward
    from drive_irl.route_costs import network_costs
    from drive_irl.route_table import read_routes

    rows = []
    with tempfile.TemporaryDirectory() as tmp_s:
        os.environ["DRIVE_IRL_CACHE"] = str(Path(tmp_s) / "cache")
        for label, inp in make_inputs(Path(tmp_s), args.grid, args.trips).items():
            net = cached_road_network(inp["net"])
            costs = network_costs(load_reward(inp["model"]), net)
            probs = encode_trips(net, read_routes(inp["trips"]))
            o = np.array([p.origin for p in probs if p.error is None])
            d = np.array([p.dest for p in probs if p.error is None])
            cpu: dict[str, list[float]] = {"dijkstra": [], "astar": []}
            got = {}
            for _ in range(args.repeats):
                for name, fn in (("dijkstra", dijkstra_routes), ("astar", astar_routes)):
                    c = time.process_time()
                    got[name] = fn(net, costs, o, d)
                    cpu[name].append(time.process_time() - c)
            same = all((a is None and b is None) or np.array_equal(a, b) for a, b in zip(got["dijkstra"], got["astar"]))
            r = {"network": label, "edges": net.n_states, "trips": len(o), "cpu_seconds": cpu,
                 "astar_over_dijkstra": min(cpu["astar"]) / min(cpu["dijkstra"]), "identical": same}
            rows.append(r)
            print(f"{label} ({net.n_states:,} edges, {len(o):,} trips): Dijkstra {min(cpu['dijkstra']):.2f} CPU s, "
                  f"A* {min(cpu['astar']):.2f} CPU s ({r['astar_over_dijkstra']:.2f}x the time), "
                  f"same routes: {'yes' if same else 'NO'}", flush=True)
    (ROOT / "bench" / "results" / "routes_search.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
