"""Seconds per MaxEnt gradient (backward + forward pass) on gridworlds: sparse drive_irl vs a dense reference.

Gridworld of n x n states, 5 actions (4 moves and stay, 10% slip to a random neighbour), horizon H = 2n, random
linear reward over 8 features. The dense reference is the obvious numpy implementation (imitation-style):
P as an (S, A, S) array, ``Q = r + P @ V`` and ``d' = einsum(d * pi, P)`` per step. Both are timed in the same
run; the ratio is what to read (machines here are noisy).

Memory (``--part memory``, issue 21): one backward + forward pass (:func:`ziebart_gradient`) of the streaming
implementation against the old one (three full (H, S, A) float64 arrays: Q, log pi and pi, kept in this file as
``old_gradient``), each size and implementation in its own subprocess, interleaved: peak traced memory
(``tracemalloc``, numpy's allocations) and peak RSS growth during the pass, and seconds per pass (a separate
run without tracemalloc). The old implementation is skipped where its three arrays would not fit
(``--old-max-gb``).

Run: ``python bench/bench_maxent.py [--part speed|memory|all] [--sizes 16 64 128] [--mem-sizes 64 128 256]
[--repeats 3] [--quick]``; writes bench/results/maxent.json and .md (``--part speed``), maxent_memory.json and .md
(``--part memory``), or only bench/results/quick/maxent.json with ``--quick``.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.special import logsumexp

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from drive_irl.irl.maxent import ziebart_gradient  # noqa: E402
from drive_irl.mdp.tabular import TabularMDP, occupancy  # noqa: E402


def gridworld(n: int, K: int = 8, seed: int = 0) -> TabularMDP:
    S, A = n * n, 5
    moves = [(-1, 0), (1, 0), (0, -1), (0, 1), (0, 0)]
    r, c = np.divmod(np.arange(S), n)
    target = np.empty((A, S), dtype=int)
    for a, (dr, dc) in enumerate(moves):
        target[a] = np.clip(r + dr, 0, n - 1) * n + np.clip(c + dc, 0, n - 1)
    rows, cols, vals = [], [], []
    for a in range(A):
        for b in range(A):
            p = 0.9 + 0.02 if a == b else 0.02
            rows.append(np.arange(S) * A + a)
            cols.append(target[b])
            vals.append(np.full(S, p))
    P = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(S * A, S))
    rng = np.random.default_rng(seed)
    feats = rng.random((S, K))
    p0 = np.zeros(S)
    p0[0] = 1.0
    return TabularMDP(P, A, feats, p0, [f"f{i}" for i in range(K)], discount=1.0)


def dense_gradient(P: np.ndarray, feats: np.ndarray, theta: np.ndarray, p0: np.ndarray, H: int, emp: np.ndarray):
    """The obvious dense implementation: P (S, A, S), time-indexed soft VI, forward pass, counts."""
    S, A, _ = P.shape
    P2 = P.reshape(S * A, S)  # BLAS matrix-vector products, not einsum loops
    r = np.repeat((feats @ theta)[:, None], A, axis=1)
    V = np.zeros(S)
    pis = np.empty((H, S, A))
    for t in range(H - 1, -1, -1):
        Q = r + (P2 @ V).reshape(S, A)
        V = logsumexp(Q, axis=1)
        pis[t] = np.exp(Q - V[:, None])
    d = p0.copy()
    D = np.zeros(S)
    for t in range(H):
        D += d
        d = (d[:, None] * pis[t]).ravel() @ P2
    return emp - D @ feats


def old_gradient(mdp: TabularMDP, theta: np.ndarray, empirical: np.ndarray, H: int) -> tuple[np.ndarray, np.ndarray]:
    """The pre-issue-21 pass: soft VI keeping (H, S) V and (H, S, A) Q, log_pi; pi = exp(log_pi); forward pass."""
    S, A = mdp.n_states, mdp.n_actions
    r = mdp.reward(theta)
    Vs, Qs = np.empty((H, S)), np.empty((H, S, A))
    Vn = np.zeros(S)
    for t in range(H - 1, -1, -1):
        Q = r + mdp.discount * (mdp.P @ Vn).reshape(S, A)
        m = Q.max(axis=1)
        Vn = m + np.log(np.exp(Q - m[:, None]).sum(axis=1))
        Vs[t], Qs[t] = Vn, Q
    log_pi = Qs - Vs[:, :, None]
    pi = np.exp(log_pi)
    D = occupancy(mdp, pi, horizon=H)
    return empirical - np.einsum("sa,sak->k", D, mdp.features), D


def one_pass(n: int, impl: str, mode: str, repeats: int) -> dict:
    """Child process: one size, one implementation; time (no tracing) or memory (tracemalloc + RSS)."""
    import tracemalloc

    mdp = gridworld(n)
    H = 2 * n
    theta = np.random.default_rng(1).normal(size=mdp.n_features)
    emp = np.zeros(mdp.n_features)
    fn = (lambda: ziebart_gradient(mdp, theta, emp, horizon=H)) if impl == "new" else \
        (lambda: old_gradient(mdp, theta, emp, H))
    mdp.PT  # build the lazily cached transpose outside the measured pass (both implementations use it)
    out: dict = {"n": n, "impl": impl, "horizon": H}
    if mode == "time":
        ts = []
        for _ in range(repeats):
            t = time.perf_counter()
            g, D = fn()
            ts.append(time.perf_counter() - t)
        out["seconds"] = min(ts)
        out["checksum"] = [float(x) for x in g]
    else:
        rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        tracemalloc.start()
        fn()
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        out["peak_traced_MB"] = peak / 2**20
        out["rss_growth_MB"] = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0) / 1024
    return out


def run_child(n: int, impl: str, mode: str, repeats: int) -> dict:
    cmd = [sys.executable, __file__, "--child", str(n), impl, mode, "--repeats", str(repeats)]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads(res.stdout.strip().splitlines()[-1])


def memory_part(sizes: list[int], repeats: int, old_max_gb: float) -> list[dict]:
    rows = []
    for n in sizes:
        S, A, H = n * n, 5, 2 * n
        old_gb = 3 * H * S * A * 8 / 2**30
        impls = ["old", "new"] if old_gb <= old_max_gb else ["new"]
        row: dict = {"n": n, "states": S, "horizon": H, "SAH": S * A * H, "old_three_arrays_GB": old_gb}
        res: dict = {}
        for mode in ("mem", "time"):
            for impl in impls:  # interleaved: old then new, per size and mode
                res[(impl, mode)] = run_child(n, impl, mode, repeats if n <= 128 else 1)
        for impl in impls:
            row[f"{impl}_seconds"] = res[(impl, "time")]["seconds"]
            row[f"{impl}_peak_traced_MB"] = res[(impl, "mem")]["peak_traced_MB"]
            row[f"{impl}_rss_growth_MB"] = res[(impl, "mem")]["rss_growth_MB"]
            row[f"{impl}_ns_per_SAH"] = row[f"{impl}_seconds"] / (S * A * H) * 1e9
        if "old" in impls:
            row["speed_ratio_old_over_new"] = row["old_seconds"] / row["new_seconds"]
            row["memory_ratio_old_over_new"] = row["old_peak_traced_MB"] / row["new_peak_traced_MB"]
            row["max_abs_diff"] = float(np.max(np.abs(np.array(res[("old", "time")]["checksum"])
                                                      - np.array(res[("new", "time")]["checksum"]))))
        else:
            row["note"] = f"old implementation skipped: its three (H, S, A) arrays need {old_gb:.1f} GiB"
        rows.append(row)
        print(json.dumps(row), flush=True)
    return rows


def memory_table(rows: list[dict]) -> str:
    lines = ["| grid | H | S*A*H | old peak [MB] | new peak [MB] | old RSS growth [MB] | new RSS growth [MB] | "
             "old [s] | new [s] | old / new time | new ns per S*A*H | max diff |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        def f(k, fmt):
            return format(r[k], fmt) if k in r else "-"
        lines.append(f"| {r['n']}x{r['n']} | {r['horizon']} | {r['SAH']:,} | {f('old_peak_traced_MB', '.0f')} | "
                     f"{f('new_peak_traced_MB', '.0f')} | {f('old_rss_growth_MB', '.0f')} | "
                     f"{f('new_rss_growth_MB', '.0f')} | {f('old_seconds', '.2f')} | {f('new_seconds', '.2f')} | "
                     f"{f('speed_ratio_old_over_new', '.2f')} | {f('new_ns_per_SAH', '.1f')} | "
                     f"{f('max_abs_diff', '.1e')} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[16, 64, 128])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--dense-max-gb", type=float, default=2.0, help="skip the dense reference above this size")
    ap.add_argument("--part", choices=["speed", "memory", "all"], default="all",
                    help="speed: sparse vs dense reference; memory: streaming vs old full-array pass")
    ap.add_argument("--mem-sizes", type=int, nargs="+", default=[64, 128, 256],
                    help="grid side lengths of the memory part (H = 2 n; add 512 for the 2 GB, 15-minute case)")
    ap.add_argument("--old-max-gb", type=float, default=6.0,
                    help="skip the old implementation where its three (H, S, A) arrays exceed this [GiB]")
    ap.add_argument("--quick", action="store_true",
                    help="64x64 only, best of 3 passes per implementation (about 8 CPU s); writes only "
                         "bench/results/quick/maxent.json")
    ap.add_argument("--child", nargs=3, metavar=("N", "IMPL", "MODE"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(one_pass(int(args.child[0]), args.child[1], args.child[2], args.repeats)))
        return
    out = Path(__file__).parent / "results"
    if args.quick:
        from quick import write_quick

        # one size (64x64, H = 128: 2.6 M S*A*H, a 0.4 s pass): 32x32 took 0.1 s, too short to time on a busy
        # machine, and every size costs four child processes' imports
        sizes = [64]
        mem = memory_part(sizes, 3, args.old_max_gb)  # best of 3 passes: the time children only
        m = {}
        for r in mem:
            for k in ("old_seconds", "new_seconds", "new_ns_per_SAH", "old_peak_traced_MB", "new_peak_traced_MB",
                      "speed_ratio_old_over_new"):
                m[f"{r['n']}x{r['n']}.{k}"] = r[k]
        write_quick("maxent", m, lower_is_better={k: not k.endswith("old_over_new") for k in m},
                    settings={"sizes": sizes, "repeats": 3})
        print(memory_table(mem))
        return
    if args.part in ("memory", "all"):
        mem = memory_part(args.mem_sizes, args.repeats, args.old_max_gb)
        out.mkdir(exist_ok=True)
        (out / "maxent_memory.json").write_text(json.dumps(mem, indent=2))
        (out / "maxent_memory.md").write_text(memory_table(mem))
        print(memory_table(mem))
        if args.part == "memory":
            return
    rows = []
    for n in args.sizes:
        mdp = gridworld(n)
        S, A, H = n * n, 5, 2 * n
        theta = np.random.default_rng(1).normal(size=mdp.n_features)
        emp = np.zeros(mdp.n_features)
        ts = []
        for _ in range(args.repeats):
            t = time.perf_counter()
            g, _ = ziebart_gradient(mdp, theta, emp, horizon=H)
            ts.append(time.perf_counter() - t)
        row = {"n": n, "states": S, "actions": A, "horizon": H, "sparse_s": min(ts),
               "sparse_ns_per_SAH": min(ts) / (S * A * H) * 1e9, "transitions_MB_sparse": mdp.P.data.nbytes * 3 / 2**20}
        gb = S * A * S * 8 / 2**30
        row["transitions_MB_dense"] = gb * 1024
        if gb <= args.dense_max_gb:
            P = mdp.P.toarray().reshape(S, A, S)
            td = []
            for _ in range(max(1, args.repeats if n <= 32 else 1)):
                t = time.perf_counter()
                gd = dense_gradient(P, mdp.features[:, 0, :], theta, mdp.p0, H, emp)
                td.append(time.perf_counter() - t)
            del P
            row["dense_s"] = min(td)
            row["speedup"] = row["dense_s"] / row["sparse_s"]
            row["max_abs_diff"] = float(np.max(np.abs(gd - g)))
        else:
            row["dense_s"] = None
            row["note"] = f"dense reference skipped: its transitions need {gb:.1f} GiB"
        rows.append(row)
        print(json.dumps(row))
    out.mkdir(exist_ok=True)
    (out / "maxent.json").write_text(json.dumps(rows, indent=2))
    lines = ["| grid | S*A*H | sparse [s] | dense [s] | dense / sparse | sparse ns per S*A*H | dense P [MB] |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        d = f"{r['dense_s']:.3f}" if r.get("dense_s") else "-"
        sp_ = f"{r['speedup']:.0f}x" if r.get("speedup") else r.get("note", "-")
        lines.append(f"| {r['n']}x{r['n']} | {r['states'] * 5 * r['horizon']:,} | {r['sparse_s']:.3f} | {d} | {sp_} | "
                     f"{r['sparse_ns_per_SAH']:.1f} | {r['transitions_MB_dense']:.0f} |")
    (out / "maxent.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
