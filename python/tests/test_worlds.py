import os
import subprocess
import sys

import numpy as np
import pytest

import nbv_explore

REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def test_load_world_reads_the_map_and_its_sidecar(maze_world):
    assert maze_world.resolution == pytest.approx(0.05)
    assert maze_world.shape == maze_world.occupancy.shape
    assert maze_world.occupancy.dtype == np.int8
    assert set(np.unique(maze_world.occupancy)) == {0, 100}
    assert maze_world.defaults["start_pose"] == pytest.approx((1.25, 1.0, 0.0))
    assert maze_world.defaults["thresholds"] == {"unit": "m2", "values": [120.0, 240.0, 360.0]}
    rows, columns = maze_world.shape
    assert 0.5 * maze_world.free_area < maze_world.observable_area() <= rows * columns * maze_world.resolution**2


def test_occupancy_row_zero_lies_at_the_origin(rooms_world):
    walls, _ = __import__("conftest").two_rooms()
    assert np.array_equal(rooms_world.occupancy == 100, walls)
    assert rooms_world.origin == (0.0, 0.0)


def test_a_map_that_cannot_be_read_is_named(tmp_path):
    missing = tmp_path / "no_such_map.yaml"
    with pytest.raises(RuntimeError, match="no_such_map.yaml"):
        nbv_explore.load_world(str(missing))
    with pytest.raises(RuntimeError, match="unknown|format|extension"):
        nbv_explore.load_world(str(tmp_path / "map.xyz"))


def test_world_from_array_reads_the_occupancy_grid_convention():
    grid = np.array([[0, 25, 26], [-1, 100, 0]], dtype=np.int8)
    world = nbv_explore.world_from_array(grid, 0.1, origin=(2.0, -1.0))
    assert np.array_equal(world.occupancy, np.array([[0, 0, 100], [100, 100, 0]], dtype=np.int8))
    assert world.origin == (2.0, -1.0)


@pytest.mark.parametrize(
    "bad, message",
    [
        (dict(occupancy=np.zeros(5, dtype=np.int8), resolution=0.1), "2-D"),
        (dict(occupancy=np.full((4, 4), 25.9), resolution=0.1), "dtype"),
        (dict(occupancy=np.zeros((4, 4), dtype=np.int8), resolution=0.1, free_threshold=200), "free_threshold"),
        (dict(occupancy=np.zeros((4, 4), dtype=np.int8), resolution=0.1, time_limit=-1.0), "time_limit"),
        (
            dict(occupancy=np.zeros((2, 2), dtype=np.int8), resolution=0.1, start_pose=None, origin=(np.nan, 0.0)),
            "origin",
        ),
        (dict(occupancy=np.zeros((2, 2), dtype=np.int8), resolution=0.0), "resolution"),
        (dict(occupancy=np.zeros((0, 3), dtype=np.int8), resolution=0.1), "empty"),
        (dict(occupancy=np.zeros((2, 2), dtype=np.int8), resolution=0.1, start_pose=(1.0,)), "start_pose"),
    ],
)
def test_world_from_array_refuses_bad_input_by_name(bad, message):
    with pytest.raises(ValueError, match=message):
        nbv_explore.world_from_array(**bad)


def test_observable_area_needs_a_start_on_the_map(rooms_world):
    bare = nbv_explore.world_from_array(np.zeros((20, 20), dtype=bool), 0.1)
    with pytest.raises(ValueError, match="start"):
        bare.observable_area()
    with pytest.raises(RuntimeError, match="wall|outside"):
        rooms_world.observable_area(start=(0.05, 0.05))


def test_the_generated_family_is_the_one_generate_worlds_writes(tmp_path):
    subprocess.run(
        [
            sys.executable,
            os.path.join(REPO, "scripts", "generate_worlds.py"),
            str(tmp_path),
            "--count",
            "3",
            "--seed",
            "5",
            "--resolutions",
            "0.1",
        ],
        check=True,
        capture_output=True,
    )
    for index, name in enumerate(["office_000_100mm", "maze_001_100mm", "open_002_100mm"]):
        written = nbv_explore.load_world(str(tmp_path / (name + ".yaml")))
        made = nbv_explore.worlds.generated(index, seed=5, resolutions=(0.1,))
        assert np.array_equal(written.occupancy, made.occupancy), name


def test_generated_kind_checks_its_arguments():
    assert nbv_explore.worlds.generated_kind("maze", seed=3, resolution=0.1).free_area > 0.0
    with pytest.raises(ValueError, match="unknown world kind"):
        nbv_explore.worlds.generated_kind("castle")


def test_a_start_pose_in_a_wall_is_refused_with_the_world(rooms_world):
    walls = rooms_world.occupancy == 100
    with pytest.raises(RuntimeError, match="start_pose"):
        nbv_explore.world_from_array(walls, rooms_world.resolution, start_pose=(0.05, 0.05, 0.0))
