#!/usr/bin/env bash
# Builds the Debian package: a release binary, then its man pages and shell completions made
# from the clap definitions (`lightlab generate`) into target/packaging/, then `cargo deb` with
# the assets [package.metadata.deb] in Cargo.toml lists. Prints the .deb's path last.
#
#   scripts/build-deb.sh
#
# Needs cargo-deb (`cargo install cargo-deb --locked`) and dpkg-dev (dpkg-shlibdeps, for the
# package's library dependencies).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v cargo-deb >/dev/null || { echo "build-deb: cargo-deb is not installed (cargo install cargo-deb --locked)" >&2; exit 1; }
target="${CARGO_TARGET_DIR:-target}"
cargo build --locked --release --bin lightlab
bin="$target/release/lightlab"
# cargo-deb reads these paths relative to the crate (Cargo.toml's assets), whatever CARGO_TARGET_DIR is.
gen=target/packaging
rm -rf "$gen"
"$bin" generate man "$gen/man" >/dev/null
for shell in bash zsh fish; do
  "$bin" generate completions "$shell" "$gen/completions" >/dev/null
done
deb=$(cargo deb --locked --no-build --output "$target/debian/")
ls "$deb" >/dev/null
echo "$deb"
