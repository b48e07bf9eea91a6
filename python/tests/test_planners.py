import time

import numpy as np
import pytest

import nbv_explore


def known_left_half(walls, resolution):
    """The rooms' ground truth with only the left room (and its door) known: an OccupancyGrid array."""
    grid = np.where(walls, 100, 0).astype(np.int8)
    grid[:, grid.shape[1] // 2 + int(0.3 / resolution) :] = -1
    return grid


@pytest.fixture
def half_known():
    from conftest import two_rooms

    walls, resolution = two_rooms()
    return known_left_half(walls, resolution), resolution, walls


def test_planners_lists_every_planner_with_its_parameters():
    planners = {planner["name"]: planner for planner in nbv_explore.planners()}
    assert set(planners) == {"overshoot_rrt", "rh_nbv", "rrt_frontier", "nearest_frontier", "tour_nbv"}
    parameters = {p["name"]: p for p in planners["overshoot_rrt"]["parameters"]}
    assert "range" in parameters and parameters["lattice_fallback"]["range"] == "0,1"


@pytest.mark.parametrize("planner", ["overshoot_rrt", "rh_nbv", "rrt_frontier", "nearest_frontier", "tour_nbv"])
def test_next_best_view_keeps_the_contract(half_known, planner):
    grid, resolution, walls = half_known
    answer = nbv_explore.next_best_view(
        grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), planner=planner, seed=3, time_limit=1.0
    )
    assert answer["status"] == "goal", answer["message"]
    path = answer["path"]
    assert path.shape[1] == 3 and len(path) >= 2
    assert np.allclose(path[-1, :2], answer["goal"])
    assert np.linalg.norm(path[0, :2] - (1.0, 1.0)) < 0.2
    for x, y, _ in path:  # every state of the path stands on known free space, clear of the walls
        row, column = int(y / resolution), int(x / resolution)
        assert grid[row, column] == 0
        assert not walls[max(0, row - 3) : row + 4, max(0, column - 3) : column + 4].any()
    if answer["exact"]:  # an exact solution lies next to unknown space
        row, column = int(path[-1, 1] / resolution), int(path[-1, 0] / resolution)
        assert (grid[max(0, row - 10) : row + 11, max(0, column - 10) : column + 11] == -1).any()


def test_a_fully_known_map_is_complete(half_known):
    from conftest import two_rooms

    walls, resolution = two_rooms()
    grid = np.where(walls, 100, 0).astype(np.int8)
    answer = nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), planner="nearest_frontier")
    assert answer["status"] == "exploration_complete"
    assert answer["goal"] is None and answer["path"].shape == (0, 3) and not answer["exact"]


def test_the_planner_returns_within_its_time_limit(half_known):
    grid, resolution, _ = half_known
    start = time.monotonic()
    nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), planner="rh_nbv", time_limit=0.2)
    assert time.monotonic() - start < 2.0


def test_the_same_seed_gives_the_same_view(half_known):
    grid, resolution, _ = half_known
    ask = lambda: nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), seed=11)["goal"]
    assert ask() == ask()


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        (dict(planner="dijkstra"), ValueError, "dijkstra"),
        (dict(params={"no_such_parameter": "1"}), ValueError, "no_such_parameter"),
        (dict(params={"lattice_fallback": "2"}), ValueError, "lattice_fallback"),
        (dict(time_limit=0.0), ValueError, "time_limit"),
    ],
)
def test_next_best_view_refuses_bad_settings_by_name(half_known, kwargs, error, message):
    grid, resolution, _ = half_known
    with pytest.raises(error, match=message):
        nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), **kwargs)


def test_next_best_view_refuses_bad_maps(half_known):
    grid, resolution, _ = half_known
    with pytest.raises(ValueError, match="2-D"):
        nbv_explore.next_best_view(grid[0], resolution, (0.0, 0.0), (1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match="-1..100|value"):
        nbv_explore.next_best_view(np.full((10, 10), 101, dtype=np.int16), resolution, (0.0, 0.0), (0.2, 0.2, 0.0))
    with pytest.raises(ValueError, match="pose"):
        nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0,))
    with pytest.raises(ValueError, match="pose"):
        nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), None)
    with pytest.raises(ValueError, match="outside the map"):
        nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (50.0, 50.0, 0.0))
    with pytest.raises(ValueError, match="robot_radius"):
        nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), robot_radius=0.0)
    with pytest.raises(ValueError, match="seed"):
        nbv_explore.next_best_view(grid, resolution, (0.0, 0.0), (1.0, 1.0, 0.0), seed=-1)


def test_parameter_values_may_be_any_python_value(half_known):
    grid, resolution, _ = half_known
    answer = nbv_explore.next_best_view(
        grid.tolist(),
        resolution,
        (0.0, 0.0),
        (1.0, 1.0, 0.0),
        planner="overshoot_rrt",
        params={"lambda": 0.25, "lattice_fallback": True},
    )
    assert answer["status"] == "goal"
