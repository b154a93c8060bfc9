"""Transfer evaluation: returns, intervals, the IDM ego, failed episodes, BC, bad input, and a tiny end-to-end run."""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.evaluate.bc import BC_INPUTS, bc_inputs, fit_bc
from drive_irl.evaluate.stats import wilson_interval
from drive_irl.evaluate.transfer import (
    TransferError,
    check_reward_features,
    drive,
    episode_metrics,
    episode_returns,
    evaluate_transfer,
    install_idm_ego,
)
from drive_irl.features.driving import DEFAULT_FEATURES, feature_specs
from drive_irl.reward import Reward
from drive_irl.schema import ACTIONS
from drive_irl.sources.highway import ScenarioError, load_scenario, load_style, make_env, observe


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DRIVE_IRL_CACHE", str(tmp_path / "cache"))


def _reward(names, w=None, kind="driving"):
    return Reward(kind, feature_specs(names) if kind == "driving" else [], np.asarray(w if w is not None else np.ones(len(names))))


def _table(rows):
    df = pd.DataFrame(rows)
    for c, v in {"vehicle": "ego", "x": 0.0, "y": 0.0, "lanes": 2, "lane": 0, "gap": np.nan, "leader_speed": np.nan,
                 "heading": 0.0, "edge": None, "style": "s"}.items():
        if c not in df:
            df[c] = v
    return df


# ------------------------------------------------------------------------------------------------ bad input


def test_reward_with_missing_or_extra_features_is_refused_naming_them():
    names = list(DEFAULT_FEATURES)
    with pytest.raises(TransferError, match=r"missing feature\(s\) \['accel'\]"):
        check_reward_features(_reward(names[:-1]), DEFAULT_FEATURES, name="r")
    with pytest.raises(TransferError, match=r"feature\(s\) \['gap'\] not in the scenario"):
        check_reward_features(_reward(names + ["gap"]), DEFAULT_FEATURES, name="r")
    check_reward_features(_reward(names), DEFAULT_FEATURES)  # exact match passes
    with pytest.raises(TransferError, match="kind is 'route'"):
        check_reward_features(Reward("route", feature_specs(names), np.ones(len(names))), DEFAULT_FEATURES)


def test_evaluate_transfer_refuses_before_simulating(tmp_path):
    r = _reward(list(DEFAULT_FEATURES)[:-2])
    with pytest.raises(TransferError, match=r"reward 'speedy'.*missing feature\(s\) \['lane_change', 'accel'\]"):
        evaluate_transfer({"speedy": r}, "tiny", episodes=1)
    with pytest.raises(ScenarioError, match="unknown scenario 'no-such-road'"):
        evaluate_transfer({"speedy": _reward(list(DEFAULT_FEATURES))}, "no-such-road", episodes=1)
    bad = tmp_path / "bad.toml"
    bad.write_text('env_id = "highway-fast-v0"\n[config]\nlanes_cnt = 3\n')
    with pytest.raises(ScenarioError, match=r"unknown config key\(s\) \['lanes_cnt'\]"):
        evaluate_transfer({"speedy": _reward(list(DEFAULT_FEATURES))}, bad, episodes=1)
    with pytest.raises(TransferError, match="no true reward for style 'mystery'"):
        evaluate_transfer({"mystery": _reward(list(DEFAULT_FEATURES))}, "tiny", episodes=1)


def test_cli_refuses_mismatched_reward(tmp_path, capsys):
    p = tmp_path / "speedy.json"
    _reward(["speed", "collision"]).save(p)
    rc = main(["evaluate", "transfer", "--reward", str(p), "--scenario", "tiny", "--out", str(tmp_path / "o")])
    assert rc == 2
    err = capsys.readouterr().err
    assert "missing feature(s) ['right_lane', 'headway', 'lane_change', 'accel']" in err
    assert not (tmp_path / "o").exists()


