"""ExplorationEnv: 2D exploration with the Gymnasium API, on nbv_explore's simulator.

One step is one goal: the robot drives to the action (x, y), in metres in the map's frame, with its A* and DWA
navigation, scanning and mapping as it goes, until it gets there, gives the goal up (unreachable, or stalled), or
`max_step_time` simulated seconds pass. With `planner=NAME` a planner of the library chooses each step's goal
instead and the action is ignored (its answer is asked afresh at every step).

Observation (a dict):
    map        the robot's map, (rows, columns) uint8: 0 unknown, 1 free, 2 occupied; row 0 at the map's origin y.
               A read-only view of the simulator's own memory, not a copy: it changes as the episode goes on (copy it
               to keep it). map_info() gives its resolution and origin.
    crop       a crop_size x crop_size window of the same, centred on the robot's cell (a copy; off the map: 0).
    pose       (x, y, yaw) of the robot, float64.
    frontiers  the frontier cells (known free with an unknown 4-neighbour), (K, 2) int32 of (row, column).

Reward: the area newly seen in the step (m^2 of the observable area), unless `reward` is given: a function
reward(previous_info, info) -> float of the info dicts before and after the step.

terminated: nothing reachable is left to explore (no frontier within the navigation footprint's reach of the robot
on its map, the planners' own test), or, with a planner, the episode ended by its rules (its outcome is in the
info). truncated: the episode's time limit (the map's sidecar's, or `time_limit`) was reached.

Info: time_s, explored_m2 (the known cells of the observable area, walls seen included), coverage (over the
observable area), path_length_m, computation_s, decisions, failed_goals, pose, time_limit_s, ended, outcome
("running" until the episode ends), message, and step: how the step ended ("reached", "failed", "time_up",
"episode_ended").

The robot's map has a cell size of its own (0.05 m), laid over the world's bounds: on a world of another cell size,
or whose origin is not on that grid, its shape differs from the world's (map_info() gives it).

When gymnasium can be imported, ExplorationEnv is a gymnasium.Env and its spaces are gymnasium's; nothing requires it.
"""
import concurrent.futures
import os

import numpy as np

from . import _core, spaces

try:  # pragma: no cover - depends on what is installed
    import gymnasium as _gymnasium

    _EnvBase = _gymnasium.Env
except ImportError:  # pragma: no cover
    _EnvBase = object

_SEED_RANGE = 2**31 - 1


def _world(world, cell_size=None):
    if isinstance(world, _core.World):
        return world
    if not isinstance(world, (str, bytes, os.PathLike)):
        raise ValueError(
            "world must be a map file's path or a World, got %s (make a World of an array with "
            "world_from_array)" % type(world).__name__
        )
    return _core.load_world(os.fsdecode(world), cell_size=cell_size)


