"""Property-based fuzzing (hypothesis) of every reader a user's file reaches.

The property, for each reader: given any file, the call either succeeds with a valid result, or raises the
library's own error type (:class:`~drive_irl.errors.DriveIRLError`) whose message names the file -- never another
exception, never a hang (hypothesis ``deadline`` bounds each example), never a file left behind in the folder.

Example counts: the ``ci`` profile (default) keeps all of these together well under a minute on 2 cores; the
``@pytest.mark.slow`` variants (``pytest -m slow tests/test_fuzz.py``) run the same properties with the
``thorough`` settings (many more examples). ``HYPOTHESIS_PROFILE=thorough`` also raises the default ones.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Callable
from datetime import timedelta
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from drive_irl.errors import DriveIRLError
from drive_irl.features.driving import DEFAULT_FEATURES
from drive_irl.reward import Reward, load_reward
from drive_irl.route_table import read_routes
from drive_irl.schema import COLUMNS, read_table, validate
from drive_irl.sources.highway import load_scenario, load_style
from drive_irl.sources.traces import read_traces

# The CI-sized profile draws the same examples every run (derandomize), so that a green suite stays green and a
# failure reproduces; `make fuzz` (the thorough profile) explores new random examples each time.
settings.register_profile("ci", max_examples=20, deadline=timedelta(seconds=5), derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.register_profile("thorough", max_examples=1000, deadline=timedelta(seconds=10),
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
THOROUGH = settings(settings.get_profile("thorough"))


@pytest.fixture(scope="module", autouse=True)
def _warm_imports():
    """Import the heavy modules (torch, gymnasium, highway-env) before the first timed example: a one-time
    import is not the reader's time per file."""
    import gymnasium  # noqa: F401
    import highway_env  # noqa: F401

    import drive_irl.export
    import drive_irl.irl.deep  # noqa: F401
    from tests.test_reward_format import table

    load_scenario("tiny")
    with tempfile.TemporaryDirectory() as d:  # the first deep reward scored (torch.load, features) warms up too
        (Path(d) / "r.json").write_text(json.dumps(_valid_reward_dicts()[1]))
        (Path(d) / "net.pt").write_bytes(b"not a zip")
        try:
            load_reward(Path(d) / "r.json").score_table(table())
        except DriveIRLError:
            pass


def _check(name: str, write: Callable[[Path], None], read: Callable[[Path], Any],
           ok: Callable[[Any], None] = lambda r: None) -> None:
    """Write a file with ``write`` in a fresh folder, read it, and check the property."""
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / name
        write(p)
        before = sorted(os.listdir(d))
        try:
            res = read(p)
        except DriveIRLError as exc:
            assert p.name in str(exc), f"message does not name the file: {exc}"
            assert "\n" not in str(exc).strip() or len(str(exc)) < 2000
        else:
            ok(res)
        assert sorted(os.listdir(d)) == before, "the reader left a file behind"


def fuzz(**strategies):
    """Register ``test_<name>`` (the default profile) and ``test_<name>_thorough`` (``slow`` and ``fuzz`` markers,
    the ``thorough`` settings) for one property; two separate ``given`` wrappers so that their settings differ."""
    def deco(prop):
        g = globals()
        g[f"test_{prop.__name__}"] = given(**strategies)(prop)
        g[f"test_{prop.__name__}_thorough"] = pytest.mark.fuzz(pytest.mark.slow(THOROUGH(given(**strategies)(prop))))
        return prop
    return deco


# --------------------------------------------------------------------------------------- trajectory table

finite = st.floats(-1e6, 1e6, allow_nan=False)
weird_float = st.one_of(finite, st.just(math.nan), st.just(math.inf), st.just(-math.inf), st.just(-1.0))
cell = st.one_of(weird_float, st.integers(-5, 5), st.text(max_size=6), st.none(), st.booleans(),
                 st.sampled_from(["yes", "no", "true", "False", "1", "0", "IDLE", "FASTER", "abc", "inf", "nan"]))


