"""Shared by the benchmarks' ``--quick`` modes: one flat JSON of metrics per benchmark for ``make bench-quick``.

Each benchmark's quick mode writes ``bench/results/quick/<name>.json``: ``{"metrics": {name: number},
"lower_is_better": {name: bool}, "command": ..., "time": ...}``; ``bench/run_quick.py`` runs them all and prints
every metric's ratio to the previous run's file.
"""

from __future__ import annotations

import contextlib
import json
import os
import resource
import shutil
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

QUICK_DIR = Path(__file__).resolve().parent / "results" / "quick"


def write_quick(name: str, metrics: dict[str, float], *, lower_is_better: dict[str, bool] | None = None,
                settings: dict | None = None) -> Path:
    """Write ``metrics`` (flat name -> number) to ``bench/results/quick/<name>.json`` atomically.

    ``lower_is_better[name]`` (default True: seconds, megabytes) says which way a ratio is good. ``settings``
    (JSON-able: sizes, counts) is stored beside them; ``run_quick.py`` gives no ratio against a previous file whose
    command line or settings differ, so a change of the quick mode's size does not read as a speed-up.
    """
    QUICK_DIR.mkdir(parents=True, exist_ok=True)
    lib = {k: bool((lower_is_better or {}).get(k, True)) for k in metrics}
    doc = {"name": name, "metrics": {k: float(v) for k, v in metrics.items()}, "lower_is_better": lib,
           "settings": settings,
           "command": " ".join([Path(sys.argv[0]).name] + sys.argv[1:]),
           "time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    path = QUICK_DIR / f"{name}.json"
    fd, tmp = tempfile.mkstemp(dir=QUICK_DIR, prefix=f".{name}.", suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        json.dump(doc, fh, indent=2)
    os.replace(tmp, path)
    return path


def cpu_seconds() -> float:
    """CPU seconds of this process and its finished children (user + system): on a shared machine the comparable
    number beside wall time."""
    ch = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + ch.ru_utime + ch.ru_stime


@contextlib.contextmanager
def fresh_cache() -> Iterator[Path]:
    """Point ``$DRIVE_IRL_CACHE`` at an empty temporary folder for the block (removed afterwards).

    A quick mode then does all its work (exploration, world models, parsed networks) on every run, so its times
    compare between runs and do not depend on what an earlier run left in ``~/.cache/drive_irl``.
    """
    old = os.environ.get("DRIVE_IRL_CACHE")
    tmp = Path(tempfile.mkdtemp(prefix="drive_irl_quick_cache_"))
    os.environ["DRIVE_IRL_CACHE"] = str(tmp)
    try:
        yield tmp
    finally:
        if old is None:
            os.environ.pop("DRIVE_IRL_CACHE", None)
        else:
            os.environ["DRIVE_IRL_CACHE"] = old
        shutil.rmtree(tmp, ignore_errors=True)


def transfer_metrics(summary: dict) -> dict[str, float]:
    """``{style}_{driver}_{evd|collision_rate}`` -> mean, from a transfer report's ``summary`` (per style, per
    driver: expert, learned, bc, default); the quick metrics of both transfer benchmarks."""
    m = {}
    for s, by in summary.items():
        for d in ("expert", "learned", "bc", "default"):
            e = by.get(d) or {}
            for k in ("evd", "collision_rate"):
                if (e.get(k) or {}).get("mean") is not None:
                    m[f"{s}_{d}_{k}"] = e[k]["mean"]
    return m
