"""Deep maximum-entropy IRL: a torch network maps features to reward.

Paper: Wulfmeier, Ondruska & Posner, "Maximum Entropy Deep Inverse Reinforcement Learning", arXiv:1507.04888,
2015.

The MaxEnt log-likelihood depends on the reward only through the tabular reward ``r[s, a]``, and its gradient
there is "empirical minus expected visitation" (:func:`drive_irl.irl.maxent.reward_gradient` -- the same backward
and forward passes as linear MaxEnt, from ``mdp/tabular.py``). Deep MaxEnt back-propagates that gradient
through the network: ``d L / d w = sum_{s,a} dL/dr[s,a] * d r[s,a] / d w``, and ascends it with weight decay
(the paper's L2 regulariser on the network weights). With state-only features the network is evaluated once per
state and the reward broadcast over actions (the papers' setting); with state-action features once per pair.

Works on any :class:`~drive_irl.mdp.tabular.TabularMDP` linear MaxEnt takes (the testbeds, the driving MDP, the
road MDP), finite-horizon or discounted.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import torch

from drive_irl.errors import DriveIRLError
from drive_irl.irl.maxent import Demonstrations, reward_gradient
from drive_irl.mdp.tabular import SoftPlan, TabularMDP
from drive_irl.reward import FeatureSpec, Reward
from drive_irl.reward_net import RewardNet

__all__ = ["DeepMaxEntResult", "RewardNet", "StepWeightedDemonstrations", "fit_deep_maxent", "state_only_features"]


class StepWeightedDemonstrations(Demonstrations):
    """Demonstrations whose every recorded decision counts once (weight 1, not ``gamma^t``).

    :meth:`Demonstrations.weights` discounts step ``t`` by ``gamma^t``, so with discount 0.9 the 40th step of a
    demonstration weighs 0.015 and long demonstrations add almost nothing. For a *stationary* expert (the
    testbeds' optimal policy with random actions) every step is an equally good sample of ``pi(a|s)``, and the
    undiscounted sum ``sum_t log pi(a_t|s_t)`` is the log-likelihood of the trajectory's decisions under the
    soft-optimal stationary policy. The exact gradient in :func:`~drive_irl.irl.maxent.reward_gradient` holds
    for any decision weights, so only the weights change.
    """

    def step_weights(self, t: np.ndarray, discount: float) -> np.ndarray:
        """Every decision weighs 1, whatever its step."""
        return np.ones(len(t))


def state_only_features(mdp: TabularMDP) -> bool:
    """True when every action of a state has the same feature vector (state features broadcast over actions)."""
    f = mdp.features
    return bool(np.array_equal(f, np.broadcast_to(f[:, :1, :], f.shape)))


@dataclass
class DeepMaxEntResult:
    """What :func:`fit_deep_maxent` returns.

    Attributes
    ----------
    reward : Reward
        ``kind="tabular"``: the learned reward of each state (``state_<s>``; ``state_<s>_action_<a>`` with
        state-action features); ``network`` describes the architecture (save the weights with
        :meth:`save_network`).
    net : RewardNet
        The trained network (apply to new feature arrays with ``net.reward(features)``).
    r : numpy.ndarray, shape (S, A)
        Learned reward table.
    curve : list of dict
        Per iteration: ``iteration``, ``loglik`` (per demonstration), ``grad_norm`` (of dL/dr).
    plan : SoftPlan
        Backward pass at the final reward.
    """

    reward: Reward
    net: RewardNet
    r: np.ndarray
    curve: list[dict[str, float]]
    plan: SoftPlan
    diagnostics: dict[str, Any] = field(default_factory=dict)

    def save_network(self, path: str) -> None:
        """Write the network's state dict (weights only, byte-identical for the same network) atomically and
        record it in ``reward.network`` (a reward JSON saved in the same folder finds it by its file name)."""
        from pathlib import Path

        from drive_irl.weights import save_state_dict

        save_state_dict(self.net.state_dict(), path)
        self.reward.network = dict(self.reward.network or {}, path=Path(path).name, resolved_path=str(path),
                                   format="torch.state_dict")


def fit_deep_maxent(
    mdp: TabularMDP,
    demos: Demonstrations,
    *,
    horizon: int | None = None,
    hidden: Sequence[int] = (32, 32),
    lr: float = 1e-2,
    weight_decay: float = 1e-4,
    n_iter: int = 200,
    seed: int = 0,
    state_only: bool | None = None,
    optimizer: str = "adam",
    step_weights: str = "discounted",
    feature_specs: Sequence[FeatureSpec] | None = None,
    progress: Any = None,
) -> DeepMaxEntResult:
    """Fit a reward network by maximum (causal) entropy IRL.

    Each iteration: the network gives ``r`` (S, A); one backward and one forward pass give the log-likelihood
    and ``dL/dr`` (:func:`~drive_irl.irl.maxent.reward_gradient`); ``-dL/dr`` is back-propagated into the
    weights; Adam takes a step with decoupled weight decay (AdamW, the paper's weight regulariser).

    Parameters
    ----------
    mdp : TabularMDP
        Dynamics and features (S, A, K).
    demos : Demonstrations
    horizon : int, optional
        Finite horizon; ``None`` for the discounted formulation.
    hidden : sequence of int
        Hidden layer widths (``()`` makes the network linear: linear MaxEnt trained by Adam).
    lr, weight_decay : float
        AdamW step size and weight decay.
    n_iter : int
        Gradient steps.
    seed : int
        Initialisation seed (torch).
    state_only : bool, optional
        Evaluate the network per state and broadcast over actions; default: detected from the features.
    optimizer : {"adam", "lbfgs"}
        ``"adam"``: ``n_iter`` AdamW steps (the paper's first-order ascent). ``"lbfgs"``: torch's L-BFGS with a
        strong-Wolfe line search on the exact objective, at most ``n_iter`` iterations, ``weight_decay`` as an
        explicit ``weight_decay / 2 * |w|^2`` penalty (``lr`` unused).
    step_weights : {"discounted", "uniform"}
        How the demonstrated decisions are weighted in the log-likelihood: ``gamma^t`` (linear MaxEnt's
        objective) or 1 each (:class:`StepWeightedDemonstrations`: the stationary policy's likelihood, which
        uses every step of long demonstrations). With ``"uniform"`` the likelihood is larger by about
        ``length * (1 - gamma)`` per demonstration, so the same ``weight_decay`` regularises less.

    Returns
    -------
    DeepMaxEntResult

    Raises
    ------
    DriveIRLError
        If the demonstrations do not fit the MDP or the settings are invalid.

    Examples
    --------
    >>> from drive_irl.testbeds import binaryworld
    >>> world = binaryworld(8, seed=0)
    >>> demos = world.demonstrations(16, 8, seed=1)
    >>> res = fit_deep_maxent(world.mdp, demos, n_iter=5)
    >>> res.r.shape
    (64, 5)
    """
    from drive_irl.validate import finite_float, int_range, optional, positive_float, positive_int

    positive_int("n_iter", n_iter)
    positive_float("lr", lr)
    finite_float("weight_decay", weight_decay, min=0.0)
    optional(positive_int, "horizon", horizon)
    for i, h in enumerate(hidden):
        int_range(f"hidden[{i}]", h, min=1, max=4096)
    demos.check(mdp)
    if horizon is None and mdp.discount >= 1.0:
        raise DriveIRLError("fit_deep_maxent: an undiscounted MDP needs a finite horizon")
    if n_iter < 1 or lr <= 0 or weight_decay < 0:
        raise DriveIRLError(f"fit_deep_maxent: need n_iter >= 1, lr > 0, weight_decay >= 0; got {n_iter}, {lr}, {weight_decay}")
    if optimizer not in ("adam", "lbfgs"):
        raise DriveIRLError(f"fit_deep_maxent: optimizer must be 'adam' or 'lbfgs', got {optimizer!r}")
    if step_weights not in ("discounted", "uniform"):
        raise DriveIRLError(f"fit_deep_maxent: step_weights must be 'discounted' or 'uniform', got {step_weights!r}")
    if step_weights == "uniform" and not isinstance(demos, StepWeightedDemonstrations):
        demos = StepWeightedDemonstrations(demos.states, demos.actions)
    S, A, K = mdp.features.shape
    if state_only is None:
        state_only = state_only_features(mdp)
    X = mdp.features[:, 0, :] if state_only else mdp.features.reshape(S * A, K)
    sd = X.std(axis=0)
    torch.manual_seed(seed)
    net = RewardNet(K, hidden, mean=X.mean(axis=0), scale=np.where(sd > 0, sd, 1.0))
    Xt = torch.as_tensor(X, dtype=torch.float64)
    curve: list[dict[str, float]] = []
    state: dict[str, Any] = {"V": None}

    def evaluate() -> tuple[torch.Tensor, np.ndarray, float]:
        """Network output, dL/dr per network row, log-likelihood (one backward + forward pass)."""
        out = net(Xt)
        r_np = out.detach().numpy()
        r_tab = np.repeat(r_np[:, None], A, axis=1) if state_only else r_np.reshape(S, A)
        val, g_r, plan = reward_gradient(mdp, demos, r_tab, horizon=horizon, V0=state["V"])
        if horizon is None:
            state["V"] = plan.V  # warm start: successive rewards are close
        g = g_r.sum(axis=1) if state_only else g_r.reshape(-1)
        return out, g, val

    def record(val: float, g: np.ndarray) -> None:
        entry = {"iteration": len(curve) + 1, "loglik": val, "grad_norm": float(np.linalg.norm(g))}
        curve.append(entry)
        if progress is not None:
            progress(entry)

    if optimizer == "adam":
        opt = torch.optim.AdamW(net.parameters(), lr=lr, weight_decay=weight_decay)
        for _ in range(n_iter):
            opt.zero_grad()
            out, g, val = evaluate()
            out.backward(torch.as_tensor(-g, dtype=torch.float64))  # minimise -L
            opt.step()
            record(val, g)
    else:  # "lbfgs"
        # the objective is deterministic (full batch), so a quasi-Newton method with line search applies; the
        # weight decay becomes an explicit L2 term (LBFGS has none)
        params = [q for q in net.parameters() if q.requires_grad]
        opt = torch.optim.LBFGS(params, lr=1.0, max_iter=n_iter, max_eval=int(1.25 * n_iter) + 1,
                                history_size=20, line_search_fn="strong_wolfe", tolerance_grad=1e-9,
                                tolerance_change=1e-12)

        def closure() -> torch.Tensor:
            opt.zero_grad()
            out, g, val = evaluate()
            l2 = 0.5 * weight_decay * sum((q * q).sum() for q in params)
            loss = (out * torch.as_tensor(-g, dtype=torch.float64)).sum() + l2  # gradient of -L + L2
            loss.backward()
            record(val, g)
            return torch.as_tensor(-val, dtype=torch.float64) + l2.detach()

        opt.step(closure)
    V = state["V"]
    r_np = net.reward(X)
    r_tab = np.repeat(r_np[:, None], A, axis=1) if state_only else r_np.reshape(S, A)
    val, _, plan = reward_gradient(mdp, demos, r_tab, horizon=horizon, V0=V)
    if state_only:
        names = [f"state_{s}" for s in range(S)]
        w = r_np
    else:
        names = [f"state_{s}_action_{a}" for s in range(S) for a in range(A)]
        w = r_np.reshape(-1)
    specs = list(feature_specs) if feature_specs is not None else [FeatureSpec(n) for n in mdp.feature_names]
    reward = Reward(
        kind="tabular", features=[FeatureSpec(n) for n in names], weights=w,
        provenance={"method": "deep_maxent", "settings": {"hidden": list(hidden), "lr": lr, "weight_decay": weight_decay,
                                                           "n_iter": n_iter, "seed": seed, "horizon": horizon,
                                                           "optimizer": optimizer, "step_weights": step_weights,
                                                           "discount": mdp.discount, "state_only": state_only},
                    "n_demonstrations": len(demos)},
        network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": list(hidden),
                 "inputs": [s.name for s in specs]},
    )
    return DeepMaxEntResult(reward, net, r_tab, curve, plan, {"loglik": val, "state_only": state_only})
