"""drive_irl's own ESS / R-hat, retired from the library for ArviZ's (a helper module, not a test file).

Kept here as the reference the agreement test (tests/test_bayes_arviz.py) checks ArviZ against: Stan / BDA3
multi-chain ESS with Geyer's initial monotone sequence on rank-normalised split chains, and rank-normalised
split R-hat, max of bulk and folded (Vehtari et al. 2021).
"""

import math

import numpy as np


def _autocov_fft(x: np.ndarray) -> np.ndarray:
    n = len(x)
    x = x - x.mean()
    f = np.fft.rfft(x, n=2 * n)
    ac = np.fft.irfft(f * np.conj(f))[:n] / n
    return ac


def _split(x: np.ndarray) -> np.ndarray:
    """(chains, draws) -> (2 chains, draws // 2): split-chain diagnostics detect within-chain drift."""
    n = x.shape[1] // 2
    return np.concatenate([x[:, :n], x[:, x.shape[1] - n:]], axis=0)


def _rank_normalise(x: np.ndarray) -> np.ndarray:
    from scipy.stats import norm, rankdata

    r = rankdata(x, method="average").reshape(x.shape)
    return norm.ppf((r - 0.375) / (x.size + 0.25))


def _ess_raw(x: np.ndarray) -> float:
    """Multi-chain ESS (Stan / BDA3 with Geyer's initial monotone sequence) of ``x`` shaped (chains, draws)."""
    m, n = x.shape
    if n < 4 or not np.all(np.isfinite(x)):
        return float("nan")
    acov = np.array([_autocov_fft(c) for c in x])
    chain_mean = x.mean(axis=1)
    chain_var = acov[:, 0] * n / (n - 1.0)
    W = chain_var.mean()
    var_plus = W * (n - 1.0) / n + (chain_mean.var(ddof=1) if m > 1 else 0.0)
    if var_plus <= 0:
        return float("nan")  # constant draws: no information about mixing
    rho = 1.0 - (W - acov.mean(axis=0)) / var_plus
    rho[0] = 1.0
    # Geyer: sum pairs while positive, force them monotone
    t, total, prev = 0, 0.0, np.inf
    while t + 1 < n:
        pair = rho[t] + rho[t + 1]
        if pair < 0:
            break
        pair = min(pair, prev)
        total += pair
        prev = pair
        t += 2
    tau = -1.0 + 2.0 * total
    tau = max(tau, 1.0 / math.log10(m * n)) if m * n > 1 else tau
    return float(m * n / tau)


def ess(x: np.ndarray) -> float:
    """Bulk effective sample size of draws ``x`` shaped (chains, draws): rank-normalised, split chains."""
    x = np.asarray(x, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    if np.ptp(x) == 0:
        return float("nan")
    return _ess_raw(_rank_normalise(_split(x)))


def rhat(x: np.ndarray) -> float:
    """Rank-normalised split R-hat (Vehtari et al. 2021) of draws shaped (chains, draws); max of bulk and tail."""
    x = np.asarray(x, dtype=float)
    if x.ndim != 2 or x.shape[0] < 2 or x.shape[1] < 4:
        return float("nan")
    if np.ptp(x) == 0:
        return float("nan")

    def _r(y: np.ndarray) -> float:
        n = y.shape[1]
        W = y.var(axis=1, ddof=1).mean()
        B = n * y.mean(axis=1).var(ddof=1)
        if W <= 0:
            return float("inf") if B > 0 else float("nan")
        return float(math.sqrt(((n - 1) / n * W + B / n) / W))

    s = _split(x)
    bulk = _r(_rank_normalise(s))
    folded = _r(_rank_normalise(np.abs(s - np.median(s))))
    return max(bulk, folded)
