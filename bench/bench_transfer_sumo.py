"""Transfer to new traffic in SUMO (issue 7): the numbers of the SUMO part of docs/transfer.md.

1. ``--train``: expert demonstrations of the three styles on ``sumo:motorway`` (``drive-irl collect sumo-ego``,
   ``--train-episodes`` per style, ``--train-explore`` exploratory episodes), MaxEnt IRL per style
   (``drive-irl fit``), into ``RUNS/sumo/train``.
2. ``--scenario NAME`` (repeatable): ``drive-irl evaluate transfer`` of those rewards in ``sumo:NAME``,
   ``--episodes`` seeded episodes per driver and style, into ``RUNS/sumo/transfer-NAME``.
3. ``--table``: the compact table of every ``RUNS/sumo/transfer-*/transfer.json`` into
   ``bench/results/sumo_transfer.{json,md}``.

The whole thing (about 6 min of wall time on a shared 2-core machine)::

    nice .venv/bin/python bench/bench_transfer_sumo.py --train --scenario motorway-dense --scenario motorway2 \\
        --scenario motorway --table

``--quick``: the same commands on ``sumo:tiny`` (21 vehicles, 8 s episodes), in a temporary folder and a fresh
temporary cache: 2 training and 2 exploratory episodes per style, transfer evaluated on ``sumo:tiny`` itself
(the only SUMO scenario small enough), 2 episodes per driver and style; writes only
bench/results/quick/transfer_sumo.json::

    nice .venv/bin/python bench/bench_transfer_sumo.py --quick
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_transfer import compact_table as highway_table  # noqa: E402  (bench/ is on sys.path)

from drive_irl.cli import main as cli
from drive_irl.evaluate.transfer import targets_tables, transfer_targets
from drive_irl.serialize import jsonable

STYLES = ("speedy", "cautious", "keep-right")
QUICK_STYLES = ("speedy", "cautious")  # --quick: two, so that the fit has a contrast


def compact_table(results: dict) -> list[str]:
    """Per scenario and style: EVD / collision rate / headway W1 of learned, BC and SUMO's default driver."""
    return highway_table(results, prefix="sumo:", default_label="SUMO default")


def quick() -> int:
    """``--quick``: collect, fit and evaluate transfer on ``sumo:tiny``; only the quick JSON is written."""
    from quick import cpu_seconds, fresh_cache, transfer_metrics, write_quick

    w0, c0 = time.perf_counter(), cpu_seconds()
    with fresh_cache(), tempfile.TemporaryDirectory(prefix="transfer_sumo_quick_") as tmp:
        train, out = Path(tmp) / "train", Path(tmp) / "transfer-tiny"
        rc = cli(["collect", "sumo-ego", "--scenario", "sumo:tiny", "--style", ",".join(QUICK_STYLES), "--episodes", "2",
                  "--explore-episodes", "2", "--out", str(train / "demos.parquet")])
        rc = rc or cli(["fit", "--demos", str(train / "demos.parquet"), "--method", "maxent",
                        "--out", str(train / "rewards")])
        train_s = time.perf_counter() - w0
        rewards = ",".join(str(train / "rewards" / f"{s}.json") for s in QUICK_STYLES)
        rc = rc or cli(["evaluate", "transfer", "--reward", rewards, "--scenario", "sumo:tiny", "--episodes", "1",
                        "--explore-episodes", "2", "--out", str(out)])
        if rc:
            return rc
        res = json.loads((out / "transfer.json").read_text())
    m = {"wall_s": time.perf_counter() - w0, "cpu_s": cpu_seconds() - c0, "train_wall_s": train_s}
    m.update(transfer_metrics(res["summary"]))
    write_quick("transfer_sumo", m,  # seconds, EVD and collision rates: lower is better
                settings={"styles": QUICK_STYLES, "episodes": 2, "explore": 2, "transfer_episodes": 1})
    print(f"wrote quick metrics ({m['wall_s']:.0f} s wall, {m['cpu_s']:.0f} s CPU)")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--train", action="store_true", help="collect sumo:motorway demonstrations and fit MaxEnt")
    ap.add_argument("--train-episodes", type=int, default=40, help="training episodes per style")
    ap.add_argument("--train-explore", type=int, default=60, help="exploratory episodes of the training run")
    ap.add_argument("--scenario", action="append", default=[],
                    help="a SUMO transfer scenario NAME (sumo:NAME) to evaluate on (repeatable)")
    ap.add_argument("--episodes", type=int, default=30, help="transfer episodes per driver and style")
    ap.add_argument("--table", action="store_true", help="collect RUNS/sumo/transfer-*/transfer.json into the table")
    ap.add_argument("--runs", default=str(ROOT / "runs"), help="folder of the run folders")
    ap.add_argument("--quick", action="store_true",
                    help="collect, fit and transfer on sumo:tiny, 2 episodes, in a temporary folder; writes only "
                         "bench/results/quick/transfer_sumo.json")
    a = ap.parse_args()
    if a.quick:
        return quick()
    runs = Path(a.runs) / "sumo"
    train = runs / "train"
    if a.train:
        rc = cli(["collect", "sumo-ego", "--scenario", "sumo:motorway", "--style", ",".join(STYLES),
                  "--episodes", str(a.train_episodes), "--explore-episodes", str(a.train_explore),
                  "--out", str(train / "demos.parquet")])
        rc = rc or cli(["fit", "--demos", str(train / "demos.parquet"), "--method", "maxent",
                        "--out", str(train / "rewards")])
        if rc:
            return rc
    rewards = ",".join(str(train / "rewards" / f"{s}.json") for s in STYLES)
    for name in a.scenario:
        rc = cli(["evaluate", "transfer", "--reward", rewards, "--scenario", f"sumo:{name}",
                  "--episodes", str(a.episodes), "--out", str(runs / f"transfer-{name}")])
        if rc:
            return rc
    if a.table:
        results = {}
        for p in sorted(runs.glob("transfer-*/transfer.json")):
            res = json.loads(p.read_text())
            res["targets"] = transfer_targets(res["summary"], res.get("episodes"),
                                              bootstrap=res["settings"].get("bootstrap", 400))  # recomputed from the saved rows
            results[res["scenario"]["name"]] = res
        lines = compact_table(results)
        lines += [""] + targets_tables(results, prefix="sumo:")
        out = ROOT / "bench" / "results"
        out.mkdir(parents=True, exist_ok=True)
        (out / "sumo_transfer.md").write_text("\n".join(lines) + "\n")
        (out / "sumo_transfer.json").write_text(json.dumps(jsonable(
            {n: {"summary": r["summary"], "targets": r["targets"], "settings": r["settings"],
                 "scenario": r["scenario"], "elapsed_s": r["elapsed_s"]} for n, r in results.items()}), indent=2))
        print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
