#!/usr/bin/env bash
# cli_test.sh SOLIDRAY SOURCE_TESTS_DIR OUT_DIR
# The command line's contract: exit statuses, error messages with a caret, no partial or
# clobbered output files.
set -uo pipefail
solidray=$1 tests=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_status() {  # expect_status WANT DESCRIPTION -- COMMAND...
  local want=$1 what=$2; shift 3
  "$@" >"$out/stdout" 2>"$out/stderr"
  local got=$?
  [ "$got" -eq "$want" ] || fail "$what: exit status $got, expected $want; stderr: $(head -c 600 "$out/stderr")"
}

cat >"$out/good.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
light_source { <5, 5, -5> color rgb 1 }
sphere { 0, 1 pigment { color rgb <1, 0, 0> } }
POV
cat >"$out/broken.pov" <<'POV'
#version 3.7;
camera { location <0, 0, -4> look_at 0 }
sphere { <0, 0, 0>, 1 pigment { color Reddish } }
POV

# Success; the default output is SCENE.png beside the scene.
expect_status 0 "good scene" -- "$solidray" "$out/good.pov" -W 32 -H 24 -q
[ -s "$out/good.png" ] || fail "good scene: no good.png beside the scene"
[ -s "$out/stdout" ] && fail "good scene: stdout should stay empty"
expect_status 0 "POV-Ray spellings" -- "$solidray" +W32 +H24 "+O$out/pov.png" +WT1 -D -A "$out/good.pov" -q
[ -s "$out/pov.png" ] || fail "POV-Ray spellings: no output"
expect_status 0 "statistics" -- "$solidray" "$out/good.pov" -W 32 -H 24 -o "$out/stats.png"
grep -q "Mrays/s" "$out/stderr" || fail "statistics: no statistics block on stderr"
grep -q "camera" "$out/stderr" || fail "statistics: no ray counts"

# A broken scene: file:line:column, the source line, a caret; exit 1; no image.
expect_status 1 "broken scene" -- "$solidray" "$out/broken.pov" -W 32 -H 24 -o "$out/broken.png"
grep -q "broken.pov:3:" "$out/stderr" || fail "broken scene: no file:line: in '$(cat "$out/stderr")'"
grep -q "error:" "$out/stderr" || fail "broken scene: no 'error:'"
grep -q '\^' "$out/stderr" || fail "broken scene: no caret"
[ -e "$out/broken.png" ] && fail "broken scene: an image was written"

# A broken scene never replaces an existing good image.
cp "$out/good.png" "$out/keep.png"
expect_status 1 "broken scene over a good image" -- "$solidray" "$out/broken.pov" -W 32 -H 24 -o "$out/keep.png" -q
cmp -s "$out/good.png" "$out/keep.png" || fail "broken scene: the existing image was changed"

# Output formats: 16-bit PNG (+FN16 / --bit-depth 16), OpenEXR by extension or --format, and
# the first-hit images (--aov) beside the output, the same bytes for 1 and 2 threads.
png_depth() { od -An -tu1 -j24 -N1 "$1" | tr -d ' '; }
exr_magic() { od -An -tx1 -N4 "$1" | tr -d ' '; }
expect_status 0 "+FN16" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FN16 -o "$out/deep.png" -q
[ "$(png_depth "$out/deep.png")" = 16 ] || fail "+FN16: the PNG is not 16-bit"
expect_status 0 "--bit-depth 16 ppm" -- "$solidray" "$out/good.pov" -W 32 -H 24 --bit-depth 16 -o "$out/deep.ppm" -q
head -c 20 "$out/deep.ppm" | grep -q 65535 || fail "--bit-depth 16: the PPM's maxval is not 65535"
expect_status 0 ".exr output" -- "$solidray" "$out/good.pov" -W 32 -H 24 -o "$out/hdr.exr" -q
[ "$(exr_magic "$out/hdr.exr")" = 762f3101 ] || fail ".exr output: not an OpenEXR file"
expect_status 0 "--format exr" -- "$solidray" "$out/good.pov" -W 32 -H 24 --format exr -q
[ "$(exr_magic "$out/good.exr")" = 762f3101 ] || fail "--format exr: no SCENE.exr beside the scene"
for threads in 1 2; do
  expect_status 0 "--aov with $threads threads" -- "$solidray" "$out/good.pov" -W 40 -H 30 +A0.3 --threads $threads \
    --aov albedo,normal,depth -o "$out/aov$threads.png" -q
