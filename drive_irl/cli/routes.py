"""``drive-irl routes fit | predict | evaluate``: batch route-choice IRL on SUMO networks.

Thin: parses arguments, calls :mod:`drive_irl.irl.routes` and :mod:`drive_irl.evaluate.routes`, shows tqdm
progress bars and writes files. ``predict`` writes its output in chunks (``OUT.parts/chunk-NNNNN.csv``, each
renamed into place atomically, errors first, routes last as the completion mark); ``--resume`` skips finished
chunks of the same job (checked against ``manifest.json``); the final file and the errors file
(``<OUT>.errors.csv``) are written atomically at the end. ``--backend dask`` runs chunks (predict) or destination
batches (fit) on a dask.distributed cluster -- ``--scheduler ADDR`` or a LocalCluster -- and imports Dask only then.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import shutil
import sys
from pathlib import Path
from typing import Any

from drive_irl.cli.netargs import add_network_options, check_network_options, load_network
from drive_irl.parallel import close_client, dask_client

__all__ = ["dask_client", "register"]


def _horizon(s: str) -> int | None:
    if s.lower() in ("inf", "none", "maxent"):
        return None
    try:
        h = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"horizon must be an integer >= 1 or 'inf', got {s!r}") from None
    if h < 1:
        raise argparse.ArgumentTypeError("horizon must be >= 1 (H = 0, max-margin planning without a margin, "
                                         "is minimised by zero costs) or 'inf'")
    return h


def _add_backend(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", choices=["local", "dask"], default="local",
                   help="where to compute (default local; dask needs the drive_irl[dask] extra)")
    p.add_argument("--scheduler", metavar="ADDR", help="dask scheduler address (default: start a LocalCluster)")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")


def _check_backend(args: argparse.Namespace) -> None:
    from drive_irl.validate import positive_int

    positive_int("--workers", args.workers)


def _load_net(args: argparse.Namespace, *, model: Any = None):
    """The network of ``--net`` or ``--links/--turns/--nodes`` with the model's road classes / features."""
    return load_network(args, model=model)


def _vclass(s: str) -> str | None:
    return None if s.lower() in ("all", "none") else s


# ------------------------------------------------------------------------------------------------------ fit


