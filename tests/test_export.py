"""Exports for planners: SUMO edge weights routed by duarouter, TorchScript loaded by torch alone, the
``drive`` planner against the library's closed-loop evaluation, and the CLI's bad-input paths."""

import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import torch

from drive_irl.cli import main
from drive_irl.evaluate.routes import most_likely_routes
from drive_irl.export import (
    DUAROUTER_OPTIONS,
    ExportError,
    export_json,
    export_torchscript,
    read_sumo_weights,
    save_deep_reward,
    sumo_edge_values,
    turn_costs,
    write_sumo_weights,
)
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs, step_features
from drive_irl.irl.routes import make_reward, network_costs, save_deep
from drive_irl.mdp.roads import road_network
from drive_irl.networks import route_mlp
from drive_irl.reward import Reward, load_reward

ROOT = Path(__file__).resolve().parents[1]
TINY_NET = ROOT / "scenarios" / "routes" / "tiny.net.xml"
TOWN_NET = ROOT / "scenarios" / "sumo" / "tiny_town" / "tiny_town.net.xml"


@pytest.fixture(autouse=True)
def _cache(monkeypatch, tmp_path_factory):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


@pytest.fixture(scope="module")
def net():
    return road_network(TINY_NET)


def linear_route_reward(net, *, turn_weights: bool = True, seed: int = 0) -> Reward:
    w = np.random.default_rng(seed).uniform(0.05, 1.0, len(net.feature_names))
    if not turn_weights:
        w[net.n_edge_features:] = 0.0
    r = make_reward(net, w, method="maxent", horizon=None, l2=0.0)
    r.provenance["net"] = str(TINY_NET)
    return r


def deep_route_reward(net, tmp_path) -> Reward:
    torch.manual_seed(0)
    mlp = route_mlp(len(net.feature_names), 8)
    scale = np.maximum(net.features.max(axis=0), 1e-9)
    r = make_reward(net, np.zeros(len(net.feature_names)), method="deep_maxent", horizon=None, l2=0.0,
                    network={"format": "torch_state_dict", "hidden": 8, "feature_scale": scale.tolist(),
                             "cost_scale": 3.0, "architecture": "Linear-Tanh-Linear-Softplus"})
    save_deep(r, mlp, str(tmp_path / "route_deep.json"))
    return load_reward(tmp_path / "route_deep.json")


def duarouter(net_file, trips, weights, out, *extra):
    import sumo

    home = sumo.SUMO_HOME
    env = dict(os.environ, PROJ_LIB=os.path.join(home, "data", "proj"))
    cmd = [os.path.join(home, "bin", "duarouter"), "-n", str(net_file), "--route-files", str(trips),
           "--weight-files", str(weights), "-o", str(out), "--no-step-log", "--routing-algorithm", "dijkstra", *extra]
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    return {v.get("id"): v.find("route").get("edges").split() for v in ET.parse(out).getroot().iter("vehicle")}


def all_pair_trips(net, path):
    ids = net.edge_ids
    pairs = [(o, d) for o in range(len(ids)) for d in range(len(ids)) if o != d]
    with open(path, "w") as fh:
        fh.write("<routes>\n")
        for k, (o, d) in enumerate(pairs):
            fh.write(f'    <trip id="t{k}" depart="0" from="{ids[o]}" to="{ids[d]}"/>\n')
        fh.write("</routes>\n")
    return np.array(pairs)


# ----------------------------------------------------------------------------------------- SUMO weights


