"""Fit driving rewards from a trajectory table: the library behind ``drive-irl fit``.

One call turns a trajectory table (any source) into one :class:`~drive_irl.reward.Reward` per group (driver
style, by default): discretise into the driving MDP, estimate its transitions, run the chosen IRL method.

Where the dynamics come from matters. Rows whose style is ``"explore"`` (exploratory runs that
``drive-irl collect highway`` records beside the demonstrations) or a separate ``dynamics`` table are used
for the transitions only. Without them the transitions are estimated from every vehicle of the recording (all
groups, one shared model), which biases IRL on *passive* recordings: the meta-actions are read off the drivers'
own speed and lane changes, so a deceleration forced by the traffic ahead reads as a choice, and the model's
transitions know nothing of what would have happened had the driver kept its speed. The fit's summary says where
the transitions came from and carries a warning for passive data (:data:`PASSIVE_WARNING`); per group it measures
how many of the SLOWER decisions were forced by a close leader (:func:`drive_irl.mdp.passive.forced_braking`,
``extra["passive"]``) and checks whether the learned reward drives at the group's speed in the shared world
model (:func:`drive_irl.mdp.passive.speed_check`, ``extra["speed_check"]``: the long-run speed of the learned
policy against that of the group's own decision frequencies); where it does not, it names the weights the data
cannot support (``extra["unsupported_weights"]``: speed and accel) with a warning of its own.

``method="sampled"`` (:mod:`drive_irl.irl.sampled`) needs no transitions: candidates are scored against the
recorded motion of the surrounding vehicles.

With ``test`` (a table of other vehicles) or ``holdout`` (a share of the vehicles, split by vehicle) every group
is also measured on held-out drivers (:mod:`drive_irl.evaluate.heldout`), in ``GroupFit.extra["test"]``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Callable, Sequence

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.irl.maxent import MaxEntResult, fit_maxent
from drive_irl.mdp.driving import (
    Discretisation,
    DrivingMDP,
    build_driving_mdp,
    has_side_gaps,
    to_demonstrations,
)
from drive_irl.mdp.passive import UNSUPPORTED_SHARE, forced_braking, speed_check
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.reward import Reward, cosine
from drive_irl.schema import get_meta

__all__ = ["GroupFit", "fit_table", "discretisation_for", "dynamics_model", "METHODS", "EXPLORE_STYLE",
           "PASSIVE_WARNING", "PASSIVE_WARNING_VISITATION"]

EXPLORE_STYLE = "explore"

#: The warning of an MDP fit whose transitions come from a passive recording (no exploration rows, no dynamics table).
PASSIVE_WARNING = (
    "passive recording: the transitions were estimated from the recorded drivers' own choices (no exploration rows, "
    "no --dynamics table). Their meta-actions are read off their speed changes, so braking forced by the traffic "
    "ahead counts as a choice, and the likelihood of the decisions alone confounds the weights of speed and "
    "acceleration with the traffic (on the SUMO motorway it reverses the vTypes' speed order). For the MDP route on "
    "a passive recording use --passive (--objective visitation --closing --open-speed-ends --l2 auto): it matches each group's "
    "feature counts from its vehicles' own starts, and orders speed, headway and right lane there "
    "(docs/real_recordings.md). Each group's speed_check says whether its reward drives at the group's speed. "
    "--method sampled needs no transitions.")
#: The warning of a passive-recording fit with ``objective="visitation"``
PASSIVE_WARNING_VISITATION = (
    "passive recording: the transitions were estimated from every recorded driver, one model shared by all groups "
    "(no exploration rows, no --dynamics table); the weights match each group's feature counts from its vehicles' "
    "own starts in that model (objective visitation). Each group's speed_check says whether its reward drives at the "
    "group's speed.")


@dataclass
class GroupFit:
    """The fit of one group: its reward, the training curve, and diagnostics."""

    group: str
    reward: Reward
    curve: list[dict[str, float]]
    n_trajectories: int
    n_decisions: int
    true_weights: dict[str, float] | None = None
    result: Any = None
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def is_deep(self) -> bool:
        """True for a deep MaxEnt fit: the reward is a network, its weights a per-state-action table."""
        return bool(self.reward.network)

    @property
    def cosine(self) -> float | None:
        """Cosine of the learned linear weights to the true ones (``None`` without truth or for a deep fit)."""
        if not self.true_weights or self.is_deep:
            return None
        names = self.reward.feature_names
        return cosine(self.reward.weights, np.array([self.true_weights.get(n, 0.0) for n in names]))


def discretisation_for(df: pd.DataFrame, *, open_speed_ends: bool = False, closing: bool = False) -> Discretisation:
    """The discretisation recorded in the table's metadata (highway-env scenarios), else one fitted to the data.

    ``open_speed_ends`` (a grid fitted to the data only): the lowest and highest speed bins are open, so that a
    recorded FASTER in the top bin or SLOWER in the bottom one still costs an acceleration
    (:attr:`~drive_irl.mdp.driving.Discretisation.open_ends`). ``closing``: the state also says whether the
    vehicle is closing on its leader (:attr:`~drive_irl.mdp.driving.Discretisation.closing`), on either grid.
    """
    meta = get_meta(df)
    sc = meta.get("scenario") or {}
    if "discretisation" in sc:
        disc = Discretisation.from_dict(sc["discretisation"])
        return replace(disc, closing=True) if closing else disc
    lanes = int(np.nanmax(df["lanes"].to_numpy(dtype=float, na_value=np.nan))) if df["lanes"].notna().any() else 1
    speeds = df["speed"].to_numpy(dtype=float)
    lo, hi = np.nanpercentile(speeds, [5, 95]) if len(speeds) else (15.0, 35.0)
    grid = tuple(float(v) for v in np.round(np.linspace(lo, max(hi, lo + 1.0), 5), 1))
    return Discretisation(speeds=grid, lanes=max(lanes, 1), side_lanes=has_side_gaps(df), open_ends=open_speed_ends,
                          closing=closing)


def dynamics_model(
    df: pd.DataFrame, disc: Discretisation, *, dynamics: pd.DataFrame | None = None,
    features: Sequence[str] = DEFAULT_FEATURES, discount: float = 0.9,
) -> tuple[DrivingMDP, str]:
    """The driving MDP for IRL, and a word on where its transitions came from."""
    explore = df[df["style"] == EXPLORE_STYLE]
    parts = [t for t in (dynamics, explore if len(explore) else None) if t is not None and len(t)]
    if parts:
        source = " and ".join(n for n, t in (("the --dynamics table", dynamics), ("exploration rows", explore))
                              if t is not None and len(t))
    else:
        n_veh = df.groupby(["episode", "vehicle"]).ngroups
        source = (f"every vehicle of the recording ({n_veh} vehicles, all groups, one shared model; passive: "
                  f"no exploration)")
    model = build_driving_mdp(parts or [df], disc=disc, features=features, discount=discount)
    return model, source


def _fit_maxent(model: DrivingMDP, demos, *, l2: float, progress: Callable | None, objective: str = "decisions",
                **_: Any) -> tuple[Reward, list, Any]:
    res: MaxEntResult = fit_maxent(model.mdp, demos, l2=l2, feature_specs=feature_specs(model.feature_names),
                                   progress=progress, objective=objective)
    return res.reward, res.curve, res


def _fit_bayesian(model: DrivingMDP, demos, *, progress: Callable | None, seed: int = 0, chains: int = 2,
                  samples: int = 1000, prior: str | None = None, trajectory_length: float | None = None,
                  target_accept: float = 0.75, workers: int = 1, sampler: str = "hmc",
                  **_: Any) -> tuple[Reward, list, Any]:
    try:
        from drive_irl.irl import bayesian
    except ImportError as exc:  # pragma: no cover - depends on the optional module being present
        raise DriveIRLError(f"method 'bayesian' is not available: {exc}") from None
    kwargs: dict[str, Any] = {"chains": chains, "samples": samples, "seed": seed,
                              "trajectory_length": trajectory_length, "target_accept": target_accept,
                              "workers": workers, "sampler": sampler}
    if prior is not None:
        kwargs["prior"] = prior
    res = bayesian.fit_bayesian(model.mdp, demos, progress=progress, **kwargs)
    reward = res.reward
    reward.features = feature_specs(model.feature_names)
    return reward, [], res


def _fit_deep(model: DrivingMDP, demos, *, l2: float, progress: Callable | None, seed: int = 0,
              hidden: Sequence[int] = (32, 32), n_iter: int = 200, **_: Any) -> tuple[Reward, list, Any]:
    """Deep MaxEnt (Wulfmeier et al. 2015) on the driving MDP: an MLP over the state-action driving features,
    L-BFGS with the L2 penalty ``l2`` on the network's weights. The reward is ``kind="tabular"`` over the MDP's
    state-action pairs, its ``network`` over the driving features (so it plans on other scenarios too)."""
    from drive_irl.irl.deep import fit_deep_maxent

    res = fit_deep_maxent(model.mdp, demos, hidden=tuple(hidden), weight_decay=l2, n_iter=n_iter, seed=seed,
                          optimizer="lbfgs", feature_specs=feature_specs(model.feature_names), progress=progress)
    return res.reward, res.curve, res


METHODS: dict[str, Callable[..., tuple[Reward, list, Any]]] = {"maxent": _fit_maxent, "bayesian": _fit_bayesian,
                                                                "deep": _fit_deep}


def _l2_choice(chosen: float, scores: dict[float, float]) -> dict[str, Any]:
    """``GroupFit.extra["l2"]`` of ``l2="auto"``: the penalty chosen and each penalty's held-out score."""
    return {"chosen": chosen, "heldout_loglik_per_decision_by_l2": {f"{k:g}": v for k, v in scores.items()},
            "folds": 5, "split": "by vehicle, training vehicles only"}


