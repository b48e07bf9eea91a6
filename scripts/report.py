#!/usr/bin/python3
"""Turns an nbv_benchmark database (ompl_benchmark_statistics' SQLite) into the paper's Table II and figures.

usage: report.py DATABASE OUT_DIR [--explore NBV_EXPLORE] [--seed N] [--reference-tool NBV_REFERENCE_ROUTE]
                 [--maps-dir DIR]

Writes to OUT_DIR:
  table2.md        per map: rows method x threshold; successful iterations, path length, execution time,
                   computation time (mean +- std [95 % bootstrap confidence interval of the mean] over the trials
                   that reached the threshold), average speed; every pair of methods compared on the time to the
                   last threshold (Mann-Whitney U, with the trials a difference would need, scripts/trial_stats.py);
                   and a summary across maps: runs reaching 90 % coverage, time and path to it, the full-knowledge
                   reference route's time and path to 90 % and each planner's ratios to it (mean +- std of each
                   run's ratio to the reference from its own start). The reference is an upper bound on the
                   optimum, not the optimum. nbv_benchmark logs it per run; for a log from before it did, give
                   --reference-tool (build/bin/nbv_reference_route) and it is computed for each run's start (maps
                   that no longer lie where the log says are looked for by name in --maps-dir, default maps/); and,
                   for logs that carry them, per map and method the pose error of the robot's localization and the
                   final map's precision and recall against the ground truth
  fig4_<map>.png   time, distance and computation to 70 % coverage per method (mean, std error bars)
  coverage_<map>.png  explored area over simulated time per method (mean, with a +- std band)
  montage_<map>.png   each method's final map for one seed, side by side (with --explore: runs nbv_explore)
  maps/<map>/<method>/  with --explore: those nbv_explore runs' outputs (map.png, summary.json, ...)
  outcomes.md      every run: its outcome, when it ended, its final coverage of the observable area (the ground
                   truth the outcome is checked against), its time to 90 % and the reference's from its start
"""
import argparse
import json
import os
import sqlite3
import statistics
import subprocess

import math

import matplotlib

import trial_stats

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


NOTATION = (
    "A cell reads mean +- standard deviation [95 % confidence interval of the mean, a seeded percentile "
    "bootstrap] over the trials that got there; with few trials the interval is little more than their range. "
    'A p value is the Mann-Whitney U test\'s normal approximation, marked "approx." below 8 trials a side, '
    "where it is rough.\n\n"
)


def mean_std(values):
    """(mean, standard deviation, 95 % confidence interval of the mean or None), or None for no values."""
    if not values:
        return None
    return (statistics.mean(values), statistics.stdev(values) if len(values) > 1 else 0.0, trial_stats.mean_ci(values))


def fmt(stats, unit):
    """ "12.30 +- 1.20 s [11.70, 12.90]": mean +- standard deviation [95 % confidence interval of the mean]."""
    if stats is None:
        return "NaN"
    interval = "" if stats[2] is None else f" [{stats[2][0]:.2f}, {stats[2][1]:.2f}]"
    return f"{stats[0]:.2f} +- {stats[1]:.2f}{' ' + unit if unit else ''}{interval}"


def team_name(map_name, robots, coordination, comm_range_m):
    """MAP, MAP_teamN, MAP_teamN_COORDINATION and / or _RANGEm: apart for every team a sweep can run."""
    if robots == 1:
        return map_name
    name = f"{map_name}_team{robots}"
    if coordination and coordination != "reduce_utility":
        name += f"_{coordination}"
    if comm_range_m:
        name += f"_{comm_range_m:g}m"
    return name


