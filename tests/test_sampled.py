"""Sampled-trajectory MaxEnt IRL: candidates, the fit, the acceptance on a passive SUMO recording, held-out metrics."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.errors import DriveIRLError
from drive_irl.features.candidates import (
    HEADWAY_CLIP_GRID,
    CandidateConfig,
    CandidateSet,
    _quartic,
    _quintic,
    candidate_sets,
)
from drive_irl.irl.sampled import candidate_loglik, choose_headway_clip, choose_l2, fit_sampled
from drive_irl.schema import coerce, complete, read_table

DATA = Path(__file__).resolve().parent / "data"


def test_polynomials_meet_their_end_conditions():
    t = np.linspace(0, 4.0, 17)
    s, v, a, j = _quartic(np.array([5.0]), np.array([20.0]), np.array([1.0]), np.array([24.0]), 4.0, t)
    assert (s[0, 0], v[0, 0], a[0, 0]) == pytest.approx((5.0, 20.0, 1.0))
    assert (v[0, -1], a[0, -1]) == pytest.approx((24.0, 0.0), abs=1e-9)
    d, jd = _quintic(np.array([0.2]), np.array([0.1]), np.array([3.5]), 4.0, t)
    assert d[0, 0] == pytest.approx(0.2) and d[0, -1] == pytest.approx(3.5)
    assert np.gradient(d[0], t)[-1] == pytest.approx(0.0, abs=0.05)


def scene() -> pd.DataFrame:
    """Ego in lane 0 at 20 m/s, 30 m behind a slow leader (10 m/s) in lane 0; lane 1 empty."""
    rows = []
    for k in range(6):
        rows.append({"vehicle": "ego", "t": float(k), "x": 20.0 * k, "y": 0.0, "speed": 20.0, "lane": 0})
        rows.append({"vehicle": "slow", "t": float(k), "x": 30.0 + 10.0 * k, "y": 0.0, "speed": 10.0, "lane": 0})
        rows.append({"vehicle": "far", "t": float(k), "x": -200.0 + 20 * k, "y": 3.5, "speed": 20.0, "lane": 1})
    return coerce(complete(pd.DataFrame(rows)))


def test_candidates_see_the_recorded_traffic():
    cs = candidate_sets(scene(), config=CandidateConfig(horizon=3.0))
    ego = (cs.rows["vehicle"] == "ego").to_numpy() & (cs.rows["t"] == 0).to_numpy()
    c = cs.subset(ego)
    assert len(c) == 1
    names = list(c.config.features)
    F = c.features[0]
    lat = c.lateral[0]
    keep_fast = (lat == 0) & (c.target_dv[0] == 0) & c.valid[0]
    keep_fast[0] = False
    change = (lat == 1) & (c.target_dv[0] == 0)
    # the ego, recorded at 20 m/s, runs into the leader within 3 s (30 m at 10 m/s closing): collision
    assert F[0, names.index("collision")] == 1.0
    assert F[keep_fast][0, names.index("collision")] == 1.0
    assert F[change][0, names.index("collision")] == 0.0
    assert F[change][0, names.index("lane_change")] == 1.0
    assert F[keep_fast][0, names.index("ttc")] > F[change][0, names.index("ttc")]
    # no lane to the right of lane 0: those candidates are padding
    assert not c.valid[0][lat == -1].any()
    # the recorded end position is the recording's
    assert c.recorded_end[0, 0] - c.start[0, 0] == pytest.approx(60.0)
    assert c.leader[0, 1, 0] == pytest.approx(10.0)


def test_fit_recovers_choice_weights():
    # choices drawn from a known linear-logit model over random candidate features
    rng = np.random.default_rng(0)
    D, C, K = 3000, 12, 3
    theta = np.array([2.0, -1.0, 0.5])
    F = rng.normal(size=(D, C, K))
    z = F @ theta
    p = np.exp(z - z.max(axis=1, keepdims=True))
    p /= p.sum(axis=1, keepdims=True)
    pick = np.array([rng.choice(C, p=pi) for pi in p])
    # the chosen candidate goes first
    F[np.arange(D), [0] * D], F[np.arange(D), pick] = F[np.arange(D), pick].copy(), F[np.arange(D), [0] * D].copy()
    cs = CandidateSet(F, np.ones((D, C), bool), np.zeros((D, C, 2)), np.zeros((D, 2)), np.zeros((D, C), int),
                      np.zeros((D, C)), pd.DataFrame({"row": np.arange(D)}),
                      config=CandidateConfig(features=("speed", "accel", "jerk")))
    res = fit_sampled(cs, l2=0.0)
    assert res.weights == pytest.approx(theta, abs=0.15)
    # at the optimum the expected features match the recorded ones (MaxEnt's moment matching)
    assert res.expected == pytest.approx(res.empirical, abs=1e-3)
    assert candidate_loglik(cs, res.weights).mean() > candidate_loglik(cs, np.zeros(K)).mean()


def test_sampled_orders_sumo_styles_as_their_vtypes():
    """Acceptance on a passive SUMO recording (no exploration): the vehicles of the shipped motorway that enter in
    300-420 s (95 vehicles; ``tests/data/make_motorway_slice.py``). The weights order the styles as the vTypes'
    parameters do: speed speedy > keep-right > cautious (speedFactor 1.25 / 1.0 / 0.85), headway cautious >
    keep-right > speedy (tau 2.2 / 1.2 / 0.6), right_lane keep-right highest (lcKeepRight 30)."""
    from drive_irl.features.candidates import CandidateConfig
    from drive_irl.fitting import fit_table

    df = read_table(DATA / "motorway_slice_sumo.parquet")
    fits, model = fit_table(df, method="sampled", group_by="style", candidates=CandidateConfig(decision_every=2.0))
    assert model is None
    w = {k: f.reward.weight_dict() for k, f in fits.items()}
    assert w["speedy"]["speed"] > w["keep-right"]["speed"] > w["cautious"]["speed"]
    assert w["cautious"]["headway"] > w["keep-right"]["headway"] > w["speedy"]["headway"]
    assert w["keep-right"]["right_lane"] > max(w["speedy"]["right_lane"], w["cautious"]["right_lane"])
    assert fits["speedy"].reward.mdp["dynamics_from"].startswith("none")


@pytest.fixture
def short_recording(tmp_path) -> Path:
    """The first 80 s of the tiny motorway recording (all 21 vehicles have entered by then)."""
    df = read_table(DATA / "tiny_motorway_sumo.parquet")
    path = tmp_path / "short.parquet"
    df[df["t"] < 80].to_parquet(path)
    return path


def test_mdp_fit_on_passive_data_says_so(tmp_path, short_recording):
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(short_recording), "--group-by", "none", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["warnings"] and "passive recording" in s["warnings"][0]
    g = s["groups"]["all"]
    assert g["dynamics_from"].startswith("every vehicle of the recording (21 vehicles, all groups")


@pytest.mark.parametrize("method", ["sampled", "maxent"])
def test_holdout_writes_test_metrics(tmp_path, method, short_recording):
    out = tmp_path / method
    assert main(["fit", "--demos", str(short_recording), "--method", method, "--group-by", "none", "--holdout",
                 "0.3", "--seed", "1", "--decision-every", "2", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    t = s["groups"]["all"]["test"]
    ll = t["loglik_per_decision"]
    assert set(ll) == {"learned", "bc", "marginal"}
    assert all(v < 0 for v in ll.values())
    assert t["vehicles"] == 6  # 30% of 21 vehicles
    if method == "sampled":
        assert set(t["fde_m"]) == {"learned", "constant_velocity", "idm", "horizon_s"}
        assert all(v >= 0 for v in t["fde_m"].values())
    assert s["test"] == {"holdout": 0.3, "seed": 1, "split": "by vehicle"}


def test_test_table_and_option_errors(tmp_path, capsys, short_recording):
    df = read_table(short_recording)
    veh = sorted(df["vehicle"].unique())
    train, test = tmp_path / "train.parquet", tmp_path / "test.parquet"
    df[~df["vehicle"].isin(veh[:5])].to_parquet(train)
    df[df["vehicle"].isin(veh[:5])].to_parquet(test)
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(train), "--test", str(test), "--method", "sampled", "--decision-every", "2",
                 "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert sum(g["test"].get("vehicles", 0) for g in s["groups"].values()) == 5
    assert main(["fit", "--demos", str(train), "--holdout", "1.5", "--out", str(tmp_path / "x")]) == 2
    assert "--holdout: expected a finite number > 0.0 and < 1.0" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def ramp_scene() -> pd.DataFrame:
    """A straight two-lane road along x (lanes at y = 0 and 3.2 m, 12 vehicles at 30 m/s, one every 40 m) and an
    on-ramp whose 4 vehicles drive at 17 degrees to it (more than 100 m away from the road), as on the shipped SUMO
    motorway."""
    rows = []
    for i in range(12):
        lane = i % 2
        for k in range(40):
            rows.append({"vehicle": f"m{i}", "t": float(k), "x": 40.0 * i + 30.0 * k, "y": 3.2 * lane,
                         "speed": 30.0, "lane": lane, "edge": "main"})
    ang = np.deg2rad(17.0)
    for i in range(4):
        for k in range(40):
            rows.append({"vehicle": f"r{i}", "t": float(k), "x": 25.0 * np.cos(ang) * k + 60.0 * i,
                         "y": -400.0 + 25.0 * np.sin(ang) * k, "speed": 25.0, "lane": 0, "edge": "ramp"})
    return coerce(complete(pd.DataFrame(rows)))


def test_road_frame_is_not_tilted_by_an_on_ramp():
    """Regression (issue 18: the sampled fit of the whole SUMO motorway was wrong while each half was right).
    The road frame's axis was the summed displacement, which the ramp's vehicles tilted; the lateral positions of
    the main road's vehicles then drifted through their lane over a long edge, differently for every subset of
    the vehicles, and so did the candidates' lanes, headways and jerk."""
    from drive_irl.features.candidates import lane_coordinates
    from drive_irl.schema import road_frame

    df = ramp_scene()
    main_rows = df["vehicle"].astype(str).str.startswith("m").to_numpy()
    _, d = road_frame(df)
    per_vehicle = pd.Series(d[main_rows]).groupby(df["vehicle"].astype(str).to_numpy()[main_rows]).agg(np.ptp)
    assert per_vehicle.max() < 1e-6  # a vehicle driving straight along the road keeps its lateral position
    _, dl, widths = lane_coordinates(df)
    assert widths[0] == pytest.approx(3.2)
    assert np.abs(dl[main_rows] - 3.2 * df["lane"].to_numpy(float)[main_rows]).max() < 1e-6
    # the main road's candidates do not depend on which ramp vehicles are in the table
    cfg = CandidateConfig(horizon=3.0, decision_every=5.0)
    whole = candidate_sets(df, config=cfg)
    fewer = candidate_sets(df[~df["vehicle"].isin(["r2", "r3"])].reset_index(drop=True), config=cfg)
    key = lambda c: list(zip(c.rows["vehicle"].astype(str), c.rows["t"]))
    kw, kf = key(whole), key(fewer)
    pick_w = [i for i, k in enumerate(kw) if k[0].startswith("m")]
    pick_f = [kf.index(kw[i]) for i in pick_w]
    # candidates that keep the lane (a lane change's midpoint lies exactly between two lane centres: a float tie)
    keep = whole.lateral[pick_w] == 0
    assert keep.sum() > 1000
    np.testing.assert_allclose(whole.features[pick_w][keep], fewer.features[pick_f][keep], atol=1e-9)


