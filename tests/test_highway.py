"""highway-env source: recorded rows, scenarios and styles, experts, and the CLI loop on a tiny scenario."""

import json

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.reward import load_reward
from drive_irl.schema import ACTIONS, get_meta, read_table, write_table
from drive_irl.sources.highway import (
    ExpertPolicy,
    ScenarioError,
    collect,
    load_scenario,
    load_style,
    world_model,
)


@pytest.fixture(autouse=True)
def cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


@pytest.fixture(scope="module")
def tiny():
    return load_scenario("tiny")


def test_collect_records_every_ego_step(tiny):
    df = collect(tiny, lambda row, rng: ACTIONS.index("IDLE"), episodes=2, seed=3, style="idle")
    assert set(df["episode"]) == {0, 1}
    for _, ep in df.groupby("episode"):
        assert ep["action"].iloc[:-1].eq("IDLE").all() and ep["action"].isna().iloc[-1]
        assert np.all(np.diff(ep["t"]) == 1.0)
        assert len(ep) <= 9  # 8 s at 1 decision per second, plus the final state
    assert df["lanes"].eq(2).all() and df["lane"].between(0, 1).all()
    has_leader = df["gap"].notna()
    assert (df.loc[has_leader, "gap"] >= 0).all() and df.loc[has_leader, "leader_speed"].notna().all()
    assert get_meta(df)["scenario"]["name"] == "tiny"
    # side-lane gaps: none to the right of the rightmost lane or to the left of the leftmost (2 lanes)
    assert df.loc[df["lane"] == 0, ["right_lead_gap", "right_follow_gap"]].isna().all().all()
    assert df.loc[df["lane"] == 1, ["left_lead_gap", "left_follow_gap"]].isna().all().all()
    side = df[["left_lead_gap", "left_follow_gap", "right_lead_gap", "right_follow_gap"]]
    assert side.notna().any().any() and (side.fillna(0) >= 0).all().all()


def test_same_seed_same_table(tiny):
    model, _ = world_model(tiny, episodes=2)
    pol = ExpertPolicy(model, load_style("speedy").weights)
    a = collect(tiny, pol, episodes=2, seed=5, style="speedy")
    b = collect(tiny, pol, episodes=2, seed=5, style="speedy")
    pd.testing.assert_frame_equal(a, b)
    c = collect(tiny, pol, episodes=2, seed=5, style="speedy", action_seed=1)
    assert not a[["speed", "lane"]].equals(c[["speed", "lane"]]) or not a["action"].equals(c["action"])


def test_expert_prefers_what_its_reward_says(tiny):
    model, _ = world_model(tiny, episodes=2)
    fast = ExpertPolicy(model, {"speed": 5.0, "collision": -5.0}, greedy=True)
    slow = ExpertPolicy(model, {"speed": -5.0, "collision": -5.0}, greedy=True)
    row = {"speed": 25.0, "lane": 0, "gap": float("nan"), "leader_speed": float("nan"), "crashed": False, "lanes": 2,
           "left_lead_gap": float("nan"), "left_follow_gap": float("nan"),
           "right_lead_gap": float("nan"), "right_follow_gap": float("nan")}
    assert ACTIONS[int(np.argmax(fast.action_probabilities(row)))] == "FASTER"
    assert ACTIONS[int(np.argmax(slow.action_probabilities(row)))] == "SLOWER"


def test_unknown_scenario_style_and_config_key(tmp_path):
    with pytest.raises(ScenarioError, match="unknown scenario 'nope'"):
        load_scenario("nope")
    with pytest.raises(ScenarioError, match="unknown style 'nope'"):
        load_style("nope")
    bad = tmp_path / "bad.toml"
    bad.write_text('env_id = "highway-fast-v0"\n[config]\nlanes_cont = 3\n')
    with pytest.raises(ScenarioError, match=r"unknown config key\(s\) \['lanes_cont'\]"):
        load_scenario(bad)
    w = tmp_path / "w.json"
    w.write_text(json.dumps({"weights": {"speed": 1.0, "happiness": 2.0}}))
    with pytest.raises(ScenarioError, match="happiness"):
        load_style(w)


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    """``collect highway`` on tiny: two styles and exploration rows (shared by the fit tests below)."""
    out = tmp_path_factory.mktemp("collect") / "demos.parquet"
    rc = main(["collect", "highway", "--scenario", "tiny", "--style", "speedy,cautious", "--episodes", "3",
               "--seed", "1", "--explore-episodes", "3", "--out", str(out)])
    assert rc == 0
    return out


def test_cli_collect_then_fit(collected, tmp_path, capsys):
    out = collected
    df = read_table(out)
    assert set(df["style"]) == {"speedy", "cautious", "explore"}
    assert get_meta(df)["true_weights"]["speedy"]["speed"] == load_style("speedy").weights["speed"]
    rc = main(["fit", "--demos", str(out), "--group-by", "style", "--method", "maxent", "--out", str(tmp_path / "fit")])
    assert rc == 0
    summary = json.loads((tmp_path / "fit" / "summary.json").read_text())
    assert set(summary["groups"]) == {"speedy", "cautious"}
    r = json.loads((tmp_path / "fit" / "speedy.json").read_text())
    assert r["format"] == "drive_irl.reward" and set(r["weights"]) >= {"speed", "collision"}
    assert r["mdp"]["dynamics_from"] == "exploration rows"


