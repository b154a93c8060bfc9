"""Fit driving rewards from a trajectory table: the library behind ``drive-irl fit``.

One call turns a trajectory table (any source) into one :class:`~drive_irl.reward.Reward` per group (driver
style, by default): discretise into the driving MDP, estimate its transitions, run the chosen IRL method.

Where the dynamics come from matters. Rows whose style is ``"explore"`` (exploratory runs that
``drive-irl collect highway`` records beside the demonstrations) or a separate ``dynamics`` table are used
for the transitions only. Without them the transitions are estimated from the demonstrations themselves,
which biases IRL: a demonstrator's own choices cover only the outcomes of the actions it likes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np
import pandas as pd

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.irl.maxent import MaxEntResult, fit_maxent
from drive_irl.mdp.driving import Discretisation, DrivingMDP, build_driving_mdp, has_side_gaps, to_demonstrations
from drive_irl.reward import Reward, cosine
from drive_irl.schema import get_meta

__all__ = ["GroupFit", "fit_table", "discretisation_for", "dynamics_model", "METHODS", "EXPLORE_STYLE"]

EXPLORE_STYLE = "explore"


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


def discretisation_for(df: pd.DataFrame) -> Discretisation:
    """The discretisation recorded in the table's metadata (highway-env scenarios), else one fitted to the data."""
    meta = get_meta(df)
    sc = meta.get("scenario") or {}
    if "discretisation" in sc:
        return Discretisation.from_dict(sc["discretisation"])
    lanes = int(np.nanmax(df["lanes"].to_numpy(dtype=float, na_value=np.nan))) if df["lanes"].notna().any() else 1
    speeds = df["speed"].to_numpy(dtype=float)
    lo, hi = np.nanpercentile(speeds, [5, 95]) if len(speeds) else (15.0, 35.0)
    grid = tuple(float(v) for v in np.round(np.linspace(lo, max(hi, lo + 1.0), 5), 1))
    return Discretisation(speeds=grid, lanes=max(lanes, 1), side_lanes=has_side_gaps(df))


def dynamics_model(
    df: pd.DataFrame, disc: Discretisation, *, dynamics: pd.DataFrame | None = None,
    features: Sequence[str] = DEFAULT_FEATURES, discount: float = 0.9,
) -> tuple[DrivingMDP, str]:
    """The driving MDP for IRL, and a word on where its transitions came from."""
    explore = df[df["style"] == EXPLORE_STYLE]
    parts = [t for t in (dynamics, explore if len(explore) else None) if t is not None and len(t)]
    source = "exploration rows" if parts else "the demonstrations themselves (biased: add exploration data)"
    model = build_driving_mdp(parts or [df], disc=disc, features=features, discount=discount)
    return model, source


def _fit_maxent(model: DrivingMDP, demos, *, l2: float, progress: Callable | None, **_: Any) -> tuple[Reward, list, Any]:
    res: MaxEntResult = fit_maxent(model.mdp, demos, l2=l2, feature_specs=feature_specs(model.feature_names),
                                   progress=progress)
    return res.reward, res.curve, res


def _fit_bayesian(model: DrivingMDP, demos, *, progress: Callable | None, seed: int = 0, chains: int = 2,
                  samples: int = 1000, prior: str | None = None, trajectory_length: float | None = None,
                  target_accept: float = 0.75, workers: int = 1, **_: Any) -> tuple[Reward, list, Any]:
    try:
        from drive_irl.irl import bayesian
    except ImportError as exc:  # pragma: no cover - depends on the optional module being present
        raise DriveIRLError(f"method 'bayesian' is not available: {exc}") from None
    kwargs: dict[str, Any] = {"chains": chains, "samples": samples, "seed": seed,
                              "trajectory_length": trajectory_length, "target_accept": target_accept,
                              "workers": workers}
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


def fit_table(
    df: pd.DataFrame,
    *,
    method: str = "maxent",
    group_by: str | None = "style",
    dynamics: pd.DataFrame | None = None,
    features: Sequence[str] = DEFAULT_FEATURES,
    discount: float = 0.9,
    l2: float = 1e-3,
    source: str = "table",
    progress: Callable[[str, dict], None] | None = None,
    model: DrivingMDP | None = None,
    **method_kwargs: Any,
) -> tuple[dict[str, GroupFit], DrivingMDP]:
    """Learn one reward per group of a trajectory table.

    Parameters
    ----------
    df : DataFrame
        Trajectory table (``drive_irl.schema``). Rows of style ``"explore"`` serve the dynamics only.
    method : {"maxent", "bayesian", "deep"}
        ``"deep"``: deep MaxEnt (``hidden``, ``n_iter``, ``seed`` as keyword arguments; ``l2`` is the network's
        L2 penalty).
    group_by : str or None
        Column to group trajectories by (``None``: one reward for all).
    dynamics : DataFrame, optional
        Extra trajectories for the transition estimate.
    model : DrivingMDP, optional
        Use this MDP instead of estimating one (e.g. the scenario's world model).

    Returns
    -------
    (fits by group, the driving MDP used)

    Raises
    ------
    DriveIRLError
        Unknown method or group column, no demonstrations.
    """
    if method not in METHODS:
        raise DriveIRLError(f"unknown method '{method}'; known: {sorted(METHODS)}")
    if group_by is not None and group_by not in df.columns:
        raise DriveIRLError(f"{source}: --group-by column '{group_by}' is not in the table (columns: {list(df.columns)})")
    demos_df = df[df["style"] != EXPLORE_STYLE]
    if demos_df.empty:
        raise DriveIRLError(f"{source}: no demonstrations (every row has style '{EXPLORE_STYLE}')")
    disc = model.disc if model is not None else discretisation_for(df)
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
        reward, curve, res = METHODS[method](model, demos, l2=l2, progress=cb, **method_kwargs)
        reward.mdp = {"type": "driving", **model.describe(), "dynamics_from": dyn_source}
        reward.provenance.update({"data": source, "group": {group_by: name} if group_by else None,
                                  "method": method})
        n_dec = int(sum((a >= 0).sum() for a in demos.actions))
        fits[name] = GroupFit(name, reward, curve, len(demos), n_dec, true.get(name), res)
    return fits, model
