"""The classic IRL experiments, reproduced: each runner returns a JSON-able results dict and writes figures.

``drive-irl reproduce NAME --out DIR`` (``drive_irl/cli/reproduce.py``) is a thin wrapper around
:func:`run_experiment`; an analyst can call the same functions from Python or a notebook.

* ``gridworld-lp`` -- Ng & Russell (2000), the seeds' figure: LP IRL on the 5x5 gridworld with lambda = 0 and
  1.05, plus a lambda sweep at two discounts and the large-state and trajectory variants on a macrocell world.
* ``objectworld`` / ``binaryworld`` -- Levine et al. (2011) / Wulfmeier et al. (2015): EVD against the number
  of demonstrations for linear and deep MaxEnt, on the training map and on new random maps (transfer).
* ``apprenticeship`` -- Abbeel & Ng (2004): max-margin and projection on a macrocell gridworld; the distance
  between the mixture's and the expert's feature expectations against iterations.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.schema import atomic_write
from drive_irl.serialize import jsonable

__all__ = [
    "DEEP_L2",
    "EXPERIMENTS",
    "default_settings",
    "format_table",
    "run_apprenticeship",
    "run_evd_curve",
    "run_experiment",
    "run_gridworld_lp",
]


def _corr(a: np.ndarray, b: np.ndarray) -> float:
    if np.std(a) == 0 or np.std(b) == 0:
        return 0.0
    return float(np.corrcoef(a, b)[0, 1])


def _savefig(fig: Any, path: Path) -> str:
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=110, bbox_inches="tight"))
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path.name


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# ------------------------------------------------------------------------------------------ gridworld-lp
def run_gridworld_lp(out: Path | None, *, discount: float = 0.2, lambdas: tuple[float, float] = (0.0, 1.05),
                     size: int = 5, r_max: float = 1.0, quick: bool = False, **_: Any) -> dict[str, Any]:
    """LP IRL on Ng & Russell's gridworld (see the module docstring)."""
    from drive_irl.irl.lp import fit_lp, fit_lp_large, fit_lp_trajectories
    from drive_irl.testbeds import gridworld, macrocell_world

    world = gridworld(size, discount=discount)
    pol = world.optimal_policy()
    rewards, corr = {}, {}
    for lam in lambdas:
        res = fit_lp(world.mdp, pol, lam=lam, r_max=r_max)
        rewards[str(lam)] = res.r
        corr[str(lam)] = _corr(res.r, world.true_reward)
    sweep: dict[str, list[dict[str, float]]] = {}
    grid = np.round(np.linspace(0, 5, 6 if quick else 21), 3)
    for g in sorted({discount, 0.9}):
        w = gridworld(size, discount=g)
        p = w.optimal_policy()
        sweep[str(g)] = [{"lam": float(lam), "corr": _corr(fit_lp(w.mdp, p, lam=float(lam), r_max=r_max).r, w.true_reward)}
                         for lam in grid]
    # the large-state (sampled states, linear basis) and trajectory variants on a macrocell world
    mw = macrocell_world(16, cell=4, seed=1, discount=0.9)
    zero = mw.evd(np.zeros(mw.n_states))
    large = fit_lp_large(mw.mdp, mw.optimal_policy(), n_samples=100, seed=0)
    demos = mw.demonstrations(50 if quick else 200, 30, seed=0, random_action=0.0)
    traj = fit_lp_trajectories(mw.mdp, demos, max_iter=30)
    variants = {
        "world": "macrocell 16x16, 16 macrocells of 4x4, discount 0.9, 30% random moves",
        "evd_zero_reward": zero,
        "large": {"n_samples": 100, "corr": _corr(large.r, mw.true_reward), "evd": mw.evd(large.r),
                  "violated": large.diagnostics["violated"]},
        "trajectories": {"n_demos": len(demos), "length": 30, "corr": _corr(traj.r, mw.true_reward),
                         "evd": mw.evd(traj.r), "iterations": traj.diagnostics["iterations"],
                         "n_candidates": traj.diagnostics["n_candidates"]},
    }
    results = {"experiment": "gridworld-lp",
               "settings": {"size": size, "discount": discount, "noise": 0.3, "r_max": r_max, "lambdas": list(lambdas)},
               "true_reward": world.true_reward, "rewards": rewards, "correlation": corr, "lambda_sweep": sweep,
               "variants": variants, "figures": []}
    if out is not None:
        plt = _plt()
        fig, axes = plt.subplots(1, len(lambdas) + 2, figsize=(4 * (len(lambdas) + 2), 3.6))
        panels = [("true reward", world.true_reward)] + [(f"LP IRL, lambda = {lam}", rewards[str(lam)]) for lam in lambdas]
        for ax, (title, r) in zip(axes, panels):
            im = ax.imshow(np.asarray(r).reshape(size, size), origin="lower", cmap="viridis", vmin=-r_max, vmax=r_max)
            ax.set_title(title)
            ax.set_xticks([])
            ax.set_yticks([])
        fig.colorbar(im, ax=axes[:-1].tolist(), shrink=0.8)
        ax = axes[-1]
        for g, pts in sweep.items():
            ax.plot([p["lam"] for p in pts], [p["corr"] for p in pts], marker=".", label=f"discount {g}")
        ax.set_xlabel("lambda")
        ax.set_ylabel("corr(recovered, true)")
        ax.legend()
        ax.set_title("L1 penalty sweep")
        results["figures"].append(_savefig(fig, out / "gridworld_lp.png"))
    return results


