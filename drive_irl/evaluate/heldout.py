"""Prediction of held-out drivers: the measure of a reward learned from real recordings, where no true reward exists.

``drive-irl fit --test TEST.parquet`` or ``--holdout FRAC --seed S`` (split by vehicle, :func:`split_by_vehicle`)
writes per group ``summary.json["groups"][GROUP]["test"]`` with

* ``loglik_per_decision`` (mean log-probability of the held-out drivers' decisions, natural log) for

  - ``learned``: the learned reward's policy. MDP methods: the soft-optimal policy ``pi(a | s)`` of the driving
    MDP, on the test rows' meta-actions. ``sampled``: the candidates' choice probabilities (the recorded one left
    out: it is the future), summed per meta-action (:meth:`CandidateSet.meta_actions`), on the meta-action of the
    recorded trajectory over the horizon;
  - ``bc``: behavioural cloning (:mod:`drive_irl.evaluate.bc`) trained on the same training vehicles and the
    same labels;
  - ``marginal``: the training label frequencies (add-one smoothed);

* for ``sampled`` also ``fde_m``: mean final displacement error [m] at the horizon of

  - ``learned``: the most likely candidate,
  - ``constant_velocity``: the current speed along the road and the current lateral speed across it,
  - ``idm``: the Intelligent Driver Model (Treiber, Hennecke & Helbing 2000) fitted by least squares to the
    training vehicles' accelerations (:func:`fit_idm`), following the recorded motion of the current leader,
    keeping the lane.

Probabilities are floored at ``1e-6`` so that an action a model deems impossible costs a finite ``log 1e-6``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.optimize

from drive_irl.errors import DriveIRLError
from drive_irl.evaluate.bc import bc_inputs, fit_bc
from drive_irl.features.candidates import CandidateSet
from drive_irl.irl.sampled import candidate_probabilities
from drive_irl.schema import ACTIONS

__all__ = ["split_by_vehicle", "IDMParams", "fit_idm", "idm_predict", "mdp_test_metrics", "sampled_test_metrics",
           "FLOOR"]

FLOOR = 1e-6


def split_by_vehicle(df: pd.DataFrame, *, frac: float, seed: int = 0) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Split a trajectory table into training and test vehicles (whole ``(episode, vehicle)`` trajectories).

    Parameters
    ----------
    frac : float
        Share of the vehicles held out, in (0, 1); at least one vehicle on each side.

    Raises
    ------
    DriveIRLError
        If ``frac`` is outside (0, 1) or the table has fewer than two vehicles.
    """
    if not 0.0 < frac < 1.0:
        raise DriveIRLError(f"--holdout must be a share in (0, 1), got {frac}")
    key = df["episode"].astype(str) + "\x00" + df["vehicle"].astype(str)
    uniq = np.array(sorted(pd.unique(key)))
    if len(uniq) < 2:
        raise DriveIRLError(f"--holdout needs at least two vehicles, the table has {len(uniq)}")
    rng = np.random.default_rng(seed)
    n_test = int(np.clip(round(frac * len(uniq)), 1, len(uniq) - 1))
    test = set(rng.choice(uniq, size=n_test, replace=False))
    m = key.isin(test).to_numpy()
    return df[~m], df[m]


def _loglik(p: np.ndarray, y: np.ndarray) -> float:
    """Mean log of the probabilities ``p`` (N, A) of labels ``y`` (N,), floored at FLOOR."""
    q = np.maximum(p, FLOOR)
    q = q / q.sum(axis=1, keepdims=True)
    return float(np.log(q[np.arange(len(y)), y]).mean())


def _marginal(y_train: np.ndarray) -> np.ndarray:
    c = np.bincount(y_train, minlength=len(ACTIONS)).astype(float) + 1.0
    return c / c.sum()


