"""The reward JSON format: exact round trips, the JSON Schema, version migration, bad input, scoring."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.features.driving import DEFAULT_FEATURES, feature_counts, feature_specs
from drive_irl.mdp.driving import Discretisation
from drive_irl.reward import (
    FORMAT_VERSION,
    SCHEMA_PATH,
    FeatureSpec,
    Reward,
    RewardFormatError,
    load_reward,
    route_feature_specs,
)
from drive_irl.schema import coerce

ROOT = Path(__file__).resolve().parents[1]
TINY_NET = ROOT / "scenarios" / "routes" / "tiny.net.xml"


def driving_reward(**kw) -> Reward:
    w = np.array([3.0, 0.5, 0.3, -6.0, -0.2, -0.2])
    return Reward("driving", feature_specs(DEFAULT_FEATURES), w,
                  provenance={"method": "maxent", "data": "demos.parquet", "settings": {"l2": 1e-3}},
                  mdp={"type": "driving", "discretisation": Discretisation(lanes=2).to_dict(), "discount": 0.9,
                       "features": list(DEFAULT_FEATURES)}, **kw)


def table() -> pd.DataFrame:
    """Two episodes of an ego, hand-made: row by row speed [m/s], lane, gap [m], action."""
    rows = [
        # ep, t, speed, lane, gap, crashed, action
        (0, 0.0, 20.0, 0, 30.0, False, "FASTER"),
        (0, 1.0, 25.0, 0, np.nan, False, "LANE_LEFT"),
        (0, 2.0, 25.0, 1, 10.0, False, None),
        (1, 0.0, 30.0, 1, 5.0, False, "SLOWER"),
        (1, 1.0, 28.0, 1, 4.0, True, None),
    ]
    df = pd.DataFrame(rows, columns=["episode", "t", "speed", "lane", "gap", "crashed", "action"])
    df["vehicle"] = "ego"
    df["lanes"] = 2
    df["accel"] = [5.0, 0.0, np.nan, -2.0, np.nan]
    df["x"] = df["t"] * df["speed"]
    df["y"] = 0.0
    df["heading"] = 0.0
    df["leader_speed"] = np.nan
    df["edge"] = None
    df["style"] = "s"
    return coerce(df)


# ------------------------------------------------------------------------------------------ round trip


def test_round_trip_is_exact_and_matches_schema(tmp_path):
    r = driving_reward(posterior={"features": {"speed": {"mean": 2.9, "sd": 0.1}}, "samples": 1000},
                       extra={"curve": [1.0, 0.5]})
    r.weights[0] = 0.1 + 0.2  # not representable in short decimal: the file must keep every bit
    p = r.save(tmp_path / "r.json")
    d = json.loads(p.read_text())
    import jsonschema  # here, not at the top: with its format checkers it takes seconds to import

    jsonschema.validate(d, json.loads(SCHEMA_PATH.read_text()))
    assert d["format_version"] == FORMAT_VERSION
    assert {"drive_irl_version", "date", "method", "data", "settings"} <= set(d["provenance"])
    back = load_reward(p)
    assert back.weights.tobytes() == r.weights.tobytes()
    assert back.features == r.features and back.kind == r.kind
    assert back.posterior == r.posterior and back.mdp == r.mdp and back.extra == r.extra
    assert back.weight_dict() == r.weight_dict()


def test_deep_reward_network_path_is_relative_to_the_json(tmp_path):
    sub = tmp_path / "models"
    r = driving_reward(network={"format": "torch.state_dict", "path": "net.pt", "hidden": [4], "inputs": list(DEFAULT_FEATURES)})
    r.save(sub / "r.json")
    back = load_reward(sub / "r.json")
    assert back.network["resolved_path"] == str(sub / "net.pt")
    back.save(tmp_path / "again.json")  # the resolved path is not written back
    assert "resolved_path" not in json.loads((tmp_path / "again.json").read_text())["network"]


def test_save_refuses_to_overwrite_without_force_and_refuses_nan(tmp_path):
    r = driving_reward()
    r.save(tmp_path / "r.json")
    with pytest.raises(FileExistsError, match="--force"):
        r.save(tmp_path / "r.json", force=False)
    r.weights[2] = np.nan
    with pytest.raises(RewardFormatError, match="headway"):
        r.save(tmp_path / "nan.json")


# ------------------------------------------------------------------------------------------- versions


def test_version_0_flat_weights_are_migrated(tmp_path):
    p = tmp_path / "old.json"
    p.write_text(json.dumps({"name": "mine", "weights": {"speed": 2.0, "collision": -5.0}}))
    r = load_reward(p)
    assert r.kind == "driving" and r.weight_dict() == {"speed": 2.0, "collision": -5.0}
    assert r.features == feature_specs(["speed", "collision"])  # the library's definitions
    assert r.provenance["migrated_from_version"] == 0 and r.provenance["name"] == "mine"
    q = tmp_path / "old_route.json"
    q.write_text(json.dumps({"weights": {"length": 1.0, "length_primary": 0.5, "turn_left": 0.2}}))
    rr = load_reward(q)
    assert rr.kind == "route" and rr.features[1].unit == "km"


def test_newer_version_is_refused_with_a_clear_message(tmp_path):
    d = driving_reward().to_dict()
    d["format_version"] = FORMAT_VERSION + 1
    p = tmp_path / "new.json"
    p.write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match=r"format_version' is 2, newer .*upgrade drive_irl"):
        load_reward(p)


# --------------------------------------------------------------------------------------------- bad input


@pytest.mark.parametrize("edit, field", [
    (lambda d: d.pop("kind"), "kind"),
    (lambda d: d.update(kind="flying"), "kind"),
    (lambda d: d["weights"].update(speed="fast"), "weights.speed"),
    (lambda d: d["features"][2].update(unit=3), r"features\[2\].unit"),
    (lambda d: d["features"][1].pop("name"), r"features\[1\]"),
    (lambda d: d["mdp"]["discretisation"].update(lanes=0), "mdp.discretisation.lanes"),
    (lambda d: d.update(format="something.else"), "format"),
    (lambda d: d.update(format_version="1"), "format_version"),
    (lambda d: d.update(surprise=1), "surprise"),
])
def test_malformed_fields_are_named(tmp_path, edit, field):
    d = json.loads(json.dumps(driving_reward().to_dict()))
    edit(d)
    p = tmp_path / "bad.json"
    p.write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match=field) as exc:
        load_reward(p)
    assert str(p) in str(exc.value)


def test_truncated_missing_and_mismatched_files(tmp_path):
    p = driving_reward().save(tmp_path / "r.json")
    text = p.read_text()
    (tmp_path / "cut.json").write_text(text[: len(text) // 2])
    with pytest.raises(RewardFormatError, match="truncated"):
        load_reward(tmp_path / "cut.json")
    with pytest.raises(RewardFormatError, match="no such file"):
        load_reward(tmp_path / "absent.json")
    d = json.loads(text)
    del d["weights"]["accel"]
    d["weights"]["acceleration"] = 1.0
    (tmp_path / "w.json").write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match=r"missing \['accel'\], extra \['acceleration'\]"):
        load_reward(tmp_path / "w.json")


def test_unknown_features_and_changed_definitions_are_refused(tmp_path):
    d = json.loads(json.dumps(driving_reward().to_dict()))
    d["features"][4]["name"] = "honking"
    d["weights"]["honking"] = d["weights"].pop("lane_change")
    (tmp_path / "u.json").write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match=r"features\[4\].name': unknown driving feature 'honking'"):
        load_reward(tmp_path / "u.json")
    d = json.loads(json.dumps(driving_reward().to_dict()))
    d["features"][0]["normalisation"] = "speed / 30"
    (tmp_path / "n.json").write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match=r"features\[0\].normalisation"):
        load_reward(tmp_path / "n.json")
    # route features are known from the road classes the reward's mdp records
    specs = route_feature_specs(["primary", "residential"], [])
    r = Reward("route", specs, np.ones(len(specs)), mdp={"type": "road", "classes": ["primary", "residential"],
                                                          "junction_types": [], "user_columns": []})
    d = json.loads(json.dumps(r.to_dict()))
    d["mdp"]["classes"] = ["primary"]
    (tmp_path / "r.json").write_text(json.dumps(d))
    with pytest.raises(RewardFormatError, match="unknown route feature 'length_residential'"):
        load_reward(tmp_path / "r.json")


# ------------------------------------------------------------------------------------------------ scoring


def test_score_table_and_state_agree_with_feature_counts():
    r = driving_reward()
    df = table()
    per_row = r.score_table(df)
    assert per_row.index.equals(df.index)
    # analytic: per-episode sums of the per-row reward are the feature counts times the weights
    fc = feature_counts(df, r.feature_names)
    sums = per_row.groupby([df["episode"], df["vehicle"]]).sum()
    np.testing.assert_allclose(sums.to_numpy(), fc.to_numpy() @ r.weights)
    # row 0 by hand: speed 20/40, right lane, headway 30/20 = 1.5 s -> 1.5/4, no crash, no lane change, |5|/5
    hand = 3.0 * 0.5 + 0.5 * 1.0 + 0.3 * (1.5 / 4) - 0.2 * 0.0 - 0.2 * 1.0
    assert per_row.iloc[0] == pytest.approx(hand)
    st = df.iloc[0].to_dict()
    assert r.score_state(st) == pytest.approx(hand)
    assert r.score_state({**st, "gap": None}, action="IDLE") == pytest.approx(3.0 * 0.5 + 0.5 + 0.3 - 0.2)
    with pytest.raises(RewardFormatError, match="missing key"):
        r.score_state({"speed": 20.0})


def test_tabular_driving_reward_scores_by_state_lookup():
    disc = Discretisation(lanes=2)
    w = np.arange(disc.n_states, dtype=float)
    r = Reward("tabular", [FeatureSpec(f"state_{s}") for s in range(disc.n_states)], w,
               mdp={"type": "driving", "discretisation": disc.to_dict()})
    df = table()
    s = disc.encode(df["speed"].to_numpy(float), df["lane"].to_numpy(float), df["gap"].to_numpy(float, na_value=np.nan),
                    df["crashed"].to_numpy(bool))
    np.testing.assert_array_equal(r.score_table(df).to_numpy(), w[s])
    assert r.score_table(df).iloc[-1] == disc.crashed  # crashed rows map to the absorbing state


def test_score_route_is_minus_the_sum_of_turn_costs():
    from drive_irl.irl.routes import make_reward
    from drive_irl.mdp.roads import RouteError, road_network

    net = road_network(TINY_NET)
    w = np.random.default_rng(1).uniform(0, 1, len(net.feature_names))
    r = make_reward(net, w, method="maxent", horizon=None, l2=0.0)
    route = ["A0A1", "A1A2", "A2B2"]
    c = net.turn_costs(w)
    t = net.turn_index(np.array([net.index["A0A1"], net.index["A1A2"]]), np.array([net.index["A1A2"], net.index["A2B2"]]))
    assert r.route_cost(route, net) == pytest.approx(c[t].sum())
    assert r.score_route(route, str(TINY_NET)) == pytest.approx(-c[t].sum())  # from the .net.xml alone
    with pytest.raises(RouteError, match="gap"):
        r.route_cost(["A0A1", "B2C2"], net)
    with pytest.raises(RewardFormatError, match="score_route"):
        r.score_table(table())


def test_tabular_state_action_reward_scores_rows_with_actions():
    from drive_irl.schema import ACTIONS

    disc = Discretisation(lanes=2)
    A = len(ACTIONS)
    w = np.arange(disc.n_states * A, dtype=float)
    r = Reward("tabular", [FeatureSpec(f"state_{s}_action_{a}") for s in range(disc.n_states) for a in range(A)], w,
               mdp={"type": "driving", "discretisation": disc.to_dict()})
    df = table()
    s = disc.encode(df["speed"].to_numpy(float), df["lane"].to_numpy(float), df["gap"].to_numpy(float, na_value=np.nan),
                    df["crashed"].to_numpy(bool))
    got = r.score_table(df).to_numpy()
    for i, act in enumerate(df["action"]):
        if act is None or pd.isna(act):
            assert np.isnan(got[i])  # the last row of an episode takes no action
        else:
            assert got[i] == w[s[i] * A + ACTIONS.index(act)]
