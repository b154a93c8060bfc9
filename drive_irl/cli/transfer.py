"""``drive-irl evaluate transfer``: drive learned rewards in new traffic and compare with expert, BC and IDM."""

from __future__ import annotations

from pathlib import Path

from drive_irl.errors import DriveIRLError


def register(reg) -> None:
    p = reg.evaluate.add_parser(
        "transfer", help="closed-loop evaluation of learned rewards in a new scenario (vs expert, BC, the simulator's driver)")
    p.add_argument("--reward", required=True, help="reward JSON file(s), comma-separated (one per style)")
    p.add_argument("--scenario", required=True, help="new scenario: name (scenarios/highway/NAME.toml), sumo:NAME "
                   "(SUMO ego scenario, scenarios/sumo_transfer/NAME.toml) or TOML file")
    p.add_argument("--episodes", type=int, default=10, help="seeded episodes per driver and style (default 10)")
    p.add_argument("--out", required=True, help="report folder (report.md, PNG plots, transfer.json)")
    p.add_argument("--demos", default=None,
                   help="training demonstrations for behavioural cloning (default: the table named in the "
                        "rewards' provenance, when it exists)")
    p.add_argument("--true-style", action="append", default=[], metavar="STYLE=FILE_OR_NAME",
                   help="true reward of a style (default: the demonstrations' true weights, else the shipped style)")
    p.add_argument("--explore-episodes", type=int, default=None,
                   help="exploratory episodes for the new scenario's world models (default: the scenario's)")
    p.add_argument("--learned-model", choices=["refined", "explore"], default="refined",
                   help="world model of the learned rewards: refined with them (default) or exploration only")
    p.add_argument("--drivers", default="expert,learned,bc,default", help="subset of expert,learned,bc,default")
    p.add_argument("--seed", type=int, default=900_000, help="first traffic seed")
    p.add_argument("--workers", type=int, default=1,
                   help="dask LocalCluster worker processes for the episodes (default 1: in this process)")
    p.add_argument("--force", action="store_true", help="write into an existing, non-empty --out folder")
    p.add_argument("--trust-code", action="store_true",
                   help="allow rewards whose network is stored as TorchScript: this RUNS CODE FROM THE FILE; only "
                        "for files you trust (default: refused)")
    p.set_defaults(func=_transfer)


def _style_name(reward, path: Path) -> str:
    prov = reward.provenance or {}
    group = prov.get("group")
    if isinstance(group, dict) and group:
        return str(next(iter(group.values())))
    return str(prov.get("style") or path.stem)


def _find_demos(reward, path: Path) -> Path | None:
    data = (reward.provenance or {}).get("data")
    if not data:
        return None
    for cand in (Path(data), path.parent / data, path.parent.parent / data):
        if cand.exists() and cand.suffix in (".parquet", ".csv"):
            return cand
    return None


def _transfer(a) -> int:
    from drive_irl.evaluate.transfer import evaluate_transfer, markdown_table
    from drive_irl.reward import load_reward
    from drive_irl.schema import get_meta, read_table
    from drive_irl.sources.highway import Style, load_style
    from drive_irl.validate import check_output_dir, nonneg_int, optional, positive_int

    positive_int("--episodes", a.episodes)
    positive_int("--workers", a.workers)
    nonneg_int("--seed", a.seed)
    optional(positive_int, "--explore-episodes", a.explore_episodes)
    check_output_dir(a.out, force=a.force)
    drivers = [d for d in a.drivers.split(",") if d]
    known = ("expert", "learned", "bc", "default")
    if not drivers or any(d not in known for d in drivers):
        raise DriveIRLError(f"--drivers {a.drivers!r}: expected a comma-separated subset of {','.join(known)}")
    rewards, demos_path = {}, None
    items = [s for s in a.reward.split(",") if s]
    if not items:
        raise DriveIRLError(f"--reward {a.reward!r}: no reward file given")
    for item in items:
        path = Path(item)
        r = load_reward(path, trust_code=a.trust_code)
        name = _style_name(r, path)
        if name in rewards:
            raise DriveIRLError(f"{path}: a second reward for style '{name}'")
        rewards[name] = r
        demos_path = demos_path or _find_demos(r, path)
    if a.demos:
        demos_path = Path(a.demos)
    demos = read_table(demos_path) if demos_path else None
    truth: dict[str, Style] = {}
    meta_true = (get_meta(demos).get("true_weights") or {}) if demos is not None else {}
    for name, w in meta_true.items():
        if name in rewards and isinstance(w, dict):
            truth[name] = Style(name, {k: float(v) for k, v in w.items()})
    for spec in a.true_style:
        name, sep, src = spec.partition("=")
        if not sep:
            raise DriveIRLError(f"--true-style {spec!r}: expected STYLE=FILE_OR_NAME")
        if name not in rewards:
            raise DriveIRLError(f"--true-style {spec!r}: no reward for style '{name}' (have {sorted(rewards)})")
        st = load_style(src)
        truth[name] = Style(name, st.weights, st.description)
    print(f"evaluate transfer: {len(rewards)} reward(s) {sorted(rewards)} in scenario '{a.scenario}', "
          f"{a.episodes} episodes per driver; BC demonstrations: {demos_path or 'none (BC skipped)'}")
    from drive_irl.parallel import close_client, local_client

    client = local_client(a.workers)
    try:
        res = evaluate_transfer(rewards, a.scenario, episodes=a.episodes, out=a.out, true_styles=truth or None,
                                train_demos=demos, explore_episodes=a.explore_episodes,
                                learned_model=a.learned_model, drivers=drivers, seed=a.seed, log=print,
                                client=client)
    finally:
        close_client(client)
    print("\n".join(markdown_table(res)))
    print(f"wrote {a.out}/report.md, transfer.json and plots ({res['elapsed_s']:.0f} s)")
    return 0
