#!/usr/bin/env python3
"""Writes the measured figures of the docs from the committed results, so that none of them is typed by hand.

Why: a figure typed into a page goes stale the day the code changes, and nothing notices (issue 25). So a page
marks each measured figure where it stands in its prose,

    <!-- figure: KEY -->TEXT<!-- /figure -->

and FIGURES below says, for each KEY, which committed file under benchmarks/results/ holds it (a Markdown table,
a Google Benchmark JSON, an OMPL benchmark log, a tool's text output, a SQLite database) and how TEXT is made from
it. Parameters and specifications (an 8 m laser, a 900 s limit) are not results and are not marked.

  scripts/doc_figures.py            rewrites every marked span of the pages with what the results say
  scripts/doc_figures.py --check    changes nothing; lists every span that disagrees and exits 1 if one does, or
                                    if a page names an unknown KEY or a KEY's result file is missing

The pages are README.md, docs/*.md, maps/README.md and benchmarks/README.md. Standard library only.
"""

import argparse
import glob
import gzip
import json
import os
import re
import sqlite3
import sys
from contextlib import closing
from functools import partial

SPAN = re.compile(r"<!-- figure: (?P<key>[^ ]+) -->(?P<text>.*?)<!-- /figure -->")
PAGES = ("README.md", "docs/*.md", "maps/README.md", "benchmarks/README.md")
RESULTS = "benchmarks/results"


class FigureError(Exception):
    """A figure that cannot be made: an unknown key, a missing result file, a row that is not there."""


# Reading the result files. Each takes the path of a file under benchmarks/results/.


def shown(path):
    """A result file's name as the messages give it: from benchmarks/results/ on."""
    return path[path.rfind(RESULTS) :] if RESULTS in path else path


def existing(path):
    if not os.path.isfile(path):
        raise FigureError(f"missing result file {shown(path)}")
    return path


def read_text(path):
    existing(path)
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as f:
        return f.read()


def markdown_table(path, after=""):
    """The rows, as dicts by column name, of the first table after the first line that contains `after`."""
    lines = read_text(path).splitlines()
    start = next((i for i, line in enumerate(lines) if after in line), None)
    if start is None:
        raise FigureError(f"{shown(path)}: no line with {after!r}")
    table = []
    for line in lines[start:]:
        if line.startswith("|"):
            table.append([cell.strip() for cell in line.strip().strip("|").split("|")])
        elif table:
            break
    if len(table) < 3:
        raise FigureError(f"{shown(path)}: no table after {after!r}")
    return [dict(zip(table[0], row)) for row in table[2:]]


def ompl_runs(path):
    """The runs of an OMPL benchmark log, as {planner: [{property: value}]}, values as the log writes them."""
    lines = read_text(path).splitlines()
    runs, planner = {}, None
    for i, line in enumerate(lines):
        if line.endswith(" common properties"):
            planner = lines[i - 1]
        match = re.fullmatch(r"(\d+) properties for each run", line)
        if match and planner:
            count = int(match.group(1))
            names = [name.rsplit(" ", 1)[0] for name in lines[i + 1 : i + 1 + count]]
            rows = int(lines[i + 1 + count].split()[0])
            values = [row.split(";") for row in lines[i + 2 + count : i + 2 + count + rows]]
            runs[planner] = [dict(zip(names, (v.strip() for v in row))) for row in values]
    return runs


def benchmark_times(path):
    """Google Benchmark JSON: {benchmark name: real time per iteration}."""
    return {b["name"]: b["real_time"] for b in json.loads(read_text(path))["benchmarks"]}


def query(path, sql):
    with closing(sqlite3.connect(f"file:{existing(path)}?mode=ro", uri=True)) as db:
        return db.execute(sql).fetchall()


# Writing figures.


def number(cell):
    """The leading number of a table cell such as '0.93 +- 0.21 [0.81, 1.05]', as written."""
    match = re.match(r"-?[\d.]+", cell)
    if not match:
        raise FigureError(f"no number in {cell!r}")
    return match.group(0)


def span(values, unit=""):
    """'a to b' (as written, smallest and largest), or 'a' when they are the same."""
    low, high = min(values, key=float), max(values, key=float)
    return (low if low == high else f"{low} to {high}") + unit


def count_or_none(n, total=None):
    if n == 0:
        return "none"
    return f"{n} of {total}" if total else str(n)


