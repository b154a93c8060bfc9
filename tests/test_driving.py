"""Driving features, the driving MDP estimated from trajectories, and expert recovery on it."""

import numpy as np
import pandas as pd
import pytest

from drive_irl.features.driving import DEFAULT_FEATURES, feature_counts, step_features
from drive_irl.irl.maxent import fit_maxent
from drive_irl.mdp.driving import Discretisation, build_driving_mdp, state_features, to_demonstrations
from drive_irl.mdp.tabular import soft_value_iteration
from drive_irl.reward import cosine
from drive_irl.schema import ACTIONS, coerce


def rows(speeds, lanes, gaps, actions, crashed=None, episode=0, vehicle="v"):
    n = len(speeds)
    return pd.DataFrame({
        "episode": [episode] * n, "vehicle": [vehicle] * n, "t": np.arange(n, dtype=float), "x": np.arange(n) * 20.0,
        "y": 0.0, "speed": speeds, "accel": np.nan, "heading": 0.0, "lane": pd.array(lanes, dtype="Int64"),
        "lanes": pd.array([3] * n, dtype="Int64"), "edge": None, "gap": gaps, "leader_speed": np.nan,
        "crashed": crashed or [False] * n, "action": actions, "style": "s",
    })


def test_step_features_definitions():
    df = coerce(rows([20.0, 40.0, 10.0], [0, 2, 1], [np.nan, 40.0, 10.0], ["IDLE", "LANE_LEFT", None],
                     crashed=[False, False, True]))
    f = step_features(df, ["speed", "right_lane", "headway", "gap", "collision", "lane_change", "accel"])
    np.testing.assert_allclose(f["speed"], [0.5, 1.0, 0.25])
    np.testing.assert_allclose(f["right_lane"], [1.0, 0.0, 0.5])
    np.testing.assert_allclose(f["headway"], [1.0, 0.25, 0.25])  # none -> clip; 40/40 = 1 s; 10/10 = 1 s
    np.testing.assert_allclose(f["gap"], [1.0, 0.4, 0.1])
    np.testing.assert_allclose(f["collision"], [0, 0, 1])
    np.testing.assert_allclose(f["lane_change"], [0, 1, 0])
    np.testing.assert_allclose(f["accel"], [1.0, 1.0, 0.0])  # |dv| = 20, 30 m/s in 1 s -> clipped


def test_feature_counts_discounted():
    df = coerce(pd.concat([rows([20.0] * 3, [0] * 3, [np.nan] * 3, ["IDLE"] * 3),
                           rows([40.0] * 2, [0] * 2, [np.nan] * 2, ["IDLE"] * 2, vehicle="w")]))
    c = feature_counts(df, ["speed"], discount=0.5)
    np.testing.assert_allclose(c.loc[(0, "v"), "speed"], 0.5 * (1 + 0.5 + 0.25))
    np.testing.assert_allclose(c.loc[(0, "w"), "speed"], 1.0 * 1.5)


def test_encode_and_features_at_state():
    disc = Discretisation(speeds=(20.0, 30.0), lanes=2, headway_edges=(1.0,))
    s = disc.encode(np.array([21.0, 29.0, 30.0]), np.array([0, 1, 1]), np.array([10.0, np.nan, 45.0]),
                    np.array([False, False, True]))
    assert s.tolist() == [disc.index(0, 0, 0), disc.index(1, 1, 1), disc.crashed]
    f = state_features(disc, DEFAULT_FEATURES)
    assert f.shape == (disc.n_states, 5, len(DEFAULT_FEATURES))
    lc = list(DEFAULT_FEATURES).index("lane_change")
    # LANE_LEFT from the left lane is impossible: no lane-change feature
    assert f[disc.index(0, 1, 0), ACTIONS.index("LANE_LEFT"), lc] == 0
    assert f[disc.index(0, 0, 0), ACTIONS.index("LANE_LEFT"), lc] == 1
    assert f[disc.crashed, :, list(DEFAULT_FEATURES).index("collision")].tolist() == [1.0] * 5


