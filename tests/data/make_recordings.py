"""Writes the small recordings in the published layouts that tests/test_recordings.py reads.

NGSIM (ngsim_small.csv), highD (highd/01_*.csv) and CommonRoad (commonroad_small.xml): three vehicles or so,
a few seconds, known lanes, speeds and one lane change, with a little measurement noise on the speeds. Run from
the repository root: ``python tests/data/make_recordings.py``.
"""

from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
FT = 0.3048


def ngsim() -> None:
    rng = np.random.default_rng(0)
    rows = []
    # (id, lane id (1 = leftmost), start Local_Y [ft], speed [ft/s], lane change to) over 4 s at 10 Hz
    for vid, lane, y0, v, change in [(11, 1, 100.0, 60.0, None), (12, 2, 160.0, 50.0, None), (13, 2, 60.0, 55.0, 3)]:
        for k in range(41):
            t = k / 10
            lane_now = change if change and t >= 2.0 else lane
            rows.append({"Vehicle_ID": vid, "Frame_ID": 1000 + k, "Total_Frames": 41, "Global_Time": 1118846980200 + 100 * k,
                         "Local_X": 6.0 + 12.0 * (lane_now - 1), "Local_Y": y0 + v * t, "Global_X": 6451000.0,
                         "Global_Y": 1873000.0, "v_length": 15.0, "v_Width": 6.0, "v_Class": 2,
                         "v_Vel": v + rng.normal(0, 1.5), "v_Acc": rng.normal(0, 3.0), "Lane_ID": lane_now,
                         "Preceding": 0, "Following": 0, "Space_Headway": 0.0, "Time_Headway": 0.0})
    pd.DataFrame(rows).to_csv(HERE / "ngsim_small.csv", index=False, float_format="%.3f")


def highd() -> None:
    rng = np.random.default_rng(1)
    d = HERE / "highd"
    d.mkdir(exist_ok=True)
    rows, meta = [], []
    # upper road (direction 1, towards -x): markings 8.5, 12.5, 16.5; lower (2, towards +x): 21, 25, 29
    for vid, direction, yc, x0, vx in [(1, 1, 10.5, 300.0, -30.0), (2, 1, 14.5, 330.0, -25.0), (3, 2, 23.0, 10.0, 28.0),
                                       (4, 2, 27.0, 40.0, 33.0)]:
        for k in range(51):
            f = k
            xc = x0 + vx * k / 25
            rows.append({"frame": f + 1, "id": vid, "x": xc - 2.25, "y": yc - 0.9, "width": 4.5, "height": 1.8,
                         "xVelocity": vx + rng.normal(0, 0.2), "yVelocity": 0.0, "xAcceleration": 0.0,
                         "yAcceleration": 0.0, "frontSightDistance": 100.0, "backSightDistance": 100.0, "dhw": 0.0,
                         "thw": 0.0, "ttc": 0.0, "precedingXVelocity": 0.0, "precedingId": 0, "followingId": 0,
                         "leftPrecedingId": 0, "leftAlongsideId": 0, "leftFollowingId": 0, "rightPrecedingId": 0,
                         "rightAlongsideId": 0, "rightFollowingId": 0, "laneId": 2})
        meta.append({"id": vid, "width": 4.5, "height": 1.8, "initialFrame": 1, "finalFrame": 51, "numFrames": 51,
                     "class": "Car" if vid != 2 else "Truck", "drivingDirection": direction, "traveledDistance": 60.0,
                     "minXVelocity": abs(vx), "maxXVelocity": abs(vx), "meanXVelocity": abs(vx), "minDHW": -1,
                     "minTHW": -1, "minTTC": -1, "numLaneChanges": 0})
    pd.DataFrame(rows).to_csv(d / "01_tracks.csv", index=False, float_format="%.3f")
    pd.DataFrame(meta).to_csv(d / "01_tracksMeta.csv", index=False)
    pd.DataFrame([{"id": 1, "frameRate": 25, "locationId": 2, "speedLimit": -1, "month": "09.2017", "weekDay": "Tue",
                   "startTime": "08:38", "duration": 2.0, "totalDrivenDistance": 240.0, "totalDrivenTime": 8.0,
                   "numVehicles": 4, "numCars": 3, "numTrucks": 1, "upperLaneMarkings": "8.5;12.5;16.5",
                   "lowerLaneMarkings": "21.0;25.0;29.0"}]).to_csv(d / "01_recordingMeta.csv", index=False)


def commonroad() -> None:
    rng = np.random.default_rng(2)
    # a straight 3-lane road along +x, lanes 3.5 m wide; lanelet 1 rightmost (y in [0, 3.5]), 3 leftmost
    lanelets = []
    for lid, y in [(1, 0.0), (2, 3.5), (3, 7.0)]:
        adj = []
        if lid > 1:
            adj.append(f'    <adjacentRight ref="{lid - 1}" drivingDir="same"/>')
        if lid < 3:
            adj.append(f'    <adjacentLeft ref="{lid + 1}" drivingDir="same"/>')
        pts = lambda yy: "".join(f"<point><x>{x}</x><y>{yy}</y></point>" for x in (0.0, 200.0, 400.0))  # noqa: E731
        lanelets.append(f'  <lanelet id="{lid}">\n    <leftBound>{pts(y + 3.5)}</leftBound>\n'
                        f'    <rightBound>{pts(y)}</rightBound>\n' + "\n".join(adj) + "\n  </lanelet>")
    obstacles = []
    for oid, lane, x0, v in [(101, 0, 20.0, 20.0), (102, 0, 60.0, 15.0), (103, 2, 0.0, 25.0)]:
        states = []
        for k in range(41):
            x = x0 + v * k / 10
            vel = v + rng.normal(0, 0.3)
            # 103 uses the 2020a style interval values and rectangle centres
            if oid == 103:
                pos = (f"<position><rectangle><length>0.5</length><width>0.3</width><center><x>{x:.3f}</x>"
                       f"<y>{1.75 + 3.5 * lane:.3f}</y></center></rectangle></position>")
                vel_s = f"<velocity><intervalStart>{vel - 0.1:.3f}</intervalStart><intervalEnd>{vel + 0.1:.3f}</intervalEnd></velocity>"
            else:
                pos = f"<position><point><x>{x:.3f}</x><y>{1.75 + 3.5 * lane:.3f}</y></point></position>"
                vel_s = f"<velocity><exact>{vel:.3f}</exact></velocity>"
            body = f"{pos}<orientation><exact>0.0</exact></orientation><time><exact>{k}</exact></time>{vel_s}"
            states.append(("initialState", body) if k == 0 else ("state", body))
        traj = "".join(f"<state>{b}</state>" for tag, b in states[1:])
        tag = "dynamicObstacle" if oid == 103 else "obstacle"
        role = "" if oid == 103 else "<role>dynamic</role>"
        obstacles.append(f'  <{tag} id="{oid}">{role}<type>car</type><shape><rectangle><length>4.5</length>'
                         f'<width>1.8</width></rectangle></shape><initialState>{states[0][1]}</initialState>'
                         f'<trajectory>{traj}</trajectory></{tag}>')
    xml = ('<?xml version="1.0" encoding="UTF-8"?>\n<commonRoad timeStepSize="0.1" commonRoadVersion="2018b" '
           'benchmarkID="TEST_small">\n' + "\n".join(lanelets) + "\n" + "\n".join(obstacles) + "\n</commonRoad>\n")
    (HERE / "commonroad_small.xml").write_text(xml)


if __name__ == "__main__":
    ngsim()
    highd()
    commonroad()