done
for aov in albedo.png normal.png depth.exr; do
  [ -s "$out/aov1.$aov" ] || fail "--aov: no aov1.$aov"
  cmp -s "$out/aov1.$aov" "$out/aov2.$aov" || fail "--aov: aov1.$aov differs between 1 and 2 threads"
done
[ "$(exr_magic "$out/aov1.depth.exr")" = 762f3101 ] || fail "--aov: the depth image is not OpenEXR"
expect_status 0 "--aov with an .exr image" -- "$solidray" "$out/good.pov" -W 20 -H 15 --aov normal -o "$out/aov.exr" -q
[ "$(exr_magic "$out/aov.normal.exr")" = 762f3101 ] || fail "--aov with .exr: no aov.normal.exr"
expect_status 64 "--aov with an unknown image" -- "$solidray" "$out/good.pov" --aov albedo,colour
# POV-Ray's other output letters: TGA (+FT, +FC), BMP (+FB), JPEG (+FJ), Radiance HDR (+FH).
magic() { od -An -tx1 -N"$2" "$1" | tr -d ' '; }
expect_status 0 "+FT (TGA)" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FT -q
[ "$(od -An -tx1 -j2 -N1 "$out/good.tga" | tr -d ' ')" = 02 ] || fail "+FT: good.tga is not an uncompressed TGA"
expect_status 0 "+FC (RLE TGA)" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FC -o "$out/rle.tga" -q
[ "$(od -An -tx1 -j2 -N1 "$out/rle.tga" | tr -d ' ')" = 0a ] || fail "+FC: not a run-length encoded TGA"
expect_status 0 ".bmp output" -- "$solidray" "$out/good.pov" -W 32 -H 24 -o "$out/x.bmp" -q
[ "$(magic "$out/x.bmp" 2)" = 424d ] || fail ".bmp output: not a BMP file"
expect_status 0 ".jpg output" -- "$solidray" "$out/good.pov" -W 32 -H 24 -o "$out/x.jpg" --jpeg-quality 90 -q
[ "$(magic "$out/x.jpg" 3)" = ffd8ff ] || fail ".jpg output: not a JPEG file"
expect_status 0 "+FH (Radiance HDR)" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FH -q
head -c 10 "$out/good.hdr" | grep -q '#?RADIANCE' || fail "+FH: good.hdr is not a Radiance file"
expect_status 64 "+FB with 16 bits" -- "$solidray" "$out/good.pov" +FB --bit-depth 16
expect_status 64 "+FX (no such format)" -- "$solidray" "$out/good.pov" +FX
expect_status 1 "--aov into a missing folder" -- "$solidray" "$out/good.pov" --aov depth -o "$out/none/x.png" -q

# Problems found before rendering.
expect_status 1 "missing scene" -- "$solidray" "$out/no-such.pov" -q
grep -q "no-such.pov" "$out/stderr" || fail "missing scene: the message does not name the file"
expect_status 1 "unwritable output" -- "$solidray" "$out/good.pov" -o "$out/no/such/dir/x.png" -q
expect_status 1 "unknown output format" -- "$solidray" "$out/good.pov" -o "$out/x.tiff" -q
expect_status 64 "width 0" -- "$solidray" "$out/good.pov" -W 0
expect_status 64 "unknown option" -- "$solidray" --frobnicate
expect_status 0 "--help" -- "$solidray" --help
grep -q "Exit status" "$out/stdout" || fail "--help does not document the exit statuses"
expect_status 0 "--version" -- "$solidray" --version

