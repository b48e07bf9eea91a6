#!/usr/bin/env python3
"""A sweep killed at random moments (SIGKILL: no chance to write anything) and resumed each time, then stopped once
by SIGTERM and resumed to its end, gives the logs an uninterrupted sweep gives, but for the wall-clock figures.

usage: resume_after_kills.py NBV_BENCHMARK OUT_DIR [KILLS]
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import time

benchmark, out = sys.argv[1], sys.argv[2]
kills = int(sys.argv[3]) if len(sys.argv) > 3 else 10
shutil.rmtree(out, ignore_errors=True)
sweep = ["--planners", "nearest_frontier,rrt_frontier", "--trials", "3", "--time-limit", "60", "-j", "2", "--quiet"]
WALL_CLOCK = ("computation time", "wall time")


def comparable(path):
    """The log's lines without the wall-clock ones: the header's date, command line and total time, and in each
    planner block the computation-time and wall-time columns of its runs and of its progress samples."""
    lines = open(path).read().split("\n")
    kept, columns, i = [], [], 0
    while i < len(lines):
        line = lines[i]
        if line.endswith("seconds spent to collect the data") or line.startswith("Starting at"):
            i += 1
        elif line == "<<<|" and i + 2 < len(lines) and "nbv_benchmark" in lines[i + 1]:
            i += 3  # the setup block: the command line
        elif line.endswith("properties for each run"):
            count = int(line.split()[0])
            columns = [name.rsplit(" ", 1)[0] for name in lines[i + 1 : i + 1 + count]]
            kept += lines[i : i + 1 + count]
            i += 1 + count
        elif line.endswith(" runs") and columns:
            count = int(line.split()[0])
            kept.append(line)
            for row in lines[i + 1 : i + 1 + count]:
                separator = "; " if "; " in row else ";"  # run rows, or a run's progress samples
                if separator == "; ":
                    kept.append("; ".join(v for v, c in zip(row.split("; "), columns) if not c.startswith(WALL_CLOCK)))
                else:
                    kept.append(
                        ";".join(
                            ",".join(v for v, c in zip(sample.split(","), columns) if not c.startswith(WALL_CLOCK))
                            for sample in row.split(";")
                        )
                    )
            columns = []
            i += 1 + count
        else:
            kept.append(line)
            i += 1
    return kept


def run(folder, *extra):
    return subprocess.run([benchmark] + sweep + ["--out", folder] + list(extra), capture_output=True, text=True)


whole = run(out + "/whole")
assert whole.returncode == 0, whole.stderr
expected = comparable(out + "/whole/maze_20x20.log")

rng = random.Random(7)
resumed = out + "/resumed"
journal = resumed + "/sweep.journal"
for k in range(kills):
    process = subprocess.Popen(
        [benchmark] + sweep + ["--out", resumed, "--resume"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
    )
    time.sleep(rng.uniform(0.5, 7.0))
    process.send_signal(signal.SIGKILL)
    process.wait()
    if os.path.exists(journal):  # a kill may come after the sweep ended
        refused = run(resumed)
        assert refused.returncode == 1 and "--resume" in refused.stderr, refused.stderr
recorded = sum(1 for _ in open(journal)) - 1 if os.path.exists(journal) else 6
# Once by SIGTERM: the logs of what finished, marked, and the journal kept.
process = subprocess.Popen(
    [benchmark] + sweep + ["--out", resumed, "--resume"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True
)
time.sleep(4.0)
process.send_signal(signal.SIGTERM)
stdout, _ = process.communicate()
assert process.returncode in (0, 128 + signal.SIGTERM), (process.returncode, stdout)
final = run(resumed, "--resume")
assert final.returncode == 0, final.stderr
assert not os.path.exists(journal), "a finished sweep leaves no journal"
got = comparable(resumed + "/maze_20x20.log")
assert got == expected, "\n".join(a + "\n   != " + b for a, b in zip(got, expected) if a != b)
print(
    "resumed after %d kills (%d trials journaled before the last), logs identical but for the wall clock"
    % (kills, recorded)
)
