#!/usr/bin/env bash
# image_test.sh SOLIDRAY IMGDIFF SCENE REFERENCE OUT_DIR WIDTH HEIGHT MIN_PSNR MAX_VISIBLE_SHARE [IMGDIFF OPTIONS...]
# (extra options, e.g. --blur 4 --max-mean-difference 3, go to solidray-imgdiff)
# Renders SCENE with solidray and compares it with the reference image within the tolerances.
set -euo pipefail
solidray=$1 imgdiff=$2 scene=$3 reference=$4 out_dir=$5 width=$6 height=$7 min_psnr=$8 max_share=$9
mkdir -p "$out_dir"
name=$(basename "$scene" .pov)
out="$out_dir/$name.png"
rm -f "$out"
# POV-Ray switches after the size on the scene's "// reference: povray WxH" line (+A0.3 -J)
# were given to POV-Ray for the reference; solidray gets the same.
read -r -a switches <<<"$(sed -n -E 's|^[[:space:]]*//[[:space:]]*reference:[[:space:]]*povray[[:space:]]+[0-9]+[xX][0-9]+[[:space:]]+(.*)$|\1|p' -- "$scene" | head -n 1)"
(cd "$(dirname "$scene")" && "$solidray" "$scene" -W "$width" -H "$height" "${switches[@]}" -o "$out" -q)
"$imgdiff" "$out" "$reference" --min-psnr "$min_psnr" --max-visible-share "$max_share" "${@:10}"
