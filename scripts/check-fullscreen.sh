#!/usr/bin/env bash
# Checks presentation mode's full-screen request in a real window: a virtual X server at
# 1920x1080 with a window manager (openbox; Xvfb alone has none to honour the request), the
# explorer at its default size, F5 pressed twice. Passes when the first F5 makes the window
# cover the screen with _NET_WM_STATE_FULLSCREEN set, and the second gives back the window's
# old place and size. Usage: scripts/check-fullscreen.sh   (needs xvfb, openbox, xdotool,
# x11-utils; LIGHTLAB_BIN picks the binary, default target/release/lightlab)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${LIGHTLAB_BIN:-target/release/lightlab}"
[ -x "$bin" ] || cargo build --release
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"
export DISPLAY=":${LIGHTLAB_DISPLAY:-97}"
Xvfb "$DISPLAY" -screen 0 1920x1080x24 -nolisten tcp & xvfb=$!
wm= app=
cleanup() { for p in $app $wm $xvfb; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
sleep 1
openbox >/dev/null 2>&1 & wm=$!
sleep 1
LIGHTLAB_FRESH=1 "$bin" & app=$!
win=
for _ in $(seq 30); do
    win=$(xdotool search --name '^lightlab' 2>/dev/null | tail -1 || true)
    [ -n "$win" ] && break
    sleep 0.5
done
[ -n "$win" ] || { echo "FAIL: no lightlab window appeared"; exit 1; }
sleep 3
geometry() { xdotool getwindowgeometry --shell "$win" | grep -E '^(X|Y|WIDTH|HEIGHT)=' | tr '\n' ' '; }
fullscreen() { xprop -id "$win" _NET_WM_STATE | grep -c _NET_WM_STATE_FULLSCREEN || true; }
before=$(geometry)
xdotool windowactivate --sync "$win" >/dev/null 2>&1 || true
xdotool key --window "$win" F5
sleep 3
during=$(geometry); during_fs=$(fullscreen)
xdotool key --window "$win" F5
sleep 3
after=$(geometry); after_fs=$(fullscreen)
echo "before:      $before"
echo "after F5:    $during (fullscreen state: $during_fs)"
echo "after F5 F5: $after (fullscreen state: $after_fs)"
[ "$during" = "X=0 Y=0 WIDTH=1920 HEIGHT=1080 " ] || { echo "FAIL: the window does not cover the screen"; exit 1; }
[ "$during_fs" = 1 ] || { echo "FAIL: _NET_WM_STATE_FULLSCREEN not set"; exit 1; }
[ "$after" = "$before" ] && [ "$after_fs" = 0 ] || { echo "FAIL: leaving presentation mode did not restore the window"; exit 1; }
echo "PASS: F5 goes full screen and back"
