"""Execute every notebook here on small settings (DRIVE_IRL_QUICK=1) and save it with its outputs, in place.

``make notebooks-outputs`` runs this, from any folder: each notebook runs with ``notebooks/`` as its working
folder (as Jupyter starts it), its files go to a temporary folder, and figures are embedded as PNG at 80 dpi so
that the committed notebooks stay small. ``python notebooks/save_outputs.py 03_route_prediction.ipynb`` runs one.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbclient.util import run_sync

HERE = Path(__file__).resolve().parent


def main(names: list[str]) -> int:
    paths = [HERE / n for n in names] if names else sorted(HERE.glob("*.ipynb"))
    with tempfile.TemporaryDirectory(prefix="drive_irl_notebooks_") as tmp:
        for path in paths:
            out = Path(tmp) / path.stem
            os.environ.update(DRIVE_IRL_QUICK="1", DRIVE_IRL_NOTEBOOK_OUT=str(out),
                              DRIVE_IRL_CACHE=str(Path(tmp) / "cache"),
                              MPLBACKEND="module://matplotlib_inline.backend_inline")
            nb = nbformat.read(path, as_version=4)
            client = NotebookClient(nb, kernel_name="python3", timeout=900,
                                    resources={"metadata": {"path": str(HERE)}})
            with client.setup_kernel():
                # modest PNGs: the saved notebook is read on GitHub, not printed
                run_sync(client.kc.execute_interactive)(
                    "import matplotlib; matplotlib.rcParams['figure.dpi'] = 80", timeout=60)
                for index, cell in enumerate(nb.cells):
                    client.execute_cell(cell, index)
            nbformat.write(nb, path)
            print(f"{path.name}: {path.stat().st_size / 1024:.0f} KB")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
