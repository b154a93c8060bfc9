"""Shared by the benchmarks' ``--quick`` modes: one flat JSON of metrics per benchmark for ``make bench-quick``.

Each benchmark's quick mode writes ``bench/results/quick/<name>.json``: ``{"metrics": {name: number},
"lower_is_better": {name: bool}, "command": ..., "time": ...}``; ``bench/run_quick.py`` runs them all and prints
every metric's ratio to the previous run's file.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from pathlib import Path

QUICK_DIR = Path(__file__).resolve().parent / "results" / "quick"


def write_quick(name: str, metrics: dict[str, float], *, lower_is_better: dict[str, bool] | None = None) -> Path:
    """Write ``metrics`` (flat name -> number) to ``bench/results/quick/<name>.json`` atomically.

    ``lower_is_better[name]`` (default True: seconds, megabytes) says which way a ratio is good.
    """
    QUICK_DIR.mkdir(parents=True, exist_ok=True)
    lib = {k: bool((lower_is_better or {}).get(k, True)) for k in metrics}
    doc = {"name": name, "metrics": {k: float(v) for k, v in metrics.items()}, "lower_is_better": lib,
           "command": " ".join([Path(sys.argv[0]).name] + sys.argv[1:]),
           "time": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    path = QUICK_DIR / f"{name}.json"
    fd, tmp = tempfile.mkstemp(dir=QUICK_DIR, prefix=f".{name}.", suffix=".tmp")
    with os.fdopen(fd, "w") as fh:
        json.dump(doc, fh, indent=2)
    os.replace(tmp, path)
    return path
