"""The doc test itself: what it refuses, and that it runs what a page shows (on a page and a tree made here)."""
import os
import subprocess
import sys

import pytest

DOC_TEST = os.path.join(os.path.dirname(os.path.abspath(__file__)), "doc_test.py")
FOLDERS = ("maps", "scripts", "examples", "docs", "python", "tests", "benchmarks", "build", "prefix")


@pytest.fixture
def tree(tmp_path):
    for folder in FOLDERS:
        (tmp_path / folder).mkdir()
    tool = tmp_path / "build" / "tool"
    tool.write_text("#!/bin/sh\necho 'Usage: tool [--map FILE] [-j N] [--help]'\n")
    tool.chmod(0o755)
    return tmp_path


def run_page(tree, text):
    (tree / "page.md").write_text(text)
    return subprocess.run(
        [
            sys.executable,
            DOC_TEST,
            "page.md",
            "--source",
            str(tree),
            "--build",
            str(tree / "build"),
            "--prefix",
            str(tree / "prefix"),
            "--scratch",
            str(tree / "scratch"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )


def block(marker, body, language="sh"):
    return (f"<!-- doc-test: {marker} -->\n" if marker else "") + f"```{language}\n{body}\n```\n"


def test_a_block_without_a_marker_fails_its_page(tree):
    result = run_page(tree, "Text.\n\n" + block("", "echo hello"))
    assert result.returncode == 1
    assert "page.md:3: a sh block without a doc-test marker" in result.stderr


def test_an_illustration_must_say_why(tree):
    assert "must say why" in run_page(tree, block("illustration", "echo hello")).stderr
    assert run_page(tree, block("illustration: a picture", "anything at all")).returncode == 0


def test_blocks_run_in_order_in_one_scratch_folder_with_the_sources_copied(tree):
    (tree / "maps" / "a.yaml").write_text("resolution: 1\n")
    page = block("run", "cp maps/a.yaml b.yaml && echo written >> maps/a.yaml") + block("run", "test -f b.yaml")
    result = run_page(tree, page)
    assert result.returncode == 0, result.stderr
    assert "2 blocks: 2 run" in result.stdout
    assert (tree / "maps" / "a.yaml").read_text() == "resolution: 1\n"  # the source tree is untouched


def test_a_failing_block_names_its_line_and_exit_status(tree):
    result = run_page(tree, "# Title\n" + block("run", "echo oops >&2; exit 3"))
    assert result.returncode == 1
    assert "page.md:3: exit status 3" in result.stderr and "oops" in result.stderr


def test_a_replacement_must_still_match_and_is_applied(tree):
    assert "no longer holds it" in run_page(tree, block("run; replace 'sleep 100' with 'true'", "sleep 1")).stderr
    result = run_page(tree, block("run; replace 'sleep 100' with 'true'; timeout 5", "sleep 100"))
    assert result.returncode == 0, result.stderr


def test_a_block_over_its_budget_fails(tree):
    assert "still running after its budget of 1 s" in run_page(tree, block("run; timeout 1", "sleep 5")).stderr


def test_the_output_must_hold_what_the_marker_says(tree):
    assert run_page(tree, block("run; output '42 m'", "echo 'seen after 42 m'")).returncode == 0
    assert "the output lacks '43 m'" in run_page(tree, block("run; output '43 m'", "echo 'seen after 42 m'")).stderr


def test_a_synopsis_must_list_exactly_the_options_of_help(tree):
    assert run_page(tree, block("usage build/tool", "tool [--map FILE] [-j N] [--help]", "")).returncode == 0
    result = run_page(tree, block("usage build/tool", "tool [--map FILE] [--maps A,B] [--help]", ""))
    assert "only in the page ['--maps'], only in --help ['-j']" in result.stderr


def test_a_folder_listing_names_folders_that_exist(tree):
    assert run_page(tree, block("paths", "maps/     the maps\ndocs/     the docs", "")).returncode == 0
    assert "'nowhere/' is not in the source tree" in run_page(tree, block("paths", "nowhere/  gone", "")).stderr


def test_unknown_kinds_and_options_and_open_fences_are_refused(tree):
    assert "unknown doc-test kind 'execute'" in run_page(tree, block("execute", "true")).stderr
    assert "unknown doc-test option 'quickly'" in run_page(tree, block("run; quickly", "true")).stderr
    assert "never closed" in run_page(tree, "<!-- doc-test: run -->\n```sh\ntrue\n").stderr


def test_home_is_a_folder_of_the_scratch(tree):
    result = run_page(tree, block("run", "touch ~/written && test -f home/written"))
    assert result.returncode == 0, result.stderr


def test_a_quoted_text_may_hold_a_semicolon(tree):
    result = run_page(tree, block("run; replace 'false' with 'true; echo ran'; output 'ran'", "false"))
    assert result.returncode == 0, result.stderr
