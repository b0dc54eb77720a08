#!/bin/sh
# Instructions per sample of one estimator benchmark of core_bench (one 600 000-sample
# session), counted by callgrind: unlike wall time, the count does not move with the load of a
# shared machine. The session's simulation and conversion are left out of the count.
# Usage: tests/bench/estimator_callgrind.sh [BENCHMARK [CORE_BENCH]]   (about 10 s)
#        BENCHMARK defaults to BM_StreamingUpdate (also BM_BatchEstimator5Harmonics, BM_BatchEstimator)
set -eu
name=${1:-BM_StreamingUpdate}
bench=${2:-build/bin/core_bench}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no \
    --toggle-collect="*$name(*" --toggle-collect='nf::simulate*' \
    --toggle-collect='nf::EpochBuilder::convert*' \
    "$bench" --benchmark_filter="^$name\$" --benchmark_min_time=0.001 >/dev/null 2>&1
total=$(sed -n 's/^summary: //p' "$out")
echo "$name: $total instructions, $(echo "scale=1; $total / 600000" | bc) per sample"
callgrind_annotate --inclusive=no "$out" 2>/dev/null | sed -n '/file:function/,$p' | sed -n '3,16p' |
    sed 's| \[/[^]]*\]$||'
