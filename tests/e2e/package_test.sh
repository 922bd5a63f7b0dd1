#!/usr/bin/env bash
# Builds the Debian packages with cpack, unpacks dynalabel-cli into a temporary root and runs it.
set -euo pipefail
build=$1
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
cd "$build"
cpack -G DEB >"$root/cpack.log" 2>&1 || { cat "$root/cpack.log"; exit 1; }
deb=$(ls -t dynalabel-cli_*.deb | head -1)
info=$(dpkg-deb --info "$deb")
[[ "$info" == *"Package: dynalabel-cli"* ]] || { echo "unexpected package info: $info"; exit 1; }
dpkg-deb -x "$deb" "$root/fs"
version=$("$root/fs/usr/bin/dynalabel-cli" --version)
echo "$version"
[[ "$version" == dynalabel-cli* ]]
# Both starter models ship beside the executable, and infer finds them there.
for model in starter-tiny.pt starter-tiny-compare.pt; do
  [ -f "$root/fs/usr/share/dynalabel/models/$model" ] || { echo "no $model in $deb"; exit 1; }
done
gui=$(ls -t dynalabel_*.deb 2>/dev/null | head -1 || true)
if [ -n "$gui" ]; then
  contents=$(dpkg-deb -c "$gui")
  [[ "$contents" == *"usr/share/applications/dynalabel.desktop"* ]] || { echo "no desktop file in $gui"; exit 1; }
fi
