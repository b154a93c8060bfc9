"""The analyst notebooks run top to bottom on small settings (DRIVE_IRL_QUICK=1) in this interpreter's kernel,
started from ``notebooks/`` as Jupyter starts them; the committed copies open with their question and carry the
(small) outputs of a quick run.

Running a notebook takes 10 s (02, 03) to a few minutes (05) on small settings on an idle two-core machine, so
every run is marked ``slow`` and run in CI (``make test-slow``) and ``make test-all``. Their fast stand-ins: the
saved-output checks below, and ``tests/test_bayes_arviz.py`` for what notebook 04 calls (InferenceData, summary,
``az.compare``).
"""

from __future__ import annotations

from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"


def _run(name: str, tmp_path: Path, monkeypatch, timeout: int = 600):
    # imported here: nbformat pulls in jsonschema with its format checkers (seconds), which collection need not pay
    import nbformat
    from nbclient import NotebookClient

    monkeypatch.setenv("DRIVE_IRL_QUICK", "1")
    monkeypatch.setenv("DRIVE_IRL_NOTEBOOK_OUT", str(tmp_path / "out"))
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    path = NOTEBOOKS / name
    nb = nbformat.read(path, as_version=4)
    # "python3" resolves to the interpreter running the tests (jupyter_client substitutes sys.executable)
    NotebookClient(nb, kernel_name="python3", timeout=timeout,
                   resources={"metadata": {"path": str(path.parent)}}).execute()  # cwd notebooks/, as Jupyter
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    errors = [o for o in outputs if o.get("output_type") == "error"]
    assert not errors, errors
    images = [o for o in outputs if "image/png" in o.get("data", {})]
    return nb, outputs, images


@pytest.mark.slow  # about 25 s idle; tests/test_demo.py runs the same loop (collect, fit, transfer) on tiny
def test_01_highway_styles(tmp_path, monkeypatch):
    _, outputs, images = _run("01_highway_styles.ipynb", tmp_path, monkeypatch)
    assert len(images) >= 4  # demonstrations, weights, transfer metrics, headway histograms
    assert (tmp_path / "out" / "transfer" / "transfer.json").exists()
    text = "".join(str(o.get("data", {}).get("text/markdown", "")) for o in outputs)
    assert "| speedy | learned |" in text


@pytest.mark.slow  # about 10 s idle; the saved-output check below stays in the fast suite
def test_02_sumo_styles(tmp_path, monkeypatch):
    _, outputs, images = _run("02_sumo_styles.ipynb", tmp_path, monkeypatch)
    assert len(images) >= 3  # behaviour per vType, weights, confusion matrix
    text = "".join(o.get("text", "") for o in outputs)
    assert "accuracy" in text and "chance 0.33" in text


@pytest.mark.slow  # about 9 s idle; the saved-output check below stays in the fast suite
def test_03_route_prediction(tmp_path, monkeypatch):
    _, outputs, images = _run("03_route_prediction.ipynb", tmp_path, monkeypatch)
    assert len(images) >= 2  # training curves, held-out metrics
    text = "".join(str(o.get("data", {}).get("text/plain", "")) for o in outputs)
    assert "exact_match" in text and "shortest" in text


@pytest.mark.slow
def test_04_bayesian_posteriors(tmp_path, monkeypatch):
    import pytest

    pytest.importorskip("arviz", reason="the 'bayes' extra (arviz) is not installed")
    _, outputs, images = _run("04_bayesian_posteriors.ipynb", tmp_path, monkeypatch)
    assert len(images) >= 2  # trace plot, forest plot
    html = "".join(str(o.get("data", {}).get("text/html", "")) for o in outputs)
    assert "ess_bulk" in html and "r_hat" in html  # az.summary
    assert "elpd_loo" in html  # az.compare


def test_committed_notebooks_open_with_their_question_and_carry_small_outputs():
    import nbformat

    for path in sorted(NOTEBOOKS.glob("*.ipynb")):
        nb = nbformat.read(path, as_version=4)
        first = nb.cells[0]
        assert first.cell_type == "markdown" and first.source.startswith("# "), path.name
        assert "**Question:" in first.source.split("\n\n")[1], path.name  # right below the title
        outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
        assert outputs and all(c.get("execution_count") for c in nb.cells if c.cell_type == "code"), path.name
        assert not [o for o in outputs if o.get("output_type") == "error"], path.name
        assert path.stat().st_size < 400_000, f"{path.name}: {path.stat().st_size} bytes; keep saved outputs small"


@pytest.mark.slow
def test_05_real_driver_transfer(tmp_path, monkeypatch):
    """Slow (about 3 minutes on a loaded two-core machine: two closed-loop transfers with fresh world models);
    the committed copy's outputs are checked by the fast test below it and by the one above for every notebook."""
    _, outputs, _ = _run("05_real_driver_transfer.ipynb", tmp_path, monkeypatch)
    text = "".join(str(o.get("data", {}).get("text/markdown", "")) for o in outputs)
    assert "| ngsim | learned |" in text and "| ngsim | default |" in text
    assert (tmp_path / "out" / "highway" / "transfer.json").exists()
    assert (tmp_path / "out" / "sumo" / "transfer.json").exists()


def test_05_committed_outputs_show_both_simulators():
    import nbformat

    nb = nbformat.read(NOTEBOOKS / "05_real_driver_transfer.ipynb", as_version=4)
    text = "".join(str(o.get("data", {}).get("text/markdown", "")) + str(o.get("text", ""))
                   for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert text.count("| ngsim | learned |") == 2  # highway-env and SUMO
    assert "unsupported weights" in text
