"""Write ``motorway_slice_sumo.parquet``: the vehicles of ``collect sumo`` of the shipped motorway
(``scenarios/sumo/motorway``) that enter in 300-420 s (95 vehicles, 10,343 rows), the columns the fits read,
values rounded to 1 cm (cm/s), zstd. The acceptance test of the sampled fit on a passive SUMO recording.

    python tests/data/make_motorway_slice.py     # runs SUMO (about a minute), or reads runs/bench_real/motorway.parquet
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    from drive_irl.schema import read_table, write_table
    from drive_irl.sources.sumo import run_sumo

    cache = ROOT / "runs" / "bench_real" / "motorway.parquet"
    if cache.exists():
        df = read_table(cache)
    else:
        df = run_sumo(ROOT / "scenarios" / "sumo" / "motorway" / "motorway.sumocfg")
        write_table(df, cache)
    enter = df.groupby("vehicle")["t"].min()
    keep = enter[(enter >= 300) & (enter < 420)].index
    cols = ["episode", "vehicle", "t", "x", "y", "speed", "accel", "lane", "lanes", "edge", "gap", "leader_speed",
            "crashed", "action", "style"]
    sl = df[df["vehicle"].isin(keep)][cols].copy()
    for c in ("x", "y", "speed", "accel", "gap", "leader_speed"):
        sl[c] = sl[c].astype(float).round(2).astype("float32")
    sl.to_parquet(Path(__file__).with_name("motorway_slice_sumo.parquet"), compression="zstd",
                  compression_level=19, index=False)


if __name__ == "__main__":
    main()
