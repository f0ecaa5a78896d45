#!/usr/bin/env bash
# Fails when two module libraries define the same external symbol: the linker would then pick one
# of them silently for every program that links both (a one-definition-rule violation).
# Usage: check_duplicate_symbols.sh LIB.a...
set -euo pipefail
[ $# -ge 2 ] || { echo "need at least two libraries" >&2; exit 2; }
duplicates=$(for lib in "$@"; do
    nm -C --defined-only "$lib" | awk -v lib="$(basename "$lib")" '$2 ~ /^[TDBR]$/ { $1 = ""; $2 = ""; sub(/^  /, ""); print lib "\t" $0 }'
  done | sort -t$'\t' -k2,2 -k1,1 -u | awk -F'\t' '$2 == prev && $1 != prevlib { print prevlib " and " $1 ": " $2 } { prev = $2; prevlib = $1 }')
if [ -n "$duplicates" ]; then
  echo "Symbols defined in more than one library:"
  echo "$duplicates"
  exit 1
fi
echo "No symbol is defined in two of the $# libraries."
