"""Trace of the deep route fit's evaluations on Beijing: which Adam steps are accepted and which are backed off.

Run: ``python bench/trace_deep_routes.py [--epochs 4]``. Prints, for every evaluation of the training objective
(the even rows of Beijing's matched paths, as in ``bench_routes_scale.py --parts models``), its loss or the
divergence of its path sums, and the cheapest turn cost; then the training curve. Used in ``docs/routes.md`` to
show that the back-offs come from the edge of the region of finite MaxEnt path sums.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--epochs", type=int, default=4, help="Adam epochs (default 4)")
    args = ap.parse_args()

    import bench_routes_scale as B

    import drive_irl.irl.routes as R
    from drive_irl.mdp import recursive_logit as rl
    from drive_irl.mdp.roads import road_network_from_tables

    links, turns, nodes, routes = B.beijing_data()
    net = road_network_from_tables(links, turns, nodes, features=B.BEIJING_FEATURES)
    train = R.prepare_demos(net, routes.iloc[0::2])
    inner = R.route_objective

    def traced(*a, **kw):
        try:
            out = inner(*a, **kw)
        except rl.PathSumDivergence:
            print(f"rejected: path sums diverge, cheapest turn {a[2].min():.4f}", flush=True)
            raise
        print(f"evaluated: loss {out[0]:.6f}, cheapest turn {a[2].min():.4f}", flush=True)
        return out

    R.route_objective = traced  # the fit looks the function up in its module at each call
    _, curve, _ = R.fit_routes_deep(net, train, epochs=args.epochs)
    print(curve.to_string())


if __name__ == "__main__":
    main()
