"""The guide's examples run as written: every python block of docs/python.md marked runnable."""
import os
import re
import subprocess
import sys

import pytest

GUIDE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "python.md")


def runnable_blocks():
    text = open(GUIDE).read()
    return re.findall(r"<!-- runnable -->\n```python\n(.*?)```", text, flags=re.S)


def test_the_guide_has_its_examples():
    assert len(runnable_blocks()) == 5


@pytest.mark.parametrize("index", range(len(runnable_blocks())))
def test_a_guide_example_runs(index, tmp_path):
    run = subprocess.run([sys.executable, "-c", runnable_blocks()[index]], cwd=tmp_path, capture_output=True,
                         text=True, timeout=240)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip()
