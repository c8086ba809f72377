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
MAX_TRIANGLES=${MAX_TRIANGLES:-1500000}
MAX_FACE_VERTICES=${MAX_FACE_VERTICES:-500000}
MAX_EVALUATIONS=${MAX_EVALUATIONS:-1000000}

python3 - "$WORK" "$MAX_TRIANGLES" "$MAX_FACE_VERTICES" "$MAX_EVALUATIONS" <<'EOF'
import math, os, struct, sys, zlib
work, max_tri, max_face, max_eval = sys.argv[1], *map(int, sys.argv[2:])

def soup_obj(path, triangles):
    # Every triangle with three vertices of its own: the most vertices (and memory) a
    # triangle can bring.
    with open(path, "w") as f:
        for t in range(triangles):
            x, y = t % 1000, t // 1000
            f.write(f"v {x} {y} 0\nv {x + 1} {y} 0\nv {x} {y + 1} {(t % 7) / 7}\n")
        f.write("".join(f"f {3 * t + 1} {3 * t + 2} {3 * t + 3}\n" for t in range(triangles)))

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
soup_obj(j("tri-limit.obj"), max_tri)
soup_obj(j("tri-over.obj"), max_tri + 1)
polygon_obj(j("poly-limit.obj"), max_face)
polygon_obj(j("poly-over.obj"), max_face + 1)
scene(j("tri-limit.toml"), "tri-limit.obj")
scene(j("tri-over.toml"), "tri-over.obj")
scene(j("tri-limit-copy.toml"), "tri-limit.obj")
scene(j("poly-limit.toml"), "poly-limit.obj")
scene(j("poly-over.toml"), "poly-over.obj")
scene(j("sphere.toml"))
scene(j("lights64.toml"), lights=64)
points(j("eval-limit.json"), max_eval // 64)
points(j("eval-over.json"), max_eval // 64 + 1)
# 3464 × 3464 = 11 999 296 pixels: the largest square at the 12 MP limit; 8192² is past it.
png(j("limit-a.png"), 3464, 3464, 40)
png(j("limit-b.png"), 3464, 3464, 41)
os.makedirs(j("lesson"))
scene(j("lesson/s.toml"))
open(j("lesson/a.md"), "w").write("A step.\n")
open(j("lesson/lesson.toml"), "w").write(
    'title = "L"\n[[step]]\ntitle = "One"\nscene = "s.toml"\ntext = "a.md"\n')
png(j("big-a.png"), 6324, 6324, 40)
png(j("big-b.png"), 6324, 6324, 41)
png(j("over.png"), 8192, 8192, 40)
EOF

cd "$WORK"
# name | command (run in $WORK, output discarded; stderr's first line kept)
CASE_LIST=(
  "obj-triangles-at-limit|render tri-limit.toml -o out.png --backend cpu --size 64x64"
  "obj-triangles-over-limit|render tri-over.toml -o out.png --backend cpu --size 64x64"
  "grade-two-objs-at-limit|grade tri-limit.toml --target tri-limit-copy.toml --size 64x64"
  "obj-polygon-at-limit|render poly-limit.toml -o out.png --backend cpu --size 64x64"
  "obj-polygon-over-limit|render poly-over.toml -o out.png --backend cpu --size 64x64"
  "eval-at-limit|eval lights64.toml eval-limit.json"
  "eval-over-limit|eval lights64.toml eval-over.json"
  "obj-triangles-at-limit-gpu|render tri-limit.toml -o out.png --backend gpu --size 512x512"
  "render-cpu-12MP|render sphere.toml -o out.png --backend cpu --size 3464x3464"
  "render-gpu-12MP|render sphere.toml -o out.png --backend gpu --size 3464x3464"
  "render-gpu-12MP-msaa4|render sphere.toml -o out.png --backend gpu --size 3464x3464 --msaa 4"
  "render-gpu-40MP|render sphere.toml -o out.png --backend gpu --size 6324x6324"
  "lesson-handout-12MP|render --lesson lesson -o handout/ --backend cpu --size 3464x3464"
  "compare-12MP|compare limit-a.png limit-b.png --diff diff.png"
  "compare-40MP|compare big-a.png big-b.png --diff diff.png"
  "compare-67MP|compare over.png over.png"
)
printf '%-26s %-6s %-10s %-9s %s\n' case status peak_MB wall_s "first line of stderr"
for entry in "${CASE_LIST[@]}"; do
  name=${entry%%|*}
  cmd=${entry#*|}
  if [ -n "${CASES:-}" ] && [[ " $CASES " != *" $name "* ]]; then continue; fi
  rm -rf out.png diff.png handout
  set +e
  # shellcheck disable=SC2086
  ( ulimit -v "$VMEM_KB"; exec "$TIME" -o time.txt -f '%M %e' "$BIN" $cmd >/dev/null 2>stderr.txt )
  status=$?
  set -e
  # GNU time exits with the command's status, or 128 + the signal that stopped it.
  read -r kb wall < <(tail -n 1 time.txt) || true
  if grep -q '^Command terminated by signal' time.txt; then
    status="sig$(sed -n 's/^Command terminated by signal \([0-9]*\).*/\1/p' time.txt)"
  fi
  first=$( (grep -v '^Command ' stderr.txt || true) | head -n 1 | cut -c1-110)
  printf '%-26s %-6s %-10s %-9s %s\n' "$name" "$status" "$(( ${kb:-0} / 1024 ))" "$wall" "$first"
done
[ "${KEEP:-0}" = 1 ] && echo "inputs kept in $WORK"
exit 0
