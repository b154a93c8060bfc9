"""The MDP route on passive recordings: braking forced by the leader is measured, and the weights it confounds
are named in the fit's summary."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from drive_irl.cli import main
from drive_irl.mdp.passive import empirical_policy, forced_braking, forced_mask
from drive_irl.schema import read_table

DATA = Path(__file__).resolve().parent / "data"


def test_forced_mask_by_hand():
    t = pd.DataFrame({
        "speed": [30.0, 30.0, 30.0, 20.0, 30.0],
        "gap": [30.0, 30.0, 90.0, 30.0, np.nan],       # time headways 1 s, 1 s, 3 s, 1.5 s, no leader
        "leader_speed": [30.0, 33.0, 20.0, 25.0, np.nan],
        "action": ["SLOWER", "SLOWER", "SLOWER", "SLOWER", None],
    })
    # row 0: close and as fast as the leader; row 1: close but 3 m/s slower (opening): free; row 2: 3 s headway;
    # row 3: 1.5 s behind a leader 5 m/s faster: free; row 4: no leader
    assert forced_mask(t).tolist() == [True, False, False, False, False]
    fb = forced_braking(t)
    assert fb["decisions"] == 4 and fb["slower_share"] == 1.0
    assert fb["forced_share_of_slower"] == 0.25 and fb["forced_share"] == 0.25


def test_mdp_fit_names_the_weights_a_passive_recording_cannot_support(tmp_path):
    """On the motorway slice (95 SUMO vehicles, up to t = 480 s) speedy and keep-right brake behind their leaders, cautious
    (tau 2.2 s) hardly ever: the fit flags speedy's and keep-right's speed and accel weights, not cautious's."""
    df = read_table(DATA / "motorway_slice_sumo.parquet")
    path = tmp_path / "slice.parquet"
    df[df["t"] < 480].to_parquet(path)  # 60 s of traffic after the last vehicle entered: a faster fit
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(path), "--group-by", "style", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    g = s["groups"]
    assert g["speedy"]["passive"]["forced_share_of_slower"] > 0.5
    assert g["cautious"]["passive"]["forced_share_of_slower"] < 0.1
    assert g["speedy"]["unsupported_weights"] == ["speed", "accel"]
    assert g["keep-right"]["unsupported_weights"] == ["speed", "accel"]
    assert "unsupported_weights" not in g["cautious"]
    assert any(w.startswith("group speedy:") and "speed and accel weights are not its preferences" in w
               for w in s["warnings"])
    # the predictive check behind the flags: each group's own decisions, run in the shared world model, drive at
    # the group's speed in the vTypes' order (the level is in the decisions) ...
    sc = {k: g[k]["speed_check"] for k in ("speedy", "keep-right", "cautious")}
    emp = {k: v["empirical_long_run_m_s"] for k, v in sc.items()}
    assert emp["speedy"] > emp["keep-right"] > emp["cautious"]
    # ... but speedy's learned reward settles far below it (the reward family does not carry it); cautious's holds
    assert sc["speedy"]["miss_m_s"] < -5.0 and not sc["speedy"]["supported"]
    assert sc["cautious"]["supported"] and abs(sc["cautious"]["miss_m_s"]) <= sc["cautious"]["tolerance_m_s"]


@pytest.mark.slow
def test_bayesian_fit_carries_the_same_passive_flags(tmp_path):
    """Slow (HMC chains; ~20 s idle): the fast sibling is the maxent test above, whose flag code (the MDP route's
    loop in ``fitting.fit_table``) is the same for both methods.

    ``--method bayesian`` has the MDP route's transitions and likelihood, so its summary carries the same
    ``passive`` measurement and the same predictive ``speed_check`` of its posterior-mean reward; a group's speed
    and accel weights are flagged exactly when that reward's long-run speed misses the group's own by more than
    the tolerance. The first 60 s of the slice (1489 rows, a short chain): speedy 61% and keep-right 42% of SLOWER
    forced; the short chain's prior-shrunk posterior mean of cautious drives 4 m/s too fast (flagged)."""
    df = read_table(DATA / "motorway_slice_sumo.parquet")
    path = tmp_path / "slice.parquet"
    df[df["t"] < 360].to_parquet(path)
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(path), "--group-by", "style", "--method", "bayesian", "--samples", "20",
                 "--chains", "2", "--out", str(out)]) == 0
    g = json.loads((out / "summary.json").read_text())["groups"]
    for k in ("speedy", "keep-right", "cautious"):
        sc = g[k]["speed_check"]
        assert ("unsupported_weights" in g[k]) == (abs(sc["miss_m_s"]) > sc["tolerance_m_s"])
        assert g[k].get("unsupported_weights", ["speed", "accel"]) == ["speed", "accel"]
    assert g["speedy"]["passive"]["forced_share_of_slower"] > 0.5
    assert g["speedy"]["dynamics_from"].startswith("every vehicle of the recording")
    emp = {k: g[k]["speed_check"]["empirical_long_run_m_s"] for k in ("speedy", "keep-right", "cautious")}
    assert emp["speedy"] > emp["keep-right"] > emp["cautious"]


