"""City-scale MaxEnt route fits: the recursive logit's linear system against soft value iteration, same run.

Run: ``python bench/bench_routes_scale.py [--quick] [--parts a,b,c,growth,models]``. Writes
``bench/results/routes_scale.{json,md}`` (``routes_scale_quick.*`` with ``--quick``).

Parts:

* (a) the shipped grid (``scenarios/routes/grid.net.xml``, 224 edges, ``train.rou.xml``): a full MaxEnt fit
  with ``solver="linear"`` (new) and ``solver="value-iteration"`` (the former fit), same start, same run;
* (b) a SUMO network built with ``netgenerate --rand`` (about 7,600 edges) and 3,000 routes from
  ``randomTrips.py`` + ``duarouter --weights.random-factor 2`` (about 2,500 destinations), generated once and
  cached under ``bench/.cache`` (not in git): the full linear fit end to end (network reading included), and
  one objective + gradient evaluation of the former fit (its full fit did not finish in 400 s);
* (c) Beijing (``../shared/data/real/beijing-taxi``, 70,310 links, read as tables), the matched paths of
  ``beijing_set60`` and ``beijing_sparse``: the full linear fit, one evaluation of the former fit;
* cvi: Beijing, one objective + gradient by the linear solver and by value iteration on the trips to a few
  destinations (``--vi-destinations``), agreement and time;
* growth: per-iteration cost (one factorisation + the solves of 64 destinations) on synthetic grids of 1k to
  1M links (:func:`drive_irl.mdp.roads.grid_network`), and on (b)'s network with 100 .. all destinations;
* iterative: grids of 250k .. 1M links (``--grids``), 8 destinations, the exact LU against the ILU-preconditioned
  iterative backend (``solver="linear-iterative"``), each size and backend in its own memory-limited process;
* solvers: (b)'s LU fill by SuperLU ordering, and one block solve by SuperLU / scipy levels / compiled kernels;
* models: held-out log-likelihood and accuracy of linear MaxEnt, MaxEnt + link size, RHIP horizons and the deep
  model on the shipped SUMO population (``train`` / ``test.rou.xml``) and on Beijing (alternate paths held out).

Peak memory: ``tracemalloc`` peak of the numpy arrays of each step (SuperLU's factor lives in C and is
reported separately as its non-zeros x 12 bytes) and the process's max RSS.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
RESULTS = ROOT / "bench" / "results"
CACHE = ROOT / "bench" / ".cache"
SCEN = ROOT / "scenarios" / "routes"
BEIJING = ROOT.parent / "shared" / "data" / "real" / "beijing-taxi"
if not BEIJING.exists():
    BEIJING = Path("/work/shared/data/real/beijing-taxi")


def sumo_tool(name: str, tool: bool = False) -> str:
    import sumo

    return str(Path(sumo.SUMO_HOME) / ("tools" if tool else "bin") / name)


def rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


CPU = {"last": 0.0}


def measured(fn):
    """``(wall seconds, numpy peak [MB], result)`` of ``fn()``; its CPU seconds go to ``CPU["last"]``.

    The CPU time of this (single-threaded) process is what the wall time would be on an otherwise idle
    machine; both are reported because the development machine was shared (load average in the results).
    """
    tracemalloc.start()
    t, c = time.perf_counter(), time.process_time()
    out = fn()
    s = time.perf_counter() - t
    CPU["last"] = time.process_time() - c
    peak = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    return s, peak, out


def fit_row(name, net, demos, solver, **kw):
    from drive_irl.irl.routes import fit_routes

    s, peak, fit = measured(lambda: fit_routes(net, demos, solver=solver, **kw))
    d = fit.diagnostics
    ws = d.get("warm_start") or {}
    return {"case": name, "solver": solver, "seconds": s, "cpu_seconds": CPU["last"], "iterations": d["iterations"], "evaluations": d["evaluations"],
            "seconds_per_evaluation": d["seconds_per_evaluation"], "final_loss": d["final_loss"],
            "final_objective": d["final_objective"], "warm_start": ws or None,
            "numpy_peak_mb": peak, "weights": fit.reward.weights.tolist()}


def compile_kernels():
    """Wall and CPU seconds of compiling (or loading from numba's cache) the solver's kernels, on a tiny grid."""
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp.roads import grid_network

    t, c = time.perf_counter(), time.process_time()
    net = grid_network(3, seed=0)
    fac = rl.factorize(net, net.turn_costs(np.ones(len(net.feature_names))))
    rl.batch_gradient_terms(fac, np.array([1, 2]), np.array([5, 6]), np.array([0, 1]))
    return {"seconds": time.perf_counter() - t, "cpu_seconds": time.process_time() - c, "numba": rl.HAVE_NUMBA}


def backend_eval_row(name, net, demos, costs, backend):
    """One objective + gradient with the linear solver and a given block-solve backend (``numba`` / ``levels``)."""
    from drive_irl.irl.routes import _batches
    from drive_irl.mdp import recursive_logit as rl

    def run():
        fac = rl.factorize(net, costs, backend=backend)
        parts = [rl.batch_gradient_terms(fac, *b) for b in _batches(demos, 256)]
        return sum(p[0] for p in parts), sum(p[1] for p in parts), fac.factor_nnz

    s, peak, (vsum, D, nnz) = measured(run)
    return {"case": name, "solver": f"linear ({backend})", "seconds_per_evaluation": s, "cpu_seconds": CPU["last"],
            "vsum": vsum, "visits": D, "numpy_peak_mb": peak, "factor_nnz": nnz}


def eval_row(name, net, demos, solver, costs, **kw):
    from drive_irl.irl.routes import route_objective

    s, peak, (loss, g, conv) = measured(lambda: route_objective(net, demos, costs, horizon=None, solver=solver, **kw))
    return {"case": name, "solver": solver, "seconds_per_evaluation": s, "cpu_seconds": CPU["last"], "loss": loss,
            "converged": conv,
            "numpy_peak_mb": peak, "grad": g}


# ------------------------------------------------------------------------------------------------ (b) network


def sumo_city(quick: bool) -> tuple[Path, Path]:
    """The netgenerate random network and its duarouter routes (generated once, cached)."""
    CACHE.mkdir(parents=True, exist_ok=True)
    net, trips, routes = CACHE / "rand.net.xml", CACHE / "rand.trips.xml", CACHE / "rand.rou.xml"
    if not net.exists():
        subprocess.run([sumo_tool("netgenerate"), "--rand", "--rand.iterations", "2500", "--seed", "1",
                        "-o", str(net)], check=True, capture_output=True)
    if not trips.exists():
        subprocess.run([sys.executable, sumo_tool("randomTrips.py", tool=True), "-n", str(net), "-b", "0", "-e",
                        "3000", "-p", "1", "--seed", "2", "--min-distance", "300", "-o", str(trips), "--validate"],
                       check=True, capture_output=True)
    if not routes.exists():
        subprocess.run([sumo_tool("duarouter"), "-n", str(net), "-r", str(trips), "--weights.random-factor", "2",
                        "--seed", "3", "--ignore-errors", "-o", str(routes), "--no-step-log"],
                       check=True, capture_output=True)
    return net, routes


SUMMARY: dict[str, str] = {}
FIT_ONLY = {"b": False}
SELECT = {"cases": ("grid", "beijing"), "models": ("maxent", "link_size", "rhip", "deep")}
COMPILE: dict = {"seconds": 0.0, "cpu_seconds": 0.0}


def rl_have_numba() -> bool:
    from drive_irl.mdp.recursive_logit import HAVE_NUMBA

    return HAVE_NUMBA


def beijing_data():
    import warnings

    from drive_irl.sources.beijing import read_beijing_network, read_beijing_paths, read_beijing_trajectories

    bn = read_beijing_network(BEIJING)
    tabs = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # announced point counts that differ by one (see sources.beijing)
        for s in ("set60", "sparse"):
            tr = read_beijing_trajectories(BEIJING / "manual_matched" / f"beijing_{s}.coor.txt")
            r, _ = read_beijing_paths(BEIJING / "manual_matched" / f"beijing_{s}.txt", bn, trajectories=tr)
            tabs.append(r)
    links = bn.links.copy()
    # user-level features from the tables: length on major / minor roads [m] (the README's recipe)
    links["length_major[m]"] = links["length"] * links["major"]
    links["length_minor[m]"] = links["length"] * links["minor"]
    return links, bn.turns(), bn.nodes, pd.concat(tabs, ignore_index=True)


BEIJING_FEATURES = ["travel_time", "length_major", "length_minor", "link_constant", "uturn"]


# ------------------------------------------------------------------------------------------------ parts


def part_a(quick):
    from drive_irl.irl.routes import prepare_demos
    from drive_irl.mdp.roads import road_network
    from drive_irl.route_table import read_routes

    net = road_network(SCEN / "grid.net.xml")
    demos = prepare_demos(net, read_routes(SCEN / "train.rou.xml"))
    rows = [fit_row("a: shipped grid", net, demos, "linear"),
            fit_row("a: shipped grid", net, demos, "value-iteration")]
    rows[0]["weights_max_abs_diff"] = float(np.max(np.abs(np.array(rows[0]["weights"]) - np.array(rows[1]["weights"]))))
    return {"network": {"edges": net.n_states, "turns": net.n_turns, "trips": len(demos),
                        "destinations": len(np.unique(demos.dest))}, "rows": rows}


def part_b(quick):
    from drive_irl.irl.routes import _initial_weights, prepare_demos
    from drive_irl.mdp.roads import road_network
    from drive_irl.route_table import read_routes

    t0 = time.perf_counter()
    netf, routesf = sumo_city(quick)
    gen = time.perf_counter() - t0
    t0, c0 = time.perf_counter(), time.process_time()
    net = road_network(netf)
    demos = prepare_demos(net, read_routes(routesf))
    load = time.perf_counter() - t0
    info = {"edges": net.n_states, "turns": net.n_turns, "trips": len(demos),
            "destinations": len(np.unique(demos.dest)), "generate_seconds_once": gen, "load_seconds": load,
            "load_cpu_seconds": time.process_time() - c0}
    rows = []
    r = fit_row("b: SUMO random city", net, demos, "linear", batch_size=256)
    print("b", {k: v for k, v in r.items() if k != "weights"}, flush=True)
    r["end_to_end_seconds"] = r["seconds"] + load + COMPILE["seconds"]
    r["end_to_end_cpu_seconds"] = r["cpu_seconds"] + info["load_cpu_seconds"] + COMPILE["cpu_seconds"]
    rows.append(r)
    SUMMARY["b"] = (f"(b) city fit end to end: {r['end_to_end_seconds']:.1f} s wall, {r['end_to_end_cpu_seconds']:.1f} s CPU "
                    f"(kernels {COMPILE['seconds']:.1f} s, network + routes {load:.1f} s, fit {r['seconds']:.1f} s wall / "
                    f"{r['cpu_seconds']:.1f} s CPU); {r['evaluations']} evaluations ({r['iterations']} iterations) "
                    f"+ warm start {(r['warm_start'] or {}).get('evaluations', 0)} on {(r['warm_start'] or {}).get('destinations', 0)} "
                    f"destinations; final loss {r['final_loss']:.6f}, objective {r['final_objective']:.9f}")
    print(SUMMARY["b"], flush=True)
    if FIT_ONLY["b"]:
        return {"network": info, "rows": rows, "compile": COMPILE}
    c = net.turn_costs(_initial_weights(net))
    full = [backend_eval_row("b: one evaluation, all trips", net, demos, c, b) for b in ("numba", "levels")
            if b == "levels" or rl_have_numba()]
    if len(full) == 2:
        full[0]["visits_max_abs_diff"] = float(np.abs(full[0]["visits"] - full[1]["visits"]).max())
        full[0]["vsum_abs_diff"] = abs(full[0]["vsum"] - full[1]["vsum"])
    for e in full:
        e.pop("visits")
        print("b", e, flush=True)
    # the former solver on a tenth of the trips, quick or not: its memory grows with the destinations (2.9 GB
    # for 277 of them), so all 2,470 would need ~25 GB
    from drive_irl.irl.routes import RouteDemos

    k = np.arange(0, len(demos), 10)
    sub = RouteDemos([demos.ids[i] for i in k], demos.origin[k], demos.dest[k],
                     np.zeros(net.n_turns), [demos.routes[i] for i in k])
    for i in k:
        rr = demos.routes[i]
        np.add.at(sub.turn_counts, net.turn_index(rr[:-1], rr[1:]), 1.0)
    lin = eval_row("b: one evaluation", net, sub, "linear", c, batch_size=256)
    vi = eval_row("b: one evaluation", net, sub, "value-iteration", c, batch_size=256)
    lin["grad_max_abs_diff"] = float(np.abs(lin["grad"] - vi["grad"]).max())
    lin["loss_abs_diff"] = abs(lin["loss"] - vi["loss"])
    info["evaluation_trips"] = len(sub)
    for e in (lin, vi):
        e.pop("grad")
    return {"network": info, "rows": rows, "evaluations": [lin, vi], "backend_evaluations": full,
            "compile": COMPILE}


def part_c(quick):
    from drive_irl.irl.routes import _initial_weights, prepare_demos
    from drive_irl.mdp.roads import road_network_from_tables

    t0, c0 = time.perf_counter(), time.process_time()
    links, turns, nodes, routes = beijing_data()
    net = road_network_from_tables(links, turns, nodes, features=BEIJING_FEATURES)
    demos = prepare_demos(net, routes)
    load, load_cpu = time.perf_counter() - t0, time.process_time() - c0
    info = {"edges": net.n_states, "turns": net.n_turns, "trips": len(demos),
            "destinations": len(np.unique(demos.dest)), "load_seconds": load}
    r = fit_row("c: Beijing (tables)", net, demos, "linear")
    r["end_to_end_seconds"] = r["seconds"] + load
    r["end_to_end_cpu_seconds"] = r["cpu_seconds"] + load_cpu
    from drive_irl.mdp import recursive_logit as rl

    c = net.turn_costs(_initial_weights(net))
    while True:  # the fit's own start: doubled until Beijing's short-link cycles have finite path sums
        try:
            rl.log_partition(net, c, np.unique(demos.dest)[:1])
            break
        except rl.PathSumDivergence:
            c = 2.0 * c
    print("c", {k: v for k, v in r.items() if k != "weights"}, flush=True)
    if FIT_ONLY["b"]:
        return {"network": info, "rows": [r]}
    lin = eval_row("c: one evaluation", net, demos, "linear", c)
    vi = eval_row("c: one evaluation", net, demos, "value-iteration", c)
    lin["grad_max_abs_diff"] = float(np.abs(lin["grad"] - vi["grad"]).max())
    lin["loss_abs_diff"] = abs(lin["loss"] - vi["loss"])
    for e in (lin, vi):
        e.pop("grad")
    return {"network": info, "rows": [r], "evaluations": [lin, vi]}


def part_cvi(quick):
    """Beijing, one objective + gradient by both MaxEnt solvers on the trips to a few destinations.

    The value iteration keeps each sweep's (S, M) values until it converges (its forward pass needs them), so
    its memory is about ``8 * S * M * sweeps`` bytes: a subsample of destinations (``--vi-destinations``, every
    k-th) keeps it to hundreds of MB. Tolerance 1e-10 on the soft values' sup change, so that the two solvers
    can agree to about 1e-8.
    """
    from drive_irl.irl.routes import _initial_weights, destination_subsample, prepare_demos
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp.roads import road_network_from_tables

    links, turns, nodes, routes = beijing_data()
    net = road_network_from_tables(links, turns, nodes, features=BEIJING_FEATURES)
    demos = prepare_demos(net, routes)
    sub = destination_subsample(net, demos, VI_DESTINATIONS["n"])
    c = net.turn_costs(_initial_weights(net))
    doublings = 0
    while True:  # the fit's own start: doubled until Beijing's short-link cycles have finite path sums
        try:
            rl.log_partition(net, c, np.unique(demos.dest)[:1])
            break
        except rl.PathSumDivergence:
            c, doublings = 2.0 * c, doublings + 1
    info = {"edges": net.n_states, "turns": net.n_turns, "trips": len(sub), "destinations": len(np.unique(sub.dest)),
            "start_doublings": doublings, "vi_tol": 1e-10}
    lin = eval_row("c: one evaluation", net, sub, "linear", c)
    vi = eval_row("c: one evaluation", net, sub, "value-iteration", c, tol=1e-10, max_iter=20_000)
    lin["grad_max_abs_diff"] = float(np.abs(lin["grad"] - vi["grad"]).max())
    lin["grad_max_abs"] = float(np.abs(lin["grad"]).max())
    lin["loss_abs_diff"] = abs(lin["loss"] - vi["loss"])
    for e in (lin, vi):
        e.pop("grad")
        e["rss_mb"] = rss_mb()
        print("cvi", e, flush=True)
    SUMMARY["cvi"] = (f"(c) Beijing, {info['trips']} trips to {info['destinations']} destinations, one objective + "
                      f"gradient: linear {lin['seconds_per_evaluation']:.2f} s ({lin['cpu_seconds']:.2f} CPU s), "
                      f"value iteration {vi['seconds_per_evaluation']:.2f} s ({vi['cpu_seconds']:.2f} CPU s); "
                      f"|loss diff| {lin['loss_abs_diff']:.1e}, max |grad diff| {lin['grad_max_abs_diff']:.1e}")
    print(SUMMARY["cvi"], flush=True)
    return {"network": info, "rows": [], "evaluations": [lin, vi]}


VI_DESTINATIONS = {"n": 8}


def part_growth(quick):
    from drive_irl.irl.routes import _initial_weights
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp.roads import grid_network, road_network

    out = {"links": [], "destinations": []}
    # grids of 1k .. 1M links; one evaluation each (a factorisation, then the forward and adjoint solves and the
    # expected visits of k destinations: 64, and 8 at 10^6 links where one dense column is 8 MB)
    sizes = [16, 50, 158] if quick else [16, 50, 158, 250, 500]
    rng = np.random.default_rng(0)
    from drive_irl.irl.routes import RouteDemos, route_objective

    for n in sizes:
        net = grid_network(n, seed=0)
        c = net.turn_costs(_initial_weights(net))
        if net.n_states >= 100_000:  # RHIP H=10 at the same size, 8 destinations: the choice where LU fill is too big
            k = 8
            o8, d8 = rng.choice(net.n_states, k), rng.choice(net.n_states, k, replace=False)
            dem = RouteDemos([str(i) for i in range(k)], o8, d8, np.zeros(net.n_turns), [])
            sr, pr, _ = measured(lambda: route_objective(net, dem, c, horizon=10, batch_size=k))
            out.setdefault("rhip", []).append({"links": net.n_states, "destinations": k, "seconds": sr,
                                               "cpu_seconds": CPU["last"], "numpy_peak_mb": pr, "rss_mb": rss_mb()})
            print("growth rhip", out["rhip"][-1], flush=True)
        if net.n_states > 300_000:
            # the LU fill of COLAMD on grids grows ~n^1.3 (measured: 12.2M non-zeros at 99k links, 39.9M at 249k):
            # extrapolated ~240M at 1M links, ~3 GB for SuperLU's factor plus as much again for the kernels' CSR
            # copies -- more than the shared development machine's free memory
            out["links"].append({"grid": n, "links": net.n_states, "turns": net.n_turns, "skipped":
                                 "linear solver not run: the LU factor would not fit in memory (see RHIP row)"})
            continue
        sf, pf, fac = measured(lambda: rl.factorize(net, c))
        cf = CPU["last"]
        k = 64 if net.n_states < 500_000 else 8
        dests = rng.choice(net.n_states, k, replace=False)
        origins = rng.choice(net.n_states, k)
        ss, ps, _ = measured(lambda: rl.batch_gradient_terms(fac, dests, origins, np.arange(k)))
        out["links"].append({"grid": n, "links": net.n_states, "turns": net.n_turns, "factor_seconds": sf,
                             "factor_cpu_seconds": cf, "destinations": k,
                             "factor_nnz": fac.factor_nnz, "factor_mb": fac.factor_nnz * 12 / 2**20,
                             "solve_seconds": ss, "solve_cpu_seconds": CPU["last"],
                             "solve_seconds_per_destination": ss / k,
                             "numpy_peak_mb": max(pf, ps), "rss_mb": rss_mb()})
        print("growth", out["links"][-1], flush=True)
        del fac, net
    netf, _ = sumo_city(quick)
    net = road_network(netf)
    c = net.turn_costs(_initial_weights(net))
    fac = rl.factorize(net, c)
    for M in ([100, 400, 1000] if quick else [100, 300, 1000, 2500]):
        dests = rng.choice(net.n_states, M, replace=False)
        s, p, _ = measured(lambda: [rl.batch_gradient_terms(fac, dests[b:b + 256], dests[b:b + 256] * 0 + 1,
                                                            np.arange(len(dests[b:b + 256])))
                                    for b in range(0, M, 256)])
        out["destinations"].append({"links": net.n_states, "destinations": M, "seconds": s,
                                    "cpu_seconds": CPU["last"], "numpy_peak_mb": p})
        print("dests", out["destinations"][-1], flush=True)
    return out


def growth_child(n: int, backend: str, k: int, out: Path) -> None:
    """One grid size, one backend (run in its own process, see :func:`part_iterative`): factorise, then one
    objective + gradient for k destinations; every stage is written to ``out`` as it finishes, so a stage that
    runs out of memory leaves the ones before it (and the error, when Python gets to see it)."""
    import scipy.sparse as sp
    from scipy.sparse.linalg import splu

    from drive_irl.irl.routes import _initial_weights
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp.roads import grid_network

    rec: dict = {"grid": n, "backend": backend, "destinations": k}

    def dump(**kw):
        rec.update(kw, rss_mb=rss_mb())
        out.write_text(json.dumps(rec, default=float))

    t, c0 = time.perf_counter(), time.process_time()
    net = grid_network(n, seed=0)
    c = net.turn_costs(_initial_weights(net))
    rng = np.random.default_rng(0)
    dests, origins = rng.choice(net.n_states, k, replace=False), rng.choice(net.n_states, k)
    dump(links=net.n_states, turns=net.n_turns, build_seconds=time.perf_counter() - t)
    try:
        if backend == "lu":
            # SuperLU's own factor first (its non-zeros and memory), then the kernels' CSR copies of it
            S = net.n_states
            A = (sp.identity(S, format="csr") - sp.csr_matrix((np.exp(-c), net.turn_to, net.out_ptr),
                                                               shape=(S, S))).tocsc()
            t, c0 = time.perf_counter(), time.process_time()
            lu = splu(A, diag_pivot_thresh=0.0)
            dump(stage="superlu factor", factor_seconds=time.perf_counter() - t,
                 factor_cpu_seconds=time.process_time() - c0, factor_nnz=int(lu.L.nnz + lu.U.nnz))
            del lu
        t, c0 = time.perf_counter(), time.process_time()
        fac = rl.factorize(net, c, backend="iterative" if backend == "iterative" else "auto")
        dump(stage="factor (all)", factorize_seconds=time.perf_counter() - t,
             factorize_cpu_seconds=time.process_time() - c0, factor_nnz=fac.factor_nnz)
        t, c0 = time.perf_counter(), time.process_time()
        vsum, D = rl.batch_gradient_terms(fac, dests, origins, np.arange(k))
        np.save(out.with_suffix(".visits.npy"), D)
        dump(stage="done", solve_seconds=time.perf_counter() - t, solve_cpu_seconds=time.process_time() - c0,
             vsum=vsum, sweeps=getattr(fac.lu, "sweeps", None))
    except MemoryError as exc:
        dump(error=f"MemoryError ({exc})")


def part_iterative(quick):
    """Growth to 10^6 links, exact LU against the ILU-preconditioned iterative backend: one evaluation (factor +
    forward and adjoint solves + expected visits) for 8 destinations on grids of 10^5 .. 10^6 links, each in its
    own process (max RSS per size) with an address-space limit (``--mem-limit-gb``); agreement where both run."""
    sizes = GRIDS["sizes"] or ([50, 158] if quick else [250, 354, 500])
    rows = {n: {"grid": n} for n in sizes}
    # every iterative run first, then the LUs smallest first: the 10^6-link LU (the slowest, and the one that may
    # run out of memory) last
    runs = [(n, "iterative") for n in sizes] + [(n, "lu") for n in sorted(sizes)]
    for n, backend in runs:
        row = rows[n]
        f = CACHE / f"growth_{n}_{backend}.json"
        if GRIDS["reuse"] and f.exists() and json.loads(f.read_text()).get("stage") == "done":
            row[backend] = json.loads(f.read_text())  # a finished size of an earlier run of this part
            print("iterative (reused)", row[backend], flush=True)
            continue
        f.unlink(missing_ok=True)
        lim = int(MEM_LIMIT["gb"] * 2**30)

        def limit(lim=lim):
            resource.setrlimit(resource.RLIMIT_AS, (lim, lim))

        t = time.perf_counter()
        p = subprocess.run([sys.executable, __file__, "--growth-child", f"{n},{backend},8,{f}"],
                           preexec_fn=limit, capture_output=True, text=True, check=False)
        r = json.loads(f.read_text()) if f.exists() else {}
        r["wall_seconds"] = time.perf_counter() - t
        if p.returncode != 0:
            r["error"] = r.get("error") or f"exit {p.returncode}: {p.stderr.strip().splitlines()[-1:] or ''}"
        row[backend] = r
        print("iterative", r, flush=True)
    for n, row in rows.items():
        a, b = row.get("iterative", {}), row.get("lu", {})
        if a.get("stage") == "done" and b.get("stage") == "done":
            Da = np.load((CACHE / f"growth_{n}_iterative.json").with_suffix(".visits.npy"))
            Db = np.load((CACHE / f"growth_{n}_lu.json").with_suffix(".visits.npy"))
            row["vsum_abs_diff"] = abs(a["vsum"] - b["vsum"])
            row["visits_max_abs_diff"] = float(np.abs(Da - Db).max())
    return {"mem_limit_gb": MEM_LIMIT["gb"], "rows": [rows[n] for n in sorted(rows)]}


MEM_LIMIT = {"gb": 12.0}
GRIDS: dict = {"sizes": None, "reuse": False}


def part_solvers(quick):
    """(b)'s network at the start weights: LU fill by SuperLU ordering, and one 256-column block solve (forward,
    unit columns e_d) by SuperLU's own solve, the scipy level-scheduled solves and the compiled kernels."""
    import scipy.sparse as sp
    from scipy.sparse.linalg import splu

    from drive_irl.irl.routes import _initial_weights
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp import triangular
    from drive_irl.mdp.roads import road_network

    netf, _ = sumo_city(quick)
    net = road_network(netf)
    c = net.turn_costs(_initial_weights(net))
    S = net.n_states
    A = (sp.identity(S, format="csr") - sp.csr_matrix((np.exp(-c), net.turn_to, net.out_ptr), shape=(S, S))).tocsc()
    out = {"a_nnz": int(A.nnz), "orderings": [], "block_solve": []}
    for spec in ("COLAMD", "MMD_ATA", "MMD_AT_PLUS_A", "NATURAL"):
        s_, _, lu = measured(lambda spec=spec: splu(A, diag_pivot_thresh=0.0, permc_spec=spec))
        out["orderings"].append({"permc_spec": spec, "lu_nnz": int(lu.L.nnz + lu.U.nnz), "seconds": s_,
                                 "cpu_seconds": CPU["last"]})
        print("solvers", out["orderings"][-1], flush=True)
    rng = np.random.default_rng(0)
    d = rng.choice(S, 256, replace=False)
    fac_n, fac_l = rl.factorize(net, c, backend="numba" if rl.HAVE_NUMBA else "levels"), rl.factorize(net, c, backend="levels")
    d = d[np.argsort(fac_n.lu.perm_r[d], kind="stable")]  # the order batch_gradient_terms uses
    E = np.zeros((S, 256))
    E[d, np.arange(256)] = 1.0
    lu = splu(A, diag_pivot_thresh=0.0)
    cases = [("SuperLU.solve", lambda: lu.solve(E)), ("levels (scipy)", lambda: fac_l.lu.solve(E))]
    if rl.HAVE_NUMBA:
        fac_n.lu.solve(E)  # compiled already; the first call loads the kernels

        def one_thread():
            k = triangular.THREADS
            triangular.threads(1)
            try:
                return fac_n.lu.solve(E)
            finally:
                triangular.threads(k)

        cases += [("numba, 1 thread", one_thread), (f"numba, {triangular.THREADS} threads", lambda: fac_n.lu.solve(E))]
    ref = fac_l.lu.solve(E)
    for name, fn in cases:
        best = None
        for _ in range(3):  # best of 3: the machine is shared
            s_, _, X = measured(fn)
            row = {"method": name, "seconds": s_, "cpu_seconds": CPU["last"], "max_abs_diff": float(np.abs(X - ref).max())}
            best = row if best is None or row["seconds"] < best["seconds"] else best
        out["block_solve"].append(best)
        print("solvers", best, flush=True)
    return out


