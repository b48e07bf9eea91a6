"""scripts/report.py gives a run one time to a share of the observable area in every table (run by ctest as
scripts.pytest): the log's exact time where the share is a logged threshold, else the progress interpolated."""
import os
import sqlite3
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import report  # noqa: E402

# Progress samples as report.progress_by_runid gives them: (time, explored, coverage, path, computation).
SERIES = [(60.0, 80.0, 0.80, 10.0, 1.0), (61.0, 90.0, 0.90, 12.0, 1.0), (62.0, 95.0, 0.95, 13.0, 1.0)]


def test_a_share_between_two_samples_is_interpolated():
    time, path, computation = report.first_reaching(SERIES, 0.85)
    assert (round(time, 6), round(path, 6), computation) == (60.5, 11.0, 1.0)


def test_a_share_met_by_a_sample_or_never_met():
    assert report.first_reaching(SERIES, 0.9) == (61.0, 12.0, 1.0)
    assert report.first_reaching(SERIES[:1], 0.5) == (60.0, 10.0, 1.0)
    assert report.first_reaching(SERIES, 0.99) is None


def test_a_logged_threshold_gives_the_logs_exact_time():
    db = sqlite3.connect(":memory:")
    db.execute(
        "CREATE TABLE runs (id INTEGER, reached_90pct INTEGER, time_to_90pct REAL, path_length_to_90pct REAL, "
        "computation_time_to_90pct REAL)"
    )
    db.execute("INSERT INTO runs VALUES (7, 1, 60.7, 11.9, 0.02), (8, 0, NULL, NULL, NULL)")
    experiment = {"percent": True, "thresholds": [50.0, 90.0]}
    assert report.reaching(db.cursor(), experiment, 7, SERIES, 0.9) == (60.7, 11.9, 0.02)
    assert report.reaching(db.cursor(), experiment, 8, SERIES, 0.9) is None
    in_square_metres = {"percent": False, "thresholds": [120.0, 240.0]}
    assert report.reaching(db.cursor(), in_square_metres, 7, SERIES, 0.9) == (61.0, 12.0, 1.0)


def test_every_team_a_sweep_can_run_has_a_name_of_its_own():
    names = {
        report.team_name("maze", robots, coordination, comm_range_m)
        for robots in (2, 4)
        for coordination in ("none", "reduce_utility", "assignment")
        for comm_range_m in (0, 10, 2.5)
    }
    assert len(names) == 2 * 3 * 3
    assert report.team_name("maze", 1, None, 0) == "maze"
    assert report.team_name("maze", 2, "reduce_utility", 0) == "maze_team2"  # as 0.6 named it
    assert report.team_name("maze", 4, "assignment", 2.5) == "maze_team4_assignment_2.5m"
