"""Testbeds: transition matrices, the worlds' reward definitions, demonstrations, EVD, and bad input."""

import numpy as np
import pytest

from drive_irl.irl.maxent import Demonstrations
from drive_irl.testbeds import (
    MOVES4,
    MOVES5,
    TestbedError,
    binaryworld,
    grid_transitions,
    gridworld,
    macrocell_world,
    objectworld,
)


def test_grid_transitions_rows_and_slip_probabilities():
    P = grid_transitions(5, MOVES4, p_intended=0.7, spread="all").toarray()
    np.testing.assert_allclose(P.sum(axis=1), 1.0)
    # centre cell (2, 2) = state 12, action right: 0.7 + 0.3/4 to (3, 2), 0.3/4 to each other neighbour
    row = P[12 * 4 + 0]
    assert row[13] == pytest.approx(0.775)
    assert row[11] == row[17] == row[7] == pytest.approx(0.075)
    # bottom-left corner, action left: off the grid, stays (0.7 + 0.075) plus the slip down (0.075)
    assert P[0 * 4 + 2][0] == pytest.approx(0.85)
    P5 = grid_transitions(4, MOVES5, p_intended=0.7, spread="others").toarray()
    np.testing.assert_allclose(P5.sum(axis=1), 1.0)
    s = 1 * 4 + 1  # (1, 1), an interior cell; action stay
    assert P5[s * 5 + 4][s] == pytest.approx(0.7)
    assert P5[s * 5 + 4][s + 1] == pytest.approx(0.075)


def test_gridworld_layout_and_optimal_policy():
    w = gridworld()
    assert w.mdp.n_states == 25 and w.mdp.n_actions == 4
    assert w.mdp.p0[0] == 1.0 and w.true_reward[24] == 1.0 and w.true_reward.sum() == 1.0
    pol = w.optimal_policy()
    # top row moves right, right column moves up (the only ways towards the top-right goal)
    assert all(pol[4 * 5 + x] == 0 for x in range(4))
    assert all(pol[y * 5 + 4] == 1 for y in range(4))
    assert w.evd(w.true_reward) == pytest.approx(0.0, abs=1e-9)
    assert w.evd(-w.true_reward) > 1.0


def test_objectworld_reward_and_features():
    w = objectworld(12, n_objects=10, seed=3, reward_distance="manhattan")
    objs = np.array(w.layout["objects"])
    outer = np.array(w.layout["outer"])
    S = 144
    # recompute the reward by brute force: Manhattan distance <= 3 of outer colour 0 and <= 2 of colour 1 (the
    # earlier definition, kept as an option; the default Euclidean one is tested in test_classic_deep_diagnostics)
    for s in range(0, S, 7):
        x, y = s % 12, s // 12
        d = np.abs(objs[:, 0] - x) + np.abs(objs[:, 1] - y)
        n0 = (d[outer == 0] <= 3).any()
        n1 = (d[outer == 1] <= 2).any()
        assert w.true_reward[s] == (1.0 if n0 and n1 else (-1.0 if n0 else 0.0))
    cont, disc = w.features["continuous"], w.features["discrete"]
    assert cont.shape == (S, 4) and disc.shape == (S, 4 * 12)
    # discrete indicators are monotone in the threshold and agree with the continuous distances
    d = disc.reshape(S, 4, 12)
    assert np.all(np.diff(d, axis=2) >= 0)
    np.testing.assert_array_equal(d[:, :, 2], (cont < 3).astype(float))
    assert w.mdp.discount == 0.9 and w.mdp.n_actions == 5
    assert w.mdp_with("discrete").n_features == 48
    with pytest.raises(TestbedError, match="feature set"):
        w.mdp_with("nope")


def test_binaryworld_reward_counts_blue_neighbours():
    w = binaryworld(8, seed=1)
    blue = np.array(w.layout["blue"])
    X = w.features["bits"]
    for s in (0, 9, 27, 63):
        x, y = s % 8, s // 8
        n = sum(blue[yy, xx] for yy in range(y - 1, y + 2) for xx in range(x - 1, x + 2) if 0 <= xx < 8 and 0 <= yy < 8)
        assert X[s].sum() == n
        assert w.true_reward[s] == (1.0 if n == 4 else (-1.0 if n == 5 else 0.0))
        assert X[s, 4] == blue[y, x]  # the centre bit is the cell itself


def test_demonstrations_follow_optimal_policy_with_random_actions():
    w = gridworld()
    pol = w.optimal_policy()
    d = w.demonstrations(200, 10, seed=0, random_action=0.3)
    assert len(d) == 200 and all(len(s) == 10 for s in d.states)
    assert all(s[0] == 0 for s in d.states)  # start bottom-left
    agree = np.mean(np.concatenate([a == pol[s] for s, a in zip(d.states, d.actions)]))
    assert 0.7 < agree < 0.82  # 0.7 + 0.3 / 4 = 0.775 expected
    d0 = w.demonstrations(20, 10, seed=0, random_action=0.0)
    assert all(np.array_equal(a, pol[s]) for s, a in zip(d0.states, d0.actions))
    assert w.demonstrations(5, 4, seed=7).states[0].tolist() == w.demonstrations(5, 4, seed=7).states[0].tolist()


def test_evd_transfer_maps_differ_and_bad_inputs():
    w = binaryworld(8, seed=0)
    other = w.new_map(5)
    assert not np.array_equal(other.true_reward, w.true_reward)
    assert other.mdp.n_states == w.mdp.n_states
    with pytest.raises(TestbedError, match=r"shape \(3,\)"):
        w.evd(np.zeros(3))
    bad = Demonstrations([np.array([0, 1, 70])], [np.array([0, 1, 2])])
    with pytest.raises(TestbedError, match="state 70 is outside the testbed's state space"):
        w.check_demonstrations(bad)
    with pytest.raises(TestbedError, match="n_colours"):
        objectworld(8, n_colours=1)
    with pytest.raises(TestbedError, match="multiple"):
        macrocell_world(10, cell=4)


def test_macrocell_world_weights():
    w = macrocell_world(16, cell=4, seed=2)
    assert w.mdp.n_features == 16
    assert w.true_weights.sum() == pytest.approx(1.0) and np.all(w.true_weights >= 0)
    np.testing.assert_allclose(w.true_reward, w.features["macrocell"] @ w.true_weights)
