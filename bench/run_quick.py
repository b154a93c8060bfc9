"""``make bench-quick``: every benchmark's ``--quick`` mode, JSON results, and ratios against the previous run.

For each ``bench/bench_*.py`` and Bayesian experiment ``bench/bayes_*.py`` (:func:`bench_scripts`) whose command
line has ``--quick``: run it (``nice``, one at a time, with a time limit) with :func:`quick_flag` (``--smoke``
where the script has that smaller mode, because its ``--quick`` run is one a docs page cites and takes minutes;
``--quick`` otherwise), record its wall time and CPU time (user + system of the process and its children, from
``getrusage(RUSAGE_CHILDREN)``), and collect the metrics it wrote to ``bench/results/quick/<name>.json``
(:func:`quick.write_quick`). Before running, the current files are the *previous* run; at the end a table prints
every metric's ratio new / previous, marking those that got worse by more than ``--flag`` (default 1.3x) in
their bad direction, and the total wall and CPU time. A metric whose previous file came from another command
(another mode or size) gets no ratio. Benchmarks without a quick mode are listed, not run. Everything the run
measured is also written to ``bench/results/quick/_run.json`` (the previous one to ``_run.previous.json``).

Run: ``python bench/run_quick.py [--only maxent,rollouts,bayes_paper] [--timeout 600] [--flag 1.3]``.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
QUICK = HERE / "results" / "quick"


def has_quick(script: Path) -> bool:
    return bool(re.search(r"""add_argument\(\s*["']--quick["']""", script.read_text()))


def has_smoke(script: Path) -> bool:
    return bool(re.search(r"""add_argument\(\s*["']--smoke["']""", script.read_text()))


def quick_flag(script: Path) -> str:
    """The flag ``make bench-quick`` runs ``script`` with: ``--smoke`` where it has one, else ``--quick``."""
    return "--smoke" if has_smoke(script) else "--quick"


def children_cpu() -> float:
    """User + system seconds of every finished child process so far (and their waited-for children)."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def bench_scripts() -> list[Path]:
    """Every benchmark: ``bench_*.py`` and the Bayesian experiments ``bayes_*.py`` (``bayes_common.py`` is their
    shared module, not a benchmark)."""
    bayes = [p for p in sorted(HERE.glob("bayes_*.py")) if p.stem != "bayes_common"]
    return sorted(HERE.glob("bench_*.py")) + bayes


def load(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


def ratio_rows(run: dict, prev_run: dict, previous: dict[str, dict], current: dict[str, dict]) -> list[tuple]:
    """``(benchmark, metric, previous value, value, lower_is_better, comparable)`` for every measured number.

    ``run`` / ``prev_run``: this and the previous ``_run.json`` (wall and CPU s per benchmark, with the flag it ran
    with); ``previous`` / ``current``: the quick JSON files by name before and after the run. A benchmark run with
    another flag, or a file whose command line or settings differ, is not comparable: no ratio.
    """
    rows = []
    for name, info in run["benchmarks"].items():
        old_info = prev_run.get("benchmarks", {}).get(name, {})
        same = old_info.get("flag", "--quick") == info.get("flag")  # runs before the flag was recorded: --quick
        for k in ("wall_s", "cpu_s"):
            if k in info:
                rows.append((name, k, old_info.get(k), info[k], True, same))
        for res in info.get("results", []):
            new, old = current.get(res, {}), previous.get(res, {})
            # another command line or other recorded settings: the numbers measure something else
            same_cmd = (old.get("command"), old.get("settings")) == (new.get("command"), new.get("settings"))
            for k, v in new.get("metrics", {}).items():
                rows.append((res, k, old.get("metrics", {}).get(k), v, new.get("lower_is_better", {}).get(k, True),
                             same_cmd))
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="", help="comma-separated script names (without bench_ / .py; bayes_NAME as is) to run")
    ap.add_argument("--timeout", type=float, default=600, help="seconds per benchmark before it is stopped")
    ap.add_argument("--flag", type=float, default=1.3, help="mark ratios worse than this (>= 1)")
    args = ap.parse_args()
    if args.flag < 1 or args.timeout <= 0:
        ap.error("--flag must be >= 1 and --timeout > 0")
    scripts = bench_scripts()
    only = {s.strip() for s in args.only.split(",") if s.strip()}
    if only:
        unknown = only - {s.stem.removeprefix("bench_") for s in scripts}
        if unknown:
            ap.error(f"--only: no bench/bench_NAME.py or bench/bayes_NAME.py for {sorted(unknown)}")
        scripts = [s for s in scripts if s.stem.removeprefix("bench_") in only]
    QUICK.mkdir(parents=True, exist_ok=True)
    previous = {p.stem: load(p) for p in QUICK.glob("*.json") if not p.stem.startswith("_")}
    prev_run = load(QUICK / "_run.json")
    run: dict = {"time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "load_avg_at_start": os.getloadavg(),
                 "benchmarks": {}}
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(HERE.parent), os.environ.get("PYTHONPATH", "")]))
    # one BLAS thread per process unless the caller says otherwise (as `make test` does): on a shared 2-core
    # machine several OpenBLAS pools spin against each other, and the quick runs' times would say more about
    # the load than about the code
    for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(k, "1")
    for script in scripts:
        name = script.stem
        if not has_quick(script):
            print(f"== {name}: no --quick mode, not run", flush=True)
            run["benchmarks"][name] = {"status": "no quick mode"}
            continue
        flag = quick_flag(script)
        print(f"== {name} {flag}", flush=True)
        cpu0, t0, started = children_cpu(), time.perf_counter(), time.time()
        cmd = ["nice", sys.executable, str(script), flag]
        try:
            rc = subprocess.run(cmd, env=env, timeout=args.timeout, check=False).returncode
            status = "ok" if rc == 0 else f"failed (exit {rc})"
        except subprocess.TimeoutExpired:
            status = f"stopped after {args.timeout:.0f} s"
        wall, cpu = time.perf_counter() - t0, children_cpu() - cpu0
        written = sorted(p.stem for p in QUICK.glob("*.json")  # what this script wrote: newer than its start
                         if not p.stem.startswith("_") and p.stat().st_mtime >= started)
        run["benchmarks"][name] = {"status": status, "flag": flag, "wall_s": wall, "cpu_s": cpu, "results": written}
        print(f"   {status} in {wall:.1f} s wall, {cpu:.1f} s CPU; wrote {written or 'no quick JSON'}", flush=True)
    ran = [i for i in run["benchmarks"].values() if "wall_s" in i]
    total_wall, total_cpu = sum(i["wall_s"] for i in ran), sum(i["cpu_s"] for i in ran)
    run["total"] = {"benchmarks": len(ran), "wall_s": total_wall, "cpu_s": total_cpu}
    if (QUICK / "_run.json").exists():
        (QUICK / "_run.previous.json").write_text((QUICK / "_run.json").read_text())
    (QUICK / "_run.json").write_text(json.dumps(run, indent=2))

    # ---- ratios against the previous run
    rows = ratio_rows(run, prev_run, previous, {res: load(QUICK / f"{res}.json") for info in run["benchmarks"].values()
                                                for res in info.get("results", [])})
    print(f"\n{'benchmark':<22} {'metric':<44} {'previous':>12} {'now':>12} {'now/prev':>9}")
    worse = 0
    for bench, k, old, new, low, same in rows:
        if old in (None, 0) or not same:
            ratio, mark = "", "(new)" if old is None else ("" if same else "(other settings)")
        else:
            r = new / old
            bad = r > args.flag if low else r < 1 / args.flag
            worse += bad
            ratio, mark = f"{r:8.2f}x", ("WORSE" if bad else "")
        olds = "-" if old is None else f"{old:.4g}"
        print(f"{bench:<22} {k:<44} {olds:>12} {new:>12.4g} {ratio:>9} {mark}")
    print(f"\n{'benchmark':<22} {'flag':<8} {'wall [s]':>9} {'CPU [s]':>9}")
    for name, i in run["benchmarks"].items():
        if "wall_s" in i:
            print(f"{name:<22} {i['flag']:<8} {i['wall_s']:>9.1f} {i['cpu_s']:>9.1f}  {i['status']}")
    print(f"{'total':<22} {'':<8} {total_wall:>9.1f} {total_cpu:>9.1f}  ({len(ran)} benchmarks)")
    failed = [n for n, i in run["benchmarks"].items() if i["status"] not in ("ok", "no quick mode")]
    print(f"\n{len(rows)} metrics, {worse} worse than {args.flag}x (lower_is_better marks the direction); "
          f"load average at start {run['load_avg_at_start'][0]:.1f} (a shared machine's timings are noisy)")
    if failed:
        print(f"failed: {failed}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
