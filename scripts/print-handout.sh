#!/usr/bin/env bash
# Prints a lesson's handout (default: the shipped illumination lesson) to PDF in a real headless
# browser (Debian's chromium) and checks the PDF: exactly one page per step, every step's image
# in it, and nothing fetched from the network (a proxy that leads nowhere). CI runs it
# after the tests (see .ci/run); it prints the PDF's page count.
#
#   scripts/print-handout.sh [LESSON_DIR] [OUT_DIR]
#
# Needs chromium and pdfinfo (poppler-utils): scripts/install-deps.sh installs both.
set -euo pipefail
cd "$(dirname "$0")/.."
lesson="${1:-assets/lessons/illumination}"
out="${2:-$(mktemp -d)}"
mkdir -p "$out"
bin="${LIGHTLAB_BIN:-}"
if [ -z "$bin" ]; then
  cargo build --locked --release --bin lightlab >/dev/null
  bin="${CARGO_TARGET_DIR:-target}/release/lightlab"
fi
"$bin" render --lesson "$lesson" -o "$out/handout" --backend cpu --size 480x480
html="$out/handout/handout.html"
[ -s "$html" ] || { echo "print-handout: $html was not written" >&2; exit 1; }
steps=$(grep -c '<section class="step' "$html")
browser="$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)"
[ -n "$browser" ] || { echo "print-handout: no chromium found (scripts/install-deps.sh installs it)" >&2; exit 1; }
pdf="$out/handout.pdf"
# No network: a page that needed one would print without its images.
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-pdf-header-footer \
  --proxy-server=127.0.0.1:9 --user-data-dir="$out/chromium-profile" \
  --print-to-pdf="$pdf" "file://$(realpath "$html")" >"$out/chromium.log" 2>&1 || {
  cat "$out/chromium.log" >&2; echo "print-handout: chromium failed" >&2; exit 1; }
[ -s "$pdf" ] || { echo "print-handout: no PDF" >&2; exit 1; }
pages=$(pdfinfo "$pdf" | awk '/^Pages:/ {print $2}')
echo "print-handout: $steps steps, $pages PDF pages ($pdf)"
# One page per step: page breaks between steps, and no step spilling over onto a second page.
if [ "$pages" -ne "$steps" ]; then
  echo "print-handout: expected one page per step ($steps), got $pages" >&2
  exit 1
fi
# Every image made it into the PDF (pdfimages lists them; each step has one).
if command -v pdfimages >/dev/null; then
  images=$(pdfimages -list "$pdf" | tail -n +3 | awk '$3 == "image"' | wc -l)
  echo "print-handout: $images images in the PDF"
  [ "$images" -ge "$steps" ] || { echo "print-handout: only $images images for $steps steps" >&2; exit 1; }
fi