def _fit(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from drive_irl.irl.routes import fit_routes, fit_routes_deep, prepare_demos, save_deep
    from drive_irl.route_table import read_routes
    from drive_irl.validate import check_output, finite_float, positive_int

    # options first: a NaN --l2 used to surface as an error about the network, -1 as costs of ~1e20
    finite_float("--l2", args.l2, min=0.0)
    positive_int("--max-iter", args.max_iter)
    positive_int("--batch-size", args.batch_size)
    _check_backend(args)
    check_network_options(args)
    if args.link_size and (args.deep or args.horizon is not None):
        from drive_irl.errors import DriveIRLError

        raise DriveIRLError("--link-size needs the linear MaxEnt fit (no --deep, --horizon inf)")
    check_output(args.out, force=args.force)
    if args.deep:
        check_output(Path(args.out).with_suffix(".pt"), force=args.force)
    if args.curve:
        check_output(args.curve, force=args.force, option="--curve")
    net = _load_net(args)
    table = read_routes(args.routes)
    demos = prepare_demos(net, table, source=str(args.routes))
    client = dask_client(args.scheduler, workers=args.workers) if args.backend == "dask" else None
    try:
        if args.deep:
            bar = tqdm(total=args.max_iter + 1, desc="deep fit", unit="epoch", disable=args.quiet, file=sys.stderr)
            reward, curve, model = fit_routes_deep(net, demos, horizon=args.horizon, epochs=args.max_iter,
                                                   batch_size=args.batch_size,
                                                   progress=lambda i, l: (bar.update(1), bar.set_postfix(loss=f"{l:.4f}")))
            bar.close()
            save_deep(reward, model, args.out, force=args.force)
        else:
            bar = tqdm(total=args.max_iter, desc="fit", unit="iter", disable=args.quiet, file=sys.stderr)
            fit = fit_routes(net, demos, horizon=args.horizon, l2=args.l2, max_iter=args.max_iter,
                             batch_size=args.batch_size, client=client, solver=args.solver,
                             link_size=args.link_size,
                             progress=lambda i, l: (bar.update(1), bar.set_postfix(loss=f"{l:.4f}")))
            bar.close()
            reward, curve = fit.reward, fit.curve
            reward.provenance.update({"routes": str(args.routes), "net": str(args.net) if args.net else None})
            reward.save(args.out, force=args.force)
    finally:
        close_client(client)
    if args.curve:
        from drive_irl.schema import atomic_write

        atomic_write(args.curve, lambda tmp: curve.to_csv(tmp, index=False), force=args.force)
    print(f"wrote {args.out}: {len(demos)} routes, final loss {float(curve['loss'].iloc[-1]):.4f} "
          f"(nats per trip{'' if args.horizon is None else f', RHIP H={args.horizon}'})")
    for k, v in reward.weight_dict().items():
        print(f"  {k:24s} {v:10.4f}  per {next(f.unit for f in reward.features if f.name == k)}")
    return 0


# ------------------------------------------------------------------------------------------------------ predict


def _predict_chunk(net: Any, costs: Any, chunk: Any, samples: int = 0, seed: int = 0, horizon: Any = None,
                   search: str = "auto") -> tuple[Any, Any]:
    """Most likely routes of a chunk of trips, or ``samples`` sampled routes each (seeded per chunk)."""
    from drive_irl.evaluate.routes import predict_table, sample_table

    if samples:
        return sample_table(net, costs, chunk, n=samples, seed=seed, horizon=horizon)
    return predict_table(net, costs, chunk, search=search)


def _job_key(args: argparse.Namespace, n_rows: int) -> dict[str, Any]:
    def digest(p: str) -> str:
        h = hashlib.sha256()
        with open(p, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
        return h.hexdigest()[:16]

    net = {k: digest(getattr(args, k)) for k in ("net", "links", "turns", "nodes") if getattr(args, k, None)}
    return {"net": net, "features": getattr(args, "features", None), "model": digest(args.model), "trips": digest(args.trips),
            "chunk_size": args.chunk_size, "rows": n_rows, "vclass": args.vclass,
            "samples": getattr(args, "samples", 0), "seed": getattr(args, "seed", 0)}


def _predict(args: argparse.Namespace) -> int:
    from drive_irl.reward import load_reward
    from drive_irl.route_costs import network_costs  # not irl.routes: that imports scipy.sparse.linalg to fit
    from drive_irl.route_table import RouteFileError, coerce_routes, iter_chunks, read_routes, write_routes
    from drive_irl.schema import atomic_write
    from drive_irl.validate import check_output, nonneg_int, positive_int

    out = Path(args.out)
    if out.suffix.lower() not in (".xml", ".csv", ".parquet"):
        raise RouteFileError(f"{out}: --out must end in .xml (.rou.xml), .csv or .parquet")
    # every option before any output exists (a refused option used to leave PRED.parts/manifest.json behind)
    positive_int("--chunk-size", args.chunk_size)
    nonneg_int("--samples", args.samples)
    nonneg_int("--seed", args.seed)
    _check_backend(args)
    check_network_options(args)
    check_output(out, force=args.force or args.resume)
    check_output(out.with_name(out.name + ".errors.csv"), force=args.force or args.resume)
    model = load_reward(args.model)
    net = _load_net(args, model=model)
    costs = network_costs(model, net)
    horizon = model.mdp.get("horizon") if model.mdp else None
    parts = out.with_name(out.name + ".parts")
    if _light_job(args, out):
        from drive_irl.route_table import read_route_records

        rows = read_route_records(args.trips)
        if len(rows) <= args.chunk_size:  # one chunk: nothing to resume, so no chunk files either
            return _predict_light(args, out, parts, net, costs, rows)
    import pandas as pd
    from tqdm import tqdm

    trips = read_routes(args.trips)
    key = _job_key(args, len(trips))
    manifest = parts / "manifest.json"
    if parts.exists():
        if args.resume and manifest.exists() and json.loads(manifest.read_text()) == key:
            pass
        elif args.resume:
            raise RouteFileError(f"{parts}: belongs to another job (different net, model, trips or chunk size); "
                                 "remove it or run without --resume")
        else:
            shutil.rmtree(parts)
    parts.mkdir(parents=True, exist_ok=True)
    atomic_write(manifest, lambda tmp: Path(tmp).write_text(json.dumps(key)))
    chunks = list(iter_chunks(trips, args.chunk_size))
    todo = [(k, c) for k, c in chunks if not (parts / f"chunk-{k:05d}.csv").exists()]
    bar = tqdm(total=len(trips), initial=len(trips) - sum(len(c) for _, c in todo), desc="predict", unit="trip",
               disable=args.quiet, file=sys.stderr)

    def save(k: int, routes: pd.DataFrame, errors: pd.DataFrame) -> None:
        atomic_write(parts / f"chunk-{k:05d}.errors.csv", lambda tmp: errors.to_csv(tmp, index=False))
        atomic_write(parts / f"chunk-{k:05d}.csv", lambda tmp: routes.to_csv(tmp, index=False))
        bar.update(routes["id"].nunique() + len(errors))

    if args.backend == "dask" and todo:
        from dask.distributed import as_completed

        client = dask_client(args.scheduler, workers=args.workers)
        try:
            fnet = client.scatter(net, broadcast=True)
            fcost = client.scatter(costs, broadcast=True)
            futs = {client.submit(_predict_chunk, fnet, fcost, c, args.samples, args.seed + k, horizon, args.search,
                                 pure=False): k
                    for k, c in todo}
            for fut in as_completed(futs):
                save(futs[fut], *fut.result())
        finally:
            close_client(client)
    else:
        for k, c in todo:
            save(k, *_predict_chunk(net, costs, c, args.samples, args.seed + k, horizon, args.search))
    bar.close()
    routes = [pd.read_csv(parts / f"chunk-{k:05d}.csv", dtype=str) for k, _ in chunks]
    errors = [pd.read_csv(parts / f"chunk-{k:05d}.errors.csv", dtype=str) for k, _ in chunks]
    allr = coerce_routes(pd.concat(routes, ignore_index=True)) if routes else trips.iloc[:0]
    alle = pd.concat(errors, ignore_index=True) if errors else pd.DataFrame(columns=["id", "from", "to", "error"])
    err_path = out.with_name(out.name + ".errors.csv")
    atomic_write(err_path, lambda tmp: alle.to_csv(tmp, index=False))
    write_routes(allr, out)
    shutil.rmtree(parts)
    print(f"wrote {out}: {allr['id'].nunique()} trips predicted, {len(alle)} trips not predicted (see {err_path})")
    return 0 if len(alle) == 0 or not args.strict else 1


def _light_job(args: argparse.Namespace, out: Path) -> bool:
    """Whether ``predict`` can take the path without pandas: XML in and out, most likely routes, here, afresh."""
    return (Path(args.trips).suffix.lower() == ".xml" and out.suffix.lower() == ".xml" and not args.samples
            and args.backend == "local" and not args.resume)


def _predict_light(args: argparse.Namespace, out: Path, parts: Path, net: Any, costs: Any, rows: list) -> int:
    """``predict`` of one chunk of XML trips to XML without pandas (issue 21: start-up on small networks).

    The same routes, the same XML and the same errors CSV as the chunked path (tested byte for byte); nothing
    partial to resume, so no ``.parts`` folder (one left by an earlier job is removed, as there).
    """
    import csv

    from drive_irl.evaluate.routes import predict_records
    from drive_irl.route_table import format_routes_xml
    from drive_irl.schema import atomic_write

    if parts.exists():
        shutil.rmtree(parts)
    bar = None
    if not args.quiet:
        from tqdm import tqdm

        bar = tqdm(total=len(rows), desc="predict", unit="trip", file=sys.stderr)
    routes, errors = predict_records(net, costs, rows, search=args.search)
    if bar is not None:
        bar.update(len(rows))
        bar.close()
    err_path = out.with_name(out.name + ".errors.csv")

    def write_errors(tmp: str) -> None:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:  # as pandas' to_csv writes it
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(["id", "from", "to", "error"])
            w.writerows([e["id"], e["from"], e["to"], e["error"]] for e in errors)

    atomic_write(err_path, write_errors)
    text = format_routes_xml(routes)
    atomic_write(out, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))
    print(f"wrote {out}: {len(routes)} trips predicted, {len(errors)} trips not predicted (see {err_path})")
    return 0 if not errors or not args.strict else 1


# ------------------------------------------------------------------------------------------------------ evaluate


def _evaluate(args: argparse.Namespace) -> int:
    from drive_irl.errors import DriveIRLError
    from drive_irl.evaluate.routes import evaluate_routes
    from drive_irl.irl.routes import prepare_demos
    from drive_irl.reward import load_reward
    from drive_irl.route_table import RouteFileError, read_routes
    from drive_irl.schema import atomic_write
    from drive_irl.validate import check_output, positive_int

    check_network_options(args)
    if not args.predicted and not args.model:
        raise DriveIRLError("give --predicted ROUTES and/or --model MODEL.json to evaluate")
    if args.json:
        check_output(args.json, force=args.force, option="--json")
    positive_int("--plot-trips", args.plot_trips)
    plot_dir = Path(args.plot) if args.plot else None
    if plot_dir is not None:
        if not args.net:
            raise DriveIRLError("--plot draws the edge shapes of a SUMO network: give --net NET.net.xml")
        if plot_dir.exists() and (not plot_dir.is_dir() or any(plot_dir.glob("trip-*.png"))) and not args.force:
            raise DriveIRLError(f"--plot {plot_dir}: "
                                f"{'is not a folder' if not plot_dir.is_dir() else 'holds trip plots already'}"
                                "; choose another folder or pass --force")
    model = load_reward(args.model) if args.model else None
    net = _load_net(args, model=model)
    obs_t = read_routes(args.observed)
    demos = prepare_demos(net, obs_t, source=str(args.observed))
    predicted, by_id = None, None
    if args.predicted:
        pred_t = read_routes(args.predicted)
        by_id = dict(zip(pred_t["id"], pred_t["edges"]))
        shared = [vid for vid in demos.ids if vid in by_id]
        if not shared:
            raise RouteFileError(f"{args.predicted}: no trip id is shared with {args.observed} (e.g. predicted "
                                 f"{list(by_id)[:3]}, observed {list(demos.ids)[:3]}); predictions are matched by id")
        predicted = []
        for vid in demos.ids:
            e = by_id.get(vid)
            if e is None or (not isinstance(e, str)):
                predicted.append(None)
                continue
            predicted.append(net.encode_route(e.split(), vehicle=vid, source=str(args.predicted))[0])
    res = evaluate_routes(net, demos.routes, model=model, predicted=predicted)
    if "model" in res:  # the former top-level key, kept for scripts that read it
        res["model_mean_log_likelihood"] = res["model"]["mean_log_likelihood"]
    text = json.dumps(res, indent=2)
    print(f"{'':18s} {'LL/route':>9s} {'LL/turn':>8s} {'exact':>7s} {'IoU':>7s} {'dist%':>7s} {'>=90%':>7s}  (n={len(demos)})")
    for name, m in res.items():
        if isinstance(m, dict) and "exact_match" in m:
            ll = m.get("mean_log_likelihood")
            lt = m.get("log_likelihood_per_decision")
            lls = f"{ll:9.3f} {lt:8.4f}" if ll is not None else f"{'-':>9s} {'-':>8s}"
            print(f"{name:18s} {lls} {m['exact_match']:7.3f} {m['mean_iou']:7.3f} {m['distance_matched']:7.3f} "
                  f"{m['trips_90pct']:7.3f}")
    if args.json:
        atomic_write(args.json, lambda tmp: Path(tmp).write_text(text), force=args.force)
    if plot_dir is not None:
        from drive_irl.evaluate.plots import edge_shapes
        from drive_irl.evaluate.route_plots import edge_cost_map, plot_trips

        obs_by_id = dict(zip(obs_t["id"], obs_t["edges"]))
        trips = [(vid, str(obs_by_id[vid]).split(), by_id[vid].split() if by_id and isinstance(by_id.get(vid), str) else None)
                 for vid in demos.ids]
        if model is not None:
            cost, label = edge_cost_map(model, net), "learned edge cost"
        else:  # no model: colour by the free-flow travel time, the fastest-route baseline's cost
            import pandas as pd

            cost, label = pd.Series(net.free_flow_time, index=net.edge_ids), "free-flow time [s]"
        paths = plot_trips(edge_shapes(args.net), trips, plot_dir, edge_cost=cost, cost_label=label,
                           n=args.plot_trips, seed=args.seed)
        print(f"wrote {len(paths)} trip plot(s) to {plot_dir}/")
    return 0


# ------------------------------------------------------------------------------------------------------ register


def register(reg: Any) -> None:
    p = reg.routes.add_parser("fit", help="learn route costs from observed routes (MaxEnt / RHIP)")
    add_network_options(p)
    p.add_argument("--routes", required=True, help="observed routes: SUMO route file, CSV or Parquet (id, edges)")
    p.add_argument("--out", required=True, help="model JSON (a drive_irl Reward, kind 'route')")
    p.add_argument("--horizon", type=_horizon, default=None, metavar="H",
                   help="RHIP horizon: turns of stochastic planning from the origin (default 'inf' = MaxEnt)")
    p.add_argument("--l2", type=float, default=1e-3, help="L2 regularisation (default 1e-3)")
    p.add_argument("--max-iter", type=int, default=60, help="L-BFGS iterations / deep epochs (default 60)")
    p.add_argument("--batch-size", type=int, default=64, help="destinations solved together (default 64)")
    p.add_argument("--vclass", default="passenger", help="SUMO vehicle class whose edges are usable ('all': any)")
    p.add_argument("--edge-features", metavar="CSV", help="extra per-edge cost columns (id, col1, ...), >= 0")
    p.add_argument("--deep", action="store_true", help="deep variant: a torch MLP over turn features")
    p.add_argument("--solver", choices=["linear", "linear-iterative", "value-iteration"], default="linear",
                   help="MaxEnt solver: 'linear' = recursive logit, sparse LU (default); 'linear-iterative' = the "
                        "same system by ILU-preconditioned iteration (less memory: 10^6 links); "
                        "'value-iteration' = soft backups (the former method)")
    p.add_argument("--link-size", action="store_true",
                   help="add the link-size attribute (Fosgerau et al. 2013): a per-destination correction for "
                        "overlapping paths (linear MaxEnt only; one factorisation per destination)")
    p.add_argument("--curve", metavar="CSV", help="write the training curve")
    p.add_argument("--force", action="store_true", help="overwrite existing outputs (model, its .pt, the curve)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_backend(p)
    p.set_defaults(func=_fit)

    p = reg.routes.add_parser("predict", help="most likely route of each trip under a learned model")
    add_network_options(p)
    p.add_argument("--model", required=True, help="model JSON from 'routes fit'")
    p.add_argument("--trips", required=True, help="SUMO <trip>/<vehicle> file, or CSV/Parquet with id,from,to")
    p.add_argument("--out", required=True, help="predicted routes: .rou.xml, .csv or .parquet")
    p.add_argument("--chunk-size", type=int, default=5000, help="trips per output chunk (default 5000)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted job, keeping finished chunks")
    p.add_argument("--force", action="store_true", help="overwrite an existing output")
    p.add_argument("--strict", action="store_true", help="exit 1 when any trip could not be predicted")
    p.add_argument("--samples", type=int, default=0, metavar="N",
                   help="sample N routes per trip from the model's route distribution (written as <routeDistribution>)")
    p.add_argument("--seed", type=int, default=0, help="seed of --samples (chunk k uses seed + k)")
    p.add_argument("--search", choices=["auto", "dijkstra", "astar"], default="auto",
                   help="least-cost search: Dijkstra per origin, or goal-directed A* with landmarks per destination; "
                        "both exact, same routes (default auto = dijkstra, measured faster with scipy's C search)")
    p.add_argument("--vclass", default=None, help="vehicle class (default: the model's)")
    p.add_argument("--edge-features", metavar="CSV", help="the per-edge CSV the model was fitted with")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_backend(p)
    p.set_defaults(func=_predict)

    p = reg.routes.add_parser("evaluate", help="route-accuracy metrics of predictions against observed routes")
    add_network_options(p)
    p.add_argument("--observed", required=True, help="observed (held-out) routes")
    p.add_argument("--predicted", help="predicted routes (matched by id)")
    p.add_argument("--model", help="model JSON: its held-out log-likelihood (per route and per decision) and the "
                   "accuracy of its most likely routes, beside the fastest and shortest paths")
    p.add_argument("--json", metavar="OUT", help="write the metrics as JSON")
    p.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    p.add_argument("--plot", metavar="DIR", help="draw a sample of trips (observed vs predicted route over the "
                   "learned edge cost, or the free-flow time without --model) as DIR/trip-<id>.png")
    p.add_argument("--plot-trips", type=int, default=6, metavar="N", help="trips to draw with --plot (default 6)")
    p.add_argument("--seed", type=int, default=0, help="seed of the --plot sample of trips")
    p.add_argument("--vclass", default=None, help="vehicle class (default: the model's, else passenger)")
    p.add_argument("--edge-features", metavar="CSV", help="the per-edge CSV the model was fitted with")
    p.set_defaults(func=_evaluate)
