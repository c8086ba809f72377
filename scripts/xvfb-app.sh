# Sourced by the screenshot scripts: starts a virtual X server at 1280x800 and the explorer
# (fresh state) on it, exports DISPLAY, and kills both on exit.
# Set before sourcing: bin (the lightlab binary), wait_s (seconds to wait for the window);
# optional LIGHTLAB_DISPLAY (display number, default 99).
[ -x "$bin" ] || cargo build --release
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
chmod 700 "$XDG_RUNTIME_DIR"
export DISPLAY=":${LIGHTLAB_DISPLAY:-99}"
Xvfb "$DISPLAY" -screen 0 1280x800x24 -nolisten tcp &
xvfb=$!
app=
cleanup() {
    [ -n "$app" ] && kill "$app" 2>/dev/null || true
    kill "$xvfb" 2>/dev/null || true
}
trap cleanup EXIT
sleep 1
# LIGHTLAB_ARGS: arguments for the explorer (e.g. "--lesson illumination --step 3").
LIGHTLAB_FRESH=1 "$bin" ${LIGHTLAB_ARGS:-} &
app=$!
sleep "$wait_s"
