"""Wall and CPU time of ``drive-irl demo`` from an empty world-model cache, against a baseline commit.

Each run is a fresh ``python -m drive_irl demo`` process with its own empty ``$DRIVE_IRL_CACHE`` (a fresh clone
has no cache). Wall time is measured around the process; CPU time is the process's and its reaped children's
(the dask worker processes) user + system time. The baseline is another commit of this repository, extracted
with ``git archive`` and run with its own default ``drive-irl demo`` (the demo before this change when it is
``bdfd80d``); both runs happen in the same period, one after the other, so that a busy machine slows both.

    python bench/bench_demo.py --quick                        # the quick demo only (a few minutes)
    python bench/bench_demo.py --smoke                        # make bench-quick's: a tiny demo (about 20 CPU s)
    python bench/bench_demo.py --baseline-commit bdfd80d      # + the old demo, then the comparison
    python bench/bench_demo.py --full                         # + drive-irl demo --full

Writes ``bench/results/demo_time.json`` and ``.md`` (``--out`` to change). ``--smoke`` (what ``make bench-quick``
runs: the quick demo takes minutes, and docs/demo.md cites its ``--quick`` numbers) runs :data:`SMOKE`, the same
five steps on the ``tiny`` scenario with 2 styles, 3 + 2 episodes each, one process and no transfer step (the
transfer benchmarks time that), and writes only ``bench/results/quick/demo.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
#: ``--smoke``: the demo's arguments (the settings of tests/test_demo.py, in one process)
SMOKE = ["--scenario", "tiny", "--styles", "speedy,cautious", "--episodes", "3", "--heldout", "2",
         "--explore-episodes", "3", "--transfer", "", "--workers", "1"]


def _cpu_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_demo(tree: Path, args: list[str], work: Path, label: str) -> dict:
    """One ``drive-irl demo`` run of the code in ``tree`` with an empty cache; its times and headline numbers."""
    out = work / f"run-{label}"
    env = {**os.environ, "PYTHONPATH": str(tree), "DRIVE_IRL_CACHE": str(work / f"cache-{label}")}
    cmd = [sys.executable, "-m", "drive_irl", "demo", "--out", str(out), *args]
    print(f"== {label}: {' '.join(cmd[1:])} (code: {tree})", flush=True)
    cpu0, t0 = _cpu_children(), time.perf_counter()
    proc = subprocess.run(cmd, cwd=tree, env=env, capture_output=True, text=True, check=False)
    wall, cpu = time.perf_counter() - t0, _cpu_children() - cpu0
    if proc.returncode != 0:
        sys.exit(f"{label} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    summary = json.loads((out / "summary.json").read_text())
    lines = [ln for ln in proc.stdout.splitlines() if ln.strip()]
    res = {"label": label, "command": " ".join(["drive-irl", "demo", *args]), "wall_s": round(wall, 1),
           "cpu_s": round(cpu, 1), "last_line": lines[-1] if lines else "",
           "scenario": summary["scenario"]["name"], "settings": summary["settings"],
           "cosine": {s: round(d["cosine"], 3) for s, d in summary["styles"].items()},
           "mean_speed": {s: round(d["behaviour"]["expert"]["mean_speed"], 1)
                          for s, d in summary["styles"].items() if "behaviour" in d}}
    print(f"   wall {wall:.0f} s, CPU {cpu:.0f} s, cosines {res['cosine']}", flush=True)
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="only the quick demo of this tree")
    ap.add_argument("--smoke", action="store_true",
                    help="only a tiny demo (tiny scenario, 2 styles, 3 + 2 episodes, 1 process, no transfer; about "
                         "20 CPU s); writes only bench/results/quick/demo.json")
    ap.add_argument("--baseline-commit", default=None, help="also run this commit's default demo (e.g. bdfd80d)")
    ap.add_argument("--full", action="store_true", help="also run drive-irl demo --full")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "demo_time"), help="results path stem")
    a = ap.parse_args(argv)
    if a.smoke:
        if a.quick or a.full or a.baseline_commit:
            ap.error("--smoke runs the tiny demo alone: it takes no --quick, --full or --baseline-commit")
        from quick import write_quick

        with tempfile.TemporaryDirectory(prefix="bench_demo_") as tmp:
            r = run_demo(ROOT, SMOKE, Path(tmp), "smoke")
        write_quick("demo", {"wall_s": r["wall_s"], "cpu_s": r["cpu_s"],
                             **{f"cosine.{s}": c for s, c in r["cosine"].items()}},
                    lower_is_better={f"cosine.{s}": False for s in r["cosine"]}, settings={"demo_args": SMOKE})
        return 0
    with tempfile.TemporaryDirectory(prefix="bench_demo_") as tmp:
        work = Path(tmp)
        load = os.getloadavg()[0]
        runs = [run_demo(ROOT, [], work, "quick")]
        if a.baseline_commit and not a.quick:
            base = work / "baseline"
            base.mkdir()
            archive = subprocess.run(["git", "archive", a.baseline_commit], cwd=ROOT, capture_output=True, check=True)
            subprocess.run(["tar", "-x", "-C", str(base)], input=archive.stdout, check=True)
            runs.append(run_demo(base, [], work, f"baseline {a.baseline_commit}"))
        if a.full and not a.quick:
            runs.append(run_demo(ROOT, ["--full"], work, "full"))
        load_after = os.getloadavg()[0]
    result = {"machine": {"cpus": os.cpu_count(), "load_avg_1min_before": round(load, 2),
                          "load_avg_1min_after": round(load_after, 2)}, "runs": runs}
    out = Path(a.out)
    out.with_suffix(".json").write_text(json.dumps(result, indent=2))
    cmd = " ".join(argv if argv is not None else sys.argv[1:])
    head = (f"`python bench/bench_demo.py {cmd}`: {os.cpu_count()} CPUs, 1-min load average {load:.1f} before / "
            f"{load_after:.1f} after (other jobs on the machine).")
    md = [head, "",
          "| run | command | scenario | wall [s] | CPU [s] | cosine per style | experts' mean speed [m/s] |",
          "|---|---|---|---|---|---|---|"]
    for r in runs:
        cos = ", ".join(f"{s} {c:.3f}" for s, c in r["cosine"].items())
        spd = ", ".join(f"{s} {v:.1f}" for s, v in r["mean_speed"].items()) or "-"
        md.append(f"| {r['label']} | `{r['command']}` | {r['scenario']} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | {cos} | {spd} |")
    if len(runs) > 1 and runs[1]["label"].startswith("baseline"):
        q, b = runs[0], runs[1]
        md += ["", f"quick demo / baseline: wall {q['wall_s'] / b['wall_s']:.2f}x, CPU {q['cpu_s'] / b['cpu_s']:.2f}x"]
    out.with_suffix(".md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
