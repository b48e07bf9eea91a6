#!/usr/bin/env bash
# Fails, listing the files, when a file of the repository is not as its formatter writes it: C and C++ files as
# clang-format (.clang-format), Python files as black (pyproject.toml), CMake files as cmake-format
# (.cmake-format.yaml). scripts/setup.sh installs all three.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
unformatted=()
count=0
check() {  # check FIX_COMMAND CHECK_COMMAND... -- FILES...
    local fix=$1
    shift
    local command=()
    while [ "$1" != "--" ]; do
        command+=("$1")
        shift
    done
    shift
    for file in "$@"; do
        count=$((count + 1))
        if ! "${command[@]}" "$file" > /dev/null 2>&1; then
            unformatted+=("$file   ($fix)")
        fi
    done
}
mapfile -t cpp < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.c')
mapfile -t python < <(git ls-files '*.py')
mapfile -t cmake < <(git ls-files 'CMakeLists.txt' '*/CMakeLists.txt' '*.cmake' '*.cmake.in')
check "clang-format -i" clang-format --dry-run --Werror -- "${cpp[@]}"
check "black" black --check --quiet -- "${python[@]}"
check "cmake-format -i" cmake-format --check -- "${cmake[@]}"
if [ ${#unformatted[@]} -gt 0 ]; then
    echo "check_format: not formatted (run the command given on each):" >&2
    printf '  %s\n' "${unformatted[@]}" >&2
    exit 1
fi
echo "check_format: ${count} files formatted (${#cpp[@]} C/C++, ${#python[@]} Python, ${#cmake[@]} CMake)"