# The figures, one function each. `root` is the source tree.

TABLE2_COLUMNS = ("successful iterations", "path length", "execution time", "computation time", "average speed")


def table2(root, table, planner, area, columns=TABLE2_COLUMNS):
    """Cells of the maze's Table II row, mean +- std without the interval, joined as table cells."""
    for row in markdown_table(os.path.join(root, RESULTS, table), "### maze_20x20"):
        if row["method"] == planner and row["covered area"] == f"{area} m^2":
            return " | ".join(re.sub(r" \[.*\]$", "", row[c]) for c in columns)
    raise FigureError(f"{table}: no row {planner} {area} m^2")


def across_maps(root, table, map_name, column, planner=None):
    rows = markdown_table(os.path.join(root, RESULTS, table), "## Across maps")
    return [row[column] for row in rows if row["map"] == map_name and planner in (None, row["method"])]


def time_ratio_range(root, table, map_name):
    return span([number(cell) for cell in across_maps(root, table, map_name, "time / reference")])


def reached(root, table, map_name, planners, with_total):
    counts = [cell.split(" / ") for p in planners for cell in across_maps(root, table, map_name, "reached", p)]
    return count_or_none(sum(int(n) for n, _ in counts), int(counts[0][1]) if with_total else None)


def localization(root, mode, column, planners, places, unit, of="mean"):
    """The range over planners of a column's mean in a localization mode's benchmark log, or with of="max" the
    largest trial of any of them ('%': the fraction in percent)."""
    runs = ompl_runs(os.path.join(root, RESULTS, "2026-12-25-localization", mode, "maze_20x20.log"))
    scale = 100 if unit == " %" else 1
    values = []
    for planner in planners:
        column_values = [float(run[column.replace("_", " ")]) for run in runs[planner]]
        value = max(column_values) if of == "max" else sum(column_values) / len(column_values)
        values.append(f"{value * scale:.{places}f}")
    return (max(values, key=float) + unit) if of == "max" else span(values, unit)


def gave_up(root, log, planner, with_coverage):
    runs = ompl_runs(os.path.join(root, RESULTS, log))[planner]
    given_up = [run for run in runs if run["outcome"] == "planner_gave_up"]
    text = count_or_none(len(given_up), len(runs) if with_coverage else None)
    if with_coverage and given_up:
        text += " runs at " + span([f"{100 * float(run['coverage']):.0f}" for run in given_up], " %")
    return text


def final_coverage(root, log, planner):
    runs = ompl_runs(os.path.join(root, RESULTS, log))[planner]
    return span([f"{100 * float(run['coverage']):.0f}" for run in runs], " %")


def real_time_factor(root, log, planner):
    runs = ompl_runs(os.path.join(root, RESULTS, log))[planner]
    return span([f"{float(run['time']) / float(run['wall time']):.0f}" for run in runs], "x")


def wall_time(root, log, planner):
    runs = ompl_runs(os.path.join(root, RESULTS, log))[planner]
    return span([f"{float(run['wall time']):.1f}" for run in runs], " s")


def scan_ratio(root, ours, other, places):
    times = benchmark_times(os.path.join(root, RESULTS, "2026-12-25-scan-integration", "scan_integration.json"))
    return f"{times[ours] / times[other]:.{places}f}x"


def map_load(root, map_file, field):
    """From map_load_benchmark's output: 'free', 'observable' (m^2), 'both' (the two as table cells), 'total'."""
    text = read_text(os.path.join(root, RESULTS, "2026-12-25-map-load", "map_load_benchmark.txt"))
    match = re.search(
        rf"^maps/{re.escape(map_file)}\n.*?([\d.]+) m\^2 free, observable ([\d.]+) m\^2\n.*total ([\d.]+) ms",
        text,
        re.M,
    )
    if not match:
        raise FigureError(f"map_load_benchmark.txt: no map {map_file}")
    free, observable, total = match.groups()
    return {
        "free": f"{free} m^2",
        "observable": f"{observable} m^2",
        "both": f"{free} m^2 | {observable} m^2",
        "total": f"{total} ms",
    }[field]


