"""The pictures of docs/integrations.md, made with the project's own commands and functions.

1. Route prediction on the shipped 8 x 8 grid (``scenarios/routes``): ``drive-irl routes fit`` (MaxEnt, 30
   L-BFGS iterations) on ``train.rou.xml``, ``routes predict`` for ``test.trips.xml``, ``routes evaluate --plot``
   for a seeded sample of trips -> ``docs/img/integrations/routes/trip-<id>.png``.
2. Map matching on the shipped tiny_town traces (``data/sumo``: noisy traces sampled from a SUMO run, their HMM
   matches and the true routes): :func:`drive_irl.evaluate.plots.plot_match` of one trace ->
   ``docs/img/integrations/match.png``.

    nice .venv/bin/python bench/integration_plots.py [--quick]   # --quick: 5 L-BFGS iterations, 1 trip
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import pandas as pd

from drive_irl.cli import main as cli
from drive_irl.evaluate.plots import edge_shapes, plot_match, save_figure
from drive_irl.route_table import read_routes

OUT = ROOT / "docs" / "img" / "integrations"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true", help="5 L-BFGS iterations, one trip plot, into a temp folder")
    p.add_argument("--trip", default=None, help="map matching: the trace id to draw (default: the first)")
    a = p.parse_args(argv)
    out = Path(tempfile.mkdtemp(prefix="integration-plots-")) if a.quick else OUT
    routes = ROOT / "scenarios" / "routes"
    work = Path(tempfile.mkdtemp(prefix="integration-routes-"))
    net = str(routes / "grid.net.xml")
    for old in (out / "routes").glob("trip-*.png"):  # a rerun replaces the pictures
        old.unlink()
    assert cli(["routes", "fit", "--net", net, "--routes", str(routes / "train.rou.xml"), "--out",
                str(work / "model.json"), "--max-iter", "5" if a.quick else "30", "--quiet"]) == 0
    assert cli(["routes", "predict", "--net", net, "--model", str(work / "model.json"), "--trips",
                str(routes / "test.trips.xml"), "--out", str(work / "pred.rou.xml"), "--quiet"]) == 0
    assert cli(["routes", "evaluate", "--net", net, "--observed", str(routes / "test.rou.xml"), "--predicted",
                str(work / "pred.rou.xml"), "--model", str(work / "model.json"), "--plot", str(out / "routes"),
                "--plot-trips", "1" if a.quick else "2", "--seed", "3"]) == 0
    data = ROOT / "data" / "sumo"
    traces = pd.read_csv(data / "tiny_town.traces.csv")
    matched = read_routes(data / "tiny_town.matched.rou.xml").set_index("id")["edges"]
    truth = read_routes(data / "tiny_town.true.rou.xml").set_index("id")["edges"]
    tid = a.trip or str(matched.index[0])
    xy = traces[traces["trace"].astype(str) == tid][["x", "y"]].to_numpy()
    town = ROOT / "scenarios" / "sumo" / "tiny_town" / "tiny_town.net.xml"
    ax = plot_match(edge_shapes(town), xy, matched[tid].split(), truth=truth[tid].split(),
                    title=f"tiny_town trace {tid}: {len(xy)} points, matched vs true route")
    path = save_figure(ax.figure, out / "match.png")
    print(f"wrote {path} and {out / 'routes'}/")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
