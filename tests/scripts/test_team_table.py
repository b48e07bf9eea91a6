"""benchmarks/python/team_table.py: a team's median time over one robot's, per map, planner and team, from databases
shaped as ompl_benchmark_statistics makes them (run by ctest as scripts.pytest)."""
import os
import sqlite3
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "benchmarks", "python"))
import team_table  # noqa: E402


def sweep_database(path, robots, coordination, comm_range_m, times, seeds=(1, 2, 3)):
    """A database of one sweep of nearest_frontier on the maze, one run per seed reaching 360 m^2 at `times`."""
    db = sqlite3.connect(path)
    team = robots > 1
    db.execute(
        "CREATE TABLE experiments (id INTEGER, name TEXT"
        + (", robots INTEGER, coordination TEXT, comm_range_m REAL" if team else "")
        + ")"
    )
    db.execute(
        "INSERT INTO experiments VALUES (1, 'maze'" + (", ?, ?, ?)" if team else ")"),
        (robots, coordination, comm_range_m) if team else (),
    )
    db.execute("CREATE TABLE plannerConfigs (id INTEGER, name TEXT)")
    db.execute("INSERT INTO plannerConfigs VALUES (1, 'nearest_frontier')")
    db.execute(
        "CREATE TABLE runs (id INTEGER, experimentid INTEGER, plannerid INTEGER, seed INTEGER, outcome TEXT, "
        "reached_360 INTEGER, time_to_360 REAL)"
    )
    db.execute("CREATE TABLE progress (runid INTEGER, time REAL, coverage REAL)")
    for run, (seed, time) in enumerate(zip(seeds, times), start=1):
        db.execute("INSERT INTO runs VALUES (?, 1, 1, ?, 'exploration_complete', ?, ?)", (run, seed, time > 0, time))
        db.executemany("INSERT INTO progress VALUES (?, ?, ?)", [(run, 0.0, 0.05), (run, 10.0, 0.5)])
    db.commit()
    return str(path)


def test_a_teams_median_over_one_robots(tmp_path, capsys):
    one = sweep_database(tmp_path / "one.db", 1, None, 0, [100.0, 200.0, 300.0])
    two = sweep_database(tmp_path / "two.db", 2, "reduce_utility", 10.0, [50.0, 120.0, 0.0])  # one never reached
    team_table.main(["--plot", str(tmp_path / "coverage.png"), f"1={one}", f"2/reduce_utility/10={two}"])
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| maze")]
    assert rows[0].split(" | ")[4:7] == ["-", "3", "200.0"]
    cells = rows[1].split(" | ")
    assert cells[3:8] == ["reduce_utility", "own, 10 m", "3", "120.0", "0.60"]  # median of 50, 120, never
    assert os.path.getsize(tmp_path / "coverage.png") > 0


def test_refuses_a_label_that_says_another_team_and_other_seeds(tmp_path):
    one = sweep_database(tmp_path / "one.db", 1, None, 0, [100.0, 200.0, 300.0])
    two = sweep_database(tmp_path / "two.db", 2, "reduce_utility", 0.0, [50.0, 60.0, 70.0])
    with pytest.raises(SystemExit, match="not '2/none'"):
        team_table.main([f"1={one}", f"2/none={two}"])
    with pytest.raises(SystemExit, match="not '2/reduce_utility/10'"):
        team_table.main([f"1={one}", f"2/reduce_utility/10={two}"])
    other = sweep_database(tmp_path / "other.db", 2, "none", 0.0, [50.0, 60.0, 70.0], seeds=(4, 5, 6))
    with pytest.raises(SystemExit, match="other seeds"):
        team_table.main([f"1={one}", f"2/none={other}"])


def test_refuses_what_is_no_database(tmp_path):
    with pytest.raises(SystemExit, match="no such database"):
        team_table.main([f"1={tmp_path / 'typo.db'}"])
    assert not (tmp_path / "typo.db").exists()
    with pytest.raises(SystemExit):
        team_table.main([str(tmp_path / "x.db")])  # no label