def test_headway_clip_auto_computes_each_clip_like_a_fixed_clip():
    """``headway_clip="auto"`` computes the headway feature under every clip of the grid in one pass; each column is
    the feature a fixed clip gives, and the headway column stays the 4 s one until a clip is chosen."""
    auto = candidate_sets(scene(), config=CandidateConfig(headway_clip="auto"))
    assert auto.headway_alt.shape == auto.features.shape[:2] + (len(HEADWAY_CLIP_GRID),)
    for clip in (2.0, 4.0):
        fixed = candidate_sets(scene(), config=CandidateConfig(headway_clip=clip))
        assert fixed.headway_alt is None
        assert auto.with_headway_clip(clip).features == pytest.approx(fixed.features)
        assert auto.with_headway_clip(clip).config.headway_clip == clip
    assert auto.features == pytest.approx(candidate_sets(scene(), config=CandidateConfig(headway_clip=4.0)).features)
    h = list(auto.config.features).index("headway")
    # the ego closes on a leader at 10 m/s from 30 m: a shorter clip saturates less, so the feature is lower
    ego = auto.subset(((auto.rows["vehicle"] == "ego") & (auto.rows["t"] == 0)).to_numpy())
    assert ego.with_headway_clip(1.0).features[0, 0, h] > ego.with_headway_clip(6.0).features[0, 0, h]
    with pytest.raises(DriveIRLError, match="headway clip 2.5 s was not computed"):
        auto.with_headway_clip(2.5)
    with pytest.raises(DriveIRLError, match="headway_clip > 0 s or 'auto'"):
        candidate_sets(scene(), config=CandidateConfig(headway_clip=0.0))


