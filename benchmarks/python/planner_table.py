#!/usr/bin/python3
"""Which planner explores fastest: per map and planner, the median time to 90 % and 99 % of the observable area
(read from each run's coverage progress), the median ratio of those times to the run's full-knowledge reference
route, how many runs got there, and how the runs ended. One column block per database, so that two episode modes
(at the goal, on the move) sit side by side.

    planner_table.py MODE=DB [MODE=DB ...] [--family NAME]

DB is what ompl_benchmark_statistics built from nbv_benchmark's logs. With --family the maps are summed up as one
row NAME (the medians over all runs of all maps) instead of one row per map; with --wins it then also counts, per
mode, the maps on which each planner has the lowest median ratio to the reference. A run that never got there counts as
slower than every run that did, in the median of the ratios (printed "never" when that median is such a run)."""
import argparse
import collections
import math
import sqlite3
import statistics


def runs_of(db_path):
    """(map, planner, time to 90, time to 99, ratio 90, ratio 99, outcome) per run."""
    db = sqlite3.connect(db_path)
    query = (
        "SELECT runs.id, experiments.name, plannerConfigs.name, runs.reference_time_to_90pct, "
        "runs.reference_time_to_99pct, runs.outcome FROM runs JOIN experiments ON runs.experimentid = "
        "experiments.id JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id"
    )
    for run_id, map_name, planner, reference_90, reference_99, outcome in db.execute(query):
        progress = db.execute("SELECT time, coverage FROM progress WHERE runid = ? ORDER BY time", (run_id,)).fetchall()
        time_90 = next((t for t, coverage in progress if coverage >= 0.9), None)
        time_99 = next((t for t, coverage in progress if coverage >= 0.99), None)
        ratio = lambda time, reference: (time / reference if time is not None else math.inf) if reference else None
        yield (
            map_name,
            planner.replace("geometric_", ""),
            time_90,
            time_99,
            ratio(time_90, reference_90),
            ratio(time_99, reference_99),
            outcome,
        )


def median_text(values, digits=0):
    values = [v for v in values if v is not None]
    if not values:
        return "-"
    middle = statistics.median(values)
    return "never" if math.isinf(middle) else f"{middle:.{digits}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("databases", nargs="+", metavar="MODE=DB")
    parser.add_argument("--family", metavar="NAME")
    parser.add_argument("--wins", action="store_true")
    arguments = parser.parse_args()
    rows = collections.defaultdict(list)
    per_map = collections.defaultdict(list)
    modes = []
    for item in arguments.databases:
        mode, _, path = item.partition("=")
        modes.append(mode)
        for map_name, planner, *run in runs_of(path):
            rows[(arguments.family or map_name, planner, mode)].append(run)
            per_map[(mode, map_name, planner)].append(run)
    print(
        "| map | planner | mode | runs | median time to 90 % (s) | to 99 % (s) | over the reference, 90 % | 99 % "
        "| reached 90 % | reached 99 % | outcomes |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for map_name, planner, mode in sorted(rows, key=lambda key: (key[0], key[1], modes.index(key[2]))):
        runs = rows[(map_name, planner, mode)]
        outcomes = collections.Counter(run[4] for run in runs)
        outcome_text = ", ".join(f"{count} {outcome}" for outcome, count in sorted(outcomes.items()))
        print(
            f"| {map_name} | {planner} | {mode} | {len(runs)} | {median_text([r[0] for r in runs])} | "
            f"{median_text([r[1] for r in runs])} | {median_text([r[2] for r in runs], 2)} | "
            f"{median_text([r[3] for r in runs], 2)} | {sum(r[0] is not None for r in runs)} | "
            f"{sum(r[1] is not None for r in runs)} | {outcome_text} |"
        )
    if arguments.wins:
        print_wins(per_map, modes)


def print_wins(per_map, modes):
    """Per mode and share: the maps on which each planner's median ratio to the reference is the lowest (ties count
    for each)."""
    print()
    for mode in modes:
        maps = sorted({key[1] for key in per_map if key[0] == mode})
        for index, share in ((2, "90 %"), (3, "99 %")):
            wins = collections.Counter()
            for map_name in maps:
                medians = {
                    planner: statistics.median([run[index] for run in runs])
                    for (m, name, planner), runs in per_map.items()
                    if m == mode and name == map_name
                }
                best = min(medians.values())
                wins.update(planner for planner, median in medians.items() if median == best)
            text = ", ".join(f"{planner} {count}" for planner, count in wins.most_common())
            print(f"- {mode}, fastest to {share} (lowest median ratio) on {len(maps)} maps: {text}")


if __name__ == "__main__":
    main()