def test_new_scenarios_load_and_build():
    for name, env_id in [("dense", "highway-fast-v0"), ("more-lanes", "highway-fast-v0"),
                         ("aggressive", "highway-fast-v0"), ("merge", "merge-v0")]:
        sc = load_scenario(name)
        assert sc.env_id == env_id
        env = make_env(sc)
        env.reset(seed=0)
        row = observe(env)
        assert row["lanes"] >= 2 and row["speed"] > 0
        if name == "aggressive":
            assert type(env.unwrapped.road.vehicles[1]).__name__ == "AggressiveVehicle"
        env.close()
    assert load_scenario("more-lanes").disc.lanes == 5


# ------------------------------------------------------------------------------------------------ numbers


def test_episode_returns_known_answer_with_absorbing_crash_and_failure():
    g = 0.5
    w = {"speed": 2.0, "collision": -4.0}
    # episode 0: two driving rows (speed 20 and 40 m/s: features 0.5 and 1), then a crash
    # episode 1: one row at 40 m/s, then the simulator failed
    tab = _table([
        {"episode": 0, "t": 0.0, "speed": 20.0, "crashed": False, "action": "IDLE", "accel": 0.0},
        {"episode": 0, "t": 1.0, "speed": 40.0, "crashed": False, "action": "IDLE", "accel": 0.0},
        {"episode": 0, "t": 2.0, "speed": 0.0, "crashed": True, "action": None, "accel": 0.0},
        {"episode": 1, "t": 0.0, "speed": 40.0, "crashed": False, "action": "IDLE", "accel": 0.0},
    ])
    G = episode_returns(tab, w, discount=g, failed=[1, 7])
    tail = -4.0 / (1 - g)
    assert G[0] == pytest.approx(2.0 * 0.5 + g * 2.0 * 1.0 + g ** 2 * tail)
    assert G[1] == pytest.approx(2.0 + g * tail)
    assert G[7] == pytest.approx(tail)  # failed before recording anything: still counted
    m = episode_metrics(tab, [{"episode": 0, "seed": 5, "status": "ok", "rows": 3},
                              {"episode": 1, "seed": 6, "status": "failed", "rows": 1}], dt=1.0)
    assert m.loc[0, "crashed"] and m.loc[1, "crashed"]  # a failure counts as a collision
    assert m.loc[0, "mean_speed"] == pytest.approx(20.0)


def test_wilson_interval():
    p, lo, hi = wilson_interval(0, 10)
    assert p == 0 and lo == 0 and hi == pytest.approx(0.2775, abs=1e-3)
    p, lo, hi = wilson_interval(5, 10)
    assert (lo, hi) == pytest.approx((0.2366, 0.7634), abs=1e-3)


def test_lane_change_rate_counts_changes_on_the_same_road():
    tab = _table([{"episode": 0, "t": float(t), "speed": 20.0, "crashed": False, "action": "IDLE", "accel": 0.0,
                   "lane": lane, "lanes": lanes} for t, (lane, lanes) in enumerate([(0, 2), (1, 2), (1, 2), (1, 3), (0, 3)])])
    m = episode_metrics(tab, [{"episode": 0, "seed": 0, "status": "ok", "rows": 5}], dt=1.0)
    # 0->1 on two lanes and 1->0 on three lanes count; 1 (2 lanes) -> 1 (3 lanes) is a new road, not a change
    assert m.loc[0, "lane_change_rate"] == pytest.approx(2 / (4 / 60))


# ------------------------------------------------------------------------------------------------ drivers


def test_idm_ego_drives_itself_and_ignores_actions():
    sc = load_scenario("tiny")
    env = make_env(sc)
    traj = []
    for action in (ACTIONS.index("FASTER"), ACTIONS.index("LANE_LEFT")):
        env.reset(seed=3)
        ego = install_idm_ego(env)
        assert type(ego).__name__ == "IDMVehicle" and env.unwrapped.vehicle is ego and ego in env.unwrapped.road.vehicles
        xs = []
        for _ in range(4):
            env.step(action)
            xs.append((round(float(ego.position[0]), 6), round(float(ego.position[1]), 6)))
        traj.append(xs)
    env.close()
    assert traj[0] == traj[1]  # the meta-action is ignored
    assert traj[0][-1][0] > traj[0][0][0]  # and it moves forward


