#!/usr/bin/env bash
# lightlab against Mesa's OpenGL, side by side in one run: Mesa's llvmpipe drawing the classic
# tutor's workload (fixed-function per-vertex lighting, and a GLSL 1.20 per-fragment shader
# reading the same gl_LightSource state) against lightlab's headless wgpu path on the same
# machine and the same scenes (scenes.py writes them). A frame is clear + draw + finish + read
# back the whole image, the median of FRAMES after a warm-up; each pair runs PEER_REPEAT times
# (default 2), interleaved, and each side keeps its best median.
#
#   bash scripts/mesa-peer/setup.sh          # once: Mesa's EGL + GL (Debian packages)
#   bash scripts/mesa-peer/run.sh [FRAMES]   # prints a Markdown table (builds --release)
#
# LIGHTLAB_BIN picks the lightlab binary (default: target/release/lightlab, built if missing).
# PEER_JSON=FILE also writes the rows as JSON. No test needs this script.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd); FRAMES=${1:-30}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/lightlab-xdg}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
SCENES=$(mktemp -d); trap 'rm -rf "$SCENES"' EXIT
python3 "$HERE/scenes.py" "$SCENES" >/dev/null
BIN=${LIGHTLAB_BIN:-}
if [ -z "$BIN" ]; then
  (cd "$ROOT" && cargo build --release --locked --quiet) && BIN=${CARGO_TARGET_DIR:-$ROOT/target}/release/lightlab
fi
python3 - "$HERE" "$BIN" "$FRAMES" "$SCENES" <<'PY'
import json, os, subprocess, sys
here, bin_, frames, scenes = sys.argv[1:5]
rows = [("20k", 1, "512x512"), ("20k", 8, "512x512"), ("130k", 8, "1920x1080")]
def lightlab(scene, size):
    out = subprocess.run([bin_, "bench", "--own-setting", "--json", "--frames", frames, "--size", size, scene],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["scenes"][0]["median_ms"]
def mesa(tris, lights, size, m):
    out = subprocess.run([sys.executable, os.path.join(here, "gl_peer_bench.py"), "--tris", tris, "--lights", str(lights),
                          "--size", size, "--mode", m, "--frames", frames, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads([l for l in out.splitlines() if l.startswith("{")][0])["rb_med_ms"]
res = []
print("| work | shading | Mesa llvmpipe ms | lightlab ms | ratio |")
print("|---|---|---|---|---|")
for tris, lights, size in rows:
    for m, shading in (("ff", "vertex"), ("glsl", "pixel")):
        scene = os.path.join(scenes, f"peer_{tris}_{lights}_{shading}.toml")
        p, q = [], []
        for _ in range(int(os.environ.get("PEER_REPEAT", "2"))):
            p.append(mesa(tris, lights, size, m)); q.append(lightlab(scene, size))
        r = {"tris": tris, "lights": lights, "size": size, "shading": shading, "mesa_ms": min(p), "lightlab_ms": min(q)}
        r["ratio"] = r["lightlab_ms"] / r["mesa_ms"]; res.append(r)
        print(f"| {tris} tris, {size}, {lights} light{'s' if lights > 1 else ''} | {shading} | {r['mesa_ms']:.1f} | {r['lightlab_ms']:.1f} | {r['ratio']:.2f} |")
if os.environ.get("PEER_JSON"):
    json.dump(res, open(os.environ["PEER_JSON"], "w"), indent=1)
PY