def test_choose_headway_clip_finds_the_clip_the_choices_were_made_with():
    # choices drawn from a logit on (speed, headway under the 2 s clip); the other clips' columns are noise
    rng = np.random.default_rng(1)
    D, C = 2000, 10
    alt = rng.uniform(size=(D, C, len(HEADWAY_CLIP_GRID)))
    speed = rng.uniform(size=(D, C))
    z = 1.0 * speed + 3.0 * alt[..., HEADWAY_CLIP_GRID.index(2.0)]
    p = np.exp(z - z.max(axis=1, keepdims=True))
    p /= p.sum(axis=1, keepdims=True)
    pick = np.array([rng.choice(C, p=pi) for pi in p])
    order = np.argsort(np.arange(C)[None, :] != pick[:, None], axis=1, kind="stable")  # the chosen one first
    speed, alt = np.take_along_axis(speed, order, 1), np.take_along_axis(alt, order[..., None], 1)
    F = np.stack([speed, alt[..., HEADWAY_CLIP_GRID.index(4.0)]], axis=-1)
    cs = CandidateSet(F, np.ones((D, C), bool), np.zeros((D, C, 2)), np.zeros((D, 2)), np.zeros((D, C), int),
                      np.zeros((D, C)), pd.DataFrame({"row": np.arange(D)}),
                      config=CandidateConfig(features=("speed", "headway"), headway_clip="auto"), headway_alt=alt)
    groups = np.where(np.arange(D) % 2, "a", "b")
    clip, scores = choose_headway_clip(cs, groups)
    assert clip == 2.0 and set(scores) == set(HEADWAY_CLIP_GRID)
    assert scores[2.0] > max(v for k, v in scores.items() if k != 2.0) + 0.05
    fixed = CandidateSet(F, cs.valid, cs.end, cs.recorded_end, cs.lateral, cs.target_dv, cs.rows,
                         config=CandidateConfig(features=("speed", "headway"), headway_clip=4.0))
    with pytest.raises(DriveIRLError, match="headway_clip='auto'"):
        choose_headway_clip(fixed, groups)


