"""Benchmarks of the SUMO source and the map matcher, each against a baseline measured in the same run.

1. Recording: vehicle-rows recorded per second by ``drive_irl.sources.sumo.run_sumo`` (libsumo getters, table
   built, actions inferred, validated) against SUMO stepping alone (the same libsumo run, no getters) and
   against SUMO writing its own FCD file, on a generated 10 x 10 grid holding ~1000 vehicles at once.
2. Map matching on the shipped town (300 trips): exact-route share and mean edge Jaccard against the true
   driven routes at noise 0 / 5 / 15 m and sampling 1 / 5 / 10 s, and traces matched per second, for
   drive_irl's HMM matcher (defaults: sigma estimated per trace) and for sumolib's ``mapTrace`` as the
   baseline (see :func:`sumolib_match` for its settings).

    nice .venv/bin/python bench/bench_sumo.py            # bench/results/sumo_{recording,matching}.{json,md}
    nice .venv/bin/python bench/bench_sumo.py --quick    # both on small settings: only bench/results/quick/sumo.json
    nice .venv/bin/python bench/bench_sumo.py --part recording   # or --part matching
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from drive_irl.route_table import edge_lists
from drive_irl.sources import sumo as S
from drive_irl.sources.traces import MapMatcher, load_network, route_accuracy, sample_traces, true_routes

RESULTS = ROOT / "bench" / "results"


def build_big_grid(d: Path, n: int, period: float, end: int) -> Path:
    """A 10 x 10 grid (200 m blocks, 2 lanes, traffic lights) with random trips; returns the .sumocfg."""
    home = S.sumo_home()
    env = dict(os.environ)
    subprocess.run([S.sumo_binary("netgenerate"), "--grid", "--grid.number", str(n), "--grid.length", "200",
                    "-L", "2", "-j", "traffic_light", "--tls.default-type", "static", "-o", str(d / "g.net.xml")],
                   check=True, env=env, capture_output=True)
    subprocess.run([sys.executable, str(home / "tools" / "randomTrips.py"), "-n", str(d / "g.net.xml"), "-b", "0",
                    "-e", str(end), "-p", str(period), "--seed", "7", "--min-distance", "1000", "--validate",
                    "-r", str(d / "g.rou.xml"), "-o", str(d / "g.trips.xml")],
                   check=True, env=env, capture_output=True)
    (d / "g.sumocfg").write_text(f"""<configuration>
  <input><net-file value="g.net.xml"/><route-files value="g.rou.xml"/></input>
  <time><begin value="0"/><end value="{end}"/><step-length value="1"/></time>
  <processing><time-to-teleport value="300"/><collision.action value="warn"/></processing>
  <report><no-step-log value="true"/><no-warnings value="true"/><duration-log.disable value="true"/></report>
