"""Untrusted files never run code and never reach outside their folder (issue 15, security part).

* A TorchScript network is code: a crafted module whose ``forward`` writes a file is refused by every loader
  unless the caller opts in with ``trust_code`` / ``--trust-code`` (and with it, it really does run: the test
  proves the file is hostile).
* ``network.path`` stays inside the reward JSON's folder: absolute paths, ``..`` and symbolic links out are
  refused, and ``export --format json`` copies nothing.
* NaN / infinity anywhere in a reward JSON, and absurd nesting, are refused with the file named.
* Weights files are read with ``torch.load(weights_only=True)``: a pickle carrying code is refused.
* XML readers refuse entity declarations and external entities and turn parse errors into the standard error.
* The deep ``.pt`` is byte-reproducible and ``summary.json`` holds no machine-dependent path.
"""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path

import numpy as np
import pytest
import torch

from drive_irl.cli import main
from drive_irl.export import (
    ExportError,
    export_json,
    export_torchscript,
    load_network_module,
    save_deep_reward,
)
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.irl.deep import RewardNet
from drive_irl.reward import Reward, RewardFormatError, load_reward
from drive_irl.weights import WeightsError, load_state_dict, save_state_dict
from tests.test_reward_format import table

ROOT = Path(__file__).resolve().parents[1]
TINY_NET = ROOT / "scenarios" / "routes" / "tiny.net.xml"


class FileWriter(torch.nn.Module):
    """A "reward network" whose forward writes ``AAAA`` into ``target`` (``torch.from_file(shared=True)`` creates
    and maps the file): what a hostile TorchScript reward can do when it is loaded and evaluated."""

    def __init__(self, target: str):
        super().__init__()
        self.target = target

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        t = torch.from_file(self.target, shared=True, size=4, dtype=torch.uint8)
        t.fill_(65)
        return x.sum(1) + t.to(torch.float64).sum() * 0.0


def _hostile_reward(folder: Path) -> tuple[Path, Path]:
    """A reward JSON whose network is the file-writing TorchScript module beside it; returns (json, target)."""
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / "pwned.bin"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.jit.save(torch.jit.script(FileWriter(str(target))), str(folder / "evil.ts.pt"))
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(len(DEFAULT_FEATURES)),
               network={"format": "torchscript", "path": "evil.ts.pt", "inputs": list(DEFAULT_FEATURES)})
    return r.save(folder / "evil.json"), target


# ------------------------------------------------------------------------------------------ TorchScript


def test_malicious_torchscript_reward_is_refused_by_default(tmp_path):
    path, target = _hostile_reward(tmp_path / "in")
    r = load_reward(path)  # reading the JSON is data only
    with pytest.raises(ExportError, match="runs code.*--trust-code"):
        r.score_table(table())
    with pytest.raises(ExportError, match="trust-code"):
        load_network_module(r)
    with pytest.raises(ExportError, match="trust-code"):
        export_torchscript(r, tmp_path / "out.ts.pt")
    assert not target.exists() and not (tmp_path / "out.ts.pt").exists()
    # the CLI: export (torchscript and json views) refuses too, with one line and exit 2, and writes nothing
    assert main(["export", "--reward", str(path), "--format", "torchscript", "--out", str(tmp_path / "o.ts.pt")]) == 2
    assert not target.exists() and not (tmp_path / "o.ts.pt").exists()


def test_trust_code_really_runs_the_files_code(tmp_path):
    """The opt-in is what it says: with trust_code the hostile module runs (so refusing it by default matters)."""
    path, target = _hostile_reward(tmp_path / "in")
    vals = load_reward(path, trust_code=True).score_table(table())
    assert np.all(np.isfinite(vals.to_numpy()))
    assert target.read_bytes() == b"AAAA"


def test_drive_and_transfer_refuse_torchscript_without_trust_code(tmp_path, capsys):
    path, target = _hostile_reward(tmp_path / "in")
    assert main(["drive", "--reward", str(path), "--scenario", "tiny", "--episodes", "1",
                 "--explore-episodes", "2", "--refine-episodes", "1"]) == 2
    assert "trust-code" in capsys.readouterr().err
    assert not target.exists()


def test_pickle_with_code_in_a_weights_file_is_refused(tmp_path):
    class Boom:
        def __reduce__(self):
            return (os.system, (f"touch {tmp_path / 'boom'}",))

    torch.save({"w": Boom()}, tmp_path / "bad.pt")
    with pytest.raises(WeightsError, match="bad.pt.*not a torch weights file"):
        load_state_dict(tmp_path / "bad.pt")
    assert not (tmp_path / "boom").exists()
    # through a reward JSON: the standard error, no code run
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6),
               network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [4],
                        "inputs": list(DEFAULT_FEATURES), "path": "bad.pt"})
    r.save(tmp_path / "r.json")
    with pytest.raises(ExportError, match="not a torch weights file"):
        load_reward(tmp_path / "r.json").score_table(table())
    assert not (tmp_path / "boom").exists()