def experiments(cursor):
    columns = [row[1] for row in cursor.execute("PRAGMA table_info(experiments)")]
    threshold_columns = sorted(
        (c for c in columns if c.startswith("threshold_") and c[10:].isdigit()), key=lambda c: int(c[10:])
    )
    unit_column = "threshold_unit" if "threshold_unit" in columns else "'m2'"
    # A team's log says its size and coordination (nbv_benchmark 0.6, --robots) and its communication range (0.7);
    # one robot's says nothing.
    team_columns = "robots, coordination" if "robots" in columns else "NULL, NULL"
    team_columns += ", comm_range_m" if "comm_range_m" in columns else ", 0"
    result = []
    for row in cursor.execute(
        f"SELECT id, name, timelimit, runcount, {unit_column}, {team_columns}, "
        + ", ".join(threshold_columns or ["NULL"])
        + " FROM experiments"
    ).fetchall():
        thresholds = [t for t in row[8:] if t is not None]
        robots = row[5] or 1
        comm_range_m = row[7] or 0
        result.append(
            {
                "id": row[0],
                # The name of a team's experiment says so, and keeps its figures apart from one robot's and from
                # other teams' (the default coordination on a shared map adds nothing more).
                "name": team_name(row[1], robots, row[6], comm_range_m),
                "timelimit": row[2],
                "runcount": row[3],
                "percent": row[4] == "percent",
                "thresholds": thresholds,
                "robots": robots,
                "coordination": row[6],
                "comm_range_m": comm_range_m,
            }
        )
    return result


def planners(cursor, experiment_id):
    return [
        row[0]
        for row in cursor.execute(
            "SELECT DISTINCT plannerConfigs.name FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
            "WHERE runs.experimentid = ? ORDER BY plannerConfigs.id",
            (experiment_id,),
        )
    ]


def column_label(experiment, value):
    return ("%g" % value).replace(".", "_") + ("pct" if experiment["percent"] else "")


def threshold_text(experiment, value):
    return f"{value:g} %" if experiment["percent"] else f"{value:g} m^2"


def run_count(cursor, experiment_id, planner):
    return cursor.execute(
        "SELECT COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "WHERE experimentid = ? AND plannerConfigs.name = ?",
        (experiment_id, planner),
    ).fetchone()[0]


def table(cursor, experiment):
    lines = [
        f"### {experiment['name']} ({experiment['timelimit']:g} s per trial)",
        "",
        "| method | covered area | successful iterations | path length | execution time | computation time | "
        "average speed |",
        "|---|---|---|---|---|---|---|",
    ]
    for planner in planners(cursor, experiment["id"]):
        runs = run_count(cursor, experiment["id"], planner)
        for value in experiment["thresholds"]:
            t = column_label(experiment, value)
            rows = cursor.execute(
                f"SELECT path_length_to_{t}, time_to_{t}, computation_time_to_{t}, average_speed_to_{t} FROM runs "
                "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                f"WHERE experimentid = ? AND plannerConfigs.name = ? AND reached_{t} = 1",
                (experiment["id"], planner),
            ).fetchall()
            speed = mean_std([r[3] for r in rows])
            lines.append(
                f"| {planner} | {threshold_text(experiment, value)} | {len(rows)} / {runs} | {fmt(mean_std([r[0] for r in rows]), 'm')} "
                f"| {fmt(mean_std([r[1] for r in rows]), 's')} | {fmt(mean_std([r[2] for r in rows]), 's')} "
                f"| {'NaN' if speed is None else f'{speed[0]:.2f} m/s'} |"
            )
    return "\n".join(lines) + "\n"


def progress_by_run(cursor, experiment_id, planner):
    return list(progress_by_runid(cursor, experiment_id, planner).values())


def progress_by_runid(cursor, experiment_id, planner):
    runs = {}
    for runid, time, explored, coverage, path, computation in cursor.execute(
        "SELECT progress.runid, progress.time, progress.explored_area, progress.coverage, progress.path_length, "
        "progress.computation_time FROM progress JOIN runs ON progress.runid = runs.id "
        "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
        "WHERE runs.experimentid = ? AND plannerConfigs.name = ? ORDER BY progress.runid, progress.time",
        (experiment_id, planner),
    ):
        runs.setdefault(runid, []).append((time, explored, coverage, path, computation))
    return runs


REFERENCE_COLUMNS = (
    "reference_path_length_to_90pct",
    "reference_time_to_90pct",
    "reference_path_length_to_99pct",
    "reference_time_to_99pct",
)