# --parse-only: parse and build, statistics, no image; -w / --werror for warnings.
expect_status 0 "--parse-only" -- "$solidray" "$out/good.pov" --parse-only -o "$out/parse-only.png"
[ -e "$out/parse-only.png" ] && fail "--parse-only wrote an image"
grep -q "parsed and built" "$out/stderr" || fail "--parse-only printed no statistics"
cat >"$out/warns.pov" <<'POV'
#version 3.7;
camera { location <0, 0, -4> look_at 0 }
sphere { 0, 1 pigment { color rgb 1 } finish { irid { 0.3 } } }
POV
expect_status 0 "a scene with warnings" -- "$solidray" "$out/warns.pov" -W 16 -H 12 -o "$out/warns.png"
grep -q "warning:" "$out/stderr" || fail "warnings were not printed"
expect_status 0 "-w" -- "$solidray" "$out/warns.pov" -W 16 -H 12 -o "$out/warns.png" -w
grep -q "warning:" "$out/stderr" && fail "-w did not silence the warnings"
rm -f "$out/werror.png"
expect_status 1 "--werror" -- "$solidray" "$out/warns.pov" -W 16 -H 12 -o "$out/werror.png" --werror
[ -e "$out/werror.png" ] && fail "--werror: an image was written"

# A runaway loop stops with an error naming it; a scene cannot read outside its folders.
printf '#while (1)\n#end\n' >"$out/endless.pov"
expect_status 1 "endless loop" -- timeout 20 "$solidray" "$out/endless.pov" --max-iterations 100000 -q
grep -q "endless.pov:1:1: error: more than 100000 loop iterations" "$out/stderr" ||
  fail "endless loop: unexpected message '$(head -c 300 "$out/stderr")'"
printf '#include "/etc/passwd"\n' >"$out/snoop.pov"
expect_status 1 "reading /etc/passwd" -- "$solidray" "$out/snoop.pov" -q
grep -q "is not allowed" "$out/stderr" || fail "reading /etc/passwd: not refused as expected"

# #fopen … write: a relative name lands beside the scene (not in the current directory);
# a folder outside the scene's is refused at the name, unless --allow-path names it.
mkdir -p "$out/writer/scene" "$out/writer/cwd" "$out/writer/elsewhere"
printf '#fopen F "note.txt" write\n#write (F, "n=", 2, "\\n")\n#fclose F\n' >"$out/writer/scene/note.pov"
expect_status 0 "#write beside the scene" -- env -C "$out/writer/cwd" "$solidray" ../scene/note.pov --parse-only -q
[ "$(cat "$out/writer/scene/note.txt" 2>/dev/null)" = "n=2" ] || fail "#write: no note.txt with n=2 beside the scene"
[ -e "$out/writer/cwd/note.txt" ] && fail "#write: note.txt written in the current directory"
printf '#fopen F "../elsewhere/x.txt" write\n' >"$out/writer/scene/escape.pov"
expect_status 1 "#write outside the scene's folder" -- "$solidray" "$out/writer/scene/escape.pov" --parse-only -q
grep -q "escape.pov:1:10: error: writing '.*' is not allowed" "$out/stderr" ||
  fail "#write outside: unexpected message '$(head -c 300 "$out/stderr")'"
grep -q '^ *\^$' "$out/stderr" || fail "#write outside: no caret"
[ -e "$out/writer/elsewhere/x.txt" ] && fail "#write outside: the file was written"
expect_status 0 "#write into an --allow-path folder" -- \
  "$solidray" "$out/writer/scene/escape.pov" --parse-only -q --allow-path "$out/writer/elsewhere"
[ -e "$out/writer/elsewhere/x.txt" ] || fail "#write with --allow-path: no file"
# Each frame of an animation parses again: `append` accumulates, `write` starts afresh
# (POV-Ray 3.7 wrote the same two files for this scene).
printf '#fopen A "log.txt" append\n#write (A, frame_number, " ", clock, "\\n")\n#fclose A\n#fopen W "last.txt" write\n#write (W, frame_number)\n' >"$out/writer/scene/frames.pov"
printf 'old\n' >"$out/writer/scene/log.txt"
expect_status 0 "#write in an animation" -- \
  "$solidray" "$out/writer/scene/frames.pov" -W 8 -H 6 -q --initial-frame 1 --final-frame 3 -o "$out/writer/frame.png"
