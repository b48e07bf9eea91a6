#!/usr/bin/env python3
"""What a soak of team sweeps found: per folder of nbv_benchmark logs, the outcomes of its runs, and every run that
touched something (a collision, with a wall or a teammate), ran out of time (robots that never came to rest: a
deadlock or a livelock), or said "complete" below 98 % coverage; the lowest coverage and the most yields.

    soak_check.py soak2 soak4 > soak.md

Reads the logs as they are written (no database needed). Exits 1 when a run touched something.
"""
import collections
import glob
import os
import re
import sys

RUN_COLUMNS = re.compile(r"^(\d+) properties for each run$")


def runs_of(log):
    """Every run of every planner block of an OMPL benchmark log, as {column: text}."""
    lines = open(log, encoding="utf-8").read().splitlines()
    for start in (i for i, line in enumerate(lines) if RUN_COLUMNS.match(line)):
        count = int(RUN_COLUMNS.match(lines[start]).group(1))
        columns = [line.rsplit(" ", 1)[0] for line in lines[start + 1 : start + 1 + count]]
        runs_at = start + 1 + count
        for line in lines[runs_at + 1 : runs_at + 1 + int(lines[runs_at].split()[0])]:
            yield dict(zip(columns, line.rstrip(";").split("; ")))


def main():
    touched = 0
    for folder in sys.argv[1:]:
        runs = [
            (os.path.basename(log), run)
            for log in sorted(glob.glob(os.path.join(folder, "*.log")))
            for run in runs_of(log)
        ]
        outcomes = collections.Counter(run["outcome"] for _, run in runs)
        print(f"## {folder}: {len(runs)} runs, " + ", ".join(f"{n} {o}" for o, n in sorted(outcomes.items())))
        print()
        for name, run in runs:
            coverage = float(run["coverage"])
            premature = run["outcome"] == "exploration_complete" and coverage < 0.98
            if run["outcome"] in ("collision", "time_limit") or premature:
                print(f"- {name}: {run['outcome']} at {run['time']} s, coverage {coverage:.3f}, yields {run['yields']}")
            touched += run["outcome"] == "collision"
        print(
            f"- lowest coverage {min(float(run['coverage']) for _, run in runs):.3f}, "
            f"most yields in a run {max(int(run['yields']) for _, run in runs)}"
        )
        print()
    sys.exit(1 if touched else 0)


if __name__ == "__main__":
    main()