@pytest.mark.parametrize("which", ["linear", "deep"])
def test_duarouter_with_exported_weights_gives_the_librarys_routes(net, tmp_path, which):
    r = linear_route_reward(net) if which == "linear" else deep_route_reward(net, tmp_path)
    vals = write_sumo_weights(r, TINY_NET, tmp_path / "w.xml")
    assert vals.dropped == 0.0 and (vals.internal > 0).any()  # turn costs are carried by the internal edges
    pairs = all_pair_trips(net, tmp_path / "trips.xml")
    pred = most_likely_routes(net, turn_costs(r, net), pairs[:, 0], pairs[:, 1])
    got = duarouter(TINY_NET, tmp_path / "trips.xml", tmp_path / "w.xml", tmp_path / "out.rou.xml", *DUAROUTER_OPTIONS)
    ids = net.edge_ids
    same = [got[f"t{k}"] == [ids[i] for i in p] for k, p in enumerate(pred)]
    assert len(got) == len(pairs) and all(same), f"{len(same) - sum(same)} of {len(same)} routes differ"


def test_traveltime_attribute_agrees_without_turn_costs(net, tmp_path):
    r = linear_route_reward(net, turn_weights=False, seed=3)
    vals = write_sumo_weights(r, TINY_NET, tmp_path / "w.xml")
    assert (vals.internal == 0).all()
    tt = read_sumo_weights(tmp_path / "w.xml", TINY_NET, attribute="traveltime")
    ff = dict(zip(net.edge_ids, net.free_flow_time))
    assert all(tt[e] >= ff[e] * (1 - 1e-12) for e in net.edge_ids)  # SUMO's lower bound never bites
    pairs = all_pair_trips(net, tmp_path / "trips.xml")
    pred = most_likely_routes(net, turn_costs(r, net), pairs[:, 0], pairs[:, 1])
    got = duarouter(TINY_NET, tmp_path / "trips.xml", tmp_path / "w.xml", tmp_path / "out.rou.xml", "--no-internal-links")
    assert all(got[f"t{k}"] == [net.edge_ids[i] for i in p] for k, p in enumerate(pred))


def test_edge_values_sum_to_the_librarys_route_costs(net):
    r = linear_route_reward(net, seed=5)
    vals = sumo_edge_values(r, TINY_NET)
    c = turn_costs(r, net)
    e = vals.edges.to_numpy()
    # every turn's cost = edge entered + what its internal edge carries (one-lane turns: one internal edge each)
    from drive_irl.export import _internal_chains

    chains = _internal_chains(TINY_NET)
    for t in range(net.n_turns):
        a, b = net.edge_ids[net.turn_from[t]], net.edge_ids[net.turn_to[t]]
        first = chains[(a, b)][0][0]
        assert e[net.turn_to[t]] + vals.internal[first] == pytest.approx(c[t], rel=1e-12, abs=1e-15)


def test_weights_for_another_network_are_refused(net, tmp_path):
    r = linear_route_reward(net)
    write_sumo_weights(r, TINY_NET, tmp_path / "w.xml")
    assert len(read_sumo_weights(tmp_path / "w.xml", net)) > net.n_states
    with pytest.raises(ExportError, match=r"field 'edge id': .* not in .*tiny_town.*another network"):
        read_sumo_weights(tmp_path / "w.xml", TOWN_NET)
    (tmp_path / "cut.xml").write_text((tmp_path / "w.xml").read_text()[:300])
    with pytest.raises(ExportError, match="malformed XML"):
        read_sumo_weights(tmp_path / "cut.xml")
    driving = Reward("driving", feature_specs(DEFAULT_FEATURES), np.ones(6))
    with pytest.raises(ExportError, match="field 'kind'"):
        write_sumo_weights(driving, TINY_NET, tmp_path / "x.xml")


# ----------------------------------------------------------------------------------------- TorchScript


def _jit_values(path, x):
    m = torch.jit.load(str(path))
    return {"v": m(torch.as_tensor(np.asarray(x, dtype=float))).tolist(), "names": list(m.feature_names),
            "output": m.output}


