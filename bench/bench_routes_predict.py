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


def timed(cmd: list[str], env: dict | None = None) -> float:
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env=env, cwd=ROOT)
    return time.perf_counter() - t


def make_inputs(tmp: Path, grid: int, trips: int) -> dict[str, Path]:
    from drive_irl.irl.routes import make_reward
    from drive_irl.mdp.roads import road_network

    nets = {"small grid": ROOT / "scenarios" / "routes" / "grid.net.xml"}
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
    ap.add_argument("--grid", type=int, default=30, help="netgenerate --grid.number of the large network")
    ap.add_argument("--repeats", type=int, default=2, help="interleaved rounds (best kept)")
    ap.add_argument("--quick", action="store_true", help="1,000 trips, 10x10 large grid, one round")
    args = ap.parse_args()
    if args.quick:
        args.trips, args.grid, args.repeats = 1000, 10, 1
    dua = str(sumo_home() / "bin" / "duarouter")
    rows = []
    with tempfile.TemporaryDirectory() as tmp_s:
        tmp = Path(tmp_s)
        inputs = make_inputs(tmp, args.grid, args.trips)
        for label, inp in inputs.items():
            n = count_trips(inp["trips"])
            times: dict[str, list[float]] = {"duarouter dijkstra": [], "duarouter astar": [],
                                             "drive-irl cold cache": [], "drive-irl warm cache": []}
            cache = tmp / f"cache-{label.replace(' ', '_')}"
            outs = {}
            for r in range(args.repeats):
                for alg in ("dijkstra", "astar"):
                    times[f"duarouter {alg}"].append(timed(
                        [dua, "-n", str(inp["net"]), "--route-files", str(inp["trips"]), "-o",
                         str(tmp / f"dua-{alg}.rou.xml"), "--routing-algorithm", alg, "--no-step-log",
                         "--ignore-errors", "--no-warnings"]))
                for phase in ("cold", "warm"):
                    if phase == "cold" and cache.exists():
                        shutil.rmtree(cache)
                    outf = tmp / f"pred-{phase}.rou.xml"
                    env = dict(os.environ, DRIVE_IRL_CACHE=str(cache), PYTHONPATH=str(ROOT))
                    times[f"drive-irl {phase} cache"].append(timed(
                        [sys.executable, "-m", "drive_irl", "routes", "predict", "--net", str(inp["net"]), "--model",
                         str(inp["model"]), "--trips", str(inp["trips"]), "--out", str(outf), "--quiet", "--force"],
                        env=env))
                    outs[phase] = outf.read_text()
            row = {"network": label, "edges": inp["edges"], "trips": n, "seconds": times,
                   "routes_per_s": {k: n / min(v) for k, v in times.items()},
                   "identical_cold_warm": outs["cold"] == outs["warm"]}
            best_dua = min(min(times["duarouter dijkstra"]), min(times["duarouter astar"]))
            row["warm_over_best_duarouter_time"] = min(times["drive-irl warm cache"]) / best_dua
            rows.append(row)
            print(json.dumps(row), flush=True)
    lines = [f"`bench/bench_routes_predict.py --trips {args.trips} --grid {args.grid} --repeats {args.repeats}`, "
             f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} at the end (best of the interleaved rounds; "
             "every run a fresh process, end to end).", "",
             "| network | edges | trips | duarouter Dijkstra [routes/s] | duarouter A* | drive-irl, cold cache | "
             "drive-irl, warm cache | warm time / best duarouter time | cold = warm routes |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        rs = r["routes_per_s"]
        lines.append(f"| {r['network']} | {r['edges']:,} | {r['trips']:,} | {rs['duarouter dijkstra']:,.0f} | "
                     f"{rs['duarouter astar']:,.0f} | {rs['drive-irl cold cache']:,.0f} | "
                     f"{rs['drive-irl warm cache']:,.0f} | {r['warm_over_best_duarouter_time']:.2f} | "
                     f"{'yes' if r['identical_cold_warm'] else 'NO'} |")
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
        write_quick("routes_predict", m, lower_is_better=low)
        return
    res = ROOT / "bench" / "results"
    (res / "routes_predict.json").write_text(json.dumps(rows, indent=2))
    (res / "routes_predict.md").write_text(md)


if __name__ == "__main__":
    main()
