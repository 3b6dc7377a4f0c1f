#!/usr/bin/env bash
# check_install.sh BUILD SCRATCH - installs BUILD into SCRATCH/root as a package would
# (prefix /usr), checks the layout and validates the desktop files, then makes the .deb with
# CPack and checks its contents and declared dependencies. Any missing piece fails the test.
set -euo pipefail
build=$1 scratch=$2
rm -rf "$scratch"
mkdir -p "$scratch"
fail() { echo "FAIL: $*" >&2; exit 1; }

DESTDIR="$scratch/root" cmake --install "$build" --prefix /usr >"$scratch/install.log"
root=$scratch/root/usr
for f in bin/spoonful-console bin/spoonful-cli bin/spoonful-sim bin/spoonful-avrsim; do
  [ -x "$root/$f" ] || fail "$f is not installed"
done
for f in share/applications/org.spoonful.Console.desktop \
         share/metainfo/org.spoonful.Console.metainfo.xml \
         share/icons/hicolor/64x64/apps/org.spoonful.Console.png \
         share/doc/spoonful/README.md share/doc/spoonful/protocol.md; do
  [ -s "$root/$f" ] || fail "$f is not installed"
done
echo "installed: $(cd "$scratch/root" && find . -type f | wc -l) files"

[ -n "${DESKTOP_VALIDATE:-}" ] || fail "desktop-file-validate is missing (Debian: desktop-file-utils)"
"$DESKTOP_VALIDATE" "$root/share/applications/org.spoonful.Console.desktop"
[ -n "${APPSTREAMCLI:-}" ] || fail "appstreamcli is missing (Debian: appstream)"
"$APPSTREAMCLI" validate --no-net "$root/share/metainfo/org.spoonful.Console.metainfo.xml"

# The .deb: CPack installs the same tree again into its own staging directory.
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/deb" >"$scratch/cpack.log") ||
  { tail -n 30 "$scratch/cpack.log"; fail "cpack failed"; }
deb=$(ls "$scratch"/deb/*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for d in libqt6widgets6 libqt6serialport6 libqt6bluetooth6 qt6-qpa-plugins libsimavr; do
  grep -q "$d" <<<"$depends" || fail "the .deb does not declare $d"
done
contents=$(dpkg-deb -c "$deb")
grep -q '\./usr/bin/spoonful-console$' <<<"$contents" || fail "the .deb has no spoonful-console"
grep -q 'share/applications/org.spoonful.Console.desktop$' <<<"$contents" ||
  fail "the .deb has no .desktop entry"
echo "deb: $(basename "$deb"), $(stat -c %s "$deb") bytes"
