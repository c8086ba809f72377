#!/usr/bin/env bash
# Makes a class of 30 submissions over the shipped exercises (for each of the five steps, three
# correct answers, two untouched starts and one with a locked field changed), grades it in one
# command into an HTML class report, prints the report to PDF in a real headless browser
# (Debian's chromium), and checks the PDF: every row's images in it and nothing fetched from
# the network. It prints the report's size and the PDF's page count.
#
#   scripts/print-class-report.sh [OUT_DIR]
#
# Needs chromium and pdfinfo (poppler-utils): scripts/install-deps.sh installs both.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-$(mktemp -d)}"
mkdir -p "$out"
bin="${LIGHTLAB_BIN:-}"
if [ -z "$bin" ]; then
  cargo build --locked --release --bin lightlab >/dev/null
  bin="${CARGO_TARGET_DIR:-target}/release/lightlab"
fi
lesson=assets/lessons/illumination-exercises
rm -rf "$out/pack" "$out/class"
"$bin" lessons pack "$lesson" -o "$out/pack" 2>/dev/null
fingerprint=$(sed -n 's/^fingerprint = "\(sha256:[0-9a-f]*\)"$/\1/p' "$out/pack/lesson.toml")
title=$(sed -n 's/^title = "\(.*\)"$/\1/p' "$lesson/lesson.toml" | head -n 1)
[ -n "$fingerprint" ] && [ -n "$title" ] || { echo "print-class-report: no fingerprint or title" >&2; exit 1; }
mkdir -p "$out/class"
header() { # step student
  printf '# lightlab submission (format: docs/class.md)\n# lesson = "%s"\n# fingerprint = "%s"\n# step = %d\n# student = "%s"\n# lightlab = "script"\n' \
    "$title" "$fingerprint" "$1" "$2"
}
n=0
for step in 1 2 3 4 5; do
  start=$(ls "$lesson"/0"$step"-*.toml | grep -v -- -target.toml)
  target=$(ls "$lesson"/0"$step"-*-target.toml)
  for k in 1 2 3; do
    n=$((n + 1)); { header "$step" "Student $n"; cat "$target"; } >"$out/class/$(printf %02d $n).toml"
  done
  for k in 1 2; do
    n=$((n + 1)); { header "$step" "Student $n"; cat "$start"; } >"$out/class/$(printf %02d $n).toml"
  done
  n=$((n + 1)); { header "$step" "Student $n"; sed 's/^model = "textbook"/model = "opengl"/' "$target"; } >"$out/class/$(printf %02d $n).toml"
done
html="$out/report.html"
set +e
"$bin" grade --exercise "$lesson" "$out/class" --html "$html" >"$out/table.txt"
rc=$?
set -e
[ "$rc" -eq 1 ] || { cat "$out/table.txt" >&2; echo "print-class-report: expected exit status 1 (some not graded), got $rc" >&2; exit 1; }
[ -s "$html" ] || { echo "print-class-report: $html was not written" >&2; exit 1; }
rows=$(grep -o '<tr class="row ' "$html" | wc -l)
[ "$rows" -eq "$n" ] || { echo "print-class-report: $rows rows for $n submissions" >&2; exit 1; }
bytes=$(wc -c <"$html")
browser="$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)"
[ -n "$browser" ] || { echo "print-class-report: no chromium found (scripts/install-deps.sh installs it)" >&2; exit 1; }
pdf="$out/report.pdf"
# No network: a page that needed one would print without its images.
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-pdf-header-footer \
  --proxy-server=127.0.0.1:9 --user-data-dir="$out/chromium-profile" \
  --print-to-pdf="$pdf" "file://$(realpath "$html")" >"$out/chromium.log" 2>&1 || {
  cat "$out/chromium.log" >&2; echo "print-class-report: chromium failed" >&2; exit 1; }
[ -s "$pdf" ] || { echo "print-class-report: no PDF" >&2; exit 1; }
pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
echo "print-class-report: $n submissions, report $bytes bytes, $pages PDF pages ($pdf)"
# The graded rows have two images each (the student's and the target's).
graded=$(grep -c -E '^[0-9]+\.toml +.* (passed|failed) ' "$out/table.txt" || true)
if command -v pdfimages >/dev/null; then
  images=$(pdfimages -list "$pdf" | tail -n +3 | awk '$3 == "image"' | wc -l)
  echo "print-class-report: $images images in the PDF for $graded graded rows"
  [ "$images" -ge $((2 * graded)) ] || { echo "print-class-report: only $images images for $graded graded rows" >&2; exit 1; }
fi
[ "$pages" -ge 1 ] || exit 1
