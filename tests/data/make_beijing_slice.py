"""Cut tests/data/beijing_slice/ from the Beijing taxi benchmark (run once; kept for provenance).

The 1.5 km square that most ``beijing_set60``/``beijing_sparse`` trajectories cross (x 31.5-33.0 km,
y 114.0-115.5 km), its links (both nodes within 300 m of the square) and nodes, and the runs of >= 4
consecutive fixes of each trajectory inside the square (timestamps: the fix index x 10 s, the file's are
placeholders).

    python tests/data/make_beijing_slice.py /work/shared/data/real/beijing-taxi
"""

import sys
import warnings
from pathlib import Path

import pandas as pd

X0, Y0, SIDE, MARGIN = 31500.0, 114000.0, 1500.0, 300.0


def main(src: Path, dst: Path) -> None:
    from drive_irl.sources.beijing import read_beijing_network, read_beijing_trajectories

    net = read_beijing_network(src)
    n = net.nodes
    near = n[(n.x >= X0 - MARGIN) & (n.x <= X0 + SIDE + MARGIN) & (n.y >= Y0 - MARGIN) & (n.y <= Y0 + SIDE + MARGIN)]
    links = net.links[net.links.from_node.isin(near.id) & net.links.to_node.isin(near.id)]
    nodes = near[near.id.isin(set(links.from_node) | set(links.to_node))]
    parts = []
    for s in ("set60", "sparse"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            tr = read_beijing_trajectories(src / "manual_matched" / f"beijing_{s}.coor.txt")
        tr = tr.assign(t=tr.groupby("trace").cumcount() * 10.0)
        inside = (tr.x >= X0) & (tr.x < X0 + SIDE) & (tr.y >= Y0) & (tr.y < Y0 + SIDE)
        run = (inside != inside.shift()).cumsum()
        for (tid, _), g in tr[inside].groupby(["trace", run[inside]]):
            if len(g) >= 4:
                parts.append(g.assign(trace=f"{tid}.{len(parts)}"))
    traces = pd.concat(parts)[["trace", "t", "x", "y"]]
    dst.mkdir(parents=True, exist_ok=True)
    links[["id", "from_node", "to_node", "length", "speed"]].to_csv(dst / "links.csv", index=False,
                                                                   float_format="%.3f")
    nodes[["id", "x", "y"]].to_csv(dst / "nodes.csv", index=False, float_format="%.1f")
    traces.to_csv(dst / "traces.csv", index=False, float_format="%.1f")
    print(len(links), "links", len(nodes), "nodes", traces.trace.nunique(), "traces", len(traces), "fixes")


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(__file__).parent / "beijing_slice")
