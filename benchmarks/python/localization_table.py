#!/usr/bin/env python3
"""What localization costs: per localization mode and planner, the pose error, the map's accuracy, the outcomes and
the wall time, from the databases of sweeps that differ only in --localization.

    localization_table.py exact=exact.db odometry=odometry.db scan-matching=scan.db > table.md

Each DB is what ompl_benchmark_statistics makes of one sweep's logs. Cells read mean [min, max] over the trials.
"""
import sqlite3
import sys

COLUMNS = [
    ("pose_error_rmse", "pose error RMSE (m)", "%.3f"),
    ("pose_error_max", "largest pose error (m)", "%.3f"),
    ("occupied_precision", "occupied precision", "%.2f"),
    ("occupied_recall", "occupied recall", "%.2f"),
    ("free_precision", "free precision", "%.3f"),
    ("coverage", "final coverage", "%.3f"),
    ("wall_time", "wall time per trial (s)", "%.2f"),
]


def spread(values, form):
    return (form + " [" + form + ", " + form + "]") % (sum(values) / len(values), min(values), max(values))


def main():
    print("| localization | planner | trials | " + " | ".join(title for _, title, _ in COLUMNS) + " | collisions |")
    print("|---" * (len(COLUMNS) + 4) + "|")
    for argument in sys.argv[1:]:
        mode, path = argument.split("=", 1)
        cursor = sqlite3.connect(path).cursor()
        planners = [
            row[0]
            for row in cursor.execute(
                "SELECT DISTINCT plannerConfigs.name FROM runs JOIN "
                "plannerConfigs ON runs.plannerid = plannerConfigs.id"
            )
        ]
        for planner in planners:
            rows = cursor.execute(
                "SELECT %s, outcome FROM runs JOIN plannerConfigs ON runs.plannerid = "
                "plannerConfigs.id WHERE plannerConfigs.name = ?" % ", ".join(column for column, _, _ in COLUMNS),
                (planner,),
            ).fetchall()
            cells = [spread([row[i] for row in rows], form) for i, (_, _, form) in enumerate(COLUMNS)]
            collisions = sum(1 for row in rows if row[-1] == "collision")
            print(
                "| %s | %s | %d | %s | %d |"
                % (mode, planner.replace("geometric_", ""), len(rows), " | ".join(cells), collisions)
            )


if __name__ == "__main__":
    main()
