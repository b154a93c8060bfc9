"""The transfer evaluation's outputs: markdown tables, the report, the PNG plots and the JSON/Parquet files
of :func:`drive_irl.evaluate.transfer.evaluate_transfer`."""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drive_irl.evaluate.driving import DRIVERS
from drive_irl.evaluate.stats import scenario_learned_minus_bc
from drive_irl.features.driving import HEADWAY_CLIP
from drive_irl.schema import set_meta, write_table
from drive_irl.serialize import jsonable

TARGETS_HEADER = ("learned beats BC on EVD | learned − BC EVD [95%] | collision rate expert / learned | "
                  "within 10 points | not worse by > 10 points |")
LABELS = {"expert": "expert (true reward)", "learned": "learned reward", "bc": "behavioural cloning",
          "default": "default driver (IDM/MOBIL)"}


COLORS = {"expert": "#4c72b0", "learned": "#55a868", "bc": "#c44e52", "default": "#8c8c8c"}


def _label(res: Mapping[str, Any], driver: str) -> str:
    """Legend label of a driver (the SUMO default driver is not IDM/MOBIL)."""
    if driver == "default" and res.get("settings", {}).get("default_label"):
        return str(res["settings"]["default_label"])
    return LABELS[driver]


def _fmt(e: Mapping[str, Any] | None, digits: int = 2) -> str:
    if not e or "mean" not in e or e["mean"] is None or (isinstance(e["mean"], float) and math.isnan(e["mean"])):
        return "–"
    return f"{e['mean']:.{digits}f} [{e['lo']:.{digits}f}, {e['hi']:.{digits}f}]"


def target_rows(targets: Mapping[str, Mapping[str, Any]], *, prefix: str = "") -> list[str]:
    """Markdown rows of the targets table, one per style (columns: :data:`TARGETS_HEADER`)."""
    rows = []
    for s, t in targets.items():
        b = t.get("learned_beats_bc_on_evd")
        diff = t.get("evd_learned_minus_bc")
        rows.append(f"| {prefix}{s} | {'–' if b is None else ('yes' if b else 'no')} | "
                    f"{_fmt(diff, 1)}{' (' + t['learned_vs_bc'] + ')' if diff else ''} | "
                    f"{t.get('collision_rate_expert', float('nan')):.2f} / {t.get('collision_rate_learned', float('nan')):.2f} | "
                    f"{'yes' if t.get('collision_within_10pts') else 'no'} | "
                    f"{'yes' if t.get('collision_not_worse_10pts') else 'no'} |")
    return rows


def targets_tables(results: Mapping[str, Mapping[str, Any]], *, prefix: str = "") -> list[str]:
    """Markdown of the targets over several scenarios (``{name: transfer result}``): one row per scenario and
    style (:func:`target_rows`), then the style-balanced learned-minus-BC EVD per scenario
    (:func:`scenario_learned_minus_bc`). ``prefix`` goes before each scenario name (e.g. ``"sumo:"``)."""
    lines = ["| scenario | style | " + TARGETS_HEADER, "|---" * 7 + "|"]
    for name, res in results.items():
        lines += target_rows(res["targets"], prefix=f"{prefix}{name} | ")
    lines += ["", "| scenario | learned − BC EVD, all styles (paired by seed) [95%] |", "|---|---|"]
    for name, res in results.items():
        d = scenario_learned_minus_bc(res.get("episodes") or [], bootstrap=res["settings"].get("bootstrap", 400))
        lines.append(f"| {prefix}{name} | " + ("–" if d is None else f"{d['mean']:.2f} [{d['lo']:.2f}, {d['hi']:.2f}]")
                     + " |")
    return lines


def markdown_table(res: Mapping[str, Any], *, scenario_column: bool = False) -> list[str]:
    """The report's main table as Markdown lines (one row per style and driver)."""
    head = ("| scenario " if scenario_column else "") + "| style | driver | EVD | collision rate | headway W1 [s] | " \
        "lane-occupancy TV | mean speed [m/s] | lane changes / min | failed |"
    lines = [head, "|---" * (head.count("|") - 1) + "|"]
    for s, by in res["summary"].items():
        for d in DRIVERS:
            e = by.get(d)
            if e is None:
                continue
            pre = f"| {res['scenario']['name']} " if scenario_column else ""
            if "note" in e:
                lines.append(pre + f"| {s} | {d} | {e['note']} |" + " |" * 6)
                continue
            evd = "0 (reference)" if d == "expert" else _fmt(e["evd"])
            lines.append(pre + f"| {s} | {d} | {evd} | {_fmt(e['collision_rate'])} | "
                         f"{'–' if d == 'expert' else _fmt(e['headway_w1'])} | "
                         f"{'–' if d == 'expert' else _fmt(e['lane_occupancy_tv'])} | {_fmt(e['mean_speed'], 1)} | "
                         f"{_fmt(e['lane_change_rate'], 1)} | {e['failed']}/{e['episodes']} |")
    return lines


