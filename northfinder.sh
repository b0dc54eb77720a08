#!/usr/bin/env bash
# The whole set-up of the north finder on Debian 12:
#   ./northfinder.sh demo              install what is missing, build the two programs, run a simulated session
#   ./northfinder.sh test [--sanitize] install what is missing, build everything, run the whole test suite
#   ./northfinder.sh packages          print the Debian packages this script installs (one line)
#   ./northfinder.sh bench             build, run the benchmarks of docs/performance.md
#   ./northfinder.sh screenshots       build, render the GUI's screenshots into docs/screenshots/
#   ./northfinder.sh gui               build, open the operator GUI
set -euo pipefail
cd "$(dirname "$0")"

# Debian packages the build, the tests and the benchmarks need. They are installed with
# --no-install-recommends, so every package CMake finds must be listed here or be a hard
# dependency of one listed: qt6-charts-dev needs Qt6OpenGL, which qt6-base-dev only recommends,
# hence libqt6opengl6-dev. The ctest "package_closure" proves the list complete.
PACKAGES=(build-essential cmake ninja-build pkg-config
          qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-serialport-dev qt6-serialbus-dev qt6-positioning-dev qt6-svg-dev qt6-tools-dev qt6-l10n-tools libqt6sql6-sqlite libqt6sql6-psql postgresql
          qt6-translations-l10n desktop-file-utils
          libeigen3-dev nlohmann-json3-dev libproj-dev proj-data libgtest-dev libgmock-dev libbenchmark-dev
          socat xvfb poppler-utils python3-numpy time fonts-noto-cjk)

log() { printf '\033[1m[northfinder]\033[0m %s\n' "$*" >&2; }

install_packages() {
    local missing=()
    for p in "${PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    log "installing: ${missing[*]}"
    local sudo=""
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null; then sudo="sudo"; else
            log "not root and no sudo: install these packages yourself: ${missing[*]}"; exit 1
        fi
    fi
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {  # build PRESET [TARGET...]: configure, then build the targets (all when none given)
    local preset=$1; shift
    log "configuring and building (preset $preset${1:+, targets $*})"
    cmake --preset "$preset" >/dev/null
    if [ $# -gt 0 ]; then
        cmake --build --preset "$preset" --target "$@"
    else
        cmake --build --preset "$preset"
    fi
}

cmd_demo() {
    install_packages
    # Only the two programs: the first result comes before the test suite is compiled.
    build default northfinder northfinder-cli
    # The paper's prototype: eq. 12 turntable, a gyro whose noise gives its Table 1 spread (19").
    log "simulated 10-minute session: paper turntable (eq. 12), compensated, true azimuth 226.54 deg"
    ./build/bin/northfinder-cli find --simulate --duration 600 --arw 0.0003 \
        --encoder-harmonic 1:-2.2607:-0.8042 --encoder-harmonic 2:0.0953:-1.6863 \
        --encoder-harmonic 3:-0.2602:0.9975 --encoder-harmonic 4:0.0083:0.0769 \
        --encoder-harmonic 5:0.0693:-0.0006 --encoder-a0 2.0549 \
        --calibration tests/data/paper_eq12.json
    # With a display, the operator GUI opens on the simulator (Find North works at once).
    if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
        log "opening the operator GUI on the simulator"
        ./build/bin/northfinder
    else
        log "no display: the GUI is ./build/bin/northfinder (./northfinder.sh screenshots renders it offscreen)"
    fi
}

cmd_screenshots() {
    install_packages
    build default
    log "rendering the GUI offscreen into docs/screenshots/"
    QT_QPA_PLATFORM=offscreen ./build/bin/northfinder-screenshots docs/screenshots \
        --calibration tests/data/paper_eq12.json
}

cmd_gui() {
    install_packages
    build default northfinder
    ./build/bin/northfinder "$@"
}

cmd_test() {
    local preset=default
    if [ "${1:-}" = "--sanitize" ]; then preset=sanitize; fi
    install_packages
    build "$preset"
    log "running the test suite ($preset)"
    export QT_QPA_PLATFORM=offscreen
    if [ "$preset" = sanitize ]; then
        export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
        export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp
    fi
    ctest --preset "$preset"
}

cmd_bench() {
    install_packages
    build default
    log "core benchmarks"
    ./build/bin/core_bench --benchmark_min_time=1
    ./build/bin/csv_read_bench --benchmark_min_time=1 || true
    log "whole-process find on a one-hour 1 kHz CSV"
    tests/bench/find_csv_process.sh build/bin/northfinder-cli
}

case "${1:-}" in
    demo) shift; cmd_demo "$@" ;;
    test) shift; cmd_test "$@" ;;
    bench) shift; cmd_bench "$@" ;;
    screenshots) shift; cmd_screenshots "$@" ;;
    gui) shift; cmd_gui "$@" ;;
    packages) echo "${PACKAGES[*]}" ;;
    *) echo "usage: $0 demo | test [--sanitize] | bench | screenshots | gui | packages" >&2; exit 2 ;;
esac
