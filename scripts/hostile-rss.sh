#!/usr/bin/env bash
# The largest accepted inputs (each at its limit) and a few past them, run under `ulimit -v`:
# prints, per case, the exit status, the first line of standard error, the peak resident set
# size and the wall time, so that the memory budget (docs/files-from-others.md) is shown.
#
#   scripts/hostile-rss.sh [BINARY]      (default: target/debug/lightlab)
#
# Environment: VMEM_KB, the `ulimit -v` of each case (default 8388608, 8 GiB: virtual memory,
# well above the budget's resident memory, which lavapipe's reservations need); KEEP=1 keeps
# the generated inputs (in a temporary folder, printed at the end); CASES, a space-separated
# list of case names to run (default: all). Needs python3 and GNU time (/usr/bin/time).
set -euo pipefail

BIN=$(realpath "${1:-target/debug/lightlab}")
VMEM_KB=${VMEM_KB:-8388608}
TIME=/usr/bin/time
[ -x "$TIME" ] || { echo "needs GNU time at /usr/bin/time (Debian: apt-get install time)" >&2; exit 1; }
WORK=$(mktemp -d "${TMPDIR:-/tmp}/lightlab-rss.XXXXXX")
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$WORK"' EXIT

# The limits, read from the binary's own messages would be circular: they are the documented ones.
MAX_TRIANGLES=${MAX_TRIANGLES:-1000000}
MAX_FACE_VERTICES=${MAX_FACE_VERTICES:-100000}
MAX_EVALUATIONS=${MAX_EVALUATIONS:-1000000}

python3 - "$WORK" "$MAX_TRIANGLES" "$MAX_FACE_VERTICES" "$MAX_EVALUATIONS" <<'EOF'
import math, os, struct, sys, zlib
work, max_tri, max_face, max_eval = sys.argv[1], *map(int, sys.argv[2:])

def grid_obj(path, triangles):
    # A k×k grid of vertices has 2(k-1)² triangles; the last row of quads is cut to fit.
    k = math.isqrt(triangles // 2) + 2
    with open(path, "w") as f:
        for j in range(k):
            f.write("".join(f"v {i} {j} {((i * 7 + j * 3) % 11) / 11}\n" for i in range(k)))
        n = 0
        for j in range(k - 1):
            row = []
            for i in range(k - 1):
                a = j * k + i + 1
                for tri in ((a, a + 1, a + k + 1), (a, a + k + 1, a + k)):
                    if n < triangles:
                        row.append("f %d %d %d\n" % tri)
                        n += 1
            f.write("".join(row))
        assert n == triangles, (n, triangles)

def polygon_obj(path, vertices):
    with open(path, "w") as f:
        for i in range(vertices):
            t = 2 * math.pi * i / vertices
            f.write(f"v {math.cos(t)} {math.sin(t)} 0\n")
        f.write("f " + " ".join(str(i + 1) for i in range(vertices)) + "\n")

def scene(path, obj=None, lights=1):
    with open(path, "w") as f:
        f.write('model = "opengl"\n[object]\n')
        f.write(f'obj = "{obj}"\n' if obj else 'shape = "sphere"\ndetail = 64\n')
        for i in range(lights):
            f.write(f'[[light]]\ntype = "point"\nposition = [{i % 5 - 2}.0, 1.0, 2.0]\n')

def points(path, n):
    p = '{"position":[0.1,0.2,0.9],"normal":[0,0,1]}'
    with open(path, "w") as f:
        f.write("[" + ",".join([p] * n) + "]")

def png(path, w, h, value):
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    row = b"\0" + bytes([value]) * (3 * w)
    z = zlib.compressobj(1)
    data = b"".join(z.compress(row) for _ in range(h)) + z.flush()
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", data) + chunk(b"IEND", b""))

j = lambda n: os.path.join(work, n)
grid_obj(j("tri-limit.obj"), max_tri)
grid_obj(j("tri-over.obj"), max_tri + 1)
polygon_obj(j("poly-limit.obj"), max_face)
polygon_obj(j("poly-over.obj"), max_face + 1)
scene(j("tri-limit.toml"), "tri-limit.obj")
scene(j("tri-over.toml"), "tri-over.obj")
scene(j("poly-limit.toml"), "poly-limit.obj")
scene(j("poly-over.toml"), "poly-over.obj")
scene(j("sphere.toml"))
scene(j("lights64.toml"), lights=64)
points(j("eval-limit.json"), max_eval // 64)
points(j("eval-over.json"), max_eval // 64 + 1)
# 6324 × 6324 = 39 992 976 pixels: the largest square at the 40 MP limit; 8192² is past it.
png(j("limit-a.png"), 6324, 6324, 40)
png(j("limit-b.png"), 6324, 6324, 41)
png(j("over.png"), 8192, 8192, 40)
EOF

cd "$WORK"
# name | command (run in $WORK, output discarded; stderr's first line kept)
CASE_LIST=(
  "obj-triangles-at-limit|render tri-limit.toml -o out.png --backend cpu --size 64x64"
  "obj-triangles-over-limit|render tri-over.toml -o out.png --backend cpu --size 64x64"
  "obj-polygon-at-limit|render poly-limit.toml -o out.png --backend cpu --size 64x64"
  "obj-polygon-over-limit|render poly-over.toml -o out.png --backend cpu --size 64x64"
  "eval-at-limit|eval lights64.toml eval-limit.json"
  "eval-over-limit|eval lights64.toml eval-over.json"
  "render-cpu-40MP|render sphere.toml -o out.png --backend cpu --size 6324x6324"
  "render-gpu-40MP|render sphere.toml -o out.png --backend gpu --size 6324x6324"
  "compare-40MP|compare limit-a.png limit-b.png --diff diff.png"
  "compare-67MP|compare over.png over.png"
)
printf '%-26s %-6s %-10s %-9s %s\n' case status peak_MB wall_s "first line of stderr"
for entry in "${CASE_LIST[@]}"; do
  name=${entry%%|*}
  cmd=${entry#*|}
  if [ -n "${CASES:-}" ] && [[ " $CASES " != *" $name "* ]]; then continue; fi
  rm -f out.png diff.png
  set +e
  # shellcheck disable=SC2086
  ( ulimit -v "$VMEM_KB"; exec "$TIME" -o time.txt -f '%x %M %e' "$BIN" $cmd >/dev/null 2>stderr.txt )
  set -e
  read -r status kb wall < <(tail -n 1 time.txt) || true
  first=$(grep -v '^Command ' stderr.txt | head -n 1 | cut -c1-110)
  printf '%-26s %-6s %-10s %-9s %s\n' "$name" "$status" "$(( ${kb:-0} / 1024 ))" "$wall" "$first"
done
[ "${KEEP:-0}" = 1 ] && echo "inputs kept in $WORK"
exit 0