def _good_column(name: str, n: int, rng: np.random.Generator) -> list:
    return {"episode": [0] * n, "vehicle": ["v"] * n, "t": list(np.arange(n, dtype=float)),
            "x": list(np.arange(n) * 10.0), "y": [0.0] * n, "speed": [10.0] * n, "accel": [0.0] * n,
            "heading": [0.0] * n, "lane": [0] * n, "lanes": [2] * n, "edge": ["e"] * n, "gap": [20.0] * n,
            "leader_speed": [9.0] * n, "crashed": [False] * n, "action": ["IDLE"] * n, "style": ["s"] * n}[name]


@st.composite
def trajectory_frames(draw) -> pd.DataFrame:
    n = draw(st.integers(0, 6))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    names = [c.name for c in COLUMNS]
    keep = draw(st.lists(st.sampled_from(names), unique=True, min_size=max(0, len(names) - 3), max_size=len(names)))
    data = {k: _good_column(k, n, rng) for k in names if k in keep}
    for k in draw(st.lists(st.sampled_from(keep), max_size=4)) if keep else []:
        data[k] = [draw(cell) for _ in range(n)]  # a column of random cells (mixed types)
    if n and "t" in data and draw(st.booleans()):
        data["t"] = data["t"][::-1]  # unsorted (decreasing) time
    if draw(st.booleans()):
        data[draw(st.text(min_size=1, max_size=5))] = [draw(cell) for _ in range(n)]  # an extra column
    return pd.DataFrame(data)


def _valid_table(df: pd.DataFrame) -> None:
    validate(df)


def _table_csv(df):
    def write(p: Path) -> None:
        df.to_csv(p, index=False)
    return write


def _table_parquet(df):
    def write(p: Path) -> None:
        try:
            df.to_parquet(p, index=False)
        except Exception:  # mixed-type columns that pyarrow cannot store: store them as text instead
            df.astype(str).to_parquet(p, index=False)
    return write


@fuzz(df=trajectory_frames())
def trajectory_csv(df):
    _check("t.csv", _table_csv(df), read_table, _valid_table)


@fuzz(df=trajectory_frames())
def trajectory_parquet(df):
    _check("t.parquet", _table_parquet(df), read_table, _valid_table)


@fuzz(blob=st.binary(max_size=300))
def trajectory_garbage_bytes(blob):
    _check("t.csv", lambda p: p.write_bytes(blob), read_table, _valid_table)
    _check("t.parquet", lambda p: p.write_bytes(blob), read_table, _valid_table)


# --------------------------------------------------------------------------------------------- reward JSON

json_leaf = st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(allow_nan=False,
                      allow_infinity=False), st.text(max_size=8))
json_value = st.recursive(json_leaf, lambda c: st.one_of(st.lists(c, max_size=3),
                                                         st.dictionaries(st.text(max_size=6), c, max_size=3)),
                          max_leaves=8)
hostile_paths = st.sampled_from(["/etc/passwd", "../x.pt", "a/../../x.pt", "..", "net.pt", "C:\\x.pt", "",
                                 "\x00.pt", "~/x.pt", "sub/net.pt", "a" * 300])


def _valid_reward_dicts() -> list[dict]:
    lin = Reward("driving", [{"name": n} for n in DEFAULT_FEATURES], np.linspace(-1, 1, len(DEFAULT_FEATURES)),
                 provenance={"method": "maxent"}).to_dict()
    deep = json.loads(json.dumps(lin))
    deep["network"] = {"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [4], "path": "net.pt",
                       "inputs": list(DEFAULT_FEATURES)}
    v0 = {"weights": {n: 0.5 for n in DEFAULT_FEATURES}}
    return [lin, deep, v0]


def _paths(o: Any, pre: tuple = ()) -> list[tuple]:
    out = [pre]
    if isinstance(o, dict):
        for k, v in o.items():
            out += _paths(v, pre + (k,))
    elif isinstance(o, list):
        for i, v in enumerate(o):
            out += _paths(v, pre + (i,))
    return out