def test_torchscript_file_needs_torch_only(net, tmp_path):
    """A fresh interpreter that imports torch and nothing of drive_irl evaluates the exported files."""
    r = deep_route_reward(net, tmp_path)
    export_torchscript(r, tmp_path / "route.ts.pt")
    code = ("import json, sys, torch\n"
            f"m = torch.jit.load({str(tmp_path / 'route.ts.pt')!r}, _extra_files={{'reward.json': ''}})\n"
            "x = torch.tensor(json.loads(sys.stdin.read()), dtype=torch.float64)\n"
            "assert not any(k.startswith('drive_irl') for k in sys.modules)\n"
            "print(json.dumps({'v': m(x).tolist(), 'names': list(m.feature_names)}))\n")
    res = subprocess.run([sys.executable, "-c", code], input=json.dumps(net.features.tolist()), capture_output=True,
                         text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    np.testing.assert_allclose(out["v"], network_costs(r, net), rtol=1e-12)
    assert out["names"] == net.feature_names


def test_torchscript_of_a_deep_maxent_reward_matches_the_library(tmp_path):
    from drive_irl.irl.deep import fit_deep_maxent
    from drive_irl.testbeds import binaryworld

    world = binaryworld(6, seed=0)
    res = fit_deep_maxent(world.mdp, world.demonstrations(8, 6, seed=1), n_iter=3, hidden=(8,), horizon=6)
    res.save_network(str(tmp_path / "net.pt"))
    res.reward.save(tmp_path / "deep.json")
    r = load_reward(tmp_path / "deep.json")
    export_torchscript(r, tmp_path / "deep.ts.pt")
    X = world.mdp.features[:, 0, :]
    out = _jit_values(tmp_path / "deep.ts.pt", X)
    np.testing.assert_allclose(out["v"], res.net.reward(X), rtol=1e-12)
    assert out["names"] == list(world.mdp.feature_names) and out["output"] == "reward"


def test_torchscript_of_a_deep_driving_reward_scores_tables_like_the_library(tmp_path):
    from drive_irl.irl.deep import RewardNet
    from tests.test_reward_format import table

    torch.manual_seed(1)
    net = RewardNet(6, (8, 4), mean=np.full(6, 0.5), scale=np.full(6, 0.3))
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6),
               network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [8, 4],
                        "inputs": list(DEFAULT_FEATURES)})
    save_deep_reward(r, net, tmp_path / "deep.json", fmt="state_dict")
    loaded = load_reward(tmp_path / "deep.json")
    df = table()
    phi = step_features(df, DEFAULT_FEATURES).to_numpy().copy()  # pandas 3 hands out read-only arrays
    np.testing.assert_allclose(loaded.score_table(df).to_numpy(), net.reward(phi), rtol=1e-12)
    export_torchscript(loaded, tmp_path / "deep.ts.pt")
    np.testing.assert_allclose(_jit_values(tmp_path / "deep.ts.pt", phi)["v"], net.reward(phi), rtol=1e-12)
    # a reward stored as TorchScript beside its JSON scores the same
    save_deep_reward(Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6)), net, tmp_path / "ts.json",
                     fmt="torchscript")
    ts = load_reward(tmp_path / "ts.json")
    assert ts.network["format"] == "torchscript"
    with pytest.raises(ExportError, match="trust-code"):  # TorchScript is code: refused unless the caller opts in
        ts.score_table(df)
    np.testing.assert_allclose(ts.score_table(df, trust_code=True).to_numpy(), net.reward(phi), rtol=1e-12)
    trusted = load_reward(tmp_path / "ts.json", trust_code=True)
    np.testing.assert_allclose(trusted.score_table(df).to_numpy(), net.reward(phi), rtol=1e-12)
    # the JSON export carries the network file beside it
    export_json(loaded, tmp_path / "copy" / "r.json")
    assert (tmp_path / "copy" / "r.pt").exists()
    np.testing.assert_allclose(load_reward(tmp_path / "copy" / "r.json").score_table(df).to_numpy(), net.reward(phi), rtol=1e-12)


