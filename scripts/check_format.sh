#!/usr/bin/env bash
# Fails, listing the files, when a C or C++ file of the repository is not as clang-format (.clang-format) writes it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.c')
unformatted=()
for file in "${files[@]}"; do
    if ! clang-format --dry-run --Werror "$file" > /dev/null 2>&1; then
        unformatted+=("$file")
    fi
done
if [ ${#unformatted[@]} -gt 0 ]; then
    echo "check_format: not clang-formatted (run clang-format -i on them):" >&2
    printf '  %s\n' "${unformatted[@]}" >&2
    exit 1
fi
echo "check_format: ${#files[@]} files formatted"
