#!/usr/bin/env bash
# Checks that the project stands on its own: no file it carries names a
# path outside the repository (a workplace's /work/..., the ../shared of
# the machine it was written on). Someone who clones it has neither.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
pattern='/work/|\.\./shared'
folders=(apps bench docs domains fuzz maps scenarios src tests tools applications .ci README.md Makefile CMakeLists.txt)
present=()
for f in "${folders[@]}"; do [ -e "$f" ] && present+=("$f"); done
# This script names the pattern itself.
if found=$(grep -rIlE "$pattern" "${present[@]}" | grep -v '^tools/check-self-contained.sh$'); then
  echo "self-contained: these files name a path outside the repository:" >&2
  echo "$found" >&2
  exit 1
fi
# Binary files too (fuzz corpora), by their bytes.
if found=$(grep -rlaE "$pattern" fuzz); then
  echo "self-contained: these files name a path outside the repository:" >&2
  echo "$found" >&2
  exit 1
fi
echo "self-contained: no file names a path outside the repository"
