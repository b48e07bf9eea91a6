"""Checks the database ompl_benchmark_statistics built from host_benchmark's log: every run of our planners is a
correct solution, the planners' own properties are columns of `runs`, and their progress rows are there."""
import sqlite3
import sys

OURS = [
    "geometric_overshoot_rrt",
    "geometric_rh_nbv",
    "geometric_rrt_frontier",
    "geometric_nearest_frontier",
    "geometric_tour_nbv",
]
OMPL = ["geometric_RRT", "geometric_RRTConnect", "geometric_RRTstar"]

db = sqlite3.connect(sys.argv[1])
columns = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
for column in ("best_gain", "iterations", "nodes", "frontier_cells", "exploration_complete"):
    assert column in columns, f"runs has no column {column}: {sorted(columns)}"


def runs_of(planner):
    return db.execute(
        "SELECT runs.id, runs.status, runs.correct_solution, runs.exploration_complete, runs.best_gain FROM runs "
        "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE plannerConfigs.name = ?",
        (planner,),
    ).fetchall()


for planner in OURS + OMPL:
    assert runs_of(planner), f"no runs of {planner}"
progress_columns = {row[1] for row in db.execute("PRAGMA table_info(progress)")}
for column in ("best_gain", "iterations", "nodes"):
    assert column in progress_columns, f"progress has no column {column}: {sorted(progress_columns)}"
progress_rows = 0
for planner in OURS:
    for run_id, status, correct, complete, gain in runs_of(planner):
        assert correct == 1, f"{planner} run {run_id}: correct_solution {correct} (status {status})"
        assert complete == 0, f"{planner} run {run_id} says exploration is complete"
        progress_rows += db.execute("SELECT COUNT(*) FROM progress WHERE runid = ?", (run_id,)).fetchone()[0]
# OMPL's collector thread takes its first sample one period (0.5 ms here) after a run starts, and our answers take a
# few milliseconds, so a single run may end before it (more often on a loaded machine); across all runs there are
# rows.
assert progress_rows > 0, "no progress rows for any run of our planners"
print(
    "host benchmark: ours",
    "with",
    progress_rows,
    "progress rows,",
    {p: len(runs_of(p)) for p in OURS},
    "and OMPL's",
    {p: len(runs_of(p)) for p in OMPL},
)
