import json
import os
import subprocess
import time

import numpy as np
import pytest

import nbv_explore

WALL_TIME_KEYS = {"wall_time_s", "computation_s"}


def comparable(summary):
    """A summary without the wall-time figures, which differ from run to run."""
    out = {
        key: value
        for key, value in summary.items()
        if key not in WALL_TIME_KEYS
        and not isinstance(value, (np.ndarray, dict, list))
        or key in ("parameters", "sensing")
    }
    out["thresholds"] = [{k: v for k, v in t.items() if k != "computation_s"} for t in summary["thresholds"]]
    return out


def test_run_episode_returns_the_summary_and_its_logs(rooms_world):
    summary = nbv_explore.run_episode(rooms_world, planner="nearest_frontier", seed=2)
    assert summary["map"] == "two_rooms" and summary["planner"] == "nearest_frontier" and summary["seed"] == 2
    assert summary["outcome"] in ("exploration_complete", "time_limit", "planner_gave_up")
    assert summary["coverage"] > 0.9
    log = summary["coverage_log"]
    assert set(log) == {"time_s", "explored_m2", "coverage", "path_length_m", "computation_s"}
    assert np.all(np.diff(log["time_s"]) > 0) and log["coverage"][-1] == pytest.approx(summary["coverage"], abs=0.02)
    assert summary["trajectory"].shape[1] == 3 and summary["goals"].shape[1] == 2


def test_run_episode_is_what_nbv_explore_writes(tmp_path, maze_world):
    tool = os.environ.get("NBV_EXPLORE")
    if not tool:
        pytest.skip("NBV_EXPLORE (the nbv_explore executable) is not set; ctest sets it")
    subprocess.run(
        [
            tool,
            "--map",
            maze_world.path,
            "--planner",
            "rrt_frontier",
            "--seed",
            "3",
            "--time-limit",
            "60",
            "--out",
            str(tmp_path),
        ],
        check=True,
        capture_output=True,
    )
    written = json.loads((tmp_path / "summary.json").read_text())
    summary = nbv_explore.run_episode(maze_world.path, planner="rrt_frontier", seed=3, time_limit=60)
    mine = {key: value for key, value in summary.items() if key in written}
    assert comparable(mine) == comparable(written)


def test_a_world_object_and_its_file_give_the_same_episode(maze_world):
    from_file = nbv_explore.run_episode(maze_world.path, planner="overshoot_rrt", seed=4, time_limit=40)
    from_object = nbv_explore.run_episode(maze_world, planner="overshoot_rrt", seed=4, time_limit=40)
    assert comparable(from_file) == comparable(from_object)
    assert np.array_equal(from_file["trajectory"], from_object["trajectory"])


def test_run_episode_writes_the_tools_outputs(tmp_path, rooms_world):
    nbv_explore.run_episode(rooms_world, planner="nearest_frontier", time_limit=30, out=str(tmp_path / "run"))
    assert {"summary.json", "coverage.csv", "map.png", "map.bt"} <= set(os.listdir(tmp_path / "run"))


def test_run_episode_final_map_is_an_occupancy_grid(rooms_world):
    summary = nbv_explore.run_episode(rooms_world, planner="nearest_frontier", time_limit=30, exact=True)
    grid = summary["final_map"]
    assert grid.dtype == np.int8 and set(np.unique(grid)) <= {-1, 0, 100}
    known = np.count_nonzero(grid != -1) * summary["map_resolution"] ** 2
    assert known >= summary["explored_area_m2"] * 0.99


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        (dict(planner="dijkstra"), ValueError, "dijkstra"),
        (dict(params={"max_nodes": "-3"}), ValueError, "max_nodes|parameter"),
        (dict(start=(0.0, 0.0, 0.0)), RuntimeError, "start"),
        (dict(robots=0), ValueError, "robots"),
        (dict(robots=65), ValueError, "robots must be a whole number from 1 to 64"),
        (dict(robots=True), ValueError, "robots must be a whole number from 1 to 64, got True"),
        (dict(robots=2.0), ValueError, "got 2.0"),
        (dict(robots=2**70), ValueError, "robots must be a whole number"),
        (dict(robots=np.int64(65)), ValueError, "got 65"),
        (dict(comm_range=10.0), ValueError, "run_episode: comm_range is for a team: give robots=2 or more"),
        (dict(planner_time_limit=float("inf")), ValueError, "planner_time_limit must be a finite positive number"),
        (dict(robots=2, coordination="auction"), ValueError, "coordination"),
        (dict(robots=2, comm_range=-1.0), ValueError, "run_episode: comm_range must be 0"),
        (dict(robots=2, comm_range=float("inf")), ValueError, "finite positive number of metres, got inf"),
        (dict(seed=-1), ValueError, "seed"),
        (dict(cell_size=0.1), ValueError, "cell_size"),
        (dict(time_limit=-1.0), (ValueError, RuntimeError), "time"),
    ],
)
def test_run_episode_refuses_bad_settings_by_name(rooms_world, kwargs, error, message):
    with pytest.raises(error, match=message):
        nbv_explore.run_episode(rooms_world, **kwargs)