def fit_table(
    df: pd.DataFrame,
    *,
    method: str = "maxent",
    group_by: str | None = "style",
    dynamics: pd.DataFrame | None = None,
    features: Sequence[str] = DEFAULT_FEATURES,
    discount: float = 0.9,
    l2: float | str = 1e-3,
    source: str = "table",
    progress: Callable[[str, dict], None] | None = None,
    model: DrivingMDP | None = None,
    test: pd.DataFrame | None = None,
    holdout: float | None = None,
    split_seed: int = 0,
    candidates: Any = None,
    open_speed_ends: bool = False,
    closing: bool = False,
    **method_kwargs: Any,
) -> tuple[dict[str, GroupFit], DrivingMDP | None]:
    """Learn one reward per group of a trajectory table.

    Parameters
    ----------
    df : DataFrame
        Trajectory table (``drive_irl.schema``). Rows of style ``"explore"`` serve the dynamics only.
    method : {"maxent", "bayesian", "deep", "sampled"}
        ``"deep"``: deep MaxEnt (``hidden``, ``n_iter``, ``seed`` as keyword arguments; ``l2`` is the network's
        L2 penalty). ``"sampled"``: sampled-trajectory MaxEnt (no MDP; ``candidates`` a
        :class:`~drive_irl.features.candidates.CandidateConfig`).
    group_by : str or None
        Column to group trajectories by (``None``: one reward for all).
    l2 : float or "auto"
        L2 penalty on the weights. ``"auto"`` (``"sampled"`` and ``"maxent"``): per group, the penalty under which
        held-out training vehicles are most likely (5-fold cross-validation by vehicle;
        :func:`drive_irl.irl.sampled.choose_l2` over :data:`drive_irl.irl.sampled.L2_GRID`,
        :func:`drive_irl.irl.maxent.choose_l2` over :data:`drive_irl.irl.maxent.L2_GRID`; ``GroupFit.extra["l2"]``).
    dynamics : DataFrame, optional
        Extra trajectories for the transition estimate.
    model : DrivingMDP, optional
        Use this MDP instead of estimating one (e.g. the scenario's world model).
    test : DataFrame, optional
        Held-out vehicles to measure prediction on (``GroupFit.extra["test"]``).
    holdout : float, optional
        Instead of ``test``: hold out this share of the vehicles (split by vehicle with ``split_seed``).
    open_speed_ends : bool
        MDP methods, speed grid fitted to the data: open lowest and highest speed bins (see
        :func:`discretisation_for`). On the SUMO motorway it orders the speed weights of the three vTypes, which
        closed ends reverse, but loses their headway order (``docs/real_recordings.md``); not the default.
    closing : bool
        MDP methods: the state also flags closing on the leader (by more than
        :attr:`~drive_irl.mdp.driving.Discretisation.closing_speed`).

    Returns
    -------
    (fits by group, the driving MDP used; None for ``"sampled"``)

    Raises
    ------
    DriveIRLError
        Unknown method or group column, no demonstrations.
    """
    from drive_irl.validate import finite_float

    if method not in METHODS and method != "sampled":
        raise DriveIRLError(f"unknown method '{method}'; known: {sorted(list(METHODS) + ['sampled'])}")
    finite_float("discount", discount, min=0.0, max=1.0, max_open=True)
    if l2 == "auto":
        if method not in ("sampled", "maxent"):
            raise DriveIRLError(f"l2='auto' (cross-validated) is supported for --method sampled and maxent, not {method}")
    else:
        finite_float("l2", l2, min=0.0)
    if group_by is not None and group_by not in df.columns:
        raise DriveIRLError(f"{source}: --group-by column '{group_by}' is not in the table (columns: {list(df.columns)})")
    if test is not None and holdout is not None:
        raise DriveIRLError("give a test table or a holdout share, not both")
    if (test is not None or holdout is not None) and method == "deep":
        raise DriveIRLError("held-out evaluation (--test / --holdout) supports the linear methods maxent, bayesian "
                            "and sampled, not deep")
    full = df
    if holdout is not None:
        from drive_irl.evaluate.heldout import split_by_vehicle

        df, test = split_by_vehicle(df, frac=holdout, seed=split_seed)
    if method == "sampled":
        return _fit_sampled_table(df, full if holdout is not None else None, test, group_by=group_by, l2=l2,
                                  source=source, progress=progress, config=candidates), None
    demos_df = df[df["style"] != EXPLORE_STYLE]
    if demos_df.empty:
        raise DriveIRLError(f"{source}: no demonstrations (every row has style '{EXPLORE_STYLE}')")
    disc = model.disc if model is not None else discretisation_for(df, open_speed_ends=open_speed_ends, closing=closing)
    dyn_source = "given model"
    if model is None:
        model, dyn_source = dynamics_model(df, disc, dynamics=dynamics, features=features, discount=discount)
    meta = get_meta(df)
    true = meta.get("true_weights") or {}
    groups = [(None, demos_df)] if group_by is None else list(demos_df.groupby(group_by, sort=True))
    fits: dict[str, GroupFit] = {}
    for key, part in groups:
        name = "all" if key is None else str(key)
        demos = to_demonstrations(part, disc)
        cb = (lambda entry, name=name: progress(name, entry)) if progress else None
        l2_g, l2_choice = l2, None
        if l2 == "auto":
            from drive_irl.irl.maxent import choose_l2

            l2_g, by_l2 = choose_l2(model.mdp, demos, objective=method_kwargs.get("objective", "decisions"))
            l2_choice = _l2_choice(l2_g, by_l2)
        reward, curve, res = METHODS[method](model, demos, l2=l2_g, progress=cb, **method_kwargs)
        reward.mdp = {"type": "driving", **model.describe(), "dynamics_from": dyn_source}
        reward.provenance.update({"data": source, "group": {group_by: name} if group_by else None,
                                  "method": method})
        n_dec = int(sum((a >= 0).sum() for a in demos.actions))
        fits[name] = GroupFit(name, reward, curve, len(demos), n_dec, true.get(name), res)
        fits[name].extra["dynamics_from"] = dyn_source
        if l2_choice is not None:
            fits[name].extra["l2"] = l2_choice
        if dyn_source.startswith("every vehicle"):
            visitation = method_kwargs.get("objective") == "visitation"
            fits[name].extra["warnings"] = [PASSIVE_WARNING_VISITATION if visitation else PASSIVE_WARNING]
            fits[name].extra["passive"] = fb = forced_braking(part)
            # the predictive check: does the learned reward drive at the speed the group's own decisions drive at?
            # (linear rewards; a deep reward's table is checked by its own held-out evaluation)
            if not reward.network and "speed" in model.feature_names:
                pi = soft_value_iteration(model.mdp, model.mdp.reward(reward.weights)).pi
                fits[name].extra["speed_check"] = sc = speed_check(model, pi, demos)
                if not sc["supported"]:
                    bad = [n for n in ("speed", "speed_sq", "accel") if n in model.feature_names]
                    fits[name].extra["unsupported_weights"] = bad
                    why = ""
                    remedy = ("compare speed preferences with --method sampled" if visitation else
                              "fit with --passive, or compare speed preferences with --method sampled")
                    if fb["forced_share_of_slower"] > UNSUPPORTED_SHARE:
                        why = (f"; {fb['forced_share_of_slower']:.0%} of its SLOWER decisions ({fb['forced_share']:.1%} "
                               f"of all) were braking less than {fb['headway_s']:g} s behind a leader it was not "
                               f"slower than, which the MDP reads as chosen")
                    fits[name].extra["warnings"].append(
                        f"group {name}: in the shared world model the learned reward settles at "
                        f"{sc['learned_long_run_m_s']:.1f} m/s, the group's own decisions at "
                        f"{sc['empirical_long_run_m_s']:.1f} m/s (more than {sc['tolerance_m_s']:.1f} m/s apart): the "
                        f"reward does not carry the group's speed level, so its {' and '.join(bad)} weights are not "
                        f"its preferences (summary: speed_check, unsupported_weights){why}; {remedy}")
        if test is not None:
            from drive_irl.evaluate.heldout import mdp_test_metrics

            test_part = test[test["style"] != EXPLORE_STYLE]
            if key is not None:
                test_part = test_part[test_part[group_by].astype(str) == name]
            if test_part.empty:
                fits[name].extra["test"] = {"error": "no test vehicle in this group"}
                continue
            plan = soft_value_iteration(model.mdp, model.mdp.reward(reward.weights))
            fits[name].extra["test"] = mdp_test_metrics(model, plan.log_pi, part, test_part)
    return fits, model


