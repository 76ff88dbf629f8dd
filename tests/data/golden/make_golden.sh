#!/usr/bin/env bash
# Renders the golden images of tests/render/images_unchanged_gl_test.cpp: one linear half-float
# EXR per line of cases.txt, as
#   specula render SCENE <common options> [OPTION...] --out NAME.exr --force
# run from the repository root. Run it only when a change is meant to alter images, with the
# specula binary of that change, and commit the images with it.
#
# Usage: tests/data/golden/make_golden.sh SPECULA_BINARY [OUTPUT_DIR]
#   OUTPUT_DIR defaults to this script's folder (tests/data/golden).
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 SPECULA_BINARY [OUTPUT_DIR]" >&2
  exit 2
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../../.." && pwd)
binary=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
out=${2:-$here}
mkdir -p "$out"
out=$(cd "$out" && pwd)
[[ -x "$binary" ]] || { echo "$0: $1 is not an executable" >&2; exit 2; }

common=()
names=()
cd "$root"
while read -r name scene options; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  if [[ "$name" == "common:" ]]; then
    read -r -a common <<< "$scene $options"
    continue
  fi
  read -r -a extra <<< "$options"
  echo "$name: specula render $scene ${common[*]} ${extra[*]}"
  "$binary" render "$scene" "${common[@]}" "${extra[@]}" --out "$out/$name.exr" --force \
    > /dev/null
  names+=("$name")
done < "$here/cases.txt"

# Images no case makes any more (the test fails on them too).
for f in "$out"/*.exr; do
  [[ -e "$f" ]] || continue
  n=$(basename "$f" .exr)
  [[ " ${names[*]} " == *" $n "* ]] || echo "$0: $f belongs to no case in cases.txt" >&2
done
echo "${#names[@]} images in $out"
