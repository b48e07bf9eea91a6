#!/usr/bin/env bash
# Writes the API reference of the public headers (docs/Doxyfile) to OUT/html, by default build/docs/html, and fails
# on any Doxygen warning or when the reference was not written (a folder that cannot be made, a full disk).
#   scripts/api_docs.sh [OUT]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/build/docs}")"
command -v doxygen > /dev/null || { echo "api_docs.sh: doxygen not found: run scripts/setup.sh" >&2; exit 1; }
mkdir -p "$out" 2> /dev/null || { echo "api_docs.sh: cannot make the output folder '$out'" >&2; exit 1; }
rm -rf "$out/html" "$out/warnings.log"
(cd "$root" && NBV_DOCS_OUT="$out" doxygen docs/Doxyfile) || { echo "api_docs.sh: doxygen failed" >&2; exit 1; }
if [ -s "$out/warnings.log" ]; then
    cat "$out/warnings.log" >&2
    echo "api_docs.sh: $(wc -l < "$out/warnings.log") warning line(s), in $out/warnings.log" >&2
    exit 1
fi
[ -s "$out/html/index.html" ] || { echo "api_docs.sh: '$out/html/index.html' was not written" >&2; exit 1; }
echo "API reference in $out/html/index.html"
