#!/usr/bin/env bash
# Time and peak memory of `planet export` (.glb, all shells) against vertex count, on one
# and on all cores. Prints a Markdown table. Usage: bash tests/bench/scaling.sh [planet]
set -euo pipefail
planet=${1:-target/release/planet}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
best() { # best wall time (s) and its peak RSS (KiB) of 3 runs: threads, segments
  local best_t=999 best_m=0
  for _ in 1 2 3; do
    local start end m
    start=$(date +%s%N)
    m=$(RAYON_NUM_THREADS=$1 /usr/bin/time -f "%M" "$planet" export --quiet \
      --segments "$2" --out "$out" 2>&1 >/dev/null | tail -1)
    end=$(date +%s%N)
    t=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.4f", (b - a) / 1e9 }')
    if awk "BEGIN{exit !($t < $best_t)}"; then best_t=$t; best_m=$m; fi
  done
  echo "$best_t $best_m"
}
echo "| segments | base vertices | .glb bytes | 1 thread (s) | 2 threads (s) | speed-up | peak memory | peak / .glb |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for s in 64 128 256 512 1024 2048; do
  read -r t1 _ < <(best 1 "$s")
  read -r t2 m2 < <(best 2 "$s")
  bytes=$(stat -c %s "$out/planet.glb")
  awk -v s="$s" -v t1="$t1" -v t2="$t2" -v m="$m2" -v b="$bytes" 'BEGIN {
    printf "| %d | %d | %.1f MB | %.3f | %.3f | %.2fx | %.1f MB | %.2f |\n",
      s, (s + 1) * (s + 1) - 2, b / 1e6, t1, t2, (t2 > 0 ? t1 / t2 : 0), m * 1024 / 1e6, m * 1024 / b }'
done
