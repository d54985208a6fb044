#!/usr/bin/env bash
# Replays every fuzz/regressions/*.pov through `solidray --parse-only` (or, with --render,
# renders it at 8×6 on one thread, as the render fuzzer does): a scene error (status 1) or
# success (0) passes; a signal (crash, sanitizer abort), a hang (60 s) or any other status fails.
# Usage: regressions_test.sh SOLIDRAY REGRESSIONS_DIR [--render]
set -uo pipefail
solidray=$1
dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mode=(--parse-only)
[ "${3:-}" = --render ] && mode=(-W 8 -H 6 --threads 1 -o "$work/image.png")
count=0
failed=0
for scene in "$dir"/*.pov; do
  [ -e "$scene" ] || continue
  count=$((count + 1))
  # A copy in an empty folder: the scene reads nothing beside it (as in the fuzzer).
  cp "$scene" "$work/scene.pov"
  timeout -s KILL 60 "$solidray" "${mode[@]}" -q --max-iterations 100000 "$work/scene.pov" >"$work/log" 2>&1
  status=$?
  if [ "$status" -ne 0 ] && [ "$status" -ne 1 ]; then
    echo "FAIL: $(basename "$scene"): exit status $status"
    tail -n 20 "$work/log"
    failed=$((failed + 1))
  fi
done
echo "$count regression inputs, $failed failed"
[ "$failed" -eq 0 ]
