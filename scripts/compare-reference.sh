#!/usr/bin/env bash
# Two builds of the f64 reference renderer, image for image: every shipped scene, the Mesa-peer
# scenes (scripts/mesa-peer/scenes.py) and every step and contact sheet of every shipped lesson,
# rendered with `render --backend cpu` by both binaries at 2048x2048 and 333x211, and the PNG
# files compared byte for byte (cmp). Prints one line per differing file and a count; exits 1
# if any file differs or is missing on one side. The two builds must use the same PNG encoder
# settings (otherwise compare decoded pixels instead).
#
#   bash scripts/compare-reference.sh BASE_BIN NEW_BIN [SIZE ...]
#
# SIZE defaults to "2048x2048 333x211". No test needs this script.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BASE_BIN NEW_BIN [SIZE ...]" >&2; exit 2; }
BASE=$1; NEW=$2; shift 2
SIZES=("$@"); [ ${#SIZES[@]} -gt 0 ] || SIZES=(2048x2048 333x211)
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/.." && pwd)
WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT
python3 "$HERE/mesa-peer/scenes.py" "$WORK/peer" >/dev/null
SCENES=("$ROOT"/assets/scenes/*.toml "$WORK"/peer/*.toml)
LESSONS=$(cd "$ROOT/assets/lessons" && ls)

render_all() { # BIN OUT_DIR SIZE
  local bin=$1 out=$2 size=$3
  mkdir -p "$out/scenes"
  for s in "${SCENES[@]}"; do
    "$bin" render --backend cpu --size "$size" -o "$out/scenes/$(basename "$s" .toml).png" "$s" >/dev/null
  done
  for l in $LESSONS; do
    "$bin" render --backend cpu --size "$size" --lesson "$l" -o "$out/lessons/$l" >/dev/null
  done
}

differ=0; compared=0
for size in "${SIZES[@]}"; do
  render_all "$BASE" "$WORK/base/$size" "$size"
  render_all "$NEW" "$WORK/new/$size" "$size"
  while IFS= read -r f; do
    rel=${f#"$WORK/base/"}
    compared=$((compared + 1))
    if [ ! -f "$WORK/new/$rel" ]; then
      echo "missing in NEW: $rel"; differ=$((differ + 1))
    elif ! cmp -s "$f" "$WORK/new/$rel"; then
      echo "differs: $rel"; differ=$((differ + 1))
    fi
  done < <(find "$WORK/base/$size" -name '*.png' | sort)
  extra=$(find "$WORK/new/$size" -name '*.png' | wc -l)
  base_count=$(find "$WORK/base/$size" -name '*.png' | wc -l)
  if [ "$extra" -ne "$base_count" ]; then
    echo "at $size NEW wrote $extra PNGs, BASE $base_count"; differ=$((differ + 1))
  fi
done
echo "$compared PNGs compared, $differ differing"
[ "$differ" -eq 0 ]
