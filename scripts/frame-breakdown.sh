#!/usr/bin/env bash
# Where the explorer's frame goes: the release binary in a real window (Xvfb 1280x800, the
# software adapter unless the machine has a GPU), N orbiting frames per row, each row showing
# only some views or keeping the camera still. Prints the app's own median frame time and the
# process's CPU seconds per frame (user + sys over all threads, start-up included). The last
# row runs with lavapipe's fragment shading switched off (Mesa's LP_PERF=no_shade: the window
# shows nothing useful, and other drivers ignore it): what is left is the CPU work outside the
# fragment shaders, so the difference to the still row is what llvmpipe spends shading egui's
# pass.
#   bash scripts/frame-breakdown.sh [FRAMES] [LIGHTS]      (needs xvfb; builds --release)
set -euo pipefail
cd "$(dirname "$0")/.."
FRAMES=${1:-40}; LIGHTS=${2:-8}
[ -n "${LIGHTLAB_BIN:-}" ] || cargo build --release --locked --quiet
BIN=${LIGHTLAB_BIN:-${CARGO_TARGET_DIR:-target}/release/lightlab}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/lightlab-xdg}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
if [ -z "${DISPLAY:-}" ]; then
  Xvfb :97 -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 & XVFB=$!
  trap 'kill $XVFB' EXIT; export DISPLAY=:97; sleep 1
fi
echo "| views | camera | median frame ms | CPU ms per frame |"
echo "|---|---|---|---|"
row() { # VIEWS STILL [LP_PERF]
  local out cpu
  out=$( { /usr/bin/time -f "cpu %U %S" env ${3:+LP_PERF=$3} LIGHTLAB_FRESH=1 LIGHTLAB_BENCH_FRAMES=$FRAMES LIGHTLAB_BENCH_LIGHTS=$LIGHTS \
      LIGHTLAB_BENCH_VIEWS="$1" ${2:+LIGHTLAB_BENCH_STILL=1} "$BIN"; } 2>&1 )
  cpu=$(echo "$out" | awk '/^cpu /{printf "%.1f", ($2 + $3) * 1000 / '"$FRAMES"'}')
  local camera=orbiting; [ -n "$2" ] && camera=still
  [ -n "${3:-}" ] && camera="$camera, LP_PERF=$3"
  echo "| $1 | $camera | $(echo "$out" | grep -oE 'median [0-9.]+' | cut -d' ' -f2) | $cpu |"
}
row screen,world,command ""
row screen,world,command 1
row screen ""
row world ""
row command ""
row screen,world,command 1 no_shade