def mdp_test_metrics(model: Any, log_pi: np.ndarray, train: pd.DataFrame, test: pd.DataFrame) -> dict[str, Any]:
    """Held-out log-likelihood of the test rows' meta-actions under an MDP policy, BC and the marginal.

    Parameters
    ----------
    model : DrivingMDP
        Its discretisation encodes the test rows.
    log_pi : numpy.ndarray, shape (S, A)
        Log-policy of the learned reward (the soft-optimal policy).
    train, test : DataFrame
        Training and test rows of one group.
    """
    idx = {a: i for i, a in enumerate(ACTIONS)}

    def decisions(d: pd.DataFrame) -> pd.DataFrame:
        return d[d["action"].notna() & ~d["crashed"].astype(bool)]

    tr, te = decisions(train), decisions(test)
    if te.empty:
        raise DriveIRLError("test set: no row with an action (a decision) in this group")
    y = te["action"].map(idx).to_numpy(int)
    s = model.disc.encode_table(te)
    learned = _loglik(np.exp(log_pi[s]), y)
    bc = fit_bc(tr, source="training rows")
    y_tr = tr["action"].map(idx).to_numpy(int)
    return {"decisions": int(len(te)), "vehicles": int(te.groupby(["episode", "vehicle"]).ngroups),
            "labels": "meta-action of each test row (from the next row)",
            "loglik_per_decision": {"learned": learned,
                                    "bc": _loglik(bc.probabilities(bc_inputs(te, side=bc.side)), y),
                                    "marginal": _loglik(np.tile(_marginal(y_tr), (len(y), 1)), y)}}


# --------------------------------------------------------------------------------------------------- IDM


@dataclass(frozen=True)
class IDMParams:
    """Intelligent Driver Model parameters (Treiber, Hennecke & Helbing 2000).

    ``a = a_max (1 - (v / v0)^4 - (s* / gap)^2)``, ``s* = s0 + v T + v (v - v_lead) / (2 sqrt(a_max b))``.
    v0 [m/s] desired speed, T [s] time headway, s0 [m] jam gap, a_max [m/s^2], b [m/s^2] comfortable braking.
    """

    v0: float = 30.0
    T: float = 1.5
    s0: float = 2.0
    a_max: float = 1.5
    b: float = 2.0

    def accel(self, v: np.ndarray, gap: np.ndarray, v_lead: np.ndarray) -> np.ndarray:
        """IDM acceleration [m/s^2]; no interaction term where ``gap`` is NaN (no leader)."""
        v = np.maximum(v, 0.0)
        star = self.s0 + np.maximum(0.0, v * self.T + v * (v - v_lead) / (2 * np.sqrt(self.a_max * self.b)))
        with np.errstate(invalid="ignore", divide="ignore"):
            inter = np.where(np.isnan(gap), 0.0, (star / np.maximum(gap, 0.1)) ** 2)
        return self.a_max * (1 - (v / self.v0) ** 4 - np.nan_to_num(inter))


def fit_idm(df: pd.DataFrame) -> IDMParams:
    """IDM parameters fitted to a table's accelerations by robust least squares (soft-L1 loss).

    Uses every row with a finite ``accel``; ``gap`` / ``leader_speed`` give the interaction (NaN: free road).
    Bounds: v0 in [5, 50] m/s, T in [0.3, 4] s, s0 in [0.5, 10] m, a_max in [0.3, 5], b in [0.5, 6] m/s^2.
    """
    d = df[np.isfinite(pd.to_numeric(df["accel"], errors="coerce").to_numpy(float))]
    if d.empty:
        return IDMParams()
    v = d["speed"].to_numpy(float)
    gap = d["gap"].to_numpy(float, na_value=np.nan)
    vl = d["leader_speed"].to_numpy(float, na_value=np.nan)
    vl = np.where(np.isnan(vl), v, vl)
    a = d["accel"].to_numpy(float)
    lo, hi = [5.0, 0.3, 0.5, 0.3, 0.5], [50.0, 4.0, 10.0, 5.0, 6.0]
    x0 = [float(np.clip(np.percentile(v, 95) * 1.05, 6.0, 49.0)), 1.5, 2.0, 1.5, 2.0]
    res = scipy.optimize.least_squares(lambda p: IDMParams(*p).accel(v, gap, vl) - a, x0, bounds=(lo, hi),
                                       loss="soft_l1", f_scale=1.0)
    return IDMParams(*map(float, res.x))


