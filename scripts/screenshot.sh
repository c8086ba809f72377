#!/usr/bin/env bash
# Takes docs/screenshot.png of the explorer at 1280x800 under a virtual X server.
# Usage: scripts/screenshot.sh [output.png] [seconds to wait]   (needs xvfb, imagemagick)
# LIGHTLAB_BIN picks the binary (default: target/release/lightlab, built if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/screenshot.png}"
wait_s="${2:-6}"
bin="${LIGHTLAB_BIN:-target/release/lightlab}"
[ -x "$bin" ] || cargo build --release
mkdir -p "$(dirname "$out")"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"
display=":${LIGHTLAB_DISPLAY:-99}"
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp &
xvfb=$!
app=
cleanup() {
    [ -n "$app" ] && kill "$app" 2>/dev/null || true
    kill "$xvfb" 2>/dev/null || true
}
trap cleanup EXIT
sleep 1
DISPLAY="$display" LIGHTLAB_FRESH=1 "$bin" &
app=$!
sleep "$wait_s"
DISPLAY="$display" xdotool mousemove 1279 799 2>/dev/null || true
sleep 0.5
DISPLAY="$display" import -window root "$out"
echo "wrote $out"
