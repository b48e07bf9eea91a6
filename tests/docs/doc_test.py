#!/usr/bin/env python3
"""Runs the code blocks of a Markdown page as the page shows them, so that a renamed option, file or header fails CI
instead of a reader.

Every fenced block carries a marker on the line above it, an HTML comment that a Markdown viewer does not show:

  <!-- doc-test: run -->              a sh or python block: run in the page's scratch folder, blocks in page order
  <!-- doc-test: run; timeout 300; replace 'A' with 'B' -->
                                      the same with a budget in seconds, and with A (which must occur) replaced by B
                                      first: how a sweep of hours is run as a sweep of seconds, visibly, in the page
  <!-- doc-test: compile -->          a C++ program: compiled and linked against the installed package (pkg-config)
  <!-- doc-test: compile-and-run; file NAME -->
                                      compiled, then run in the scratch folder with the installed map NAME beside it
  <!-- doc-test: fragment NAME -->    C++ statements: compiled inside main() after the setup named NAME (below), with
                                      the block's own #include lines at the top of the file
  <!-- doc-test: cmake -->            lines of a consumer's CMakeLists.txt: configured and built against the package
  <!-- doc-test: usage PROGRAM -->    a synopsis: its options must be exactly those PROGRAM --help lists
  <!-- doc-test: paths -->            a folder listing: the path that starts each line must exist in the source tree
  <!-- doc-test: illustration: WHY --> not run; WHY says why (and what test covers it, if any)

Options: 'timeout S' (default 300 s), 'replace 'A' with 'B'' (A must occur), 'file NAME' (copy the installed map
NAME into the scratch folder first), 'copy SRC to DEST' (a file of the source tree), 'output 'TEXT'' (what the block
prints must hold TEXT: how a figure in the prose is checked), and 'then run' for a fragment.

A block without a marker fails the page. The scratch folder holds copies of the source tree's maps/, scripts/,
examples/, docs/, python/ and tests/ (a block that writes there leaves the sources alone), links to build/ and
benchmarks/, and PREFIX, a link to the installed package, so the page's own words (build/bin/nbv_explore,
PREFIX/bin/..., maps/...) run as written. HOME is a folder of the scratch, so what a block writes to ~ stays there.
Python blocks import the installed module.

  doc_test.py PAGE --source DIR --build DIR --prefix DIR --scratch DIR
"""

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass

FENCE = re.compile(r"^```(\w*)\s*$")
MARKER = re.compile(r"^<!-- doc-test: (.*) -->\s*$")
REPLACE = re.compile(r"^replace '(.*)' with '(.*)'$")
COPY = re.compile(r"^copy (\S+) to (\S+)$")
OUTPUT = re.compile(r"^output '(.*)'$")
MARKER_PART = re.compile(r"(?:[^;']|'[^']*')+")
LISTED_PATH = re.compile(r"^\s*([\w.<>-]+/[\w./<>-]*)")
OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*|-j)\b")
DEFAULT_TIMEOUT_S = 300  # a budget against a hang, with room for a loaded machine
COPIED_FOLDERS = ("maps", "scripts", "examples", "docs", "python", "tests")  # a block may write there
LINKED_FOLDERS = ("benchmarks",)  # 38 MB of results, which no block writes

# What a C++ fragment may take as given: a space, its SpaceInformation `si`, a problem `pdef` and a map `map`.
FRAGMENT_SETUPS = {
    "planning-problem": (
        [
            "#include <ompl/base/ProblemDefinition.h>",
            "#include <ompl/base/spaces/SE2StateSpace.h>",
            '#include "nbv/map/MapsFromMemory.hpp"',
        ],
        """
    const nbv::GridGeometry room(nbv::Position(0.0, 0.0), 0.05, 40, 40);  // a free 2 x 2 m room, unknown round it
    const std::vector<std::int8_t> cells(room.cellCount(), 0);
    auto map = std::make_shared<const nbv::OccupancyMap>(
        nbv::occupancyMapFromGrid(room, cells, nbv::GridGeometry(nbv::Position(-1.0, -1.0), 0.05, 80, 80)));
    auto space = std::make_shared<ompl::base::SE2StateSpace>();
    ompl::base::RealVectorBounds bounds(2);
    bounds.setLow(-1.0);
    bounds.setHigh(3.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
""",
    ),
}


@dataclass
class Block:
    line: int  # of the fence, 1-based
    language: str
    text: str
    marker: str = ""


class DocTestError(Exception):
    pass


def read_blocks(page):
    """The page's fenced blocks, each with the marker on the line above it ('' when there is none)."""
    with open(page, encoding="utf-8") as stream:
        lines = stream.read().split("\n")
    blocks, index = [], 0
    while index < len(lines):
        opening = FENCE.match(lines[index])
        if not opening:
            index += 1
            continue
        end = index + 1
        while end < len(lines) and lines[end].rstrip() != "```":
            end += 1
        if end == len(lines):
            raise DocTestError(f"{page}:{index + 1}: a code block that is never closed")
        marker = MARKER.match(lines[index - 1]) if index > 0 else None
        blocks.append(
            Block(
                index + 1,
                opening.group(1),
                "\n".join(lines[index + 1 : end]) + "\n",
                marker.group(1).strip() if marker else "",
            )
        )
        index = end + 1
    return blocks


