#!/usr/bin/env bash
# Checks "Copy as C" in a real window: a virtual X server at 1280x800, the explorer started in a
# scratch folder holding a copy of a shipped scene as scene.toml (the Files tab's default path),
# Ctrl+O to open it, Ctrl+Shift+C to copy the command view's listing, then the X clipboard read
# back with xclip while the explorer (the clipboard's owner) still runs. Passes when the
# clipboard holds exactly what `lightlab code scene.toml` prints; fails loudly otherwise.
# Usage: scripts/check-clipboard.sh [SCENE.toml]   (needs xvfb, xdotool, xclip;
# LIGHTLAB_BIN picks the binary, default target/release/lightlab, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
scene_src="$(realpath "${1:-assets/scenes/nate-lightmaterial.toml}")"
bin="${LIGHTLAB_BIN:-target/release/lightlab}"
[ -x "$bin" ] || cargo build --release --locked --bin lightlab
bin="$(realpath "$bin")"
for tool in Xvfb xdotool xclip; do
    command -v "$tool" >/dev/null || { echo "FAIL: $tool is missing (scripts/install-deps.sh installs it)"; exit 1; }
done
work="$(mktemp -d)"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$work/xdg}"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
export DISPLAY=":${LIGHTLAB_DISPLAY:-96}"
Xvfb "$DISPLAY" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 & xvfb=$!
app=
cleanup() {
    for p in $app $xvfb; do kill "$p" 2>/dev/null || true; done
    rm -rf "$work"
}
trap cleanup EXIT
sleep 1
cp "$scene_src" "$work/scene.toml"
(cd "$work" && "$bin" code scene.toml) > "$work/want.c"
# The explorer in the scratch folder, from its defaults, storing nothing.
(cd "$work" && LIGHTLAB_FRESH=1 exec "$bin") > "$work/app.log" 2>&1 & app=$!
win=
for _ in $(seq 60); do
    win=$(xdotool search --name '^lightlab' 2>/dev/null | tail -1 || true)
    [ -n "$win" ] && break
    sleep 0.5
done
[ -n "$win" ] || { echo "FAIL: no lightlab window appeared"; cat "$work/app.log"; exit 1; }
sleep 3
# Keys go to the focused window through XTEST (the pointer over the window, out of the views).
xdotool mousemove --sync 640 10
xdotool windowfocus --sync "$win" 2>/dev/null || true
xdotool key ctrl+o
sleep 2
xdotool key ctrl+shift+c
sleep 1
kill -0 "$app" 2>/dev/null || { echo "FAIL: the explorer exited"; cat "$work/app.log"; exit 1; }
timeout 10 xclip -o -selection clipboard > "$work/got.c" || {
    echo "FAIL: xclip read nothing from the clipboard"; cat "$work/app.log"; exit 1;
}
if ! cmp -s "$work/want.c" "$work/got.c"; then
    echo "FAIL: the clipboard differs from lightlab code scene.toml:"
    diff -u "$work/want.c" "$work/got.c" | head -40 || true
    exit 1
fi
echo "PASS: the clipboard holds the $(wc -l < "$work/got.c")-line listing lightlab code prints for $(basename "$scene_src")"
