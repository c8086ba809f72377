#!/usr/bin/env bash
# Builds the Debian package: a release binary, then its man pages and shell completions made
# from the clap definitions (`lightlab generate`) into target/packaging/, then `cargo deb` with
# the assets [package.metadata.deb] in Cargo.toml lists. Prints the .deb's path last.
#
#   scripts/build-deb.sh
#
# LIGHTLAB_DEB_PROFILE=dev packages the debug build instead (`cargo build` with the default
# features, a no-op right after `cargo test`): CI checks the packaging and the installed program
# that way, without a release build of its own. A package for users is always the release build.
# Needs cargo-deb (`cargo install cargo-deb --locked`) and dpkg-dev (dpkg-shlibdeps, for the
# package's library dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-deb >/dev/null || { echo "build-deb: cargo-deb is not installed (cargo install cargo-deb --locked)" >&2; exit 1; }
target="${CARGO_TARGET_DIR:-target}"
profile="${LIGHTLAB_DEB_PROFILE:-release}"
case "$profile" in
  release) cargo build --locked --release --bin lightlab; bin="$target/release/lightlab" ;;
  dev) cargo build --locked --bin lightlab; bin="$target/debug/lightlab" ;;
  *) echo "build-deb: LIGHTLAB_DEB_PROFILE is release or dev, not '$profile'" >&2; exit 1 ;;
esac
# cargo-deb reads these paths relative to the crate (Cargo.toml's assets), whatever CARGO_TARGET_DIR is.
gen=target/packaging
rm -rf "$gen"
mkdir -p "$gen"
# The licences' texts for the package's copyright file (license-file in Cargo.toml): lightlab is
# MIT OR Apache-2.0, so the file carries both.
{ cat LICENSE-MIT; printf '\n'; cat LICENSE-APACHE; } >"$gen/licenses.txt"
"$bin" generate man "$gen/man" >/dev/null
for shell in bash zsh fish; do
  "$bin" generate completions "$shell" "$gen/completions" >/dev/null
done
if [ "$profile" = release ]; then
  deb=$(cargo deb --locked --no-build --output "$target/debian/")
else
  # cargo-deb warns that a dev profile is not for releases (this package is for the check alone):
  # its messages are shown only when it fails.
  log="$(mktemp)"
  deb=$(cargo deb --locked --no-build --profile dev --fast --output "$target/debian/" 2>"$log") || { cat "$log" >&2; rm -f "$log"; exit 1; }
  rm -f "$log"
fi
ls "$deb" >/dev/null
echo "$deb"