@pytest.mark.parametrize("transitions", ["factored", "counts"])
def test_transitions_estimated_from_counts(transitions):
    disc = Discretisation(speeds=(20.0, 25.0), lanes=2, headway_edges=(1.0,))
    df = coerce(pd.concat([rows([20.0, 25.0, 25.0], [0, 0, 1], [np.nan] * 3, ["FASTER", "LANE_LEFT", None], episode=e)
                           for e in range(20)]))
    m = build_driving_mdp(df, disc=disc, smoothing=1e-6, transitions=transitions)
    P = m.mdp.P.toarray().reshape(disc.n_states, 5, disc.n_states)
    s0 = disc.index(0, 0, 1)
    assert P[s0, ACTIONS.index("FASTER"), disc.index(1, 0, 1)] == pytest.approx(1.0, abs=1e-4)
    assert P[disc.index(1, 0, 1), ACTIONS.index("LANE_LEFT"), disc.index(1, 1, 1)] == pytest.approx(1.0, abs=1e-4)
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    assert P[disc.crashed, :, disc.crashed].tolist() == [1.0] * 5
    assert disc.state_name(disc.index(0, 1, 0)) in m.unseen
    demos = to_demonstrations(df, disc)
    assert len(demos) == 20 and demos.actions[0].tolist() == [3, 0, -1]


def test_recovers_style_weights_on_a_driving_mdp():
    """Soft-optimal drivers sampled in a driving MDP: MaxEnt recovers their weights (cosine >= 0.95)."""
    rng = np.random.default_rng(0)
    disc = Discretisation(speeds=(15.0, 20.0, 25.0, 30.0), lanes=3)
    # random but plausible dynamics: counts of synthetic transitions with crashes likelier at short headway
    S, A = disc.n_states, 5
    recs = []
    for e in range(150):
        v, l, h = rng.integers(4), rng.integers(3), rng.integers(5)
        for t in range(12):
            a = rng.integers(5)
            recs.append((e, t, disc.speeds[v], l, h, a, False))
            if rng.random() < 0.25 * (h == 0) * (1 + (a == 3)):
                recs.append((e, t + 1, disc.speeds[v], l, h, -1, True))
                break
            v = min(v + 1, 3) if a == 3 else max(v - 1, 0) if a == 4 else v
            l = min(l + 1, 2) if a == 0 else max(l - 1, 0) if a == 2 else l
            h = int(np.clip(h + rng.integers(-1, 2), 0, 4))
    reps = disc.headway_reps()
    df = coerce(pd.DataFrame({
        "episode": [r[0] for r in recs], "vehicle": "v", "t": [float(r[1]) for r in recs], "x": 0.0, "y": 0.0,
        "speed": [r[2] for r in recs], "accel": np.nan, "heading": 0.0,
        "lane": pd.array([r[3] for r in recs], dtype="Int64"), "lanes": pd.array([3] * len(recs), dtype="Int64"),
        "edge": None, "gap": [reps[r[4]] * r[2] if r[4] < 4 else np.nan for r in recs], "leader_speed": np.nan,
        "crashed": [r[6] for r in recs], "action": [ACTIONS[r[5]] if r[5] >= 0 else None for r in recs], "style": "x",
    }))
    m = build_driving_mdp(df, disc=disc)
    true = np.array([3.0, 1.0, 1.5, -6.0, -0.5, -0.3])
    pi = soft_value_iteration(m.mdp, m.mdp.reward(true)).pi
    P = m.mdp.P.toarray().reshape(S, A, S)
    states, actions = [], []
    for _ in range(200):
        s = rng.choice(S, p=m.mdp.p0)
        ss, aa = [], []
        for t in range(25):
            a = rng.choice(A, p=pi[s])
            ss.append(s)
            aa.append(a)
            s = rng.choice(S, p=P[s, a])
            if s == disc.crashed:
                ss.append(s)
                aa.append(-1)
                break
        states.append(ss)
        actions.append(aa)
    from drive_irl.irl.maxent import Demonstrations

    res = fit_maxent(m.mdp, Demonstrations(states, actions), l2=1e-4)
    assert cosine(res.weights, true) >= 0.95, res.weights


