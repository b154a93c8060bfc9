"""The seed-reproductions notebook runs end to end on small settings, in this interpreter's kernel."""

import os
import sys
from pathlib import Path

import pytest

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "seed_reproductions.ipynb"


@pytest.mark.slow  # about 20 s idle; each reproduction it runs has its own fast test (tests/test_classic*.py)
def test_seed_reproductions_notebook_executes(tmp_path, monkeypatch):
    import nbformat
    from nbclient import NotebookClient

    monkeypatch.setenv("DRIVE_IRL_QUICK", "1")
    monkeypatch.setenv("DRIVE_IRL_NOTEBOOK_OUT", str(tmp_path))
    nb = nbformat.read(NOTEBOOK, as_version=4)
    # "python3" resolves to the interpreter running the tests (jupyter_client substitutes sys.executable)
    NotebookClient(nb, kernel_name="python3", timeout=300, resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    outputs = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert f"python: {sys.executable}" in outputs or f"python: {os.path.realpath(sys.executable)}" in outputs
    for name in ("gridworld-lp", "objectworld", "binaryworld", "apprenticeship"):
        assert (tmp_path / name / "results.json").exists()
    assert len(list(tmp_path.glob("*/*.png"))) >= 6
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors
