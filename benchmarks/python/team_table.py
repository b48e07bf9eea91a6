#!/usr/bin/env python3
"""What a team gains: per map, planner, team size, coordination and map sharing, the median time to each coverage
threshold and its ratio to one robot's and the collisions, from the databases of sweeps that differ only in
--robots, --coordination and --comm-range.

    team_table.py [--plot coverage.png] 1=one.db 2/none=two_none.db 2/reduce_utility=two.db \
        2/reduce_utility/10=two_10m.db ... > table.md

Each DB is what ompl_benchmark_statistics makes of one sweep's logs; the label before '=' names its team: robots,
coordination and, for maps of their own, the communication range in metres (the database says it too, and the
script checks that they agree). A threshold a trial did not reach counts as never:
the median of a team that mostly missed it is "never". The ratio is the team's median over one robot's, on the same
map and planner and the same seeds. With --plot, also draws the team's mean coverage over simulated time, one panel
per map and planner and a curve per team (a run that ended early keeps its last coverage).
"""
import argparse
import math
import os
import sqlite3
import statistics
import sys


def median(values):
    return statistics.median(values) if values else math.nan


def threshold_columns(cursor):
    columns = [row[1] for row in cursor.execute("PRAGMA table_info(runs)")]
    return [column[len("time_to_") :] for column in columns if column.startswith("time_to_")]


def rows_of(path):
    """(map, planner, robots, coordination, communication range in m or 0 for a shared map) -> {threshold: [times,
    inf when not reached]}, trials and collisions."""
    if not os.path.isfile(path):
        raise SystemExit(f"team_table.py: {path}: no such database (ompl_benchmark_statistics LOG -d DB makes one)")
    cursor = sqlite3.connect(f"file:{path}?mode=ro", uri=True).cursor()
    if not cursor.execute("SELECT name FROM sqlite_master WHERE name = 'experiments'").fetchall():
        raise SystemExit(f"team_table.py: {path} is not a benchmark database (it has no experiments table)")
    experiment_columns = {row[1] for row in cursor.execute("PRAGMA table_info(experiments)")}
    team = "robots, coordination" if "robots" in experiment_columns else "1, '-'"
    team += ", comm_range_m" if "comm_range_m" in experiment_columns else ", 0"  # 0.6.0's teams shared their map
    thresholds = threshold_columns(cursor)
    result = {}
    for experiment, name, robots, coordination, comm_range_m in cursor.execute(
        f"SELECT id, name, {team} FROM experiments"
    ).fetchall():
        for (planner,) in cursor.execute(
            "SELECT DISTINCT plannerConfigs.name FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
            "WHERE experimentid = ?",
            (experiment,),
        ).fetchall():
            selected = ", ".join(f"reached_{t}, time_to_{t}" for t in thresholds)
            progress = {}
            for runid, time, coverage in cursor.execute(
                "SELECT progress.runid, progress.time, progress.coverage FROM progress JOIN runs ON progress.runid = "
                "runs.id JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE runs.experimentid = ? AND "
                "plannerConfigs.name = ? ORDER BY progress.runid, progress.time",
                (experiment, planner),
            ):
                progress.setdefault(runid, []).append((time, coverage))
            runs = cursor.execute(
                f"SELECT seed, outcome, {selected} FROM runs JOIN plannerConfigs ON runs.plannerid = "
                "plannerConfigs.id WHERE experimentid = ? AND plannerConfigs.name = ?",
                (experiment, planner),
            ).fetchall()
            times = {
                t: [run[3 + 2 * i] if run[2 + 2 * i] else math.inf for run in runs] for i, t in enumerate(thresholds)
            }
            result[(name, planner, robots, coordination, comm_range_m or 0)] = {
                "times": times,
                "trials": len(runs),
                "collisions": sum(run[1] == "collision" for run in runs),
                "seeds": sorted(run[0] for run in runs),
                "progress": list(progress.values()),
            }
    return result


def sharing(comm_range_m):
    return f"own, {comm_range_m:g} m" if comm_range_m else "shared"


