"""``drive-irl export`` (reward JSON, SUMO edge weights, TorchScript) and ``drive-irl drive`` (plan with a reward file)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from drive_irl.errors import DriveIRLError


def register(reg) -> None:
    p = reg.top.add_parser("export", help="export a reward file for planners: json, sumo-weights, torchscript")
    p.add_argument("--reward", required=True, help="reward JSON (drive_irl format, any version up to this one's)")
    p.add_argument("--format", required=True, choices=["json", "sumo-weights", "torchscript", "cost-table"],
                   help="json: the reward file in this version's schema; sumo-weights: a duarouter edge-weight file of a "
                        "route reward (needs a SUMO network); "
                        "torchscript: a scripted module; cost-table: CSV of the learned cost of every turn "
                        "(from, to, cost) of a route reward on --net or --links/--turns")
    p.add_argument("--net", default=None, help="sumo-weights / cost-table: SUMO .net.xml (default: the network the reward was fitted on)")
    p.add_argument("--links", default=None, help="cost-table: link table of a table network (CSV or Parquet)")
    p.add_argument("--turns", default=None, help="cost-table: turn table of a table network")
    p.add_argument("--nodes", default=None, help="cost-table: node table of a table network")
    p.add_argument("--features", default=None, help="cost-table: feature columns (default: the reward's)")
    p.add_argument("--edge-csv", default=None, help="sumo-weights: user edge-feature CSV, when the reward uses user columns")
    p.add_argument("--begin", type=float, default=0.0, help="sumo-weights: interval begin [s]")
    p.add_argument("--end", type=float, default=1e9, help="sumo-weights: interval end [s]")
    p.add_argument("--out", required=True, help="output file")
    p.add_argument("--force", action="store_true", help="overwrite an existing output file")
    _add_trust_code(p)
    p.set_defaults(func=_export)

    p = reg.top.add_parser("drive", help="drive the highway-env ego by planning with a reward file; report driving metrics")
    p.add_argument("--reward", required=True,
                   help="reward JSON: kind 'driving' (linear or deep) or 'tabular' of the scenario's driving MDP")
    p.add_argument("--scenario", required=True, help="scenario name (scenarios/highway/NAME.toml) or TOML file")
    p.add_argument("--episodes", type=int, required=True, help="seeded episodes to drive")
    p.add_argument("--seed", type=int, default=900_000, help="first traffic seed (default 900000, the transfer evaluation's)")
    p.add_argument("--explore-episodes", type=int, default=None, help="exploratory episodes of the world model (default: the scenario's)")
    p.add_argument("--refine-episodes", type=int, default=8, help="episodes driven by the reward to refine the world model")
    p.add_argument("--world-model", choices=["refined", "explore"], default="refined",
                   help="the planner's driving MDP: from exploratory runs refined with episodes driven by the reward "
                        "(default), or from the exploratory runs only")
    p.add_argument("--true-style", default=None,
                   help="true reward for true_return: style name or weights file (default: the reward's style, if known)")
    p.add_argument("--json", default=None, help="write the result as JSON to this file")
    p.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    _add_trust_code(p)
    p.set_defaults(func=_drive)


def _add_trust_code(p) -> None:
    p.add_argument("--trust-code", action="store_true",
                   help="allow a reward whose network is stored as TorchScript: this RUNS CODE FROM THE FILE; only "
                        "for files you trust (default: refused; weights files need no trust)")


def _export(a) -> int:
    from drive_irl import export as ex
    from drive_irl.reward import load_reward
    from drive_irl.validate import check_output, finite_float

    finite_float("--begin", a.begin, min=0.0)
    finite_float("--end", a.end, min=0.0)
    if a.end <= a.begin:
        raise DriveIRLError(f"--end {a.end} must be after --begin {a.begin} [s]")
    if a.links and a.format != "cost-table":
        raise DriveIRLError(f"--links: a table network has no SUMO edges; --format {a.format} "
                            + ("needs a SUMO network (--net NET.net.xml)" if a.format == "sumo-weights"
                               else "does not take a network") + "; use --format cost-table")
    if a.format == "cost-table":
        return _cost_table(a)
    out = check_output(a.out, force=a.force)
    r = load_reward(a.reward, trust_code=a.trust_code)
    if a.format == "json":
        ex.export_json(r, out, force=a.force)
        print(f"wrote {out}")
    elif a.format == "torchscript":
        ex.export_torchscript(r, out, force=a.force)
        print(f"wrote {out} (torch.jit.load; input columns: {', '.join(ex.network_inputs(r))})")
    else:
        if r.kind != "route":  # before the network: a driving reward has none, and --net would not help
            raise DriveIRLError(f"{a.reward}: kind is '{r.kind}'; --format sumo-weights exports a 'route' reward "
                                "(from drive-irl routes fit); a driving reward exports as json or torchscript")
        net = a.net or r.provenance.get("net")
        if not net:
            raise DriveIRLError(f"{a.reward}: field 'provenance.net' does not name the network; pass --net NET.net.xml")
        if not Path(net).exists():
            raise DriveIRLError(f"{net}: no such network file (from {'--net' if a.net else 'field provenance.net'})")
        vals = ex.write_sumo_weights(r, net, out, force=a.force, begin=a.begin, end=a.end, edge_csv=a.edge_csv)
        print(f"wrote {out}: {len(vals.edges)} edges, {len(vals.internal)} internal edges; route with "
              f"duarouter -n {net} --weight-files {out} {' '.join(ex.DUAROUTER_OPTIONS)}")
        for n in vals.notes:
            print(f"note: {n}", file=sys.stderr)
    return 0


def _cost_table(a) -> int:
    """The learned cost of every turn of the network (a route reward), as CSV ``from, to, cost``."""
    import pandas as pd

    from drive_irl.cli.netargs import load_network
    from drive_irl.irl.routes import network_costs
    from drive_irl.reward import load_reward
    from drive_irl.schema import atomic_write
    from drive_irl.validate import check_output

    out = check_output(a.out, force=a.force)
    r = load_reward(a.reward, trust_code=a.trust_code)
    if r.kind != "route":
        raise DriveIRLError(f"{a.reward}: field 'kind' is {r.kind!r}; a cost table needs a 'route' reward")
    if not a.net and not a.links:
        a.net = r.provenance.get("net")
        if not a.net:
            raise DriveIRLError(f"{a.reward}: field 'provenance.net' does not name a SUMO network; pass --net or "
                                "--links/--turns")
    a.vclass, a.edge_features = None, a.edge_csv
    net = load_network(a, model=r)
    c = network_costs(r, net)
    ids = net.edge_ids
    df = pd.DataFrame({"from": [ids[i] for i in net.turn_from], "to": [ids[i] for i in net.turn_to], "cost": c})
    atomic_write(out, lambda tmp: df.to_csv(tmp, index=False), force=a.force)
    print(f"wrote {out}: {len(df)} turns, cost per turn (entering 'to' plus the turn itself)")
    return 0


def _true_weights(a, reward) -> dict | None:
    from drive_irl.sources.highway import load_style

    if a.true_style:
        return load_style(a.true_style).weights
    group = reward.provenance.get("group") or {}
    style = reward.provenance.get("style") or (group.get("style") if isinstance(group, dict) else None)
    if style:
        try:
            return load_style(style).weights
        except DriveIRLError:
            return None
    return None


def _drive(a) -> int:
    from tqdm.auto import tqdm

    from drive_irl.evaluate.metrics import closed_loop
    from drive_irl.reward import load_reward
    from drive_irl.schema import atomic_write
    from drive_irl.serialize import jsonable
    from drive_irl.validate import check_output, nonneg_int, optional, positive_int

    positive_int("--episodes", a.episodes)
    nonneg_int("--seed", a.seed)
    optional(positive_int, "--explore-episodes", a.explore_episodes)
    nonneg_int("--refine-episodes", a.refine_episodes)
    if a.json:
        check_output(a.json, force=a.force, option="--json")
    r = load_reward(a.reward, trust_code=a.trust_code)
    truth = _true_weights(a, r)
    with tqdm(desc="drive", disable=None) as bar:
        res = closed_loop(r, a.scenario, episodes=a.episodes, seed=a.seed, explore_episodes=a.explore_episodes,
                          refine_episodes=a.refine_episodes, learned_model=a.world_model, true_weights=truth,
                          name=str(a.reward), progress=bar.update)
    out = {"reward": str(a.reward), "metrics": res.metrics, "settings": res.settings,
           "episodes": res.episodes.reset_index().to_dict("records")}
    text = json.dumps(jsonable(out), indent=2)
    if a.json:
        atomic_write(a.json, lambda tmp: Path(tmp).write_text(text), force=a.force)
    m = res.metrics
    print(f"{m['episodes']} episodes of '{res.settings['scenario']}' (seeds {res.settings['seeds'][0]}.."
          f"{res.settings['seeds'][1]}): mean speed {m['mean_speed']:.2f} m/s, collision rate {m['collision_rate']:.2f}, "
          f"lane changes {m['lane_change_rate']:.2f}/min, mean time headway {m['mean_time_headway']:.2f} s, "
          f"learned return {m['learned_return']:.3f}, true return {m['true_return']:.3f}")
    if a.json:
        print(f"wrote {a.json}")
    return 0