def tour_development(root, variant, what):
    """development/table.txt: a variant's median ratio to the reference at 90 %, or the maps where it missed 90 %."""
    lines = read_text(os.path.join(root, RESULTS, "2026-12-24-tour", "development", "table.txt")).splitlines()
    column = lines[0].split()[1:].index(variant)
    ratios = {line.split()[0]: re.findall(r"r +(\S+) r +(\S+)", line)[column][0] for line in lines[1:]}
    if what == "median":
        return ratios.pop("median") + "x"
    maps = [name for name in ratios if name != "median"]
    return f"{sum(ratios[m] == 'inf' for m in maps)} of the {len(maps)}"


def team_ratio(root, planner, robots, coordination, threshold="360"):
    """A team's median time to a threshold over one robot's, on the maze (benchmarks/python/team_table.py)."""
    rows = markdown_table(os.path.join(root, RESULTS, "2026-12-25-teams", "table.md"))
    for row in rows:
        if (row["planner"], row["robots"], row["coordination"]) == (planner, str(robots), coordination):
            return row[f"{threshold} over 1 robot"]
    raise FigureError(f"2026-12-25-teams/table.md: no row for {planner}, {robots} robots, {coordination}")


def team_map_ratio(root, map_name, planner, robots, coordination, maps, threshold, folder):
    """A team's median time to a threshold over one robot's, on a bundled map (FOLDER/MAP.md)."""
    table = os.path.join(RESULTS, folder, f"{map_name}.md")
    for row in markdown_table(os.path.join(root, table)):
        if (row["planner"], row["robots"], row["coordination"], row["maps"]) == (
            planner,
            str(robots),
            coordination,
            maps,
        ):
            return row[f"{threshold} over 1 robot"]
    raise FigureError(f"{table}: no row for {planner}, {robots} robots, {coordination}, {maps} maps")


def team_speed(root, planner, robots):
    """The real-time factor of one episode of a team (2026-12-25-team-speed/speed.txt: 1, 2 and 4 robots per
    planner)."""
    path = os.path.join(root, RESULTS, "2026-12-25-team-speed", "speed.txt")
    runs = [
        (float(simulated), float(wall))
        for name, simulated, wall in re.findall(
            r"^(\S+) on .* after ([\d.]+) s simulated \(([\d.]+) s wall\)", read_text(path), re.M
        )
        if name == planner
    ]
    if len(runs) != 3:
        raise FigureError(f"{shown(path)}: {len(runs)} episodes of {planner}, not 3 (1, 2 and 4 robots)")
    simulated, wall = runs[(1, 2, 4).index(robots)]
    return f"{simulated / wall:.0f}x"


def tour_cost(root, planner, mode):
    rows = markdown_table(os.path.join(root, RESULTS, "2026-12-24-tour", "README.md"), "## Cost")
    return next(row[mode] for row in rows if row["planner"] == planner)


REALISTIC_MAZE = "2026-12-21-realistic/maze/table2.md"
EXACT_MAPS = "2026-12-21-maps/table2.md"
REALISTIC_MAPS = "2026-12-21-realistic/maps/table2.md"
WAYBACK_WILLOW = "2026-12-24-wayback/willow/table2.md"
WAYBACK_WILLOW_LOG = "2026-12-24-wayback/willow/willow-full.log.gz"
TREE_PLANNERS = ("overshoot_rrt", "rh_nbv")
OLDER_PLANNERS = ("overshoot_rrt", "rh_nbv", "rrt_frontier", "nearest_frontier")

# The folder of the teams on the bundled maps, and the planners it ran there.
TEAM_MAPS = "2026-12-25-team-maps"
THREE_PLANNERS = ("nearest_frontier", "tour_nbv", "overshoot_rrt")
# The teams of benchmarks/results/2026-12-25-team-maps: (coordination, maps as its tables say, the figure's label).
TEAMS_WITH_ASSIGNMENT = (
    ("reduce_utility", "shared", "shared"),
    ("reduce_utility", "own, 10 m", "10m"),
    ("assignment", "shared", "shared"),
)