def part_models(quick):
    """Held-out log-likelihood and accuracy: linear MaxEnt vs link size, RHIP horizons, deep; same run."""
    from drive_irl.evaluate.routes import evaluate_routes
    from drive_irl.irl.routes import fit_routes, fit_routes_deep, prepare_demos
    from drive_irl.mdp.roads import road_network, road_network_from_tables
    from drive_irl.route_table import read_routes

    cases = []
    if "grid" in SELECT["cases"]:
        net = road_network(SCEN / "grid.net.xml")
        cases.append(("shipped SUMO population (grid, train/test)", net,
                      prepare_demos(net, read_routes(SCEN / "train.rou.xml")),
                      prepare_demos(net, read_routes(SCEN / "test.rou.xml"))))
    if "beijing" in SELECT["cases"]:
        links, turns, nodes, routes = beijing_data()
        bnet = road_network_from_tables(links, turns, nodes, features=BEIJING_FEATURES)
        tr, te = routes.iloc[0::2], routes.iloc[1::2]
        cases.append(("Beijing matched paths (even rows train, odd rows test)", bnet, prepare_demos(bnet, tr),
                      prepare_demos(bnet, te)))
    out = []
    for name, n, train, test in cases:
        big = n.n_states > 10_000
        models = [("MaxEnt (linear)", lambda: fit_routes(n, train, max_iter=30).reward)]
        models.append(("MaxEnt + link size", lambda: fit_routes(n, train, max_iter=30 if not big else 10,
                                                                link_size=True).reward))
        for H in ([3, 10] if quick or big else [3, 10, 30]):
            models.append((f"RHIP H={H}", lambda H=H: fit_routes(n, train, horizon=H, max_iter=30).reward))
        ep = 20 if quick or big else 60
        models.append(("deep MaxEnt (MLP)", lambda: fit_routes_deep(n, train, epochs=ep)))
        models.append(("deep MaxEnt (MLP, linear start)", lambda: fit_routes_deep(n, train, epochs=ep, init="linear")))
        keys = {"MaxEnt (linear)": "maxent", "MaxEnt + link size": "link_size"}
        models = [m for m in models if keys.get(m[0], "deep" if m[0].startswith("deep") else "rhip") in SELECT["models"]]
        rows = []
        base = None
        for label, make in models:
            t, c = time.perf_counter(), time.process_time()
            try:
                rew = make()
            except Exception as exc:  # report, don't hide: a model that cannot fit gets its error in the table
                rows.append({"model": label, "error": f"{type(exc).__name__}: {exc}"})
                continue
            fit_s = time.perf_counter() - t
            if label.startswith("deep"):
                d = rew[0].extra["diagnostics"]
                rows.append({"model": label, "fit_seconds": fit_s, "fit_cpu_seconds": time.process_time() - c,
                             "train_loss": d["final_loss"], "backoffs": d["backoffs"], "final_lr": d["final_lr"],
                             "start_loss": float(rew[1]["loss"].iloc[0]), **_deep_metrics(n, *rew, test)})
                print(name, rows[-1], flush=True)
                continue
            res = evaluate_routes(n, test.routes, model=rew)
            rows.append({"model": label, "fit_seconds": fit_s, "fit_cpu_seconds": time.process_time() - c,
                         "train_loss": (rew.extra.get("diagnostics") or {}).get("final_loss"), **res["model"]})
            base = res["baseline_fastest"]
            print(name, rows[-1], flush=True)
        if base is not None:
            rows.append({"model": "fastest path", **base})
        out.append({"case": name, "train": len(train), "test": len(test), "rows": rows})
    return out


