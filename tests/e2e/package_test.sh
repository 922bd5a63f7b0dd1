#!/usr/bin/env bash
# Builds the Debian packages with cpack, unpacks dynalabel-cli into a temporary root and runs it.
set -euo pipefail
build=$1
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
cd "$build"
cpack -G DEB >"$root/cpack.log" 2>&1 || { cat "$root/cpack.log"; exit 1; }
deb=$(ls -t dynalabel-cli_*.deb | head -1)
dpkg-deb --info "$deb" | grep -q "Package: dynalabel-cli"
dpkg-deb -x "$deb" "$root/fs"
version=$("$root/fs/usr/bin/dynalabel-cli" --version)
echo "$version"
[[ "$version" == dynalabel-cli* ]]
if ls dynalabel_*.deb >/dev/null 2>&1; then
  gui=$(ls -t dynalabel_*.deb | head -1)
  dpkg-deb -c "$gui" | grep -q "usr/share/applications/dynalabel.desktop"
fi