[ "$(cat "$out/writer/scene/log.txt")" = "$(printf 'old\n1 0\n2 0.5\n3 1')" ] ||
  fail "#write in an animation: log.txt is '$(cat "$out/writer/scene/log.txt")'"
[ "$(cat "$out/writer/scene/last.txt")" = "3" ] || fail "#write in an animation: last.txt is not 3"

# Ctrl-C during a render: exit 2, no image, the existing image untouched. The scene is slow
# on purpose (24 lights, so 25 rays a pixel) so that the render is still running.
cat >"$out/slow.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
#for (I, 1, 24) light_source { <I, 5, -5> color rgb 0.04 } #end
sphere { 0, 1 pigment { color rgb <1, 0, 0> } }
plane { y, -1 pigment { color rgb 1 } }
POV
cp "$out/good.png" "$out/interrupted.png"
"$solidray" "$out/slow.pov" -W 3500 -H 3500 -o "$out/interrupted.png" -q &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
status=$?
[ "$status" -eq 2 ] || fail "Ctrl-C: exit status $status, expected 2"
cmp -s "$out/good.png" "$out/interrupted.png" || fail "Ctrl-C: the existing image was changed"
ls "$out" | grep -q tmp && fail "Ctrl-C: a temporary file was left behind"

# A successful run ends with _exit (app/main.cpp, end_process): what it printed must still
# arrive through a pipe, and the image must be complete (the same bytes as a second render).
"$solidray" "$out/good.pov" --parse-only 2>&1 | grep -q "parsed and built" ||
  fail "--parse-only through a pipe: the summary did not arrive"
"$solidray" "$out/good.pov" -W 32 -H 24 -o "$out/piped.png" 2>&1 | grep -q "wrote" ||
  fail "render through a pipe: the statistics did not arrive"
cmp -s "$out/good.png" "$out/piped.png" || fail "render through a pipe: the image differs from good.png"

# An animation: one numbered file per frame (padded to the last frame's digits), each
# parsed with its own clock; a frame range that holds no frame is a usage error.
cat > "$out/moving.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at 0 }
light_source { <2, 5, -5> color rgb 1 }
#if (frame_number = 10 & clock_on) sphere { <-1 + clock, 0, 0>, 0.5 pigment { rgb 1 } } #end
sphere { <-1 + 2 * clock, 0, 0>, 0.5 pigment { color rgb <1, 0, 0> } }
POV
expect_status 0 "animation" -- "$solidray" "$out/moving.pov" -W 16 -H 12 +KFI9 +KFF11 -o "$out/anim.png" -q
for f in 09 10 11; do [ -s "$out/anim$f.png" ] || fail "animation: anim$f.png was not written"; done
[ -e "$out/anim.png" ] && fail "animation: an unnumbered anim.png was written"
cmp -s "$out/anim09.png" "$out/anim11.png" && fail "animation: frames 9 and 11 are the same image"
expect_status 0 "animation subset" -- "$solidray" "$out/moving.pov" -W 16 -H 12 --final-frame 11 --initial-frame 9 \
  --subset-start 10 --subset-end 10 -o "$out/sub.png" -q
cmp -s "$out/anim10.png" "$out/sub10.png" || fail "animation subset: frame 10 differs from the full run's"
[ -e "$out/sub09.png" ] && fail "animation subset: frame 9 was rendered"
expect_status 64 "animation: final frame before the initial one" -- "$solidray" "$out/moving.pov" +KFI5 +KFF2 -q