def _deep_metrics(net, reward, curve, model, test):
    """Held-out metrics of the deep model, its costs computed by the torch MLP it returned (not the linear
    summary in ``reward.weights``)."""
    import torch

    from drive_irl.evaluate.routes import most_likely_routes, route_log_likelihood, route_metrics
    from drive_irl.mdp.roads import COST_FLOOR

    info = reward.network
    with torch.no_grad():
        X = torch.as_tensor(net.features / np.asarray(info["feature_scale"]), dtype=torch.float32)
        c = model(X).squeeze(1).double().numpy() * float(info["cost_scale"])
    c = np.maximum(c, COST_FLOOR)
    ll = route_log_likelihood(net, c, test.routes)
    m = route_metrics(net, test.routes, most_likely_routes(net, c, test.origin, test.dest))
    m["mean_log_likelihood"] = float(np.mean(ll))
    m["log_likelihood_per_decision"] = float(ll.sum() / sum(len(r) - 1 for r in test.routes))
    return m


def write(res, quick):
    RESULTS.mkdir(parents=True, exist_ok=True)
    stem = ("routes_scale_quick" if quick else "routes_scale") + res.get("suffix", "")
    (RESULTS / f"{stem}.json").write_text(json.dumps(res, indent=2, default=float))
    lines = [f"# Route fits at city scale ({'--quick' if quick else 'full'})", "",
             (f"Machine: {platform.processor() or platform.machine()}, {res['cpus']} CPUs visible; "
             f"command: `python bench/bench_routes_scale.py{' --quick' if quick else ''}`"), ""]
    for key in ("a", "b", "c"):
        if key not in res:
            continue
        p = res[key]
        lines += [f"## ({key}) {p['rows'][0]['case']}", "", f"network: {p['network']}", "",
                  "| solver | fit s (CPU s) | end-to-end s (CPU s) | iterations | evaluations | s / evaluation | final loss | numpy peak MB |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in p["rows"]:
            lines.append(f"| {r['solver']} | {r['seconds']:.1f} ({r['cpu_seconds']:.1f}) | "
                         f"{r.get('end_to_end_seconds', float('nan')):.1f} ({r.get('end_to_end_cpu_seconds', float('nan')):.1f}) | "
                         f"{r['iterations']} | {r['evaluations']} | {r['seconds_per_evaluation']:.2f} | "
                         f"{r['final_loss']:.6f} | {r['numpy_peak_mb']:.0f} |")
        if "weights_max_abs_diff" in p["rows"][0]:
            lines.append(f"\nmax |w_linear - w_value_iteration| = {p['rows'][0]['weights_max_abs_diff']:.2e}")
        for e in p.get("backend_evaluations", []):
            if e is p.get("backend_evaluations")[0]:
                lines += ["", (f"One objective + gradient at the start weights, all {p['network']['trips']} trips, "
                               "linear solver, by block-solve backend:"), "",
                          "| backend | s (CPU s) | sum of V(o; d) | factor nnz (L+U) | numpy peak MB |", "|---|---|---|---|---|"]
            lines.append(f"| {e['solver']} | {e['seconds_per_evaluation']:.2f} ({e['cpu_seconds']:.2f}) | {e['vsum']:.8f} | "
                         f"{e['factor_nnz']} | {e['numpy_peak_mb']:.0f} |")
        if p.get("backend_evaluations") and "visits_max_abs_diff" in p["backend_evaluations"][0]:
            e = p["backend_evaluations"][0]
            lines.append(f"\nbackends agree: |sum V difference| = {e['vsum_abs_diff']:.1e}, "
                         f"max |expected visits difference| = {e['visits_max_abs_diff']:.1e}")
        if p.get("compile"):
            lines.append(f"\nkernel compile / cache load: {p['compile']['seconds']:.1f} s wall, "
                         f"{p['compile']['cpu_seconds']:.1f} s CPU (numba: {p['compile'].get('numba')})")
        if p["rows"] and p["rows"][0].get("warm_start"):
            w = p["rows"][0]["warm_start"]
            lines.append(f"\nwarm start: {w['trips']} trips to {w['destinations']} destinations, {w['iterations']} "
                         f"iterations / {w['evaluations']} evaluations, {w['seconds']:.1f} s (included in the fit)")
        if "evaluations" in p:
            lines += ["", f"One objective + gradient at the start weights ({p['network'].get('evaluation_trips', p['network']['trips'])} trips):", "",
                      "| solver | s (CPU s) | loss | numpy peak MB |", "|---|---|---|---|"]
            for e in p["evaluations"]:
                lines.append(f"| {e['solver']} | {e['seconds_per_evaluation']:.2f} ({e['cpu_seconds']:.2f}) | "
                             f"{e['loss']:.10f} | {e['numpy_peak_mb']:.0f} |")
            e = p["evaluations"][0]
            lines.append(f"\nsame point: |loss difference| = {e['loss_abs_diff']:.1e}, "
                         f"max |gradient difference| = {e['grad_max_abs_diff']:.1e}")
        lines.append("")
    if "cvi" in res:
        p = res["cvi"]
        n = p["network"]
        lines += [(f"## (c) Beijing, both MaxEnt solvers: one objective + gradient, {n['trips']} trips to "
                   f"{n['destinations']} destinations"), "",
                  f"network: {n}", "", "| solver | s (CPU s) | loss | numpy peak MB | max RSS MB |", "|---|---|---|---|---|"]
        for e in p["evaluations"]:
            lines.append(f"| {e['solver']} | {e['seconds_per_evaluation']:.2f} ({e['cpu_seconds']:.2f}) | "
                         f"{e['loss']:.10f} | {e['numpy_peak_mb']:.0f} | {e['rss_mb']:.0f} |")
        e = p["evaluations"][0]
        lines += [(f"\nsame point: |loss difference| = {e['loss_abs_diff']:.1e}, max |gradient difference| = "
                   f"{e['grad_max_abs_diff']:.1e} (max |gradient| {e['grad_max_abs']:.2e})"), ""]
    if "growth" in res:
        g = res["growth"]
        lines += ["## Growth with links (synthetic grids): one evaluation = one factorisation + solves and visits for k destinations", "",
                  "| links | turns | factor s (CPU s) | factor nnz (L+U) | factor MB | k | solve s (CPU s) | solve s per destination | numpy peak MB | max RSS MB |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in g["links"]:
            if "skipped" in r:
                lines.append(f"| {r['links']} | {r['turns']} | {r['skipped']} | | | | | | | |")
                continue
            lines.append(f"| {r['links']} | {r['turns']} | {r['factor_seconds']:.2f} ({r.get('factor_cpu_seconds', float('nan')):.2f}) | "
                         f"{r['factor_nnz']} | {r['factor_mb']:.0f} | {r.get('destinations', 64)} | "
                         f"{r.get('solve_seconds', r.get('solve_64_destinations_seconds', float('nan'))):.2f} "
                         f"({r.get('solve_cpu_seconds', float('nan')):.2f}) | {r.get('solve_seconds_per_destination', float('nan')):.4f} | "
                         f"{r['numpy_peak_mb']:.0f} | {r['rss_mb']:.0f} |")
        if g.get("rhip"):
            lines += ["", "RHIP H=10, one objective + gradient for 8 destinations (Dijkstra + local soft backups):", "",
                      "| links | s (CPU s) | numpy peak MB | max RSS MB |", "|---|---|---|---|"]
            for r in g["rhip"]:
                lines.append(f"| {r['links']} | {r['seconds']:.2f} ({r['cpu_seconds']:.2f}) | {r['numpy_peak_mb']:.0f} | {r['rss_mb']:.0f} |")
        lines += ["", "## Growth with destinations ((b)'s network, one factor, batches of 256)", "",
                  "| destinations | solve + visits s (CPU s) | numpy peak MB |", "|---|---|---|"]
        for r in g["destinations"]:
            lines.append(f"| {r['destinations']} | {r['seconds']:.2f} ({r.get('cpu_seconds', float('nan')):.2f}) | {r['numpy_peak_mb']:.0f} |")
        lines.append("")
    if "iterative" in res:
        it = res["iterative"]
        lines += [(f"## Growth to 10^6 links: exact LU against the ILU-preconditioned iterative backend (8 destinations; "
                   f"each size in its own process, address space limited to {it['mem_limit_gb']:g} GiB)"), "",
                  "| links | backend | factor nnz | factor s (CPU s) | solve + visits s (CPU s) | sweeps (fwd, adj) | max RSS MB | agreement |",
                  "|---|---|---|---|---|---|---|---|"]
        for row in it["rows"]:
            for b in ("lu", "iterative"):
                r = row.get(b, {})
                agree = (f"sum V {row['vsum_abs_diff']:.1e}, visits {row['visits_max_abs_diff']:.1e}"
                         if b == "iterative" and "vsum_abs_diff" in row else "")
                fs = (f"{r['factorize_seconds']:.1f} ({r['factorize_cpu_seconds']:.1f})" if "factorize_seconds" in r else
                      f"SuperLU only: {r['factor_seconds']:.1f} ({r['factor_cpu_seconds']:.1f})" if "factor_seconds" in r else "-")
                ss = f"{r['solve_seconds']:.1f} ({r['solve_cpu_seconds']:.1f})" if "solve_seconds" in r else "-"
                if "error" in r:
                    ss = f"stopped at '{r.get('stage', 'start')}': {r['error'][:90]}"
                lines.append(f"| {r.get('links', '?')} | {'LU (SuperLU + kernels)' if b == 'lu' else 'iterative (ILU)'} | "
                             f"{r.get('factor_nnz', '-')} | {fs} | {ss} | {r.get('sweeps') or '-'} | {r.get('rss_mb', float('nan')):.0f} | {agree} |")
        lines.append("")
    if "solvers" in res:
        v = res["solvers"]
        lines += [f"## Solvers on (b)'s network (A = I - M: {v['a_nnz']} non-zeros)", "",
                  "| SuperLU ordering | nnz(L+U) | factorise s (CPU s) |", "|---|---|---|"]
        for r in v["orderings"]:
            lines.append(f"| {r['permc_spec']} | {r['lu_nnz']} | {r['seconds']:.2f} ({r['cpu_seconds']:.2f}) |")
        lines += ["", "One block solve A X = E, 256 unit columns (best of 3):", "",
                  "| method | s (CPU s) | max abs difference to levels |", "|---|---|---|"]
        for r in v["block_solve"]:
            lines.append(f"| {r['method']} | {r['seconds']:.3f} ({r['cpu_seconds']:.3f}) | {r['max_abs_diff']:.1e} |")
        lines.append("")
    if "models" in res:
        for case in res["models"]:
            lines += [f"## Models: {case['case']} ({case['train']} train, {case['test']} test routes)", "",
                      "| model | LL / route | LL / decision | exact | IoU | distance matched | train loss | fit s (CPU s) | deep: back-offs, final lr |",
                      "|---|---|---|---|---|---|---|---|---|"]
            for r in case["rows"]:
                if "error" in r:
                    lines.append(f"| {r['model']} | error: {r['error'][:80]} | | | | | | | |")
                    continue
                if "exact_match" not in r:
                    continue
                ll = r.get("mean_log_likelihood")
                lt = r.get("log_likelihood_per_decision")
                lls = f"{ll:.3f} | {lt:.4f}" if ll is not None else "- | -"
                tl = r.get("train_loss")
                bo = f"{r['backoffs']}, {r['final_lr']:.3g}" if "backoffs" in r else ""
                lines.append(f"| {r['model']} | {lls} | {r['exact_match']:.3f} | {r['mean_iou']:.3f} | "
                             f"{r['distance_matched']:.3f} | {'-' if tl is None else f'{tl:.3f}'} | "
                             f"{r.get('fit_seconds', float('nan')):.1f} ({r.get('fit_cpu_seconds', float('nan')):.1f}) | {bo} |")
            lines.append("")
    (RESULTS / f"{stem}.md").write_text("\n".join(lines))
    print("\n".join(lines))


def smoke() -> None:
    """``--smoke`` (``make bench-quick``): (a)'s linear fit on the shipped grid, one evaluation by either solver,
    and the growth part's evaluation
    (factorisation + 64 destinations' solves) on the 16 x 16 and 50 x 50 grids; only the quick JSON is written."""
    sys.path.insert(0, str(ROOT / "bench"))
    from quick import write_quick

    from drive_irl.irl.routes import _initial_weights
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp.roads import grid_network

    from drive_irl.irl.routes import prepare_demos
    from drive_irl.mdp.roads import road_network
    from drive_irl.route_table import read_routes

    # (a)'s linear fit, and one evaluation by each solver at the start weights (the former solver's whole fit
    # takes 10x the linear one's: 44 CPU s)
    net = road_network(SCEN / "grid.net.xml")
    demos = prepare_demos(net, read_routes(SCEN / "train.rou.xml"))
    r = fit_row("a: shipped grid", net, demos, "linear")
    m = {"a.linear_fit.cpu_s": r["cpu_seconds"], "a.linear_fit.cpu_ms_per_evaluation":
         1e3 * r["cpu_seconds"] / r["evaluations"]}
    c = net.turn_costs(_initial_weights(net))
    for solver in ("linear", "value-iteration"):
        e = eval_row("a: one evaluation", net, demos, solver, c)
        m[f"a.{solver}.evaluation_cpu_ms"] = 1e3 * e["cpu_seconds"]
    rng = np.random.default_rng(0)
    for n in (16, 50):
        net = grid_network(n, seed=0)
        c = net.turn_costs(_initial_weights(net))
        _, _, fac = measured(lambda: rl.factorize(net, c))
        m[f"growth.grid{n}.factor_cpu_ms"] = 1e3 * CPU["last"]
        dests, origins = rng.choice(net.n_states, 64, replace=False), rng.choice(net.n_states, 64)
        measured(lambda: rl.batch_gradient_terms(fac, dests, origins, np.arange(64)))
        m[f"growth.grid{n}.solve_cpu_ms_per_destination"] = 1e3 * CPU["last"] / 64
    print(json.dumps(m, indent=1))
    write_quick("routes_scale", m, settings={"parts": ["a: linear fit, 1 evaluation each", "growth 16, 50"], "destinations": 64})


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller growth sizes; the former fit on a tenth of (b)")
    ap.add_argument("--smoke", action="store_true",
                    help="make bench-quick's run: (a) and the growth evaluation on 2 small grids (a few CPU s); "
                         "writes only bench/results/quick/routes_scale.json")
    ap.add_argument("--parts", default="a,b,c,cvi,growth,iterative,models,solvers",
                    help="comma-separated: a, b, c, cvi, growth, iterative, models, solvers")
    ap.add_argument("--suffix", default="", help="results file suffix (parts run in separate processes)")
    ap.add_argument("--fit-only", action="store_true",
                    help="(b), (c): the fit only, without the one-evaluation comparisons with the former solver "
                         "(on Beijing one value-iteration evaluation ran > 10 min on the shared machine)")
    ap.add_argument("--cases", default="grid,beijing", help="models part: comma-separated cases (grid, beijing)")
    ap.add_argument("--models", default="maxent,link_size,rhip,deep",
                    help="models part: comma-separated models (maxent, link_size, rhip, deep)")
    ap.add_argument("--vi-destinations", type=int, default=8,
                    help="cvi part: about this many Beijing destinations (every k-th) for the value-iteration "
                         "comparison (default 8)")
    ap.add_argument("--mem-limit-gb", type=float, default=12.0,
                    help="iterative part: address-space limit of each size's process [GiB] (default 12)")
    ap.add_argument("--grids", help="iterative part: comma-separated grid sides n (n x n junctions, ~4 n^2 links; "
                                    "default 250,354,500; --quick 50,158)")
    ap.add_argument("--reuse", action="store_true",
                    help="iterative part: reuse a size/backend that an earlier run finished (bench/.cache)")
    ap.add_argument("--growth-child", help=argparse.SUPPRESS)  # internal: one size of the iterative part
    args = ap.parse_args()
    if args.growth_child:
        n, backend, k, out = args.growth_child.split(",")
        growth_child(int(n), backend, int(k), Path(out))
        return
    MEM_LIMIT["gb"] = args.mem_limit_gb
    GRIDS.update(sizes=[int(x) for x in args.grids.split(",")] if args.grids else None, reuse=args.reuse)
    VI_DESTINATIONS["n"] = args.vi_destinations
    FIT_ONLY["b"] = args.fit_only
    SELECT["cases"] = tuple(x.strip() for x in args.cases.split(","))
    SELECT["models"] = tuple(x.strip() for x in args.models.split(","))
    COMPILE.update(compile_kernels())  # numba compiles once per machine (cached after); reported in (b)'s total
    if args.smoke:
        return smoke()

    res = {"cpus": os.cpu_count(), "quick": args.quick, "suffix": args.suffix}
    prev = RESULTS / (("routes_scale_quick" if args.quick else "routes_scale") + args.suffix + ".json")
    if prev.exists():  # parts run separately accumulate in one results file
        res = {**json.loads(prev.read_text()), **res}
    for part in args.parts.split(","):
        fn = {"a": part_a, "b": part_b, "c": part_c, "cvi": part_cvi, "growth": part_growth,
              "iterative": part_iterative, "models": part_models,
              "solvers": part_solvers}[part.strip()]
        res[part.strip()] = fn(args.quick)
        write(res, args.quick)
    for line in SUMMARY.values():  # the one line the lead re-measures
        print(line)


if __name__ == "__main__":
    main()