def test_failed_episode_is_recorded_with_its_seed_and_kept():
    sc = load_scenario("tiny")
    calls = {"n": 0}

    def flaky(row, rng):
        calls["n"] += 1
        if row["episode"] == 1 and row["t"] >= 2.0:
            raise RuntimeError("simulated simulator failure")
        return ACTIONS.index("IDLE")

    tab, rec = drive(sc, flaky, seeds=[40, 41, 42], style="s", driver="test")
    assert [r["status"] for r in rec] == ["ok", "failed", "ok"]
    assert rec[1]["seed"] == 41 and "simulated simulator failure" in rec[1]["error"]
    assert rec[1]["rows"] == 2 and (tab["episode"] == 1).sum() == 2  # rows before the failure are kept
    assert rec[2]["rows"] > 2  # the next episode ran on a fresh environment
    m = episode_metrics(tab, rec, dt=1.0)
    assert len(m) == 3 and bool(m.loc[1, "crashed"])


def test_bc_learns_a_deterministic_rule():
    rng = np.random.default_rng(0)
    n = 400
    speed = rng.uniform(15, 35, n)
    action = np.where(speed < 25, "FASTER", "SLOWER")
    df = _table([{"episode": i, "t": 0.0, "speed": s, "crashed": False, "action": a, "accel": 0.0, "lane": 0,
                  "gap": 50.0, "leader_speed": 25.0} for i, (s, a) in enumerate(zip(speed, action))])
    bc = fit_bc(df, l2=1e-4)
    assert bc_inputs(df).shape == (n, len(BC_INPUTS))
    assert bc.info["train_accuracy"] > 0.97
    p = bc.action_probabilities({"speed": 16.0, "lane": 0, "lanes": 2, "gap": 50.0, "leader_speed": 25.0})
    assert p.sum() == pytest.approx(1.0) and int(np.argmax(p)) == ACTIONS.index("FASTER")
    with pytest.raises(Exception, match="no row with an action"):
        fit_bc(df.assign(action=None))


# ------------------------------------------------------------------------------------------------ end to end


def test_true_reward_as_learned_reward_gives_zero_evd(tmp_path):
    """With the learned reward equal to the true one the two planners coincide: EVD and distances are exactly 0."""
    st = load_style("keep-right")
    sc = load_scenario("tiny")
    from drive_irl.sources.highway import explore

    demos = explore(sc, episodes=2, seed=5).assign(style="keep-right")
    res = evaluate_transfer({"keep-right": st.to_reward()}, "tiny", episodes=2, out=tmp_path / "tr",
                            train_demos=demos, explore_episodes=3, refine_episodes=2, bootstrap=50, progress=False)
    s = res["summary"]["keep-right"]
    assert set(s) == {"expert", "learned", "bc", "default"}
    assert s["learned"]["evd"]["mean"] == 0.0
    assert s["learned"]["headway_w1"]["mean"] == 0.0 and s["learned"]["lane_occupancy_tv"]["mean"] == 0.0
    assert s["expert"]["collision_rate"] == s["learned"]["collision_rate"]
    for d in ("bc", "default"):
        assert math.isfinite(s[d]["evd"]["mean"]) and s[d]["episodes"] == 2
        assert s[d]["evd"]["lo"] <= s[d]["evd"]["mean"] <= s[d]["evd"]["hi"]
    assert res["targets"]["keep-right"]["collision_within_10pts"]
    out = tmp_path / "tr"
    for f in ("report.md", "transfer.json", "metrics.png", "headway_hist.png", "speed_hist.png", "episodes.csv",
              "trajectories.parquet"):
        assert (out / f).exists(), f
    back = json.loads((out / "transfer.json").read_text())
    assert back["summary"]["keep-right"]["learned"]["evd"]["mean"] == 0.0
    assert len(back["episodes"]) == 4 * 2
    assert "| keep-right | learned | 0.00 [0.00, 0.00]" in (out / "report.md").read_text()