FIGURES = {
    **{
        f"maze-realistic.overshoot_rrt.{area}": partial(
            table2, table=REALISTIC_MAZE, planner="overshoot_rrt", area=area
        )
        for area in (120, 240, 360)
    },
    "maze-realistic.overshoot_rrt.360.successes": partial(
        table2, table=REALISTIC_MAZE, planner="overshoot_rrt", area=360, columns=("successful iterations",)
    ),
    "tb3.time-ratio-90.exact": partial(time_ratio_range, table=EXACT_MAPS, map_name="tb3_world"),
    "tb3.time-ratio-90.realistic": partial(time_ratio_range, table=REALISTIC_MAPS, map_name="tb3_world"),
    "willow-0.4.reached-90.rrt_frontier": partial(
        reached, table=WAYBACK_WILLOW, map_name="willow-full", planners=("rrt_frontier",), with_total=True
    ),
    "willow-0.4.reached-90.nearest_frontier": partial(
        reached, table=WAYBACK_WILLOW, map_name="willow-full", planners=("nearest_frontier",), with_total=False
    ),
    "willow-0.4.reached-90.tree-planners": partial(
        reached, table=WAYBACK_WILLOW, map_name="willow-full", planners=TREE_PLANNERS, with_total=False
    ),
    "willow-exact.overshoot_rrt.gave-up": partial(
        gave_up, log="2026-12-21-maps/willow-full.log.gz", planner="overshoot_rrt", with_coverage=True
    ),
    "willow-0.3.overshoot_rrt.gave-up": partial(
        gave_up, log="2026-12-21-realistic/maps/willow-full.log.gz", planner="overshoot_rrt", with_coverage=False
    ),
    "willow-0.4.overshoot_rrt.gave-up": partial(
        gave_up, log=WAYBACK_WILLOW_LOG, planner="overshoot_rrt", with_coverage=False
    ),
    "willow-0.4.overshoot_rrt.final-coverage": partial(final_coverage, log=WAYBACK_WILLOW_LOG, planner="overshoot_rrt"),
    "willow-0.4.overshoot_rrt.real-time": partial(real_time_factor, log=WAYBACK_WILLOW_LOG, planner="overshoot_rrt"),
    "maze-0.5.overshoot_rrt.wall-time": partial(
        wall_time, log="2026-12-24-tour/maze-at-goal/maze_20x20.log", planner="overshoot_rrt"
    ),
    **{
        f"teams.maze.360.{planner}.{robots}.{coordination}": partial(
            team_ratio, planner=planner, robots=robots, coordination=coordination
        )
        for planner in ("nearest_frontier", "tour_nbv", "overshoot_rrt")
        for robots in (2, 4)
        for coordination in ("none", "reduce_utility")
    },
    **{
        f"{prefix}.{planner}.{robots}.{coordination}.{label}": partial(
            team_map_ratio,
            map_name=map_name,
            planner=planner,
            robots=robots,
            coordination=coordination,
            maps=maps,
            threshold=threshold,
            folder=folder,
        )
        for prefix, folder, map_name, threshold, planners, teams in (
            ("teams.maze_20x20", TEAM_MAPS, "maze_20x20", "360", THREE_PLANNERS, TEAMS_WITH_ASSIGNMENT),
            ("teams.nav2_depot", TEAM_MAPS, "nav2_depot", "90pct", THREE_PLANNERS, TEAMS_WITH_ASSIGNMENT),
            ("teams.willow-full", TEAM_MAPS, "willow-full", "90pct", THREE_PLANNERS[:2], TEAMS_WITH_ASSIGNMENT[:1]),
            # Willow again with 0.7.1, and with maps merged within 10 m.
            (
                "teams-willow",
                "2026-12-25-willow-teams",
                "willow-full",
                "90pct",
                ("tour_nbv",),
                TEAMS_WITH_ASSIGNMENT[:2],
            ),
        )
        for planner in planners
        for robots in (2, 4)
        for coordination, maps, label in teams
    },
    **{
        f"teams.speed.{planner}.{robots}": partial(team_speed, planner=planner, robots=robots)
        for planner in ("nearest_frontier", "tour_nbv")
        for robots in (1, 2, 4)
    },
    "localization.odometry.rmse": partial(
        localization, mode="odometry", column="pose_error_rmse", planners=OLDER_PLANNERS, places=1, unit=" m"
    ),
    "localization.odometry.occupied-precision": partial(
        localization, mode="odometry", column="occupied_precision", planners=OLDER_PLANNERS, places=0, unit=" %"
    ),
    "localization.exact.occupied-precision": partial(
        localization, mode="exact", column="occupied_precision", planners=OLDER_PLANNERS, places=0, unit=" %"
    ),
    "localization.scan-matching.rmse.all": partial(
        localization, mode="scan-matching", column="pose_error_rmse", planners=OLDER_PLANNERS, places=2, unit=" m"
    ),
    "localization.scan-matching.rmse.worst": partial(
        localization,
        mode="scan-matching",
        column="pose_error_rmse",
        planners=OLDER_PLANNERS,
        places=2,
        unit=" m",
        of="max",
    ),
    "localization.scan-matching.occupied-precision": partial(
        localization, mode="scan-matching", column="occupied_precision", planners=OLDER_PLANNERS, places=0, unit=" %"
    ),
    "scan.fresh.floor": partial(scan_ratio, ours="OccupancyMapFresh", other="PlainGridFresh", places=2),
    "scan.steady.floor": partial(scan_ratio, ours="OccupancyMapSteady", other="PlainGridSteady", places=2),
    "scan.steady.bresenham": partial(scan_ratio, ours="OccupancyMapSteady", other="BresenhamGridSteady", places=2),
    "scan.fresh.octomap": partial(scan_ratio, ours="OctoMapPointCloudFresh", other="OccupancyMapFresh", places=1),
    "scan.steady.octomap": partial(scan_ratio, ours="OctoMapPointCloudSteady", other="OccupancyMapSteady", places=1),
    **{
        f"map-load.{name}.{field}": partial(map_load, map_file=file, field=field)
        for name, file in (
            ("maze_20x20", "maze_20x20.yaml"),
            ("willow-full", "willow-full.yaml"),
            ("tb3_world", "tb3_world.yaml"),
            ("nav2_depot", "nav2_depot.yaml"),
            ("geb079", "geb079.bt"),
            ("houseexpo_room_0000", "houseexpo_room_0000.json"),
        )
        for field in ("free", "observable", "both", "total")
    },
    **{
        f"tour-development.{variant}.median-ratio-90": partial(tour_development, variant=variant, what="median")
        for variant in ("nf1", "tsp1", "nowarm1", "tour1b", "wall1")
    },
    "tour-development.tsp1.maps-missed-90": partial(tour_development, variant="tsp1", what="missed"),
    "tour.real-time.tour_nbv.on-the-move": partial(tour_cost, planner="tour_nbv", mode="on the move"),
    "tour.real-time.overshoot_rrt.at-the-goal": partial(tour_cost, planner="overshoot_rrt", mode="at the goal"),
}


