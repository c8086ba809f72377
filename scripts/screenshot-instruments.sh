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
# As shot, with the pointer left where it is (a tab that reads the pixel under it).
shot_here() { sleep 1.5; import -window root "docs/instruments-$1.png"; echo "wrote docs/instruments-$1.png"; }
click 661 17          # the top bar's Instruments toggle: the dock opens below the views
click 560 130 2.5     # pin a point on the lit side of the sphere (the screen view, above the dock)
shot inspector
click 487 460 2.5     # Plots (the dock's tab bar)
shot plots
click 623 460 3       # Terms
shot terms
click 695 460 3       # Factors: N·L of the light over the sphere
xdotool mousemove 560 670   # the pointer on the map: its N·L written out and marked on the bar
shot_here factors
click 785 460 3       # Over-range: the stripes are in the screen view
shot over-range
click 881 460 3       # Compare: the split is across the screen view
shot compare
