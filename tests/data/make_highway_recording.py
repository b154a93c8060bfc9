"""Writes tests/data/highway_idm_small.parquet: every IDM/MOBIL vehicle of 3 highway-env episodes (40 s, 30
vehicles), once per second, half of them 'hurried' (target 30 m/s, 0.8 s time gap) and half 'calm' (22 m/s, 2 s),
the ego (style 'ego') driving IDLE as traffic -- ``bench/bench_real_recordings.py``'s recording, three episodes
instead of twelve. Run from the repository root: ``python tests/data/make_highway_recording.py``.
"""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))
sys.path.insert(0, str(HERE.parent.parent / "bench"))

from bench_real_recordings import record_highway_traffic  # noqa: E402

from drive_irl.schema import write_table  # noqa: E402

if __name__ == "__main__":
    write_table(record_highway_traffic(episodes=3, seed=0), HERE / "highway_idm_small.parquet")