def figure(root, key):
    if key not in FIGURES:
        raise FigureError(f"unknown figure key {key!r}")
    try:
        return FIGURES[key](root)
    except (KeyError, IndexError, ValueError, StopIteration) as error:  # a planner, column or row that is not there
        raise FigureError(f"the result file has no such entry ({type(error).__name__}: {error})") from error


def pages(root):
    return sorted({path for pattern in PAGES for path in glob.glob(os.path.join(root, pattern))})


def update(root, path, check):
    """Rewrites (or, with check, only compares) the page's spans. Returns the stale spans, the spans that cannot be
    made, and how many spans the page has."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    stale, errors, seen = [], [], 0

    def replace(match):
        nonlocal seen
        seen += 1
        line = text.count("\n", 0, match.start()) + 1
        where = f"{os.path.relpath(path, root)}:{line}: {match.group('key')}"
        try:
            wanted = figure(root, match.group("key"))
        except FigureError as error:
            errors.append(f"{where}: {error}")
            return match.group(0)
        if wanted != match.group("text"):
            stale.append(f"{where}: page says {match.group('text')!r}, results say {wanted!r}")
        return f"<!-- figure: {match.group('key')} -->{wanted}<!-- /figure -->"

    new_text = SPAN.sub(replace, text)
    if not check and new_text != text:
        with open(path, "w", encoding="utf-8") as f:
            f.write(new_text)
    return stale, errors, seen


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 if a figure is stale")
    parser.add_argument(
        "--root",
        default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
        help="the source tree (default: this script's)",
    )
    args = parser.parse_args(argv)
    root = os.path.abspath(args.root)
    stale, errors, seen = [], [], 0
    for path in pages(root):
        page_stale, page_errors, page_seen = update(root, path, args.check)
        stale, errors, seen = stale + page_stale, errors + page_errors, seen + page_seen
    for problem in stale + errors:
        print(problem)
    if args.check:
        if stale or errors:
            print(f"{seen} figures checked: {len(stale)} stale, {len(errors)} that cannot be made")
        else:
            print(f"{seen} figures checked: all agree with benchmarks/results/")
        return 1 if stale or errors else 0
    print(f"{seen} figures: {len(stale)} rewritten, {len(errors)} that cannot be made")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