def write_outputs(out: Path, res: dict, table: pd.DataFrame | None, per: dict, styles: list[str], drivers: list[str]) -> None:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        (tmp / "transfer.json").write_text(json.dumps(jsonable(res), indent=2))
        pd.DataFrame(res["episodes"]).to_csv(tmp / "episodes.csv", index=False)
        if table is not None and len(table):
            table = table.copy()
            set_meta(table, scenario=res["scenario"], true_weights=res["true_weights"])
            write_table(table, tmp / "trajectories.parquet")
        write_plots(tmp, res, per, styles, drivers)
        write_report(tmp, res)
        if out.exists():
            old = out.with_name(f".{out.name}.old-{os.getpid()}")
            os.replace(out, old)
            shutil.rmtree(old, ignore_errors=True)
        os.replace(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def write_plots(tmp: Path, res: dict, per: dict, styles: list[str], drivers: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("evd", "EVD (true reward)"), ("collision_rate", "collision rate"), ("headway_w1", "headway W1 [s]"),
              ("lane_occupancy_tv", "lane-occupancy TV"), ("mean_speed", "mean speed [m/s]"),
              ("lane_change_rate", "lane changes / min")]
    fig, axes = plt.subplots(1, len(panels), figsize=(3.3 * len(panels), 3.4))
    x = np.arange(len(styles))
    wbar = 0.8 / len(drivers)
    for ax, (key, title) in zip(axes, panels):
        for j, d in enumerate(drivers):
            vals, lo, hi = [], [], []
            for s in styles:
                e = res["summary"][s].get(d, {}).get(key) or {}
                m = e.get("mean", np.nan)
                vals.append(m)
                # a resampled distance's interval need not contain the full-sample value (upward bias)
                lo.append(max(m - e.get("lo", m), 0.0))
                hi.append(max(e.get("hi", m) - m, 0.0))
            ax.bar(x + (j - (len(drivers) - 1) / 2) * wbar, vals, wbar, yerr=[lo, hi], capsize=2,
                   color=COLORS[d], label=_label(res, d))
        ax.set_xticks(x, styles, rotation=30, ha="right")
        ax.set_title(title, fontsize=10)
        ax.axhline(0, color="k", lw=0.5)
    # one legend for all panels, below them: inside a panel it covered bars
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(drivers), fontsize=8, frameon=False)
    fig.suptitle(f"transfer to '{res['scenario']['name']}': {res['settings']['episodes']} episodes per driver "
                 "(95% intervals)", fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(tmp / "metrics.png", dpi=110)
    plt.close(fig)
    for key, xlabel, bins in [("thw", "time headway [s] (4 = no leader within range)", np.linspace(0, HEADWAY_CLIP, 21)),
                              ("speed", "speed [m/s]", np.linspace(0, 40, 21))]:
        fig, axes = plt.subplots(1, len(styles), figsize=(4.2 * len(styles), 3.2), sharey=True)
        axes = np.atleast_1d(axes)
        for ax, s in zip(axes, styles):
            for d in drivers:
                p = per[(s, d)]
                v = np.concatenate(p["thw"]) if key == "thw" else p["speed"]
                if len(v):
                    ax.hist(v, bins=bins, histtype="step", density=True, lw=1.5, color=COLORS[d], label=_label(res, d))
            ax.set_title(s)
            ax.set_xlabel(xlabel)
        axes[0].set_ylabel("density")
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(tmp / ("headway_hist.png" if key == "thw" else "speed_hist.png"), dpi=110)
        plt.close(fig)


def write_report(tmp: Path, res: dict) -> None:
    st = res["settings"]
    sc = res["scenario"]
    lines = [
        f"# Transfer to new traffic: scenario `{sc['name']}`", "",
        f"{sc['env_id']}, config `{json.dumps(sc['config'])}`. {st['episodes']} seeded episodes per driver and "
        f"style (traffic seeds {st['seeds'][0]}..{st['seeds'][1]}, the same for every driver). World models of this "
        f"scenario from {st['explore_episodes']} exploratory episodes; the experts' refined with the true styles, "
        f"the learned rewards' {'refined with the learned rewards' if st['learned_model'] == 'refined' else 'not refined'}"
        f" ({st['refine_episodes']} episodes per style). Default driver: {st['default_driver']}. Discount "
        f"{st['discount']}; 95% intervals (Wilson for collision rates, bootstrap over seeds otherwise). "
        f"Elapsed {res['elapsed_s']:.0f} s.", "",
        "EVD = mean over seeds of (true-reward discounted return of the expert - that of the driver); lower is "
        "better, 0 is the expert. Headway W1 and lane-occupancy TV are distances to the expert's distributions.", "",
    ]
    lines += markdown_table(res)
    lines += ["", "## Targets", "", "| style | " + TARGETS_HEADER, "|---" * 6 + "|"]
    lines += target_rows(res["targets"])
    overall = scenario_learned_minus_bc(res["episodes"], bootstrap=res["settings"]["bootstrap"])
    if overall is not None:
        lines += ["", f"All styles (mean over styles per seed, paired): learned − BC EVD {_fmt(overall, 2)}."]
    if res["failed"]:
        lines += ["", "## Failed episodes (kept in the statistics as collisions)", ""]
        for r in res["failed"]:
            lines.append(f"- {r['driver']} / {r['style']}: seed {r['seed']}: {r['error']}")
    else:
        lines += ["", "No episode failed."]
    if res.get("bc"):
        lines += ["", "## Behavioural cloning fits (training scenario)", ""]
        for s, info in res["bc"].items():
            lines.append(f"- {s}: {info['rows']} rows, training accuracy {info['train_accuracy']:.3f}")
    lines += ["", "![metrics](metrics.png)", "", "![headway histograms](headway_hist.png)", "",
              "![speed histograms](speed_hist.png)", "",
              "Files: `transfer.json` (every number), `episodes.csv` (per-episode metrics), `trajectories.parquet` "
              "(every recorded step, column `driver`).", ""]
    (tmp / "report.md").write_text("\n".join(lines))