def with_side(df, left_lead, left_follow=np.nan, right_lead=np.nan, right_follow=np.nan):
    df = df.copy()
    n = len(df)
    for name, v in (("left_lead_gap", left_lead), ("left_follow_gap", left_follow),
                    ("right_lead_gap", right_lead), ("right_follow_gap", right_follow)):
        df[name] = np.broadcast_to(np.asarray(v, dtype=float), (n,)).copy()
    return df


def test_side_flags_follow_the_clear_rule():
    disc = Discretisation(lanes=3, side_lanes=True, side_headway=0.75, side_rear_gap=5.0)
    # 20 m/s: the leader in the target lane must be >= 15 m ahead, the follower >= 5 m behind
    df = with_side(rows([20.0] * 5, [1, 1, 1, 0, 2], [np.nan] * 5, ["IDLE"] * 5),
                   left_lead=[14.0, 15.0, np.nan, np.nan, np.nan], left_follow=[np.nan, 4.0, 6.0, np.nan, np.nan],
                   right_lead=[np.nan, 30.0, 0.0, np.nan, np.nan])
    flags = disc.side_flags(df)
    # row 0: left leader too close, right free; row 1: left follower too close; row 2: right overlapped;
    # row 3: rightmost lane, no right lane; row 4: leftmost lane, no left lane
    assert flags.tolist() == [1, 1, 2, 2, 1]
    s = disc.encode_table(df)
    assert [disc.unravel(int(x))[3] for x in s] == [1, 1, 2, 2, 1]
    assert all(disc.possible(int(x)) for x in s)
    assert disc.n_states == 5 * 3 * 5 * 4 + 1
    assert Discretisation.from_dict(disc.to_dict()) == disc
    with pytest.raises(Exception, match=r"lacks the column\(s\) \['left_lead_gap'"):
        disc.encode_table(rows([20.0], [1], [np.nan], ["IDLE"]))


def test_side_aware_transitions_separate_blocked_from_clear_lane_changes():
    """Lane changes into a blocked lane crash, into a clear one they do not: the model must tell them apart."""
    disc = Discretisation(speeds=(20.0, 25.0), lanes=2, headway_edges=(1.0,), side_lanes=True)
    eps = []
    for e in range(30):
        blocked = e % 2 == 0
        d = with_side(rows([20.0, 20.0, 20.0], [0, 0, 1], [np.nan] * 3, ["IDLE", "LANE_LEFT", None],
                           crashed=[False, False, blocked], episode=e), left_lead=3.0 if blocked else np.nan)
        eps.append(d)
    m = build_driving_mdp(coerce(pd.concat(eps)), disc=disc, smoothing=1.0)
    P = m.mdp.P.toarray().reshape(disc.n_states, 5, disc.n_states)
    left = ACTIONS.index("LANE_LEFT")
    s_blocked, s_clear = disc.index(0, 0, 1, 0), disc.index(0, 0, 1, 2)
    assert P[s_blocked, left, disc.crashed] > 0.8
    assert P[s_clear, left, disc.crashed] < 0.1
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    # a flag for a lane that does not exist never has probability mass
    impossible = [s for s in range(disc.n_states - 1) if not disc.possible(s)]
    assert impossible and P[:, :, impossible].max() == 0.0
    assert not any("left=clear" in n and "lane=1" in n for n in m.unseen)


