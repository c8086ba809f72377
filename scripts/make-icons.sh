#!/usr/bin/env bash
# Renders lightlab's icon, the lit sphere of assets/icon/icon.toml, with lightlab's own f64 CPU
# renderer at the usual icon sizes into assets/icon/hicolor/NxN/apps/lightlab.png (the freedesktop
# hicolor layout the .deb installs). The explorer's window icon is the 256 px one. The cli test
# `committed_icons_match_a_fresh_render_of_the_icon_scene` fails when a committed icon differs
# from a fresh render, so rerun this after changing the scene (or the renderer) and commit the PNGs.
#
#   scripts/make-icons.sh
#
# LIGHTLAB_BIN names the binary to use; without it the script builds one (release).
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${LIGHTLAB_BIN:-}"
if [ -z "$bin" ]; then
  cargo build --locked --release --bin lightlab >/dev/null
  bin="${CARGO_TARGET_DIR:-target}/release/lightlab"
fi
for n in 16 32 48 64 128 256 512; do
  dir="assets/icon/hicolor/${n}x${n}/apps"
  mkdir -p "$dir"
  "$bin" render --backend cpu assets/icon/icon.toml --size "${n}x${n}" -o "$dir/lightlab.png"
  echo "$dir/lightlab.png"
done