def test_absurd_hidden_width_is_refused_before_allocating(tmp_path):
    net = RewardNet(6, (4,))
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6),
               network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [4],
                        "inputs": list(DEFAULT_FEATURES)})
    save_deep_reward(r, net, tmp_path / "r.json")
    d = json.loads((tmp_path / "r.json").read_text())
    d["network"]["hidden"] = [10**9]
    (tmp_path / "r.json").write_text(json.dumps(d))
    with pytest.raises(ExportError, match="network.hidden"):
        load_reward(tmp_path / "r.json").score_table(table())


# ------------------------------------------------------------------------------------------ network.path


def _deep_reward_json(folder: Path, rel: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    d = {"format": "drive_irl.reward", "format_version": 1, "kind": "driving",
         "features": [{"name": n} for n in DEFAULT_FEATURES], "weights": {n: 0.0 for n in DEFAULT_FEATURES},
         "network": {"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [4],
                     "inputs": list(DEFAULT_FEATURES), "path": rel}}
    p = folder / "r.json"
    p.write_text(json.dumps(d))
    return p


@pytest.mark.parametrize("rel", ["/etc/passwd", "../secret.txt", "sub/../../secret.txt", "..", "C:/x.pt"])
def test_network_path_outside_the_folder_is_refused(tmp_path, rel):
    (tmp_path / "secret.txt").write_text("secret")
    p = _deep_reward_json(tmp_path / "models", rel)
    with pytest.raises(RewardFormatError, match="network.path"):
        load_reward(p)
    assert main(["export", "--reward", str(p), "--format", "json", "--out", str(tmp_path / "out" / "r.json")]) == 2
    assert not (tmp_path / "out").exists()


def test_symlink_out_of_the_folder_is_refused(tmp_path):
    (tmp_path / "secret.txt").write_text("secret")
    p = _deep_reward_json(tmp_path / "models", "net.pt")
    (tmp_path / "models" / "net.pt").symlink_to(tmp_path / "secret.txt")
    with pytest.raises(RewardFormatError, match="outside the reward's folder"):
        load_reward(p)


def test_resolved_path_in_a_file_is_refused(tmp_path):
    p = _deep_reward_json(tmp_path / "models", "net.pt")
    d = json.loads(p.read_text())
    d["network"]["resolved_path"] = str(tmp_path / "secret.txt")
    p.write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match="network.resolved_path"):
        load_reward(p)


def test_export_json_refusing_overwrite_copies_no_network_file(tmp_path):
    """Both outputs are checked first: a refused OUT.json leaves no new OUT.pt behind."""
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6),
               network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [4],
                        "inputs": list(DEFAULT_FEATURES)})
    save_deep_reward(r, RewardNet(6, (4,)), tmp_path / "in" / "r.json")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "r.json").write_text("{}")
    with pytest.raises(FileExistsError):
        export_json(load_reward(tmp_path / "in" / "r.json"), tmp_path / "out" / "r.json")
    assert sorted(os.listdir(tmp_path / "out")) == ["r.json"]


# ------------------------------------------------------------------------------------------ numbers


@pytest.mark.parametrize("value", ["NaN", "Infinity", "-Infinity", "1e999", "-1e400"])
def test_non_finite_numbers_anywhere_are_refused(tmp_path, value):
    base = {"format": "drive_irl.reward", "format_version": 1, "kind": "driving",
            "features": [{"name": "speed"}], "weights": {"speed": 1.0}}
    for field in ("weights", "extra", "provenance"):
        text = json.dumps(base)
        text = {"weights": text.replace('"speed": 1.0', f'"speed": {value}'),
                "extra": text[:-1] + f', "extra": {{"x": [{value}]}}}}',
                "provenance": text[:-1] + f', "provenance": {{"a": {{"b": {value}}}}}}}'}[field]
        (tmp_path / "r.json").write_text(text)
        with pytest.raises(RewardFormatError, match=r"r\.json.*(finite|infinity)"):
            load_reward(tmp_path / "r.json")
    with pytest.raises(RewardFormatError, match="not a finite number"):
        Reward.from_dict(dict(base, weights={"speed": float("nan")}))