def test_closing_flag_marks_a_faster_ego_behind_a_slower_leader():
    disc = Discretisation(lanes=3, closing=True, closing_speed=2.5)
    df = rows([20.0] * 4, [1] * 4, [30.0, 30.0, np.nan, 30.0], ["IDLE"] * 4)
    # 5 m/s faster than the leader: closing; 2 m/s: not; no leader: not, whatever the speed column says
    df["leader_speed"] = [15.0, 18.0, 5.0, np.nan]
    s = disc.encode_table(df)
    assert [disc.unravel(int(x))[4] for x in s] == [1, 0, 0, 0]
    assert disc.n_states == 5 * 3 * 5 * 2 + 1
    assert Discretisation.from_dict(disc.to_dict()) == disc
    assert "closing" in disc.state_name(int(s[0])) and "not-closing" in disc.state_name(int(s[1]))
    row = df.iloc[0].to_dict()
    assert disc.encode_row(row) == s[0]
    del row["leader_speed"]
    with pytest.raises(Exception, match="lacks the column 'leader_speed'"):
        disc.encode_row(row)


def test_closing_aware_transitions_separate_closing_from_following():
    """At the same time headway, closing on a slower leader crashes and following one does not: the model must
    tell them apart, and a planner must brake only when closing."""
    disc = Discretisation(speeds=(20.0, 25.0), lanes=1, headway_edges=(1.0,), closing=True)
    eps = []
    for e in range(30):
        closing = e % 2 == 0
        n = 2 if closing else 3  # 20 m at 25 m/s: 0.8 s of headway either way
        d = rows([25.0] * n, [0] * n, [20.0] * n, ["IDLE"] * (n - 1) + [None],
                 crashed=[False, True] if closing else None, episode=e)
        d["leader_speed"] = 15.0 if closing else 25.0
        eps.append(d)
    m = build_driving_mdp(coerce(pd.concat(eps)), disc=disc, smoothing=1.0)
    P = m.mdp.P.toarray().reshape(disc.n_states, 5, disc.n_states)
    idle = ACTIONS.index("IDLE")
    s_close, s_follow = disc.index(1, 0, 0, 0, 1), disc.index(1, 0, 0, 0, 0)
    assert P[s_close, idle, disc.crashed] > 0.8
    assert P[s_follow, idle, disc.crashed] < 0.1
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    # the crash risk of the closing state carries over to the unseen speed bin through the (h, k, c, a) back-off
    assert P[disc.index(0, 0, 0, 0, 1), idle, disc.crashed] > 0.5 > P[disc.index(0, 0, 0, 0, 0), idle, disc.crashed]


def test_speed_sq_is_the_squared_speed_feature_on_rows_and_states():
    d = rows([20.0, 30.0, 50.0], [0, 0, 0], [np.nan] * 3, ["IDLE", "IDLE", None])
    f = step_features(d, ("speed", "speed_sq"))
    np.testing.assert_allclose(f["speed_sq"], f["speed"] ** 2)
    np.testing.assert_allclose(f["speed_sq"], [0.25, 0.5625, 1.0])  # 50 m/s clipped like speed, at 40 m/s
    disc = Discretisation(speeds=(20.0, 30.0), lanes=1)
    F = state_features(disc, ("speed", "speed_sq"))
    np.testing.assert_allclose(F[:-1, :, 1], F[:-1, :, 0] ** 2)


def test_preferred_speed_of_a_quadratic_speed_reward():
    from drive_irl.features.driving import preferred_speed

    p = preferred_speed({"speed": 1.5, "speed_sq": -1.0}, reference=20.0)  # peak at s = 0.75: 30 m/s
    assert p["preferred_speed_m_s"] == 30.0 and not p["at_bound"]
    assert p["slope_per_m_s"] == pytest.approx((1.5 - 2 * 0.5) / 40.0)  # dr/dv at 20 m/s, positive below the peak
    assert preferred_speed({"speed": -1.0}, reference=20.0) == {"preferred_speed_m_s": 0.0, "at_bound": True,
                                                                "slope_per_m_s": -1.0 / 40.0, "reference_speed_m_s": 20.0}
    assert preferred_speed({"speed": 3.0, "speed_sq": -1.0}, reference=20.0)["preferred_speed_m_s"] == 40.0