def idm_predict(params: IDMParams, cands: CandidateSet) -> np.ndarray:
    """Position ``(s, d)`` [m] at the horizon of an IDM driver from each decision, keeping its lane and
    following the recorded motion of its current leader; shape (D, 2)."""
    s0, d0, v0 = cands.start[:, 0].copy(), cands.start[:, 1], cands.start[:, 2].copy()
    G = cands.leader.shape[2]
    dt = cands.config.horizon / (G - 1)
    s, v = s0, v0
    for k in range(G - 1):
        ls, lv = cands.leader[:, 0, k], cands.leader[:, 1, k]
        gap = ls - s - 4.5  # centre distance minus a nominal length
        a = params.accel(v, gap, np.where(np.isnan(lv), v, lv))
        a = np.clip(a, -9.0, params.a_max)
        v_new = np.maximum(v + a * dt, 0.0)
        s = s + 0.5 * (v + v_new) * dt
        v = v_new
    return np.column_stack([s, d0])


def sampled_test_metrics(theta: np.ndarray, train: CandidateSet, test: CandidateSet, train_table: pd.DataFrame,
                         test_table: pd.DataFrame, *, idm: IDMParams | None = None) -> dict[str, Any]:
    """Held-out metrics of a sampled-trajectory reward (see the module docstring).

    Parameters
    ----------
    theta : numpy.ndarray, shape (K,)
    train, test : CandidateSet
        Decisions of the training and test vehicles (candidate 0 recorded).
    train_table, test_table : DataFrame
        The tables the candidates came from (``CandidateSet.rows["row"]`` are positions in them): BC inputs at the
        decisions; the IDM is fitted to the training decisions' vehicles.
    """
    if len(test) == 0:
        raise DriveIRLError("test set: no decision point in this group (vehicles shorter than the horizon?)")
    gen = test.subset(np.ones(len(test), bool))
    gen.valid = gen.valid.copy()
    gen.valid[:, 0] = False  # predict from the generated candidates only: the recorded one is the future
    P = candidate_probabilities(gen, theta)
    acts = gen.meta_actions()
    y = test.meta_actions()[:, 0]
    y_tr = train.meta_actions()[:, 0]
    P_a = np.zeros((len(test), len(ACTIONS)))
    for a in range(len(ACTIONS)):
        P_a[:, a] = np.where(acts == a, P, 0.0).sum(axis=1)
    out: dict[str, Any] = {"decisions": int(len(test)),
                           "vehicles": int(test.rows.groupby(["episode", "vehicle"]).ngroups),
                           "labels": f"meta-action of the recorded trajectory over the {test.config.horizon:g} s horizon"}
    # BC on the same labels, inputs at the decision rows
    train_table = train_table.reset_index(drop=True)
    test_table = test_table.reset_index(drop=True)
    tr_rows = train_table.loc[train.rows["row"].to_numpy()].copy()
    tr_rows["action"] = pd.array([ACTIONS[i] for i in y_tr], dtype="string")
    bc = fit_bc(tr_rows, source="training decisions")
    X_te = bc_inputs(test_table.loc[test.rows["row"].to_numpy()], side=bc.side)
    out["loglik_per_decision"] = {
        "learned": _loglik(P_a, y),
        "bc": _loglik(bc.probabilities(X_te), y),
        "marginal": _loglik(np.tile(_marginal(y_tr), (len(y), 1)), y),
    }
    best = np.where(gen.valid, P, -1.0).argmax(axis=1)
    pred = gen.end[np.arange(len(gen)), best]
    s0, d0, v0, vd = test.start.T
    T = test.config.horizon
    cv = np.column_stack([s0 + v0 * T, d0 + vd * T])
    key = train_table["episode"].astype(str) + "\x00" + train_table["vehicle"].astype(str)
    keys = set(train.rows["episode"].astype(str) + "\x00" + train.rows["vehicle"].astype(str))
    params = idm or fit_idm(train_table[key.isin(keys).to_numpy()])
    idm_end = idm_predict(params, test)
    err = lambda p: float(np.hypot(*(p - test.recorded_end).T).mean())  # noqa: E731
    out["fde_m"] = {"learned": err(pred), "constant_velocity": err(cv), "idm": err(idm_end),
                    "horizon_s": T}
    out["idm"] = {k: round(v, 3) for k, v in params.__dict__.items()}
    return out
