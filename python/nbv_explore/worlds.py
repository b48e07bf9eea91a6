"""The generated world family from Python: the worlds scripts/generate_worlds.py writes, as World objects.

    >>> import nbv_explore
    >>> world = nbv_explore.worlds.generated(4, seed=1)          # the family's world 4, as generate_worlds.py writes it
    >>> world = nbv_explore.worlds.generated_kind("maze", seed=7)  # one maze drawn from seed 7
"""
import random

import numpy as np

from . import _core, world_family

KINDS = tuple(world_family.KINDS)


def _world_of(grid, name):
    walls = np.array([list(row) for row in grid.wall], dtype=bool)
    return _core.world_from_array(walls, grid.resolution, name=name)


def generated(index, seed=1, kinds=world_family.DEFAULT_KINDS, resolutions=world_family.DEFAULT_RESOLUTIONS):
    """World `index` of the family `scripts/generate_worlds.py OUT --seed SEED` writes (same kinds and resolutions):
    a World with no start pose (draw one from the episode's seed) and no time limit."""
    kind, resolution, grid = world_family.family_member(index, seed, tuple(kinds), tuple(resolutions))
    return _world_of(grid, "%s world %d at %g m, seed %d" % (kind, index, resolution, seed))


def generated_kind(kind, seed=1, resolution=0.05):
    """One world of `kind` ('office', 'maze' or 'open') drawn from `seed` at `resolution` (m)."""
    if kind not in world_family.KINDS:
        raise ValueError("unknown world kind '%s' (known: %s)" % (kind, ", ".join(KINDS)))
    if not 0.0 < resolution <= 1.0:
        raise ValueError("resolution must lie in (0, 1] m, got %r" % (resolution,))
    return _world_of(world_family.KINDS[kind](random.Random(seed), resolution), "%s world, seed %d" % (kind, seed))
