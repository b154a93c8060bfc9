"""The main job (``drive-irl demo`` / ``make demo``): the whole loop once, for real.

Two presets (:data:`QUICK`, :data:`FULL`): the quick demo (``make demo``, a few minutes) drives the light-traffic
``demo`` scenario, where the styles visibly differ; ``--full`` is the long run on the busy ``default`` scenario
with Bayesian posteriors, whose numbers the README's tables report. Both run every step below.

1. Estimate the scenario's world model from exploratory highway-env runs.
2. Drive the expert styles (known linear rewards) for ``episodes + heldout`` seeded episodes each.
3. Fit MaxEnt IRL per style on the training episodes (dynamics from the exploratory runs).
4. Drive the learned rewards with the experts' planner on the held-out seeds and compare feature counts with
   the held-out expert episodes (and with the expert re-driven on the same seeds: the noise floor).
5. Evaluate the learned rewards in a new-traffic scenario (:mod:`drive_irl.evaluate.transfer`).
6. Write the run folder: ``demos.parquet``, ``rewards/<style>.json``, ``summary.json``, ``report.md`` and plots
   (learned vs true weights, the experts' speed and headway per style, training curves, held-out feature counts).

Where the time goes: highway-env stepping (tens of ms per decision with 15-30 vehicles) is nearly all of it, so
every batch of episodes -- exploration, world-model refinement, experts, held-out drives, transfer -- runs in
chunks on the dask workers (:mod:`drive_irl.parallel`), and the exploratory tables are cached per scenario
(``$DRIVE_IRL_CACHE``) and shared by the expert and learned world models.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pandas as pd

from drive_irl.features.driving import DEFAULT_FEATURES, feature_counts
from drive_irl.fitting import EXPLORE_STYLE, fit_table
from drive_irl.parallel import close_client, local_client, run_calls
from drive_irl.schema import coerce, set_meta, write_table
from drive_irl.serialize import jsonable
from drive_irl.sources.highway import (
    ExpertPolicy,
    collect,
    collect_chunked,
    load_scenario,
    load_style,
    world_model,
)

__all__ = ["run_demo", "heldout_feature_error", "DEFAULT_STYLES", "QUICK", "FULL", "RHAT_MAX", "ESS_MIN"]

DEFAULT_STYLES = ("speedy", "cautious", "keep-right")

#: ``make demo``: light traffic (the styles differ visibly), a few minutes on two cores.
QUICK: dict[str, Any] = {"scenario": "demo", "episodes": 30, "heldout": 5, "explore_episodes": 30,
                         "transfer": "dense", "transfer_episodes": 3, "transfer_explore_episodes": 20,
                         "transfer_refine_episodes": 3, "bayesian": False}
#: ``drive-irl demo --full``: the README's tables (busy default scenario, more episodes, Bayesian posteriors).
FULL: dict[str, Any] = {"scenario": "default", "episodes": 60, "heldout": 10, "explore_episodes": 60,
                        "transfer": "dense", "transfer_episodes": 10, "transfer_explore_episodes": None,
                        "transfer_refine_episodes": 8, "bayesian": True}
#: A posterior is reported as a result only when every weight has split R-hat <= RHAT_MAX and bulk ESS >= ESS_MIN.
RHAT_MAX = 1.05
ESS_MIN = 100.0


def _bar(total: int, desc: str):
    from tqdm.auto import tqdm

    return tqdm(total=total, desc=desc, leave=False, dynamic_ncols=True, disable=None)  # None: off when not a tty


def heldout_feature_error(expert: pd.DataFrame, learner: pd.DataFrame, names: Sequence[str] = DEFAULT_FEATURES) -> dict[str, Any]:
    """Relative L2 error between the mean per-episode feature counts of two sets of episodes.

    ``|mu_learner - mu_expert| / |mu_expert|`` with ``mu`` the mean over episodes of the undiscounted sum of
    per-step features (:func:`drive_irl.features.driving.feature_counts`).
    """
    mu_e = feature_counts(expert, names).mean()
    mu_l = feature_counts(learner, names).mean()
    err = float(np.linalg.norm(mu_l - mu_e) / max(np.linalg.norm(mu_e), 1e-12))
    return {"rel_error": err, "expert": mu_e.to_dict(), "learner": mu_l.to_dict()}


def _atomic_dir(out: Path):
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    return tmp


def _publish(tmp: Path, out: Path) -> None:
    old = None
    if out.exists():
        old = out.with_name(f".{out.name}.old-{os.getpid()}")
        os.replace(out, old)
    os.replace(tmp, out)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def run_demo(
    out: str | os.PathLike = "runs/demo",
    *,
    scenario: str = QUICK["scenario"],
    styles: Sequence[str] = DEFAULT_STYLES,
    episodes: int = QUICK["episodes"],
    heldout: int = QUICK["heldout"],
    explore_episodes: int = QUICK["explore_episodes"],
    seed: int = 0,
    l2: float = 1e-4,
    transfer: str | None = None,
    transfer_episodes: int = QUICK["transfer_episodes"],
    transfer_explore_episodes: int | None = QUICK["transfer_explore_episodes"],
    transfer_refine_episodes: int = QUICK["transfer_refine_episodes"],
    bayesian: bool = False,
    workers: int = 2,
    log=print,
) -> dict[str, Any]:
    """Run the demo and write its folder atomically; return ``summary.json``'s content.

    The defaults are the quick demo's (:data:`QUICK`) without transfer and Bayesian steps; ``run_demo(out,
    **FULL)`` is the full run.

    Parameters
    ----------
    out : path
        Run folder (replaced when the run succeeds; left untouched when it fails).
    episodes, heldout : int
        Training and held-out episodes per style.
    explore_episodes : int
        Exploratory episodes for the world model.
    transfer : str, optional
        A new-traffic scenario to evaluate the learned rewards on (needs :mod:`drive_irl.evaluate.transfer`).
    transfer_episodes, transfer_explore_episodes, transfer_refine_episodes : int
        Episodes per driver and style in the transfer scenario; exploratory episodes of its world models
        (``None``: the scenario's own); episodes per style refining them.
    bayesian : bool
        Also sample Bayesian IRL posteriors per style (HMC with an integration time of 2 posterior sd); the
        report flags any posterior whose R-hat exceeds :data:`RHAT_MAX` or whose ESS is below :data:`ESS_MIN`.
    workers : int
        Worker processes of a dask.distributed LocalCluster for the rollouts, the Bayesian fits and the transfer
        evaluation (1, or dask not installed: everything in this process). The results do not depend on it:
        every episode is seeded on its own.
    """
    t0 = time.time()
    out = Path(out)
    sc = load_scenario(scenario)
    sts = [load_style(s) for s in styles]
    tmp = _atomic_dir(out)
    client = local_client(workers)
    try:
        if client is not None:
            log(f"      dask LocalCluster with {workers} worker processes")
        log(f"[1/5] world model of scenario '{sc.name}' ({explore_episodes} exploratory episodes + refinement)")
        bar = _bar(explore_episodes + 8 * len(sts), "explore")
        model, explore_df = world_model(sc, episodes=explore_episodes, refine_styles=sts, progress=bar.update,
                                        client=client)
        bar.close()
        log(f"      {len(explore_df)} rows, {int(model.counts.sum())} transitions, {len(model.unseen)} states never seen")

        log(f"[2/5] experts: {len(sts)} styles x {episodes + heldout} episodes")
        parts, heldout_parts = [], {}
        base = seed * 100_000
        for j, st in enumerate(sts):
            bar = _bar(episodes + heldout, st.name)
            df = collect_chunked(sc, ExpertPolicy(model, st.weights), episodes=episodes + heldout,
                                 seed=base + 1000 * j, style=st.name, first_episode=1000 * j, progress=bar.update,
                                 client=client)
            bar.close()
            cut = df["episode"] < 1000 * j + episodes
            parts.append(df[cut])
            heldout_parts[st.name] = df[~cut]
        train = coerce(pd.concat([explore_df] + parts, ignore_index=True))
        train.attrs = {}
        set_meta(train, scenario=sc.to_dict(), true_weights={st.name: st.weights for st in sts},
                 seed=seed, note="rows of style 'explore' are exploratory runs for the dynamics")
        write_table(train, tmp / "demos.parquet")
        held = coerce(pd.concat(list(heldout_parts.values()), ignore_index=True))
        held.attrs = {}
        set_meta(held, scenario=sc.to_dict(), true_weights={st.name: st.weights for st in sts})
        write_table(held, tmp / "heldout.parquet")

        log("[3/5] MaxEnt IRL per style")
        fits, _ = fit_table(train, method="maxent", group_by="style", l2=l2, source="demos.parquet", model=model)
        (tmp / "rewards").mkdir()
        for name, f in fits.items():
            f.reward.provenance["data"] = "demos.parquet"
            f.reward.save(tmp / "rewards" / f"{name}.json")

        log("[4/5] learned rewards driven on the held-out seeds")
        summary: dict[str, Any] = {"scenario": sc.to_dict(), "styles": {}, "settings": {
            "episodes": episodes, "heldout": heldout, "explore_episodes": explore_episodes, "seed": seed, "l2": l2,
            "discount": model.mdp.discount, "features": list(model.feature_names), "transfer": transfer,
            "transfer_episodes": transfer_episodes, "bayesian": bayesian, "workers": workers}}
        rollouts = {}
        calls = []
        for j, st in enumerate(sts):
            hseed = base + 1000 * j + episodes
            calls.append(dict(scenario=sc, policy=ExpertPolicy(model, fits[st.name].reward.weights), episodes=heldout,
                              seed=hseed, style=f"{st.name} (learned)"))
            # the same expert, the same traffic seeds, other action draws: how close two expert runs are
            calls.append(dict(scenario=sc, policy=ExpertPolicy(model, st.weights), episodes=heldout, seed=hseed,
                              style=f"{st.name} (expert rerun)", action_seed=1))
        bar = _bar(len(calls) * heldout, "held-out")
        driven = run_calls(collect, calls, client, done=lambda i: bar.update(heldout))
        bar.close()
        for j, st in enumerate(sts):
            f = fits[st.name]
            learner, floor = driven[2 * j], driven[2 * j + 1]
            err = heldout_feature_error(heldout_parts[st.name], learner, model.feature_names)
            err_floor = heldout_feature_error(heldout_parts[st.name], floor, model.feature_names)
            rollouts[st.name] = learner
            summary["styles"][st.name] = {
                "true_weights": st.weights,
                "learned_weights": f.reward.weight_dict(),
                "cosine": f.cosine,
                "feature_count_rel_error": err["rel_error"],
                "feature_count_rel_error_expert_rerun": err_floor["rel_error"],
                "heldout_feature_counts": {"expert": err["expert"], "learned": err["learner"]},
                "train_trajectories": f.n_trajectories,
                "train_decisions": f.n_decisions,
                "iterations": len(f.curve),
                "heldout_crash_rate": {"expert": float(heldout_parts[st.name].groupby("episode")["crashed"].any().mean()),
                                       "learned": float(learner.groupby("episode")["crashed"].any().mean())},
                "behaviour": {"expert": _behaviour(parts[j]), "learned (held-out)": _behaviour(learner)},
            }

        if bayesian:
            log("      Bayesian IRL posteriors per style")
            summary["bayesian"] = _bayesian_section(train, model, tmp, client)

        if transfer:
            log(f"[5/5] transfer to new traffic: scenario '{transfer}'")
            from drive_irl.evaluate import transfer as tr

            res = tr.evaluate_transfer({n: fits[n].reward for n in fits}, transfer, episodes=transfer_episodes,
                                       out=tmp / "transfer", true_styles={st.name: st for st in sts},
                                       train_demos=train, client=client, explore_episodes=transfer_explore_episodes,
                                       refine_episodes=transfer_refine_episodes)
            summary["transfer"] = {"scenario": transfer, "summary": res.get("summary", res)}
        else:
            log("[5/5] (no transfer scenario)")

        summary["elapsed_s"] = round(time.time() - t0, 1)
        (tmp / "summary.json").write_text(json.dumps(jsonable(summary), indent=2))
        _write_report(tmp, summary, fits, parts, rollouts)
        _publish(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    finally:
        close_client(client)
    el = summary["elapsed_s"]
    log(f"done in {el:.0f} s ({int(el // 60)} min {el % 60:02.0f} s); report: {out / 'report.md'}")
    return summary


def _thw(df: pd.DataFrame) -> np.ndarray:
    """Time headway [s] per row, ``gap / speed`` clipped to [0, 4] s (4 s without a leader), as the feature."""
    from drive_irl.features.driving import HEADWAY_CLIP

    speed = df["speed"].to_numpy(dtype=float)
    gap = df["gap"].to_numpy(dtype=float, na_value=np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        thw = np.where(np.isnan(gap), HEADWAY_CLIP, gap / np.maximum(speed, 0.1))
    return np.clip(thw, 0.0, HEADWAY_CLIP)


def _behaviour(df: pd.DataFrame) -> dict[str, float]:
    """What distinguishes the styles on the road: speed [m/s], time headway [s], lane, lane changes, crashes."""
    acted = df[df["action"].notna()]
    return {"mean_speed": float(df["speed"].mean()), "speed_p90": float(df["speed"].quantile(0.9)),
            "mean_time_headway": float(_thw(df).mean()),
            "right_lane_share": float((df["lane"].astype(float) == 0).mean()),
            "lane_changes_per_episode": float(acted["action"].isin(["LANE_LEFT", "LANE_RIGHT"]).sum()
                                              / max(df["episode"].nunique(), 1)),
            "crash_rate": float(df.groupby("episode")["crashed"].any().mean())}


def _bayesian_section(train: pd.DataFrame, model, tmp: Path, client: Any = None) -> dict[str, Any]:
    # one fit per style, as fit_table(group_by="style") would do them, but side by side on the workers
    styles = sorted(str(s) for s in train["style"].unique() if s != EXPLORE_STYLE)
    calls = [dict(df=train[train["style"].astype(str) == s], method="bayesian", group_by="style",
                  source="demos.parquet", model=model, chains=2, samples=300,
                  # an integration time of 2 posterior sd (not 8 fixed leapfrog steps) mixes these posteriors
                  # (bench/bayes_mixing.py); 0.9 acceptance avoids divergences in the collision direction
                  trajectory_length=2.0, target_accept=0.9) for s in styles]
    fits = {}
    for part, _ in run_calls(fit_table, calls, client):
        fits.update(part)
    (tmp / "rewards_bayesian").mkdir()
    out = {}
    for name, f in fits.items():
        f.reward.save(tmp / "rewards_bayesian" / f"{name}.json")
        out[name] = {"posterior": f.reward.posterior, "cosine_mean": f.cosine}
        if getattr(f.result, "samples", None) is not None:
            f.result.samples.to_parquet(tmp / "rewards_bayesian" / f"{name}.samples.parquet")
    return out


def _num(v: Any, digits: int = 2) -> str:
    """A number for the report, or '-' when missing (the report must never fail a finished run)."""
    try:
        return f"{float(v):.{digits}f}"
    except (TypeError, ValueError):
        return "-"


def _legend_above(ax, ncol: int = 2) -> None:
    """A legend above the axes, outside them, so that it never covers a bar."""
    ax.legend(loc="lower left", bbox_to_anchor=(0.0, 1.10), ncol=ncol, frameon=False, fontsize="small")


def _converged(post: dict) -> bool:
    rh, es = post.get("max_rhat"), post.get("min_ess")
    return rh is not None and es is not None and float(rh) <= RHAT_MAX and float(es) >= ESS_MIN


def _write_report(tmp: Path, summary: dict, fits, expert_parts, rollouts) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = summary["settings"]["features"]
    styles = list(summary["styles"])
    # learned vs true weights (normalised: rewards are identifiable up to scale only)
    fig, axes = plt.subplots(1, len(styles), figsize=(4.2 * len(styles), 3.8), sharey=True)
    axes = np.atleast_1d(axes)
    x = np.arange(len(names))
    for ax, s in zip(axes, styles):
        d = summary["styles"][s]
        tw = np.array([d["true_weights"].get(n, 0.0) for n in names])
        lw = np.array([d["learned_weights"][n] for n in names])
        ax.bar(x - 0.2, tw / np.linalg.norm(tw), 0.4, label="true")
        ax.bar(x + 0.2, lw / np.linalg.norm(lw), 0.4, label="learned")
        ax.set_xticks(x, names, rotation=45, ha="right")
        ax.set_title(f"{s}: cosine {d['cosine']:.3f}")
        ax.axhline(0, color="k", lw=0.5)
    axes[0].set_ylabel("weight / |weights|")
    _legend_above(axes[0])
    fig.tight_layout()
    fig.savefig(tmp / "weights.png", dpi=100)
    plt.close(fig)
    # what differs between the styles on the road: the expert demonstrations' speed and time headway
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.4))
    for s, df in zip(styles, expert_parts):
        b = summary["styles"][s]["behaviour"]["expert"]
        a1.hist(df["speed"].to_numpy(float), bins=np.linspace(10, 40, 31), histtype="step", lw=2, density=True,
                label=f"{s} (mean {b['mean_speed']:.1f} m/s)")
        a2.hist(_thw(df), bins=np.linspace(0, 4, 17), histtype="step", lw=2, density=True,
                label=f"{s} (mean {b['mean_time_headway']:.2f} s)")
    a1.set_xlabel("speed [m/s]")
    a2.set_xlabel("time headway [s] (4 = no leader within 200 m)")
    a1.set_ylabel("density (expert demonstrations)")
    _legend_above(a1, ncol=1)
    _legend_above(a2, ncol=1)
    fig.tight_layout()
    fig.savefig(tmp / "behaviour.png", dpi=100)
    plt.close(fig)
    # training curves
    fig, ax = plt.subplots(figsize=(5, 3.4))
    for s in styles:
        c = fits[s].curve
        ax.plot([e["iteration"] for e in c], [e["loglik"] for e in c], label=s)
    ax.set_xlabel("L-BFGS iteration")
    ax.set_ylabel("log-likelihood per demonstration")
    ax.legend()
    fig.tight_layout()
    fig.savefig(tmp / "training.png", dpi=100)
    plt.close(fig)
    # feature counts expert vs learned on held-out seeds
    fig, axes = plt.subplots(1, len(styles), figsize=(4.2 * len(styles), 3.8), sharey=True)
    axes = np.atleast_1d(axes)
    for ax, s in zip(axes, styles):
        fc = summary["styles"][s]["heldout_feature_counts"]
        ax.bar(x - 0.2, [fc["expert"][n] for n in names], 0.4, label="expert (held-out)")
        ax.bar(x + 0.2, [fc["learned"][n] for n in names], 0.4, label="learned reward")
        ax.set_xticks(x, names, rotation=45, ha="right")
        ax.set_title(f"{s}: rel. error {summary['styles'][s]['feature_count_rel_error']:.3f}")
    axes[0].set_ylabel("feature count per episode")
    _legend_above(axes[0])
    fig.tight_layout()
    fig.savefig(tmp / "feature_counts.png", dpi=100)
    plt.close(fig)

    st = summary["settings"]
    lines = [
        "# drive_irl demo report", "",
        f"Scenario `{summary['scenario']['name']}` ({summary['scenario']['env_id']}, config "
        f"`{json.dumps(summary['scenario']['config'])}`); {st['episodes']} training and "
        f"{st['heldout']} held-out episodes per style; MaxEnt IRL (discount "
        f"{st['discount']}, L2 {st['l2']}). Elapsed {summary['elapsed_s']:.0f} s.", "",
        "| style | cosine(learned, true) | held-out feature-count rel. error | expert re-run (noise floor) | crash rate expert / learned |",
        "|---|---|---|---|---|",
    ]
    for s in styles:
        d = summary["styles"][s]
        cr = d["heldout_crash_rate"]
        lines.append(f"| {s} | {d['cosine']:.3f} | {d['feature_count_rel_error']:.3f} | "
                     f"{d['feature_count_rel_error_expert_rerun']:.3f} | {cr['expert']:.2f} / {cr['learned']:.2f} |")
    lines += ["", "## How the styles drive", "",
              "The expert demonstrations (training episodes) and the learned rewards driven on the held-out seeds:", "",
              "| style | driver | mean speed [m/s] | 90th pct speed [m/s] | mean time headway [s] | share in right lane "
              "| lane changes per episode | crash rate |", "|---|---|---|---|---|---|---|---|"]
    for s in styles:
        for who, b in summary["styles"][s]["behaviour"].items():
            lines.append(f"| {s} | {who} | {b['mean_speed']:.1f} | {b['speed_p90']:.1f} | {b['mean_time_headway']:.2f} | "
                         f"{b['right_lane_share']:.2f} | {b['lane_changes_per_episode']:.1f} | {b['crash_rate']:.2f} |")
    lines += ["", "![speed and headway per style](behaviour.png)", ""]
    lines += ["## Weights", "", "| style | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for s in styles:
        d = summary["styles"][s]
        lines.append(f"| {s} (true) | " + " | ".join(f"{d['true_weights'].get(n, 0.0):.2f}" for n in names) + " |")
        lines.append(f"| {s} (learned) | " + " | ".join(f"{d['learned_weights'][n]:.2f}" for n in names) + " |")
    lines += ["", "![weights](weights.png)", "", "![training curves](training.png)", "",
              "![feature counts](feature_counts.png)", ""]
    if "bayesian" in summary:
        lines += _bayesian_lines(summary)
    if "transfer" in summary:
        lines += ["## Transfer to new traffic", "", f"See [transfer/report.md](transfer/report.md) (scenario "
                  f"`{summary['transfer']['scenario']}`).", ""]
    (tmp / "report.md").write_text("\n".join(lines))


def _bayesian_lines(summary: dict) -> list[str]:
    lines = ["## Bayesian IRL posteriors", "",
             "Likelihood: Boltzmann over the optimal Q (Ramachandran & Amir 2007) with the demonstrator's confidence "
             "alpha inferred, prior N(0, 1) per weight. Under this likelihood only alpha x theta is identified: the data "
             "fix the product, the N(0, 1) prior fixes the scale of theta, so raw posterior means sit on the prior's "
             "scale, not the true weights' (the experts plan with the true weights at temperature 1). Compare "
             "directions: the normalised posterior mean (mean of theta / |theta|) against the normalised true weights. "
             f"A posterior is shown as a result only when every weight has split R-hat <= {RHAT_MAX} and bulk ESS >= "
             f"{ESS_MIN:.0f}.", ""]
    for s, d in summary["bayesian"].items():
        post = d.get("posterior") or {}
        ws = post.get("weights") or {}
        ok = _converged(post)
        diag = f"max R-hat {_num(post.get('max_rhat'), 3)}, min ESS {_num(post.get('min_ess'), 0)}"
        if not ok:
            lines += [f"- **{s}: WARNING - not converged ({diag}); the draws below are not a result.** "
                      "Run longer (`drive-irl fit --method bayesian --samples 2000 --trajectory-length 2`).", ""]
        else:
            lines += [f"- **{s}**: converged ({diag}); cosine(posterior mean, true) {_num(d.get('cosine_mean'), 3)}", ""]
        if ws:
            true = summary["styles"].get(s, {}).get("true_weights", {})
            tn = float(np.linalg.norm([true.get(n, 0.0) for n in ws])) or 1.0
            unit = post.get("normalised_mean") or {}
            lines.append("  | feature | true / norm | normalised posterior mean | true | posterior mean | 90% interval |")
            lines.append("  |---|---|---|---|---|---|")
            for n, v in ws.items():
                lines.append(f"  | {n} | {true.get(n, 0.0) / tn:.2f} | {_num(unit.get(n))} | {true.get(n, 0.0):.2f} | "
                             f"{_num(v.get('mean'))} | [{_num(v.get('lo'))}, {_num(v.get('hi'))}] |")
            a = post.get("alpha_times_norm") or {}
            if a:
                lines.append(f"\n  alpha x |theta| posterior mean {_num(a.get('mean'))} (|true weights| {tn:.2f})")
            lines.append("")
    return lines
