#!/usr/bin/env bash
# Whole-process figure of docs/performance.md: `northfinder-cli find` on a one-hour 1 kHz CSV
# recording (3.6 million rows), wall time and peak resident memory, best of 5, next to the
# plain numpy baseline (np.loadtxt + lstsq) on the same file.
set -euo pipefail
cli=${1:-build/bin/northfinder-cli}
dir=$(dirname "$cli")/../perf
mkdir -p "$dir"
csv=$dir/hour.csv
if [ ! -s "$csv" ]; then
    "$cli" simulate --duration 3600 --arw 0.003 --seed 7 --out "$csv" >/dev/null
fi
printf 'file: %s (%s rows, %s bytes)\n' "$csv" "$(($(wc -l <"$csv") - 1))" "$(stat -c %s "$csv")"
for threads in 1 2; do
    best=""
    for _ in 1 2 3 4 5; do
        line=$( { /usr/bin/time -f "%e %M" "$cli" find "$csv" --latitude 30 --threads "$threads" --json >/dev/null; } 2>&1 | tail -n 1)
        if [ -z "$best" ] || awk -v a="${line% *}" -v b="${best% *}" 'BEGIN{exit !(a<b)}'; then best=$line; fi
    done
    printf 'northfinder-cli find, %d thread(s): %s s wall, %s MB peak RSS (best of 5)\n' \
        "$threads" "${best% *}" "$(( ${best#* } / 1024 ))"
done
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
    line=$( { /usr/bin/time -f "%e %M" /usr/bin/python3 "$(dirname "$0")/numpy_reference.py" "$csv" >/dev/null; } 2>&1 | tail -n 1)
    printf 'numpy loadtxt + lstsq: %s s wall, %s MB peak RSS\n' "${line% *}" "$(( ${line#* } / 1024 ))"
fi