def parse_marker(block, where):
    """Splits 'kind[: reason]; option ...; option ...' into the kind and its options."""
    if not block.marker:
        raise DocTestError(
            f"{where}: a {block.language or 'plain'} block without a doc-test marker (run it, or mark "
            "it '<!-- doc-test: illustration: WHY -->')"
        )
    if block.marker.startswith("illustration"):
        reason = block.marker[len("illustration") :].lstrip(":").strip()
        if not reason:
            raise DocTestError(f"{where}: an illustration must say why it is not run")
        return "illustration", {"reason": reason}
    kind, *rest = [part.strip() for part in MARKER_PART.findall(block.marker)]  # a quoted text may hold ";"
    kind, _, argument = kind.partition(" ")
    options = {
        "argument": argument.strip(),
        "replace": [],
        "timeout": DEFAULT_TIMEOUT_S,
        "files": [],
        "copies": [],
        "outputs": [],
        "then_run": False,
    }
    for option in rest:
        replacement = REPLACE.match(option)
        if replacement:
            options["replace"].append(replacement.groups())
        elif option.startswith("timeout "):
            options["timeout"] = float(option.split()[1])
        elif option.startswith("file "):
            options["files"].append(option.split(maxsplit=1)[1])
        elif COPY.match(option):
            options["copies"].append(COPY.match(option).groups())
        elif OUTPUT.match(option):
            options["outputs"].append(OUTPUT.match(option).group(1))
        elif option == "then run":
            options["then_run"] = True
        else:
            raise DocTestError(f"{where}: unknown doc-test option '{option}'")
    if kind not in ("run", "compile", "compile-and-run", "fragment", "cmake", "usage", "paths"):
        raise DocTestError(f"{where}: unknown doc-test kind '{kind}'")
    return kind, options


def replaced(text, replacements, where):
    for old, new in replacements:
        if old not in text:
            raise DocTestError(f"{where}: replace '{old}': the block no longer holds it")
        text = text.replace(old, new)
    return text


