"""Transfer to new traffic (issue 7): the numbers of the README's "Transfer to new traffic" table.

1. ``--train``: experts of the three styles on the ``default`` scenario, MaxEnt IRL per style (``run_demo`` with
   smaller settings than ``make demo``: ``--train-episodes`` training episodes per style, ``--train-explore``
   exploratory episodes), into ``runs/transfer-train``.
2. ``--scenario NAME`` (repeatable): ``evaluate_transfer`` of those rewards in the new scenario, ``--episodes``
   seeded episodes per driver and style, into ``runs/transfer-NAME`` (report, plots, transfer.json).
3. ``--table``: collect every ``runs/transfer-*/transfer.json`` into ``bench/results/transfer.{json,md}``.

The README's numbers took the rewards of a full demo run instead of ``--train`` (``drive-irl demo --out
runs/demo --no-bayesian --transfer ''``: the ``make demo`` settings, seed 0) via ``--train-dir runs/demo``.

Run the whole thing (about 15 min of CPU per scenario at most with the defaults)::

    nice .venv/bin/python bench/bench_transfer.py --train --scenario dense --scenario more-lanes \
        --scenario aggressive --scenario merge --table

``--quick``: the same two steps on tiny settings, in a temporary folder and a fresh temporary cache: train on the
``tiny`` scenario (4 training and 4 exploratory episodes per style), transfer to ``dense`` (2 episodes per driver
and style, 4 exploratory, 2 refining); writes only bench/results/quick/transfer.json::

    nice .venv/bin/python bench/bench_transfer.py --quick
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

from drive_irl.demo import run_demo
from drive_irl.evaluate.transfer import evaluate_transfer, markdown_table, targets_tables, transfer_targets
from drive_irl.parallel import close_client, local_client
from drive_irl.reward import load_reward
from drive_irl.schema import read_table
from drive_irl.serialize import jsonable
from drive_irl.sources.highway import load_style

STYLES = ("speedy", "cautious", "keep-right")
QUICK_STYLES = ("cautious",)  # --quick


def _f(e, d=1):
    if not e or e.get("mean") is None:
        return "–"
    return f"{e['mean']:.{d}f} [{e['lo']:.{d}f}, {e['hi']:.{d}f}]"


def compact_table(results: dict, *, prefix: str = "", default_label: str = "default") -> list[str]:
    """README table: per scenario and style, EVD / collision rate / headway W1 of learned, BC and default."""
    lines = ["| scenario (episodes) | style | expert collisions | learned: EVD | collisions | headway W1 [s] | "
             f"BC: EVD | collisions | headway W1 [s] | {default_label}: EVD | collisions | headway W1 [s] |",
             "|---" * 12 + "|"]
    for name, res in results.items():
        for s, by in res["summary"].items():
            row = [f"{prefix}{name} ({res['settings']['episodes']})", s, _f(by["expert"]["collision_rate"], 2)]
            for d in ("learned", "bc", "default"):
                e = by.get(d) or {}
                row += [_f(e.get("evd")), _f(e.get("collision_rate"), 2), _f(e.get("headway_w1"), 2)]
            lines.append("| " + " | ".join(row) + " |")
    return lines


def quick() -> int:
    """``--quick``: train on ``tiny``, transfer to ``dense``, tiny settings; only the quick JSON is written."""
    from quick import cpu_seconds, fresh_cache, transfer_metrics, write_quick

    w0, c0 = time.perf_counter(), cpu_seconds()
    with fresh_cache(), tempfile.TemporaryDirectory(prefix="transfer_quick_") as tmp:
        train = Path(tmp) / "train"
        # one style (the pipeline is the same per style), tests/test_demo.py's episode counts; highway-env's
        # stepping is nearly all the cost
        styles = QUICK_STYLES
        run_demo(train, scenario="tiny", styles=styles, episodes=3, heldout=2, explore_episodes=3, transfer=None,
                 bayesian=False, workers=1, log=lambda s: None)
        train_s = time.perf_counter() - w0
        rewards = {s: load_reward(train / "rewards" / f"{s}.json") for s in styles}
        res = evaluate_transfer(rewards, "dense", episodes=1, out=Path(tmp) / "transfer-dense",
                                true_styles={s: load_style(s) for s in styles},
                                train_demos=read_table(train / "demos.parquet"), explore_episodes=3,
                                refine_episodes=1, bootstrap=100, progress=False)
    m = {"wall_s": time.perf_counter() - w0, "cpu_s": cpu_seconds() - c0, "train_wall_s": train_s}
    m.update(transfer_metrics(res["summary"]))
    write_quick("transfer", m,  # seconds, EVD and collision rates: lower is better
                settings={"styles": QUICK_STYLES, "train": [3, 2, 3], "transfer": "dense", "episodes": 1,
                          "explore": 3, "refine": 1})
    print(f"wrote quick metrics ({m['wall_s']:.0f} s wall, {m['cpu_s']:.0f} s CPU)")
    return 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--train", action="store_true", help="train the rewards (run_demo on the default scenario)")
    ap.add_argument("--train-episodes", type=int, default=20, help="training episodes per style")
    ap.add_argument("--train-explore", type=int, default=40, help="exploratory episodes of the training run")
    ap.add_argument("--scenario", action="append", default=[], help="a new scenario to transfer to (repeatable)")
    ap.add_argument("--episodes", type=int, default=20, help="transfer episodes per driver and style")
    ap.add_argument("--table", action="store_true", help="collect RUNS/transfer-*/transfer.json into the tables")
    ap.add_argument("--runs", default=str(ROOT / "runs"), help="folder of the run folders")
    ap.add_argument("--workers", type=int, default=1,
                    help="dask LocalCluster worker processes for the episodes (same numbers; default 1)")
    ap.add_argument("--train-dir", default=None,
                    help="a demo run folder to take the rewards and demonstrations from (default RUNS/transfer-train)")
    ap.add_argument("--quick", action="store_true",
                    help="train on tiny, transfer to dense, 2 episodes, in a temporary folder; writes only "
                         "bench/results/quick/transfer.json")
    a = ap.parse_args()
    if a.quick:
        return quick()
    runs = Path(a.runs)
    train = Path(a.train_dir) if a.train_dir else runs / "transfer-train"
    if a.train:
        t = time.process_time()
        run_demo(train, scenario="default", styles=STYLES, episodes=a.train_episodes, heldout=2,
                 explore_episodes=a.train_explore, transfer=None, bayesian=False)
        print(f"train: {time.process_time() - t:.0f} s CPU")
    client = local_client(a.workers) if a.scenario else None
    try:
        for name in a.scenario:
            rewards = {s: load_reward(train / "rewards" / f"{s}.json") for s in STYLES}
            demos = read_table(train / "demos.parquet")
            t = time.process_time()
            res = evaluate_transfer(rewards, name, episodes=a.episodes, out=runs / f"transfer-{name}",
                                    true_styles={s: load_style(s) for s in STYLES}, train_demos=demos, log=print,
                                    progress=False, client=client)
            print(f"{name}: {time.process_time() - t:.0f} s CPU (main process), {res['elapsed_s']:.0f} s wall")
    finally:
        close_client(client)
    if a.table:
        results = {}
        for p in sorted(runs.glob("transfer-*/transfer.json")):
            res = json.loads(p.read_text())
            res["targets"] = transfer_targets(res["summary"], res.get("episodes"),
                                              bootstrap=res["settings"].get("bootstrap", 400))  # recomputed from the saved rows
            results[p.parent.name.removeprefix("transfer-")] = res
        out = ROOT / "bench" / "results"
        out.mkdir(parents=True, exist_ok=True)
        slim = {k: {kk: v[kk] for kk in ("scenario", "settings", "summary", "targets", "failed", "elapsed_s",
                                         "learned_weights", "true_weights")} for k, v in results.items()}
        (out / "transfer.json").write_text(json.dumps(jsonable(slim), indent=2))
        lines = ["# Transfer to new traffic", "",
                 "`nice .venv/bin/python bench/bench_transfer.py --train --scenario dense --scenario more-lanes "
                 "--scenario aggressive --scenario merge --table`", ""]
        first = True
        for name, res in results.items():
            tab = markdown_table(res, scenario_column=True)
            lines += tab if first else tab[2:]
            first = False
        lines += [""] + targets_tables(results)
        lines += ["", "Settings: " + "; ".join(
            f"{n}: {r['settings']['episodes']} episodes/driver, {r['settings']['explore_episodes']} exploratory, "
            f"{r['elapsed_s']:.0f} s wall" for n, r in results.items()), ""]
        (out / "transfer.md").write_text("\n".join(lines))
        (out / "transfer_readme.md").write_text("\n".join(compact_table(results)) + "\n")
        print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
