"""Deep MaxEnt settings chosen on a tuning map that the EVD experiments do not use, and the diagnostics of why
deep MaxEnt's EVD stays above the paper's.

Binaryworld and Objectworld 32x32 (Objectworld with the Euclidean reward, the default), map seed 7 (the
experiments use seeds 0-2), 128 demonstrations of 16 steps (seed 107), transfer to 2 new maps (seeds 20000,
20001); deep MaxEnt MLP 64-64, at most 200 iterations.

* ``tuning``: AdamW (weight decay 1e-4, lr 0.01) against L-BFGS with L2 0.01, 0.03, 0.1, 0.3; the chosen L2 is
  the one with the lowest mean of training and transfer EVD.
* ``convergence``: the chosen setting with 1000 L-BFGS iterations instead of 200.
* ``diagnostics``: what bounds the EVD (each at the chosen L2 unless it says otherwise):
  ``exact`` -- the expert's exact expected visit weights instead of sampled demonstrations (infinite data);
  ``soft5`` -- demonstrations from the soft-optimal (Boltzmann) policy of 5 x the true reward (Levine's toolkit
  samples its examples from such a policy, with R_SCALE = 5), sampled and exact;
  ``n1024`` -- 1024 sampled demonstrations; ``uniform`` -- every step weighted 1 (``step_weights="uniform"``);
  ``128-128``, ``32-32``, ``64-64-64`` -- other widths; ``true-features`` -- linear MaxEnt on the two indicator
  features that define the reward (Binaryworld: exactly 4 / exactly 5 blue; Objectworld: the three reward
  regions), i.e. a perfect representation.

Writes ``bench/results/deep_tuning.json`` and prints a table.

``--expert optimal``: the same tuning for the demonstrator of Levine's toolkit (``sampleexamples`` with a
standard MDP): the optimal action at every step, the world's determinism 0.7 randomising 30 % of the moves. The
L2 grid reaches lower (0.001) because a deterministic demonstrator needs less smoothing; diagnostics
``convergence`` and ``exact`` (the expected visit weights of the optimal policy). Writes
``bench/results/deep_tuning_optimal.json``.

    OMP_NUM_THREADS=1 python bench/bench_deep_tuning.py                   # about 8 minutes of CPU
    OMP_NUM_THREADS=1 python bench/bench_deep_tuning.py --expert optimal  # about 3 minutes of CPU

``--objectworld-features discrete``: deep MaxEnt on Objectworld's 128 discrete features (the ones linear
MaxEnt gets) instead of the 4 continuous distances; Objectworld only, ``deep_tuning[_optimal]_discrete.json``.

``--length 100 --step-weights uniform`` (with ``--expert optimal``): the toolkit's own estimator. Levine's
``runtest`` samples demonstrations of 100 steps by default, and its ``maxentrun`` counts every demonstrated step
once (``mu_sa += 1``) with the initial distribution ``initD = counts - gamma P^T counts`` that makes those counts
a discounted occupancy: the stationary policy's likelihood of every decision, ``step_weights="uniform"``.
``--architectures`` adds other depths and widths at the chosen L2, three network initialisations each. Suffixes
``_L100_uniform`` and ``_architectures`` name the output file.

``--quick``: the same tuning on 16x16 maps (Objectworld with 16 objects), 64 demonstrations, MLP 32-32 at most 20
iterations, L2 grid 0.01 / 0.1, and of the diagnostics only ``exact`` and ``true-features``; writes only ``bench/results/quick/deep_tuning.json``::

    OMP_NUM_THREADS=1 nice python bench/bench_deep_tuning.py --quick               # about a minute of CPU
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch

from drive_irl.irl.deep import fit_deep_maxent
from drive_irl.irl.maxent import Demonstrations, fit_maxent
from drive_irl.schema import atomic_write
from drive_irl.testbeds import Testbed, binaryworld, objectworld

L2_GRID = (1e-2, 3e-2, 1e-1, 3e-1)
L2_GRID_OPTIMAL = (1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1)


class ExactVisits(Demonstrations):
    """The expected visit weights of ``n``-step demonstrations from ``policy`` (the infinite-data limit)."""

    def __init__(self, world: Testbed, policy: np.ndarray, length: int, uniform: bool = False) -> None:
        super().__init__([np.zeros(1, int)], [np.zeros(1, int)])
        self.world, self.policy, self.length, self.uniform = world, policy, length, uniform

    def weights(self, mdp, horizon):
        d = mdp.p0.copy()
        W = np.zeros_like(self.policy)
        for t in range(self.length):
            sa = d[:, None] * self.policy
            W += (1.0 if self.uniform else mdp.discount ** t) * sa
            d = mdp.PT @ sa.ravel()
        return W, W.sum(axis=1)


def eps_greedy(world: Testbed, eps: float = 0.3) -> np.ndarray:
    S, A = world.n_states, world.mdp.n_actions
    pi = np.full((S, A), eps / A)
    pi[np.arange(S), world.optimal_policy()] += 1.0 - eps
    return pi


def true_indicators(world: Testbed) -> np.ndarray:
    r = world.true_reward
    return np.stack([r == v for v in np.unique(r) if v != 0], axis=1).astype(float)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--expert", choices=["eps-greedy", "optimal"], default="eps-greedy")
    ap.add_argument("--length", type=int, default=16, help="steps per demonstration (the toolkit's default is 100)")
    ap.add_argument("--step-weights", choices=["discounted", "uniform"], default="discounted",
                    help="weight of a demonstrated step: gamma^t, or 1 as in Levine's maxentrun")
    ap.add_argument("--architectures", action="store_true",
                    help="with --expert optimal: also other depths and widths, three initialisations each")
    ap.add_argument("--objectworld-features", choices=["continuous", "discrete"], default="continuous",
                    help="deep MaxEnt's Objectworld features; 'discrete' runs Objectworld only")
    ap.add_argument("--quick", action="store_true",
                    help="16x16 maps, 64 demonstrations, MLP 32-32 at most 20 iterations, L2 0.01 / 0.1, the exact-"
                         "visits and true-features diagnostics; writes only bench/results/quick/deep_tuning.json")
    args = ap.parse_args(argv)
    if args.quick and (args.architectures or args.objectworld_features != "continuous"):
        ap.error("--quick runs the default tuning: it takes no --architectures or --objectworld-features")
    # the experiment's sizes; --quick: the same pipeline on maps a quarter the area
    size, n_objects, n_demos, n_iter, hidden = (16, 16, 64, 20, (32, 32)) if args.quick else (32, 64, 128, 200, (64, 64))
    c0, w0 = time.process_time(), time.perf_counter()
    torch.set_num_threads(1)
    optimal = args.expert == "optimal"
    uniform = args.step_weights == "uniform"
    if uniform and not optimal:
        ap.error("--step-weights uniform is run with --expert optimal (the toolkit's setting)")
    grid = L2_GRID_OPTIMAL if optimal else L2_GRID
    if args.quick:
        grid = (1e-2, 1e-1)
    rows = []

    def fit(world, key, others, demos, tag, wd, opt="lbfgs", hidden=hidden, n_iter=n_iter, init_seed=0, **kw):
        t0 = time.process_time()
        kw.setdefault("step_weights", args.step_weights)
        if isinstance(demos, ExactVisits):
            # ExactVisits weighs its own steps (uniform or not); "uniform" would make fit_deep_maxent re-wrap it as
            # StepWeightedDemonstrations of its placeholder states and lose the exact weights
            kw["step_weights"] = "discounted"
        res = fit_deep_maxent(world.mdp_with(key), demos, hidden=hidden, n_iter=n_iter, lr=1e-2, weight_decay=wd,
                              optimizer=opt, seed=init_seed, **kw)
        row = {"world": world.name, "run": tag, "optimizer": opt, "weight_decay": wd, "hidden": list(hidden),
               "init_seed": init_seed,
               "evaluations": len(res.curve), "cpu_seconds": time.process_time() - t0,
               "evd_train": world.evd(res.r[:, 0]),
               "evd_transfer": float(np.mean([o.evd(res.net.reward(o.features[key])) for o in others])),
               "loglik": res.curve[-1]["loglik"]}
        rows.append(row)
        print(f"{world.name:12s} {tag:16s} {opt:6s} L2 {wd:<7g} {'-'.join(map(str, hidden)):11s} init {init_seed} "
              f"EVD train {row['evd_train']:.3f} transfer {row['evd_transfer']:.3f} ({row['cpu_seconds']:.0f} s CPU)",
              flush=True)
        return row

    chosen = {}
    discrete = args.objectworld_features == "discrete"
    for name in (("objectworld",) if discrete else ("binaryworld", "objectworld")):
        world = binaryworld(size, seed=7) if name == "binaryworld" else objectworld(size, seed=7, n_objects=n_objects)
        key = "bits" if name == "binaryworld" else args.objectworld_features
        others = [world.new_map(20_000 + j) for j in range(2)]
        demos = world.demonstrations(n_demos, args.length, seed=107, random_action=0.0 if optimal else 0.3)
        fit(world, key, others, demos, "tuning", 1e-4, opt="adam")
        tuned = [fit(world, key, others, demos, "tuning", wd) for wd in grid]
        best = min(tuned, key=lambda r: r["evd_train"] + r["evd_transfer"])["weight_decay"]
        chosen[name] = best
        if not args.quick:  # 5x the iterations: more than the rest of --quick together
            fit(world, key, others, demos, "convergence", best, n_iter=5 * n_iter)
        if optimal:
            fit(world, key, others, ExactVisits(world, eps_greedy(world, 0.0), args.length, uniform), "exact", best)
            if args.architectures:  # depth and width at the chosen L2, three network initialisations each
                for h in ((64, 64), (32, 32), (128, 128), (64, 64, 64), (128, 128, 128)):
                    for init in range(3):
                        if h != (64, 64) or init > 0:
                            fit(world, key, others, demos, "architecture", best, hidden=h, init_seed=init)
            continue
        fit(world, key, others, ExactVisits(world, eps_greedy(world), 16), "exact", best)
        if not args.quick:  # the other diagnostics: the full run only
            fit(world, key, others, ExactVisits(world, eps_greedy(world), 16), "exact", 1e-2)
            soft = world.soft_optimal_policy(5.0)
            fit(world, key, others, world.demonstrations(128, 16, seed=107, policy=soft), "soft5", best)
            fit(world, key, others, ExactVisits(world, soft, 16), "soft5-exact", best)
            fit(world, key, others, world.demonstrations(1024, 16, seed=107), "n1024", best)
            fit(world, key, others, demos, "uniform", best, step_weights="uniform")
            for h in ((128, 128), (32, 32), (64, 64, 64)):
                fit(world, key, others, demos, "-".join(map(str, h)), best, hidden=h)
        F = true_indicators(world)
        mdp = replace(world.mdp, features=np.repeat(F[:, None, :], world.mdp.n_actions, axis=1),
                      feature_names=[f"region_{k}" for k in range(F.shape[1])], _PT=world.mdp._PT)
        th = fit_maxent(mdp, demos, l2=1e-3, max_iter=200, kind="tabular").weights
        rows.append({"world": name, "run": "true-features", "optimizer": "linear", "evd_train": world.evd(F @ th)})
        print(f"{name:12s} true-features    linear MaxEnt EVD train {rows[-1]['evd_train']:.3f}", flush=True)
    if args.quick:
        from quick import write_quick

        m = {"wall_s": time.perf_counter() - w0, "cpu_s": time.process_time() - c0,
             "deep_cpu_ms_per_evaluation": 1e3 * sum(r["cpu_seconds"] for r in rows if "evaluations" in r)
             / sum(r["evaluations"] for r in rows if "evaluations" in r)}
        for r in rows:
            tag = f"{r['world']}_{r['run']}" + (f"_{r['optimizer']}" if r["run"] == "tuning" else "")
            tag += f"_l2_{r['weight_decay']:g}" if r["run"] == "tuning" and r["optimizer"] == "lbfgs" else ""
            m[f"{tag}_evd_train"] = r["evd_train"]
            if "evd_transfer" in r:
                m[f"{tag}_evd_transfer"] = r["evd_transfer"]
        m |= {f"{w}_chosen_l2": v for w, v in chosen.items()}
        write_quick("deep_tuning", m, lower_is_better={k: not k.endswith("chosen_l2") for k in m},
                    settings={"size": size, "demos": n_demos, "n_iter": n_iter, "runs": "tuning, exact"})
        print(f"chosen L2: {chosen}")
        return 0
    stem = ("deep_tuning" + ("_optimal" if optimal else "") + ("_discrete" if discrete else "")
            + (f"_L{args.length}" if args.length != 16 else "") + ("_uniform" if uniform else "")
            + ("_architectures" if args.architectures else ""))
    out = Path(__file__).parent / "results" / f"{stem}.json"
    text = json.dumps({"settings": {"size": 32, "map_seed": 7, "demos": 128, "length": args.length,
                                    "step_weights": args.step_weights, "hidden": [64, 64],
                                    "n_iter": 200, "transfer_seeds": [20000, 20001], "l2_grid": list(grid),
                                    "expert": args.expert, "random_action": 0.0 if optimal else 0.3,
                                    "objectworld_features": args.objectworld_features,
                                    "architectures": args.architectures,
                                    "criterion": "lowest evd_train + evd_transfer"},
                       "chosen_l2": chosen, "rows": rows}, indent=2)
    atomic_write(out, lambda tmp: Path(tmp).write_text(text))
    print(f"chosen L2: {chosen}\nwrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