def test_torchscript_of_route_rewards_gives_the_librarys_turn_costs(net, tmp_path):
    for r in (linear_route_reward(net), deep_route_reward(net, tmp_path)):
        export_torchscript(r, tmp_path / "route.ts.pt", force=True)
        out = _jit_values(tmp_path / "route.ts.pt", net.features)
        np.testing.assert_allclose(out["v"], network_costs(r, net), rtol=1e-12)  # summation order: ~1 ulp
        assert out["output"] == "cost" and out["names"] == net.feature_names


# ------------------------------------------------------------------------------------------------- CLI


def test_export_cli_formats_and_no_overwrite_without_force(net, tmp_path, capsys):
    r = linear_route_reward(net)
    r.save(tmp_path / "route.json")
    for fmt, out in (("json", "r2.json"), ("sumo-weights", "w.xml"), ("torchscript", "r.ts.pt")):
        args = ["export", "--reward", str(tmp_path / "route.json"), "--format", fmt, "--out", str(tmp_path / out)]
        assert main(args) == 0
        before = (tmp_path / out).read_bytes()
        assert main(args) == 2
        assert "--force" in capsys.readouterr().err
        assert (tmp_path / out).read_bytes() == before
        assert main(args + ["--force"]) == 0
    assert load_reward(tmp_path / "r2.json").weight_dict() == r.weight_dict()
    # a reward learned on another network: its features do not exist here
    assert main(["export", "--reward", str(tmp_path / "route.json"), "--format", "sumo-weights", "--net",
                 str(tmp_path / "missing.net.xml"), "--out", str(tmp_path / "w2.xml")]) == 2
    assert "no such network file" in capsys.readouterr().err
    (tmp_path / "bad.json").write_text('{"format": "drive_irl.reward", "format_version": 1, "kind": "driving", "feat')
    assert main(["export", "--reward", str(tmp_path / "bad.json"), "--format", "json", "--out", str(tmp_path / "b.json")]) == 2
    assert "truncated" in capsys.readouterr().err


def test_drive_equals_the_librarys_closed_loop_evaluation(tmp_path):
    from drive_irl.evaluate.metrics import closed_loop
    from drive_irl.evaluate.transfer import evaluate_transfer
    from drive_irl.sources.highway import load_style

    style = load_style("speedy")
    r = Reward("driving", feature_specs(DEFAULT_FEATURES), style.vector(DEFAULT_FEATURES) * 0.8 + 0.05,
               provenance={"method": "maxent", "group": {"style": "speedy"}}, mdp={"type": "driving", "discount": 0.9})
    r.save(tmp_path / "speedy.json")
    assert main(["drive", "--reward", str(tmp_path / "speedy.json"), "--scenario", "tiny", "--episodes", "2",
                 "--seed", "900000", "--json", str(tmp_path / "drive.json")]) == 0
    got = json.loads((tmp_path / "drive.json").read_text())["metrics"]
    lib = evaluate_transfer({"speedy": r}, "tiny", episodes=2, seed=900000, drivers=("expert", "learned"),
                            bootstrap=20, progress=False)["summary"]["speedy"]["learned"]
    assert got["episodes"] == 2
    assert got["mean_speed"] == lib["mean_speed"]["mean"]
    assert got["collision_rate"] == lib["collision_rate"]["mean"]
    assert got["lane_change_rate"] == lib["lane_change_rate"]["mean"]
    assert got["true_return"] == pytest.approx(lib["return"]["mean"], rel=1e-12)
    direct = closed_loop(load_reward(tmp_path / "speedy.json"), "tiny", episodes=2, seed=900000,
                         true_weights=style.weights)
    assert direct.metrics == pytest.approx(got, nan_ok=True)
    assert 0.0 < got["mean_time_headway"] <= 4.0 and 15.0 <= got["mean_speed"] <= 35.0


