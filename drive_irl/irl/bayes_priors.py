"""Priors of Bayesian IRL (Ramachandran & Amir 2007): over the reward weights (Gaussian, Laplace, Beta, uniform box)
and over the demonstrator's confidence alpha, with their log densities and gradients; the prior-spec parser."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.special import expit

from drive_irl.errors import DriveIRLError


class BayesianError(DriveIRLError):
    """Improper Bayesian-IRL settings or inputs, refused before any sampling starts."""


# ================================================================================================== priors
@dataclass(frozen=True)
class Prior:
    """Independent prior on each reward weight.

    Attributes
    ----------
    kind : {"gaussian", "laplace", "beta", "uniform"}
        ``gaussian``: N(loc, scale^2). ``laplace``: density ``exp(-|theta - loc| / scale) / (2 scale)`` (the
        paper shows Ng & Russell's LP IRL is BIRL with this prior). ``beta``: Beta(a, b) stretched onto
        ``[low, high]`` (the paper's prior for rewards with a few large values). ``uniform``: the box
        ``[low, high]``.
    loc, scale : float
        Gaussian/Laplace location and scale (scale > 0).
    a, b : float
        Beta shape parameters (> 0).
    low, high : float
        Support of the bounded priors (low < high).
    """

    kind: str = "gaussian"
    loc: float = 0.0
    scale: float = 1.0
    a: float = 0.5
    b: float = 0.5
    low: float = -1.0
    high: float = 1.0

    def __post_init__(self) -> None:
        if self.kind not in ("gaussian", "laplace", "beta", "uniform"):
            raise BayesianError(f"prior kind {self.kind!r}: expected one of gaussian, laplace, beta, uniform")
        vals = [self.loc, self.scale, self.a, self.b, self.low, self.high]
        if not all(np.isfinite(v) for v in vals):
            raise BayesianError(f"prior {self.kind}: parameters must be finite, got {self.describe()}")
        if self.kind in ("gaussian", "laplace") and self.scale <= 0:
            raise BayesianError(f"prior {self.kind}: scale must be > 0, got {self.scale}")
        if self.kind == "beta" and (self.a <= 0 or self.b <= 0):
            raise BayesianError(f"prior beta: shape parameters a, b must be > 0, got a={self.a}, b={self.b}")
        if self.bounded and not self.low < self.high:
            raise BayesianError(f"prior {self.kind}: need low < high, got low={self.low}, high={self.high}")

    @property
    def bounded(self) -> bool:
        return self.kind in ("beta", "uniform")

    @property
    def bounds(self) -> tuple[float, float]:
        return (self.low, self.high) if self.bounded else (-np.inf, np.inf)

    def describe(self) -> dict[str, Any]:
        if self.kind in ("gaussian", "laplace"):
            return {"kind": self.kind, "loc": self.loc, "scale": self.scale}
        if self.kind == "beta":
            return {"kind": "beta", "a": self.a, "b": self.b, "low": self.low, "high": self.high}
        return {"kind": "uniform", "low": self.low, "high": self.high}

    def in_support(self, theta: np.ndarray) -> np.ndarray:
        """Boolean array: which components lie in the support (open interval for bounded priors)."""
        theta = np.asarray(theta, dtype=float)
        if self.bounded:
            return (theta > self.low) & (theta < self.high)
        return np.isfinite(theta)

    def logpdf(self, theta: np.ndarray) -> float:
        """Sum of the component log-densities; ``-inf`` outside the support."""
        th = np.asarray(theta, dtype=float)
        if not self.in_support(th).all():
            return -np.inf
        if self.kind == "gaussian":
            z = (th - self.loc) / self.scale
            return float(np.sum(-0.5 * z * z - math.log(self.scale) - 0.5 * math.log(2 * math.pi)))
        if self.kind == "laplace":
            return float(np.sum(-np.abs(th - self.loc) / self.scale - math.log(2 * self.scale)))
        w = self.high - self.low
        if self.kind == "uniform":
            return float(-th.size * math.log(w))
        x = (th - self.low) / w
        lb = math.lgamma(self.a) + math.lgamma(self.b) - math.lgamma(self.a + self.b)
        return float(np.sum((self.a - 1) * np.log(x) + (self.b - 1) * np.log1p(-x) - lb - math.log(w)))

    def grad_logpdf(self, theta: np.ndarray) -> np.ndarray:
        """Gradient of :meth:`logpdf` inside the support, shape of ``theta`` (Laplace: a subgradient, 0 at loc)."""
        th = np.asarray(theta, dtype=float)
        if self.kind == "gaussian":
            return -(th - self.loc) / self.scale**2
        if self.kind == "laplace":
            return -np.sign(th - self.loc) / self.scale
        if self.kind == "uniform":
            return np.zeros_like(th)
        w = self.high - self.low
        x = (th - self.low) / w
        return ((self.a - 1) / x - (self.b - 1) / (1 - x)) / w

    def sample(self, rng: np.random.Generator, size: int) -> np.ndarray:
        if self.kind == "gaussian":
            return rng.normal(self.loc, self.scale, size)
        if self.kind == "laplace":
            return rng.laplace(self.loc, self.scale, size)
        if self.kind == "uniform":
            return rng.uniform(self.low, self.high, size)
        return self.low + (self.high - self.low) * rng.beta(self.a, self.b, size)

    # Unconstrained coordinates for gradient samplers: bounded priors through theta = low + w * sigmoid(u).
    def to_theta(self, u: np.ndarray) -> np.ndarray:
        if not self.bounded:
            return np.asarray(u, dtype=float)
        return self.low + (self.high - self.low) * expit(u)

    def to_u(self, theta: np.ndarray) -> np.ndarray:
        th = np.asarray(theta, dtype=float)
        if not self.bounded:
            return th
        x = (th - self.low) / (self.high - self.low)
        return np.log(x) - np.log1p(-x)

    def logpdf_u(self, u: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
        """Log-density of the prior in ``u`` coordinates (Jacobian included), its gradient, and dtheta/du."""
        u = np.asarray(u, dtype=float)
        if not self.bounded:
            return self.logpdf(u), self.grad_logpdf(u), np.ones_like(u)
        w = self.high - self.low
        s = expit(u)
        log_s, log_1ms = -np.logaddexp(0, -u), -np.logaddexp(0, u)  # log sigmoid(u), log(1 - sigmoid(u))
        a, b = (1.0, 1.0) if self.kind == "uniform" else (self.a, self.b)
        lb = math.lgamma(a) + math.lgamma(b) - math.lgamma(a + b)
        # Beta(a, b) density in x = sigmoid(u) times dx/du = x (1 - x): x^a (1-x)^b / B(a, b)
        lp = float(np.sum(a * log_s + b * log_1ms - lb))
        return lp, a * (1 - s) - b * s, w * s * (1 - s)


def parse_prior(spec: str | Prior | dict[str, Any] | None) -> Prior:
    """A :class:`Prior` from a short string (the CLI's ``--prior``), a dict or a Prior.

    Strings: ``"gaussian[:loc,scale]"``, ``"laplace[:loc,scale]"``, ``"beta[:a,b[,low,high]]"``,
    ``"uniform[:low,high]"``. Example: ``parse_prior("beta:0.5,0.5,-1,1")``.

    Raises
    ------
    BayesianError
        Unknown kind, wrong number of parameters, or parameters out of range.
    """
    if spec is None:
        return Prior()
    if isinstance(spec, Prior):
        return spec
    if isinstance(spec, dict):
        try:
            return Prior(**spec)
        except TypeError as exc:
            raise BayesianError(f"prior {spec}: {exc}") from None
    text = str(spec).strip().lower()
    kind, _, rest = text.partition(":")
    names = {"gaussian": ("loc", "scale"), "normal": ("loc", "scale"), "laplace": ("loc", "scale"),
             "beta": ("a", "b", "low", "high"), "uniform": ("low", "high"), "box": ("low", "high")}
    if kind not in names:
        raise BayesianError(f"prior {spec!r}: unknown kind {kind!r}; expected gaussian, laplace, beta or uniform "
                            "(e.g. 'gaussian:0,1', 'beta:0.5,0.5,-1,1', 'uniform:-1,1')")
    try:
        vals = [float(v) for v in rest.split(",")] if rest else []
    except ValueError:
        raise BayesianError(f"prior {spec!r}: parameters must be numbers separated by commas") from None
    keys = names[kind]
    if len(vals) > len(keys) or (kind == "beta" and len(vals) not in (0, 2, 4)) or (
            kind not in ("beta",) and len(vals) not in (0, len(keys))):
        raise BayesianError(f"prior {spec!r}: expected parameters {','.join(keys)}, got {len(vals)} values")
    kind = {"normal": "gaussian", "box": "uniform"}.get(kind, kind)
    return Prior(kind, **dict(zip(keys, vals)))


@dataclass(frozen=True)
class AlphaPrior:
    """Log-normal prior on the demonstrator's confidence: ``log alpha ~ N(mu, sigma^2)``."""

    mu: float = 0.0
    sigma: float = 1.5

    def __post_init__(self) -> None:
        if not (np.isfinite(self.mu) and np.isfinite(self.sigma) and self.sigma > 0):
            raise BayesianError(f"alpha prior: need finite mu and sigma > 0, got mu={self.mu}, sigma={self.sigma}")

    def logpdf_log(self, log_alpha: float) -> tuple[float, float]:
        """Density of ``log alpha`` (the coordinate the samplers move in) and its derivative."""
        z = (log_alpha - self.mu) / self.sigma
        return -0.5 * z * z - math.log(self.sigma) - 0.5 * math.log(2 * math.pi), -z / self.sigma

    def logpdf(self, alpha: float) -> tuple[float, float]:
        """Density of ``alpha`` itself (for MAP) and its derivative in ``alpha``."""
        la = math.log(alpha)
        lp, g = self.logpdf_log(la)
        return lp - la, (g - 1.0) / alpha
