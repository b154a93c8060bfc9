"""evaluate/plots.py and evaluate/route_plots.py: maps are drawn, written and non-empty; bad input is refused."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.evaluate.plots import PlotError, edge_shapes, plot_match, save_figure
from drive_irl.evaluate.route_plots import edge_cost_map, plot_trip, plot_trips
from drive_irl.mdp.roads import road_network
from drive_irl.reward import Reward
from drive_irl.route_table import read_routes

ROOT = Path(__file__).resolve().parents[1]
TOWN = ROOT / "scenarios" / "sumo" / "tiny_town" / "tiny_town.net.xml"
DATA = ROOT / "data" / "sumo"
PNG = b"\x89PNG\r\n\x1a\n"


def _ink(path: Path) -> float:
    """Share of pixels that are not background white: a picture, not a blank canvas."""
    import matplotlib.image as mpimg

    img = mpimg.imread(path)[..., :3]
    return float((img.min(axis=-1) < 0.9).mean())


@pytest.fixture(scope="module")
def shapes():
    return edge_shapes(TOWN)


def test_edge_shapes_are_xy_polylines(shapes):
    assert len(shapes) > 10
    for s in shapes.values():
        assert s.ndim == 2 and s.shape[1] == 2 and len(s) >= 2


def test_plot_match_of_a_shipped_trace(shapes, tmp_path):
    traces = pd.read_csv(DATA / "tiny_town.traces.csv")
    matched = read_routes(DATA / "tiny_town.matched.rou.xml")
    truth = read_routes(DATA / "tiny_town.true.rou.xml")
    tid = str(matched["id"].iloc[0])
    xy = traces[traces["trace"].astype(str) == tid][["x", "y"]].to_numpy()
    m = matched.set_index("id").loc[tid, "edges"].split()
    t = truth.set_index("id").loc[tid, "edges"].split()
    ax = plot_match(shapes, xy, m, truth=t, title=f"trace {tid}")
    labels = [h.get_label() for h in ax.get_legend().legend_handles]
    assert labels == ["ground truth", "matched", "trace"]
    path = save_figure(ax.figure, tmp_path / "match.png")
    assert path.read_bytes()[:8] == PNG and path.stat().st_size > 5000 and _ink(path) > 0.01
    # the network path works as well as the shapes; without the truth there is no truth line
    ax2 = plot_match(TOWN, xy, m)
    assert [h.get_label() for h in ax2.get_legend().legend_handles] == ["matched", "trace"]


def test_plot_match_refuses_bad_input(shapes):
    with pytest.raises(PlotError, match=r"trace has shape \(3,\)"):
        plot_match(shapes, np.zeros(3), [next(iter(shapes))])
    with pytest.raises(PlotError, match="edge 'nope' has no shape"):
        plot_match(shapes, np.zeros((2, 2)), ["nope"])


def test_route_plots_colour_the_network_by_the_learned_edge_cost(shapes, tmp_path):
    net = road_network(TOWN)
    w = np.zeros(len(net.feature_names))
    w[net.feature_names.index("free_flow_time")] = 2.0
    model = Reward("route", net.feature_specs, w)
    cost = edge_cost_map(model, net)
    assert cost.index.tolist() == net.edge_ids
    np.testing.assert_allclose(cost.to_numpy(), net.edge_costs(w).to_numpy())
    truth = read_routes(DATA / "tiny_town.true.rou.xml")
    matched = read_routes(DATA / "tiny_town.matched.rou.xml").set_index("id")["edges"]
    trips = [(str(i), e.split(), matched[i].split() if i in matched.index else None)
             for i, e in zip(truth["id"], truth["edges"])]
    ax = plot_trip(shapes, trips[0][1], trips[0][2], edge_cost=cost, title="one trip")
    assert len(ax.figure.axes) == 2  # the map and its colour bar
    paths = plot_trips(shapes, trips, tmp_path / "plots", edge_cost=cost, n=2, seed=1)
    assert len(paths) == 2 and len({p.name for p in paths}) == 2
    for p in paths:
        assert p.read_bytes()[:8] == PNG and p.stat().st_size > 5000 and _ink(p) > 0.01
    # the same seed picks the same trips
    assert [p.name for p in plot_trips(shapes, trips, tmp_path / "again", edge_cost=cost, n=2, seed=1)] == \
        [p.name for p in paths]