def _set(o: Any, path: tuple, v: Any) -> Any:
    if not path:
        return v
    o[path[0]] = _set(o[path[0]], path[1:], v)
    return o


@st.composite
def reward_texts(draw) -> str:
    d = json.loads(json.dumps(draw(st.sampled_from(_valid_reward_dicts()))))
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["replace", "delete", "network", "nonfinite", "nest"]))
        paths = _paths(d)
        where = draw(st.sampled_from(paths))
        if kind == "replace":
            d = _set(d, where, draw(json_value))
        elif kind == "delete" and where:
            parent = d
            for k in where[:-1]:
                parent = parent[k]
            if isinstance(parent, (dict, list)):
                del parent[where[-1]]
        elif kind == "network" and isinstance(d, dict):
            d["network"] = {"format": draw(st.sampled_from(["torch.state_dict", "torch_state_dict", "torchscript",
                                                             "pickle"])),
                            "path": draw(hostile_paths), "hidden": draw(st.sampled_from([4, [4], [0], 10**9, "x"])),
                            "inputs": list(DEFAULT_FEATURES)}
    text = json.dumps(d)
    if draw(st.booleans()):  # non-finite numbers, spelled as Python's json writes them or as an overflow
        text = text.replace("0.5", draw(st.sampled_from(["NaN", "Infinity", "-Infinity", "1e999", "0.5"])), 1)
    if draw(st.integers(0, 9)) == 0:
        k = draw(st.integers(60, 5000))
        text = text[:-1] + ', "extra": ' + "[" * k + "]" * k + "}"
    if draw(st.integers(0, 9)) == 0:
        text = text[: draw(st.integers(0, len(text)))]  # truncated
    return text


def _use_reward(r: Reward) -> None:
    assert all(math.isfinite(w) for w in r.weights)
    if r.is_deep:
        from tests.test_reward_format import table

        try:
            r.score_table(table())
        except DriveIRLError:
            pass


@fuzz(text=reward_texts())
def reward_json(text):
    def write(p: Path) -> None:
        p.write_text(text)
        (p.parent / "net.pt").write_bytes(b"PK\x03\x04 not really a zip")
    _check("r.json", write, load_reward, _use_reward)


# ----------------------------------------------------------------------------------------------- routes

xml_attr = st.one_of(st.text(alphabet="abcE1 _-:.", max_size=8), st.sampled_from(["", "nan", "-1", "1e999", "x y"]))


@st.composite
def route_files(draw) -> str:
    parts = ['<?xml version="1.0"?>'] if draw(st.booleans()) else []
    parts.append("<routes>")
    for i in range(draw(st.integers(0, 5))):
        tag = draw(st.sampled_from(["vehicle", "trip", "route", "routeDistribution", "flow", "person", "vType"]))
        attrs = {k: draw(xml_attr) for k in draw(st.lists(st.sampled_from(
            ["id", "depart", "from", "to", "via", "edges", "route", "type", "probability"]), unique=True, max_size=5))}
        attr = " ".join(f'{k}="{v}"' for k, v in attrs.items())
        inner = ""
        if draw(st.booleans()):
            inner = f'<route edges="{draw(xml_attr)}" probability="{draw(xml_attr)}"/>'
        parts.append(f"<{tag} {attr}>{inner}</{tag}>")
    parts.append("</routes>")
    text = "\n".join(parts)
    if draw(st.integers(0, 5)) == 0:
        text = text[: draw(st.integers(0, len(text)))]
    if draw(st.integers(0, 8)) == 0:
        text = text.replace("<routes>", '<!DOCTYPE r [<!ENTITY a "aaaa">]><routes>&a;', 1)
    return text


@fuzz(text=route_files())
def route_xml(text):
    _check("r.rou.xml", lambda p: p.write_text(text), read_routes)