@pytest.mark.slow  # about 14 s idle; test_duarouter_with_exported_weights_gives_the_librarys_routes checks the export
def test_fitted_route_model_exported_for_duarouter_reproduces_routes_predict(net, tmp_path):
    """End to end: `routes fit` -> `export --format sumo-weights` -> duarouter = `routes predict`."""
    import pandas as pd

    from drive_irl.evaluate.routes import routes_to_table, simulate_population
    from drive_irl.route_table import edge_lists, read_routes, write_routes

    w = np.zeros(len(net.feature_names))
    w[net.feature_names.index("free_flow_time")] = 15.0
    w[net.feature_names.index("turn_left")] = 1.0
    o, d, R = simulate_population(net, w, 40, seed=0, min_hops=2)
    write_routes(routes_to_table(net, R, [f"v{i}" for i in range(40)]), tmp_path / "train.rou.xml")
    assert main(["routes", "fit", "--net", str(TINY_NET), "--routes", str(tmp_path / "train.rou.xml"), "--out",
                 str(tmp_path / "model.json"), "--max-iter", "15", "--quiet"]) == 0
    pairs = all_pair_trips(net, tmp_path / "trips.xml")
    trips = pd.DataFrame({"id": [f"t{k}" for k in range(len(pairs))], "from": [net.edge_ids[a] for a in pairs[:, 0]],
                          "to": [net.edge_ids[b] for b in pairs[:, 1]], "depart": "0"})
    trips.to_csv(tmp_path / "trips.csv", index=False)
    assert main(["routes", "predict", "--net", str(TINY_NET), "--model", str(tmp_path / "model.json"), "--trips",
                 str(tmp_path / "trips.csv"), "--out", str(tmp_path / "pred.rou.xml"), "--quiet"]) == 0
    pred = read_routes(tmp_path / "pred.rou.xml")
    assert main(["export", "--reward", str(tmp_path / "model.json"), "--format", "sumo-weights", "--out",
                 str(tmp_path / "w.xml")]) == 0  # the network comes from the model's provenance
    got = duarouter(TINY_NET, tmp_path / "trips.xml", tmp_path / "w.xml", tmp_path / "out.rou.xml", *DUAROUTER_OPTIONS)
    lib = dict(zip(pred["id"], edge_lists(pred)))
    assert len(lib) == len(pairs)
    same = [got[k] == v for k, v in lib.items()]
    assert all(same), f"{len(same) - sum(same)} of {len(same)} routes differ"


def test_network_without_internal_links_reports_dropped_turn_costs(net, tmp_path):
    import sumo

    plain = tmp_path / "plain.net.xml"
    env = dict(os.environ, PROJ_LIB=os.path.join(sumo.SUMO_HOME, "data", "proj"))
    subprocess.run([os.path.join(sumo.SUMO_HOME, "bin", "netconvert"), "-s", str(TINY_NET), "--no-internal-links",
                    "-o", str(plain), "--no-warnings"], env=env, check=True, capture_output=True, timeout=120)
    with_turns = linear_route_reward(net)
    vals = sumo_edge_values(with_turns, plain)
    assert vals.dropped > 0 and any("not in the file" in n for n in vals.notes)
    # without turn costs nothing is lost and duarouter still gives the library's routes
    r = linear_route_reward(net, turn_weights=False, seed=7)
    vals = write_sumo_weights(r, plain, tmp_path / "w.xml")
    assert vals.dropped == 0.0 and len(vals.internal) == 0
    pairs = all_pair_trips(net, tmp_path / "trips.xml")
    pred = most_likely_routes(net, turn_costs(r, net), pairs[:, 0], pairs[:, 1])
    got = duarouter(plain, tmp_path / "trips.xml", tmp_path / "w.xml", tmp_path / "out.rou.xml", *DUAROUTER_OPTIONS)
    assert all(got[f"t{k}"] == [net.edge_ids[i] for i in p] for k, p in enumerate(pred))


