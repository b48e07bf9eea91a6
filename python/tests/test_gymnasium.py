"""With gymnasium importable, ExplorationEnv is a gymnasium.Env with gymnasium's spaces. Debian has no gymnasium, so
the test puts a stand-in of its interface first on the path, in a fresh interpreter."""
import os
import subprocess
import sys
import textwrap

STAND_IN = textwrap.dedent(
    """
    class Env:
        pass
"""
)
STAND_IN_SPACES = textwrap.dedent(
    """
    made = []
    class Box:
        def __init__(self, low, high, shape=None, dtype=None):
            made.append(("Box", shape))
            self.shape, self.dtype = shape, dtype
    class Sequence:
        def __init__(self, space, stack=False):
            made.append(("Sequence", stack))
    class Dict:
        def __init__(self, spaces):
            made.append(("Dict", tuple(spaces)))
            self.spaces = spaces
        def __getitem__(self, key):
            return self.spaces[key]
"""
)
CHECK = textwrap.dedent(
    """
    import gymnasium, gymnasium.spaces, nbv_explore
    env = nbv_explore.ExplorationEnv(nbv_explore.default_map_path(), crop_size=16)
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.observation_space, gymnasium.spaces.Dict)
    assert isinstance(env.action_space, gymnasium.spaces.Box)
    assert ("Sequence", True) in gymnasium.spaces.made
    assert ("Dict", ("map", "crop", "pose", "frontiers")) in gymnasium.spaces.made
    observation, info = env.reset(seed=1)
    print("gymnasium path:", type(env).__mro__[1].__module__, observation["crop"].shape)
"""
)


def test_the_environment_is_a_gymnasium_env_when_gymnasium_is_there(tmp_path):
    package = tmp_path / "gymnasium"
    package.mkdir()
    (package / "__init__.py").write_text(STAND_IN)
    (package / "spaces.py").write_text(STAND_IN_SPACES)
    path = os.pathsep.join([str(tmp_path)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
    run = subprocess.run(
        [sys.executable, "-c", CHECK],
        env=dict(os.environ, PYTHONPATH=path),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stderr
    assert "gymnasium path: gymnasium (16, 16)" in run.stdout