def test_fit_reports_the_chosen_headway_clip(tmp_path, capsys, short_recording):
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(short_recording), "--method", "sampled", "--group-by", "none",
                 "--decision-every", "2", "--out", str(out)]) == 0
    g = json.loads((out / "summary.json").read_text())["groups"]["all"]
    hc = g["headway_clip"]
    assert f"{hc['chosen_s']:g}" == max(hc["loglik_per_decision_by_clip"], key=hc["loglik_per_decision_by_clip"].get)
    reward = json.loads((out / "all.json").read_text())
    assert f"min(gap / speed, {hc['chosen_s']:g})" in json.dumps(reward) or hc["chosen_s"] == 4.0
    assert main(["fit", "--demos", str(short_recording), "--method", "sampled", "--headway-clip", "soon",
                 "--out", str(tmp_path / "x")]) == 2
    assert "--headway-clip must be a number of seconds or 'auto', got 'soon'" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_choose_l2_prefers_a_strong_penalty_when_the_features_are_noise():
    # 80 decisions of 16 vehicles, 20 pure-noise features, the recorded candidate uniform among 6: the truth is
    # theta = 0, an unpenalised fit overfits, and held-out vehicles say so
    rng = np.random.default_rng(2)
    D, C = 80, 6
    rows = pd.DataFrame({"row": np.arange(D), "episode": 0, "vehicle": [f"v{i % 16}" for i in range(D)]})
    names = ("speed", "accel", "jerk", "right_lane", "headway", "ttc", "collision", "lane_change")
    cs = CandidateSet(rng.normal(size=(D, C, len(names))), np.ones((D, C), bool), np.zeros((D, C, 2)),
                      np.zeros((D, 2)), np.zeros((D, C), int), np.zeros((D, C)), rows,
                      config=CandidateConfig(features=names))
    l2, scores = choose_l2(cs)
    assert l2 == max(scores, key=scores.get) and l2 >= 3e-2
    assert scores[l2] > scores[1e-3]
    with pytest.raises(DriveIRLError, match="at least 2 vehicles"):
        choose_l2(cs.subset((rows["vehicle"] == "v0").to_numpy()))


def test_fit_l2_auto_on_the_command_line(tmp_path, capsys, short_recording):
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(short_recording), "--method", "sampled", "--group-by", "none",
                 "--decision-every", "2", "--headway-clip", "4", "--l2", "auto", "--out", str(out)]) == 0
    g = json.loads((out / "summary.json").read_text())["groups"]["all"]
    scores = g["l2"]["heldout_loglik_per_decision_by_l2"]
    assert f"{g['l2']['chosen']:g}" == max(scores, key=scores.get) and "headway_clip" not in g
    assert json.loads((out / "all.json").read_text())["provenance"]["settings"]["l2"] == g["l2"]["chosen"]
    assert main(["fit", "--demos", str(short_recording), "--method", "bayesian", "--l2", "auto",
                 "--out", str(tmp_path / "x")]) == 2
    assert "--l2 auto (cross-validated) is supported for --method sampled and maxent, not bayesian" in \
        capsys.readouterr().err
    assert not (tmp_path / "x").exists()
