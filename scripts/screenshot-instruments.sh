#!/usr/bin/env bash
# Takes docs/instruments-*.png: the explorer's teaching instruments, docked below the views,
# at 1280x800 under a virtual X server (the default scene, a point pinned on the sphere, then
# each tab).
# Usage: scripts/screenshot-instruments.sh [seconds to wait for the window]
# Needs xvfb, xdotool and imagemagick. LIGHTLAB_BIN picks the binary (default: release).
# The clicks are at fixed positions of the default 1280x800 layout.
set -euo pipefail
cd "$(dirname "$0")/.."
wait_s="${1:-8}"
bin="${LIGHTLAB_BIN:-target/release/lightlab}"
mkdir -p docs
LIGHTLAB_DISPLAY="${LIGHTLAB_DISPLAY:-98}"
. scripts/xvfb-app.sh
click() { xdotool mousemove "$1" "$2" click 1; sleep "${3:-1.5}"; }
shot() { xdotool mousemove 1279 799; sleep 0.8; import -window root "docs/instruments-$1.png"; echo "wrote docs/instruments-$1.png"; }
click 661 17          # the top bar's Instruments toggle: the dock opens below the views
click 560 130 2.5     # pin a point on the lit side of the sphere (the screen view, above the dock)
shot inspector
click 487 460 2.5     # Plots (the dock's tab bar)
shot plots
click 550 460 3       # Terms
shot terms
click 636 460 3       # Over-range: the stripes are in the screen view
shot over-range
click 733 460 3       # Compare: the split is across the screen view
shot compare
