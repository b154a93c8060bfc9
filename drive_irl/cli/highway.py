"""``drive-irl demo``, ``drive-irl collect highway`` and ``drive-irl fit``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from drive_irl.errors import DriveIRLError


def register(reg) -> None:
    p = reg.top.add_parser(
        "demo", help="the whole loop: experts -> demonstrations -> MaxEnt IRL -> held-out -> transfer -> report",
        description="The main job, end to end: expert driver styles with known rewards drive in highway-env, MaxEnt "
                    "IRL learns each reward back from their demonstrations, the learned rewards drive the held-out "
                    "traffic seeds and a new-traffic scenario, and a report with plots is written to --out. The "
                    "quick demo (default, a few minutes on 2 cores) drives the light-traffic 'demo' scenario; --full "
                    "is the long run behind the README's tables. Options given explicitly override the preset.")
    p.add_argument("--full", action="store_true",
                   help="the long run: busy 'default' scenario, 60 training / 10 held-out episodes per style, 60 "
                        "exploratory episodes, 10 transfer episodes, Bayesian posteriors (tens of minutes)")
    p.add_argument("--out", default=None, help="run folder (default runs/demo, with --full runs/demo-full)")
    p.add_argument("--scenario", default=None,
                   help="training scenario: name (scenarios/highway/NAME.toml) or TOML file (default 'demo'; "
                        "--full: 'default')")
    p.add_argument("--styles", default="speedy,cautious,keep-right", help="comma-separated style names")
    p.add_argument("--episodes", type=int, default=None, help="training episodes per style (default 30; --full 60)")
    p.add_argument("--heldout", type=int, default=None, help="held-out episodes per style (default 5; --full 10)")
    p.add_argument("--explore-episodes", type=int, default=None,
                   help="exploratory episodes for the world model (default 30; --full 60)")
    p.add_argument("--seed", type=int, default=0,
                   help="base seed of the experts' traffic and actions (default 0; the same seed gives the same run)")
    p.add_argument("--transfer", default="dense", help="new-traffic scenario for the transfer evaluation ('' for none)")
    p.add_argument("--transfer-episodes", type=int, default=None,
                   help="seeded episodes per driver and style in the transfer scenario (default 3; --full 10)")
    p.add_argument("--bayesian", action=argparse.BooleanOptionalAction, default=None,
                   help="also sample Bayesian IRL posteriors per style (default: off; --full: on)")
    p.add_argument("--workers", type=int, default=2,
                   help="dask LocalCluster worker processes for rollouts and fits (default 2; 1: no cluster); "
                        "the results do not depend on it")
    p.set_defaults(func=_demo)

    p = reg.collect.add_parser("highway", help="roll out expert styles in highway-env")
    p.add_argument("--scenario", required=True, help="scenario name (scenarios/highway/NAME.toml) or TOML file")
    p.add_argument("--style", required=True, help="style name(s), comma-separated, or a weights .json/.toml file")
    p.add_argument("--episodes", type=int, required=True, help="episodes per style")
    p.add_argument("--seed", type=int, default=0,
                   help="traffic seed of the first episode (style j, episode i: seed + 1000 j + i; default 0)")
    p.add_argument("--explore-episodes", type=int, default=None,
                   help="exploratory episodes for the world model (default: the scenario's)")
    p.add_argument("--no-dynamics", action="store_true",
                   help="do not add the exploratory rows (style 'explore') that `fit` uses for the dynamics")
    p.add_argument("--out", required=True, help="output table (.parquet or .csv)")
    p.set_defaults(func=_collect)

    p = reg.top.add_parser("fit", help="learn rewards from a trajectory table")
    p.add_argument("--demos", required=True, help="trajectory table (.parquet or .csv)")
    p.add_argument("--group-by", default="style", help="column to group by (default style; 'none' for one group)")
    p.add_argument("--method", default="maxent", choices=["maxent", "bayesian", "deep"],
                   help="maxent (linear, default), bayesian (posterior) or deep (deep MaxEnt: an MLP reward)")
    p.add_argument("--dynamics", default=None, help="extra trajectory table for the transition estimate")
    p.add_argument("--discount", type=float, default=0.9,
                   help="discount factor of the driving MDP, in (0, 1) (default 0.9, the experts' planner's)")
    p.add_argument("--l2", type=float, default=None,
                   help="L2 penalty (default 1e-3 on the linear weights; deep: 1e-2 on the network's weights)")
    p.add_argument("--hidden", default="32,32", help="deep: hidden layer widths (default 32,32)")
    p.add_argument("--iterations", type=int, default=200, help="deep: at most this many L-BFGS iterations")
    p.add_argument("--prior", default=None, help="bayesian: prior spec (see irl/bayesian.py)")
    p.add_argument("--chains", type=int, default=2, help="bayesian: chains")
    p.add_argument("--samples", type=int, default=1000, help="bayesian: samples per chain")
    p.add_argument("--trajectory-length", type=float, default=None,
                   help="bayesian: HMC integration time (leapfrog steps = its ceiling over the step) instead of "
                        "8 steps; about 2 for posteriors over hundreds of per-state rewards")
    p.add_argument("--target-accept", type=float, default=0.75,
                   help="bayesian: HMC step-size target acceptance (raise to 0.9 if chains report divergences)")
    p.add_argument("--seed", type=int, default=0, help="seed of the bayesian chains and the deep network's initialisation")
    p.add_argument("--out", required=True, help="output folder: one reward JSON per group + summary.json")
    p.set_defaults(func=_fit)


def _demo(a) -> int:
    from drive_irl.demo import FULL, QUICK, run_demo

    preset = FULL if a.full else QUICK
    opt = {k: (getattr(a, k) if getattr(a, k) is not None else preset[k])
           for k in ("scenario", "episodes", "heldout", "explore_episodes", "transfer_episodes", "bayesian")}
    for k in ("episodes", "heldout", "explore_episodes", "transfer_episodes", "workers"):
        v = opt.get(k, getattr(a, k, None))
        if v is not None and v < 1:
            raise DriveIRLError(f"--{k.replace('_', '-')} must be >= 1, got {v}")
    styles = [s for s in a.styles.split(",") if s]
    if not styles:
        raise DriveIRLError(f"--styles: expected comma-separated style names, got {a.styles!r}")
    transfer = a.transfer or None
    if transfer:
        try:
            import drive_irl.evaluate.transfer  # noqa: F401
        except ImportError:
            print("drive-irl demo: transfer evaluation not available; skipping it")
            transfer = None
    bayes = opt.pop("bayesian")
    if bayes:
        try:
            from drive_irl.irl import bayesian  # noqa: F401

            bayes = hasattr(bayesian, "fit_bayesian")
        except ImportError:
            bayes = False
    out = a.out or ("runs/demo-full" if a.full else "runs/demo")
    run_demo(out, styles=styles, seed=a.seed, transfer=transfer, bayesian=bayes, workers=a.workers,
             transfer_explore_episodes=preset["transfer_explore_episodes"],
             transfer_refine_episodes=preset["transfer_refine_episodes"], **opt)
    return 0


def _collect(a) -> int:
    from tqdm.auto import tqdm

    from drive_irl.schema import coerce, set_meta, write_table
    from drive_irl.sources.highway import ExpertPolicy, collect, load_scenario, load_style, world_model

    out = Path(a.out)
    if out.suffix not in (".parquet", ".csv"):
        raise DriveIRLError(f"{out}: output must end in .parquet or .csv")
    if a.episodes < 1:
        raise DriveIRLError(f"--episodes must be >= 1, got {a.episodes}")
    sc = load_scenario(a.scenario)
    styles = [load_style(s) for s in a.style.split(",") if s]
    with tqdm(desc="world model", total=(a.explore_episodes or sc.explore_episodes) + 8 * len(styles)) as bar:
        model, explore_df = world_model(sc, episodes=a.explore_episodes, refine_styles=styles, progress=bar.update)
    parts = [] if a.no_dynamics else [explore_df]
    for j, st in enumerate(styles):
        with tqdm(desc=st.name, total=a.episodes) as bar:
            parts.append(collect(sc, ExpertPolicy(model, st.weights), episodes=a.episodes, seed=a.seed + 1000 * j,
                                 style=st.name, first_episode=1000 * j, progress=bar.update))
    df = coerce(pd.concat(parts, ignore_index=True))
    df.attrs = {}
    set_meta(df, scenario=sc.to_dict(), true_weights={st.name: st.weights for st in styles}, seed=a.seed)
    write_table(df, out)
    print(f"wrote {len(df)} rows ({len(styles)} style(s), {a.episodes} episodes each) to {out}")
    return 0


def _fit(a) -> int:
    from tqdm.auto import tqdm

    from drive_irl.fitting import fit_table
    from drive_irl.reward import _jsonable
    from drive_irl.schema import atomic_write, read_table

    df = read_table(a.demos)
    dyn = read_table(a.dynamics) if a.dynamics else None
    out = Path(a.out)
    group_by = None if a.group_by.lower() == "none" else a.group_by
    bars: dict[str, tqdm] = {}

    def progress(group: str, entry: dict) -> None:
        if group not in bars:
            bars[group] = tqdm(desc=f"{a.method} {group}", unit="it", leave=False)
        bars[group].update(1)
        if "loglik" in entry:
            bars[group].set_postfix(loglik=f"{entry['loglik']:.4f}")

    kwargs: dict = {}
    if a.method == "bayesian":
        kwargs = {"chains": a.chains, "samples": a.samples, "seed": a.seed, "prior": a.prior,
                  "trajectory_length": a.trajectory_length, "target_accept": a.target_accept}
    deep = a.method == "deep"
    if deep:
        try:
            hidden = tuple(int(h) for h in a.hidden.split(",") if h.strip())
        except ValueError:
            raise DriveIRLError(f"--hidden: expected comma-separated layer widths like 32,32, got {a.hidden!r}") from None
        if not hidden or min(hidden) < 1 or a.iterations < 1:
            raise DriveIRLError(f"--hidden needs widths >= 1 and --iterations >= 1; got {a.hidden!r}, {a.iterations}")
        kwargs = {"hidden": hidden, "n_iter": a.iterations, "seed": a.seed}
    l2 = a.l2 if a.l2 is not None else (1e-2 if deep else 1e-3)
    fits, model = fit_table(df, method=a.method, group_by=group_by, dynamics=dyn, discount=a.discount, l2=l2,
                            source=str(a.demos), progress=progress, **kwargs)
    for b in bars.values():
        b.close()
    out.mkdir(parents=True, exist_ok=True)
    summary = {"demos": str(a.demos), "method": a.method, "group_by": group_by, "mdp": model.describe(), "groups": {}}
    for name, f in fits.items():
        safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
        if f.is_deep:
            from drive_irl.export import save_deep_reward

            save_deep_reward(f.reward, f.result.net, out / f"{safe}.json", fmt="state_dict")
        else:
            f.reward.save(out / f"{safe}.json")
        summary["groups"][name] = {"reward": f"{safe}.json", "weights": None if f.is_deep else f.reward.weight_dict(),
                                   "trajectories": f.n_trajectories, "decisions": f.n_decisions,
                                   "true_weights": f.true_weights, "cosine": f.cosine}
        if a.method == "bayesian" and getattr(f.result, "samples", None) is not None:
            f.result.samples.to_parquet(out / f"{safe}.samples.parquet")
        if f.is_deep:
            loglik = f.result.diagnostics["loglik"]
            summary["groups"][name].update(loglik=loglik, network=f.reward.network)
            print(f"{name}: deep MaxEnt, log-likelihood per demonstration {loglik:.4f} "
                  f"({len(f.curve)} evaluations); network in {f.reward.network['path']}")
            continue
        cos = f"  cosine vs true {f.cosine:.3f}" if f.cosine is not None else ""
        w = ", ".join(f"{k}={v:+.2f}" for k, v in f.reward.weight_dict().items())
        print(f"{name}: {w}{cos}")
    text = json.dumps(_jsonable(summary), indent=2)
    atomic_write(out / "summary.json", lambda tmp: Path(tmp).write_text(text))
    print(f"wrote {len(fits)} reward(s) to {out}/")
    return 0
