#!/usr/bin/env bash
# System packages lightlab's tests need on Debian/Ubuntu (run as root, or with sudo):
# Mesa's software Vulkan driver (lavapipe) so wgpu finds an adapter without a GPU, and
# Xvfb + ImageMagick + xdotool for the real-window screenshot script, and openbox + xprop
# (x11-utils) for scripts/check-fullscreen.sh, and chromium + poppler-utils (pdfinfo) for
# scripts/print-handout.sh, which prints a lesson handout to PDF in a headless browser, and
# desktop-file-utils + appstream (the validators) + dpkg-dev (dpkg-shlibdeps, for cargo-deb) for
# scripts/build-deb.sh and scripts/check-installed.sh, and xclip for scripts/check-clipboard.sh,
# which reads the X clipboard back.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
  libvulkan1 mesa-vulkan-drivers \
  libx11-6 libx11-xcb1 libxcursor1 libxrandr2 libxi6 libxkbcommon0 libxkbcommon-x11-0 \
  xvfb imagemagick xdotool x11-utils openbox g++ pkg-config \
  chromium poppler-utils fonts-dejavu-core \
  desktop-file-utils appstream dpkg-dev xclip >/dev/null
