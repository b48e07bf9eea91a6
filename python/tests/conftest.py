"""Shared fixtures of the Python module's tests: small worlds that explore in well under a second."""
import numpy as np
import pytest

import nbv_explore


def two_rooms(resolution=0.05):
    """Two 3 m x 3 m rooms joined by a 0.8 m door, walls all round: (walls, resolution), True for a wall."""
    cells = int(round(6.4 / resolution)), int(round(3.4 / resolution))
    walls = np.zeros((cells[1], cells[0]), dtype=bool)
    thick = int(round(0.2 / resolution))
    walls[:thick, :] = walls[-thick:, :] = True
    walls[:, :thick] = walls[:, -thick:] = True
    middle = cells[0] // 2
    walls[:, middle - thick // 2 : middle + thick // 2] = True
    door = int(round(0.8 / resolution))
    centre = cells[1] // 2
    walls[centre - door // 2 : centre + door // 2, middle - thick // 2 : middle + thick // 2] = False
    return walls, resolution


@pytest.fixture(scope="session")
def rooms_world():
    walls, resolution = two_rooms()
    return nbv_explore.world_from_array(
        walls, resolution, start_pose=(1.0, 1.0, 0.0), time_limit=120.0, name="two_rooms"
    )


@pytest.fixture(scope="session")
def maze_world():
    return nbv_explore.load_world(nbv_explore.default_map_path())