def mean_curve(series_list):
    """The mean coverage (%) per simulated second over runs of (time, coverage) samples, to the longest run's end."""
    end = int(max(series[-1][0] for series in series_list))
    grid = []
    for series in series_list:
        by_second = {int(round(time)): coverage for time, coverage in series}
        last, row = 0.0, []
        for second in range(end + 1):
            last = by_second.get(second, last)
            row.append(100.0 * last)
        grid.append(row)
    return list(range(end + 1)), [statistics.mean(column) for column in zip(*grid)]


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = sorted({(key[0], key[1]) for key in rows})
    figure, axes = plt.subplots(len(panels), 1, figsize=(8, 3.2 * len(panels)), squeeze=False)
    for axis, (name, planner) in zip(axes[:, 0], panels):
        for key in sorted(k for k in rows if (k[0], k[1]) == (name, planner)):
            row = rows[key]
            if not any(row["progress"]):
                continue
            seconds, means = mean_curve([series for series in row["progress"] if series])
            maps = f"own maps, {key[4]:g} m" if key[4] else "shared map"
            label = "1 robot" if key[2] == 1 else f"{key[2]} robots, {key[3]}, {maps}"
            axis.plot(seconds, means, label=f"{label} ({row['trials']} runs)")
        axis.set_title(f"{name}: {planner}")
        axis.set_xlabel("simulated time (s)")
        axis.set_ylabel("coverage (%)")
        axis.set_ylim(0, 101)
        axis.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def text(value, form="%.1f"):
    return "never" if math.isinf(value) else ("-" if math.isnan(value) else form % value)


def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plot", metavar="FILE.png", help="also draw each team's mean coverage over time")
    parser.add_argument(
        "teams", nargs="+", metavar="ROBOTS[/COORDINATION[/RANGE]]=DB", help="a sweep's database and its team"
    )
    arguments = parser.parse_args(argv)
    for team in arguments.teams:
        label, _, path = team.partition("=")
        if not path or not label.split("/")[0].isdigit() or len(label.split("/")) > 3:
            parser.error(f"'{team}' is not ROBOTS[/COORDINATION[/RANGE]]=DB, as 2/reduce_utility/10=two_10m.db")
    return arguments


def main(argv=None):
    arguments = parse_arguments(argv)
    rows = {}
    for argument in arguments.teams:
        label, _, path = argument.partition("=")
        for key, row in rows_of(path).items():
            expected = label.split("/")
            if (
                str(key[2]) != expected[0]
                or (len(expected) > 1 and key[3] != expected[1])
                or float(expected[2] if len(expected) > 2 else 0) != key[4]
            ):
                sys.exit(f"team_table.py: {path} holds a team of {key[2]} ({key[3]}, {sharing(key[4])}), not '{label}'")
            if key in rows:
                sys.exit(f"team_table.py: {path} holds the same team as a database before it ({label})")
            rows[key] = row
    for key, row in rows.items():
        alone = next((rows[k] for k in rows if k[:2] == key[:2] and k[2] == 1), None)
        if alone and alone["seeds"] != row["seeds"]:
            sys.exit(f"team_table.py: {key[0]}, {key[1]}: the team of {key[2]} ran other seeds than one robot")
    thresholds = sorted({t for row in rows.values() for t in row["times"]})
    header = " | ".join(f"median time to {t} (s) | {t} over 1 robot" for t in thresholds)
    print(f"| map | planner | robots | coordination | maps | trials | {header} | collisions |")
    print("|---" * (7 + 2 * len(thresholds)) + "|")
    for key in sorted(rows):
        name, planner, robots, coordination, comm_range_m = key
        row = rows[key]
        alone = next((rows[k] for k in rows if k[0] == name and k[1] == planner and k[2] == 1), None)
        cells = []
        for t in thresholds:
            team_median = median(row["times"].get(t, []))
            one_median = median(alone["times"].get(t, [])) if alone else math.nan
            ratio = team_median / one_median if alone and not math.isinf(one_median) else math.nan
            cells += [text(team_median), text(ratio, "%.2f")]
        print(
            f"| {name} | {planner} | {robots} | {coordination} | {sharing(comm_range_m) if robots > 1 else '-'} | {row['trials']} | "
            + " | ".join(cells)
            + f" | {row['collisions']} |"
        )
    if arguments.plot:
        plot(rows, arguments.plot)


if __name__ == "__main__":
    main()
