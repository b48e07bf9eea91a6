"""nbv_explore from Python: the maps, the planners, the simulator and the environment.

    import nbv_explore
    world = nbv_explore.load_world(nbv_explore.default_map_path())  # any map file the tools read, with its sidecar
    summary = nbv_explore.run_episode(world, planner="nearest_frontier", seed=1, time_limit=300)
    answer = nbv_explore.next_best_view(occupancy, resolution, origin, pose)   # a planner on your own map
    env = nbv_explore.ExplorationEnv(world)                  # the Gymnasium API
    table = nbv_explore.run_benchmark([world.path], trials=5, out="logs")["runs"]

docs/python.md is the guide; help() on each name tells the rest.
"""
from ._core import (
    World,
    __version__,
    default_map_path,
    load_world,
    next_best_view,  # noqa: F401
    planners,
    run_benchmark,
    run_episode,
    world_from_array,
)
from . import worlds  # noqa: F401
from .env import ExplorationEnv, VectorExplorationEnv  # noqa: F401

__all__ = [
    "World",
    "__version__",
    "default_map_path",
    "load_world",
    "world_from_array",
    "planners",
    "next_best_view",
    "run_episode",
    "run_benchmark",
    "ExplorationEnv",
    "VectorExplorationEnv",
    "worlds",
]