class ExplorationEnv(_EnvBase):
    metadata = {"render_modes": ["rgb_array"]}

    def __init__(
        self,
        world=None,
        planner=None,
        params=None,
        time_limit=None,
        max_step_time=30.0,
        crop_size=64,
        exact=False,
        reward=None,
        planner_time_limit=5.0,
        cell_size=None,
        render_mode=None,
        localization="exact",
    ):
        """
        world: a World, or a map file in any format (default: the bundled maze).
        planner: None (the actions are the goals) or a planner's name (nbv_explore.planners()) that chooses each
            step's goal instead; params: its OMPL parameters by name; planner_time_limit: the budget of one of its
            decisions (wall seconds).
        time_limit: simulated seconds per episode (default: the map's sidecar's, or 900).
        max_step_time: simulated seconds a step may last at most.
        crop_size: cells along each side of the observation's robot-centred crop.
        exact: exact sensing and motion instead of the realistic default.
        reward: None (the area newly seen, m^2) or a function reward(info_before, info_after) -> float.
        cell_size: the cell size (m) of a MovingAI or HouseExpo map file.
        render_mode: None or "rgb_array" (render() returns the picture).
        localization: "exact", "odometry" or "scan-matching": where the robot believes it is, builds its map and
            navigates from (the observation's pose is the believed one; collisions are with the true one).
        """
        if crop_size < 1:
            raise ValueError("crop_size must be at least 1 cell, got %r" % (crop_size,))
        if render_mode not in (None, "rgb_array"):
            raise ValueError("render_mode must be None or 'rgb_array', got %r" % (render_mode,))
        self.world = _world(world if world is not None else _core.default_map_path(), cell_size)
        self.render_mode = render_mode
        self._planner = planner
        self._crop_size = int(crop_size)
        self._reward = reward
        self._sim = _core.Simulation(
            self.world, planner or "", params, time_limit, exact, max_step_time, planner_time_limit, localization
        )
        self._rng = np.random.default_rng()
        self._info = None
        self._terminated = False
        self._sim.reset(1)  # to learn the map's geometry for the spaces
        self._geometry = self._sim.map_geometry()
        self._make_spaces()

    def _make_spaces(self):
        rows, columns = self._geometry["shape"]
        x0, y0 = self._geometry["origin"]
        resolution = self._geometry["resolution"]
        self.action_space = spaces.box(
            np.array([x0, y0]), np.array([x0 + columns * resolution, y0 + rows * resolution]), (2,), np.float64
        )
        cell = spaces.box(np.array([0, 0]), np.array([rows - 1, columns - 1]), (2,), np.int32)
        self.observation_space = spaces.dict_space(
            {
                "map": spaces.box(0, 2, (rows, columns), np.uint8),
                "crop": spaces.box(0, 2, (self._crop_size, self._crop_size), np.uint8),
                "pose": spaces.box(-np.inf, np.inf, (3,), np.float64),
                "frontiers": spaces.sequence(cell),
            }
        )

    def map_info(self):
        """The robot map's resolution (m), origin (x, y) of cell (0, 0)'s corner, shape (rows, columns), and the
        episode's observable area (m^2)."""
        return dict(self._geometry)

    def reset(self, seed=None, options=None):
        """Starts a new episode. A given seed seeds it as nbv_explore --seed does (and the environment's generator
        for later resets without one); options may hold "start": (x, y, yaw)."""
        if seed is not None:
            if not isinstance(seed, (int, np.integer)) or not 0 <= seed <= 2**32 - 1:
                raise ValueError("reset: seed must be a whole number from 0 to 2**32 - 1, got %r" % (seed,))
            self._rng = np.random.default_rng(seed)
            episode_seed = int(seed)
        else:
            episode_seed = int(self._rng.integers(1, _SEED_RANGE))
        unknown = set(options or {}) - {"start"}
        if unknown:
            raise ValueError("reset: unknown option %s (known: start)" % ", ".join(sorted(map(repr, unknown))))
        start = (options or {}).get("start")
        self._sim.reset(episode_seed, start)
        self._terminated = False
        self._geometry = self._sim.map_geometry()
        self._info = self._status("reset")
        return self._observation(), dict(self._info)

    def step(self, action):
        """Drives to the goal `action` (x, y) (ignored with a planner); returns (observation, reward, terminated,
        truncated, info)."""
        return self._finish_step(self._advance(action))

    # The two halves of a step: the simulation, and what Python makes of it.
    def _goal_of(self, action):
        """The step's goal (None with a planner); raises what a step refuses, before anything moves."""
        if self._info is None:
            raise RuntimeError("ExplorationEnv.step: call reset() first")
        if self._terminated:
            raise RuntimeError("ExplorationEnv.step: the episode has ended (nothing reachable is left); call reset()")
        if self._planner:
            return None
        try:
            goal = np.asarray(action, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            goal = None
        if goal is None or goal.shape != (2,) or not np.all(np.isfinite(goal)):
            raise ValueError(
                "ExplorationEnv.step: the action must be a goal (x, y) of two finite numbers, got %r" % (action,)
            )
        return (float(goal[0]), float(goal[1]))

    def _advance(self, action):
        return self._sim.step(self._goal_of(action))

    def _finish_step(self, step_end):
        previous, info = self._info, self._status(step_end)
        self._info = info
        reward = (
            self._reward(previous, info) if self._reward is not None else info["explored_m2"] - previous["explored_m2"]
        )
        truncated = info["outcome"] == "time_limit"
        terminated = info["outcome"] in ("exploration_complete", "collision", "planner_gave_up")
        if not terminated and not truncated and not self._planner and self._sim.nothing_reachable_left():
            terminated = self._terminated = True
            info["ended"] = True
            info["outcome"] = "exploration_complete"
            info["message"] = "no frontier is within reach of the robot"
        return self._observation(), float(reward), terminated, truncated, dict(info)

    def _status(self, step_end):
        info = self._sim.status()
        info["step"] = step_end
        return info

    def _observation(self):
        return {
            "map": self._sim.map_view(),
            "crop": self._sim.crop(self._crop_size),
            "pose": np.array(self._info["pose"], dtype=np.float64),
            "frontiers": self._sim.frontier_cells(),
        }

    def occupancy_grid(self):
        """The robot's map now in the ROS OccupancyGrid convention (int8: -1 unknown, 0 free, 100 occupied)."""
        return self._sim.occupancy_grid()

    def render(self):
        """With render_mode "rgb_array", an RGB picture of the robot's map (grey unknown, white free, black occupied,
        the robot red), row 0 at the top as images are; None without a render mode."""
        if self.render_mode is None:
            return None  # as Gymnasium's environments do without a render mode
        if self._info is None:
            raise RuntimeError("ExplorationEnv.render: call reset() first")
        palette = np.array([[128, 128, 128], [255, 255, 255], [0, 0, 0]], dtype=np.uint8)
        picture = palette[self._sim.map_view()]
        x, y, _ = self._info["pose"]
        x0, y0 = self._geometry["origin"]
        resolution = self._geometry["resolution"]
        row, column = int((y - y0) / resolution), int((x - x0) / resolution)
        radius = max(1, int(round(0.2 / resolution)))
        picture[max(0, row - radius) : row + radius + 1, max(0, column - radius) : column + radius + 1] = [220, 0, 0]
        return picture[::-1].copy()

    def close(self):
        pass


class VectorExplorationEnv:
    """Several ExplorationEnvs stepped at once, each step's simulation on its own thread without the GIL.

    `envs` is a list of ExplorationEnv, or of functions that make one. step(actions) takes one action per
    environment and returns (observations, rewards, terminated, truncated, infos): observations and infos as lists
    (the worlds' maps differ in size), the rest as numpy arrays. An environment whose episode ended is reset at once
    (seeded from its own generator): infos[i] is then the new episode's, with the ended episode's last observation and
    info in infos[i]["final_observation"] and infos[i]["final_info"], as Gymnasium's vector environments did before
    1.0.
    """

    def __init__(self, envs, threads=None):
        self.envs = [env() if callable(env) and not isinstance(env, ExplorationEnv) else env for env in envs]
        if not self.envs:
            raise ValueError("VectorExplorationEnv needs at least one environment")
        self.num_envs = len(self.envs)
        self._pool = concurrent.futures.ThreadPoolExecutor(
            max_workers=threads or min(self.num_envs, os.cpu_count() or 1)
        )

    def reset(self, seed=None, options=None):
        """Resets every environment (environment i with seed + i when a seed is given); returns (observations,
        infos), a list each."""
        results = [
            env.reset(seed=None if seed is None else seed + i, options=options) for i, env in enumerate(self.envs)
        ]
        return [observation for observation, _ in results], [info for _, info in results]

    def step(self, actions):
        """One step of every environment, environment i with actions[i]; returns (observations, rewards,
        terminated, truncated, infos). An environment whose episode ended is reset: its observation and info are
        the new episode's, the ended episode's last ones in info["final_observation"] and info["final_info"]."""
        if len(actions) != self.num_envs:
            raise ValueError(
                "VectorExplorationEnv.step: %d actions for %d environments" % (len(actions), self.num_envs)
            )
        for env, action in zip(self.envs, actions):  # refused before any environment moves
            env._goal_of(action)
        results = list(self._pool.map(self._step_one, self.envs, actions))
        observations = [observation for observation, *_ in results]
        rewards = np.array([reward for _, reward, *_ in results])
        terminated = np.array([done for _, _, done, _, _ in results])
        truncated = np.array([cut for _, _, _, cut, _ in results])
        return observations, rewards, terminated, truncated, [info for *_, info in results]

    @staticmethod
    def _step_one(env, action):
        """One environment's step, and its reset when the episode ended: on a worker thread, where the simulation
        and the map's passes run without the GIL."""
        observation, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            final_observation, final_info = observation, info
            observation, info = env.reset()
            info["final_observation"], info["final_info"] = final_observation, final_info
        return observation, reward, terminated, truncated, info

    def close(self):
        """Stops the worker threads and closes the environments."""
        self._pool.shutdown()
        for env in self.envs:
            env.close()


ExplorationEnv.__doc__ = "A robot with a laser exploring one world, a goal per step.\n" + __doc__