# ----------------------------------------------------------------------------------- objectworld / binaryworld
def _world(name: str, size: int, seed: int, n_objects: int, reward_distance: str = "euclidean"):
    from drive_irl.testbeds import binaryworld, objectworld

    if name == "objectworld":
        return objectworld(size, seed=seed, n_objects=n_objects, reward_distance=reward_distance)
    return binaryworld(size, seed=seed)


#: The testbed demonstrators of :func:`run_evd_curve`.
EXPERTS = ("eps-greedy", "optimal", "soft")

#: Deep MaxEnt L2 weight per demonstrator and world for L-BFGS, chosen on the tuning map (seed 7) by
#: ``bench/bench_deep_tuning.py [--expert optimal]``; the soft (diagnostic) expert uses the eps-greedy choice.
#: ``objectworld-discrete``: deep MaxEnt on Objectworld's discrete features (``--objectworld-features discrete``).
_DEEP_L2_EPS = {"binaryworld": 0.1, "objectworld": 0.1, "objectworld-discrete": 0.3}
DEEP_L2 = {"eps-greedy": _DEEP_L2_EPS, "soft": _DEEP_L2_EPS,
           "optimal": {"binaryworld": 0.003, "objectworld": 0.01, "objectworld-discrete": 0.003}}


def run_evd_curve(
    out: Path | None,
    *,
    name: str,
    size: int = 32,
    ns: tuple[int, ...] = (4, 8, 16, 32, 64, 128),
    seeds: int = 3,
    length: int = 16,
    n_transfer: int = 2,
    n_objects: int = 64,
    deep_iter: int = 200,
    deep_hidden: tuple[int, ...] = (64, 64),
    deep_lr: float = 1e-2,
    deep_weight_decay: float | None = None,
    deep_optimizer: str = "lbfgs",
    deep_step_weights: str = "discounted",
    expert: str = "eps-greedy",
    expert_scale: float = 5.0,
    reward_distance: str = "euclidean",
    linear_l2: float = 1e-2,
    linear_iter: int = 200,
    linear_features: str | None = None,
    deep_features: str | None = None,
    progress: Callable[[str], None] | None = None,
    **_: Any,
) -> dict[str, Any]:
    """EVD against the number of demonstrations, linear vs deep MaxEnt, training and transfer maps.

    For each seed: a random map, ``max(ns)`` demonstrations of ``length`` steps (the first N are used for each
    N, so the sets are nested), ``n_transfer`` new random maps. Linear MaxEnt (L-BFGS, L2 ``linear_l2``) and
    deep MaxEnt (MLP ``deep_hidden``, at most ``deep_iter`` L-BFGS iterations with L2 ``deep_weight_decay``, by
    default :data:`DEEP_L2` of the world; or ``deep_optimizer="adam"``: AdamW steps) are fitted on the training
    map; the linear weights and the network are applied to each new map's features for the transfer EVD.

    ``expert="eps-greedy"``: the optimal action, a uniformly random one with probability 0.3 (the action taken
    is recorded), on top of the world's 30 % random moves. ``expert="optimal"``: the optimal action at every
    step, the world's determinism 0.7 alone randomising 30 % of the moves -- the demonstrator of Levine's
    toolkit (``sampleexamples`` with a standard MDP), which the papers' experiments used. ``expert="soft"``:
    actions from the soft-optimal (Boltzmann) policy of ``expert_scale`` x the true reward, the expert MaxEnt
    models (the toolkit's linear-MDP option, with R_SCALE = 5) -- a diagnostic. EVD is always in units of the
    unscaled true reward. The deep L2 default is tuned per demonstrator (:data:`DEEP_L2`). ``reward_distance``:
    Objectworld's reward distance (see :func:`~drive_irl.testbeds.objectworld`).

    Returns ``results["evd"][method][split][N]`` (mean over seeds; transfer also over maps) and the per-seed
    values in ``results["evd_seeds"]``.
    """
    import torch

    from drive_irl.irl.deep import fit_deep_maxent
    from drive_irl.irl.maxent import Demonstrations, fit_maxent

    if name not in ("objectworld", "binaryworld"):
        raise DriveIRLError(f"run_evd_curve: unknown world {name!r}")
    if expert not in EXPERTS:
        raise DriveIRLError(f"run_evd_curve: expert must be one of {', '.join(EXPERTS)}, got {expert!r}")
    random_action = {"eps-greedy": 0.3, "optimal": 0.0, "soft": None}[expert]
    lin_f = linear_features or ("discrete" if name == "objectworld" else "bits")
    default_deep_f = "continuous" if name == "objectworld" else "bits"
    deep_f = deep_features or default_deep_f
    allowed = ("continuous", "discrete") if name == "objectworld" else ("bits",)
    for what, f in (("linear_features", lin_f), ("deep_features", deep_f)):
        if f not in allowed:
            raise DriveIRLError(f"run_evd_curve: {what} for {name} must be one of {', '.join(allowed)}, got {f!r}")
    if deep_weight_decay is None:
        key = name if deep_f == default_deep_f else f"{name}-{deep_f}"
        deep_weight_decay = DEEP_L2[expert][key] if deep_optimizer == "lbfgs" else 1e-4
    ns = tuple(sorted(int(n) for n in ns))
    per: dict[str, dict[str, dict[int, list[float]]]] = {
        m: {s: {n: [] for n in ns} for s in ("train", "transfer")} for m in ("linear", "deep")}
    zero_evd: dict[str, list[float]] = {"train": [], "transfer": []}
    timing = {"linear": 0.0, "deep": 0.0}
    example: dict[str, Any] = {}
    for seed in range(seeds):
        world = _world(name, size, seed, n_objects, reward_distance)
        others = [world.new_map(10_000 + 10 * seed + j) for j in range(n_transfer)]
        zero_evd["train"].append(world.evd(np.zeros(world.n_states)))
        zero_evd["transfer"] += [o.evd(np.zeros(o.n_states)) for o in others]
        policy = world.soft_optimal_policy(expert_scale) if expert == "soft" else None
        all_demos = world.demonstrations(max(ns), length, seed=100 + seed, policy=policy,
                                         random_action=random_action or 0.0)
        lin_mdp, deep_mdp = world.mdp_with(lin_f), world.mdp_with(deep_f)
        for n in ns:
            demos = Demonstrations(all_demos.states[:n], all_demos.actions[:n])
            t0 = time.perf_counter()
            lin = fit_maxent(lin_mdp, demos, l2=linear_l2, max_iter=linear_iter, kind="tabular")
            timing["linear"] += time.perf_counter() - t0
            theta = lin.weights
            per["linear"]["train"][n].append(world.evd(world.features[lin_f] @ theta))
            per["linear"]["transfer"][n].append(float(np.mean([o.evd(o.features[lin_f] @ theta) for o in others])))
            t0 = time.perf_counter()
            deep = fit_deep_maxent(deep_mdp, demos, hidden=deep_hidden, lr=deep_lr, weight_decay=deep_weight_decay,
                                   n_iter=deep_iter, seed=seed, optimizer=deep_optimizer,
                                   step_weights=deep_step_weights)
            timing["deep"] += time.perf_counter() - t0
            per["deep"]["train"][n].append(world.evd(deep.r[:, 0]))
            per["deep"]["transfer"][n].append(float(np.mean([o.evd(deep.net.reward(o.features[deep_f])) for o in others])))
            if progress is not None:
                progress(f"{name} seed {seed} N={n}: linear {per['linear']['train'][n][-1]:.3f} / "
                         f"{per['linear']['transfer'][n][-1]:.3f}, deep {per['deep']['train'][n][-1]:.3f} / "
                         f"{per['deep']['transfer'][n][-1]:.3f} (train / transfer EVD)")
            if seed == 0 and n == max(ns):
                example = {"true": world.true_reward, "linear": world.features[lin_f] @ theta, "deep": deep.r[:, 0]}
    evd = {m: {s: {str(n): float(np.mean(v)) for n, v in d.items()} for s, d in sd.items()} for m, sd in per.items()}
    evd_sd = {m: {s: {str(n): float(np.std(v)) for n, v in d.items()} for s, d in sd.items()} for m, sd in per.items()}
    results = {
        "experiment": name,
        "settings": {"size": size, "ns": list(ns), "seeds": seeds, "length": length, "n_transfer": n_transfer,
                     "n_objects": n_objects if name == "objectworld" else None, "discount": 0.9, "determinism": 0.7,
                     "random_action": random_action, "expert": expert,
                     "expert_scale": expert_scale if expert == "soft" else None,
                     "reward_distance": reward_distance if name == "objectworld" else None, "linear": {"features": lin_f, "l2": linear_l2, "max_iter": linear_iter},
                     "deep": {"features": deep_f, "hidden": list(deep_hidden), "lr": deep_lr,
                              "weight_decay": deep_weight_decay, "n_iter": deep_iter, "optimizer": deep_optimizer,
                              "step_weights": deep_step_weights},
                     "torch_threads": torch.get_num_threads()},
        "evd": evd,
        "evd_sd": evd_sd,
        "evd_seeds": {m: {s: {str(n): v for n, v in d.items()} for s, d in sd.items()} for m, sd in per.items()},
        "evd_zero_reward": {k: float(np.mean(v)) for k, v in zero_evd.items()},
        "fit_seconds": timing,
        "figures": [],
    }
    if out is not None:
        plt = _plt()
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
        for ax, split in zip(axes, ("train", "transfer")):
            for m, style in (("linear", "s--"), ("deep", "o-")):
                mu = np.array([evd[m][split][str(n)] for n in ns])
                sd = np.array([evd_sd[m][split][str(n)] for n in ns])
                ax.errorbar(ns, mu, yerr=sd, fmt=style, capsize=3, label=f"{m} MaxEnt")
            ax.axhline(results["evd_zero_reward"][split], color="grey", lw=0.8, ls=":", label="zero reward")
            ax.set_xscale("log", base=2)
            ax.set_xlabel("demonstrations N")
            ax.set_title(f"{name} {size}x{size}: {'training map' if split == 'train' else 'new maps'}")
            ax.legend()
        axes[0].set_ylabel("expected value difference")
        results["figures"].append(_savefig(fig, out / f"{name}_evd.png"))
        if example:
            fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
            for ax, key in zip(axes, ("true", "linear", "deep")):
                img = np.asarray(example[key]).reshape(size, size)
                m = float(np.abs(img).max()) or 1.0  # symmetric scale: white is 0 in every panel
                im = ax.imshow(img, origin="lower", cmap="RdBu_r", vmin=-m, vmax=m)
                ax.set_title(f"{key} reward" + ("" if key == "true" else f" (N={max(ns)})"))
                ax.set_xticks([])
                ax.set_yticks([])
                fig.colorbar(im, ax=ax, shrink=0.8)
            results["figures"].append(_savefig(fig, out / f"{name}_rewards.png"))
    return results


