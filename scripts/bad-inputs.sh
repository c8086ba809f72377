#!/usr/bin/env bash
# Runs lightlab on every kind of bad input and prints a Markdown table of the messages, as in
# docs/extremes.md's "Bad input" section. Usage: bash scripts/bad-inputs.sh [path/to/lightlab]
set -u
BIN="${1:-target/debug/lightlab}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
ok='[[light]]
type = "point"
position = [1.0, 1.0, 1.0]'
case_() { # name, file text
  printf '%s\n' "$2" > "$T/$1.toml"
}
case_ malformed 'model = "opengl"
[object'
case_ wrong-type '[material]
shininess = "high"'
case_ unknown-key 'brightness = 2.0'
case_ nan '[material]
diffuse = [nan, 0.5, 0.5]'
case_ inf '[camera]
fov_y = inf'
case_ out-of-range 'model = "opengl"
[material]
shininess = 200.0'
case_ cutoff 'model = "opengl"
[[light]]
type = "spot"
position = [0.0, 2.0, 0.0]
direction = [0.0, -1.0, 0.0]
cutoff = 95.0'
case_ negative-attenuation "$ok
attenuation = [1.0, -0.5, 0.0]"
case_ unused-key "$ok
exponent = 8.0"
case_ zero-direction '[[light]]
type = "directional"
direction = [0.0, 0.0, 0.0]'
case_ eye-at-target '[camera]
eye = [0.0, 0.0, 0.0]'
case_ missing-obj '[object]
obj = "missing.obj"'
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > "$T/bad-index.obj"
case_ obj-bad-index '[object]
obj = "bad-index.obj"'
printf '# nothing\n' > "$T/empty.obj"
case_ obj-empty '[object]
obj = "empty.obj"'
python3 -c "
import sys
with open('$T/huge.obj','w') as f:
    f.write('v 0 0 0\nv 1 0 0\nv 0 1 0\n')
    f.write('f 1 2 3\n' * 10_000_000)
"
case_ obj-10M-triangles '[object]
obj = "huge.obj"'
echo "| input | message |"
echo "|---|---|"
row() { # label, command...
  local label="$1"; shift
  local msg
  msg=$("$@" 2>&1 >/dev/null | head -3 | sed "s|$T/||g" | tr '\n' ' ' | sed 's/|/\\|/g; s/ *$//')
  echo "| $label | \`$msg\` |"
}
for f in malformed wrong-type unknown-key nan inf out-of-range cutoff negative-attenuation unused-key zero-direction eye-at-target missing-obj obj-bad-index obj-empty obj-10M-triangles; do
  row "$f" "$BIN" render "$T/$f.toml" -o "$T/out.png" --backend cpu
done
row "missing scene file" "$BIN" render "$T/nope.toml" -o "$T/out.png" --backend cpu
row "--size 100000x100000" "$BIN" render "$T/malformed.toml" -o "$T/out.png" --size 100000x100000
case_ fine "$ok"
row "unwritable output" "$BIN" render "$T/fine.toml" -o /proc/lightlab.png --backend cpu
printf '[{"position":[0,0,0]}]' > "$T/points.json"
row "eval: point without normal" "$BIN" eval "$T/fine.toml" "$T/points.json"
