#!/usr/bin/env python3
"""Writes a family of generated worlds for testing exploration at scale, as map_server YAML + PGM with a sidecar.

    generate_worlds.py OUT_DIR [--count N] [--seed S] [--resolutions 0.03,0.05,0.1] [--kinds office,maze,open]
                       [--reference-tool build/bin/nbv_reference_route [--reference-seeds 1,2] [--reference-factor 4]]

World k is drawn as python/nbv_explore/world_family.py says (its docstring describes the kinds): the same
arguments always give the same files, and one world does not change when the count does. Each world's sidecar
(NAME.exploration.yaml) sets thresholds of 50 / 70 / 90 % of the observable area and a time limit; starts are drawn
from the trial's seed. OUT_DIR/worlds.txt lists the YAML files, one per line.

The time limit is what a world asks of a planner, so it should follow how long the world takes to explore, not its
floor area (a maze of narrow corridors takes far longer per square metre than a hall). With --reference-tool, it is
--reference-factor times the full-knowledge reference route's time to 90 % of the observable area (nbv_reference_route,
an upper bound on the optimum), from the start of the slowest of --reference-seeds: the seeds whose drawn starts the
trials will use (nbv_benchmark's trial k uses seed 1 + k). Without it, the limit is 2.5 simulated seconds per square
metre of free floor (300 to 1800 s).
"""
import argparse
import concurrent.futures
import importlib.util
import json
import math
import os
import subprocess


def _load_family():
    """The family's geometry, python/nbv_explore/world_family.py, loaded by path: it needs no compiled module."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "nbv_explore", "world_family.py")
    spec = importlib.util.spec_from_file_location("nbv_world_family", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


family = _load_family()
KINDS = family.KINDS
SECONDS_PER_M2 = 2.5
TIME_LIMIT_RANGE_S = (300, 1800)


def write_world(grid, out_dir, name, description):
    """Writes the map_server pair and a sidecar whose time limit follows the free floor area."""
    with open(os.path.join(out_dir, name + ".pgm"), "wb") as pgm:
        pgm.write(b"P5\n# %s\n%d %d\n255\n" % (description.encode(), grid.width, grid.height))
        for row in reversed(grid.wall):  # PGM row 0 is the top
            pgm.write(bytes(0 if cell else 254 for cell in row))
    with open(os.path.join(out_dir, name + ".yaml"), "w") as yaml:
        yaml.write(
            "# %s\nimage: %s.pgm\nmode: trinary\nresolution: %g\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (description, name, grid.resolution)
        )
    time_limit = min(max(SECONDS_PER_M2 * grid.free_area_m2(), TIME_LIMIT_RANGE_S[0]), TIME_LIMIT_RANGE_S[1])
    write_sidecar(out_dir, name, description, round(time_limit), "%g s per m^2 of free floor" % SECONDS_PER_M2)


def write_sidecar(out_dir, name, description, time_limit_s, rule):
    with open(os.path.join(out_dir, name + ".exploration.yaml"), "w") as sidecar:
        sidecar.write(
            "# %s\n# time limit: %s\ncoverage_thresholds_percent: [50, 70, 90]\ntime_limit_s: %d\n"
            % (description, rule, time_limit_s)
        )


def reference_time_to_90(tool, yaml_path, seed):
    """The reference route's time (s) to 90 % of the observable area from the start drawn from `seed`."""
    run = subprocess.run([tool, "--map", yaml_path, "--seed", str(seed), "--json"], capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit(
            "generate_worlds: %s --map %s --seed %d failed: %s" % (tool, yaml_path, seed, run.stderr.strip())
        )
    route = next(r for r in json.loads(run.stdout)["routes"] if abs(r["share"] - 0.9) < 1e-9)
    if not route["reached"]:
        raise SystemExit(
            "generate_worlds: the reference route of %s from seed %d's start never sees 90 %% of its "
            "observable area" % (yaml_path, seed)
        )
    return route["time_to_share_s"]


def set_reference_time_limits(worlds, tool, seeds, factor, jobs):
    """Rewrites each world's sidecar: factor x the slowest of its seeds' reference times to 90 %."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        times = {
            (yaml_path, seed): pool.submit(reference_time_to_90, tool, yaml_path, seed)
            for yaml_path, _, _ in worlds
            for seed in seeds
        }
    for yaml_path, name, description in worlds:
        slowest, seed = max((times[(yaml_path, s)].result(), s) for s in seeds)
        rule = "%g x %.1f s, the reference route's time to 90 %% from seed %d's start (nbv_reference_route)" % (
            factor,
            slowest,
            seed,
        )
        write_sidecar(os.path.dirname(yaml_path), name, description, math.ceil(factor * slowest), rule)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir")
    parser.add_argument("--count", type=int, default=12)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--resolutions", default=",".join("%g" % r for r in family.DEFAULT_RESOLUTIONS))
    parser.add_argument("--kinds", default=",".join(family.DEFAULT_KINDS))
    parser.add_argument("--reference-tool", help="nbv_reference_route: time limits from the reference route")
    parser.add_argument("--reference-seeds", default="1,2", help="seeds whose starts the trials use")
    parser.add_argument("--reference-factor", type=float, default=4.0)
    parser.add_argument("-j", "--jobs", type=int, default=os.cpu_count(), help="reference routes at once")
    args = parser.parse_args()
    resolutions = [float(value) for value in args.resolutions.split(",")]
    kinds = args.kinds.split(",")
    for kind in kinds:
        if kind not in KINDS:
            parser.error("unknown kind '%s' (known: %s)" % (kind, ",".join(KINDS)))
    if args.count < 1 or any(not 0.0 < r <= 1.0 for r in resolutions):
        parser.error("--count must be positive and every resolution in (0, 1] m")
    try:
        seeds = [int(seed) for seed in args.reference_seeds.split(",")]
    except ValueError:
        parser.error("--reference-seeds must be a list of integers, not '%s'" % args.reference_seeds)
    if args.reference_factor <= 0.0 or args.jobs < 1 or any(seed < 0 for seed in seeds):
        parser.error("--reference-factor and -j must be positive and every seed at least 0")
    if args.reference_tool and not os.access(args.reference_tool, os.X_OK):
        parser.error("--reference-tool %s is not an executable" % args.reference_tool)
    os.makedirs(args.out_dir, exist_ok=True)
    worlds = []  # (YAML path, name, description)
    for k in range(args.count):
        kind, resolution, grid = family.family_member(k, args.seed, kinds, resolutions)
        name = "%s_%03d_%dmm" % (kind, k, round(resolution * 1000))
        description = "%s world %d at %g m, generate_worlds.py --seed %d" % (kind, k, resolution, args.seed)
        write_world(grid, args.out_dir, name, description)
        worlds.append((os.path.join(os.path.abspath(args.out_dir), name + ".yaml"), name, description))
    if args.reference_tool:
        set_reference_time_limits(worlds, args.reference_tool, seeds, args.reference_factor, args.jobs)
    with open(os.path.join(args.out_dir, "worlds.txt"), "w") as index:
        index.write("".join(yaml_path + "\n" for yaml_path, _, _ in worlds))
    print("generate_worlds: %d worlds in %s" % (len(worlds), args.out_dir))


if __name__ == "__main__":
    main()
