"""Checks scripts/doc_figures.py on a small source tree made here (run by ctest as scripts.doc_figures)."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import doc_figures  # noqa: E402

SCAN = "2026-12-25-scan-integration/scan_integration.json"


def write(root, path, text):
    path = os.path.join(str(root), path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def read(root, path):
    with open(os.path.join(str(root), path), encoding="utf-8") as f:
        return f.read()


def tree(root, fresh_text):
    """A tree with one benchmark result (fresh: 1155 / 84 = 13.75x) and two pages that quote it."""
    times = {"OccupancyMapFresh": 1155.0, "PlainGridFresh": 84.0}
    write(
        root,
        "benchmarks/results/" + SCAN,
        json.dumps({"benchmarks": [{"name": n, "real_time": t} for n, t in times.items()]}),
    )
    write(
        root,
        "README.md",
        f"Intro.\n\nFresh, <!-- figure: scan.fresh.floor -->{fresh_text}<!-- /figure --> the floor.\n",
    )
    write(root, "docs/page.md", "It is <!-- figure: scan.fresh.floor -->13.75x<!-- /figure -->.\n")


def test_check_lists_a_stale_figure_and_changes_nothing(tmp_path, capsys):
    tree(tmp_path, "4.7x")
    assert doc_figures.main(["--root", str(tmp_path), "--check"]) == 1
    out = capsys.readouterr().out
    assert "README.md:3: scan.fresh.floor: page says '4.7x', results say '13.75x'" in out
    assert "docs/page.md" not in out  # that one agrees
    assert "4.7x" in read(tmp_path, "README.md")


def test_rewrite_then_check_passes(tmp_path, capsys):
    tree(tmp_path, "4.7x")
    assert doc_figures.main(["--root", str(tmp_path)]) == 0
    assert "Fresh, <!-- figure: scan.fresh.floor -->13.75x<!-- /figure --> the floor." in read(tmp_path, "README.md")
    capsys.readouterr()
    assert doc_figures.main(["--root", str(tmp_path), "--check"]) == 0
    assert "2 figures checked: all agree" in capsys.readouterr().out


def test_an_unknown_key_and_a_missing_file_fail_the_check(tmp_path, capsys):
    tree(tmp_path, "13.75x")
    write(
        tmp_path,
        "maps/README.md",
        "A <!-- figure: no.such.key -->1<!-- /figure --> and "
        "<!-- figure: map-load.willow-full.observable -->2<!-- /figure -->.\n",
    )
    assert doc_figures.main(["--root", str(tmp_path), "--check"]) == 1
    out = capsys.readouterr().out
    assert "maps/README.md:1: no.such.key: unknown figure key 'no.such.key'" in out
    assert "missing result file benchmarks/results/2026-12-25-map-load/map_load_benchmark.txt" in out
    # Rewriting leaves a span it cannot make as it was, and says so.
    assert doc_figures.main(["--root", str(tmp_path)]) == 1
    assert "no.such.key -->1<!--" in read(tmp_path, "maps/README.md")


def test_markdown_table_reads_the_table_after_its_heading(tmp_path):
    write(
        tmp_path,
        "t.md",
        "| a | b |\n|---|---|\n| 0 | 0 |\n\n## Mine\n\ntext\n\n| a | b |\n|---|---|\n"
        "| 1 | 2 +- 3 [4, 5] |\n| x | y |\n\nafter\n",
    )
    rows = doc_figures.markdown_table(os.path.join(str(tmp_path), "t.md"), "## Mine")
    assert rows == [{"a": "1", "b": "2 +- 3 [4, 5]"}, {"a": "x", "b": "y"}]
    assert doc_figures.number(rows[0]["b"]) == "2"


def test_ompl_runs_by_planner(tmp_path):
    log = (
        "nbv_explore version 0.5.1\nExperiment maze\n1 experiment properties\nmap VARCHAR(512) = m\n"
        "2 planners\nalpha\n1 common properties\nrange = 1.5\n2 properties for each run\nseed INTEGER\n"
        "outcome VARCHAR(32)\n2 runs\n1; time_limit; \n2; planner_gave_up; \n"
        "1 progress properties for each run\ntime REAL\n2 runs\n0,;\n0,;\n.\n"
        "beta\n0 common properties\n2 properties for each run\nseed INTEGER\noutcome VARCHAR(32)\n1 runs\n"
        "1; exploration_complete; \n.\n"
    )
    write(tmp_path, "r.log", log)
    runs = doc_figures.ompl_runs(os.path.join(str(tmp_path), "r.log"))
    assert runs["alpha"] == [{"seed": "1", "outcome": "time_limit"}, {"seed": "2", "outcome": "planner_gave_up"}]
    assert runs["beta"] == [{"seed": "1", "outcome": "exploration_complete"}]


def test_ranges_read_as_written():
    assert doc_figures.span(["0.93", "1.03", "0.92"]) == "0.92 to 1.03"
    assert doc_figures.span(["18", "18"], " %") == "18 %"
    assert doc_figures.count_or_none(0, 10) == "none"
    assert doc_figures.count_or_none(6, 10) == "6 of 10"


def test_every_key_names_a_function():
    assert all(callable(make) for make in doc_figures.FIGURES.values())


def test_a_result_file_without_the_entry_is_reported_not_raised(tmp_path, capsys):
    tree(tmp_path, "13.75x")
    write(tmp_path, "benchmarks/results/" + SCAN, json.dumps({"benchmarks": [{"name": "Other", "real_time": 1.0}]}))
    assert doc_figures.main(["--root", str(tmp_path), "--check"]) == 1
    assert "README.md:3: scan.fresh.floor: the result file has no such entry" in capsys.readouterr().out
