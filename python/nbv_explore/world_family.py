"""The generated world family: offices, mazes and open halls drawn from a seed.

World k of a family is of kind kinds[k % len(kinds)] at resolution resolutions[(k // len(kinds)) % len(resolutions)],
drawn from Random(seed * 1000003 + k), so the same arguments always give the same world, and one world does not change
when the count does. The kinds:

- office: a corridor 1.2 to 2 m wide along the floor, rooms 2.8 to 5 m wide on both sides, each with a door of
  0.7 to 0.9 m to the corridor, some with a second door to the next room, and a few boxes of furniture.
- maze: a perfect maze (depth-first) with a few loops, on a lattice whose corridors are 0.6 to 2 m wide (one
  width per maze) between walls 0.1 to 0.2 m thick.
- open: a hall with no outer wall, free to the grid's edge, with boxes and wall segments as clutter.

Widths are free gaps between wall cells: a door of w metres is ceil(w / resolution) cells, never narrower than w.

This file uses only the standard library: scripts/generate_worlds.py loads it by path to write the family as map
files, and nbv_explore.worlds makes World objects of it.
"""
import math
import random

DEFAULT_KINDS = ("office", "maze", "open")
DEFAULT_RESOLUTIONS = (0.03, 0.05, 0.1)

OUTER_WALL_M = 0.15
INNER_WALL_M = 0.1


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
        return free * self.resolution**2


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
    for low, high, door_rows in (
        (outer, bottom - wall, (bottom - wall, bottom)),
        (top + wall, grid.height - outer, (top, top + wall)),
    ):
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
        options = [
            (c + dc, r + dr)
            for dc, dr in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= c + dc < columns and 0 <= r + dr < rows and (c + dc, r + dr) not in visited
        ]
        if not options:
            stack.pop()
            continue
        nxt = rng.choice(options)
        links.add(tuple(sorted(((c, r), nxt))))
        visited.add(nxt)
        stack.append(nxt)
    closed = [
        ((c, r), (c + dc, r + dr))
        for c in range(columns)
        for r in range(rows)
        for dc, dr in ((1, 0), (0, 1))
        if c + dc < columns and r + dr < rows and ((c, r), (c + dc, r + dr)) not in links
    ]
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


def family_member(index, seed=1, kinds=DEFAULT_KINDS, resolutions=DEFAULT_RESOLUTIONS):
    """World `index` of the family drawn from `seed`: (kind, resolution, Grid)."""
    for kind in kinds:
        if kind not in KINDS:
            raise ValueError("unknown world kind '%s' (known: %s)" % (kind, ",".join(KINDS)))
    if index < 0 or not kinds or not resolutions or any(not 0.0 < r <= 1.0 for r in resolutions):
        raise ValueError("the index must be at least 0, and every resolution in (0, 1] m")
    kind = kinds[index % len(kinds)]
    resolution = resolutions[(index // len(kinds)) % len(resolutions)]
    return kind, resolution, KINDS[kind](random.Random(seed * 1000003 + index), resolution)
