"""drive_irl.lazy: a module stand-in that imports on first attribute use."""

import subprocess
import sys
from pathlib import Path

from drive_irl.lazy import lazy_module

ROOT = Path(__file__).resolve().parents[1]


def test_imports_on_first_attribute_only():
    code = ("import sys; from drive_irl.lazy import lazy_module; m = lazy_module('fractions'); "
            "a = 'fractions' in sys.modules; f = m.Fraction(1, 3); print(a, 'fractions' in sys.modules, f)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT,
                         env={"PYTHONPATH": str(ROOT), "PATH": ""}).stdout.split()
    assert out == ["False", "True", "1/3"]


def test_an_imported_module_is_returned_itself():
    import json

    assert lazy_module("json") is json
