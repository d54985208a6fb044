#!/usr/bin/env bash
# threads_test.sh SOLIDRAY SCENE OUT_DIR [OPTION...]: the image must not depend on the thread
# count. The options (e.g. +A0.1 +J) go to both renders.
set -euo pipefail
solidray=$1 scene=$2 out_dir=$3
shift 3
mkdir -p "$out_dir"
"$solidray" "$scene" -W 160 -H 120 --threads 1 "$@" -o "$out_dir/one.png" -q
"$solidray" "$scene" -W 160 -H 120 --threads 2 "$@" -o "$out_dir/two.png" -q
cmp "$out_dir/one.png" "$out_dir/two.png"
echo "1 thread and 2 threads wrote the same bytes"