class Page:
    def __init__(self, page, args):
        self.page, self.args = page, args
        self.scratch = os.path.abspath(args.scratch)
        self.environment = dict(os.environ)
        self.environment["PKG_CONFIG_PATH"] = os.path.join(args.prefix, "lib", "pkgconfig")
        self.environment.pop("PYTHONPATH", None)
        self.environment["HOME"] = os.path.join(self.scratch, "home")  # a block's ~ and $HOME stay in the scratch
        self.python_path = ""

    def prepare(self):
        shutil.rmtree(self.scratch, ignore_errors=True)
        os.makedirs(self.scratch)
        for folder in COPIED_FOLDERS:
            shutil.copytree(
                os.path.join(self.args.source, folder),
                os.path.join(self.scratch, folder),
                ignore=shutil.ignore_patterns("__pycache__"),
            )
        for folder in LINKED_FOLDERS:
            os.symlink(os.path.join(os.path.abspath(self.args.source), folder), os.path.join(self.scratch, folder))
        os.symlink(os.path.abspath(self.args.build), os.path.join(self.scratch, "build"))
        os.symlink(os.path.abspath(self.args.prefix), os.path.join(self.scratch, "PREFIX"))
        os.makedirs(self.environment["HOME"])
        python_folders = glob.glob(os.path.join(os.path.abspath(self.args.prefix), "lib", "python3*", "dist-packages"))
        if python_folders:
            self.python_path = python_folders[0]

    def bring_files(self, options):
        for map_name in options["files"]:
            shutil.copy(os.path.join(self.args.prefix, "share", "nbv_explore", "maps", map_name), self.scratch)
        for source, destination in options["copies"]:
            shutil.copy(os.path.join(self.args.source, source), os.path.join(self.scratch, destination))

    def call(self, command, where, timeout, cwd=None):
        try:
            result = subprocess.run(
                command, cwd=cwd or self.scratch, env=self.environment, capture_output=True, text=True, timeout=timeout
            )
        except subprocess.TimeoutExpired:
            raise DocTestError(f"{where}: still running after its budget of {timeout:g} s") from None
        if result.returncode != 0:
            raise DocTestError(
                f"{where}: exit status {result.returncode}\n--- stdout\n{result.stdout[-3000:]}"
                f"\n--- stderr\n{result.stderr[-3000:]}"
            )
        return result.stdout

    def run(self, block, options, where):
        text = replaced(block.text, options["replace"], where)
        if block.language in ("sh", "bash", ""):
            return self.call(["bash", "-euo", "pipefail", "-c", text], where, options["timeout"])
        if block.language == "python":
            return self.call(
                ["env", f"PYTHONPATH={self.python_path}", "/usr/bin/python3", "-c", text], where, options["timeout"]
            )
        raise DocTestError(f"{where}: cannot run a {block.language} block")

    def compile_program(self, source, where, name):
        folder = os.path.join(self.scratch, "cpp")
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, f"{name}.cpp")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(source)
        flags = self.call(["pkg-config", "--cflags", "--libs", "nbv_explore"], where, 30).split()
        libdir = self.call(["pkg-config", "--variable=libdir", "nbv_explore"], where, 30).strip()
        binary = os.path.join(folder, name)
        self.call(["g++", "-O0", path, *flags, "-std=c++17", f"-Wl,-rpath,{libdir}", "-o", binary], where, 300)
        return binary

    def compile(self, block, kind, options, where):
        text = replaced(block.text, options["replace"], where)
        name = f"block_{block.line}"
        if kind == "fragment":
            if options["argument"] not in FRAGMENT_SETUPS:
                raise DocTestError(
                    f"{where}: no fragment setup '{options['argument']}' " f"(known: {', '.join(FRAGMENT_SETUPS)})"
                )
            includes, setup = FRAGMENT_SETUPS[options["argument"]]
            lines = text.split("\n")
            own_includes = [line for line in lines if line.startswith("#include")]
            body = "\n".join("    " + line for line in lines if not line.startswith("#include"))
            text = "\n".join(
                includes
                + own_includes
                + [
                    "#include <cstdint>",
                    "#include <memory>",
                    "#include <vector>",
                    "",
                    "int main()",
                    "{",
                    setup,
                    body,
                    "}",
                    "",
                ]
            )
        binary = self.compile_program(text, where, name)
        if kind == "compile-and-run" or options["then_run"]:
            return self.call([binary], where, options["timeout"])
        return ""

    def cmake(self, block, options, where):
        folder = os.path.join(self.scratch, f"cmake_{block.line}")
        os.makedirs(folder)
        shutil.copy(os.path.join(self.args.source, "tests", "docs", "my_planner.cpp"), folder)
        with open(os.path.join(folder, "CMakeLists.txt"), "w", encoding="utf-8") as stream:
            stream.write(
                "cmake_minimum_required(VERSION 3.16)\nproject(consumer CXX)\n"
                "add_executable(my_planner my_planner.cpp)\n" + replaced(block.text, options["replace"], where)
            )
        self.call(
            [
                "cmake",
                "-S",
                folder,
                "-B",
                os.path.join(folder, "build"),
                f"-DCMAKE_PREFIX_PATH={os.path.abspath(self.args.prefix)}",
            ],
            where,
            120,
        )
        self.call(["cmake", "--build", os.path.join(folder, "build"), "-j", "2"], where, 300)
        return self.call([os.path.join(folder, "build", "my_planner")], where, 60)

    def usage(self, block, options, where):
        program = options["argument"]
        help_text = self.call([os.path.join(self.scratch, program), "--help"], where, 60)
        shown, listed = set(OPTION.findall(block.text)), set(OPTION.findall(help_text))
        if shown != listed:
            raise DocTestError(
                f"{where}: the synopsis and {program} --help disagree: only in the page "
                f"{sorted(shown - listed)}, only in --help {sorted(listed - shown)}"
            )
        return ""

    def paths(self, block, where):
        for line in block.text.split("\n"):
            listed = LISTED_PATH.match(line)
            if listed and not glob.glob(os.path.join(self.args.source, re.sub(r"<\w+>", "*", listed.group(1)))):
                raise DocTestError(f"{where}: '{listed.group(1)}' is not in the source tree")
        return ""

    def check(self, block):
        where = f"{self.page}:{block.line}"
        kind, options = parse_marker(block, where)
        if kind == "illustration":
            return kind
        self.bring_files(options)
        if kind == "run":
            output = self.run(block, options, where)
        elif kind in ("compile", "compile-and-run", "fragment"):
            output = self.compile(block, kind, options, where)
        elif kind == "cmake":
            output = self.cmake(block, options, where)
        elif kind == "usage":
            output = self.usage(block, options, where)
        else:
            output = self.paths(block, where)
        for expected in options["outputs"]:
            if expected not in output:
                raise DocTestError(f"{where}: the output lacks '{expected}'; it was\n{output[-3000:]}")
        return kind


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("page")
    parser.add_argument("--source", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--prefix", required=True)
    parser.add_argument("--scratch", required=True)
    parser.add_argument("--only-markers", action="store_true", help="check the markers, run nothing")
    args = parser.parse_args()
    page_path = os.path.join(args.source, args.page)
    try:
        blocks = read_blocks(page_path)
        if args.only_markers:
            for block in blocks:
                parse_marker(block, f"{args.page}:{block.line}")
            print(f"{args.page}: {len(blocks)} blocks, every one marked")
            return 0
        page = Page(args.page, args)
        page.prepare()
        counts = {}
        for block in blocks:
            kind = page.check(block)
            counts[kind] = counts.get(kind, 0) + 1
            print(f"{args.page}:{block.line}: {kind}: ok", flush=True)
    except DocTestError as error:
        print(f"doc test failed: {error}", file=sys.stderr)
        return 1
    print(f"{args.page}: {len(blocks)} blocks:", ", ".join(f"{n} {kind}" for kind, n in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
