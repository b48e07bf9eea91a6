#!/usr/bin/env python3
"""Writes a family of generated worlds for testing exploration at scale, as map_server YAML + PGM with a sidecar.

    generate_worlds.py OUT_DIR [--count N] [--seed S] [--resolutions 0.03,0.05,0.1] [--kinds office,maze,open]
                       [--reference-tool build/bin/nbv_reference_route [--reference-seeds 1,2] [--reference-factor 4]]

World k is of kind kinds[k % len(kinds)] at resolution resolutions[(k // len(kinds)) % len(resolutions)], drawn
from Random(seed * 1000003 + k), so the same arguments always give the same files, and one world does not change
when the count does. The kinds:

- office: a corridor 1.2 to 2 m wide along the floor, rooms 2.8 to 5 m wide on both sides, each with a door of
  0.7 to 0.9 m to the corridor, some with a second door to the next room, and a few boxes of furniture.
- maze: a perfect maze (depth-first) with a few loops, on a lattice whose corridors are 0.6 to 2 m wide (one
  width per maze) between walls 0.1 to 0.2 m thick.
- open: a hall with no outer wall, free to the grid's edge, with boxes and wall segments as clutter.

Widths are free gaps between wall cells: a door of w metres is ceil(w / resolution) cells, never narrower than w.
Each world's sidecar (NAME.exploration.yaml) sets thresholds of 50 / 70 / 90 % of the observable area and a time
limit; starts are drawn from the trial's seed. OUT_DIR/worlds.txt lists the YAML files, one per line.

The time limit is what a world asks of a planner, so it should follow how long the world takes to explore, not its
floor area (a maze of narrow corridors takes far longer per square metre than a hall). With --reference-tool, it is
--reference-factor times the full-knowledge reference route's time to 90 % of the observable area (nbv_reference_route,
an upper bound on the optimum), from the start of the slowest of --reference-seeds: the seeds whose drawn starts the
trials will use (nbv_benchmark's trial k uses seed 1 + k). Without it, the limit is 2.5 simulated seconds per square
metre of free floor (300 to 1800 s).
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import subprocess

OUTER_WALL_M = 0.15
INNER_WALL_M = 0.1
SECONDS_PER_M2 = 2.5
TIME_LIMIT_RANGE_S = (300, 1800)


class Grid:
    """A wall grid in metres: row 0 at the bottom, every cell free until a box fills it."""

    def __init__(self, width_m, height_m, resolution):
        self.resolution = resolution
        self.width = int(math.ceil(width_m / resolution))
        self.height = int(math.ceil(height_m / resolution))
        self.wall = [bytearray(self.width) for _ in range(self.height)]

    def cells(self, metres):
        return int(math.ceil(metres / self.resolution - 1e-9))

    def fill(self, x0, y0, x1, y1, value=1):
        """Sets every cell whose centre lies in [x0, x1) x [y0, y1) (metres)."""
        first = lambda metres: int(math.ceil(metres / self.resolution - 0.5))  # first cell centre at or after
        self.fill_cells(first(x0), first(y0), first(x1), first(y1), value)

    def fill_cells(self, c0, r0, c1, r1, value=1):
        for row in range(max(0, r0), min(self.height, r1)):
            for column in range(max(0, c0), min(self.width, c1)):
                self.wall[row][column] = value

    def outer_wall(self):
        thickness = self.cells(OUTER_WALL_M)
        self.fill_cells(0, 0, self.width, thickness)
        self.fill_cells(0, self.height - thickness, self.width, self.height)
        self.fill_cells(0, 0, thickness, self.height)
        self.fill_cells(self.width - thickness, 0, self.width, self.height)

    def free_area_m2(self):
        free = sum(row.count(0) for row in self.wall)
        return free * self.resolution ** 2


def office(rng, resolution):
    grid = Grid(rng.uniform(14.0, 24.0), rng.uniform(10.0, 16.0), resolution)
    grid.outer_wall()
    wall, outer = grid.cells(INNER_WALL_M), grid.cells(OUTER_WALL_M)
    corridor = grid.cells(rng.uniform(1.2, 2.0))
    bottom = outer + (grid.height - 2 * outer - corridor) // 2  # first corridor row
    top = bottom + corridor
    # The corridor's two walls, then the rooms along each, wall by wall, with a door to the corridor each.
    grid.fill_cells(outer, bottom - wall, grid.width - outer, bottom)
    grid.fill_cells(outer, top, grid.width - outer, top + wall)
    for low, high, door_rows in ((outer, bottom - wall, (bottom - wall, bottom)), (top + wall, grid.height - outer,
                                                                                  (top, top + wall))):
        column = outer
        while column < grid.width - outer:
            room = grid.cells(rng.uniform(2.8, 5.0))
            end = min(column + room, grid.width - outer)
            if grid.width - outer - end < grid.cells(2.0):
                end = grid.width - outer  # no sliver of a room at the end
            door = grid.cells(rng.uniform(0.7, 0.9))
            door_at = rng.randint(column + 1, max(column + 1, end - door - 1))
            grid.fill_cells(door_at, door_rows[0], door_at + door, door_rows[1], 0)
            if end < grid.width - outer:
                grid.fill_cells(end, low, end + wall, high)
                if rng.random() < 0.3:  # a door to the next room
                    side_door = grid.cells(rng.uniform(0.7, 0.9))
                    at = rng.randint(low + 1, max(low + 1, high - side_door - 1))
                    grid.fill_cells(end, at, end + wall, at + side_door, 0)
            furnish(rng, grid, column + wall, low, end, high, door_at, door)
            column = end + wall
    return grid


def furnish(rng, grid, c0, r0, c1, r1, door_at, door):
    """Up to two boxes against the room's far side, clear of the door's columns."""
    for _ in range(rng.randint(0, 2)):
        w, h = grid.cells(rng.uniform(0.4, 1.0)), grid.cells(rng.uniform(0.4, 0.8))
        if c1 - c0 <= w + 2 or r1 - r0 <= 3 * h:
            continue
        column = rng.randint(c0, c1 - w)
        if column < door_at + door + grid.cells(0.8) and column + w > door_at - grid.cells(0.8):
            continue
        row = r0 if rng.random() < 0.5 else r1 - h
        grid.fill_cells(column, row, column + w, row + h)


def maze(rng, resolution):
    corridor_m = rng.uniform(0.6, 2.0)
    wall_m = rng.uniform(0.1, 0.2)
    columns, rows = rng.randint(4, 8), rng.randint(4, 8)
    corridor = int(math.ceil(corridor_m / resolution - 1e-9))
    wall = max(1, int(round(wall_m / resolution)))
    pitch = corridor + wall
    grid = Grid((columns * pitch + wall) * resolution, (rows * pitch + wall) * resolution, resolution)
    grid.fill_cells(0, 0, grid.width, grid.height)
    open_links = carve(columns, rows, rng)
    for c in range(columns):
        for r in range(rows):
            x, y = wall + c * pitch, wall + r * pitch
            grid.fill_cells(x, y, x + corridor, y + corridor, 0)
            if ((c, r), (c + 1, r)) in open_links:
                grid.fill_cells(x + corridor, y, x + pitch, y + corridor, 0)
            if ((c, r), (c, r + 1)) in open_links:
                grid.fill_cells(x, y + corridor, x + corridor, y + pitch, 0)
    return grid


def carve(columns, rows, rng):
    """Depth-first maze from room (0, 0) plus a loop per eight rooms: the open links, each as (room, east/north room)."""
    links, visited, stack = set(), {(0, 0)}, [(0, 0)]
    while stack:
        c, r = stack[-1]
        options = [(c + dc, r + dr) for dc, dr in ((1, 0), (-1, 0), (0, 1), (0, -1))
                   if 0 <= c + dc < columns and 0 <= r + dr < rows and (c + dc, r + dr) not in visited]
        if not options:
            stack.pop()
            continue
        nxt = rng.choice(options)
        links.add(tuple(sorted(((c, r), nxt))))
        visited.add(nxt)
        stack.append(nxt)
    closed = [((c, r), (c + dc, r + dr)) for c in range(columns) for r in range(rows) for dc, dr in ((1, 0), (0, 1))
              if c + dc < columns and r + dr < rows and ((c, r), (c + dc, r + dr)) not in links]
    links.update(rng.sample(closed, min(len(closed), columns * rows // 8)))
    return links


def open_hall(rng, resolution):
    grid = Grid(rng.uniform(10.0, 20.0), rng.uniform(8.0, 16.0), resolution)
    width_m, height_m = grid.width * resolution, grid.height * resolution
    for _ in range(rng.randint(5, 15)):
        w, h = rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5)
        x, y = rng.uniform(1.0, width_m - 1.0 - w), rng.uniform(1.0, height_m - 1.0 - h)
        grid.fill(x, y, x + w, y + h)
    for _ in range(rng.randint(1, 4)):  # wall segments, some of them running to the open edge
        x, y = rng.uniform(0.0, width_m), rng.uniform(0.0, height_m)
        length = rng.uniform(2.0, 6.0)
        if rng.random() < 0.5:
            grid.fill(x, y, min(width_m, x + length), y + INNER_WALL_M)
        else:
            grid.fill(x, y, x + INNER_WALL_M, min(height_m, y + length))
    return grid


KINDS = {"office": office, "maze": maze, "open": open_hall}


def write_world(grid, out_dir, name, description):
    """Writes the map_server pair and a sidecar whose time limit follows the free floor area."""
    with open(os.path.join(out_dir, name + ".pgm"), "wb") as pgm:
        pgm.write(b"P5\n# %s\n%d %d\n255\n" % (description.encode(), grid.width, grid.height))
        for row in reversed(grid.wall):  # PGM row 0 is the top
            pgm.write(bytes(0 if cell else 254 for cell in row))
    with open(os.path.join(out_dir, name + ".yaml"), "w") as yaml:
        yaml.write("# %s\nimage: %s.pgm\nmode: trinary\nresolution: %g\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (description, name, grid.resolution))
    time_limit = min(max(SECONDS_PER_M2 * grid.free_area_m2(), TIME_LIMIT_RANGE_S[0]), TIME_LIMIT_RANGE_S[1])
    write_sidecar(out_dir, name, description, round(time_limit),
                  "%g s per m^2 of free floor" % SECONDS_PER_M2)


def write_sidecar(out_dir, name, description, time_limit_s, rule):
    with open(os.path.join(out_dir, name + ".exploration.yaml"), "w") as sidecar:
        sidecar.write("# %s\n# time limit: %s\ncoverage_thresholds_percent: [50, 70, 90]\ntime_limit_s: %d\n" %
                      (description, rule, time_limit_s))


def reference_time_to_90(tool, yaml_path, seed):
    """The reference route's time (s) to 90 % of the observable area from the start drawn from `seed`."""
    run = subprocess.run([tool, "--map", yaml_path, "--seed", str(seed), "--json"], capture_output=True, text=True)
    if run.returncode != 0:
        raise SystemExit("generate_worlds: %s --map %s --seed %d failed: %s" %
                         (tool, yaml_path, seed, run.stderr.strip()))
    route = next(r for r in json.loads(run.stdout)["routes"] if abs(r["share"] - 0.9) < 1e-9)
    if not route["reached"]:
        raise SystemExit("generate_worlds: the reference route of %s from seed %d's start never sees 90 %% of its "
                         "observable area" % (yaml_path, seed))
    return route["time_to_share_s"]


def set_reference_time_limits(worlds, tool, seeds, factor, jobs):
    """Rewrites each world's sidecar: factor x the slowest of its seeds' reference times to 90 %."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        times = {(yaml_path, seed): pool.submit(reference_time_to_90, tool, yaml_path, seed)
                 for yaml_path, _, _ in worlds for seed in seeds}
    for yaml_path, name, description in worlds:
        slowest, seed = max((times[(yaml_path, s)].result(), s) for s in seeds)
        rule = "%g x %.1f s, the reference route's time to 90 %% from seed %d's start (nbv_reference_route)" % (
            factor, slowest, seed)
        write_sidecar(os.path.dirname(yaml_path), name, description, math.ceil(factor * slowest), rule)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir")
    parser.add_argument("--count", type=int, default=12)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--resolutions", default="0.03,0.05,0.1")
    parser.add_argument("--kinds", default="office,maze,open")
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
        kind = kinds[k % len(kinds)]
        resolution = resolutions[(k // len(kinds)) % len(resolutions)]
        grid = KINDS[kind](random.Random(args.seed * 1000003 + k), resolution)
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