def test_cli_migrates_old_files_and_drive_refuses_route_rewards(net, tmp_path, capsys):
    (tmp_path / "v0.json").write_text(json.dumps({"weights": {"speed": 1.0, "collision": -3.0}}))
    assert main(["export", "--reward", str(tmp_path / "v0.json"), "--format", "json", "--out", str(tmp_path / "v1.json")]) == 0
    d = json.loads((tmp_path / "v1.json").read_text())
    assert d["format_version"] == 1 and d["features"][0]["unit"] == "m/s"
    linear_route_reward(net).save(tmp_path / "route.json")
    assert main(["drive", "--reward", str(tmp_path / "route.json"), "--scenario", "tiny", "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 'route.json'}: kind is 'route', expected a 'driving' reward" in err  # the file, not its stem
    # a driving reward has no network: sumo-weights says it needs a route reward, not that provenance.net is empty
    assert main(["export", "--reward", str(tmp_path / "v1.json"), "--format", "sumo-weights",
                 "--out", str(tmp_path / "w.xml")]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 'v1.json'}: kind is 'driving'" in err and "'route' reward" in err
    assert "provenance.net" not in err and not (tmp_path / "w.xml").exists()


def test_sumo_loads_the_weight_file(net, tmp_path):
    import sumo

    write_sumo_weights(linear_route_reward(net), TINY_NET, tmp_path / "w.xml")
    all_pair_trips(net, tmp_path / "trips.xml")
    env = dict(os.environ, PROJ_LIB=os.path.join(sumo.SUMO_HOME, "data", "proj"))
    res = subprocess.run([os.path.join(sumo.SUMO_HOME, "bin", "sumo"), "-n", str(TINY_NET), "-r", str(tmp_path / "trips.xml"),
                          "--weight-files", str(tmp_path / "w.xml"), "--end", "2", "--no-step-log",
                          "--vehroute-output", str(tmp_path / "vr.xml"), "--vehroute-output.write-unfinished"],
                         env=env, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0 and "Error" not in res.stderr, res.stderr
    assert len(list(ET.parse(tmp_path / "vr.xml").getroot().iter("vehicle"))) > 0


def test_drive_plans_a_deep_reward_like_the_equal_linear_one(tmp_path):
    """A network that computes exactly w . phi drives exactly like the linear reward w (same world model)."""
    from drive_irl.evaluate.metrics import closed_loop
    from drive_irl.irl.deep import RewardNet

    w = np.array([3.0, 0.2, 0.3, -6.0, -0.2, -0.2])
    net = RewardNet(6, ())
    with torch.no_grad():
        net.body[0].weight.copy_(torch.as_tensor(w[None, :]))
        net.body[0].bias.zero_()
    deep = Reward("driving", feature_specs(DEFAULT_FEATURES), np.zeros(6), mdp={"discount": 0.9},
                  network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [],
                           "inputs": list(DEFAULT_FEATURES)})
    save_deep_reward(deep, net, tmp_path / "deep.json")  # as weights beside the JSON
    lin = Reward("driving", feature_specs(DEFAULT_FEATURES), w, mdp={"discount": 0.9})
    # both world models refined with the reward's own episodes (the network's own policy drives them)
    a = closed_loop(load_reward(tmp_path / "deep.json"), "tiny", episodes=2, seed=5, explore_episodes=3,
                    refine_episodes=2)
    b = closed_loop(lin, "tiny", episodes=2, seed=5, explore_episodes=3, refine_episodes=2)
    assert a.settings["learned_model"] == b.settings["learned_model"] == "refined"
    assert a.settings["world_model"] == b.settings["world_model"]
    assert a.table[["speed", "lane", "action"]].equals(b.table[["speed", "lane", "action"]])
    assert a.metrics == pytest.approx(b.metrics, rel=1e-9, nan_ok=True)
    a = closed_loop(load_reward(tmp_path / "deep.json"), "tiny", episodes=2, seed=5, learned_model="explore")
    b = closed_loop(lin, "tiny", episodes=2, seed=5, learned_model="explore")
    assert a.table[["speed", "lane", "action"]].equals(b.table[["speed", "lane", "action"]])
