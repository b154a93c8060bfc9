"""The taxi pipeline end to end on a slice of the Beijing benchmark: GPS -> matched routes -> route IRL ->
predicted routes (the matching half on the table network; route IRL on a SUMO net built from the same tables,
which is what main's road-network MDP reads)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from drive_irl.evaluate.routes import baseline_costs, predict_table, route_metrics
from drive_irl.irl.routes import fit_routes, network_costs
from drive_irl.mdp.roads import road_network
from drive_irl.route_table import coerce_routes
from drive_irl.sources.road_geometry import write_sumo_net
from drive_irl.sources.traces import MapMatcher, read_traces

SLICE = Path(__file__).parent / "data" / "beijing_slice"


def test_beijing_slice_gps_to_predicted_routes(tmp_path):
    links = pd.read_csv(SLICE / "links.csv", dtype={"id": str, "from_node": str, "to_node": str})
    nodes = pd.read_csv(SLICE / "nodes.csv", dtype={"id": str})
    traces = read_traces(SLICE / "traces.csv")
    # 1. map matching on the table network: every trace matched, every fix accounted for
    out = MapMatcher.from_tables(links, nodes, name="beijing slice").match_all(traces)
    assert out.errors.empty, out.errors
    assert len(out.routes) == traces["trace"].nunique() and len(out.points) == len(traces)
    to = dict(zip(links["id"], links["to_node"]))
    fr = dict(zip(links["id"], links["from_node"]))
    for e in out.routes["edges"]:
        r = e.split()
        assert all(to[a] == fr[b] for a, b in zip(r, r[1:]))  # connected routes of the network
    # 2. route IRL on the same network (as SUMO net: link ids kept)
    net = road_network(write_sumo_net(links, nodes, tmp_path / "slice.net.xml"))
    routes = coerce_routes(out.routes.loc[out.routes["edges"].str.split().str.len() >= 2, ["id", "edges"]]
                           .reset_index(drop=True))
    fit = fit_routes(net, routes, max_iter=5)
    assert np.isfinite(fit.curve["loss"]).all() and fit.curve["loss"].iloc[-1] <= fit.curve["loss"].iloc[0]
    # 3. predicted routes for the same trips (origin, destination), scored against the matched ones
    costs = network_costs(fit.reward, net)
    pred, errors = predict_table(net, costs, routes)
    assert errors.empty and len(pred) == len(routes)
    enc = lambda tab: [net.encode_route(e.split())[0] for e in tab["edges"]]
    m = route_metrics(net, enc(routes), enc(pred))
    base, _ = predict_table(net, baseline_costs(net, "shortest"), routes)
    b = route_metrics(net, enc(routes), enc(base))
    assert m["n_missing"] == 0 and 0 < m["mean_iou"] <= 1
    assert m["mean_iou"] >= b["mean_iou"] - 0.05  # the fitted costs explain the routes about as well or better