def test_run_episode_runs_a_team_on_one_map(rooms_world):
    # Any integer will do for the team's size, numpy's too.
    summary = nbv_explore.run_episode(
        rooms_world, planner="nearest_frontier", time_limit=20, robots=np.int64(2), exact=True
    )
    team = summary["team"]
    assert team["robots"] == 2 and team["coordination"] == "reduce_utility"
    assert len(team["per_robot"]) == 2 and len(summary["trajectories"]) == 2
    assert summary["outcome"] != "collision"
    first, second = summary["trajectories"]
    assert first.shape == second.shape and first.shape[1] == 3
    assert np.all(np.hypot(first[:, 0] - second[:, 0], first[:, 1] - second[:, 1]) >= 0.4)  # never touching
    assert sum(robot["coverage"] for robot in team["per_robot"]) >= summary["coverage"] - 1e-9


def test_run_episode_runs_a_team_on_maps_of_their_own(rooms_world):
    summary = nbv_explore.run_episode(
        rooms_world, planner="nearest_frontier", time_limit=20, robots=2, exact=True, comm_range=0.5
    )
    team = summary["team"]
    assert team["map_sharing"] == "comm_range" and team["comm_range_m"] == 0.5
    for robot in team["per_robot"]:  # 1 m apart, out of range: each knows what it saw, not more than the team
        assert robot["coverage"] - 1e-9 <= robot["map_coverage"] <= summary["coverage"] + 1e-9


def test_run_episode_starts_each_robot_of_a_team_where_it_is_told(rooms_world):
    starts = [(1.0, 1.0, 0.0), (1.0, 2.0, 1.5)]
    summary = nbv_explore.run_episode(
        rooms_world, planner="nearest_frontier", time_limit=5, robots=2, exact=True, start=starts
    )
    for trajectory, (x, y, yaw) in zip(summary["trajectories"], starts):
        assert tuple(trajectory[0]) == pytest.approx((x, y, yaw))
    with pytest.raises(ValueError, match="3 starts are given for a team of 2"):
        nbv_explore.run_episode(rooms_world, robots=2, start=starts + [(2.0, 1.0, 0.0)])
    with pytest.raises(ValueError, match=r"start\[1\]"):
        nbv_explore.run_episode(rooms_world, robots=2, start=[(1.0, 1.0, 0.0), (1.0,)])


def test_run_episode_releases_the_gil(rooms_world):
    import threading

    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    thread = threading.Thread(target=tick)
    thread.start()
    nbv_explore.run_episode(rooms_world, planner="nearest_frontier", time_limit=60)
    stop.set()
    thread.join()
    assert len(ticks) > 20


def test_run_benchmark_writes_the_logs_and_returns_the_runs(tmp_path, rooms_world, maze_world):
    result = nbv_explore.run_benchmark(
        [maze_world.path], planners=["nearest_frontier"], trials=2, time_limit=30, reference=False, out=str(tmp_path)
    )
    assert result["logs"] == [str(tmp_path / "maze_20x20.log")] and result["skipped"] == []
    assert (tmp_path / "maze_20x20.log").read_text().startswith("nbv_explore version")
    runs = result["runs"]
    assert [(run["planner"], run["seed"]) for run in runs] == [("nearest_frontier", 1), ("nearest_frontier", 2)]
    single = nbv_explore.run_episode(maze_world.path, planner="nearest_frontier", seed=2, time_limit=30)
    assert runs[1]["explored area"] == pytest.approx(single["explored_area_m2"], rel=1e-9)
    assert runs[1]["time"] == pytest.approx(30.0) and runs[1]["outcome"] == single["outcome"]


