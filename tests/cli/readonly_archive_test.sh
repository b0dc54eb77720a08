#!/usr/bin/env bash
# readonly_archive_test.sh NORTHFINDER_CLI
# Issue 12 D5: an archive the user cannot write can still be listed, shown and exported
# (those commands open it read-only), and nothing beside it is created or changed. As root,
# permissions do not bind, so the reading commands then run as the unprivileged user nobody.
set -u
cli=${1:?usage: readonly_archive_test.sh NORTHFINDER_CLI}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 0755 "$work"
fail() { echo "FAIL: $*"; exit 1; }

mkdir "$work/ro" "$work/out"
# The reader runs a copy beside the data: the build tree may lie where nobody cannot reach
# (under /root, say). The program links its own libraries statically, Qt from the system.
cp "$cli" "$work/northfinder-cli" && chmod 0755 "$work/northfinder-cli" || fail "cannot copy $cli"
cli=$work/northfinder-cli
"$cli" find --simulate --duration 60 --archive "$work/ro/a.sqlite" --json >/dev/null 2>"$work/err" ||
    fail "could not record a session: $(cat "$work/err")"
chmod 0444 "$work/ro/a.sqlite"
chmod 0555 "$work/ro"
chmod 0777 "$work/out"
before=$(ls -la "$work/ro" | md5sum)

as_reader=()
if [ "$(id -u)" -eq 0 ]; then
    as_reader=(setpriv --reuid=nobody --regid=nogroup --clear-groups --)
    # Confirm the reader really cannot write there (else the test proves nothing).
    "${as_reader[@]}" touch "$work/ro/probe" 2>/dev/null && fail "nobody can write the read-only folder"
else
    touch "$work/ro/probe" 2>/dev/null && fail "the read-only folder is writable"
fi

out=$("${as_reader[@]}" "$cli" archive list --archive "$work/ro/a.sqlite" 2>&1) || fail "list: $out"
grep -q "1" <<<"$out" || fail "list shows no session: $out"
out=$("${as_reader[@]}" "$cli" archive show 1 --archive "$work/ro/a.sqlite" 2>&1) || fail "show: $out"
out=$("${as_reader[@]}" "$cli" archive export 1 --json "$work/out/s.json" --archive "$work/ro/a.sqlite" 2>&1) ||
    fail "export: $out"
[ -s "$work/out/s.json" ] || fail "export wrote nothing"
[ "$(ls -la "$work/ro" | md5sum)" = "$before" ] || fail "the read-only folder changed: $(ls -la "$work/ro")"
echo "read-only archive: list, show and export work and change nothing"
