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


def _option(path: Path, flag: str) -> ast.Call | None:
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "add_argument"
                and node.args and isinstance(node.args[0], ast.Constant) and node.args[0].value == flag):
            return node
    return None


@pytest.mark.parametrize("script", [p for p in _benchmarks() if _option(p, "--smoke")], ids=lambda p: p.stem)
def test_a_smoke_mode_has_help_and_is_what_make_bench_quick_runs(script):
    # --smoke: a script's smaller bench-quick run where its --quick run is cited by a docs page and takes minutes
    kw = {k.arg: k.value for k in _option(script, "--smoke").keywords}
    assert isinstance(kw.get("action"), ast.Constant) and kw["action"].value == "store_true", script.name
    assert "help" in kw, f"{script.name}: --smoke has no help text"
    assert _run_quick().quick_flag(script) == "--smoke"


def test_run_quick_passes_smoke_only_where_a_script_declares_it(tmp_path):
    rq = _run_quick()
    plain, smoky = tmp_path / "bench_a.py", tmp_path / "bench_b.py"
    plain.write_text('ap.add_argument("--quick", action="store_true", help="q")\n# --smoke in a comment\n')
    smoky.write_text('ap.add_argument("--quick", action="store_true", help="q")\n'
                     'ap.add_argument(\n    "--smoke", action="store_true", help="s")\n')
    assert rq.quick_flag(plain) == "--quick" and rq.quick_flag(smoky) == "--smoke"
    # the scripts whose documented --quick is too long for make bench-quick have a --smoke
    smoke = {p.stem for p in _benchmarks() if rq.has_smoke(p)}
    assert {"bench_demo", "bench_matching", "bench_routes_scale"} <= smoke


def test_ratio_rows_compare_only_runs_of_the_same_settings():
    rq = _run_quick()
    run = {"benchmarks": {"bench_a": {"flag": "--smoke", "wall_s": 2.0, "cpu_s": 1.0, "results": ["a", "b"]}}}
    prev = {"benchmarks": {"bench_a": {"flag": "--quick", "wall_s": 9.0, "cpu_s": 8.0}}}
    doc = lambda v, settings: {"metrics": {"t": v}, "lower_is_better": {"t": True}, "command": "bench_a.py --smoke",
                               "settings": settings}
    previous = {"a": doc(4.0, {"n": 1}), "b": doc(4.0, {"n": 1})}
    current = {"a": doc(3.0, {"n": 1}), "b": doc(3.0, {"n": 2})}
    rows = {(r[0], r[1]): r[2:] for r in rq.ratio_rows(run, prev, previous, current)}
    assert rows[("bench_a", "wall_s")] == (9.0, 2.0, True, False)  # --quick before, --smoke now: no ratio
    assert rows[("bench_a", "cpu_s")] == (8.0, 1.0, True, False)
    assert rows[("a", "t")] == (4.0, 3.0, True, True)  # same command and settings: a ratio
    assert rows[("b", "t")] == (4.0, 3.0, True, False)  # resized quick mode: none


def test_run_quick_records_wall_and_cpu_and_a_total(tmp_path, monkeypatch, capsys):
    import json
    import sys

    rq = _run_quick()
    fake = tmp_path / "bench_fake.py"
    fake.write_text("import argparse, json, sys, pathlib\nap = argparse.ArgumentParser()\n"
                    "ap.add_argument('--quick', action='store_true', help='q')\n"
                    "ap.add_argument('--smoke', action='store_true', help='s')\n"
                    "a = ap.parse_args()\nassert a.smoke and not a.quick\n"
                    "sum(i * i for i in range(200_000))  # some CPU\n"
                    f"pathlib.Path({str(tmp_path / 'quick' / 'fake.json')!r}).write_text(json.dumps("
                    "{'metrics': {'t': 1.0}, 'lower_is_better': {'t': True}, 'command': 'x', 'settings': None}))\n")
    monkeypatch.setattr(rq, "QUICK", tmp_path / "quick")
    monkeypatch.setattr(rq, "bench_scripts", lambda: [fake])
    monkeypatch.setattr(sys, "argv", ["run_quick.py"])
    assert rq.main() == 0
    run = json.loads((tmp_path / "quick" / "_run.json").read_text())
    info = run["benchmarks"]["bench_fake"]
    assert info["status"] == "ok" and info["flag"] == "--smoke" and info["results"] == ["fake"]
    assert info["wall_s"] > 0 and 0 < info["cpu_s"] < 60
    assert run["total"] == {"benchmarks": 1, "wall_s": info["wall_s"], "cpu_s": info["cpu_s"]}
    assert "total" in capsys.readouterr().out
