#!/usr/bin/env python3
"""What the Python module costs against the C++ tools, on the bundled maze (issue 23's targets).

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/python_speed.py build/bin/nbv_explore OUT [--repeats 3]

Writes OUT/python_speed.json and prints a table. Three figures, each the median of --repeats runs:
- run_episode against the executable: the wall time of nbv_explore (the process, writing its outputs) and of
  run_episode(..., out=DIR) (the call, writing the same outputs), same map, planner and seed.
- the environment's real-time factor (simulated over wall seconds) against the C++ episode's: ExplorationEnv with a
  planner choosing each step's goal (planner mode) and run_episode with the same planner; and, for the default use,
  a policy in Python that drives to a random frontier cell each step (goal mode).
- the vectorised form: steps per wall second of VectorExplorationEnv over 2 worlds on 2 threads against 1 thread.
Run it on an otherwise idle machine: the figures are wall times.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import nbv_explore

PLANNERS = ("nearest_frontier", "rrt_frontier")


def median_of(repeats, measure):
    return statistics.median(measure() for _ in range(repeats))


def executable_wall_s(tool, map_path, planner, seed):
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        subprocess.run(
            [tool, "--map", map_path, "--planner", planner, "--seed", str(seed), "--out", out],
            check=True,
            capture_output=True,
        )
        return time.perf_counter() - start


def run_episode_wall_s(map_path, planner, seed):
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        nbv_explore.run_episode(map_path, planner=planner, seed=seed, out=out)
        return time.perf_counter() - start


def episode_rtf(map_path, planner, seed):
    summary = nbv_explore.run_episode(map_path, planner=planner, seed=seed)
    return summary["simulated_time_s"] / summary["wall_time_s"]


def random_frontier(env, observation, rng):
    frontiers = observation["frontiers"]
    if len(frontiers) == 0:
        return observation["pose"][:2]
    row, column = frontiers[rng.integers(len(frontiers))]
    info = env.map_info()
    return (
        info["origin"][0] + (column + 0.5) * info["resolution"],
        info["origin"][1] + (row + 0.5) * info["resolution"],
    )


def env_rtf(map_path, seed, planner=None):
    """Simulated over wall seconds of one whole episode in the environment, the policy's time included."""
    env = nbv_explore.ExplorationEnv(map_path, planner=planner)
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    observation, info = env.reset(seed=seed)
    steps = 0
    while True:
        action = None if planner else random_frontier(env, observation, rng)
        observation, _, terminated, truncated, info = env.step(action)
        steps += 1
        if terminated or truncated:
            break
    return info["time_s"] / (time.perf_counter() - start), steps


def vector_steps_per_s(map_path, threads, steps):
    envs = nbv_explore.VectorExplorationEnv(
        [nbv_explore.ExplorationEnv(map_path, max_step_time=10.0) for _ in range(2)], threads=threads
    )
    rng = np.random.default_rng(1)
    observations, _ = envs.reset(seed=1)
    start = time.perf_counter()
    for _ in range(steps):
        actions = [random_frontier(env, observation, rng) for env, observation in zip(envs.envs, observations)]
        observations, *_ = envs.step(actions)
    elapsed = time.perf_counter() - start
    envs.close()
    return 2 * steps / elapsed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("nbv_explore")
    parser.add_argument("out_dir")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    map_path = nbv_explore.default_map_path()
    results = {"map": map_path, "seed": args.seed, "repeats": args.repeats, "version": nbv_explore.__version__}
    for planner in PLANNERS:
        tool = median_of(args.repeats, lambda: executable_wall_s(args.nbv_explore, map_path, planner, args.seed))
        module = median_of(args.repeats, lambda: run_episode_wall_s(map_path, planner, args.seed))
        cxx_rtf = median_of(args.repeats, lambda: episode_rtf(map_path, planner, args.seed))
        planner_env = median_of(args.repeats, lambda: env_rtf(map_path, args.seed, planner)[0])
        results[planner] = {
            "executable_wall_s": tool,
            "run_episode_wall_s": module,
            "run_episode_over_executable": module / tool,
            "episode_rtf": cxx_rtf,
            "env_rtf_planner_mode": planner_env,
            "env_over_episode": planner_env / cxx_rtf,
        }
    goal_mode = [env_rtf(map_path, args.seed + k) for k in range(args.repeats)]
    results["env_goal_mode"] = {
        "rtf": statistics.median(r for r, _ in goal_mode),
        "steps": [steps for _, steps in goal_mode],
    }
    one = median_of(args.repeats, lambda: vector_steps_per_s(map_path, 1, 60))
    two = median_of(args.repeats, lambda: vector_steps_per_s(map_path, 2, 60))
    results["vector"] = {"steps_per_s_1_thread": one, "steps_per_s_2_threads": two, "speedup": two / one}
    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, "python_speed.json"), "w") as out:
        json.dump(results, out, indent=2)
    print(table(results))
    with open(os.path.join(args.out_dir, "python_speed.md"), "w") as out:
        out.write(table(results) + "\n")


def table(results):
    """The figures of a run as a markdown table, with the issue's targets."""
    lines = ["| figure | nearest_frontier | rrt_frontier | target |", "|---|---|---|---|"]
    cells = lambda key, form: " | ".join(form % results[planner][key] for planner in PLANNERS)
    lines.append("| nbv_explore, wall time of the episode (s) | %s | |" % cells("executable_wall_s", "%.2f"))
    lines.append("| run_episode(out=...), wall time (s) | %s | |" % cells("run_episode_wall_s", "%.2f"))
    lines.append("| run_episode over nbv_explore | %s | at most 1.05 |" % cells("run_episode_over_executable", "%.3f"))
    lines.append("| C++ episode, real-time factor | %s | |" % cells("episode_rtf", "%.0f"))
    lines.append("| ExplorationEnv with the planner, real-time factor | %s | |" % cells("env_rtf_planner_mode", "%.0f"))
    lines.append("| environment over episode | %s | at least 0.8 |" % cells("env_over_episode", "%.2f"))
    lines.append("")
    lines.append(
        "ExplorationEnv with a random-frontier policy in Python (goal mode): %.0fx real time (episodes of %s "
        "steps). VectorExplorationEnv over 2 worlds: %.1f steps/s on 1 thread, %.1f on 2, **%.2fx** (target: "
        "at least 1.7x). Median of %d runs each, seed %d, nbv_explore %s."
        % (
            results["env_goal_mode"]["rtf"],
            ", ".join(map(str, results["env_goal_mode"]["steps"])),
            results["vector"]["steps_per_s_1_thread"],
            results["vector"]["steps_per_s_2_threads"],
            results["vector"]["speedup"],
            results["repeats"],
            results["seed"],
            results["version"],
        )
    )
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