class References:
    """Per run, the reference route's (path to 90 %, time to 90 %, path to 99 %, time to 99 %), from the log or
    computed with the tool for the run's start."""

    def __init__(self, cursor, tool, maps_dir):
        self.cursor, self.tool, self.maps_dir, self.computed = cursor, tool, maps_dir, {}
        self.logged = set(REFERENCE_COLUMNS) <= {row[1] for row in cursor.execute("PRAGMA table_info(runs)")}

    def of_experiment(self, experiment):
        """{runid: (path90, time90, path99, time99)}, or {} when the log has none and no tool is given."""
        if self.logged:
            return {
                row[0]: tuple(row[1:])
                for row in self.cursor.execute(
                    f"SELECT id, {', '.join(REFERENCE_COLUMNS)} FROM runs WHERE experimentid = ?", (experiment["id"],)
                )
                if None not in row[1:]
            }
        if not self.tool:
            return {}
        map_path = self.cursor.execute("SELECT map FROM experiments WHERE id = ?", (experiment["id"],)).fetchone()[0]
        if not os.path.exists(map_path):
            map_path = os.path.join(self.maps_dir, os.path.basename(map_path))
        return {
            runid: self.compute(map_path, (x, y, yaw))
            for runid, x, y, yaw in self.cursor.execute(
                "SELECT id, start_x, start_y, start_yaw FROM runs WHERE experimentid = ?", (experiment["id"],)
            ).fetchall()
        }

    def compute(self, map_path, start):
        key = (map_path, start)
        if key not in self.computed:
            output = subprocess.run(
                [self.tool, "--map", map_path, "--start", ",".join(repr(v) for v in start), "--json"],
                check=True,
                capture_output=True,
                text=True,
            ).stdout
            routes = {round(r["share"] * 100): r for r in json.loads(output)["routes"]}
            self.computed[key] = tuple(
                value
                for share in (90, 99)
                for value in (routes[share]["path_length_to_share_m"], routes[share]["time_to_share_s"])
            )
        return self.computed[key]


def reference_line(references):
    """The map's reference route as one line: the mean over the starts of its runs."""
    starts = set(references.values())
    if not starts:
        return ""
    parts = []
    for share, index in ((90, 0), (99, 2)):
        lengths, times = [s[index] for s in starts], [s[index + 1] for s in starts]
        parts.append(f"{share} %: {statistics.mean(lengths):.1f} m, {statistics.mean(times):.1f} s")
    return (
        f"Reference route (a robot with the ground-truth map, see benchmarks/README.md; an upper bound on the "
        f"optimum, not the optimum), mean of {len(starts)} start(s): " + "; ".join(parts) + ".\n"
    )


def first_reaching(series, coverage):
    """(time, path, computation) when the run's progress first reached `coverage`, interpolated linearly between the
    sample before and the first at or above it (the samples are a simulated second apart): None if it never did."""
    before = None
    for sample in series:
        time, _, reached, path, computation = sample
        if reached >= coverage:
            if before is None or reached <= before[2]:
                return time, path, computation
            share = (coverage - before[2]) / (reached - before[2])
            return tuple(
                b + share * (a - b) for a, b in zip((time, path, computation), (before[0], before[3], before[4]))
            )
        before = sample
    return None


def reaching(cursor, experiment, runid, series, coverage):
    """As first_reaching, but the exact time, path and computation the log holds when `coverage` is one of the
    experiment's thresholds (in percent), so that every table of a report gives a run the same time."""
    value = coverage * 100
    if experiment["percent"] and any(abs(t - value) < 1e-9 for t in experiment["thresholds"]):
        t = column_label(experiment, value)
        row = cursor.execute(
            f"SELECT reached_{t}, time_to_{t}, path_length_to_{t}, computation_time_to_{t} FROM runs WHERE id = ?",
            (runid,),
        ).fetchone()
        return (row[1], row[2], row[3]) if row and row[0] == 1 else None
    return first_reaching(series, coverage)


