"""Cut the test fixtures in tests/data/kubicka/ from the kubicka-dev sample (run once; kept for provenance).

For each track: its first ``N`` fixes; the ground-truth route's prefix up to the arc nearest the last kept fix;
the arcs with both nodes within ``MARGIN`` m of the kept fixes (and every truth arc kept); nodes and arcs
renumbered (ids are row indices in this layout), written in the published layout.

    python tests/data/make_kubicka_slices.py /work/shared/data/real/kubicka-dev
"""

import sys
from pathlib import Path

import numpy as np

N, MARGIN = 150, 150.0
TRACKS = ["00000022", "00000029", "00000037"]


def main(src: Path, dst: Path) -> None:
    from pyproj import Proj

    for name in TRACKS:
        d = src / name
        nodes = np.loadtxt(d / f"{name}.nodes", ndmin=2)
        arcs = np.loadtxt(d / f"{name}.arcs", dtype=np.int64, ndmin=2)
        track = np.loadtxt(d / f"{name}.track", ndmin=2)[:N]
        route = np.loadtxt(d / f"{name}.route", dtype=np.int64, ndmin=1)
        proj = Proj(proj="aeqd", lat_0=track[:, 1].mean(), lon_0=track[:, 0].mean(), datum="WGS84")
        nx, ny = proj(nodes[:, 0], nodes[:, 1])
        tx, ty = proj(track[:, 0], track[:, 1])
        mid = np.column_stack([(nx[arcs[:, 0]] + nx[arcs[:, 1]]) / 2, (ny[arcs[:, 0]] + ny[arcs[:, 1]]) / 2])
        last = np.hypot(mid[route, 0] - tx[-1], mid[route, 1] - ty[-1])
        route = route[: int(np.argmin(last)) + 1]
        near = np.zeros(len(nodes), bool)
        for x, y in zip(tx, ty):
            near |= np.hypot(nx - x, ny - y) <= MARGIN
        keep = near[arcs[:, 0]] & near[arcs[:, 1]]
        keep[route] = True
        used = np.unique(arcs[keep])
        new_node = {int(o): i for i, o in enumerate(used)}
        kept = np.flatnonzero(keep)
        new_arc = {int(o): i for i, o in enumerate(kept)}
        out = dst / name
        out.mkdir(parents=True, exist_ok=True)
        np.savetxt(out / f"{name}.nodes", nodes[used], fmt="%.6f", delimiter="\t")
        np.savetxt(out / f"{name}.arcs", [[new_node[int(a)], new_node[int(b)]] for a, b in arcs[kept]], fmt="%d",
                   delimiter="\t")
        np.savetxt(out / f"{name}.track", track, fmt="%.6f", delimiter="\t")
        np.savetxt(out / f"{name}.route", [new_arc[int(r)] for r in route], fmt="%d")
        print(name, len(used), "nodes", len(kept), "arcs", len(track), "fixes", len(route), "route arcs")


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(__file__).parent / "kubicka")
