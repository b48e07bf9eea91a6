#!/usr/bin/env python3
"""Writes maps/maze_20x20.pgm and .yaml: the project's 20 x 20 m maze, designed after the paper's Gazebo maze.

The maze is a 9 x 9 grid of rooms with uneven column and row widths (corridors 1.7 to 2.5 m wide), carved by a
depth-first search from a fixed seed (long corridors and dead ends), then opened in a few places to add loops.
Interior walls are 0.10 m thick, the outer wall 0.15 m; one pixel is 0.05 m. Run it again to get the same files.
"""
import os
import random

RESOLUTION = 0.05
OUTER_WALL = 3  # pixels (0.15 m)
INNER_HALF_WALL = 1  # pixels each side of a room boundary (0.10 m in all)
COLUMN_WIDTHS_M = [2.5, 1.8, 2.4, 2.0, 2.6, 1.8, 2.4, 2.0, 2.5]
ROW_WIDTHS_M = [2.0, 2.5, 1.8, 2.4, 2.6, 1.8, 2.4, 2.5, 2.0]
SEED = 7
EXTRA_OPENINGS = 12
START_ROOM = (0, 0)


def boundaries(widths_m):
    edges = [0]
    for width in widths_m:
        edges.append(edges[-1] + round(width / RESOLUTION))
    return edges


def carve(columns, rows, rng):
    """Depth-first maze: returns the set of open walls, each a frozenset of two adjacent rooms."""
    open_walls = set()
    visited = {START_ROOM}
    stack = [START_ROOM]
    while stack:
        c, r = stack[-1]
        neighbours = [
            (c + dc, r + dr)
            for dc, dr in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= c + dc < columns and 0 <= r + dr < rows and (c + dc, r + dr) not in visited
        ]
        if not neighbours:
            stack.pop()
            continue
        nxt = rng.choice(neighbours)
        open_walls.add(frozenset(((c, r), nxt)))
        visited.add(nxt)
        stack.append(nxt)
    closed = [
        frozenset(((c, r), (c + dc, r + dr)))
        for c in range(columns)
        for r in range(rows)
        for dc, dr in ((1, 0), (0, 1))
        if c + dc < columns and r + dr < rows
    ]
    closed = [w for w in closed if w not in open_walls]
    for wall in rng.sample(closed, EXTRA_OPENINGS):
        open_walls.add(wall)
    return open_walls


def main():
    xs = boundaries(COLUMN_WIDTHS_M)
    ys = boundaries(ROW_WIDTHS_M)
    inside = xs[-1]
    assert inside == ys[-1] == 400
    size = inside + 2 * OUTER_WALL
    wall = [[False] * size for _ in range(size)]  # wall[y][x], y up

    def fill(x0, x1, y0, y1):
        for y in range(max(0, y0), min(size, y1)):
            for x in range(max(0, x0), min(size, x1)):
                wall[y][x] = True

    fill(0, size, 0, OUTER_WALL)
    fill(0, size, size - OUTER_WALL, size)
    fill(0, OUTER_WALL, 0, size)
    fill(size - OUTER_WALL, size, 0, size)

    columns, rows = len(COLUMN_WIDTHS_M), len(ROW_WIDTHS_M)
    open_walls = carve(columns, rows, random.Random(SEED))
    o = OUTER_WALL
    for c in range(columns):
        for r in range(rows):
            # wall to the east of room (c, r)
            if c + 1 < columns and frozenset(((c, r), (c + 1, r))) not in open_walls:
                x = o + xs[c + 1]
                fill(
                    x - INNER_HALF_WALL,
                    x + INNER_HALF_WALL,
                    o + ys[r] - INNER_HALF_WALL,
                    o + ys[r + 1] + INNER_HALF_WALL,
                )
            # wall to the north of room (c, r)
            if r + 1 < rows and frozenset(((c, r), (c, r + 1))) not in open_walls:
                y = o + ys[r + 1]
                fill(
                    o + xs[c] - INNER_HALF_WALL,
                    o + xs[c + 1] + INNER_HALF_WALL,
                    y - INNER_HALF_WALL,
                    y + INNER_HALF_WALL,
                )

    here = os.path.dirname(os.path.abspath(__file__))
    maps = os.path.join(here, "..", "maps")
    with open(os.path.join(maps, "maze_20x20.pgm"), "wb") as pgm:
        pgm.write(b"P5\n# nbv_explore maze_20x20, written by scripts/make_maze.py\n%d %d\n255\n" % (size, size))
        for y in reversed(range(size)):  # PGM row 0 is the top
            pgm.write(bytes(0 if wall[y][x] else 254 for x in range(size)))
    start_x = (xs[0] + xs[1]) / 2 * RESOLUTION
    start_y = (ys[0] + ys[1]) / 2 * RESOLUTION
    with open(os.path.join(maps, "maze_20x20.yaml"), "w") as yaml:
        yaml.write(
            "# 20 x 20 m maze after the paper's Gazebo maze; see maps/README.md. Written by scripts/make_maze.py.\n"
        )
        yaml.write("image: maze_20x20.pgm\n")
        yaml.write("mode: trinary\n")
        yaml.write("resolution: %.2f\n" % RESOLUTION)
        yaml.write("origin: [%.2f, %.2f, 0.0]\n" % (-o * RESOLUTION, -o * RESOLUTION))
        yaml.write("negate: 0\n")
        yaml.write("occupied_thresh: 0.65\n")
        yaml.write("free_thresh: 0.196\n")
        yaml.write("# nbv_explore sidecar keys (map_server ignores them):\n")
        yaml.write("start_pose: [%.2f, %.2f, 0.0]\n" % (start_x, start_y))
        yaml.write("coverage_thresholds_m2: [120, 240, 360]\n")


if __name__ == "__main__":
    main()
