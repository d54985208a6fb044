#!/usr/bin/env bash
# povray_examples.sh SOLIDRAY [MIN_PERCENT] [EXAMPLES_DIR] [JOBS]
# Parses every .pov file of Debian's povray-examples package with `solidray --parse-only`
# (from the scene's folder, as POV-Ray users run them; an animation with an INI file beside
# it that names the scene and a Final_Frame: its first frame through that INI, else clock 0), prints each
# failure with its first error line, and fails when fewer than MIN_PERCENT (default 90) of
# the scenes pass. Exits 77 (skipped) when the examples are not installed.
# The scenes are parsed from a copy in a temporary folder: some write files beside themselves
# (#fopen … write), which must not land in the installed examples; gzipped examples
# (.pov.gz) are decompressed there.
set -uo pipefail
solidray=$(realpath "$1")
min_percent=${2:-90}
examples=${3:-/usr/share/doc/povray/examples}
jobs=${4:-2}

if [ ! -d "$examples" ]; then
  echo "povray_examples: $examples not found (apt-get install povray-examples); skipped"
  exit 77
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The whole tree, so that scenes find their include files and images beside them; a gzipped
# copy (Debian has shipped both forms) decompressed.
cp -r "$examples" "$work/examples" || { echo "povray_examples: cannot copy $examples"; exit 1; }
examples=$work/examples
if [ -n "$(find "$examples" -name '*.pov.gz' -print -quit)" ]; then
  find "$examples" -name '*.gz' -exec gunzip -f {} +
fi

mapfile -t scenes < <(find "$examples" -name '*.pov' | LC_ALL=C sort)
if [ "${#scenes[@]}" -eq 0 ]; then
  echo "povray_examples: no .pov files in $examples; skipped"
  exit 77
fi

# One scene: prints "PASS<TAB>scene" or "FAIL<TAB>scene<TAB>first error line".
parse_one() {
  local scene=$1 dir log ini=${1%.pov}.ini first
  local args=("$scene")
  dir=$(dirname "$scene")
  if [ -f "$ini" ] && grep -qi "^ *Input_File_Name *= *$(basename "$scene")" "$ini" && grep -qi '^ *Final_Frame' "$ini"; then
    first=$(grep -i -m1 '^ *Initial_Frame *=' "$ini" | sed 's/.*= *//; s/[^0-9-].*//')
    args=("$ini" "+SF${first:-1}" "+EF${first:-1}")
  fi
  log=$(mktemp -p "$work")
  (cd "$dir" && timeout 20 "$solidray" "${args[@]}" --parse-only -q -L "$dir" -W 320 -H 240 \
      -o "$work/out.png" >"$log" 2>&1)
  local status=$?
  if [ "$status" -eq 0 ]; then
    printf 'PASS\t%s\n' "$scene"
  else
    local why
    if [ "$status" -eq 124 ]; then why="timed out after 20 s"
    else why=$(grep -m1 -E ': error: ' "$log" || head -n1 "$log"); fi
    why=${why//"$examples/"/}  # the copy's folder: the paths read as the examples' own
    printf 'FAIL\t%s\t%s\n' "$scene" "${why:-exit status $status, no message}"
  fi
  rm -f "$log"
}
export -f parse_one
export solidray work examples

printf '%s\0' "${scenes[@]}" | xargs -0 -n1 -P"$jobs" bash -c 'parse_one "$1"' _ >"$work/results"

total=${#scenes[@]}
passed=$(grep -c '^PASS' "$work/results")
failed=$((total - passed))
if [ "$failed" -gt 0 ]; then
  echo "Failures:"
  grep '^FAIL' "$work/results" | LC_ALL=C sort | while IFS=$'\t' read -r _ scene why; do
    printf '  %s\n      %s\n' "${scene#"$examples"/}" "$why"
  done
fi
percent=$(awk -v p="$passed" -v t="$total" 'BEGIN { printf "%.1f", 100 * p / t }')
echo "povray_examples: $passed of $total scenes parse ($percent%; required: $min_percent%)"
awk -v p="$passed" -v t="$total" -v m="$min_percent" 'BEGIN { exit !(100 * p >= m * t) }'
