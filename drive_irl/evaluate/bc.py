"""Behavioural cloning baseline: a supervised classifier from the driving state to the meta-action.

The seeds' foil for IRL: "behavioural cloning is brittle and at best duplicates the expert" (Abbeel & Ng 2004;
Ziebart et al. 2008). Here it is a multinomial logistic regression (softmax, L2-regularised, fitted by L-BFGS
in numpy/scipy) trained on exactly the rows the IRL methods see: every demonstration row with an action. Its
inputs are continuous functions of the recorded state, defined without reference to a discretisation or a lane
count, so that the classifier can be applied on a road with other lanes and traffic:

=============  =================================================================
input          definition
=============  =================================================================
speed          ``speed / 40`` (the ``speed`` driving feature), and its square
right_lane     ``1 - lane / (lanes - 1)`` (1 on the rightmost lane)
headway        time headway feature ``min(gap / speed, 4) / 4`` (1: no leader), and its square
gap            gap feature ``min(gap, 100) / 100`` (1: no leader)
closing        ``clip((speed - leader_speed) / 10, -1, 1)``, 0 without a leader
rightmost      1 on the rightmost lane
leftmost       1 on the leftmost lane
speed_x_hw     ``speed * headway`` (interaction)
left_lead      when the table has the side-lane gaps: ``min(gap, 100) / 100`` to the leader in the lane to
               the left (1: none in range; 0: no such lane); likewise ``left_follow``, ``right_lead``,
               ``right_follow`` -- the same information the side-aware driving MDP gets
=============  =================================================================

Inputs are standardised with the training mean and standard deviation. The policy samples its action from the
predicted probabilities (the expert it copies is stochastic too); ``greedy=True`` takes the most likely one.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
from scipy.optimize import minimize

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import GAP_CLIP, step_features
from drive_irl.mdp.driving import SIDE_GAPS, has_side_gaps
from drive_irl.schema import ACTIONS

__all__ = ["BC_INPUTS", "BC_SIDE_INPUTS", "BCPolicy", "bc_inputs", "fit_bc"]

BC_INPUTS: tuple[str, ...] = ("speed", "speed2", "right_lane", "headway", "headway2", "gap", "closing",
                              "rightmost", "leftmost", "speed_x_hw")
#: Extra inputs when the demonstrations record the side-lane gaps.
BC_SIDE_INPUTS: tuple[str, ...] = ("left_lead", "left_follow", "right_lead", "right_follow")


def bc_inputs(df: pd.DataFrame, *, side: bool = False) -> np.ndarray:
    """Classifier inputs of every row of a trajectory table, unstandardised.

    Shape (rows, len(BC_INPUTS)), plus len(BC_SIDE_INPUTS) columns with ``side=True``.
    """
    phi = step_features(df, ("speed", "right_lane", "headway", "gap"))
    sp = phi["speed"].to_numpy(float)
    hw = phi["headway"].to_numpy(float)
    lane = df["lane"].to_numpy(dtype=float, na_value=np.nan)
    lanes = df["lanes"].to_numpy(dtype=float, na_value=np.nan)
    speed = df["speed"].to_numpy(float)
    lead = df["leader_speed"].to_numpy(dtype=float, na_value=np.nan)
    closing = np.where(np.isnan(lead), 0.0, np.clip((speed - np.nan_to_num(lead)) / 10.0, -1.0, 1.0))
    X = np.column_stack([
        sp, sp ** 2, np.nan_to_num(phi["right_lane"].to_numpy(float), nan=1.0), hw, hw ** 2,
        phi["gap"].to_numpy(float), closing,
        (np.nan_to_num(lane) <= 0).astype(float),
        (np.nan_to_num(lane) >= np.nan_to_num(lanes, nan=1.0) - 1).astype(float),
        sp * hw,
    ])
    if side:
        lane_i = np.nan_to_num(lane)
        n_lanes = np.nan_to_num(lanes, nan=1.0)
        cols = []
        for name, exists in (("left", lane_i < n_lanes - 1), ("right", lane_i > 0)):
            for which in ("lead", "follow"):
                g = df[f"{name}_{which}_gap"].to_numpy(dtype=float, na_value=np.nan)
                cols.append(np.where(exists, np.where(np.isnan(g), 1.0, np.clip(g, 0.0, GAP_CLIP) / GAP_CLIP), 0.0))
        X = np.column_stack([X] + cols)
    return X


def _row_frame(row: Mapping[str, Any], side: bool) -> pd.DataFrame:
    keys = ("speed", "lane", "lanes", "gap", "leader_speed") + (SIDE_GAPS if side else ())
    return pd.DataFrame({k: [row.get(k)] for k in keys}).astype(float)


@dataclass
class BCPolicy:
    """A fitted softmax classifier over the meta-actions, usable as a highway-env policy.

    Attributes
    ----------
    W : numpy.ndarray, shape (F + 1, A)
        Weights of the standardised inputs (last row: the bias) per action ``A = len(ACTIONS)``.
    mean, std : numpy.ndarray, shape (F,)
        Standardisation of the inputs.
    greedy : bool
        Take the most likely action instead of sampling.
    """

    W: np.ndarray
    mean: np.ndarray
    std: np.ndarray
    greedy: bool = False
    info: dict[str, Any] = field(default_factory=dict)
    side: bool = False

    def probabilities(self, X: np.ndarray) -> np.ndarray:
        """Action probabilities of raw inputs ``X`` (N, F), shape (N, A)."""
        Z = np.column_stack([(X - self.mean) / self.std, np.ones(len(X))]) @ self.W
        Z -= Z.max(axis=1, keepdims=True)
        P = np.exp(Z)
        return P / P.sum(axis=1, keepdims=True)

    def action_probabilities(self, row: Mapping[str, Any]) -> np.ndarray:
        p = self.probabilities(bc_inputs(_row_frame(row, self.side), side=self.side))[0]
        if self.greedy:
            p = np.eye(len(p))[int(np.argmax(p))]
        return p

    def __call__(self, row: Mapping[str, Any], rng: np.random.Generator) -> int:
        return int(rng.choice(len(ACTIONS), p=self.action_probabilities(row)))


def fit_bc(demos: pd.DataFrame, *, l2: float = 1e-2, greedy: bool = False, source: str = "demonstrations") -> BCPolicy:
    """Fit the behavioural-cloning classifier on the rows of ``demos`` that carry an action.

    Parameters
    ----------
    demos : DataFrame
        Trajectory table of one driver style (``drive_irl.schema``). Crashed rows are not decisions and are
        left out, as in IRL.
    l2 : float
        L2 penalty on the weights (not the biases), per training row.

    Raises
    ------
    DriveIRLError
        No row with an action, or an action outside :data:`drive_irl.schema.ACTIONS`.

    Examples
    --------
    >>> bc = fit_bc(demos[demos["style"] == "speedy"])          # doctest: +SKIP
    >>> collect(load_scenario("dense"), bc, episodes=5)          # doctest: +SKIP
    """
    rows = demos[demos["action"].notna() & ~demos["crashed"].astype(bool)]
    if rows.empty:
        raise DriveIRLError(f"{source}: no row with an action to clone")
    idx = {a: i for i, a in enumerate(ACTIONS)}
    bad = sorted(set(rows["action"]) - set(idx))
    if bad:
        raise DriveIRLError(f"{source}: column 'action' holds {bad}; expected one of {list(ACTIONS)}")
    y = rows["action"].map(idx).to_numpy(int)
    side = has_side_gaps(rows)
    X = bc_inputs(rows, side=side)
    mean, std = X.mean(axis=0), X.std(axis=0)
    std = np.where(std > 1e-9, std, 1.0)
    Xs = np.column_stack([(X - mean) / std, np.ones(len(X))])
    N, F1 = Xs.shape
    A = len(ACTIONS)
    Y = np.eye(A)[y]
    pen = np.ones((F1, A))
    pen[-1] = 0.0  # the biases are not penalised

    def nll(wflat: np.ndarray) -> tuple[float, np.ndarray]:
        W = wflat.reshape(F1, A)
        Z = Xs @ W
        Z -= Z.max(axis=1, keepdims=True)
        logp = Z - np.log(np.exp(Z).sum(axis=1, keepdims=True))
        loss = -(Y * logp).sum() / N + 0.5 * l2 * (pen * W ** 2).sum()
        grad = Xs.T @ (np.exp(logp) - Y) / N + l2 * pen * W
        return float(loss), grad.ravel()

    res = minimize(nll, np.zeros(F1 * A), jac=True, method="L-BFGS-B", options={"maxiter": 500})
    W = res.x.reshape(F1, A)
    pol = BCPolicy(W, mean, std, greedy=greedy, side=side)
    acc = float((pol.probabilities(X).argmax(axis=1) == y).mean())
    pol.info = {"rows": int(N), "train_nll": float(res.fun), "train_accuracy": acc, "converged": bool(res.success),
                "action_frequencies": {a: float((y == i).mean()) for i, a in enumerate(ACTIONS)}}
    return pol
