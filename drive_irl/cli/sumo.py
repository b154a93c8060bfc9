"""``drive-irl collect sumo``, ``drive-irl collect sumo-ego``, ``drive-irl traces sample`` and ``drive-irl traces match``.

Thin wrappers over :mod:`drive_irl.sources.sumo` and :mod:`drive_irl.sources.traces`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["register"]


def _csv_list(s: str | None) -> list[str] | None:
    return None if s is None else [x for x in s.split(",") if x]


def _add_run_args(p: argparse.ArgumentParser) -> None:
    src = p.add_argument_group("scenario (a .sumocfg, or a network and routes)")
    src.add_argument("--sumocfg", metavar="CFG", help="SUMO configuration file")
    src.add_argument("--net", metavar="NET", help="network .net.xml (overrides the config's)")
    src.add_argument("--routes", metavar="ROU", help="route file(s), comma-separated (override the config's)")
    src.add_argument("--additional", metavar="ADD", help="additional files (vTypes, ...), comma-separated")
    p.add_argument("--begin", type=float, metavar="S", help="simulation begin [s]")
    p.add_argument("--end", type=float, metavar="S", help="simulation end [s]")
    p.add_argument("--seed", type=int, help="SUMO random seed")
    p.add_argument("--episode", type=int, default=0, help="value of the episode column (default 0)")


def _check_run_args(args: argparse.Namespace) -> None:
    """Times and seeds before SUMO starts (it answers a bad interval with "Process Error" only)."""
    from drive_irl.sources.sumo import SumoError
    from drive_irl.validate import finite_float, nonneg_int, optional

    optional(finite_float, "--begin", args.begin, min=0.0)
    optional(finite_float, "--end", args.end, min=0.0)
    if args.begin is not None and args.end is not None and args.end <= args.begin:
        raise SumoError(f"--end {args.end} must be after --begin {args.begin} [s]")
    optional(nonneg_int, "--seed", args.seed)
    nonneg_int("--episode", args.episode)


def _run(args: argparse.Namespace, *, heading: bool = True, actions: bool = True):
    from drive_irl.sources.sumo import SumoError, run_sumo

    if not args.sumocfg and not (args.net and args.routes):
        raise SumoError("give --sumocfg CFG, or --net NET and --routes ROU")
    return run_sumo(
        args.sumocfg,
        net=args.net,
        routes=_csv_list(args.routes),
        additional=_csv_list(args.additional) or (),
        begin=args.begin,
        end=args.end,
        vehicles=_csv_list(getattr(args, "vehicles", None)),
        vtypes=_csv_list(getattr(args, "vtypes", None)),
        episode=args.episode,
        seed=args.seed,
        heading=heading,
        actions=actions,
        skip_bad_routes=getattr(args, "skip_bad_routes", False),
    )


# --------------------------------------------------------------------------------------------------- collect


def _collect_ego(a: argparse.Namespace) -> int:
    """``drive-irl collect sumo-ego``: the SUMO twin of ``drive-irl collect highway``."""
    import pandas as pd
    from tqdm.auto import tqdm

    from drive_irl.errors import DriveIRLError
    from drive_irl.schema import coerce, set_meta, write_table
    from drive_irl.sources.highway import ExpertPolicy, load_style
    from drive_irl.sources.sumo_ego import collect_sumo, load_sumo_scenario, world_model_sumo
    from drive_irl.validate import check_output, nonneg_int, optional, positive_int

    out = Path(a.out)
    if out.suffix not in (".parquet", ".csv"):
        raise DriveIRLError(f"{out}: output must end in .parquet or .csv")
    positive_int("--episodes", a.episodes)
    nonneg_int("--seed", a.seed)
    optional(positive_int, "--explore-episodes", a.explore_episodes)
    check_output(out, force=a.force)
    sc = load_sumo_scenario(a.scenario)
    styles = [load_style(s) for s in a.style.split(",") if s]
    with tqdm(desc="world model", total=(a.explore_episodes or sc.explore_episodes) + 8 * len(styles)) as bar:
        model, explore_df = world_model_sumo(sc, episodes=a.explore_episodes, refine_styles=styles,
                                             progress=bar.update)
    parts = [] if a.no_dynamics else [explore_df]
    for j, st in enumerate(styles):
        with tqdm(desc=st.name, total=a.episodes) as bar:
            parts.append(collect_sumo(sc, ExpertPolicy(model, st.weights), episodes=a.episodes,
                                      seed=a.seed + 1000 * j, style=st.name, first_episode=1000 * j,
                                      progress=bar.update))
    df = coerce(pd.concat(parts, ignore_index=True))
    df.attrs = {}
    set_meta(df, scenario=sc.to_dict(), true_weights={st.name: st.weights for st in styles}, seed=a.seed)
    write_table(df, out, force=a.force)
    crashed = {st.name: int(df[df["style"] == st.name].groupby("episode")["crashed"].any().sum()) for st in styles}
    print(f"wrote {len(df)} rows ({len(styles)} style(s), {a.episodes} episodes each; episodes with a collision: "
          f"{crashed}) to {out}")
    return 0


def _collect(args: argparse.Namespace) -> int:
    from drive_irl import schema
    from drive_irl.sources.sumo import SumoError, read_fcd
    from drive_irl.validate import check_output

    out = Path(args.out)
    if out.suffix not in (".parquet", ".csv"):
        raise SumoError(f"{out}: --out must end in .parquet or .csv")
    _check_run_args(args)
    check_output(out, force=args.force)
    err = None
    if getattr(args, "skip_bad_routes", False):
        err = Path(args.errors) if args.errors else out.with_name(out.name.split(".")[0] + ".errors.csv")
        check_output(err, force=args.force, option="--errors")
    if args.fcd:
        df = read_fcd(args.fcd, net=args.net, episode=args.episode)
    else:
        df = _run(args)
    schema.write_table(df, out, force=args.force)
    skipped = schema.get_meta(df).get("skipped") or []
    if err is not None:
        import pandas as pd

        frame = pd.DataFrame(skipped, columns=["vehicle", "file", "reason"])
        schema.atomic_write(err, lambda tmp: frame.to_csv(tmp, index=False), force=args.force)
        print(f"{len(skipped)} vehicle(s) with bad routes skipped, listed in {err}")
        for s in skipped[:3]:
            print(f"  skipped {s['vehicle']}: {s['reason']}", file=sys.stderr)
    n_veh = df.groupby(["episode", "vehicle"]).ngroups
    styles = ", ".join(f"{k}: {v}" for k, v in df.groupby("style")["vehicle"].nunique().items())
    print(f"wrote {args.out}: {len(df)} rows, {n_veh} vehicles ({styles}), {int(df['crashed'].sum())} crashed rows"
          + (f", {int(df['teleported'].sum())} teleports" if "teleported" in df.columns else ""))
    return 0


# --------------------------------------------------------------------------------------------------- traces


def _sample(args: argparse.Namespace) -> int:
    from drive_irl import schema
    from drive_irl.route_table import write_routes
    from drive_irl.sources.traces import TraceError, load_network, sample_traces, true_routes, write_traces
    from drive_irl.validate import check_output, finite_float, nonneg_int, positive_float

    positive_float("--every", args.every)
    finite_float("--noise", args.noise, min=0.0)
    nonneg_int("--seed-noise", args.seed_noise)
    _check_run_args(args)
    check_output(args.out, force=args.force)
    if args.truth:
        check_output(args.truth, force=args.force, option="--truth")
    if args.table:
        df = schema.read_table(args.table)
    else:
        df = _run(args, heading=False, actions=False)
    if args.net is None and args.sumocfg:
        from drive_irl.sources.sumo import check_xml, config_files

        nets = [p for kind, p in config_files(check_xml(args.sumocfg)) if kind == "network"]
        args.net = str(nets[0]) if nets else None
    if args.coords in ("lonlat", "both") and args.net is None:
        raise TraceError("lon/lat needs the network: give --net")
    net = load_network(args.net) if args.net else None
    traces = sample_traces(df, every=args.every, noise=args.noise, seed=args.seed_noise, net=net,
                           coords=args.coords, include_end=not args.no_end)
    write_traces(traces, args.out, force=args.force)
    msg = f"wrote {args.out}: {traces['trace'].nunique()} traces, {len(traces)} points"
    if args.truth:
        write_routes(true_routes(df), args.truth, force=args.force)
        msg += f"; true routes in {args.truth}"
    print(msg)
    return 0


def _read_table_any(path: str, what: str):
    """A CSV or Parquet table (the link/node tables of ``traces match --links/--nodes``)."""
    import pandas as pd

    from drive_irl.sources.traces import TraceError

    p = Path(path)
    if not p.is_file():
        raise TraceError(f"{p}: no such {what} table")
    try:
        return pd.read_parquet(p) if p.suffix == ".parquet" else pd.read_csv(p, dtype={"id": str, "from_node": str,
                                                                                      "to_node": str})
    except Exception as exc:
        raise TraceError(f"{p}: cannot read the {what} table: {exc}") from None


def _match(args: argparse.Namespace) -> int:
    import pandas as pd

    from drive_irl.route_table import read_routes, write_routes
    from drive_irl.schema import atomic_write
    from drive_irl.sources.traces import MapMatcher, TraceError, read_traces
    from drive_irl.validate import check_output, finite_float, optional, positive_float, positive_int

    # Options and outputs first: nothing is read or written when any of them is wrong.
    optional(positive_float, "--sigma", args.sigma)
    optional(positive_float, "--beta", args.beta)
    optional(positive_float, "--radius", args.radius)
    positive_int("--candidates", args.candidates)
    finite_float("--max-dropped", args.max_dropped, min=0.0)
    finite_float("--uturn-penalty", args.uturn_penalty, min=0.0)
    finite_float("--offroad", args.offroad, min=0.0)
    finite_float("--offroad-cost", args.offroad_cost, min=0.0)
    positive_float("--offroad-speed", args.offroad_speed)
    if bool(args.net) == bool(args.links or args.nodes):
        raise TraceError("give the network as --net NET.net.xml, or as --links LINKS --nodes NODES tables")
    if bool(args.links) != bool(args.nodes):
        raise TraceError("a table network needs both --links and --nodes")
    out = Path(args.out)
    if out.suffix.lower() not in (".xml", ".csv", ".parquet"):
        raise TraceError(f"{out}: --out must end in .xml (.rou.xml), .csv or .parquet")
    err_path = Path(args.errors) if args.errors else out.with_name(out.name.split(".")[0] + ".errors.csv")
    pts_path = Path(args.points) if args.points else out.with_name(out.name.split(".")[0] + ".points.csv")
    side = out.with_name(out.name.removesuffix(".xml").removesuffix(".rou") + ".match.csv")
    outputs = [(out, "--out"), (err_path, "--errors"), (pts_path, "--points")]
    if out.suffix.lower() == ".xml":
        outputs.append((side, "--out"))
    for o, opt in outputs:
        check_output(o, force=args.force, option=opt)
    options = dict(sigma=args.sigma, beta=args.beta, radius=args.radius, max_candidates=args.candidates,
                   max_dropped=args.max_dropped, uturn_penalty=args.uturn_penalty,
                   offroad=args.offroad or None, offroad_cost=args.offroad_cost, offroad_speed=args.offroad_speed)
    if args.net:
        matcher = MapMatcher(args.net, **options)
    else:
        matcher = MapMatcher.from_tables(_read_table_any(args.links, "links"), _read_table_any(args.nodes, "nodes"),
                                         name=str(args.links), **options)
    truth = None
    if args.truth:
        tr = read_routes(args.truth)
        truth = dict(zip(tr["id"].astype(str), (e.split() for e in tr["edges"])))
    src = args.traces.split(",") if "," in args.traces else args.traces
    traces = read_traces(src)
    res = matcher.match_all(traces, progress=args.progress)
    routes, errors = res.routes, res.errors
    write_routes(routes, out, force=args.force)
    if out.suffix.lower() == ".xml":
        # SUMO's route files have no place for the match quality: it goes beside them.
        cols = [c for c in routes.columns if c not in ("edges", "depart")]
        atomic_write(side, lambda tmp: routes[cols].to_csv(tmp, index=False), force=args.force)
    atomic_write(err_path, lambda tmp: pd.DataFrame(errors).to_csv(tmp, index=False), force=args.force)
    atomic_write(pts_path, lambda tmp: res.points.to_csv(tmp, index=False, float_format="%.10g"), force=args.force)
    n = traces["trace"].nunique()
    if args.plot:
        from drive_irl.sources.match_plot import plot_match

        d = Path(args.plot)
        for r in routes.itertuples():
            safe = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in str(r.id))
            plot_match(matcher.net, res.points[res.points["trace"] == r.id], d / f"{safe}.png",
                       route=r.edges.split(), truth=(truth or {}).get(str(r.id)), title=f"trace {r.id}")
    dropped = int(routes["dropped"].sum()) if len(routes) else 0
    print(f"wrote {out}: {len(routes)} of {n} traces matched ({dropped} fixes dropped, per fix in {pts_path}); "
          f"{len(errors)} unmatched, listed in {err_path}" + (f"; plots in {args.plot}" if args.plot else ""))
    for reason in errors["reason"].head(3):
        print(f"  unmatched: {reason}", file=sys.stderr)
    return 0 if len(routes) or not n else 2


def register(reg) -> None:
    p = reg.collect.add_parser(
        "sumo", help="run a SUMO scenario (libsumo) or read an FCD file into a trajectory table",
        description="Record SUMO vehicles per step into a trajectory table (Parquet or CSV). Actions are "
                    "inferred from consecutive steps: lane index up/down on the same edge = LANE_LEFT/RIGHT, "
                    "else mean acceleration > +0.5 m/s^2 FASTER, < -0.5 SLOWER, otherwise IDLE.")
    _add_run_args(p)
    p.add_argument("--vehicles", metavar="ID,...", help="record only these vehicle ids")
    p.add_argument("--vtypes", metavar="T,...", help="record only vehicles of these vTypes")
    p.add_argument("--fcd", metavar="FCD", help="read this SUMO FCD output file (.xml or .csv) instead of running "
                                                 "(give --net for the lane counts)")
    p.add_argument("--skip-bad-routes", action="store_true",
                   help="run the vehicles with valid routes; list the others (unknown or unconnected edges) in the "
                        "errors file instead of stopping at the first")
    p.add_argument("--errors", metavar="ERR.csv", help="with --skip-bad-routes: where to list them "
                                                        "(default <out>.errors.csv)")
    p.add_argument("--out", required=True, metavar="T.parquet", help="output table (.parquet or .csv)")
    p.add_argument("--force", action="store_true", help="overwrite existing outputs (table, errors file)")
    p.set_defaults(func=_collect)

    p = reg.collect.add_parser(
        "sumo-ego", help="drive expert styles as a closed-loop ego in a SUMO scenario (scenarios/sumo_transfer/)")
    p.add_argument("--scenario", required=True, help="ego scenario: sumo:NAME (scenarios/sumo_transfer/NAME.toml) "
                   "or a TOML file")
    p.add_argument("--style", required=True, help="style name(s), comma-separated, or a weights .json/.toml file")
    p.add_argument("--episodes", type=int, required=True, help="episodes per style")
    p.add_argument("--seed", type=int, default=0, help="first SUMO seed (style j uses seed + 1000 j)")
    p.add_argument("--explore-episodes", type=int, default=None,
                   help="exploratory episodes for the world model (default: the scenario's)")
    p.add_argument("--no-dynamics", action="store_true",
                   help="do not add the exploratory rows (style 'explore') that `fit` uses for the dynamics")
    p.add_argument("--out", required=True, help="output table (.parquet or .csv)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output table")
    p.set_defaults(func=_collect_ego)

    p = reg.traces.add_parser(
        "sample", help="sample GPS-like traces (noisy, every K s) from a SUMO run or a trajectory table",
        description="Sample vehicle positions every K seconds with Gaussian noise; lon/lat when the network has "
                    "a projection.")
    _add_run_args(p)
    p.add_argument("--table", metavar="T.parquet", help="sample from this trajectory table instead of running SUMO")
    p.add_argument("--every", type=float, required=True, metavar="K", help="sampling period [s]")
    p.add_argument("--noise", type=float, default=0.0, metavar="SIGMA", help="position noise std [m] (default 0)")
    p.add_argument("--seed-noise", type=int, default=0, help="seed of the noise (default 0)")
    p.add_argument("--coords", choices=["auto", "xy", "lonlat", "both"], default="auto",
                   help="auto: x/y, plus lon/lat when the network is georeferenced")
    p.add_argument("--no-end", action="store_true", help="do not add each trip's final fix off the sampling grid")
    p.add_argument("--truth", metavar="ROUTES", help="also write the true driven routes (.rou.xml/.csv/.parquet)")
    p.add_argument("--out", required=True, metavar="traces.csv", help="output traces (.csv or .parquet)")
    p.add_argument("--force", action="store_true", help="overwrite existing outputs (traces, --truth)")
    p.set_defaults(func=_sample)

    p = reg.traces.add_parser(
        "match", help="map-match GPS traces to edge routes (robust HMM / Viterbi, Newson & Krumm 2009)",
        description="Match each trace to an edge route on a SUMO network or a link/node table network. Outlier "
                    "fixes are dropped, stationary and duplicate fixes collapsed, breaks bridged; the routes "
                    "file gets the per-trace counts, the points file one row per fix (matched link, offset, "
                    "distance, status). Unmatched traces are listed with the reason in the errors file.")
    p.add_argument("--net", metavar="NET", help="SUMO network .net.xml")
    p.add_argument("--links", metavar="LINKS.csv", help="table network: links (id, from_node, to_node[, length, "
                                                       "shape]) as CSV or Parquet; with --nodes")
    p.add_argument("--nodes", metavar="NODES.csv", help="table network: nodes (id and x, y [m] or lon, lat [deg])")
    p.add_argument("--traces", required=True, metavar="traces.csv",
                   help="traces: one table (trace, t, x, y or lon, lat; t in s or ISO 8601), or a folder / "
                        "comma-separated list of one CSV per trace")
    p.add_argument("--out", required=True, metavar="routes.rou.xml", help="matched routes (.rou.xml, .csv, .parquet)")
    p.add_argument("--errors", metavar="ERR.csv", help="unmatched traces with reasons (default <out>.errors.csv)")
    p.add_argument("--points", metavar="PTS.csv", help="per-fix table: matched link, offset [m], distance [m], "
                                                      "status (default <out>.points.csv)")
    p.add_argument("--plot", metavar="DIR", help="write a PNG per matched trace (fixes, match, --truth) into DIR")
    p.add_argument("--truth", metavar="ROUTES", help="ground-truth routes (route file/table, ids = trace ids), "
                                                    "drawn in the --plot pictures")
    p.add_argument("--sigma", type=float, help="GPS noise std [m] (default: estimated per trace, 1.4826 x median "
                                               "distance to the roads)")
    p.add_argument("--beta", type=float, help="transition scale [m] (default: estimated per trace, median "
                                              "|route - straight line| / ln 2)")
    p.add_argument("--radius", type=float, help="candidate search radius [m] (default max(50, 5 sigma))")
    p.add_argument("--candidates", type=int, default=32,
                   help="candidate edges per fix, at most this many distinct distances (default 32)")
    p.add_argument("--max-dropped", type=float, default=0.1,
                   help="outlier fixes a trace may lose to mend breaks: count (>=1) or share (default 0.1)")
    p.add_argument("--uturn-penalty", type=float, default=100.0, metavar="M",
                   help="extra route length [m] charged for a U-turn onto the reverse link (default 100)")
    p.add_argument("--offroad", type=float, default=5.0, metavar="SIGMAS",
                   help="off-road state: a fix off the mapped roads costs the emission at this many sigma "
                        "(default 5, the search radius; 0 turns the state off)")
    p.add_argument("--offroad-cost", type=float, default=15.0, metavar="NATS",
                   help="log-probability cost of entering and of leaving the off-road state (default 15)")
    p.add_argument("--offroad-speed", type=float, default=10.0, metavar="M/S",
                   help="fastest move between two off-road fixes [m/s] (default 10: parking areas, courtyards)")
    p.add_argument("--progress", action="store_true", help="show a progress bar")
    p.add_argument("--force", action="store_true", help="overwrite existing outputs (routes, .match.csv, errors)")
    p.set_defaults(func=_match)