def figure4(cursor, experiment, out):
    names, values = [], {"time (s)": [], "distance (m)": [], "computation (s)": []}
    for planner in planners(cursor, experiment["id"]):
        series = progress_by_runid(cursor, experiment["id"], planner)
        hits = [h for h in (reaching(cursor, experiment, r, s, 0.7) for r, s in series.items()) if h]
        names.append(f"{planner}\n({len(hits)} reached)")
        for key, index in (("time (s)", 0), ("distance (m)", 1), ("computation (s)", 2)):
            values[key].append((mean_std([h[index] for h in hits]) or (0.0, 0.0, None))[:2])
    figure, axes = plt.subplots(1, 3, figsize=(13, 4))
    for axis, (key, series) in zip(axes, values.items()):
        axis.bar(
            range(len(names)),
            [m for m, _ in series],
            yerr=[s for _, s in series],
            capsize=4,
            color=["#d62728", "#1f77b4", "#2ca02c", "#9467bd"][: len(names)],
        )
        axis.set_xticks(range(len(names)))
        axis.set_xticklabels(names, fontsize=8)
        axis.set_title(key + " to 70 % coverage")
    figure.suptitle(experiment["name"])
    figure.tight_layout()
    figure.savefig(os.path.join(out, f"fig4_{experiment['name']}.png"), dpi=110)
    plt.close(figure)


def coverage_plot(cursor, experiment, out):
    figure, axis = plt.subplots(figsize=(8, 5))
    limit = int(experiment["timelimit"])
    for planner in planners(cursor, experiment["id"]):
        runs = progress_by_run(cursor, experiment["id"], planner)
        # A run that ended early (exploration complete) keeps its last explored area to the time limit.
        grid = []
        for series in runs:
            by_second = {int(round(s[0])): s[1] for s in series}
            last, row = 0.0, []
            for second in range(limit + 1):
                last = by_second.get(second, last)
                row.append(last)
            grid.append(row)
        means = [statistics.mean(column) for column in zip(*grid)]
        stds = [statistics.stdev(column) if len(column) > 1 else 0.0 for column in zip(*grid)]
        axis.plot(range(limit + 1), means, label=f"{planner} ({len(runs)} runs)")
        axis.fill_between(
            range(limit + 1), [m - s for m, s in zip(means, stds)], [m + s for m, s in zip(means, stds)], alpha=0.2
        )
    if not experiment["percent"]:
        for area in experiment["thresholds"]:
            axis.axhline(area, color="grey", linestyle="--", linewidth=0.8)
    axis.set_xlabel("simulated time (s)")
    axis.set_ylabel("explored area (m^2)")
    axis.set_title(f"{experiment['name']}: explored area, mean +- std")
    axis.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(out, f"coverage_{experiment['name']}.png"), dpi=110)
    plt.close(figure)


