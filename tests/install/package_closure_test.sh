#!/usr/bin/env bash
# package_closure_test.sh SOURCE_DIR BUILD_DIR
# Proves northfinder.sh's package list complete for a fresh Debian 12 machine. The script
# installs with --no-install-recommends, so a CMake package that was found only because some
# other package *recommended* it (as qt6-base-dev recommends libqt6opengl6-dev, which Qt6Charts
# needs) works here and fails at configure on a fresh machine. For every <Name>_DIR that CMake
# recorded in the cache, the Debian package that owns its config file must be one of the listed
# packages or one of their hard dependencies (Depends/Pre-Depends, recursively).
# Exits 77 (skipped) when apt has no package lists to resolve dependencies with.
set -u
src=${1:?usage: package_closure_test.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: package_closure_test.sh SOURCE_DIR BUILD_DIR}
cache=$build/CMakeCache.txt
[ -f "$cache" ] || { echo "no $cache: configure first"; exit 1; }

read -r -a listed <<<"$("$src/northfinder.sh" packages)"
[ ${#listed[@]} -gt 0 ] || { echo "northfinder.sh packages printed nothing"; exit 1; }

if ! apt-cache show qt6-base-dev >/dev/null 2>&1; then
    echo "skipped: apt has no package lists (run apt-get update), so dependencies cannot be resolved"
    exit 77
fi
closure=$(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
          --no-replaces --no-enhances "${listed[@]}" 2>/dev/null | grep -v '^ ' | sed 's/:.*//' | sort -u)

status=0 checked=0
while IFS= read -r dir; do
    config=$(ls "$dir"/*Config.cmake "$dir"/*-config.cmake 2>/dev/null | head -1)
    [ -n "$config" ] || continue
    owner=$(dpkg -S "$(readlink -f "$config")" 2>/dev/null | head -1 | sed 's/:.*//')
    [ -n "$owner" ] || owner=$(dpkg -S "$config" 2>/dev/null | head -1 | sed 's/:.*//')
    [ -n "$owner" ] || continue      # not from a Debian package (a project-local config)
    checked=$((checked + 1))
    if ! grep -qx "$owner" <<<"$closure"; then
        echo "CMake found $(basename "$dir") in package $owner, which neither northfinder.sh's list nor its hard dependencies install: add $owner"
        status=1
    fi
done < <(grep -E '^[A-Za-z0-9_]+_DIR:PATH=/' "$cache" | sed 's/^[^=]*=//' | sort -u)

[ $checked -gt 0 ] || { echo "no CMake package in $cache could be mapped to a Debian package"; exit 1; }
[ $status -eq 0 ] && echo "package closure: all $checked CMake packages come from the listed packages"
exit $status