def test_learned_minus_bc_is_paired_by_seed():
    from drive_irl.evaluate.transfer import learned_minus_bc, transfer_targets

    # BC earns 1 less than the learned reward on every seed, whatever the seed's own level: a paired difference
    # of exactly -1 (the learned reward is better), although the unpaired spreads overlap widely
    levels = [0.0, 50.0, -30.0, 10.0, 80.0]
    rows = [{"style": "s", "driver": d, "episode": e + (10 if d == "bc" else 0), "seed": 900 + e, "return": lv - (1.0 if d == "bc" else 0.0)}
            for e, lv in enumerate(levels) for d in ("learned", "bc")]
    diff = learned_minus_bc(rows, "s")
    assert diff["mean"] == pytest.approx(-1.0) and diff["hi"] == pytest.approx(-1.0) and diff["n"] == 5
    assert learned_minus_bc(rows, "other") is None
    summary = {"s": {d: {"evd": {"mean": m}, "collision_rate": {"mean": 0.0}}
                     for d, m in (("expert", 0.0), ("learned", 0.0), ("bc", 1.0))}}
    t = transfer_targets(summary, rows)["s"]
    assert t["learned_vs_bc"] == "better" and t["learned_beats_bc_on_evd"]
    from drive_irl.evaluate.transfer import scenario_learned_minus_bc

    two = rows + [{**r, "style": "t", "return": r["return"] + (3.0 if r["driver"] == "bc" else 0.0)} for r in rows]
    assert scenario_learned_minus_bc(two)["mean"] == pytest.approx((-1.0 + 2.0) / 2)  # style t: BC better by 2
    flipped = [{**r, "return": -r["return"]} for r in rows]  # now BC is better on every seed
    assert transfer_targets(summary, flipped)["s"]["learned_vs_bc"] == "worse"


def test_deep_reward_transfers_like_the_equal_linear_one(tmp_path):
    """A network computing exactly w . phi (its inputs in another order than the scenario's features) is planned
    like the linear reward w, its world model refined with its own episodes: the same episodes, the same metrics."""
    import torch

    from drive_irl.evaluate.transfer import NetworkDriver
    from drive_irl.export import save_deep_reward
    from drive_irl.irl.deep import RewardNet
    from drive_irl.reward import load_reward

    w = dict(zip(DEFAULT_FEATURES, [3.0, 0.2, 0.3, -6.0, -0.2, -0.2]))
    inputs = list(reversed(DEFAULT_FEATURES))
    net = RewardNet(len(inputs), ())
    with torch.no_grad():
        net.body[0].weight.copy_(torch.as_tensor([[w[f] for f in inputs]], dtype=torch.float64))
        net.body[0].bias.zero_()
    deep = Reward("tabular", feature_specs(DEFAULT_FEATURES), np.zeros(6), mdp={"discount": 0.9},
                  provenance={"group": {"style": "speedy"}},
                  network={"format": "torch.state_dict", "architecture": "mlp-relu", "hidden": [], "inputs": inputs})
    save_deep_reward(deep, net, tmp_path / "deep.json", fmt="state_dict")
    lin = _reward(list(DEFAULT_FEATURES), np.array([w[f] for f in DEFAULT_FEATURES]))
    kw = {"episodes": 2, "explore_episodes": 3, "refine_episodes": 2, "bootstrap": 20, "progress": False,
              "drivers": ("expert", "learned")}
    a = evaluate_transfer({"speedy": load_reward(tmp_path / "deep.json")}, "tiny", **kw)
    b = evaluate_transfer({"speedy": lin}, "tiny", **kw)
    assert a["settings"]["learned_model"] == "refined" and a["learned_weights"]["speedy"] is None
    assert a["settings"]["world_models"]["learned"] == b["settings"]["world_models"]["learned"]
    for m in ("evd", "collision_rate", "mean_speed"):
        assert a["summary"]["speedy"]["learned"][m] == b["summary"]["speedy"]["learned"][m], m
    with pytest.raises(TransferError, match="names no network file"):
        NetworkDriver(Reward("tabular", feature_specs(DEFAULT_FEATURES), np.zeros(6),
                             network={"hidden": [], "inputs": inputs}))
    bad = Reward("tabular", feature_specs(DEFAULT_FEATURES), np.zeros(6),
                 network={"format": "torch.state_dict", "hidden": [], "inputs": ["speed", "mood"], "path": "x.pt"})
    with pytest.raises(TransferError, match=r"network.inputs' has \['mood'\]"):
        evaluate_transfer({"speedy": bad}, "tiny", episodes=1)
