#!/usr/bin/env bash
# Compare the estimator benchmarks of this build with those of an earlier commit on a shared,
# loaded machine: the two core_bench binaries are run alternately, so that a neighbour's load
# slows both alike, and the best CPU time of each benchmark over the rounds is printed.
# usage: tests/bench/ab_core_bench.sh BASE_COMMIT [ROUNDS]   (from the source directory, after
#        cmake --build build --target core_bench; the base is built in build-ab-BASE/)
set -eu
base=${1:?usage: ab_core_bench.sh BASE_COMMIT [ROUNDS]}
rounds=${2:-5}
root=$(pwd)
tree=$root/build-ab-$base
if [ ! -x "$tree/build/bin/core_bench" ]; then
    rm -rf "$tree"
    mkdir -p "$tree"
    git -C "$root" archive "$base" | tar -x -C "$tree"
    (cd "$tree" && cmake --preset default > /dev/null && cmake --build build --target core_bench > /dev/null)
fi
for round in $(seq "$rounds"); do
    for which in base this; do
        bin=$root/build/bin/core_bench
        [ "$which" = base ] && bin=$tree/build/bin/core_bench
        "$bin" --benchmark_filter='Estimator|Streaming' --benchmark_min_time=0.2 2>/dev/null |
            awk -v w="$which" '/^BM_/ {print w, $1, $4}'
    done
done | awk '{k = $2 " " $1; if (!(k in best) || $3 < best[k]) best[k] = $3}
            END {for (k in best) print k, best[k], "ms CPU (best of rounds)"}' | sort
