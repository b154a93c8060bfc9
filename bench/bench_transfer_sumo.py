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
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_transfer import compact_table as highway_table  # noqa: E402  (bench/ is on sys.path)

from drive_irl.cli import main as cli
from drive_irl.evaluate.transfer import targets_tables, transfer_targets
from drive_irl.serialize import jsonable

STYLES = ("speedy", "cautious", "keep-right")


def compact_table(results: dict) -> list[str]:
    """Per scenario and style: EVD / collision rate / headway W1 of learned, BC and SUMO's default driver."""
    return highway_table(results, prefix="sumo:", default_label="SUMO default")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--train", action="store_true")
    ap.add_argument("--train-episodes", type=int, default=40)
    ap.add_argument("--train-explore", type=int, default=60)
    ap.add_argument("--scenario", action="append", default=[])
    ap.add_argument("--episodes", type=int, default=30)
    ap.add_argument("--table", action="store_true")
    ap.add_argument("--runs", default=str(ROOT / "runs"))
    a = ap.parse_args()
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
