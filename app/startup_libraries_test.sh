#!/usr/bin/env bash
# startup_libraries_test.sh SOLIDRAY
# The libraries the dynamic loader maps at every start of the program. OpenEXR and the three
# libraries it brings (Iex, IlmThread, Imath) are loaded only when an EXR file is written or
# read (src/image/exr_io.cpp); linking them again would cost every run ~3,700 symbol
# relocations (docs/performance.md). libjpeg likewise lives in a module (jpeg_io.cpp).
# tinyobjloader is compiled in (parser_meshes.cpp).
set -uo pipefail
solidray=$1
needed=$(readelf -d "$solidray" | grep NEEDED) || { echo "FAIL: readelf -d $solidray gave no NEEDED entries"; exit 1; }
failures=0
grep -q 'libembree3' <<<"$needed" || { echo "FAIL: Embree is not among the NEEDED libraries:"; echo "$needed"; failures=1; }
if grep -E 'OpenEXR|Iex|IlmThread|Imath|libjpeg|tinyobjloader' <<<"$needed"; then
  echo "FAIL: the libraries above are loaded at start-up (OpenEXR and libjpeg belong in the dlopen'd modules)"
  failures=1
fi
exit $failures
