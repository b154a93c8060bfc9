"""The CLI's bad-input table (issue 15): every case gives exit 2, one line ``drive-irl: error: ...`` naming the
option or file and the problem, and leaves no new file in the output folder.

Each row: an id, the arguments (``{d}``: the folder of prepared inputs, ``{o}``: the output folder, created
empty per row), words the message must contain, and files to put in ``{o}`` first (the overwrite rows: they
must come out unchanged). Rows run in-process against :func:`drive_irl.cli.main`; one row runs the installed
entry point (``python -m drive_irl``) in a subprocess.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

from drive_irl.cli import main
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.irl.routes import make_reward, route_mlp
from drive_irl.mdp.roads import road_network
from drive_irl.reward import Reward
from drive_irl.weights import save_state_dict
from tests.test_reward_format import table
from tests.test_security import _hostile_reward

ROOT = Path(__file__).resolve().parents[1]
TINY_NET = ROOT / "scenarios" / "routes" / "tiny.net.xml"
TRAIN_ROU = ROOT / "scenarios" / "routes" / "train.rou.xml"
TOWN_CFG = ROOT / "scenarios" / "sumo" / "tiny_town" / "tiny_town.sumocfg"


@pytest.fixture(scope="module")
def d(tmp_path_factory) -> Path:
    """The prepared inputs, written once (small: a few KB)."""
    d = tmp_path_factory.mktemp("inputs")
    df = table()
    df.to_csv(d / "demos.csv", index=False)
    bad = df.copy()
    bad["crashed"] = ["no", "yes", "maybe", "no", "no"]
    bad.to_csv(d / "crashed.csv", index=False)
    inf = df.copy()
    inf.loc[1, "accel"] = np.inf
    inf.to_csv(d / "accel_inf.csv", index=False)
    neg = df.copy()
    neg.loc[0, "gap"] = -3.0
    neg.to_csv(d / "gap_neg.csv", index=False)
    # rewards
    lin = Reward("driving", feature_specs(DEFAULT_FEATURES), np.linspace(-1, 1, 6), provenance={"method": "maxent"})
    lin.save(d / "lin.json")
    text = (d / "lin.json").read_text()
    (d / "nan.json").write_text(text.replace('"speed": -1.0', '"speed": NaN', 1))
    (d / "nested.json").write_text('{"format": "drive_irl.reward", "extra": ' + "[" * 200_000 + "]" * 200_000 + "}")
    esc = json.loads(text)
    esc["network"] = {"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [4],
                      "inputs": list(DEFAULT_FEATURES), "path": "../secret.txt"}
    (d / "escape.json").write_text(json.dumps(esc))
    (d / "secret.txt").write_text("secret")
    _hostile_reward(d / "evil")
    (d / "a_folder").mkdir()
    # routes on the tiny grid
    net = road_network(TINY_NET)
    pd.DataFrame({"id": ["r1", "r2"], "edges": ["A0A1 A1A2", "A0B0 B0C0"]}).to_csv(d / "routes.csv", index=False)
    pd.DataFrame({"id": ["p1", "p2"], "edges": ["A0A1 A1A2", "A0B0 B0C0"]}).to_csv(d / "other.csv", index=False)
    pd.DataFrame({"id": ["t1"], "from": ["A0A1"], "to": ["A1A2"]}).to_csv(d / "trips.csv", index=False)
    rm = make_reward(net, np.full(len(net.feature_names), 0.5), method="maxent", horizon=None, l2=0.0)
    rm.save(d / "route.json")
    torch.manual_seed(0)
    deep = make_reward(net, np.full(len(net.feature_names), 0.5), method="deep_maxent", horizon=None, l2=0.0,
                       network={"format": "torch_state_dict", "hidden": 8, "cost_scale": 1.0, "path": "deep.pt",
                                "feature_scale": np.maximum(net.features.max(axis=0), 1e-9).tolist()})
    deep.save(d / "deep.json")
    (d / "deep.pt").write_bytes(b"this is not a torch file")
    nohid = json.loads((d / "deep.json").read_text())
    del nohid["network"]["hidden"]
    save_state_dict(route_mlp(len(net.feature_names), 8).state_dict(), d / "nohid.pt")
    nohid["network"]["path"] = "nohid.pt"
    (d / "nohid.json").write_text(json.dumps(nohid))
    # traces, FCD, scenario and style files
    pd.DataFrame({"trace": ["a", "a"], "t": [0.0, 1.0], "x": [0.0, np.inf], "y": [0.0, 1.0]}).to_csv(
        d / "traces_inf.csv", index=False)
    pd.DataFrame({"trace": ["a", "a"], "t": [0.0, 1.0], "x": [0.0, 1.0], "y": [0.0, 1.0]}).to_csv(
        d / "traces.csv", index=False)
    (d / "bad.fcd.xml").write_text('<fcd-export><timestep time="abc"><vehicle id="v" x="1" y="2" speed="3" '
                                   'lane="e_0"/></timestep></fcd-export>')
    tiny = (ROOT / "scenarios" / "highway" / "tiny.toml").read_text()
    (d / "lanes.toml").write_text(tiny.replace("lanes_count = 2", 'lanes_count = "two"', 1))
    (d / "policy.toml").write_text(tiny.replace("[config]", "[config]\npolicy_frequency = 0", 1))
    (d / "explore.toml").write_text('explore_episodes = "many"\n' + tiny.replace("explore_episodes", "# was", 1))
    (d / "style_array.json").write_text("[1, 2]")
    (d / "style_str.json").write_text('{"weights": {"speed": "fast"}}')
    net_text = TINY_NET.read_text()
    i = net_text.index("<connection ")
    (d / "entity.net.xml").write_text(net_text[:i] + "<connection from='&nosuch;'/>" + net_text[i:])
    return d


FIT = "fit --demos {d}/demos.csv --out {o}/fit"
ROUTES_FIT = f"routes fit --net {TINY_NET} --routes {{d}}/routes.csv --out {{o}}/m.json"
PREDICT = f"routes predict --net {TINY_NET} --model {{d}}/route.json --trips {{d}}/trips.csv --out {{o}}/p.csv"
MATCH = f"traces match --net {TINY_NET} --traces {{d}}/traces.csv --out {{o}}/m.csv"
COLLECT = "collect highway --scenario tiny --style speedy --episodes 1 --out {o}/t.parquet"
DRIVE = "drive --reward {d}/lin.json --scenario tiny --episodes 1"
TRANSFER = "evaluate transfer --reward {d}/lin.json --scenario tiny --episodes 1 --out {o}/tr"
EVAL = f"routes evaluate --net {TINY_NET} --observed {{d}}/routes.csv --predicted {{d}}/routes.csv"
SUMO = f"collect sumo --sumocfg {TOWN_CFG} --out {{o}}/s.parquet"

# (id, arguments, words in the message, files put in the output folder first)
ROWS = [
    # numeric options: finite, in range, named
    ("fit-l2-nan", FIT + " --l2 nan", ["--l2", "finite", "nan"], []),
    ("fit-l2-negative", FIT + " --l2 -1", ["--l2", ">= 0"], []),
    ("fit-deep-l2-nan", FIT + " --method deep --l2 nan", ["--l2"], []),
    ("fit-samples-negative", FIT + " --method bayesian --samples -3", ["--samples", ">= 1"], []),
    ("fit-discount", FIT + " --discount 1.5", ["--discount"], []),
    ("routes-fit-l2-negative", ROUTES_FIT + " --l2 -1", ["--l2", ">= 0"], []),
    ("routes-fit-l2-nan", ROUTES_FIT + " --l2 nan", ["--l2", "finite"], []),
    ("routes-fit-batch-0", ROUTES_FIT + " --batch-size 0", ["--batch-size", ">= 1"], []),
    ("routes-fit-max-iter-0", ROUTES_FIT + " --max-iter 0", ["--max-iter", ">= 1"], []),
    ("routes-fit-dask-workers-0", ROUTES_FIT + " --backend dask --workers 0", ["--workers", ">= 1"], []),
    ("predict-chunk-negative", PREDICT + " --chunk-size -1", ["--chunk-size", ">= 1"], []),
    ("predict-chunk-0", PREDICT + " --chunk-size 0", ["--chunk-size"], []),
    ("predict-samples-negative", PREDICT + " --samples -2", ["--samples"], []),
    ("collect-explore-negative", COLLECT + " --explore-episodes -1", ["--explore-episodes", ">= 1"], []),
    ("collect-episodes-0", COLLECT.replace("--episodes 1", "--episodes 0"), ["--episodes"], []),
    ("drive-refine-negative", DRIVE + " --refine-episodes -3", ["--refine-episodes", ">= 0"], []),
    ("transfer-workers-0", TRANSFER + " --workers 0", ["--workers", ">= 1"], []),
    ("transfer-workers-negative", TRANSFER + " --workers -2", ["--workers"], []),
    ("match-sigma-nan", MATCH + " --sigma nan", ["--sigma", "finite"], []),
    ("match-sigma-negative", MATCH + " --sigma -5", ["--sigma", "> 0"], []),
    ("match-candidates-0", MATCH + " --candidates 0", ["--candidates", ">= 1"], []),
    ("sample-every-0", "traces sample --table {d}/demos.csv --every 0 --out {o}/tr.csv", ["--every"], []),
    ("sumo-end-negative", SUMO + " --end -5", ["--end", ">= 0"], []),
    ("sumo-end-before-begin", SUMO + " --begin 50 --end 10", ["--end", "after --begin"], []),
    ("export-end-nan", f"export --reward {{d}}/route.json --format sumo-weights --net {TINY_NET} --out {{o}}/w.xml "
     "--end nan", ["--end", "finite"], []),
    ("sumo-vehicles-unknown", SUMO + " --vehicles nosuchid --end 20", ["nosuchid", "never drove"], []),
    # files that are not what they claim
    ("sumo-net-is-a-route-file", f"collect sumo --net {TRAIN_ROU} --routes {TRAIN_ROU} --out {{o}}/s.parquet",
     ["train.rou.xml", "not a network", "<routes>"], []),
    ("fcd-time-abc", "collect sumo --fcd {d}/bad.fcd.xml --out {o}/s.parquet", ["bad.fcd.xml", "time", "'abc'"], []),
    ("crashed-bad-cell", "fit --demos {d}/crashed.csv --out {o}/fit", ["crashed.csv", "crashed", "row 2", "maybe"], []),
    ("accel-inf", "fit --demos {d}/accel_inf.csv --out {o}/fit", ["accel_inf.csv", "accel", "row 1"], []),
    ("gap-negative", "fit --demos {d}/gap_neg.csv --out {o}/fit", ["gap_neg.csv", "gap", ">= 0"], []),
    ("scenario-lanes-string", "collect highway --scenario {d}/lanes.toml --style speedy --episodes 1 "
     "--out {o}/t.parquet", ["lanes.toml", "lanes_count", "'two'"], []),
    ("scenario-explore-string", "collect highway --scenario {d}/explore.toml --style speedy --episodes 1 "
     "--out {o}/t.parquet", ["explore.toml", "explore_episodes", "many"], []),
    ("scenario-policy-0", "collect highway --scenario {d}/policy.toml --style speedy --episodes 1 "
     "--out {o}/t.parquet", ["policy.toml", "policy_frequency", "> 0"], []),
    ("style-array", "collect highway --scenario tiny --style {d}/style_array.json --episodes 1 --out {o}/t.parquet",
     ["style_array.json", "JSON object"], []),
    ("style-string-weight", "collect highway --scenario tiny --style {d}/style_str.json --episodes 1 "
     "--out {o}/t.parquet", ["style_str.json", "weights.speed", "'fast'"], []),
    ("reward-is-a-folder", "export --reward {d}/a_folder --format json --out {o}/r.json", ["a_folder", "folder"], []),
    ("out-is-a-folder", "export --reward {d}/lin.json --format json --out {o}", ["--out", "folder"], []),
    ("deep-route-pt-unloadable", PREDICT.replace("route.json", "deep.json"), ["deep.pt", "not a torch weights"], []),
    ("deep-route-no-hidden", PREDICT.replace("route.json", "nohid.json"), ["network.hidden"], []),
    ("reward-nested", "export --reward {d}/nested.json --format json --out {o}/r.json", ["nested.json", "nested"], []),
    ("drive-nan-reward", DRIVE.replace("lin.json", "nan.json"), ["nan.json", "NaN"], []),
    ("transfer-nan-reward", TRANSFER.replace("lin.json", "nan.json"), ["nan.json", "NaN"], []),
    ("routes-evaluate-no-shared-id", EVAL.replace("--predicted {d}/routes.csv", "--predicted {d}/other.csv"),
     ["other.csv", "no trip id is shared"], []),
    # security
    ("torchscript-refused", "export --reward {d}/evil/evil.json --format torchscript --out {o}/r.ts.pt",
     ["runs code", "--trust-code"], []),
    ("network-path-escape", "export --reward {d}/escape.json --format json --out {o}/r.json",
     ["escape.json", "network.path", "'../secret.txt'"], []),
    ("xml-undefined-entity", "export --reward {d}/route.json --format sumo-weights --net {d}/entity.net.xml "
     "--out {o}/w.xml", ["entity.net.xml", "undefined entity"], []),
    # one overwrite policy: an existing output is refused without --force, and left as it was
    ("overwrite-fit", FIT, ["exists", "--force"], ["fit/old.json"]),
    ("overwrite-collect-highway", COLLECT, ["t.parquet", "exists", "--force"], ["t.parquet"]),
    ("overwrite-collect-sumo", SUMO, ["s.parquet", "exists", "--force"], ["s.parquet"]),
    ("overwrite-traces-sample", "traces sample --table {d}/demos.csv --every 1 --out {o}/tr.csv",
     ["tr.csv", "exists"], ["tr.csv"]),
    ("overwrite-traces-match", MATCH, ["m.csv", "exists"], ["m.csv"]),
    ("overwrite-traces-match-errors", MATCH, ["m.errors.csv", "exists"], ["m.errors.csv"]),
    ("overwrite-routes-fit", ROUTES_FIT, ["m.json", "exists"], ["m.json"]),
    ("overwrite-routes-predict", PREDICT, ["p.csv", "exists"], ["p.csv"]),
    ("overwrite-routes-evaluate", EVAL + " --json {o}/e.json", ["e.json", "exists"], ["e.json"]),
    ("overwrite-transfer", TRANSFER, ["exists", "--force"], ["tr/report.md"]),
    ("overwrite-export", "export --reward {d}/lin.json --format json --out {o}/r.json", ["r.json", "exists"],
     ["r.json"]),
    ("overwrite-drive-json", DRIVE + " --json {o}/dr.json", ["dr.json", "exists"], ["dr.json"]),
]


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("row", ROWS, ids=[r[0] for r in ROWS])
def test_bad_input_gives_one_clean_line_and_no_output(row, d, tmp_path, capsys, monkeypatch):
    _, args, words, pre = row
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))
    o = tmp_path / "out"
    o.mkdir()
    for rel in pre:
        (o / rel).parent.mkdir(parents=True, exist_ok=True)
        (o / rel).write_text("old content")
    before = _snapshot(o)
    inputs = _snapshot(d) if len(list(d.rglob("*"))) < 50 else None
    argv = args.format(d=d, o=o).split()
    rc = main(argv)
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2, f"exit {rc}, stderr {err}"
    msg = [line for line in err if line.startswith("drive-irl: error: ")]
    assert len(msg) == 1, err
    for w in words:
        assert w in msg[0], f"{w!r} not in {msg[0]!r}"
    assert _snapshot(o) == before, "output folder changed"
    if inputs is not None:
        assert _snapshot(d) == inputs, "an input file changed"


def test_crashed_yes_no_words_are_read_as_booleans(tmp_path):
    """pandas 3 reads text as ``str``: the words must still parse (they used to all become True)."""
    from drive_irl.schema import read_table

    df = table()
    df["crashed"] = ["no", "yes", "False", "0", "TRUE"]
    df.to_csv(tmp_path / "t.csv", index=False)
    assert read_table(tmp_path / "t.csv")["crashed"].tolist() == [False, True, False, False, True]
    df["crashed"] = [0, 1, 0, 0, 1]
    df.to_csv(tmp_path / "n.csv", index=False)
    assert read_table(tmp_path / "n.csv")["crashed"].tolist() == [False, True, False, False, True]


def test_force_overwrites(d, tmp_path):
    """The other half of the policy: with --force the same command replaces the output."""
    out = tmp_path / "r.json"
    out.write_text("old")
    assert main(["export", "--reward", str(d / "lin.json"), "--format", "json", "--out", str(out), "--force"]) == 0
    assert json.loads(out.read_text())["kind"] == "driving"


def test_entry_point_in_a_subprocess(d, tmp_path):
    """The installed command behaves like main(): exit 2 and one line on stderr, no traceback."""
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    p = subprocess.run([sys.executable, "-m", "drive_irl", "fit", "--demos", str(d / "demos.csv"), "--out",
                        str(tmp_path / "fit"), "--l2", "nan"], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 2
    assert p.stderr.strip().splitlines()[-1].startswith("drive-irl: error: --l2")
    assert "Traceback" not in p.stderr and not (tmp_path / "fit").exists()


def test_traces_nan_and_inf_fixes_follow_one_rule(d, tmp_path, capsys):
    """A fix whose x is infinite is treated as one whose x is NaN (issue 15): its trace is listed as unmatched
    with the reason (issue 17: the other traces are still matched), and the command exits 2 when none matched."""
    src = pd.read_csv(d / "traces_inf.csv")
    both = pd.concat([src.assign(trace="with-inf"), src.assign(trace="with-nan", x=src["x"].where(~np.isinf(src["x"])))])
    both.to_csv(tmp_path / "both.csv", index=False)
    rc = main(["traces", "match", "--net", str(TINY_NET), "--traces", str(tmp_path / "both.csv"),
               "--out", str(tmp_path / "m.csv")])
    assert rc == 2
    errors = pd.read_csv(tmp_path / "m.errors.csv")
    assert set(errors["trace"]) == {"with-inf", "with-nan"}
    for reason in errors["reason"]:
        assert "column 'x'" in reason and "expected a finite number" in reason