</configuration>
""")
    return d / "g.sumocfg"


class Clock:
    """Wall and CPU seconds of a block (CPU: this process and its finished children). The machine is shared,
    so CPU time is the comparable number; wall time is reported beside it."""

    def __enter__(self) -> "Clock":
        self.w0, self.c0 = time.perf_counter(), _cpu()
        return self

    def __exit__(self, *exc: object) -> None:
        self.wall, self.cpu = time.perf_counter() - self.w0, _cpu() - self.c0


def _cpu() -> float:
    import resource

    ch = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + ch.ru_utime + ch.ru_stime


def bare_run(cfg: Path) -> tuple[Clock, int, int]:
    """SUMO stepping alone through libsumo: (clock, vehicle-steps, peak vehicles). Counting the vehicles
    costs one call per step, nothing per vehicle."""
    ts = S.sumo_backend()
    ts.start([S.sumo_binary("sumo"), "-c", str(cfg)])
    sim = ts.simulation
    end = sim.getEndTime()
    rows = peak = 0
    with Clock() as c:
        while sim.getMinExpectedNumber() > 0 and sim.getTime() < end:
            ts.simulationStep()
            n = ts.vehicle.getIDCount()
            rows += n
            peak = max(peak, n)
    ts.close()
    return c, rows, peak


def fcd_run(cfg: Path, out: Path) -> Clock:
    """SUMO writing its own FCD file with the fields the table needs (the sumo binary as a child process)."""
    with Clock() as c:
        subprocess.run([S.sumo_binary("sumo"), "-c", str(cfg), "--fcd-output", str(out), "--fcd-output.attributes",
                        "x,y,angle,type,speed,acceleration,lane,leaderID,leaderSpeed,leaderGap",
                        "--fcd-output.max-leader-distance", "150"], check=True, capture_output=True)
    return c


#: ``--quick`` (``make bench-quick``): the recorder against bare stepping on a 5 x 5 grid for 150 s (about 250
#: vehicles at once, a few CPU s), and both matchers on the first :data:`QUICK_TRACES` town trips at noise 5 m, one
#: fix per 5 s. The full run: 10 x 10 for 600 s,
#: 300 trips at 3 noise levels x 3 sampling periods.
QUICK_GRID = {"n": 5, "period": 0.5, "end": 150}
QUICK_TRACES = 30


def bench_recording(quick: bool, repeats: int) -> dict:
    """Each variant ``repeats`` times, interleaved; the minimum of each is kept (least disturbed run)."""
    best: dict[str, Clock] = {}

    def keep(name: str, c: Clock) -> None:
        if name not in best or c.cpu < best[name].cpu:
            best[name] = c

    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        g = QUICK_GRID if quick else {"n": 10, "period": 0.25, "end": 600}
        cfg = build_big_grid(d, g["n"], g["period"], g["end"])
        for _ in range(repeats):
            c, bare_rows, peak = bare_run(cfg)
            keep("bare", c)
            with Clock() as c:
                df = S.run_sumo(cfg)
            keep("record", c)
            if quick:  # the recorder against bare stepping only: the other variants are its full run's
                continue
            with Clock() as c:
                S.run_sumo(cfg, heading=False, actions=False)
            keep("record_min", c)
        if quick:
            assert len(df) == bare_rows, (len(df), bare_rows)
            return {"grid": f"{g['n']}x{g['n']}", "peak_vehicles": peak, "rows": len(df), "repeats": repeats,
                    **{f"{k}_cpu_s": c.cpu for k, c in best.items()}, **{f"{k}_wall_s": c.wall for k, c in best.items()},
                    "ratio_record_vs_bare_cpu": best["record"].cpu / best["bare"].cpu}
        keep("fcd_write", fcd_run(cfg, d / "fcd.xml"))
        with Clock() as c:
            f = S.read_fcd(d / "fcd.xml", net=d / "g.net.xml")
        keep("fcd_read", c)
    rows = len(df)
    assert rows == bare_rows == len(f), (rows, bare_rows, len(f))
    out = {"grid": f"{g['n']}x{g['n']}", "peak_vehicles": peak, "rows": rows, "repeats": repeats}
    for k, c in best.items():
        out[f"{k}_cpu_s"], out[f"{k}_wall_s"] = c.cpu, c.wall
    for k in ("record", "record_min"):
        out[f"ratio_{k}_vs_bare_cpu"] = best[k].cpu / best["bare"].cpu
        out[f"ratio_{k}_vs_bare_wall"] = best[k].wall / best["bare"].wall
    out["ratio_fcd_vs_bare_cpu"] = (best["fcd_write"].cpu + best["fcd_read"].cpu) / best["bare"].cpu
    out["ratio_fcd_vs_bare_wall"] = (best["fcd_write"].wall + best["fcd_read"].wall) / best["bare"].wall
    return out


def sumolib_match(net, traces, delta: float) -> tuple[dict[str, list[str]], float]:
    """sumolib.route.mapTrace on every trace (x/y); returns routes and seconds.

    Settings: ``fillGaps=5000`` (the default 0 leaves gaps), ``direction=True`` (without it mapTrace often takes
    the opposite carriageway of a two-way street: 15% exact vs 86% at 5 m / 5 s on this town), and the search
    radius ``delta = max(50, 5 * noise)`` m (a small grid of 15/30/50/75/100 m: 50-75 m is the knee; 100 m
    gains 1 point and triples the time)."""
    from sumolib.route import mapTrace

    out = {}
    t0 = time.perf_counter()
    for tid, g in traces.groupby("trace", sort=False):
        pts = list(zip(g["x"].to_numpy(), g["y"].to_numpy()))
        with contextlib.redirect_stdout(io.StringIO()):
            edges = mapTrace(pts, net, delta, fillGaps=5000, vClass="passenger", direction=True)
        if edges:
            out[str(tid)] = [e.getID() for e in edges]
    return out, time.perf_counter() - t0


def bench_matching(quick: bool) -> list[dict]:
    cfg = ROOT / "scenarios" / "sumo" / "town" / "town.sumocfg"
    net = load_network(cfg.parent / "town.net.xml")
    df = S.run_sumo(cfg, heading=False, actions=False)
    tr = true_routes(df)
    truth = dict(zip(tr["id"], edge_lists(tr)))
    if quick:  # the first trips only: the matchers' cost is per trace
        keep = set(tr["id"].astype(str)[:QUICK_TRACES])
        df, truth = df[df["vehicle"].astype(str).isin(keep)], {k: v for k, v in truth.items() if k in keep}
    matcher = MapMatcher(net)
    rows = []
    for noise in ((5,) if quick else (0, 5, 15)):
        for every in ((5,) if quick else (1, 5, 10)):
            traces = sample_traces(df, every=every, noise=noise, seed=1000 + 10 * noise + every, net=net, coords="xy")
            t0 = time.perf_counter()
            routes, _ = matcher.match_many(traces)
            hmm_s = time.perf_counter() - t0
            acc = route_accuracy(dict(zip(routes["id"], edge_lists(routes))), truth)
            base, base_s = sumolib_match(net.sumolib_net, traces, delta=max(50.0, 5.0 * noise))
            bacc = route_accuracy(base, truth)
            rows.append({
                "noise_m": noise, "every_s": every, "traces": len(truth), "points": len(traces),
                "hmm_exact": acc["exact"], "hmm_jaccard": acc["jaccard"], "hmm_unmatched": acc["unmatched"],
                "hmm_traces_per_s": len(truth) / hmm_s,
                "sumolib_exact": bacc["exact"], "sumolib_jaccard": bacc["jaccard"],
                "sumolib_unmatched": bacc["unmatched"], "sumolib_traces_per_s": len(truth) / base_s,
            })
            print(rows[-1], flush=True)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true",
                    help=f"a 5 x 5 grid, one repeat; {QUICK_TRACES} town traces at 5 m / 5 s; writes only "
                         "bench/results/quick/sumo.json")
    ap.add_argument("--part", choices=["all", "recording", "matching"], default="all")
    ap.add_argument("--repeats", type=int, default=2, help="recording runs per variant (min kept)")
    args = ap.parse_args()
    with contextlib.redirect_stdout(io.StringIO()):
        S.sumo_backend()  # libsumo's import-time pyarrow notice
    if args.quick:
        return quick(args)
    RESULTS.mkdir(parents=True, exist_ok=True)
    sfx = ""
    cmd = "nice .venv/bin/python bench/bench_sumo.py" + (" --quick" if args.quick else "")
    meta = {"machine": platform.platform(), "cpus": os.cpu_count(), "load_avg_at_start": os.getloadavg()}
    if args.part in ("all", "recording"):
        rec = bench_recording(args.quick, args.repeats)
        rec.update(meta, command=cmd + " --part recording")
        print(rec, flush=True)
        (RESULTS / f"sumo_recording{sfx}.json").write_text(json.dumps(rec, indent=1))
        r = rec
        md = [f"# SUMO recording benchmark (`{r['command']}`)", "",
              f"{r['grid']} grid, peak {r['peak_vehicles']} vehicles at once, {r['rows']} vehicle-rows; best of "
              f"{r['repeats']} interleaved runs; load average at start {r['load_avg_at_start'][0]:.1f} on "
              f"{r['cpus']} CPUs (shared machine: CPU seconds are the comparable numbers).", "",
              "| run | CPU s | x bare (CPU) | wall s | x bare (wall) | rows per CPU s |", "|---|---|---|---|---|---|"]
        for name, label in (("bare", "SUMO stepping alone (libsumo)"), ("record", "run_sumo, full table"),
                            ("record_min", "run_sumo, no heading, no actions")):
            md.append(f"| {label} | {r[name + '_cpu_s']:.1f} | {r[name + '_cpu_s'] / r['bare_cpu_s']:.2f} | "
                      f"{r[name + '_wall_s']:.1f} | {r[name + '_wall_s'] / r['bare_wall_s']:.2f} | "
                      f"{r['rows'] / r[name + '_cpu_s']:.0f} |")
        fc, fw = r["fcd_write_cpu_s"] + r["fcd_read_cpu_s"], r["fcd_write_wall_s"] + r["fcd_read_wall_s"]
        md.append(f"| SUMO FCD file + read_fcd | {fc:.1f} | {fc / r['bare_cpu_s']:.2f} | {fw:.1f} | "
                  f"{fw / r['bare_wall_s']:.2f} | {r['rows'] / fc:.0f} |")
        (RESULTS / f"sumo_recording{sfx}.md").write_text("\n".join(md) + "\n")
        print("\n".join(md))
    if args.part in ("all", "matching"):
        match = bench_matching(args.quick)
        res = dict(meta, command=cmd + " --part matching", rows=match)
        (RESULTS / f"sumo_matching{sfx}.json").write_text(json.dumps(res, indent=1))
        md = [f"# Map-matching benchmark (`{res['command']}`)", "",
              "Town scenario, 300 trips; reference: the edges each vehicle drove; unmatched traces count as wrong. "
              "Traces/s are wall-clock on a shared machine.", "",
              "| noise [m] | every [s] | HMM exact | HMM Jaccard | HMM unmatched | HMM traces/s | mapTrace exact | "
              "mapTrace Jaccard | mapTrace unmatched | mapTrace traces/s |",
              "|---|---|---|---|---|---|---|---|---|---|"]
        for r in match:
            md.append(f"| {r['noise_m']} | {r['every_s']} | {r['hmm_exact']:.3f} | {r['hmm_jaccard']:.3f} | "
                      f"{r['hmm_unmatched']} | {r['hmm_traces_per_s']:.0f} | {r['sumolib_exact']:.3f} | "
                      f"{r['sumolib_jaccard']:.3f} | {r['sumolib_unmatched']} | {r['sumolib_traces_per_s']:.0f} |")
        (RESULTS / f"sumo_matching{sfx}.md").write_text("\n".join(md) + "\n")
        print("\n".join(md))


def quick(args: argparse.Namespace) -> None:
    """``--quick``: both parts on small settings, CPU seconds per vehicle-row and per trace; only the quick JSON."""
    from quick import write_quick

    m: dict[str, float] = {}
    if args.part in ("all", "recording"):
        r = bench_recording(True, 1)
        print(r, flush=True)
        for k in ("bare", "record"):
            m[f"recording.{k}_cpu_us_per_row"] = 1e6 * r[f"{k}_cpu_s"] / r["rows"]
        m["recording.record_vs_bare_cpu"] = r["ratio_record_vs_bare_cpu"]
    if args.part in ("all", "matching"):
        (row,) = bench_matching(True)
        m |= {"matching.hmm_traces_per_s": row["hmm_traces_per_s"],
              "matching.sumolib_traces_per_s": row["sumolib_traces_per_s"],
              "matching.hmm_exact": row["hmm_exact"], "matching.sumolib_exact": row["sumolib_exact"]}
    write_quick("sumo", m, lower_is_better={k: not k.startswith("matching.") for k in m},
                settings={"grid": QUICK_GRID, "traces": QUICK_TRACES, "noise_m": 5, "every_s": 5, "repeats": 1})


if __name__ == "__main__":
    main()
