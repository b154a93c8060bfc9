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


def _load_net(path: str, *, vclass: str | None, edge_csv: str | None, model: Any = None):
    """The network with the model's road classes; ``vclass`` None means the model's (else passenger)."""
    from drive_irl.mdp.roads import road_network

    kw: dict[str, Any] = {}
    vc: str | None = "passenger" if vclass is None else _vclass(vclass)
    if model is not None and model.mdp:
        kw = {"classes": model.mdp.get("classes"), "junction_types": model.mdp.get("junction_types")}
        if vclass is None:
            vc = model.mdp.get("vclass")
    return road_network(path, vclass=vc, edge_csv=edge_csv, **kw)


def _vclass(s: str) -> str | None:
    return None if s.lower() in ("all", "none") else s


# ------------------------------------------------------------------------------------------------------ fit


def _fit(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from drive_irl.irl.routes import fit_routes, fit_routes_deep, prepare_demos, save_deep
    from drive_irl.route_table import read_routes

    net = _load_net(args.net, vclass=args.vclass, edge_csv=args.edge_features)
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
            save_deep(reward, model, args.out)
        else:
            bar = tqdm(total=args.max_iter, desc="fit", unit="iter", disable=args.quiet, file=sys.stderr)
            fit = fit_routes(net, demos, horizon=args.horizon, l2=args.l2, max_iter=args.max_iter,
                             batch_size=args.batch_size, client=client,
                             progress=lambda i, l: (bar.update(1), bar.set_postfix(loss=f"{l:.4f}")))
            bar.close()
            reward, curve = fit.reward, fit.curve
            reward.provenance.update({"routes": str(args.routes), "net": str(args.net)})
            reward.save(args.out)
    finally:
        close_client(client)
    if args.curve:
        from drive_irl.schema import atomic_write

        atomic_write(args.curve, lambda tmp: curve.to_csv(tmp, index=False))
    print(f"wrote {args.out}: {len(demos)} routes, final loss {float(curve['loss'].iloc[-1]):.4f} "
          f"(nats per trip{'' if args.horizon is None else f', RHIP H={args.horizon}'})")
    for k, v in reward.weight_dict().items():
        print(f"  {k:24s} {v:10.4f}  per {next(f.unit for f in reward.features if f.name == k)}")
    return 0


# ------------------------------------------------------------------------------------------------------ predict


def _predict_chunk(net: Any, costs: Any, chunk: Any, samples: int = 0, seed: int = 0, horizon: Any = None) -> tuple[Any, Any]:
    """Most likely routes of a chunk of trips, or ``samples`` sampled routes each (seeded per chunk)."""
    from drive_irl.evaluate.routes import predict_table, sample_table

    if samples:
        return sample_table(net, costs, chunk, n=samples, seed=seed, horizon=horizon)
    return predict_table(net, costs, chunk)


def _job_key(args: argparse.Namespace, n_rows: int) -> dict[str, Any]:
    def digest(p: str) -> str:
        h = hashlib.sha256()
        with open(p, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
        return h.hexdigest()[:16]

    return {"net": digest(args.net), "model": digest(args.model), "trips": digest(args.trips),
            "chunk_size": args.chunk_size, "rows": n_rows, "vclass": args.vclass,
            "samples": getattr(args, "samples", 0), "seed": getattr(args, "seed", 0)}


def _predict(args: argparse.Namespace) -> int:
    import pandas as pd
    from tqdm import tqdm

    from drive_irl.irl.routes import network_costs
    from drive_irl.reward import load_reward
    from drive_irl.route_table import RouteFileError, coerce_routes, iter_chunks, read_routes, write_routes
    from drive_irl.schema import atomic_write

    out = Path(args.out)
    if out.suffix.lower() not in (".xml", ".csv", ".parquet"):
        raise RouteFileError(f"{out}: --out must end in .xml (.rou.xml), .csv or .parquet")
    if out.exists() and not args.force and not args.resume:
        raise FileExistsError(f"{out}: exists; pass --force to overwrite")
    model = load_reward(args.model)
    net = _load_net(args.net, vclass=args.vclass, edge_csv=args.edge_features, model=model)
    costs = network_costs(model, net)
    horizon = model.mdp.get("horizon") if model.mdp else None
    trips = read_routes(args.trips)
    parts = out.with_name(out.name + ".parts")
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
            futs = {client.submit(_predict_chunk, fnet, fcost, c, args.samples, args.seed + k, horizon, pure=False): k
                    for k, c in todo}
            for fut in as_completed(futs):
                save(futs[fut], *fut.result())
        finally:
            close_client(client)
    else:
        for k, c in todo:
            save(k, *_predict_chunk(net, costs, c, args.samples, args.seed + k, horizon))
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


# ------------------------------------------------------------------------------------------------------ evaluate


def _evaluate(args: argparse.Namespace) -> int:
    import numpy as np

    from drive_irl.evaluate.routes import (
        baseline_costs,
        most_likely_routes,
        route_log_likelihood,
        route_metrics,
    )
    from drive_irl.irl.routes import network_costs, prepare_demos
    from drive_irl.reward import load_reward
    from drive_irl.route_table import read_routes
    from drive_irl.schema import atomic_write

    model = load_reward(args.model) if args.model else None
    net = _load_net(args.net, vclass=args.vclass, edge_csv=args.edge_features, model=model)
    obs_t = read_routes(args.observed)
    pred_t = read_routes(args.predicted)
    demos = prepare_demos(net, obs_t, source=str(args.observed))
    by_id = dict(zip(pred_t["id"], pred_t["edges"]))
    predicted = []
    for vid in demos.ids:
        e = by_id.get(vid)
        if e is None or (not isinstance(e, str)):
            predicted.append(None)
            continue
        predicted.append(net.encode_route(e.split(), vehicle=vid, source=str(args.predicted))[0])
    res: dict[str, Any] = {"predicted": route_metrics(net, demos.routes, predicted)}
    res["predicted"]["n_ids_without_prediction"] = int(sum(p is None for p in predicted))
    for kind in ("fastest", "shortest"):
        res[f"baseline_{kind}"] = route_metrics(net, demos.routes, most_likely_routes(net, baseline_costs(net, kind), demos.origin, demos.dest))
    if model is not None:
        horizon = model.mdp.get("horizon") if model.mdp else None
        ll = route_log_likelihood(net, network_costs(model, net), demos.routes, horizon=horizon)
        res["model_mean_log_likelihood"] = float(np.mean(ll))
    text = json.dumps(res, indent=2)
    print(f"{'':18s} {'exact':>7s} {'IoU':>7s} {'dist%':>7s} {'>=90%':>7s}  (n={len(demos)})")
    for name, m in res.items():
        if isinstance(m, dict):
            print(f"{name:18s} {m['exact_match']:7.3f} {m['mean_iou']:7.3f} {m['distance_matched']:7.3f} {m['trips_90pct']:7.3f}")
    if model is not None:
        print(f"model mean log-likelihood per trip: {res['model_mean_log_likelihood']:.4f}")
    if args.json:
        atomic_write(args.json, lambda tmp: Path(tmp).write_text(text))
    return 0


# ------------------------------------------------------------------------------------------------------ register


def register(reg: Any) -> None:
    p = reg.routes.add_parser("fit", help="learn route costs from observed routes (MaxEnt / RHIP)")
    p.add_argument("--net", required=True, help="SUMO network .net.xml")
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
    p.add_argument("--curve", metavar="CSV", help="write the training curve")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_backend(p)
    p.set_defaults(func=_fit)

    p = reg.routes.add_parser("predict", help="most likely route of each trip under a learned model")
    p.add_argument("--net", required=True, help="SUMO network .net.xml (the one the model was fitted on)")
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
    p.add_argument("--vclass", default=None, help="vehicle class (default: the model's)")
    p.add_argument("--edge-features", metavar="CSV", help="the per-edge CSV the model was fitted with")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    _add_backend(p)
    p.set_defaults(func=_predict)

    p = reg.routes.add_parser("evaluate", help="route-accuracy metrics of predictions against observed routes")
    p.add_argument("--net", required=True, help="SUMO network .net.xml the routes run on")
    p.add_argument("--observed", required=True, help="observed routes")
    p.add_argument("--predicted", required=True, help="predicted routes (matched by id)")
    p.add_argument("--model", help="model JSON: also report the mean log-likelihood of the observed routes")
    p.add_argument("--json", metavar="OUT", help="write the metrics as JSON")
    p.add_argument("--vclass", default=None, help="vehicle class (default: the model's, else passenger)")
    p.add_argument("--edge-features", metavar="CSV", help="the per-edge CSV the --model was fitted with")
    p.set_defaults(func=_evaluate)
