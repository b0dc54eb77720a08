#!/bin/sh
# Instructions per sample of the streaming update (BM_StreamingUpdate, one 600 000-sample
# session), counted by callgrind: unlike wall time, the count does not move with the load of
# a shared machine. The session's simulation and conversion are left out of the count.
# Usage: tests/bench/streaming_callgrind.sh [build/bin/core_bench]   (about 10 s)
set -eu
bench=${1:-build/bin/core_bench}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out" --collect-atstart=no \
    --toggle-collect='*BM_StreamingUpdate*' --toggle-collect='nf::simulate*' \
    --toggle-collect='nf::EpochBuilder::convert*' \
    "$bench" --benchmark_filter='BM_StreamingUpdate$' --benchmark_min_time=0.001 >/dev/null 2>&1
total=$(sed -n 's/^summary: //p' "$out")
echo "$total instructions, $(echo "scale=1; $total / 600000" | bc) per sample"
callgrind_annotate --inclusive=no "$out" 2>/dev/null | sed -n '/file:function/,$p' | sed -n '3,14p' |
    sed 's| \[/[^]]*\]$||'
