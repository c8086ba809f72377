#!/usr/bin/env bash
# The explorer's frame with each instrument tab open (and closed), orbiting, in a real window
# (Xvfb 1280x800, the software adapter unless the machine has a GPU): the frame benchmark
# (LIGHTLAB_BENCH_FRAMES, LIGHTLAB_BENCH_LIGHTS, LIGHTLAB_BENCH_INSTRUMENTS) run PAIRS times a
# tab. With a second binary (BASE) the two are run in turn, A B A B, and each pair's ratio
# (this build / BASE) is printed beside the two medians, and likewise the process's CPU time per
# frame (user + sys over all threads, start-up included: less sensitive to a loaded machine).
#   bash scripts/frame-instruments.sh [PAIRS] [BASE]      (needs xvfb; builds --release)
#   LIGHTLAB_BIN=path  to measure that binary instead of building one
#   LIGHTLAB_TABS="Terms Compare"  to measure only those (closed is "none")
set -euo pipefail
cd "$(dirname "$0")/.."
PAIRS=${1:-3}; BASE=${2:-}
FRAMES=${LIGHTLAB_BENCH_FRAMES:-60}; LIGHTS=${LIGHTLAB_BENCH_LIGHTS:-8}
TABS=${LIGHTLAB_TABS:-none Inspector Plots Energy Terms Factors Over-range Compare}
[ -n "${LIGHTLAB_BIN:-}" ] || cargo build --release --locked --quiet
BIN=${LIGHTLAB_BIN:-${CARGO_TARGET_DIR:-target}/release/lightlab}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/lightlab-xdg}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
if [ -z "${DISPLAY:-}" ]; then
  Xvfb :97 -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 & XVFB=$!
  trap 'kill $XVFB' EXIT; export DISPLAY=:97; sleep 1
fi
median() { # BIN TAB -> "median-frame-ms cpu-ms-per-frame"
  local tab=$2 out
  [ "$tab" = none ] && tab=
  out=$( { /usr/bin/time -f "cpu %U %S" env LIGHTLAB_FRESH=1 LIGHTLAB_BENCH_FRAMES="$FRAMES" \
      LIGHTLAB_BENCH_LIGHTS="$LIGHTS" ${tab:+LIGHTLAB_BENCH_INSTRUMENTS=$tab} timeout 300 "$1"; } 2>&1 )
  echo "$(echo "$out" | grep -oE 'median [0-9.]+' | tail -1 | cut -d' ' -f2)" \
    "$(echo "$out" | awk '/^cpu /{printf "%.1f", ($2 + $3) * 1000 / '"$FRAMES"'}')"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", a / b }'; }
echo "load: $(uptime | sed 's/.*load average/load average/')"
if [ -n "$BASE" ]; then
  echo "| tab | pair | median ms | base median ms | ratio | CPU ms/frame | base CPU ms/frame | CPU ratio |"
  echo "|---|---|---|---|---|---|---|---|"
else
  echo "| tab | run | median frame ms | CPU ms per frame |"
  echo "|---|---|---|---|"
fi
for tab in $TABS; do
  name=$tab; [ "$tab" = none ] && name=closed
  for k in $(seq "$PAIRS"); do
    read -r a ac <<<"$(median "$BIN" "$tab")"
    if [ -n "$BASE" ]; then
      read -r b bc <<<"$(median "$BASE" "$tab")"
      echo "| $name | $k | $a | $b | $(ratio "$a" "$b") | $ac | $bc | $(ratio "$ac" "$bc") |"
    else
      echo "| $name | $k | $a | $ac |"
    fi
  done
done
echo "load: $(uptime | sed 's/.*load average/load average/')"
