# shellcheck shell=bash
# Shared by tools/compare-povray and tools/bless-references (sourced, not run).
# Renders with POV-Ray 3.7 exactly the same way in both, so that references and comparisons
# agree.

POVRAY_INCLUDE_DIR=${POVRAY_INCLUDE_DIR:-/usr/share/povray-3.7/include}

die() {
  echo "$(basename "$0"): $*" >&2
  exit 2
}

# Runs a command as root: directly when root, else through sudo.
as_root() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$@"
  else
    die "need root or sudo to run: $*"
  fi
}

# Installs POV-Ray and its include files when either is missing. The package lists are only
# refreshed when the first attempt fails (a fresh machine has none).
ensure_povray() {
  if command -v povray >/dev/null 2>&1 && [ -d "$POVRAY_INCLUDE_DIR" ]; then
    return 0
  fi
  echo "$(basename "$0"): POV-Ray is missing; installing povray povray-includes" >&2
  if ! as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q povray povray-includes >&2; then
    if ! as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q >&2 ||
      ! as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q povray povray-includes >&2; then
      die "could not install POV-Ray (apt-get install povray povray-includes failed)"
    fi
  fi
  command -v povray >/dev/null 2>&1 || die "povray is still not on PATH after installing it"
}

# render_povray SCENE WIDTH HEIGHT OUTPUT.png LOG [EXTRA POV-RAY OPTIONS...]
# Renders SCENE without antialiasing, 8-bit PNG, 2 threads (override with +WTn in the extra
# options), from the scene's own folder, with that folder and the standard includes on the
# library path. POV-Ray writes everything to stderr; both streams go to LOG. Returns
# POV-Ray's exit status (non-zero also when it exited 0 but wrote no image).
render_povray() {
  local scene=$1 width=$2 height=$3 output=$4 log=$5
  shift 5
  local scene_path scene_dir
  scene_path=$(realpath -- "$scene") || return 2
  scene_dir=$(dirname -- "$scene_path")
  rm -f -- "$output"
  # POV-Ray splits option values at spaces unless they are in double quotes (which it cannot
  # escape, so a path containing one is refused).
  case "$scene_path$output$POVRAY_INCLUDE_DIR" in
    *'"'*) echo "POV-Ray cannot take a path containing a double quote" >"$log"; return 2 ;;
  esac
  (
    cd -- "$scene_dir" &&
      povray -D -A "+W$width" "+H$height" +WT2 +FN8 "+L\"$scene_dir\"" "+L\"$POVRAY_INCLUDE_DIR\"" "$@" \
        "+I\"$scene_path\"" "+O\"$output\""
  ) >"$log" 2>&1
  local status=$?
  if [ "$status" -eq 0 ] && [ ! -s "$output" ]; then
    echo "povray exited 0 but wrote no image to $output" >>"$log"
    status=1
  fi
  return "$status"
}

# The last lines of a log, indented, for an error message (progress lines use \r).
log_tail() {
  tr '\r' '\n' <"$1" | grep -av '^[[:space:]]*$' | tail -n "${2:-15}" | sed 's/^/    /'
}

# "0.123" seconds from POV-Ray's "Trace Time: ... (0.123 seconds)" line, or nothing.
povray_trace_seconds() {
  tr '\r' '\n' <"$1" | sed -n 's/^ *Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' | tail -n 1
}

# Seconds since an arbitrary origin, with microseconds (bash 5's EPOCHREALTIME).
now() {
  echo "${EPOCHREALTIME:-$(date +%s.%N)}"
}

elapsed() {
  awk -v start="$1" -v end="$2" 'BEGIN { printf "%.3f", end - start }'
}