def montage(cursor, experiment, out, explore, seed):
    map_path = cursor.execute("SELECT map FROM experiments WHERE id = ?", (experiment["id"],)).fetchone()[0]
    names = planners(cursor, experiment["id"])
    figure, axes = plt.subplots(1, len(names), figsize=(5 * len(names), 4.6))
    for axis, planner in zip(axes if len(names) > 1 else [axes], names):
        directory = os.path.join(out, "maps", experiment["name"], planner)
        subprocess.run(
            [
                explore,
                "--map",
                map_path,
                "--planner",
                planner,
                "--seed",
                str(seed),
                "--time-limit",
                str(experiment["timelimit"]),
                "--robots",
                str(experiment["robots"]),
                *(["--coordination", experiment["coordination"]] if experiment["coordination"] else []),
                *(["--comm-range", f"{experiment['comm_range_m']:g}"] if experiment["comm_range_m"] else []),
                "--quiet",
                "--out",
                directory,
            ],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        axis.imshow(plt.imread(os.path.join(directory, "map.png")))
        with open(os.path.join(directory, "summary.json"), encoding="utf-8") as stream:
            episode = json.load(stream)
        axis.set_title(f"{planner}: {episode['outcome']} at {episode['simulated_time_s']:.0f} s")
        axis.axis("off")
    figure.suptitle(f"{experiment['name']}, seed {seed}, time limit {experiment['timelimit']:g} s")
    figure.tight_layout()
    figure.savefig(os.path.join(out, f"montage_{experiment['name']}.png"), dpi=110)
    plt.close(figure)


def ratio_text(stats):
    if stats is None:
        return "NaN"
    interval = "" if stats[2] is None else f" [{stats[2][0]:.2f}, {stats[2][1]:.2f}]"
    return f"{stats[0]:.2f} +- {stats[1]:.2f}{interval}"


def times_to_threshold(cursor, experiment, planner, value):
    """Per run of `planner`, its time to the threshold `value`; math.inf for a run that never got there."""
    t = column_label(experiment, value)
    return [
        time if reached == 1 and time is not None else math.inf
        for reached, time in cursor.execute(
            f"SELECT reached_{t}, time_to_{t} FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
            "WHERE experimentid = ? AND plannerConfigs.name = ? ORDER BY runs.seed",
            (experiment["id"], planner),
        )
    ]


def comparisons(cursor, experiment, alpha=0.05):
    """Every pair of planners on one map: which reaches the highest threshold that some run reached sooner, with a
    two-sided Mann-Whitney U test over their runs (a run that never reached it ranks last), and the trials per planner
    that the observed difference would need to be significant at `alpha` with 80 % power."""
    names = planners(cursor, experiment["id"])
    reached = [
        value
        for value in experiment["thresholds"]
        if any(math.isfinite(t) for name in names for t in times_to_threshold(cursor, experiment, name, value))
    ]
    if not reached:
        return ""
    level = threshold_text(experiment, reached[-1])
    lines = [
        f"Which is faster to {level} (Mann-Whitney U over the runs, two-sided; a run that never got there counts "
        f'as slowest; "needs" is the trials per planner the observed difference of means would need for '
        f"p < {alpha} with 80 % power, where every run of both got there):",
        "",
        "| faster | slower | median times | p | verdict | needs |",
        "|---|---|---|---|---|---|",
    ]
    times = {name: times_to_threshold(cursor, experiment, name, reached[-1]) for name in names}
    for i, first in enumerate(names):
        for second in names[i + 1 :]:
            a, b = times[first], times[second]
            _, p = trial_stats.mann_whitney(a, b)
            if p is None:
                continue
            faster, slower = (first, second) if statistics.median(a) <= statistics.median(b) else (second, first)
            # From the means of the times: only where every run got there (a failure has no time to average).
            complete = all(math.isfinite(t) for t in times[faster] + times[slower])
            needed = trial_stats.trials_needed(times[faster], times[slower]) if complete else None
            medians = " vs ".join(
                "never" if math.isinf(statistics.median(times[n])) else f"{statistics.median(times[n]):.0f} s"
                for n in (faster, slower)
            )
            verdict = "faster" if p < alpha else "not significant"
            if min(len(a), len(b)) < 8:
                verdict += " (approx.)"
            lines.append(
                f"| {faster} | {slower} | {medians} | {p:.3g} | {verdict} | " f"{'-' if needed is None else needed} |"
            )
    return "\n".join(lines) + "\n"


def summary(cursor, all_experiments, references, coverage=0.9):
    """One row per map and planner: how many runs reached the coverage, how fast, and how that compares with the
    reference route from the same start (time and path over the reference's, per run)."""
    share = round(coverage * 100)
    lines = [
        f"## Across maps: time to {coverage:.0%} of the observable area",
        "",
        f"The reference is the full-knowledge route from each run's start (an upper bound on the optimum, not the "
        f"optimum); a ratio is a run's time or path to {share} % over its reference's, mean +- std over the runs "
        f"that got there.",
        "",
        f"| map | time limit | method | reached | time to {share} % | path length to {share} % | final coverage | "
        f"reference time | reference path | time / reference | path / reference |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for experiment in all_experiments:
        by_run = references.of_experiment(experiment)
        for planner in planners(cursor, experiment["id"]):
            series = progress_by_runid(cursor, experiment["id"], planner)
            hits = {
                runid: h
                for runid, h in ((r, reaching(cursor, experiment, r, s, coverage)) for r, s in series.items())
                if h
            }
            final = mean_std([s[-1][2] * 100 for s in series.values() if s])
            own = [by_run[r] for r in series if r in by_run]
            time_ratios = [h[0] / by_run[r][1] for r, h in hits.items() if r in by_run and by_run[r][1] > 0]
            path_ratios = [h[1] / by_run[r][0] for r, h in hits.items() if r in by_run and by_run[r][0] > 0]
            lines.append(
                f"| {experiment['name']} | {experiment['timelimit']:g} s | {planner} | {len(hits)} / "
                f"{len(series)} | {fmt(mean_std([h[0] for h in hits.values()]), 's')} | "
                f"{fmt(mean_std([h[1] for h in hits.values()]), 'm')} | "
                f"{'NaN' if final is None else f'{final[0]:.1f} +- {final[1]:.1f} %'} | "
                f"{fmt(mean_std([o[1] for o in own]), 's')} | {fmt(mean_std([o[0] for o in own]), 'm')} | "
                f"{ratio_text(mean_std(time_ratios))} | {ratio_text(mean_std(path_ratios))} |"
            )
    return "\n".join(lines) + "\n"


def outcomes(cursor, all_experiments, references, coverage=0.9):
    """One row per run: how it ended, against the ground truth (its final coverage of the observable area), and its
    time and path to the coverage against the reference route from its own start."""
    share = round(coverage * 100)
    lines = [
        "## Every run: its outcome and its time to the reference's",
        "",
        "`exploration_complete` is honest when the coverage is (about) 100 %: nothing observable is left. A "
        f"`-` is a run that did not reach {share} %, or a log without the reference route.",
        "",
        f"| map | method | seed | outcome | ended at | coverage | time to {share} % | reference time to {share} % | "
        "time / reference | path / reference |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for experiment in all_experiments:
        by_run = references.of_experiment(experiment)
        for planner in planners(cursor, experiment["id"]):
            series = progress_by_runid(cursor, experiment["id"], planner)
            for runid, seed, outcome, ended_s, final in cursor.execute(
                "SELECT runs.id, runs.seed, runs.outcome, runs.time, runs.coverage FROM runs "
                "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                "WHERE runs.experimentid = ? AND plannerConfigs.name = ? ORDER BY runs.seed",
                (experiment["id"], planner),
            ).fetchall():
                hit = reaching(cursor, experiment, runid, series.get(runid, []), coverage)
                reference = by_run.get(runid)
                ratios = ("-", "-")
                if hit and reference and reference[0] > 0 and reference[1] > 0:
                    ratios = (f"{hit[0] / reference[1]:.2f}", f"{hit[1] / reference[0]:.2f}")
                lines.append(
                    f"| {experiment['name']} | {planner} | {seed} | {outcome} | {ended_s:.1f} s | "
                    f"{100 * final:.2f} % | {f'{hit[0]:.1f} s' if hit else '-'} | "
                    f"{f'{reference[1]:.1f} s' if reference else '-'} | {ratios[0]} | {ratios[1]} |"
                )
    return "\n".join(lines) + "\n"


def column_means(cursor, experiment, planner, columns):
    """fmt() of the mean of each of `columns` ((column, title, unit)) over the planner's runs in the experiment."""
    rows = cursor.execute(
        "SELECT " + ", ".join(column for column, _, _ in columns) + " FROM runs JOIN plannerConfigs ON "
        "runs.plannerid = plannerConfigs.id WHERE experimentid = ? AND plannerConfigs.name = ?",
        (experiment["id"], planner),
    ).fetchall()
    return [
        fmt(mean_std([row[i] for row in rows if row[i] is not None]), unit) for i, (_, _, unit) in enumerate(columns)
    ]


LOCALIZATION_COLUMNS = [
    ("pose_error_rmse", "pose error RMSE", "m"),
    ("pose_error_max", "largest pose error", "m"),
    ("occupied_precision", "occupied precision", ""),
    ("occupied_recall", "occupied recall", ""),
    ("free_precision", "free precision", ""),
    ("free_recall", "free recall", ""),
]


def localization(cursor, all_experiments):
    """One row per map and planner: where the robot believed it was against where it was (the pose error) and its
    final map against the ground truth, from logs that carry them (nbv_benchmark 0.5 and later); "" without."""
    run_columns = {row[1] for row in cursor.execute("PRAGMA table_info(runs)")}
    if not all(column in run_columns for column, _, _ in LOCALIZATION_COLUMNS):
        return ""
    experiment_columns = {row[1] for row in cursor.execute("PRAGMA table_info(experiments)")}
    mode_column = "localization" if "localization" in experiment_columns else "'exact'"
    lines = [
        "## Localization and the map",
        "",
        "The pose error is the distance between where the robot believed it was and where it was, every control "
        "period (`--localization`; 0 with exact localization). A map's precision is the share of its occupied "
        "(free) cells that lie on a wall (on free ground), its recall the share of the observable walls (free "
        "ground) it holds as such.",
        "",
        "| map | localization | method | " + " | ".join(title for _, title, _ in LOCALIZATION_COLUMNS) + " |",
        "|---|---|---|" + "---|" * len(LOCALIZATION_COLUMNS),
    ]
    for experiment in all_experiments:
        mode = cursor.execute(f"SELECT {mode_column} FROM experiments WHERE id = ?", (experiment["id"],)).fetchone()[0]
        for planner in planners(cursor, experiment["id"]):
            cells = column_means(cursor, experiment, planner, LOCALIZATION_COLUMNS)
            lines.append(f"| {experiment['name']} | {mode} | {planner} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


TEAM_COLUMNS = [
    ("overlap_rate", "overlap rate", ""),
    ("coverage_spread", "coverage spread", ""),
    ("yields", "yields", ""),
]


def sharing(comm_range_m):
    return f"own, {comm_range_m:g} m" if comm_range_m else "shared"


def team(cursor, all_experiments):
    """One row per team experiment and planner: Explore-Bench's overlap rate (the sum of the robots' own coverages
    less the share any of them saw) and coverage spread (their standard deviation), and the times a robot drove aside for another;
    "" when no experiment is a team's."""
    teams = [experiment for experiment in all_experiments if experiment["robots"] > 1]
    if not teams:
        return ""
    lines = [
        "## Teams",
        "",
        "Each robot's coverage is the share of the observable area its own laser saw; the overlap rate is their sum "
        "less the share any of them saw (0: no cell seen twice), the spread their standard deviation. Maps: one "
        "shared map, or each robot's own merged within the range.",
        "",
        "| map | robots | coordination | maps | method | " + " | ".join(title for _, title, _ in TEAM_COLUMNS) + " |",
        "|---|---|---|---|---|" + "---|" * len(TEAM_COLUMNS),
    ]
    for experiment in teams:
        for planner in planners(cursor, experiment["id"]):
            cells = column_means(cursor, experiment, planner, TEAM_COLUMNS)
            lines.append(
                f"| {experiment['name']} | {experiment['robots']} | {experiment['coordination']} | "
                f"{sharing(experiment['comm_range_m'])} | {planner} | " + " | ".join(cells) + " |"
            )
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("database")
    parser.add_argument("out")
    parser.add_argument("--explore", help="nbv_explore binary, for the montage of final maps")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--reference-tool", help="nbv_reference_route binary, for logs without the reference route")
    parser.add_argument("--maps-dir", default="maps", help="where to look for a log's map that has moved")
    arguments = parser.parse_args()
    if not os.path.exists(arguments.database):
        parser.error(f"database '{arguments.database}' does not exist")
    os.makedirs(arguments.out, exist_ok=True)
    cursor = sqlite3.connect(arguments.database).cursor()
    tables = []
    all_experiments = experiments(cursor)
    references = References(cursor, arguments.reference_tool, arguments.maps_dir)
    for experiment in all_experiments:
        line = reference_line(references.of_experiment(experiment))
        tables.append(
            table(cursor, experiment) + ("\n" + line if line else "") + "\n" + comparisons(cursor, experiment)
        )
        figure4(cursor, experiment, arguments.out)
        coverage_plot(cursor, experiment, arguments.out)
        if arguments.explore:
            montage(cursor, experiment, arguments.out, arguments.explore, arguments.seed)
    with open(os.path.join(arguments.out, "table2.md"), "w") as out:
        out.write("## Table II, reproduced, one section per map\n\n" + NOTATION + "\n".join(tables))
        out.write("\n" + summary(cursor, all_experiments, references))
        for section in (localization(cursor, all_experiments), team(cursor, all_experiments)):
            out.write("\n" + section if section else "")
    with open(os.path.join(arguments.out, "outcomes.md"), "w") as out:
        out.write(outcomes(cursor, all_experiments, references))
    print(f"report written to {arguments.out}")


if __name__ == "__main__":
    main()
