"""``drive-irl demo``, ``drive-irl collect highway`` and ``drive-irl fit``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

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
    p.add_argument("--workers", type=int, default=1,
                   help="roll the episodes out in this many local processes (default 1); same table either way")
    p.add_argument("--out", required=True, help="output table (.parquet or .csv)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output table")
    p.set_defaults(func=_collect)

    p = reg.top.add_parser("fit", help="learn rewards from a trajectory table")
    p.add_argument("--demos", required=True, help="trajectory table (.parquet or .csv)")
    p.add_argument("--group-by", default="style", help="column to group by (default style; 'none' for one group)")
    p.add_argument("--method", default="maxent", choices=["maxent", "bayesian", "deep", "sampled"],
                   help="maxent (linear, default), bayesian (posterior), deep (deep MaxEnt: an MLP reward) or "
                        "sampled (sampled-trajectory MaxEnt: candidates against the recorded traffic, no MDP; "
                        "for passive recordings)")
    p.add_argument("--test", default=None, metavar="TEST.parquet",
                   help="held-out vehicles: write per group test log-likelihoods (learned / bc / marginal; "
                        "sampled: also final displacement errors) into summary.json")
    p.add_argument("--holdout", type=float, default=None, metavar="FRAC",
                   help="instead of --test: hold out this share of the vehicles (split by vehicle with --seed)")
    p.add_argument("--horizon", type=float, default=3.0, metavar="S",
                   help="sampled: candidate horizon [s] (default 3)")
    p.add_argument("--decision-every", type=float, default=1.0, metavar="S",
                   help="sampled: seconds between a vehicle's decision points (default 1)")
    p.add_argument("--headway-clip", default="auto", metavar="S|auto",
                   help="sampled: time headways above S seconds count as S in the headway feature; 'auto' (default): "
                        "the most likely of 1, 1.5, 2, 3, 4, 6 s on the training vehicles, one for all groups")
    p.add_argument("--dynamics", default=None, help="extra trajectory table for the transition estimate")
    p.add_argument("--open-speed-ends", action="store_true",
                   help="maxent/bayesian/deep on a table without a scenario grid: open lowest and highest speed bins, "
                        "so that a recorded FASTER in the top bin (SLOWER in the bottom) still costs an acceleration; "
                        "on the SUMO motorway it orders the vTypes' speed weights but not their headway weights "
                        "(docs/real_recordings.md)")
    p.add_argument("--passive", action="store_true",
                   help="maxent on a passive recording (no exploration, no --dynamics): shorthand for --objective "
                        "visitation --closing --open-speed-ends --l2 auto (an explicit --l2 wins), the configuration "
                        "that orders the SUMO motorway's vTypes (docs/real_recordings.md)")
    p.add_argument("--closing", action="store_true",
                   help="maxent/bayesian/deep: the MDP state also says whether the vehicle is closing on its leader "
                        "(by more than 2.5 m/s), which car-following decisions depend on")
    p.add_argument("--objective", choices=("decisions", "visitation"), default="decisions",
                   help="maxent: what the weights maximise -- 'decisions' (default): the likelihood of the recorded "
                        "decisions; 'visitation': Ziebart's feature matching from each vehicle's own start, which "
                        "also credits where its states went (docs/real_recordings.md)")
    p.add_argument("--discount", type=float, default=0.9,
                   help="discount factor of the driving MDP, in (0, 1) (default 0.9, the experts' planner's)")
    p.add_argument("--l2", default=None,
                   help="L2 penalty (default 1e-3 on the linear weights; deep: 1e-2 on the network's weights); "
                        "sampled and maxent also 'auto': per group by 5-fold cross-validation over the training "
                        "vehicles")
    p.add_argument("--hidden", default="32,32", help="deep: hidden layer widths (default 32,32)")
    p.add_argument("--iterations", type=int, default=200, help="deep: at most this many L-BFGS iterations")
    p.add_argument("--prior", default=None, help="bayesian: prior spec (see irl/bayesian.py)")
    p.add_argument("--sampler", default="hmc", choices=["hmc", "nuts", "mala", "policywalk"],
                   help="bayesian: hmc (default; the library's HMC), nuts (nutpie's No-U-Turn Sampler on the same "
                        "posterior; the 'bayes' extra), mala or policywalk (Ramachandran & Amir's grid walk)")
    p.add_argument("--chains", type=int, default=2, help="bayesian: chains")
    p.add_argument("--samples", type=int, default=1000, help="bayesian: samples per chain")
    p.add_argument("--trajectory-length", type=float, default=None,
                   help="bayesian: HMC integration time (leapfrog steps = its ceiling over the step) instead of "
                        "8 steps; about 2 for posteriors over hundreds of per-state rewards")
    p.add_argument("--target-accept", type=float, default=0.75,
                   help="bayesian: HMC step-size target acceptance (raise to 0.9 if chains report divergences)")
    p.add_argument("--workers", type=int, default=0,
                   help="bayesian: run the chains in up to this many processes (default 0: one per chain, at most "
                        "the number of CPUs; 1: one after the other here); the draws are the same either way")
    p.add_argument("--seed", type=int, default=0, help="seed of the bayesian chains and the deep network's initialisation")
    p.add_argument("--out", required=True, help="output folder: one reward JSON per group + summary.json")
    p.add_argument("--force", action="store_true", help="write into an existing, non-empty --out folder")
    p.set_defaults(func=_fit)


def _demo(a) -> int:
    from drive_irl.demo import FULL, QUICK, run_demo
    from drive_irl.validate import nonneg_int

    nonneg_int("--seed", a.seed)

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
            from drive_irl.irl.bayes_arviz import require_arviz

            require_arviz()  # the posterior diagnostics come from ArviZ (the 'bayes' extra)
        except ImportError:
            bayes = False
        except DriveIRLError as exc:
            print(f"drive-irl demo: Bayesian section skipped: {exc}")
            bayes = False
    out = a.out or ("runs/demo-full" if a.full else "runs/demo")
    run_demo(out, styles=styles, seed=a.seed, transfer=transfer, bayesian=bayes, workers=a.workers,
             transfer_explore_episodes=preset["transfer_explore_episodes"],
             transfer_refine_episodes=preset["transfer_refine_episodes"], **opt)
    return 0


def _collect(a) -> int:
    from tqdm.auto import tqdm

    from drive_irl.schema import coerce, set_meta, write_table
    from drive_irl.sources.highway import (
        ExpertPolicy,
        collect_chunked,
        load_scenario,
        load_style,
        world_model,
    )
    from drive_irl.validate import check_output, nonneg_int, optional, positive_int

    out = Path(a.out)
    if out.suffix not in (".parquet", ".csv"):
        raise DriveIRLError(f"{out}: output must end in .parquet or .csv")
    positive_int("--episodes", a.episodes)
    positive_int("--workers", a.workers)
    nonneg_int("--seed", a.seed)
    optional(positive_int, "--explore-episodes", a.explore_episodes)
    check_output(out, force=a.force)
    sc = load_scenario(a.scenario)
    styles = [load_style(s) for s in a.style.split(",") if s]
    with tqdm(desc="world model", total=(a.explore_episodes or sc.explore_episodes) + 8 * len(styles)) as bar:
        model, explore_df = world_model(sc, episodes=a.explore_episodes, refine_styles=styles, progress=bar.update)
    parts = [] if a.no_dynamics else [explore_df]
    for j, st in enumerate(styles):
        with tqdm(desc=st.name, total=a.episodes) as bar:
            parts.append(collect_chunked(sc, ExpertPolicy(model, st.weights), episodes=a.episodes,
                                         seed=a.seed + 1000 * j, style=st.name, first_episode=1000 * j,
                                         progress=bar.update, workers=a.workers))
    import pandas as pd  # here, not at the top: every drive-irl command imports this module to build its parser

    df = coerce(pd.concat(parts, ignore_index=True))
    df.attrs = {}
    set_meta(df, scenario=sc.to_dict(), true_weights={st.name: st.weights for st in styles}, seed=a.seed)
    write_table(df, out, force=a.force)
    print(f"wrote {len(df)} rows ({len(styles)} style(s), {a.episodes} episodes each) to {out}")
    return 0


def _fit(a) -> int:
    from tqdm.auto import tqdm

    from drive_irl.fitting import fit_table
    from drive_irl.schema import atomic_write, read_table
    from drive_irl.serialize import jsonable
    from drive_irl.validate import (
        check_output_dir,
        finite_float,
        nonneg_int,
        optional,
        positive_float,
        positive_int,
    )

    # every option is checked before anything is read or written (a NaN --l2 used to hang the fit)
    if a.passive:
        if a.method != "maxent":
            raise DriveIRLError(f"--passive is a configuration of --method maxent, not {a.method}")
        a.objective, a.closing, a.open_speed_ends = "visitation", True, True
        a.l2 = "auto" if a.l2 is None else a.l2
    finite_float("--discount", a.discount, min=0.0, max=1.0, max_open=True)
    if a.l2 == "auto":
        if a.method not in ("sampled", "maxent"):
            raise DriveIRLError(f"--l2 auto (cross-validated) is supported for --method sampled and maxent, not "
                                f"{a.method}")
    elif a.l2 is not None:
        try:
            a.l2 = float(a.l2)
        except ValueError:
            raise DriveIRLError(f"--l2 must be a number or 'auto' (sampled, maxent), got {a.l2!r}") from None
        finite_float("--l2", a.l2, min=0.0)
    positive_int("--iterations", a.iterations)
    positive_int("--chains", a.chains)
    positive_int("--samples", a.samples)
    optional(positive_float, "--trajectory-length", a.trajectory_length)
    finite_float("--target-accept", a.target_accept, min=0.0, max=1.0, min_open=True, max_open=True)
    nonneg_int("--seed", a.seed)

    if a.open_speed_ends and a.method == "sampled":
        raise DriveIRLError("--open-speed-ends is an option of the driving MDP (--method maxent, bayesian or deep); "
                            "--method sampled has no speed grid")
    if a.closing and a.method == "sampled":
        raise DriveIRLError("--closing is an option of the driving MDP (--method maxent, bayesian or deep); "
                            "--method sampled scores time-to-collision against the recorded leaders instead")
    if a.objective != "decisions" and a.method != "maxent":
        raise DriveIRLError(f"--objective {a.objective} is an option of --method maxent, not {a.method}")
    if a.test and a.holdout is not None:
        raise DriveIRLError("give --test or --holdout, not both")
    if a.holdout is not None:
        finite_float("--holdout", a.holdout, min=0.0, max=1.0, min_open=True, max_open=True)
    finite_float("--horizon", a.horizon, min=0.0, min_open=True)
    finite_float("--decision-every", a.decision_every, min=0.0)
    if a.headway_clip != "auto":
        try:
            a.headway_clip = float(a.headway_clip)
        except ValueError:
            raise DriveIRLError(f"--headway-clip must be a number of seconds or 'auto', got {a.headway_clip!r}") from None
        finite_float("--headway-clip", a.headway_clip, min=0.0, min_open=True)
    if a.method == "bayesian" and a.sampler == "nuts":
        from drive_irl.irl.bayes_nuts import require_nutpie

        require_nutpie()  # --sampler nuts needs nutpie (the 'bayes' extra): say so before reading or writing
    if a.method == "bayesian" and a.trajectory_length is not None and a.sampler != "hmc":
        raise DriveIRLError(f"--trajectory-length is an HMC setting; --sampler is {a.sampler}")
    check_output_dir(a.out, force=a.force)
    df = read_table(a.demos)
    dyn = read_table(a.dynamics) if a.dynamics else None
    test = read_table(a.test) if a.test else None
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
        from drive_irl.irl.bayes_arviz import require_arviz

        require_arviz()  # the diagnostics and the NetCDF posterior need the 'bayes' extra: say so before any work
        if a.workers < 0:
            raise DriveIRLError(f"--workers must be >= 0 (0: one process per chain), got {a.workers}")
        import os

        workers = a.workers or max(1, min(a.chains, os.cpu_count() or 1))
        kwargs = {"chains": a.chains, "samples": a.samples, "seed": a.seed, "prior": a.prior,
                  "trajectory_length": a.trajectory_length, "target_accept": a.target_accept, "workers": workers,
                  "sampler": a.sampler}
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
    if a.method == "maxent":
        kwargs = {"objective": a.objective}
    if a.method == "sampled":
        from drive_irl.features.candidates import CandidateConfig

        kwargs = {"candidates": CandidateConfig(horizon=a.horizon, decision_every=a.decision_every,
                                                headway_clip=a.headway_clip)}
    fits, model = fit_table(df, method=a.method, group_by=group_by, dynamics=dyn, discount=a.discount, l2=l2,
                            source=str(a.demos), progress=progress, test=test, holdout=a.holdout, split_seed=a.seed,
                            open_speed_ends=a.open_speed_ends, closing=a.closing, **kwargs)
    for b in bars.values():
        b.close()
    out.mkdir(parents=True, exist_ok=True)
    summary = {"demos": str(a.demos), "method": a.method, "group_by": group_by,
               "mdp": model.describe() if model is not None else None, "groups": {}}
    if a.method == "maxent":
        summary["objective"] = a.objective
    if a.test or a.holdout is not None:
        summary["test"] = {"table": a.test} if a.test else {"holdout": a.holdout, "seed": a.seed, "split": "by vehicle"}
    for name, f in fits.items():
        safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
        if f.is_deep:
            from drive_irl.export import save_deep_reward

            save_deep_reward(f.reward, f.result.net, out / f"{safe}.json", fmt="state_dict", force=a.force)
        else:
            f.reward.save(out / f"{safe}.json", force=a.force)
        summary["groups"][name] = {"reward": f"{safe}.json", "weights": None if f.is_deep else f.reward.weight_dict(),
                                   "trajectories": f.n_trajectories, "decisions": f.n_decisions,
                                   "true_weights": f.true_weights, "cosine": f.cosine,
                                   **{k: f.extra[k] for k in ("dynamics_from", "warnings", "passive",
                                                              "unsupported_weights", "speed_check", "candidates",
                                                              "headway_clip",
                                                              "l2", "test")
                                      if k in f.extra}}
        if a.method == "bayesian" and getattr(f.result, "samples", None) is not None:
            samples = f.result.samples
            atomic_write(out / f"{safe}.samples.parquet", lambda tmp: samples.to_parquet(tmp), force=a.force)
            # the posterior as ArviZ InferenceData (draws, sample stats, per-decision log-likelihood)
            f.result.save_netcdf(out / f"{safe}.nc")
            summary["groups"][name]["posterior_netcdf"] = f"{safe}.nc"
        if f.is_deep:
            loglik = f.result.diagnostics["loglik"]
            # the network as the reward file names it: no machine-dependent resolved path
            summary["groups"][name].update(loglik=loglik, network={k: v for k, v in f.reward.network.items()
                                                                   if k != "resolved_path"})
            print(f"{name}: deep MaxEnt, log-likelihood per demonstration {loglik:.4f} "
                  f"({len(f.curve)} evaluations); network in {f.reward.network['path']}")
            continue
        if a.method == "bayesian" and getattr(f.result, "summary", None) is not None:
            bs = f.result.summary
            secs, worst = float(bs["seconds"]), bs.get("min_ess")
            per_s = f"{worst / secs:.2f}" if worst is not None and secs > 0 else "n/a"
            worst_s = f"{worst:.1f}" if worst is not None else "n/a"
            print(f"{name}: {bs['chains']} chains in {secs:.1f} s wall ({bs.get('workers', 1)} process(es)); "
                  f"worst bulk ESS {worst_s}, {per_s} effective samples per second")
            summary["groups"][name].update(wall_seconds=secs, min_ess=worst)
        cos = f"  cosine vs true {f.cosine:.3f}" if f.cosine is not None else ""
        w = ", ".join(f"{k}={v:+.2f}" for k, v in f.reward.weight_dict().items())
        print(f"{name}: {w}{cos}")
        if "test" in f.extra and "loglik_per_decision" in f.extra["test"]:
            ll = f.extra["test"]["loglik_per_decision"]
            msg = "  test loglik/decision " + ", ".join(f"{k} {v:.3f}" for k, v in ll.items())
            if "fde_m" in f.extra["test"]:
                msg += "; FDE [m] " + ", ".join(f"{k} {v:.2f}" for k, v in f.extra["test"]["fde_m"].items()
                                                if k != "horizon_s")
            print(msg)
    warned = sorted({w for f in fits.values() for w in f.extra.get("warnings", [])})
    if warned:
        summary["warnings"] = warned
        for w in warned:
            print(f"warning: {w}")
    text = json.dumps(jsonable(summary), indent=2)
    atomic_write(out / "summary.json", lambda tmp: Path(tmp).write_text(text), force=a.force)
    print(f"wrote {len(fits)} reward(s) to {out}/")
    return 0
