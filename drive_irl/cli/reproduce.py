"""``drive-irl reproduce NAME --out DIR``: the classic IRL experiments (see :mod:`drive_irl.reproduce`)."""

from __future__ import annotations

import argparse
import sys

#: The experiments of :data:`drive_irl.reproduce.EXPERIMENTS`, named here so that building the parser -- which every
#: drive-irl command does -- does not import the experiments (numpy, pandas, the IRL code); a test keeps the two equal.
EXPERIMENT_NAMES = ("apprenticeship", "binaryworld", "gridworld-lp", "objectworld")


def _ints(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated integers, got {text!r}") from None


def register(reg) -> None:
    p = reg.top.add_parser(
        "reproduce", help="reproduce a classic IRL experiment (LP gridworld, Objectworld, Binaryworld, apprenticeship)",
        description="Run one of the classic experiments; write results.json and PNG figures to --out; print a table.")
    p.add_argument("name", choices=EXPERIMENT_NAMES, help="experiment")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--quick", action="store_true", help="small settings (seconds): for tests and notebooks")
    p.add_argument("--force", action="store_true", help="overwrite an existing results.json")
    p.add_argument("--size", type=int, help="grid side N")
    p.add_argument("--seeds", type=int, help="number of random maps (objectworld, binaryworld)")
    p.add_argument("--seed", type=int, help="map seed (apprenticeship)")
    p.add_argument("--ns", type=_ints, help="numbers of demonstrations, e.g. 4,8,16,32,64,128")
    p.add_argument("--length", type=int, help="steps per demonstration")
    p.add_argument("--deep-iter", type=int, help="deep MaxEnt gradient steps")
    p.add_argument("--deep-hidden", type=_ints, help="deep MaxEnt hidden widths, e.g. 64,64")
    p.add_argument("--deep-lr", type=float, help="deep MaxEnt step size")
    p.add_argument("--deep-weight-decay", type=float, help="deep MaxEnt L2 / weight decay (default: tuned per world)")
    p.add_argument("--deep-optimizer", choices=["adam", "lbfgs"], help="deep MaxEnt optimizer")
    p.add_argument("--deep-step-weights", choices=["discounted", "uniform"],
                   help="deep MaxEnt weight of each demonstrated step: gamma^t (default) or 1")
    p.add_argument("--expert", choices=["eps-greedy", "optimal", "soft"],
                   help="demonstrator: optimal with 30%% random actions on top of the world's random moves "
                        "(default), optimal actions only (Levine's toolkit; the world's determinism 0.7 randomises "
                        "30%% of the moves) or soft-optimal (diagnostic)")
    p.add_argument("--expert-scale", type=float, help="reward scale of the soft-optimal expert (default 5)")
    p.add_argument("--reward-distance", choices=["euclidean", "manhattan"],
                   help="objectworld: distance in the reward's 'within 3 / 2' (default euclidean, as the toolkit)")
    p.add_argument("--linear-l2", type=float, help="linear MaxEnt L2 penalty")
    p.add_argument("--deep-features", choices=["continuous", "discrete", "bits"],
                   help="deep MaxEnt's features (objectworld: continuous (default) or discrete; binaryworld: bits)")
    p.add_argument("--linear-features", choices=["continuous", "discrete", "bits"],
                   help="linear MaxEnt's features (objectworld: discrete (default) or continuous; binaryworld: bits)")
    p.add_argument("--n-transfer", type=int, help="new random maps per seed for the transfer EVD")
    p.add_argument("--discount", type=float, help="gridworld-lp discount")
    p.add_argument("--epsilon", type=float, help="apprenticeship stopping distance")
    p.add_argument("--threads", type=int, default=1, help="torch threads (default 1: tiny networks run fastest so)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    import torch

    from drive_irl.validate import finite_float, nonneg_int, optional, positive_float, positive_int

    for opt in ("size", "seeds", "length", "deep_iter", "n_transfer", "threads"):
        optional(positive_int, "--" + opt.replace("_", "-"), getattr(args, opt))
    optional(nonneg_int, "--seed", args.seed)
    for opt in ("deep_lr", "expert_scale", "epsilon"):
        optional(positive_float, "--" + opt.replace("_", "-"), getattr(args, opt))
    for opt in ("deep_weight_decay", "linear_l2"):
        optional(finite_float, "--" + opt.replace("_", "-"), getattr(args, opt), min=0.0)
    optional(finite_float, "--discount", args.discount, min=0.0, max=1.0, max_open=True)
    for opt in ("ns", "deep_hidden"):
        for v in getattr(args, opt) or ():
            positive_int("--" + opt.replace("_", "-"), v)

    torch.set_num_threads(max(1, args.threads))
    overrides = {"size": args.size, "seeds": args.seeds, "seed": args.seed, "ns": args.ns, "length": args.length,
                 "deep_iter": args.deep_iter, "deep_hidden": args.deep_hidden, "deep_lr": args.deep_lr,
                 "deep_weight_decay": args.deep_weight_decay, "deep_optimizer": args.deep_optimizer, "linear_l2": args.linear_l2,
                 "deep_step_weights": args.deep_step_weights, "expert": args.expert, "expert_scale": args.expert_scale,
                 "reward_distance": args.reward_distance, "deep_features": args.deep_features,
                 "linear_features": args.linear_features,
                 "n_transfer": args.n_transfer, "discount": args.discount, "epsilon": args.epsilon}

    def progress(msg: str) -> None:
        print(msg, file=sys.stderr, flush=True)

    from drive_irl.reproduce import format_table, run_experiment

    results = run_experiment(args.name, args.out, quick=args.quick, force=args.force, progress=progress, **overrides)
    print(format_table(results))
    print(f"wrote {args.out}/results.json and {', '.join(results['figures'])} ({results['seconds']:.1f} s)")
    return 0