# Alpha output (+UA): PNG colour type 6 at 8 and 16 bits, 32-bit TGA and BMP, an A channel in
# OpenEXR; PPM, JPEG and HDR warn and are written without alpha; -UA after +UA turns it off;
# an INI file's Output_Alpha=on turns it on.
png_colour_type() { od -An -tu1 -j25 -N1 "$1" | tr -d ' '; }
expect_status 0 "+UA PNG" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA -o "$out/alpha.png" -q
[ "$(png_colour_type "$out/alpha.png")" = 6 ] || fail "+UA PNG: colour type is not RGBA"
expect_status 0 "+UA +FN16" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA +FN16 -o "$out/alpha16.png" -q
[ "$(png_colour_type "$out/alpha16.png")$(png_depth "$out/alpha16.png")" = 616 ] || fail "+UA +FN16: not 16-bit RGBA"
# Grey output: +FNg a 16-bit grey PNG (colour type 0), with +UA grey-alpha (4); +FPg a PGM;
# other formats are refused before anything is rendered.
expect_status 0 "+FNg" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FNg -o "$out/grey.png" -q
[ "$(png_colour_type "$out/grey.png")$(png_depth "$out/grey.png")" = 016 ] || fail "+FNg: not a 16-bit grey PNG"
expect_status 0 "+FNg +UA" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FNg +UA -o "$out/grey-alpha.png" -q
[ "$(png_colour_type "$out/grey-alpha.png")" = 4 ] || fail "+FNg +UA: not grey with alpha"
expect_status 0 "+FPg" -- "$solidray" "$out/good.pov" -W 32 -H 24 +FPg -o "$out/grey.ppm" -q
[ "$(head -c 2 "$out/grey.ppm")" = P5 ] || fail "+FPg: not a PGM file"
expect_status 64 "--grayscale TGA" -- "$solidray" "$out/good.pov" -W 32 -H 24 --grayscale -o "$out/grey.tga" -q
[ -e "$out/grey.tga" ] && fail "--grayscale TGA: a file was written"
expect_status 0 "+UA -UA" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA -UA -o "$out/no-alpha.png" -q
[ "$(png_colour_type "$out/no-alpha.png")" = 2 ] || fail "+UA -UA: the PNG still has alpha"
printf 'Output_Alpha=on\n' >"$out/alpha.ini"
expect_status 0 "Output_Alpha=on" -- "$solidray" "$out/alpha.ini" "$out/good.pov" -W 32 -H 24 -o "$out/ini-alpha.png" -q
cmp -s "$out/alpha.png" "$out/ini-alpha.png" || fail "Output_Alpha=on: not the +UA image"
expect_status 0 "+UA +FT" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA +FT -o "$out/alpha.tga" -q
[ "$(od -An -tu1 -j16 -N2 "$out/alpha.tga" | tr -s ' ')" = " 32 40" ] || fail "+UA +FT: not a 32-bit TGA with alpha bits"
expect_status 0 "+UA +FB" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA +FB -o "$out/alpha.bmp" -q
[ "$(od -An -tu1 -j28 -N1 "$out/alpha.bmp" | tr -d ' ')" = 32 ] || fail "+UA +FB: not a 32-bit BMP"
expect_status 0 "+UA +FP" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA +FP -o "$out/alpha.ppm"
grep -q "PPM files have no alpha channel" "$out/stderr" || fail "+UA +FP: no warning about the missing alpha"
[ -s "$out/alpha.ppm" ] || fail "+UA +FP: no image"
expect_status 1 "+UA +FP --werror" -- "$solidray" "$out/good.pov" -W 32 -H 24 +UA +FP --werror -o "$out/alpha-werror.ppm"
[ -e "$out/alpha-werror.ppm" ] && fail "+UA +FP --werror: an image was written"

# A degenerate camera (right of zero length with an angle: every camera ray NaN) renders the
# background with a warning; it used to abort inside Embree (found by the render fuzzer).
cat >"$out/flat-camera.pov" <<'POV'
#version 3.7;
camera { location <0, 0, -4> look_at 0 right 0 angle 50 }
light_source { <5, 5, -5> color rgb 1 }
sphere { 0, 1 pigment { color rgb 1 } }
POV
expect_status 0 "a camera with right 0" -- "$solidray" "$out/flat-camera.pov" -W 16 -H 12 -o "$out/flat-camera.png"
grep -q "warning: 192 rays had coordinates beyond" "$out/stderr" || fail "right 0: no warning about the untraceable rays"
[ -s "$out/flat-camera.png" ] || fail "right 0: no image"

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