def test_cli_fit_deep_on_a_collected_table(collected, tmp_path, capsys):
    """Deep MaxEnt on the same table: one JSON + network file per group, scoring rows through the network."""
    out = collected
    df = read_table(out)
    rc = main(["fit", "--demos", str(out), "--method", "deep", "--hidden", "4", "--iterations", "5",
               "--out", str(tmp_path / "deep")])
    assert rc == 0
    summary = json.loads((tmp_path / "deep" / "summary.json").read_text())
    g = summary["groups"]["speedy"]
    assert g["weights"] is None and g["cosine"] is None and np.isfinite(g["loglik"]) and g["network"]["hidden"] == [4]
    assert "resolved_path" not in g["network"] and str(tmp_path) not in json.dumps(summary["groups"])
    deep = load_reward(tmp_path / "deep" / "speedy.json")
    assert deep.is_deep and (tmp_path / "deep" / "speedy.pt").exists()
    # the same fit, elsewhere: byte-identical network file (no temporary name inside the archive)
    assert main(["fit", "--demos", str(out), "--method", "deep", "--hidden", "4", "--iterations", "5",
                 "--out", str(tmp_path / "deep_again")]) == 0
    assert (tmp_path / "deep_again" / "speedy.pt").read_bytes() == (tmp_path / "deep" / "speedy.pt").read_bytes()
    # one overwrite policy: the folder now has outputs; a second fit is refused unless --force
    assert main(["fit", "--demos", str(out), "--method", "deep", "--hidden", "4", "--iterations", "5",
                 "--out", str(tmp_path / "deep")]) == 2
    assert "--force" in capsys.readouterr().err
    from drive_irl.export import load_network_module
    from drive_irl.features.driving import step_features

    phi = step_features(df, deep.network["inputs"]).to_numpy(dtype=float)
    np.testing.assert_allclose(deep.score_table(df).to_numpy(), load_network_module(deep).values(phi))
    assert np.ptp(deep.score_table(df).to_numpy()) > 0  # a fitted network, not a constant
    assert main(["fit", "--demos", str(out), "--method", "deep", "--hidden", "4,x", "--out", str(tmp_path / "d2")]) == 2
    assert "--hidden: expected comma-separated layer widths" in capsys.readouterr().err


def test_cli_fit_bayesian_on_a_collected_table(collected, tmp_path, capsys):
    """Bayesian IRL with an HMC integration time: the reward JSON records it, and each chain took ceil(T / step).

    One style (and the exploration rows) is enough for what is checked, and halves the sampling."""
    df = read_table(collected)
    out = tmp_path / "cautious.parquet"
    write_table(df[df["style"] != "speedy"], out)
    rc = main(["fit", "--demos", str(out), "--group-by", "style", "--method", "bayesian", "--samples", "20",
               "--trajectory-length", "0.5", "--target-accept", "0.9", "--out", str(tmp_path / "bayes")])
    assert rc == 0
    printed = capsys.readouterr().out
    assert "2 chains in " in printed and "effective samples per second" in printed  # wall time, worst ESS/s
    b = load_reward(tmp_path / "bayes" / "cautious.json")
    assert b.provenance["settings"]["trajectory_length"] == 0.5 and b.provenance["settings"]["target_accept"] == 0.9
    for info in b.posterior["chain_info"]:
        assert info["n_leapfrog"] == int(np.ceil(0.5 / info["step_size"]))
    # the posterior as ArviZ NetCDF beside the reward, draws per chain with the feature names
    az = pytest.importorskip("arviz")
    idata = az.from_netcdf(tmp_path / "bayes" / "cautious.nc")
    assert list(idata.posterior["feature"].values) == b.feature_names and idata.posterior.sizes["draw"] == 20
    assert json.loads((tmp_path / "bayes" / "summary.json").read_text())["groups"]["cautious"]["posterior_netcdf"] == "cautious.nc"
    assert main(["fit", "--demos", str(out), "--method", "bayesian", "--target-accept", "1.5",
                 "--out", str(tmp_path / "b2")]) == 2
    assert "--target-accept: expected a finite number > 0.0 and < 1.0" in capsys.readouterr().err


def test_cli_bad_input_is_one_clear_line(tmp_path, capsys):
    assert main(["fit", "--demos", str(tmp_path / "missing.parquet"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "missing.parquet: no such file" in err[0]
    garbled = tmp_path / "g.csv"
    garbled.write_text("episode,vehicle\n1,2\n")
    assert main(["fit", "--demos", str(garbled), "--out", str(tmp_path / "o")]) == 2
    assert "g.csv: missing column" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
    assert main(["collect", "highway", "--scenario", "nope", "--style", "speedy", "--episodes", "1",
                 "--out", str(tmp_path / "x.parquet")]) == 2
    assert "unknown scenario 'nope'" in capsys.readouterr().err
    assert not (tmp_path / "x.parquet").exists()


def test_chunked_collection_on_dask_equals_one_loop(tiny):
    """Episodes are seeded on their own: chunks on dask workers give exactly the table of one collect loop."""
    pytest.importorskip("dask.distributed")
    from drive_irl.parallel import close_client, dask_client, run_calls
    from drive_irl.sources.highway import collect_chunked

    model, _ = world_model(tiny, episodes=2)
    pol = ExpertPolicy(model, load_style("cautious").weights)
    one = collect(tiny, pol, episodes=5, seed=11, style="cautious", first_episode=100)
    client = dask_client(workers=2, processes=False)
    try:
        many = collect_chunked(tiny, pol, episodes=5, seed=11, style="cautious", first_episode=100, client=client,
                               chunk=2)
        squares = run_calls(lambda x: x * x, [{"x": i} for i in range(5)], client)
    finally:
        close_client(client)
    pd.testing.assert_frame_equal(many, one)
    assert get_meta(many) == get_meta(one)
    assert squares == [0, 1, 4, 9, 16]