def test_empirical_policy_is_the_demonstrations_action_frequencies():
    """Counts plus one pseudo-count spread as the marginal; an unvisited state gets the marginal."""
    from drive_irl.mdp.demonstrations import Demonstrations
    from drive_irl.mdp.driving import Discretisation, build_driving_mdp

    t = pd.DataFrame({"episode": 0, "vehicle": [1] * 4, "t": [0.0, 1.0, 2.0, 3.0], "speed": [20.0] * 4,
                      "lane": 0, "lanes": 1, "gap": np.nan, "leader_speed": np.nan, "crashed": False,
                      "action": ["IDLE", "IDLE", "FASTER", None], "style": "x"})
    disc = Discretisation(speeds=(20.0, 25.0), lanes=1)
    model = build_driving_mdp(t, disc=disc)
    s0 = int(disc.encode_table(t.iloc[:1])[0])
    pi = empirical_policy(model, Demonstrations([np.array([s0, s0, s0])], [np.array([1, 1, 3])]))
    marg = np.array([0, 2, 0, 1, 0]) / 3.0
    assert np.allclose(pi[s0], (np.array([0, 2, 0, 1, 0]) + marg) / 4.0)
    other = disc.index(1, 0, disc.n_headway - 1)
    assert np.allclose(pi[other], marg)
    assert np.allclose(pi.sum(axis=1), 1.0)


def test_open_speed_ends_order_the_motorway_speed_weights(tmp_path):
    """With closed speed-grid ends a recorded FASTER in the top bin is a free IDLE (no accel cost, same outcome),
    and on the whole motorway speedy -- a third of its steps in the top bin, rarely accelerating there -- gets the
    lowest speed weight (``bench/bench_passive_mdp.py``; this 60-s slice happens to be ordered either way). With
    ``--open-speed-ends`` the speed weights follow the vTypes' speedFactors (speedy > keep-right > cautious), and
    so do the long-run speeds of the learned policies; the headway order is not claimed (it is lost)."""
    df = read_table(DATA / "motorway_slice_sumo.parquet")
    path = tmp_path / "slice.parquet"
    df[df["t"] < 480].to_parquet(path)
    out = tmp_path / "fit"
    assert main(["fit", "--demos", str(path), "--group-by", "style", "--out", str(out), "--open-speed-ends"]) == 0
    s = json.loads((out / "summary.json").read_text())
    g = s["groups"]
    w = {k: g[k]["weights"]["speed"] for k in ("speedy", "keep-right", "cautious")}
    assert w["speedy"] > w["keep-right"] > w["cautious"]
    lr = {k: g[k]["speed_check"]["learned_long_run_m_s"] for k in w}
    assert lr["speedy"] > lr["keep-right"] > lr["cautious"]
    assert s["groups"]["speedy"]["unsupported_weights"]  # ordered, but still far below speedy's own level


def test_open_speed_ends_is_refused_for_sampled(tmp_path, capsys):
    df = read_table(DATA / "motorway_slice_sumo.parquet")
    path = tmp_path / "slice.parquet"
    df[df["t"] < 100].to_parquet(path)
    assert main(["fit", "--demos", str(path), "--method", "sampled", "--open-speed-ends",
                 "--out", str(tmp_path / "fit")]) == 2
    assert "--open-speed-ends is an option of the driving MDP" in capsys.readouterr().err
    assert not (tmp_path / "fit").exists()


def test_visitation_objective_orders_highway_env_styles(tmp_path, capsys):
    """``fit --passive`` (``--objective visitation``, closing flag, open speed ends) on a small highway-env recording of two IDM/MOBIL parameter sets (hurried:
    target 30 m/s, 0.8 s time gap; calm: 22 m/s, 2 s; ``tests/data/make_highway_recording.py``): the weights match
    each style's feature counts from its vehicles' own starts, so the speed weights and the learned policies' long-run
    speeds follow the target speeds, and the headway weights the time gaps. Refused for other methods."""
    out = tmp_path / "fit"
    demos = str(DATA / "highway_idm_small.parquet")
    # --passive: --objective visitation --closing --open-speed-ends --l2 auto, with the explicit --l2 winning
    assert main(["fit", "--demos", demos, "--group-by", "style", "--passive", "--l2", "0.1", "--out", str(out)]) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["objective"] == "visitation" and s["mdp"]["discretisation"]["closing"]
    assert s["mdp"]["discretisation"]["open_ends"] and "l2" not in s["groups"]["calm"]
    g = s["groups"]
    assert g["hurried"]["weights"]["speed"] > g["calm"]["weights"]["speed"]
    assert g["calm"]["weights"]["headway"] > g["hurried"]["weights"]["headway"]
    lr = {k: g[k]["speed_check"]["learned_long_run_m_s"] for k in ("hurried", "calm")}
    assert lr["hurried"] > lr["calm"] + 2.0
    assert main(["fit", "--demos", demos, "--method", "sampled", "--objective", "visitation",
                 "--out", str(tmp_path / "no")]) == 2
    assert "--objective visitation is an option of --method maxent" in capsys.readouterr().err
    assert main(["fit", "--demos", demos, "--method", "bayesian", "--passive", "--out", str(tmp_path / "no")]) == 2
    assert "--passive is a configuration of --method maxent, not bayesian" in capsys.readouterr().err