# ---------------------------------------------------------------------------------------- apprenticeship
def run_apprenticeship(out: Path | None, *, size: int = 32, cell: int = 4, epsilon: float = 0.01, max_iter: int = 150,
                       seed: int = 0, quick: bool = False, **_: Any) -> dict[str, Any]:
    """Max-margin and projection on a macrocell gridworld, from the expert's exact feature expectations and
    from sampled demonstrations."""
    from drive_irl.irl.apprenticeship import feature_expectations, fit_apprenticeship
    from drive_irl.testbeds import macrocell_world

    world = macrocell_world(size, cell=cell, seed=seed)
    w_true = world.true_weights  # type: ignore[attr-defined]
    mu_E = feature_expectations(world.mdp, world.optimal_policy())
    runs: dict[str, Any] = {}
    for method in ("max-margin", "projection"):
        res = fit_apprenticeship(world.mdp, mu_E, method=method, epsilon=epsilon, max_iter=max_iter, seed=seed)
        runs[method] = {"converged": res.converged, "iterations": res.iterations, "distance": res.distance,
                        "t": [c["t"] for c in res.curve], "mixture_value": float(w_true @ (res.mixture @ res.mu)),
                        "n_policies": len(res.policies), "mixture_support": int((res.mixture > 1e-9).sum())}
    n_demo, length, eps_d = (20, 30, 0.3) if quick else (100, 50, 0.1)
    demos = world.demonstrations(n_demo, length, seed=seed + 1, random_action=0.0)
    from_demos: dict[str, Any] = {"n_demos": n_demo, "length": length, "epsilon": eps_d}
    for method in ("max-margin", "projection"):
        res = fit_apprenticeship(world.mdp, demos, method=method, epsilon=eps_d, max_iter=max_iter, horizon=length,
                                 seed=seed)
        from_demos[method] = {"converged": res.converged, "iterations": res.iterations, "distance": res.distance,
                              "t": [c["t"] for c in res.curve]}
    results = {"experiment": "apprenticeship",
               "settings": {"size": size, "cell": cell, "n_features": world.mdp.n_features, "epsilon": epsilon,
                            "max_iter": max_iter, "seed": seed, "discount": world.mdp.discount, "noise": 0.3,
                            "feature_expectation_total": float(mu_E.sum())},
               "expert_value": float(w_true @ mu_E), "runs": runs, "from_demonstrations": from_demos, "figures": []}
    if out is not None:
        plt = _plt()
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        for method, style in (("max-margin", "o-"), ("projection", "s--")):
            t = runs[method]["t"]
            ax.semilogy(range(1, len(t) + 1), t, style, ms=3, label=method)
        ax.axhline(epsilon, color="grey", ls=":", label="epsilon")
        ax.set_xlabel("iteration")
        ax.set_ylabel("|mu_E - mu_mixture|")
        ax.set_title(f"apprenticeship, {size}x{size} grid, {world.mdp.n_features} macrocells")
        ax.legend()
        results["figures"].append(_savefig(fig, out / "apprenticeship.png"))
    return results


