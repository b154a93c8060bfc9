"""The deep driving reward's network (deep MaxEnt, Wulfmeier et al. 2015): an MLP over standardised features.

In a module of its own because it imports torch: :mod:`drive_irl.networks` imports it only when a deep reward's
weights are loaded, so that reading linear rewards and predicting routes never pays torch's import.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
from torch import nn

__all__ = ["RewardNet"]


class RewardNet(nn.Module):
    """A fully connected reward network ``features (..., K) -> reward (...)``.

    ``hidden`` gives the widths of the hidden layers (ReLU); the output layer is linear. Inputs are standardised
    with the mean and scale stored in the network (buffers), so a saved network applies to new maps as is.
    """

    def __init__(self, n_features: int, hidden: Sequence[int] = (32, 32), *, mean: np.ndarray | None = None,
                 scale: np.ndarray | None = None) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        d = n_features
        for h in hidden:
            layers += [nn.Linear(d, h), nn.ReLU()]
            d = h
        layers.append(nn.Linear(d, 1))
        self.body = nn.Sequential(*layers)
        self.hidden = tuple(int(h) for h in hidden)
        self.register_buffer("mean", torch.as_tensor(np.zeros(n_features) if mean is None else mean, dtype=torch.float64))
        self.register_buffer("scale", torch.as_tensor(np.ones(n_features) if scale is None else scale, dtype=torch.float64))
        self.double()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.body((x - self.mean) / self.scale).squeeze(-1)

    def reward(self, features: np.ndarray) -> np.ndarray:
        """Reward of feature vectors ``features[..., K]`` as a numpy array of the leading shape."""
        with torch.no_grad():
            return self(torch.as_tensor(np.asarray(features, dtype=float))).numpy()
