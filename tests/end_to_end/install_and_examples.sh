#!/usr/bin/env bash
# Installs the build into a temporary prefix, then builds and runs the downstream examples against it alone:
# the CMake package (find_package(nbv_explore)) for both, the pkg-config file for one more build of the first.
#   install_and_examples.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
test -f "$prefix/lib/cmake/nbv_explore/nbv_exploreConfigVersion.cmake"
test -L "$prefix/lib/libnbv_ompl_plugins.so.0"
test -L "$prefix/lib/libnbv_session.so.0"

for example in next_best_view benchmark episode; do
    cmake -S "$source/examples/$example" -B "$work/$example" -DCMAKE_PREFIX_PATH="$prefix" \
          -DCMAKE_BUILD_TYPE=Release > "$work/$example.configure.log"
    cmake --build "$work/$example" -j 2 > "$work/$example.build.log"
done

(cd / && "$work/next_best_view/next_best_view") | tee "$work/next_best_view.out"  # from any folder
grep -q "^Exact solution: next-best view from" "$work/next_best_view.out"
# A map of ours (one layer of cells, below the band a 3D map is cut at) is read as it is; a start off the map is an
# error that says so, not an abort.
read -r x y _ < "$prefix/share/nbv_explore/maps/maze_coverage_50.pose"
"$work/next_best_view/next_best_view" "$prefix/share/nbv_explore/maps/maze_coverage_50.bt" "$x" "$y" |
    grep -q "next-best view from"
if "$work/next_best_view/next_best_view" "$prefix/share/nbv_explore/maps/geb079.bt" 500 500 2> "$work/nbv_off_map.err"
then exit 1; fi
grep -q "^next_best_view: " "$work/nbv_off_map.err"
if "$work/next_best_view/next_best_view" "$prefix/share/nbv_explore/maps/geb079.bt" abc 1 2> "$work/nbv_bad_x.err"
then exit 1; fi
grep -q "X must be a number (m), got 'abc'" "$work/nbv_bad_x.err"

# The session layer finds the installed maze from the installed library, whatever folder the host runs in, and a
# bad map is refused with its name.
(cd / && "$work/episode/episode") | tee "$work/episode.out"
grep -qE "^nearest_frontier on $prefix/share/nbv_explore/maps/maze_20x20.yaml: time_limit after 120 s" "$work/episode.out"
if "$work/episode/episode" /nonexistent.yaml 2> "$work/episode.err"; then exit 1; fi
grep -q "cannot load map '/nonexistent.yaml'" "$work/episode.err"

(cd "$work" && "$work/benchmark/decision_benchmark" "$work/decision.log" 3)
ompl_benchmark_statistics "$work/decision.log" -d "$work/decision.db" > "$work/statistics.log"
python3 - "$work/decision.db" <<'PY'
import sqlite3, sys
names = {row[0] for row in sqlite3.connect(sys.argv[1]).execute(
    "SELECT plannerConfigs.name FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id")}
expected = {"geometric_overshoot_rrt", "geometric_rh_nbv", "geometric_rrt_frontier", "geometric_nearest_frontier",
            "geometric_RRT"}
assert expected <= names, names
print("benchmark log loaded:", sorted(names))
PY

# A consumer that asks for C++14 still compiles every file as C++17: the installed targets carry cxx_std_17.
consumer="$work/cxx14_consumer"
cmake -S "$source/tests/end_to_end/cxx14_consumer" -B "$consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
      -DNEXT_BEST_VIEW_SOURCE="$source/examples/next_best_view/next_best_view.cpp" \
      > "$work/cxx14_consumer.configure.log"
cmake --build "$consumer" -j 2 > "$work/cxx14_consumer.build.log"
python3 - "$consumer/compile_commands.json" <<'PY'
import json, re, sys
commands = json.load(open(sys.argv[1]))
assert len(commands) == 2, commands
for entry in commands:
    standards = re.findall(r"-std=\S+", entry["command"])
    assert standards and standards[-1] in ("-std=c++17", "-std=gnu++17"), (entry["file"], standards)
print("C++14 consumer compiled as C++17:", [entry["file"].rsplit("/", 1)[-1] for entry in commands])
PY
"$consumer/bounded_map" | grep -q "frontier cells: 56"
"$consumer/next_best_view_cxx14" | grep -q "next-best view from"

# The pkg-config file alone is enough to build against the package too. OMPL's and OctoMap's .pc files add older
# -std flags, so the C++17 flag goes last. The .pc file gives no run path (docs/using_the_plugin.md says why), so
# the binary is linked with the one the documentation gives, and must carry it.
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
libdir="$(pkg-config --variable=libdir nbv_explore)"
g++ -O1 "$source/examples/next_best_view/next_best_view.cpp" -DNBV_MAPS_DIR="\"$prefix/share/nbv_explore/maps\"" \
    $(pkg-config --cflags --libs nbv_explore) -std=c++17 -Wl,-rpath,"$libdir" -o "$work/next_best_view_pkgconfig"
readelf -d "$work/next_best_view_pkgconfig" | grep -E "R(UN)?PATH" | grep -qF "$libdir"
env -u LD_LIBRARY_PATH "$work/next_best_view_pkgconfig" | grep -q "next-best view from"
# The Python module imports from the prefix alone (not from the build tree), and finds the installed maps.
python_dir="$(ls -d "$prefix"/lib/python3*/dist-packages 2>/dev/null | head -n 1)"
if [ -n "$python_dir" ]; then
    (cd "$work" && env PYTHONPATH="$python_dir" /usr/bin/python3 - "$prefix" <<'PY'
import sys
import nbv_explore
prefix = sys.argv[1]
assert nbv_explore.__file__.startswith(prefix), nbv_explore.__file__
assert nbv_explore.default_map_path().startswith(prefix), nbv_explore.default_map_path()
summary = nbv_explore.run_episode(nbv_explore.default_map_path(), planner="nearest_frontier", time_limit=30)
assert summary["coverage"] > 0.0, summary
print("python module from the prefix:", nbv_explore.__version__, summary["outcome"])
PY
    )
fi
echo "install and examples passed"