# ------------------------------------------------------------------------------------------------ driver
EXPERIMENTS: dict[str, Callable[..., dict[str, Any]]] = {
    "gridworld-lp": run_gridworld_lp,
    "objectworld": lambda out, **kw: run_evd_curve(out, name="objectworld", **kw),
    "binaryworld": lambda out, **kw: run_evd_curve(out, name="binaryworld", **kw),
    "apprenticeship": run_apprenticeship,
}

#: Small settings for ``--quick`` (the tests and the notebook): seconds, not minutes.
QUICK: dict[str, dict[str, Any]] = {
    "gridworld-lp": {"quick": True},
    "objectworld": {"size": 8, "ns": (4, 16), "seeds": 1, "n_transfer": 1, "n_objects": 8, "deep_iter": 25,
                    "deep_hidden": (16, 16), "linear_iter": 30},
    "binaryworld": {"size": 8, "ns": (4, 16), "seeds": 1, "n_transfer": 1, "deep_iter": 25, "deep_hidden": (16, 16),
                    "linear_iter": 30},
    "apprenticeship": {"size": 12, "cell": 4, "epsilon": 0.05, "max_iter": 40, "quick": True},
}


def default_settings(name: str, quick: bool = False) -> dict[str, Any]:
    """The keyword settings an experiment runs with (``quick`` overrides included)."""
    if name not in EXPERIMENTS:
        raise DriveIRLError(f"unknown experiment {name!r}; choose one of {', '.join(EXPERIMENTS)}")
    return dict(QUICK[name]) if quick else {}