@st.composite
def route_frames(draw) -> pd.DataFrame:
    n = draw(st.integers(0, 4))
    cols = draw(st.lists(st.sampled_from(["id", "edges", "from", "to", "depart", "via", "alternative",
                                          "probability", "other"]), unique=True, max_size=6))
    return pd.DataFrame({c: [draw(st.one_of(xml_attr, st.none(), st.integers(-3, 3))) for _ in range(n)]
                         for c in cols})


@fuzz(df=route_frames())
def route_tables(df):
    _check("r.csv", lambda p: df.to_csv(p, index=False), read_routes)
    _check("r.parquet", lambda p: df.astype(str).to_parquet(p, index=False), read_routes)


# ----------------------------------------------------------------------------------------------- traces

@fuzz(df=st.integers(0, 5).flatmap(lambda n: st.fixed_dictionaries(
    {}, optional={c: st.lists(st.one_of(weird_float, st.text(max_size=4), st.none()), min_size=n, max_size=n)
                  for c in ("trace", "t", "x", "y", "lon", "lat", "speed")})))
def traces_csv(df):
    frame = pd.DataFrame(df)
    def listed(r):  # every non-finite fix stays in the table, and its trace is listed as invalid with a reason
        for c in ("t", "x", "y", "lon", "lat"):
            if c in r.columns:
                bad = set(r.loc[~np.isfinite(r[c].to_numpy(dtype=float)), "trace"])
                assert bad <= set(r.attrs["invalid"]), (c, bad, r.attrs["invalid"])

    _check("tr.csv", lambda p: frame.to_csv(p, index=False), read_traces, listed)


# ----------------------------------------------------------------------------------------- scenario / style

toml_value = st.one_of(st.integers(-3, 20), st.floats(allow_nan=True, allow_infinity=True), st.booleans(),
                       st.text(alphabet="abc two", max_size=6), st.lists(st.integers(0, 40), max_size=4))


def _toml(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    return str(v)


@st.composite
def scenario_tomls(draw) -> str:
    top = {"env_id": draw(st.sampled_from(['"highway-fast-v0"', '"nosuch-v0"', "3"])),
           "explore_episodes": _toml(draw(toml_value))}
    lines = [f"{k} = {v}" for k, v in top.items() if draw(st.integers(0, 4))]
    lines.append("[config]")
    for k in draw(st.lists(st.sampled_from(["lanes_count", "vehicles_count", "duration", "policy_frequency",
                                            "simulation_frequency", "vehicles_density", "nosuch"]), unique=True,
                           max_size=3)):
        lines.append(f"{k} = {_toml(draw(toml_value))}")
    lines.append("[discretisation]")
    for k in draw(st.lists(st.sampled_from(["speeds", "lanes", "headway_bins", "nosuch"]), unique=True, max_size=2)):
        lines.append(f"{k} = {_toml(draw(toml_value))}")
    text = "\n".join(lines) + "\n"
    if draw(st.integers(0, 6)) == 0:
        text = text[: draw(st.integers(0, len(text)))]
    return text


@fuzz(text=scenario_tomls())
def scenario_toml(text):
    _check("sc.toml", lambda p: p.write_text(text), load_scenario)


@fuzz(weights=st.one_of(json_value, st.dictionaries(st.sampled_from(list(DEFAULT_FEATURES) + ["nosuch"]),
                                                      st.one_of(st.floats(), st.text(max_size=3), st.none()),
                                                      max_size=4)),
       as_toml=st.booleans(), wrap=st.booleans())
def style_json_and_toml(weights, as_toml, wrap):
    if as_toml:
        body = "\n".join(f"{json.dumps(k)} = {_toml(v)}" for k, v in weights.items()
                         if isinstance(v, (int, float, str, bool))) if isinstance(weights, dict) else ""
        _check("st.toml", lambda p: p.write_text("[weights]\n" + body + "\n"), load_style)
    else:
        d = {"weights": weights} if wrap else weights
        _check("st.json", lambda p: p.write_text(json.dumps(d)), load_style)


