"""Route prediction benchmark: accuracy on held-out trips and scaling with network size.

Run: ``.venv/bin/python bench/bench_routes.py`` (both parts; ``--part accuracy`` or ``--part scaling``;
``--sizes 16,50,158,500`` grid side lengths, i.e. about 1k, 10k, 100k and 1M edges). Writes
``bench/results/routes_accuracy.{json,md}`` and ``bench/results/routes_scaling.{json,md}``.

Accuracy: three route-choice populations on ``scenarios/routes/grid.net.xml`` (400 training, 200 held-out trips
each): the shipped MaxEnt-logit population (``scenarios/routes/make_demos.py``), the same population with 3x
sharper preferences (less noise), and SUMO's ``duarouter`` with time penalties for traffic lights, minor links and
U-turns, a priority factor and randomly disturbed edge weights (``--weights.random-factor 2``) -- a population
that is *not* in the model class. For each: the learned model (MaxEnt and RHIP H=10), the fastest and shortest
baselines and the noise ceiling (the held-out trips routed again by the same population with another seed).

Scaling: synthetic grids (:func:`drive_irl.mdp.roads.grid_network`), each size in its own process for its
memory peak: seconds per fit iteration (objective + gradient for 8 trips to 8 destinations, RHIP H=10, local
and full-graph backward pass; MaxEnt on the small sizes), routes predicted per second, and a plain networkx
implementation of the same steps in the same process (ratio = networkx time / ours). Also SUMO duarouter's
throughput on a 960-edge netgenerate grid with 4,283 trips against ``drive-irl routes predict`` on the same trips.

``--quick``: accuracy on the shipped logit population only (MaxEnt, no RHIP fit), scaling on the 16 x 16 grid only (200 routes
predicted), duarouter against ``drive-irl routes predict`` on 500 trips; writes only
``bench/results/quick/routes.json``.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
RESULTS = ROOT / "bench" / "results"
SCEN = ROOT / "scenarios" / "routes"


def sumo_bin(name: str) -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / "bin" / name)


# ------------------------------------------------------------------------------------------------ accuracy


def _metrics_block(net, obs, o, d, fits, resampled, true_w=None):
    from drive_irl.evaluate.routes import (
        baseline_costs,
        most_likely_routes,
        route_log_likelihood,
        route_metrics,
    )

    rows = {}
    for name, (reward, horizon) in fits.items():
        c = net.turn_costs(reward.weights)
        rows[name] = route_metrics(net, obs, most_likely_routes(net, c, o, d))
        rows[name]["mean_log_likelihood"] = float(route_log_likelihood(net, c, obs, horizon=horizon).mean())
    for kind in ("fastest", "shortest"):
        rows[kind] = route_metrics(net, obs, most_likely_routes(net, baseline_costs(net, kind), o, d))
    rows["noise_ceiling"] = route_metrics(net, obs, resampled)
    if true_w is not None:
        c = net.turn_costs(true_w)
        rows["true_cost_oracle"] = route_metrics(net, obs, most_likely_routes(net, c, o, d))
        rows["true_cost_oracle"]["mean_log_likelihood"] = float(route_log_likelihood(net, c, obs).mean())
    f, ceil = rows["fastest"]["mean_iou"], rows["noise_ceiling"]["mean_iou"]
    for name in fits:
        rows[name]["gap_closed_iou"] = (rows[name]["mean_iou"] - f) / (ceil - f) if ceil != f else float("nan")
        fe, ce = rows["fastest"]["exact_match"], rows["noise_ceiling"]["exact_match"]
        rows[name]["gap_closed_exact"] = (rows[name]["exact_match"] - fe) / (ce - fe) if ce != fe else float("nan")
    return rows


def _duarouter(net_path: Path, trips_xml: Path, out: Path, seed: int) -> float:
    cmd = [sumo_bin("duarouter"), "-n", str(net_path), "--route-files", str(trips_xml), "-o", str(out),
           "--weights.random-factor", "2", "--weights.priority-factor", "1", "--weights.tls-penalty", "10",
           "--weights.minor-penalty", "5", "--weights.turnaround-penalty", "30", "--seed", str(seed),
           "--no-step-log", "--ignore-errors", "--no-warnings"]
    t = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - t


def accuracy(*, populations: tuple[str, ...] = ("logit", "logit_sharp_x3", "duarouter")) -> dict:
    sys.path.insert(0, str(SCEN))
    from make_demos import true_weights  # the shipped population's true cost

    from drive_irl.evaluate.routes import routes_to_table, simulate_population
    from drive_irl.irl.routes import fit_routes, prepare_demos
    from drive_irl.mdp.roads import road_network
    from drive_irl.route_table import read_routes, write_routes

    net = road_network(SCEN / "grid.net.xml")
    train_t = read_routes(SCEN / "train.rou.xml")
    test_t = read_routes(SCEN / "test.rou.xml")
    res_t = read_routes(SCEN / "test_resampled.rou.xml")
    tr, te, rs = prepare_demos(net, train_t), prepare_demos(net, test_t), prepare_demos(net, res_t)
    w = true_weights(net)
    pops = {}

    def run(name, train_demos, test_demos, resampled, true_w):
        fits, timing = {}, {}
        # --quick: MaxEnt only (RHIP H = 10's fit was three quarters of the quick run's time)
        for label, H in (("maxent", None),) + ((("rhip_h10", 10),) if populations != ("logit",) else ()):
            t = time.perf_counter()
            fit = fit_routes(net, train_demos, horizon=H)
            timing[label] = {"seconds": time.perf_counter() - t, "iterations": fit.diagnostics["iterations"],
                             "seconds_per_evaluation": fit.diagnostics["seconds_per_evaluation"]}
            fits[label] = (fit.reward, H)
        rows = _metrics_block(net, test_demos.routes, test_demos.origin, test_demos.dest, fits, resampled, true_w)
        pops[name] = {"metrics": rows, "fit": timing,
                      "weights": {k: r.weight_dict() for k, (r, _) in fits.items()}}
        print(f"  {name}: done", flush=True)

    run("logit", tr, te, rs.routes, w)
    if populations == ("logit",):  # --quick
        return {"network": str((SCEN / "grid.net.xml").relative_to(ROOT)), "edges": net.n_states,
                "turns": net.n_turns, "n_train": len(tr.origin), "n_test": len(te.origin), "populations": pops}
    # 3x sharper preferences, same trips
    o_all = np.r_[tr.origin, te.origin]
    d_all = np.r_[tr.dest, te.dest]
    _, _, R = simulate_population(net, 3 * w, len(o_all), seed=11, origins=o_all, dests=d_all)
    _, _, R2 = simulate_population(net, 3 * w, len(te.origin), seed=12, origins=te.origin, dests=te.dest)
    n = len(tr.origin)
    run("logit_sharp_x3", prepare_demos(net, routes_to_table(net, R[:n])), prepare_demos(net, routes_to_table(net, R[n:])), R2, 3 * w)
    # duarouter population on the same origin-destination pairs
    import pandas as pd

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        both = pd.concat([train_t, test_t], ignore_index=True)
        both["from"] = [net.edge_ids[k] for k in o_all]
        both["to"] = [net.edge_ids[k] for k in d_all]
        both["edges"] = None
        write_routes(both, tmp / "trips.xml")
        _duarouter(SCEN / "grid.net.xml", tmp / "trips.xml", tmp / "a.rou.xml", seed=1)
        _duarouter(SCEN / "grid.net.xml", tmp / "trips.xml", tmp / "b.rou.xml", seed=2)
        # duarouter writes vehicles in departure order, the same as the trips'; check the ids to be sure
        a, b = read_routes(tmp / "a.rou.xml"), read_routes(tmp / "b.rou.xml")
        if a["id"].tolist() != both["id"].tolist() or b["id"].tolist() != both["id"].tolist():
            raise RuntimeError("duarouter dropped or reordered trips")
    da, db = prepare_demos(net, a), prepare_demos(net, b)
    sub = lambda dm, sl: type(dm)(dm.ids[sl], dm.origin[sl], dm.dest[sl], sum(np.bincount(net.turn_index(r[:-1], r[1:]), minlength=net.n_turns) for r in dm.routes[sl]), dm.routes[sl])
    run("duarouter", sub(da, slice(0, n)), sub(da, slice(n, None)), db.routes[n:], None)
    return {"network": str((SCEN / "grid.net.xml").relative_to(ROOT)), "edges": net.n_states, "turns": net.n_turns,
            "n_train": n, "n_test": len(te.origin), "populations": pops}


def accuracy_markdown(r: dict) -> str:
    out = [f"Network `{r['network']}` ({r['edges']} edges, {r['turns']} turns); {r['n_train']} training and "
           f"{r['n_test']} held-out trips per population.\n"]
    for name, p in r["populations"].items():
        out.append(f"\n**{name}**\n")
        out.append("| predictor | exact match | mean IoU | distance matched | trips >= 90% matched | mean log-lik. | gap closed (IoU) | gap closed (exact) |")
        out.append("|---|---|---|---|---|---|---|---|")
        for k, m in p["metrics"].items():
            ll = f"{m['mean_log_likelihood']:.3f}" if "mean_log_likelihood" in m else ""
            g = f"{100 * m['gap_closed_iou']:.0f}%" if "gap_closed_iou" in m else ""
            ge = f"{100 * m['gap_closed_exact']:.0f}%" if "gap_closed_exact" in m else ""
            out.append(f"| {k} | {m['exact_match']:.3f} | {m['mean_iou']:.3f} | {m['distance_matched']:.3f} | "
                       f"{m['trips_90pct']:.3f} | {ll} | {g} | {ge} |")
        fit = ", ".join(f"{k}: {v['seconds']:.1f} s ({v['iterations']} iterations)" for k, v in p["fit"].items())
        out.append(f"\nfit time: {fit}\n")
    return "\n".join(out)


# ------------------------------------------------------------------------------------------------ scaling


def _nx_graph(net, costs):
    import networkx as nx

    G = nx.DiGraph()
    G.add_weighted_edges_from(zip(net.turn_from.tolist(), net.turn_to.tolist(), costs.tolist()))
    for t, (a, b) in enumerate(zip(net.turn_from.tolist(), net.turn_to.tolist())):
        G[a][b]["t"] = t
    return G


def nx_fit_iteration(G, net, costs, demos, H):
    """The same RHIP objective and gradient in plain networkx / Python dicts (full graph, as a first version would)."""
    import networkx as nx

    R = G.reverse(copy=False)
    D = np.zeros(net.n_turns)
    vsum = 0.0
    for dst in np.unique(demos.dest).tolist():
        dist = nx.single_source_dijkstra_path_length(R, dst, weight="weight")
        succ = {}
        for s in dist:
            if s == dst:
                continue
            best = min(G[s].items(), key=lambda kv: kv[1]["weight"] + dist.get(kv[0], math.inf))
            succ[s] = best[0]
        Vs = [dist]
        for _ in range(H):
            prev = Vs[-1]
            V = {}
            for s in prev:
                if s == dst:
                    V[s] = 0.0
                    continue
                terms = [-(e["weight"] + prev[b]) for b, e in G[s].items() if b in prev]
                mx = max(terms)
                V[s] = -(mx + math.log(sum(math.exp(x - mx) for x in terms)))
            Vs.append(V)
        mass = {}
        for o in demos.origin[demos.dest == dst].tolist():
            mass[o] = mass.get(o, 0.0) + 1.0
            vsum += Vs[H][o]
        for i in range(H):
            Vc, Vn = Vs[H - i], Vs[H - i - 1]
            new = {}
            for s, m in mass.items():
                if s == dst:
                    continue
                for b, e in G[s].items():
                    if b not in Vn:
                        continue
                    p = math.exp(Vc[s] - e["weight"] - Vn[b])
                    D[e["t"]] += m * p
                    new[b] = new.get(b, 0.0) + m * p
            mass = new
        for s, m in mass.items():
            while s != dst:
                b = succ[s]
                D[G[s][b]["t"]] += m
                s = b
    loss = (float(demos.turn_counts @ costs) - vsum) / len(demos)
    return loss, (demos.turn_counts - D) / len(demos)


def one_size(n: int, nx_fit_max: int, nx_pred_max: int, n_pred: int) -> dict:
    from drive_irl.evaluate.routes import most_likely_routes
    from drive_irl.irl.routes import RouteDemos, route_objective
    from drive_irl.mdp.roads import grid_network

    out: dict = {"grid_side": n}
    t = time.perf_counter()
    net = grid_network(n, seed=0)
    out.update(edges=net.n_states, turns=net.n_turns, build_seconds=time.perf_counter() - t)
    rng = np.random.default_rng(0)
    w = np.zeros(len(net.feature_names))
    w[net.feature_names.index("free_flow_time")] = 10.0
    w[net.feature_names.index("turn_left")] = 1.0
    w[net.feature_names.index("length_residential")] = 4.0
    c = net.turn_costs(w)
    o, d = rng.integers(0, net.n_states, 8), rng.integers(0, net.n_states, 8)
    R = most_likely_routes(net, c, o, d)
    counts = sum(np.bincount(net.turn_index(r[:-1], r[1:]), minlength=net.n_turns) for r in R)
    demos = RouteDemos([str(i) for i in range(8)], o, d, counts.astype(float), R)
    c_eval = c * 1.2  # not the optimum, so the gradient is not ~0

    def timed(f, reps):
        ts = []
        for _ in range(reps):
            t = time.perf_counter()
            r = f()
            ts.append(time.perf_counter() - t)
        return min(ts), r

    reps = 3 if net.n_states < 200_000 else 1
    s_local, (l_local, g_local, _) = timed(lambda: route_objective(net, demos, c_eval, horizon=10), reps)
    out["fit_iteration_seconds_rhip10"] = s_local
    if net.n_states <= 200_000:
        from drive_irl.mdp import roads as mr

        def full():
            # the same objective with the backward pass over the whole graph (no origins): what locality buys
            from drive_irl.irl import routes as ir

            dests, orig, col = ir._batches(demos, 64)[0]
            back = mr.rhip_backward(net, c_eval, dests, horizon=10)
            p0 = np.zeros((net.n_states, len(dests)))
            np.add.at(p0, (orig, col), 1.0)
            return mr.rhip_forward(net, c_eval, back, p0)
        out["fit_iteration_seconds_rhip10_full_graph"] = timed(full, reps)[0]
    if net.n_states <= 20_000:
        out["fit_iteration_seconds_maxent"] = timed(lambda: route_objective(net, demos, c_eval * 3, horizon=None), reps)[0]
    pairs_o = rng.integers(0, net.n_states, n_pred)
    pairs_d = rng.integers(0, net.n_states, n_pred)
    s_pred, P = timed(lambda: most_likely_routes(net, c, pairs_o, pairs_d), 1)
    out["routes_per_second"] = n_pred / s_pred
    out["n_predicted"] = n_pred
    if net.n_states <= nx_fit_max or net.n_states <= nx_pred_max:
        import networkx as nx

        t = time.perf_counter()
        G = _nx_graph(net, c_eval)
        out["networkx_graph_build_seconds"] = time.perf_counter() - t
        if net.n_states <= nx_fit_max:
            s_nx, (l_nx, g_nx) = timed(lambda: nx_fit_iteration(G, net, c_eval, demos, 10), 1)
            out["networkx_fit_iteration_seconds_rhip10"] = s_nx
            out["fit_ratio_networkx_over_ours"] = s_nx / s_local
            out["networkx_matches_ours"] = bool(abs(l_nx - l_local) < 1e-6 and np.allclose(g_nx, g_local, atol=1e-8))
        if net.n_states <= nx_pred_max:
            G2 = _nx_graph(net, c)
            k = min(n_pred, 200 if net.n_states < 50_000 else 40)
            t = time.perf_counter()
            Q = [nx.bidirectional_dijkstra(G2, a, b)[1] for a, b in zip(pairs_o[:k].tolist(), pairs_d[:k].tolist())]
            s_nxp = time.perf_counter() - t
            out["networkx_routes_per_second"] = k / s_nxp
            out["predict_ratio_ours_over_networkx"] = out["routes_per_second"] / out["networkx_routes_per_second"]
            same_cost = [abs(c[net.turn_index(np.array(q[:-1]), np.array(q[1:]))].sum() - c[net.turn_index(p[:-1], p[1:])].sum()) < 1e-6
                         for p, q in zip(P[:k], Q)]
            out["networkx_same_route_cost"] = float(np.mean(same_cost))
    out["max_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return out


def duarouter_throughput(n_trips: int = 4283) -> dict:
    """duarouter vs ``drive-irl routes predict`` on a 960-edge netgenerate grid, end to end (processes included)."""
    import pandas as pd

    from drive_irl.evaluate.routes import predict_table
    from drive_irl.irl.routes import make_reward
    from drive_irl.mdp.roads import road_network
    from drive_irl.route_table import coerce_routes, write_routes

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        netf = tmp / "g.net.xml"
        subprocess.run([sumo_bin("netgenerate"), "--grid", "--grid.number", "16", "--grid.length", "100",
                        "-o", str(netf), "--no-turnarounds", "true"], check=True, capture_output=True)
        net = road_network(netf)
        rng = np.random.default_rng(0)
        o = rng.integers(0, net.n_states, n_trips)
        d = rng.integers(0, net.n_states, n_trips)
        trips = coerce_routes(pd.DataFrame({"id": [f"t{i}" for i in range(n_trips)], "depart": [f"{i * 0.1:.2f}" for i in range(n_trips)],
                                            "from": [net.edge_ids[k] for k in o], "to": [net.edge_ids[k] for k in d]}))
        write_routes(trips, tmp / "trips.xml")
        t = time.perf_counter()
        subprocess.run([sumo_bin("duarouter"), "-n", str(netf), "--route-files", str(tmp / "trips.xml"), "-o",
                        str(tmp / "dua.rou.xml"), "--no-step-log", "--ignore-errors", "--no-warnings"], check=True,
                       capture_output=True)
        s_dua = time.perf_counter() - t
        w = np.zeros(len(net.feature_names))
        w[net.feature_names.index("free_flow_time")] = 1.0
        make_reward(net, w, method="fastest", horizon=None, l2=0.0).save(tmp / "m.json")
        t = time.perf_counter()
        subprocess.run([sys.executable, "-m", "drive_irl", "routes", "predict", "--net", str(netf), "--model",
                        str(tmp / "m.json"), "--trips", str(tmp / "trips.xml"), "--out", str(tmp / "p.rou.xml"),
                        "--quiet"], check=True, capture_output=True, cwd=ROOT)
        s_cli = time.perf_counter() - t
        t = time.perf_counter()
        predict_table(net, net.turn_costs(w), trips)
        s_lib = time.perf_counter() - t
    return {"edges": net.n_states, "trips": n_trips, "duarouter_seconds": s_dua, "drive_irl_cli_seconds": s_cli,
            "drive_irl_predict_table_seconds": s_lib}


def scaling(sizes: list[int], nx_fit_max: int, nx_pred_max: int, *, quick: bool = False) -> dict:
    rows = []
    for n in sizes:
        n_pred = 200 if quick else {16: 2000, 50: 1000, 158: 200}.get(n, 20)
        cmd = [sys.executable, __file__, "--one-size", str(n), "--nx-fit-max", str(nx_fit_max), "--nx-pred-max",
               str(nx_pred_max), "--n-pred", str(n_pred)]
        print(f"  grid {n}x{n} ...", flush=True)
        p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if p.returncode != 0:
            rows.append({"grid_side": n, "error": p.stderr.strip().splitlines()[-1] if p.stderr else f"exit {p.returncode}"})
            continue
        rows.append(json.loads(p.stdout.strip().splitlines()[-1]))
    return {"sizes": rows, "duarouter": duarouter_throughput(500 if quick else 4283)}


def scaling_markdown(r: dict) -> str:
    out = ["| edges | turns | fit iteration [s] (RHIP H=10, 8 dest.) | same, full-graph backward [s] | MaxEnt iteration [s] | networkx fit iteration [s] | ratio nx/ours | routes/s | networkx routes/s | ratio ours/nx | peak RSS [MB] |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    f = lambda v, p=3: "" if v is None else (f"{v:.{p}f}" if isinstance(v, float) else str(v))
    for s in r["sizes"]:
        if "error" in s:
            out.append(f"| grid {s['grid_side']} | failed: {s['error']} |||||||||")
            continue
        out.append(f"| {s['edges']} | {s['turns']} | {f(s.get('fit_iteration_seconds_rhip10'))} | "
                   f"{f(s.get('fit_iteration_seconds_rhip10_full_graph'))} | {f(s.get('fit_iteration_seconds_maxent'))} | "
                   f"{f(s.get('networkx_fit_iteration_seconds_rhip10'))} | {f(s.get('fit_ratio_networkx_over_ours'), 1)} | "
                   f"{f(s.get('routes_per_second'), 1)} | {f(s.get('networkx_routes_per_second'), 1)} | "
                   f"{f(s.get('predict_ratio_ours_over_networkx'), 1)} | {f(s.get('max_rss_mb'), 0)} |")
    checks = [f"{s['edges']} edges: networkx gradient equals ours: {s['networkx_matches_ours']}"
              for s in r["sizes"] if "networkx_matches_ours" in s]
    checks += [f"{s['edges']} edges: networkx route has the same cost as ours in {100 * s['networkx_same_route_cost']:.0f}% of trips"
               for s in r["sizes"] if "networkx_same_route_cost" in s]
    out.append("\nCorrectness in the same run: " + "; ".join(checks) + ".")
    d = r["duarouter"]
    out.append(f"\nduarouter vs drive-irl on a {d['edges']}-edge netgenerate grid, {d['trips']} trips: duarouter "
               f"{d['duarouter_seconds']:.2f} s (process, end to end); `drive-irl routes predict` {d['drive_irl_cli_seconds']:.2f} s "
               f"(process, end to end, Python start-up and net reading included); the prediction itself "
               f"(`predict_table`) {d['drive_irl_predict_table_seconds']:.2f} s.")
    return "\n".join(out)


def quick(a: argparse.Namespace) -> None:
    """``--quick``: both parts on tiny settings; only bench/results/quick/routes.json is written."""
    sys.path.insert(0, str(ROOT / "bench"))
    from quick import cpu_seconds, fresh_cache, write_quick

    w0, c0 = time.perf_counter(), cpu_seconds()
    with fresh_cache():
        acc = accuracy(populations=("logit",))
        print(accuracy_markdown(acc))
        sc = scaling([16], a.nx_fit_max, a.nx_pred_max, quick=True)
        print(scaling_markdown(sc))
    m = {"wall_s": time.perf_counter() - w0, "cpu_s": cpu_seconds() - c0}
    lib = {}
    for name, row in acc["populations"]["logit"]["metrics"].items():
        for k in ("exact_match", "mean_iou", "gap_closed_iou"):
            if k in row:
                m[f"logit_{name}_{k}"], lib[f"logit_{name}_{k}"] = row[k], False
    for name, t in acc["populations"]["logit"]["fit"].items():
        m[f"logit_{name}_fit_s"] = t["seconds"]
    g = sc["sizes"][0]
    if "error" in g:
        raise SystemExit(f"scaling on the 16 x 16 grid failed: {g['error']}")
    m |= {"grid16_fit_iteration_s": g["fit_iteration_seconds_rhip10"], "grid16_routes_per_s": g["routes_per_second"],
          "grid16_fit_ratio_networkx_over_ours": g["fit_ratio_networkx_over_ours"],
          "grid16_predict_ratio_ours_over_networkx": g["predict_ratio_ours_over_networkx"],
          "grid16_networkx_matches_ours": float(g["networkx_matches_ours"]),
          "duarouter_s": sc["duarouter"]["duarouter_seconds"],
          "drive_irl_cli_s": sc["duarouter"]["drive_irl_cli_seconds"]}
    lib |= {k: False for k in ("grid16_routes_per_s", "grid16_fit_ratio_networkx_over_ours",
                               "grid16_predict_ratio_ours_over_networkx", "grid16_networkx_matches_ours")}
    write_quick("routes", m, lower_is_better=lib | {k: True for k in m if k not in lib},
                settings={"populations": ["logit"], "models": ["maxent"], "scaling": [16]})


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--part", choices=["all", "accuracy", "scaling"], default="all")
    ap.add_argument("--sizes", default="16,50,158,500", help="grid side lengths (default 16,50,158,500)")
    ap.add_argument("--nx-fit-max", type=int, default=20_000, help="largest network (edges) for the networkx fit")
    ap.add_argument("--nx-pred-max", type=int, default=200_000, help="largest network (edges) for networkx routing")
    ap.add_argument("--one-size", type=int, help=argparse.SUPPRESS)
    ap.add_argument("--n-pred", type=int, default=100, help=argparse.SUPPRESS)
    ap.add_argument("--quick", action="store_true",
                    help="logit population only, the 16 x 16 grid only, 500 duarouter trips; writes only "
                         "bench/results/quick/routes.json")
    a = ap.parse_args()
    if a.one_size:
        print(json.dumps(one_size(a.one_size, a.nx_fit_max, a.nx_pred_max, a.n_pred)))
        return
    if a.quick:
        quick(a)
        return
    RESULTS.mkdir(parents=True, exist_ok=True)
    env = {"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count(),
           "load_average_1_5_15": list(os.getloadavg()),
           "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())}
    if a.part in ("all", "accuracy"):
        print("accuracy ...", flush=True)
        r = dict(accuracy(), environment=env)
        (RESULTS / "routes_accuracy.json").write_text(json.dumps(r, indent=1))
        md = accuracy_markdown(r)
        (RESULTS / "routes_accuracy.md").write_text(md + "\n")
        print(md)
    if a.part in ("all", "scaling"):
        print("scaling ...", flush=True)
        r = dict(scaling([int(x) for x in a.sizes.split(",")], a.nx_fit_max, a.nx_pred_max), environment=env)
        (RESULTS / "routes_scaling.json").write_text(json.dumps(r, indent=1))
        md = scaling_markdown(r)
        (RESULTS / "routes_scaling.md").write_text(md + "\n")
        print(md)


if __name__ == "__main__":
    main()
