"""Demonstrations as state and action indices of one tabular MDP: what every IRL algorithm consumes.

It lives with the MDPs (not in an algorithm) because the MDP builders (:mod:`drive_irl.mdp.driving`) produce it
and every algorithm in :mod:`drive_irl.irl` reads it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drive_irl.errors import DriveIRLError
from drive_irl.mdp.tabular import TabularMDP

__all__ = ["Demonstrations"]


@dataclass
class Demonstrations:
    """Demonstrated trajectories as state and action indices of one TabularMDP.

    Attributes
    ----------
    states : list of numpy.ndarray of int, each shape (T_i,)
    actions : list of numpy.ndarray of int, each shape (T_i,)
        Action taken in ``states[i][t]``; ``-1`` where no decision was recorded (e.g. the final crashed state).
    """

    states: list[np.ndarray]
    actions: list[np.ndarray]

    def __post_init__(self) -> None:
        self.states = [np.asarray(s, dtype=int) for s in self.states]
        self.actions = [np.asarray(a, dtype=int) for a in self.actions]
        if len(self.states) != len(self.actions):
            raise DriveIRLError(f"{len(self.states)} state sequences but {len(self.actions)} action sequences")
        for i, (s, a) in enumerate(zip(self.states, self.actions)):
            if s.shape != a.shape:
                raise DriveIRLError(f"demonstration {i}: states shape {s.shape} != actions shape {a.shape}")
        if not self.states:
            raise DriveIRLError("no demonstrations")

    def __len__(self) -> int:
        return len(self.states)

    @property
    def max_length(self) -> int:
        return max(len(s) for s in self.states)

    def check(self, mdp: TabularMDP) -> None:
        """Raise if a state or action index lies outside ``mdp`` or an action is disallowed there."""
        S, A = mdp.n_states, mdp.n_actions
        for i, (s, a) in enumerate(zip(self.states, self.actions)):
            if len(s) and (s.min() < 0 or s.max() >= S):
                raise DriveIRLError(f"demonstration {i}: state index outside [0, {S})")
            if len(a) and (a.min() < -1 or a.max() >= A):
                raise DriveIRLError(f"demonstration {i}: action index outside [0, {A}) (or -1 for none)")
            if mdp.action_mask is not None:
                ok = a < 0
                ok |= mdp.action_mask[s, np.maximum(a, 0)]
                if not ok.all():
                    t = int(np.flatnonzero(~ok)[0])
                    raise DriveIRLError(f"demonstration {i} step {t}: action {a[t]} is not allowed in state {s[t]}")

    def p0(self, n_states: int) -> np.ndarray:
        """Empirical distribution of the first states, shape (S,)."""
        p = np.bincount([s[0] for s in self.states if len(s)], minlength=n_states).astype(float)
        return p / p.sum()

    def step_weights(self, t: np.ndarray, discount: float) -> np.ndarray:
        """Weight of the decision at step ``t`` of a demonstration: ``discount ** t``."""
        return discount ** t

    def weights(self, mdp: TabularMDP, horizon: int | None) -> tuple[np.ndarray, np.ndarray]:
        """Visit weights of the demonstrated decisions (:meth:`step_weights`), averaged over demonstrations.

        Returns ``W_sa`` of shape (S, A) (or (H, S, A) with a horizon) and the matching state weights ``W_s``.
        """
        S, A = mdp.n_states, mdp.n_actions
        H = horizon
        W_sa = np.zeros((S, A) if H is None else (H, S, A))
        for s, a in zip(self.states, self.actions):
            t = np.arange(len(s))
            w = self.step_weights(t, mdp.discount)
            keep = a >= 0
            if H is not None:
                keep &= t < H
                np.add.at(W_sa, (t[keep], s[keep], a[keep]), w[keep])
            else:
                np.add.at(W_sa, (s[keep], a[keep]), w[keep])
        W_sa /= len(self)
        return W_sa, W_sa.sum(axis=-1)
