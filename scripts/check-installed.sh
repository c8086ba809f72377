#!/usr/bin/env bash
# Installs the .deb on this machine and runs the installed program the way a lab machine would:
# from a fresh folder outside the checkout, with the checkout hidden (an empty folder mounted
# over it in a private mount namespace, for those commands alone). Checks --version, the
# shipped lessons, a lesson's handout, a render of a scene file, the installed man pages,
# completions, icons and copyright file (both licences), and validates the installed desktop entry and metainfo. The package
# is removed again at the end, pass or fail. CI runs it after the tests (see .ci/run).
#
#   scripts/check-installed.sh [PACKAGE.deb]
#
# Without PACKAGE.deb it builds one with scripts/build-deb.sh. Needs root (or sudo), util-linux's
# unshare, desktop-file-utils and appstream (scripts/install-deps.sh installs both).
set -euo pipefail
cd "$(dirname "$0")/.."
checkout="$(pwd -P)"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if [ $# -ge 1 ]; then
  deb="$(realpath "$1")"
else
  deb="$(realpath "$(bash scripts/build-deb.sh | tail -n 1)")"
fi
[ -f "$deb" ] || { echo "check-installed: no package at $deb" >&2; exit 1; }
if dpkg -s lightlab >/dev/null 2>&1; then
  echo "check-installed: a lightlab package is installed already; remove it first (dpkg -r lightlab)" >&2
  exit 1
fi
echo "check-installed: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB"

work="$(mktemp -d /tmp/lightlab-installed.XXXXXX)"
empty="$(mktemp -d /tmp/lightlab-empty.XXXXXX)"
cleanup() {
  $SUDO dpkg -r lightlab >/dev/null 2>&1 || true
  rm -rf "$work" "$empty"
}
trap cleanup EXIT
# A scene file for the render check, copied out before the checkout is hidden.
cp assets/scenes/lecture-point-light.toml "$work/scene.toml"
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$deb" >/dev/null

# The checks, run inside the namespace where the checkout is an empty folder.
cat >"$work/checks.sh" <<CHECKS
set -eu
set -x
test ! -e "$checkout/Cargo.toml"
test "\$(command -v lightlab)" = /usr/bin/lightlab
lightlab --version
lightlab lessons
lightlab render --lesson illumination --backend cpu --size 96x96 -o handout/
test -s handout/handout.html
test -s handout/contact-sheet.png
lightlab render --backend cpu scene.toml --size 64x64 -o scene.png
test -s scene.png
desktop-file-validate /usr/share/applications/lightlab.desktop
appstreamcli validate --no-net /usr/share/metainfo/org.lightlab.lightlab.metainfo.xml
zcat /usr/share/man/man1/lightlab.1.gz | grep -q '^.TH lightlab 1 '
zcat /usr/share/man/man1/lightlab-render.1.gz | grep -q '^.TH lightlab-render 1 '
grep -q lightlab /usr/share/bash-completion/completions/lightlab
grep -q lightlab /usr/share/zsh/vendor-completions/_lightlab
grep -q lightlab /usr/share/fish/vendor_completions.d/lightlab.fish
# The copyright file carries both licences' texts (LICENSE-MIT, LICENSE-APACHE).
grep -q 'Permission is hereby granted, free of charge' /usr/share/doc/lightlab/copyright
grep -q 'Apache License' /usr/share/doc/lightlab/copyright
for n in 16 32 48 64 128 256 512; do test -s /usr/share/icons/hicolor/\${n}x\${n}/apps/lightlab.png; done
CHECKS
$SUDO unshare -m --propagation private sh -c \
  "mount --bind '$empty' '$checkout' && cd '$work' && HOME='$work' sh ./checks.sh"
echo "check-installed: the installed package works with the checkout out of reach"