def test_run_benchmark_runs_teams(maze_world):
    result = nbv_explore.run_benchmark(
        [maze_world.path], planners=["nearest_frontier"], trials=1, time_limit=20, reference=False, robots=2
    )
    run = result["runs"][0]
    assert run["robot 1 coverage"] > 0 and run["overlap rate"] >= 0 and run["outcome"] != "collision"


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        (dict(maps=[]), ValueError, "map"),
        (dict(planners=["dijkstra"]), ValueError, "dijkstra"),
        (dict(trials=0), ValueError, "trials"),
        (dict(maps=["no_such_map.yaml"]), RuntimeError, "no_such_map.yaml"),
        (dict(shard=(3, 2)), ValueError, "shard"),
        (dict(planners=[]), ValueError, "planners"),
        (dict(time_limit=-1.0), ValueError, "time_limit"),
        (dict(robots=0), ValueError, "robots"),
        (dict(robots=False), ValueError, "run_benchmark: robots must be a whole number from 1 to 64, got False"),
        (dict(robots=2, coordination="auction"), ValueError, "coordination"),
        (dict(robots=2, comm_range=float("nan")), ValueError, "comm_range"),
        (dict(comm_range=10.0), ValueError, "run_benchmark: comm_range is for a team"),
        (dict(maps=[nbv_explore.world_from_array(np.zeros((20, 20), dtype=bool), 0.1)]), ValueError, "file"),
    ],
)
def test_run_benchmark_refuses_bad_settings_by_name(maze_world, kwargs, error, message):
    arguments = dict(maps=[maze_world.path], trials=1, time_limit=10, reference=False)
    arguments.update(kwargs)
    with pytest.raises(error, match=message):
        nbv_explore.run_benchmark(**arguments)


def test_run_episode_names_what_a_map_must_be(rooms_world):
    with pytest.raises(ValueError, match="world_from_array"):
        nbv_explore.run_episode(rooms_world.occupancy)


def test_run_benchmark_keeps_a_finished_sweeps_logs_unless_told(tmp_path, maze_world):
    arguments = dict(
        maps=[maze_world.path],
        planners=["nearest_frontier"],
        trials=1,
        time_limit=10,
        reference=False,
        out=str(tmp_path),
    )
    first = nbv_explore.run_benchmark(**arguments)
    assert not (tmp_path / "sweep.journal").exists()
    with pytest.raises(RuntimeError, match="earlier sweep"):
        nbv_explore.run_benchmark(**arguments)
    with pytest.raises(RuntimeError, match="nothing to resume"):
        nbv_explore.run_benchmark(resume=True, **arguments)
    again = nbv_explore.run_benchmark(overwrite=True, **arguments)
    assert again["runs"][0]["explored area"] == first["runs"][0]["explored area"]


def test_localization_error_costs_map_accuracy(maze_world):
    exact = nbv_explore.run_episode(maze_world, planner="nearest_frontier", seed=1, time_limit=120)
    drifting = nbv_explore.run_episode(
        maze_world, planner="nearest_frontier", seed=1, time_limit=120, localization="odometry"
    )
    assert exact["localization"] == "exact" and drifting["localization"] == "odometry"
    assert exact["pose_error"] == {"rmse_m": 0.0, "max_m": 0.0, "final_m": 0.0}
    assert drifting["pose_error"]["max_m"] >= drifting["pose_error"]["rmse_m"] > 0.0
    accuracy = exact["map_accuracy"]
    assert set(accuracy) == {"occupied_precision", "occupied_recall", "free_precision", "free_recall"}
    assert 0.0 < accuracy["occupied_precision"] <= 1.0 and accuracy["free_precision"] > 0.95
    with pytest.raises(ValueError, match="localization"):
        nbv_explore.run_episode(maze_world, localization="gps")