def _fit_sampled_table(df: pd.DataFrame, full: pd.DataFrame | None, test: pd.DataFrame | None, *,
                       group_by: str | None, l2: float | str, source: str, progress: Callable | None,
                       config: Any = None) -> dict[str, GroupFit]:
    """``fit_table(method="sampled")``: candidates at every decision of every vehicle, one fit per group.

    With a holdout split, ``full`` is the whole recording: the candidates of training and test vehicles are
    generated against all the traffic around them, then split by vehicle.
    """
    from drive_irl.evaluate.heldout import sampled_test_metrics
    from drive_irl.features.candidates import CandidateConfig, candidate_sets
    from drive_irl.irl.sampled import choose_headway_clip, choose_l2, fit_sampled

    cfg = config or CandidateConfig()
    base = (full if full is not None else df).reset_index(drop=True)
    base = base[base["style"] != EXPLORE_STYLE].reset_index(drop=True)
    cands = candidate_sets(base, config=cfg)
    key = cands.rows["episode"].astype(str) + "\x00" + cands.rows["vehicle"].astype(str)
    train_keys = set(df["episode"].astype(str) + "\x00" + df["vehicle"].astype(str))
    in_train = key.isin(train_keys).to_numpy()
    if full is not None:
        test_cands, test_table = cands.subset(~in_train), base
        cands = cands.subset(in_train)
    elif test is not None:
        test_table = test[test["style"] != EXPLORE_STYLE].reset_index(drop=True)
        test_cands = candidate_sets(test_table, config=cfg)
    meta = get_meta(df)
    true = meta.get("true_weights") or {}
    group_of = (lambda rows: np.full(len(rows), "all")) if group_by is None else (
        lambda rows: base.loc[rows["row"].to_numpy(), group_by].astype(str).to_numpy())
    names = sorted(set(group_of(cands.rows)))
    clip_choice = None
    if cfg.headway_clip == "auto":
        # one clip for every group, chosen on the training decisions only (the test vehicles never enter)
        clip, scores = choose_headway_clip(cands, group_of(cands.rows), l2=1e-3 if l2 == "auto" else l2)
        clip_choice = {"chosen_s": clip, "loglik_per_decision_by_clip": {f"{k:g}": v for k, v in scores.items()}}
        cands = cands.with_headway_clip(clip)
        if test is not None:
            test_cands = test_cands.with_headway_clip(clip)
        cfg = cands.config
    fits: dict[str, GroupFit] = {}
    for name in names:
        sub = cands.subset(group_of(cands.rows) == name)
        cb = (lambda entry, name=name: progress(name, entry)) if progress else None
        l2_choice = None
        l2_g = l2
        if l2 == "auto":
            l2_g, l2_scores = choose_l2(sub)
            l2_choice = _l2_choice(l2_g, l2_scores)
        res = fit_sampled(sub, l2=l2_g, progress=cb, provenance={"data": source, "method": "sampled",
                                                                "group": {group_by: name} if group_by else None})
        reward = res.reward
        reward.mdp = {"type": "candidates", **cfg.to_dict(),
                      "dynamics_from": "none: candidates scored against the recorded motion of the other vehicles"}
        n_traj = int(sub.rows.groupby(["episode", "vehicle"]).ngroups)
        fit = GroupFit(name, reward, res.curve, n_traj, len(sub), true.get(name), res)
        fit.extra["dynamics_from"] = reward.mdp["dynamics_from"]
        if clip_choice is not None:
            fit.extra["headway_clip"] = clip_choice
        if l2_choice is not None:
            fit.extra["l2"] = l2_choice
        fit.extra["candidates"] = {"per_decision": int(cands.info["n_candidates"]),
                                   "loglik_recorded": res.diagnostics["loglik"],
                                   "loglik_uniform": res.diagnostics["uniform_loglik"]}
        if test is not None:
            tsub = test_cands.subset((group_of(test_cands.rows) if full is not None else (
                np.full(len(test_cands), "all") if group_by is None
                else test_table.loc[test_cands.rows["row"].to_numpy(), group_by].astype(str).to_numpy())) == name)
            fit.extra["test"] = (sampled_test_metrics(reward.weights, sub, tsub, base, test_table) if len(tsub)
                                 else {"error": "no test decision in this group"})
        fits[name] = fit
    return fits