def test_long_run_speed_of_a_policy_is_where_it_settles():
    """Two speeds, one lane, no leader: FASTER always reaches the upper speed, SLOWER the lower. A policy that
    takes FASTER with probability q at the lower speed and SLOWER with probability p at the upper one settles at
    the upper speed with probability q / (p + q) (the two-state chain's stationary law), whatever it starts at."""
    from drive_irl.mdp.driving import long_run_speed

    eps = [rows([20.0, 25.0, 20.0, 25.0], [0] * 4, [np.nan] * 4, ["FASTER", "SLOWER", "FASTER", None], episode=e)
           for e in range(20)]
    disc = Discretisation(speeds=(20.0, 25.0), lanes=1)
    # per-pair counts: an action never recorded (IDLE) keeps its intended outcome, the speed, and never crashes
    m = build_driving_mdp(coerce(pd.concat(eps)), disc=disc, smoothing=1e-9, transitions="counts")
    lo, hi = disc.index(0, 0, disc.n_headway - 1), disc.index(1, 0, disc.n_headway - 1)
    pi = np.zeros((disc.n_states, 5))
    pi[:, ACTIONS.index("IDLE")] = 1.0
    q, p = 0.2, 0.6
    pi[lo] = 0.0
    pi[lo, ACTIONS.index("FASTER")], pi[lo, ACTIONS.index("IDLE")] = q, 1 - q
    pi[hi] = 0.0
    pi[hi, ACTIONS.index("SLOWER")], pi[hi, ACTIONS.index("IDLE")] = p, 1 - p
    r = long_run_speed(m, pi)
    share_hi = q / (p + q)
    assert r["by_speed"]["25"] == pytest.approx(share_hi, abs=1e-6)
    assert r["mean_m_s"] == pytest.approx(20.0 + 5.0 * share_hi, abs=1e-5)


def test_speed_by_headway_lets_the_leader_set_the_speed_outcome():
    """Behind a close leader a recorded IDLE ends one speed bin lower; with no leader it keeps the speed. The
    pooled speed factor mixes the two; ``speed_by_headway`` keeps them apart."""
    disc = Discretisation(speeds=(20.0, 25.0), lanes=1, headway_edges=(1.0,))
    eps = []
    for e in range(20):
        close = e % 2 == 0
        sp = [25.0, 20.0] if close else [25.0, 25.0]
        eps.append(rows(sp, [0, 0], [15.0, 15.0] if close else [np.nan] * 2, ["IDLE", None], episode=e))
    t = coerce(pd.concat(eps))
    idle = ACTIONS.index("IDLE")
    s_close, s_free = disc.index(1, 0, 0), disc.index(1, 0, 1)
    for by_h in (False, True):
        m = build_driving_mdp(t, disc=disc, smoothing=1.0, speed_by_headway=by_h)
        P = m.mdp.P.toarray().reshape(disc.n_states, 5, disc.n_states)
        np.testing.assert_allclose(P.sum(axis=2), 1.0)
        down_close = P[s_close, idle, [disc.index(0, 0, h) for h in range(2)]].sum()
        down_free = P[s_free, idle, [disc.index(0, 0, h) for h in range(2)]].sum()
        if by_h:
            assert down_close > 0.8 and down_free < 0.2
        else:
            assert down_close == pytest.approx(down_free)


def test_open_speed_ends_keep_the_accel_cost_of_edge_speed_changes():
    closed = Discretisation(speeds=(20.0, 25.0), lanes=1)
    opened = Discretisation(speeds=(20.0, 25.0), lanes=1, open_ends=True)
    k = list(DEFAULT_FEATURES).index("accel")
    top, bottom = closed.index(1, 0, 0), closed.index(0, 0, 0)
    f_c, f_o = state_features(closed)[..., k], state_features(opened)[..., k]
    faster, slower = ACTIONS.index("FASTER"), ACTIONS.index("SLOWER")
    assert f_c[top, faster] == 0.0 and f_c[bottom, slower] == 0.0  # highway-env: FASTER at the top does nothing
    assert f_o[top, faster] == f_o[bottom, faster] > 0 and f_o[bottom, slower] == f_o[top, slower] > 0
    assert Discretisation.from_dict(opened.to_dict()) == opened
