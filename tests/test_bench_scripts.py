"""Every benchmark in ``bench/`` has a ``--quick`` mode that ``make bench-quick`` runs, and a row in the docs' table.

Static checks over the scripts' source (``ast``): nothing here runs a benchmark.
"""

import ast
import importlib.util
import re
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "bench"
DOCS = Path(__file__).resolve().parents[1] / "docs"
# shared modules and drivers, not benchmarks
INFRASTRUCTURE = {"bayes_common", "quick", "run_all", "run_quick", "integration_plots"}


def _run_quick():
    spec = importlib.util.spec_from_file_location("run_quick", BENCH / "run_quick.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _benchmarks() -> list[Path]:
    return sorted(p for p in BENCH.glob("b*.py") if p.stem.startswith(("bench_", "bayes_"))
                  and p.stem not in INFRASTRUCTURE)


def _quick_option(path: Path) -> ast.Call | None:
    """The ``add_argument("--quick", ...)`` call in the script, if any."""
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "add_argument"
                and node.args and isinstance(node.args[0], ast.Constant) and node.args[0].value == "--quick"):
            return node
    return None


def test_the_benchmark_list_is_what_run_quick_runs():
    names = {p.stem for p in _benchmarks()}
    assert {"bench_maxent", "bayes_paper", "bayes_highway"} <= names  # the globs found the scripts
    assert {p.stem for p in _run_quick().bench_scripts()} == names  # bench_*.py and bayes_*.py, not bayes_common


@pytest.mark.parametrize("script", _benchmarks(), ids=lambda p: p.stem)
def test_every_benchmark_declares_a_quick_flag_with_help(script):
    call = _quick_option(script)
    assert call is not None, f"{script.name}: no add_argument('--quick', ...)"
    kw = {k.arg: k.value for k in call.keywords}
    assert isinstance(kw.get("action"), ast.Constant) and kw["action"].value == "store_true", script.name
    assert "help" in kw, f"{script.name}: --quick has no help text"
    assert _run_quick().has_quick(script)  # and run_quick's own (regex) test agrees, so it is run, not skipped


def test_quick_check_rejects_a_script_without_the_flag(tmp_path):
    fake = tmp_path / "bench_fake.py"
    fake.write_text('import argparse\nap = argparse.ArgumentParser()\nap.add_argument("--quickly")\n# --quick\n')
    assert _quick_option(fake) is None and not _run_quick().has_quick(fake)


def test_development_docs_list_every_benchmark():
    text = (DOCS / "development.md").read_text()
    rows = set(re.findall(r"^\| `(b\w+)\.py` \|", text, flags=re.MULTILINE))
    assert rows == {p.stem for p in _benchmarks()}
