#!/usr/bin/python3
"""table.py DB...: per map and planner, median time to 90 % / 99 % (from progress) and median ratio to the reference."""
import sqlite3, sys, statistics, collections

rows = collections.defaultdict(list)
for db in sys.argv[1:]:
    tag = db.split("/")[-1].replace(".db", "")
    c = sqlite3.connect(db)
    for rid, exp, planner, ref90, ref99, wall, comp, outcome in c.execute(
        "select r.id, e.name, p.name, r.reference_time_to_90pct, r.reference_time_to_99pct, r.wall_time, r.computation_time, r.outcome from runs r join experiments e on r.experimentid=e.id join plannerConfigs p on r.plannerid=p.id"
    ):
        prog = list(c.execute("select time, coverage from progress where runid=? order by time", (rid,)))
        t90 = next((t for t, cov in prog if cov >= 0.9), None)
        t99 = next((t for t, cov in prog if cov >= 0.99), None)
        rows[(exp, tag)].append((t90, t99, ref90, ref99, wall, outcome))


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def f(x, w=6, p=0):
    return ("%*.*f" % (w, p, x)) if x is not None else " " * (w - 1) + "-"


maps = sorted(set(k[0] for k in rows))
tags = sorted(set(k[1] for k in rows))
print("%-18s" % "map" + "".join("%28s" % t for t in tags))
agg = collections.defaultdict(list)
for m in maps:
    line = "%-18s" % m
    for t in tags:
        r = rows.get((m, t), [])
        n = len(r)
        # unreached counts as infinite in the ratio median
        r90 = [(a / c) if a is not None else float("inf") for a, b, c, d, w, o in r if c]
        r99 = [(b / d) if b is not None else float("inf") for a, b, c, d, w, o in r if d]
        m90 = med([a for a, *_ in r])
        m99 = med([b for a, b, *_ in r])
        q90 = statistics.median(r90) if r90 else None
        q99 = statistics.median(r99) if r99 else None
        agg[t].append((q90, q99))
        line += "  %s %s r%s r%s" % (f(m90), f(m99), f(q90, 5, 2), f(q99, 5, 2))
    print(line)
line = "%-18s" % "median ratio"
for t in tags:
    a = [x for x, y in agg[t] if x is not None]
    b = [y for x, y in agg[t] if y is not None]
    line += "  %13s r%s r%s" % ("", f(statistics.median(a), 5, 2), f(statistics.median(b), 5, 2))
print(line)
