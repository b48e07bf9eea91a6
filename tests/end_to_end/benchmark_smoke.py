#!/usr/bin/env python3
"""End-to-end check of nbv_benchmark: its logs load with ompl_benchmark_statistics into the usual SQLite tables,
a trial's result does not depend on -j, and the shards of a sweep merge into the whole sweep.

usage: benchmark_smoke.py NBV_BENCHMARK REPORT_SCRIPT OUT_DIR MAPS_DIR
"""
import os
import shutil
import sqlite3
import subprocess
import sys

benchmark, report, out, maps = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
shutil.rmtree(out, ignore_errors=True)
common = ["--planners", "overshoot_rrt,nearest_frontier", "--trials", "2", "--time-limit", "40", "--quiet"]


def run(args):
    subprocess.run([benchmark] + common + args, check=True, stdout=subprocess.DEVNULL)


def load(logs, database, append=False):
    if not append and os.path.exists(database):
        os.remove(database)
    result = subprocess.run(
        ["ompl_benchmark_statistics"] + logs + ["-d", database] + (["-a"] if append else []),
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stderr
    assert "warn" not in (result.stdout + result.stderr).lower(), result.stdout + result.stderr
    return sqlite3.connect(database).cursor()


def runs(cursor):
    # Everything a trial decides, without the wall-clock columns.
    return sorted(
        cursor.execute(
            "SELECT plannerConfigs.name, seed, time, outcome, explored_area, path_length, decisions, time_to_120 "
            "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id"
        ).fetchall()
    )


run(["-j", "2", "--out", out + "/j2"])
c = load([out + "/j2/maze_20x20.log"], out + "/j2.db")
assert c.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 4
columns = {row[1] for row in c.execute("PRAGMA table_info(runs)")}
for column in [
    "seed",
    "explored_area",
    "coverage",
    "path_length",
    "computation_time",
    "time_to_120",
    "path_length_to_360",
    "average_speed_to_240",
    "reached_360",
]:
    assert column in columns, column
# The reference route, per run: the maze's start is its own, jittered per seed (realistic sensing), so the two seeds
# have one each, shared by both planners.
for column in [
    "reference_path_length_to_90pct",
    "reference_time_to_90pct",
    "reference_path_length_to_99pct",
    "reference_time_to_99pct",
]:
    assert column in columns, column
references = c.execute("SELECT DISTINCT reference_time_to_90pct, reference_time_to_99pct FROM runs").fetchall()
assert len(references) == 2 and all(0 < at_90 < at_99 for at_90, at_99 in references), references
progress_columns = {row[1] for row in c.execute("PRAGMA table_info(progress)")}
assert {"time", "explored_area", "coverage", "path_length", "computation_time"} <= progress_columns
# One sample per simulated second, from 0 s to 40 s, for each of the 4 runs.
assert c.execute("SELECT COUNT(*) FROM progress").fetchone()[0] == 4 * 41, c.execute(
    "SELECT COUNT(*) FROM progress"
).fetchone()
assert c.execute("SELECT COUNT(*) FROM plannerConfigs").fetchone()[0] == 2
whole = runs(c)

# The report step reads the database (Debian's Python, which has matplotlib).
subprocess.run(["/usr/bin/python3", report, out + "/j2.db", out + "/report"], check=True, stdout=subprocess.DEVNULL)
report_text = open(out + "/report/table2.md").read()
table, summary = report_text.split("## Across maps")
summary, localization = summary.split("## Localization and the map")
assert "occupied precision" in localization and localization.count("| maze_20x20 | exact |") == 2, localization
assert table.count("| overshoot_rrt |") == 3 and table.count("| nearest_frontier |") == 3, table
assert summary.count("| maze_20x20 |") == 2, summary
assert "time / reference" in summary and "Reference route" in table, report_text
outcomes = open(out + "/report/outcomes.md").read()
assert outcomes.count("| maze_20x20 | overshoot_rrt |") == 2 and "reference time to 90 %" in outcomes, outcomes
for figure in ["fig4_maze_20x20.png", "coverage_maze_20x20.png"]:
    assert os.path.getsize(os.path.join(out, "report", figure)) > 10000, figure

run(["-j", "1", "--out", out + "/j1"])
assert runs(load([out + "/j1/maze_20x20.log"], out + "/j1.db")) == whole, "results depend on -j"

run(["--shard", "1/2", "--out", out + "/shards"])
run(["--shard", "2/2", "--out", out + "/shards"])
load([out + "/shards/maze_20x20.shard1-of-2.log"], out + "/shards.db")
merged = load([out + "/shards/maze_20x20.shard2-of-2.log"], out + "/shards.db", append=True)
assert runs(merged) == whole, "the shards do not add up to the sweep"
# Several maps, each with its sidecar's time limit and relative thresholds, and a summary across them.
plan, depot = maps + "/houseexpo_room_0000.json", maps + "/tb3_world.yaml"
subprocess.run(
    [
        benchmark,
        "--maps",
        plan + "," + depot,
        "--planners",
        "nearest_frontier",
        "--trials",
        "1",
        "--quiet",
        "--out",
        out + "/maps",
    ],
    check=True,
    stdout=subprocess.DEVNULL,
)
c = load([out + "/maps/houseexpo_room_0000.log", out + "/maps/tb3_world.log"], out + "/maps.db")
assert sorted(c.execute("SELECT name, timelimit, threshold_unit FROM experiments").fetchall()) == [
    ("houseexpo_room_0000", 600.0, "percent"),
    ("tb3_world", 300.0, "percent"),
]
assert c.execute("SELECT COUNT(*) FROM runs WHERE reached_90pct = 1").fetchone()[0] == 2
subprocess.run(
    ["/usr/bin/python3", report, out + "/maps.db", out + "/maps_report"], check=True, stdout=subprocess.DEVNULL
)
summary = open(out + "/maps_report/table2.md").read().split("## Across maps")[1]
assert "| houseexpo_room_0000 | 600 s | nearest_frontier | 1 / 1 |" in summary, summary
assert "| tb3_world | 300 s | nearest_frontier | 1 / 1 |" in summary, summary
for figure in ["coverage_houseexpo_room_0000.png", "coverage_tb3_world.png"]:
    assert os.path.getsize(os.path.join(out, "maps_report", figure)) > 10000, figure
print("benchmark smoke test passed:", len(whole), "runs")