def test_deep_nesting_is_refused_without_recursion_error(tmp_path):
    p = tmp_path / "deep.json"
    p.write_text('{"format": "drive_irl.reward", "extra": ' + "[" * 200_000 + "]" * 200_000 + "}")
    with pytest.raises(RewardFormatError, match="deep.json.*nested deeper"):
        load_reward(p)
    assert main(["export", "--reward", str(p), "--format", "json", "--out", str(tmp_path / "o.json")]) == 2


def test_saved_rewards_never_contain_nan(tmp_path):
    r = Reward("driving", feature_specs(["speed"]), np.ones(1), extra={"curve": [{"grad_norm": float("nan")}]})
    text = r.save(tmp_path / "r.json").read_text()
    assert "NaN" not in text and load_reward(tmp_path / "r.json").extra["curve"][0]["grad_norm"] is None


# ------------------------------------------------------------------------------------------ XML


BOMB = """<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">]>
<meandata><interval begin="0" end="1"><edge id="&lol2;" effort="1"/></interval></meandata>
"""
EXTERNAL = """<?xml version="1.0"?>
<!DOCTYPE x [<!ENTITY ext SYSTEM "file:///etc/passwd">]>
<meandata><interval begin="0" end="1"><edge id="&ext;" effort="1"/></interval></meandata>
"""


@pytest.mark.parametrize("text,words", [(BOMB, "forbidden XML"), (EXTERNAL, "forbidden XML"),
                                        ("<meandata><interval>&undefined;</interval></meandata>", "undefined entity"),
                                        ("<meandata><interval>", "malformed XML")])
def test_xml_readers_refuse_entities_and_report_parse_errors(tmp_path, text, words):
    from drive_irl.export import read_sumo_weights
    from drive_irl.sources.sumo import SumoError, read_fcd

    p = tmp_path / "w.xml"
    p.write_text(text)
    with pytest.raises(ExportError, match=f"w.xml.*{words}"):
        read_sumo_weights(p)
    with pytest.raises(SumoError, match="w.xml"):
        read_fcd(p)


def test_export_sumo_weights_on_a_net_with_an_undefined_entity_is_a_clean_error(tmp_path, capsys):
    from drive_irl.irl.routes import make_reward
    from drive_irl.mdp.roads import road_network

    net = road_network(TINY_NET)
    r = make_reward(net, np.full(len(net.feature_names), 0.5), method="maxent", horizon=None, l2=0.0)
    r.save(tmp_path / "r.json")
    text = TINY_NET.read_text()
    bad = tmp_path / "bad.net.xml"
    i = text.index("<connection ")
    bad.write_text(text[:i] + "<connection from='&nosuch;'/>" + text[i:])
    rc = main(["export", "--reward", str(tmp_path / "r.json"), "--format", "sumo-weights", "--net", str(bad),
               "--out", str(tmp_path / "w.xml")])
    err = capsys.readouterr().err
    assert rc == 2 and "bad.net.xml" in err and err.count("\n") == 1
    assert not (tmp_path / "w.xml").exists()


# ------------------------------------------------------------------------------------------ reproducibility


def test_weights_files_are_byte_identical_for_the_same_tensors(tmp_path):
    torch.manual_seed(3)
    net = RewardNet(6, (8,))
    a = save_state_dict(net.state_dict(), tmp_path / "a.pt").read_bytes()
    b = save_state_dict({k: v.clone() for k, v in net.state_dict().items()}, tmp_path / "sub" / "b.pt").read_bytes()
    assert a == b and b"tmp" not in a
    state = load_state_dict(tmp_path / "a.pt")
    assert all(torch.equal(state[k], v) for k, v in net.state_dict().items())


def _bomb(root: str, levels: int = 8) -> str:
    ents = ['<!ENTITY e0 "aaaaaaaaaa">'] + [f"<!ENTITY e{i} \"{f'&e{i - 1};' * 10}\">" for i in range(1, levels)]
    return f'<?xml version="1.0"?>\n<!DOCTYPE x [{"".join(ents)}]>\n<{root}><edge id="&e{levels - 1};"/></{root}>\n'


def test_entity_expansion_is_capped_in_network_and_route_readers(tmp_path):
    """sumolib's SAX reader (expat >= 2.4 caps amplification) and the route reader (entity declarations refused)
    end a 'billion laughs' file with the standard error, quickly."""
    from drive_irl.features.roads import NetworkError, read_net
    from drive_irl.route_table import RouteFileError, read_routes

    (tmp_path / "b.net.xml").write_text(_bomb("net"))
    with pytest.raises(NetworkError, match="b.net.xml"):
        read_net(tmp_path / "b.net.xml")
    (tmp_path / "b.rou.xml").write_text(_bomb("routes"))
    with pytest.raises(RouteFileError, match="b.rou.xml.*forbidden XML construct"):
        read_routes(tmp_path / "b.rou.xml")
