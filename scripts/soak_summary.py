#!/usr/bin/python3
"""Summarises a soak (scripts/soak.sh): the runs of an nbv_benchmark database over generated worlds.

usage: soak_summary.py DATABASE

Prints markdown: per planner, the runs, collisions, outcomes by kind, runs that ended "exploration_complete" below
90 % of the observable area (the ground truth's count of what the robot could see from where it can drive), and
runs that reached 90 % (coverage only grows, so the final coverage tells); then per world kind and resolution the
share of runs that reached 90 %; then every run that collided or ended complete below 90 %, by world and seed.
"""
import collections
import os
import sqlite3
import sys

TARGET = 0.9


def runs(cursor):
    return cursor.execute(
        "SELECT experiments.map, plannerConfigs.name, runs.seed, runs.outcome, runs.coverage, runs.failed_goals "
        "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "JOIN experiments ON runs.experimentid = experiments.id ORDER BY experiments.map, plannerConfigs.name, "
        "runs.seed"
    ).fetchall()


def world_family(map_path):
    """'office_003_50mm.yaml' -> ('office', '50mm')."""
    parts = os.path.splitext(os.path.basename(map_path))[0].split("_")
    return parts[0], parts[-1]


def percent(part, whole):
    return f"{100.0 * part / whole:.1f} %" if whole else "-"


def main():
    cursor = sqlite3.connect(sys.argv[1]).cursor()
    rows = [
        (path, planner.removeprefix("geometric_"), seed, outcome, coverage, failed)
        for path, planner, seed, outcome, coverage, failed in runs(cursor)
    ]
    worlds = {row[0] for row in rows}
    print(f"# Soak: {len(rows)} runs over {len(worlds)} worlds\n")
    print("| planner | runs | collisions | outcomes | complete below 90 % | reached 90 % | failed goals (mean) |")
    print("|---|---|---|---|---|---|---|")
    for planner in sorted({row[1] for row in rows}):
        mine = [row for row in rows if row[1] == planner]
        outcomes = collections.Counter(row[3] for row in mine)
        premature = sum(1 for row in mine if row[3] == "exploration_complete" and row[4] < TARGET)
        reached = sum(1 for row in mine if row[4] >= TARGET)
        failed = sum(row[5] for row in mine) / len(mine)
        print(
            f"| {planner} | {len(mine)} | {outcomes.get('collision', 0)} | "
            f"{', '.join(f'{k} {v}' for k, v in sorted(outcomes.items()))} | {premature} | "
            f"{reached} ({percent(reached, len(mine))}) | {failed:.1f} |"
        )

    print("\n| world kind | resolution | runs | reached 90 % |")
    print("|---|---|---|---|")
    by_family = collections.defaultdict(list)
    for row in rows:
        by_family[world_family(row[0])].append(row)
    for (kind, resolution), mine in sorted(by_family.items()):
        reached = sum(1 for row in mine if row[4] >= TARGET)
        print(f"| {kind} | {resolution} | {len(mine)} | {reached} ({percent(reached, len(mine))}) |")

    flagged = [row for row in rows if row[3] == "collision" or (row[3] == "exploration_complete" and row[4] < TARGET)]
    if flagged:
        print("\nRuns that collided or ended complete below 90 %:\n")
        for path, planner, seed, outcome, coverage, failed in flagged:
            print(
                f"- {os.path.basename(path)} {planner} seed {seed}: {outcome}, coverage {coverage:.3f}, "
                f"{failed} failed goals"
            )


if __name__ == "__main__":
    main()
