#!/usr/bin/env bash
# Builds the .deb with CPack into a temporary directory and checks its control fields
# (dpkg-deb -f), its file list (dpkg-deb -c), and that the packaged CLI runs.
#   deb_test.sh <cpack> <build dir> <version>
set -euo pipefail
cpack=$1 build=$2 version=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
trap 'echo "FAIL: $0 line $LINENO: command failed" >&2' ERR

log=$("$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" 2>&1) || { echo "$log" >&2; fail "cpack -G DEB failed"; }
arch=$(dpkg --print-architecture)
deb=$tmp/northfinder_${version}_${arch}.deb
[ -f "$deb" ] || { echo "$log" >&2; fail "no $deb (found: $(ls "$tmp"))"; }

field() { dpkg-deb -f "$deb" "$1"; }
expect_field() { local v; v=$(field "$1"); [ "$v" = "$2" ] || fail "$1 is '$v', expected '$2'"; }
expect_field Package northfinder
expect_field Version "$version"
expect_field Architecture "$arch"
expect_field Section science
grep -Eq '^[^<]+ <[^@ ]+@[^> ]+>$' <<<"$(field Maintainer)" || fail "Maintainer '$(field Maintainer)' is not 'Name <email>'"
# Whole values in variables, no early-closing pipes (with pipefail, a SIGPIPE would end the test).
description=$(field Description)
[ -n "${description%%$'\n'*}" ] || fail "empty Description synopsis"
[[ "$description" == *$'\n'* ]] || fail "Description has no extended text"

# A relation list contains a package: at the start or after ", ", followed by a version,
# a comma or the end.
has() { grep -Eq "(^|, )$2( \(|,|$)" <<<"$1"; }
depends=$(field Depends)
for p in libqt6core6 libqt6gui6 libqt6widgets6 libqt6charts6 libqt6serialport6 libqt6positioning6 libqt6sql6 libqt6sql6-sqlite; do
    has "$depends" "$p" || fail "Depends lacks $p: $depends"
done
has "$(field Recommends)" fonts-noto-cjk || fail "Recommends lacks fonts-noto-cjk: $(field Recommends)"

files=$(dpkg-deb -c "$deb" | awk '{print $NF}')
for f in ./usr/bin/northfinder ./usr/bin/northfinder-cli \
         ./usr/share/applications/northfinder.desktop \
         ./usr/share/icons/hicolor/scalable/apps/northfinder.svg \
         ./usr/share/icons/hicolor/16x16/apps/northfinder.png \
         ./usr/share/icons/hicolor/256x256/apps/northfinder.png \
         ./usr/share/northfinder/translations/northfinder_en.qm \
         ./usr/share/northfinder/translations/northfinder_zh_CN.qm; do
    grep -qx -- "$f" <<<"$files" || fail "the package lacks $f"
done

# The packaged program runs (unpacked, not installed: nothing on the system changes).
dpkg-deb -x "$deb" "$tmp/root"
out=$("$tmp/root/usr/bin/northfinder-cli" --version) || fail "packaged northfinder-cli --version failed"
[ "$out" = "northfinder-cli $version" ] || fail "packaged northfinder-cli --version printed '$out'"
echo "package OK: $(basename "$deb"), Depends: $depends"
