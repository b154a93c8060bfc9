"""What a passive recording cannot tell the driving MDP: decelerations forced by the leader.

The meta-actions of a passive recording are read off the drivers' own speed changes
(:func:`drive_irl.sources.sumo.infer_actions`, :func:`drive_irl.schema.complete`). A driver who brakes because
the vehicle ahead is close and not faster is labelled ``SLOWER`` like one who chose to slow down, and the MDP
route (:mod:`drive_irl.fitting`) reads both as a preference. On the shipped SUMO motorway 86% of speedy's
``SLOWER`` steps (18% of its steps) were taken less than 2 s behind a leader it was not clearly slower than,
against 0.6% of cautious's, and the MDP route gave speedy the *lowest* speed weight.

:func:`forced_braking` measures this per group. Whether a fit's speed weight can be read as a preference is
decided by a predictive check instead (:func:`speed_check`, used by :func:`drive_irl.fitting.fit_table`): the
group's own decisions (:func:`empirical_policy`), run in the shared world model, settle at the group's speed in
the vTypes' order -- the level *is* in the decisions -- while the learned reward's soft-optimal policy may not;
where it misses, the speed and accel weights are named unsupported. Relabelling forced steps as the driver's
intended ``IDLE``, finer speed bins, longer decision periods, a closing flag, a quadratic speed reward, leaving the
constrained decisions out, a headway-dependent speed outcome and open speed-grid ends were measured on the
motorway (``bench/bench_passive_mdp.py``): open ends order the speed weights (the closed top bin made FASTER a
free IDLE there), but no variant orders speed, headway and right lane together.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from drive_irl.mdp.demonstrations import Demonstrations
from drive_irl.mdp.driving import DrivingMDP, long_run_speed

__all__ = ["FORCED_HEADWAY", "FORCED_SPEED_MARGIN", "SPEED_CHECK_TOLERANCE", "UNSUPPORTED_SHARE", "empirical_policy",
           "forced_braking", "forced_mask", "speed_check"]

#: [s] a leader closer than this time headway constrains the follower (the two-second rule; the shipped vTypes'
#: desired headways tau are 0.6, 1.2 and 2.2 s)
FORCED_HEADWAY = 2.0
#: [m/s] ... unless the follower is slower than the leader by more than this (then it is not closing in)
FORCED_SPEED_MARGIN = 1.0
#: share of a group's SLOWER decisions forced by the leader above which its speed and accel weights are flagged
UNSUPPORTED_SHARE = 0.25
#: [speed-grid steps] a learned policy whose long-run speed misses its group's own (empirical) policy's by more
#: than this in the shared world model does not carry the group's speed level (:func:`speed_check`)
SPEED_CHECK_TOLERANCE = 0.5


def forced_mask(df: pd.DataFrame, *, headway: float = FORCED_HEADWAY,
                margin: float = FORCED_SPEED_MARGIN) -> np.ndarray:
    """Rows whose driver was constrained by its leader, shape (rows,) of bool.

    A row is constrained when it has a leader (``gap`` [m] not missing) at a time headway ``gap / speed`` below
    ``headway`` [s] and the driver is not slower than that leader (``leader_speed`` [m/s]) by more than ``margin``
    [m/s]. Without a ``leader_speed`` column only the headway counts.
    """
    gap = pd.to_numeric(df["gap"], errors="coerce").to_numpy(float)
    v = df["speed"].to_numpy(float)
    vl = (pd.to_numeric(df["leader_speed"], errors="coerce").to_numpy(float) if "leader_speed" in df.columns
          else np.full(len(df), -np.inf))
    with np.errstate(invalid="ignore", divide="ignore"):
        close = gap / np.maximum(v, 0.1) < headway
        closing = ~(v - np.nan_to_num(vl, nan=-np.inf) < -margin)
    return close & closing


def forced_braking(df: pd.DataFrame, *, headway: float = FORCED_HEADWAY,
                   margin: float = FORCED_SPEED_MARGIN) -> dict:
    """How many of a table's decisions are braking forced by the leader.

    Returns
    -------
    dict
        ``decisions`` (rows with an action), ``slower_share`` (SLOWER among them), ``forced_share_of_slower``
        (SLOWER rows constrained by the leader, :func:`forced_mask`, among the SLOWER rows; 0 without any),
        ``forced_share`` (forced SLOWER rows among the decisions), ``headway_s`` and ``margin_m_s`` used.

    Examples
    --------
    >>> import pandas as pd
    >>> t = pd.DataFrame({"speed": [30.0, 30.0], "gap": [20.0, None], "leader_speed": [25.0, None],
    ...                   "action": ["SLOWER", "SLOWER"]})
    >>> forced_braking(t)["forced_share_of_slower"]
    0.5
    """
    act = df["action"].astype("string")
    dec = act.notna().to_numpy()
    slower = (act == "SLOWER").fillna(False).to_numpy(bool)
    forced = slower & forced_mask(df, headway=headway, margin=margin)
    n, ns = int(dec.sum()), int(slower.sum())
    return {"decisions": n, "slower_share": ns / n if n else 0.0,
            "forced_share_of_slower": float(forced.sum()) / ns if ns else 0.0,
            "forced_share": float(forced.sum()) / n if n else 0.0, "headway_s": headway, "margin_m_s": margin}


def empirical_policy(model: DrivingMDP, demos: Demonstrations) -> np.ndarray:
    """The demonstrations' own action frequencies per state, shape (S, A).

    One pseudo-count per state spread as the demonstrations' marginal action frequencies (a state they never
    visit gets the marginal); the crashed state keeps its single action. It is the best stationary policy on this
    state space that the demonstrations can estimate, whatever the reward.
    """
    S, A = model.mdp.n_states, model.mdp.n_actions
    s = np.concatenate([np.asarray(x) for x in demos.states])
    a = np.concatenate([np.asarray(x) for x in demos.actions])
    ok = a >= 0
    cnt = np.zeros((S, A))
    np.add.at(cnt, (s[ok], a[ok]), 1.0)
    mask = model.mdp.action_mask if model.mdp.action_mask is not None else np.ones((S, A), bool)
    cnt = cnt * mask
    marg = cnt.sum(axis=0) / max(cnt.sum(), 1.0)
    prior = marg[None, :] * mask
    prior /= np.maximum(prior.sum(axis=1, keepdims=True), 1e-12)
    pi = (cnt + prior) / (cnt.sum(axis=1, keepdims=True) + 1.0)
    return pi / pi.sum(axis=1, keepdims=True)


def speed_check(model: DrivingMDP, pi_learned: np.ndarray, demos: Demonstrations, *,
                tolerance: float = SPEED_CHECK_TOLERANCE) -> dict:
    """Does a learned reward drive at its group's speed in the shared world model? A predictive check.

    On a passive recording the speed *level* of a group enters the MDP route only through the group's decisions
    (the causal likelihood conditions on the recorded states). Those decisions do carry it: the group's own
    action frequencies per state (:func:`empirical_policy`), run in the shared world model, settle at the
    group's speed (on the shipped SUMO motorway 27.4 / 29.3 / 32.7 m/s for cautious / keep-right / speedy).
    Whether the *reward* carries it is measured here: the long-run mean speed of the learned soft-optimal
    policy (:func:`drive_irl.mdp.driving.long_run_speed`) beside the empirical policy's. A miss larger than
    ``tolerance`` speed-grid steps means the reward family cannot express the group's speed choices (on the
    motorway the learned policies of all three styles settle at 26.5-28.7 m/s, in the reverse order), so the
    speed weight is not the group's speed preference.

    Returns
    -------
    dict
        ``learned_long_run_m_s``, ``empirical_long_run_m_s`` [m/s], ``miss_m_s`` (learned - empirical),
        ``tolerance_m_s`` and ``supported`` (bool).
    """
    disc = model.disc
    step = float(np.diff(disc.speeds).mean()) if disc.n_speeds > 1 else 0.0
    learned = long_run_speed(model, pi_learned)["mean_m_s"]
    own = long_run_speed(model, empirical_policy(model, demos))["mean_m_s"]
    tol = tolerance * step
    return {"learned_long_run_m_s": round(learned, 3), "empirical_long_run_m_s": round(own, 3),
            "miss_m_s": round(learned - own, 3), "tolerance_m_s": round(tol, 3),
            "supported": bool(abs(learned - own) <= tol)}