def run_experiment(name: str, out: str | Path | None = None, *, quick: bool = False, force: bool = True,
                   **overrides: Any) -> dict[str, Any]:
    """Run one experiment; with ``out``, write ``results.json`` and the PNG figures there (atomically).

    Raises
    ------
    DriveIRLError
        Unknown experiment name.
    FileExistsError
        ``out/results.json`` exists and ``force`` is False.
    """
    kw = default_settings(name, quick)
    kw.update({k: v for k, v in overrides.items() if v is not None})
    outp = Path(out) if out is not None else None
    if outp is not None:
        if not force and (outp / "results.json").exists():
            raise FileExistsError(f"{outp / 'results.json'}: exists; pass --force to overwrite")
        outp.mkdir(parents=True, exist_ok=True)
    t0, c0 = time.perf_counter(), time.process_time()
    results = EXPERIMENTS[name](outp, **kw)
    results["seconds"] = time.perf_counter() - t0
    results["cpu_seconds"] = time.process_time() - c0  # wall time depends on what else shares the machine
    results["quick"] = bool(quick)
    if outp is not None:
        text = json.dumps(jsonable(results), indent=2)
        atomic_write(outp / "results.json", lambda tmp: Path(tmp).write_text(text))
    return results


def format_table(results: dict[str, Any]) -> str:
    """A plain-text table of an experiment's headline numbers."""
    name = results["experiment"]
    lines: list[str] = []
    if name == "gridworld-lp":
        s = results["settings"]
        lines.append(f"gridworld-lp ({s['size']}x{s['size']}, discount {s['discount']}, r_max {s['r_max']})")
        lines.append(f"{'lambda':>8} {'corr(true)':>11} {'R(goal)':>8} {'max|R| elsewhere':>17}")
        for lam, r in results["rewards"].items():
            r = np.asarray(r)
            lines.append(f"{lam:>8} {results['correlation'][lam]:>11.3f} {r[-1]:>8.3f} {np.abs(r[:-1]).max():>17.3f}")
        v = results["variants"]
        lines.append(f"large-state LP ({v['large']['n_samples']} sampled states): corr {v['large']['corr']:.3f}, "
                     f"EVD {v['large']['evd']:.4f} (zero reward {v['evd_zero_reward']:.3f})")
        t = v["trajectories"]
        lines.append(f"trajectory LP ({t['n_demos']} demos): corr {t['corr']:.3f}, EVD {t['evd']:.4f}, "
                     f"{t['iterations']} rounds, {t['n_candidates']} candidate policies")
    elif name in ("objectworld", "binaryworld"):
        ns = results["settings"]["ns"]
        expert = results["settings"].get("expert", "eps-greedy")
        demonstrator = "" if expert == "eps-greedy" else f", {expert} demonstrator"
        deep_f = results["settings"]["deep"].get("features")
        if name == "objectworld" and deep_f not in (None, "continuous"):
            demonstrator += f", deep on the {deep_f} features"
        lines.append(f"{name}: EVD (mean over {results['settings']['seeds']} seeds{demonstrator})")
        lines.append(f"{'N':>5} " + " ".join(f"{h:>16}" for h in ("linear train", "linear transfer", "deep train", "deep transfer")))
        for n in ns:
            e = results["evd"]
            lines.append(f"{n:>5} " + " ".join(f"{e[m][s][str(n)]:>16.3f}" for m in ("linear", "deep") for s in ("train", "transfer")))
        z = results["evd_zero_reward"]
        lines.append(f"zero reward: train {z['train']:.3f}, transfer {z['transfer']:.3f}")
    elif name == "apprenticeship":
        lines.append(f"apprenticeship (epsilon {results['settings']['epsilon']}, expert value {results['expert_value']:.4f})")
        lines.append(f"{'method':>11} {'converged':>10} {'iterations':>11} {'distance':>10} {'mixture value':>14}")
        for m, r in results["runs"].items():
            lines.append(f"{m:>11} {r['converged']!s:>10} {r['iterations']:>11} {r['distance']:>10.4f} {r['mixture_value']:>14.4f}")
        fd = results["from_demonstrations"]
        for m in ("max-margin", "projection"):
            lines.append(f"from {fd['n_demos']} demos, {m}: converged {fd[m]['converged']} in {fd[m]['iterations']} "
                         f"iterations (epsilon {fd['epsilon']}), distance {fd[m]['distance']:.4f}")
    return "\n".join(lines)
