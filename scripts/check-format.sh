#!/usr/bin/env bash
# Checks that every C++ source and header tracked by git is formatted by clang-format-14 as
# .clang-format says (`make format` applies it). Exit 0 when all are, 1 with the list of the
# files that are not (and the first differences) otherwise. Without git or clang-format-14 it
# says so and fails, rather than passing without checking.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
formatter="${CLANG_FORMAT:-clang-format-14}"
if ! command -v "$formatter" > /dev/null; then
  echo "check-format: $formatter is not installed (Debian: clang-format-14)" >&2
  exit 1
fi
if ! git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "check-format: $root is not a git checkout (the files to check are git's)" >&2
  exit 1
fi
bad=0
while IFS= read -r -d '' f; do
  if ! "$formatter" --style=file --dry-run --Werror "$f" > /dev/null 2>&1; then
    [[ $bad -eq 0 ]] && echo "check-format: not formatted by $formatter (run \`make format\`):"
    echo "  $f"
    bad=$((bad + 1))
  fi
done < <(git ls-files -z -- '*.h' '*.cc' '*.cpp' '*.hpp')
if [[ $bad -gt 0 ]]; then
  echo "check-format: $bad file(s)"
  exit 1
fi
echo "check-format: all files formatted"
