#!/usr/bin/env bash
# Takes docs/screenshot.png of the explorer at 1280x800 under a virtual X server.
# Usage: scripts/screenshot.sh [output.png] [seconds to wait]   (needs xvfb, imagemagick)
# LIGHTLAB_BIN picks the binary (default: target/release/lightlab, built if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/screenshot.png}"
wait_s="${2:-6}"
bin="${LIGHTLAB_BIN:-target/release/lightlab}"
mkdir -p "$(dirname "$out")"
. scripts/xvfb-app.sh
xdotool mousemove 1279 799 2>/dev/null || true
sleep 0.5
import -window root "$out"
echo "wrote $out"
