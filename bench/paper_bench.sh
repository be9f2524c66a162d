#!/usr/bin/env bash
# The whole of [M] (schemas/examples/maris2023/all.json) through `bikeofc run --workers 2`,
# end to end (start-up, every experiment's LQG designs, the trials, DDS, SQLite, the
# summary), once per instruction set of the batched trial (BIKEOFC_TRIAL_ISA: doubles, the
# one-lane baseline, then sse2, avx2, avx512 where the CPU has them), in the same run, each
# REPEATS times; the best and the median wall time of each (and every run's), and the
# median's rate against the baseline's median.
# Target (issue 13): under 3 s wall on a 2-core machine. Usage:
#   bench/paper_bench.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
build_dir=${1:-build}
repeats=${2:-3}
bikeofc="$build_dir/cli/bikeofc"
spec="$(dirname "$0")/../schemas/examples/maris2023/all.json"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

isas=$("$bikeofc" --version >/dev/null && for isa in doubles sse2 avx2 avx512; do
  BIKEOFC_TRIAL_ISA=$isa "$bikeofc" --version >/dev/null 2>&1 && echo "$isa"; done)
echo "[M] all.json, bikeofc run --workers 2; $(nproc) cores; load: $(cut -d' ' -f1-3 /proc/loadavg)"
baseline=""
for isa in $isas; do
  walls=""
  best=""
  for r in $(seq 1 "$repeats"); do
    rm -f "$work"/paper.db*
    out=$( { BIKEOFC_TRIAL_ISA=$isa /usr/bin/time -f "%e %U %S" "$bikeofc" run "$spec" \
      --db "$work/paper.db" --workers 2 --quiet > /dev/null; } 2>&1 | tail -1)
    wall=$(echo "$out" | awk '{ print $1 }')
    walls="$walls $wall"
    if [ -z "$best" ] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$wall
      cpu=$(echo "$out" | awk '{ print $2 + $3 }')
    fi
  done
  median=$(echo "$walls" | tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END {
    print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
  trials=$(sqlite3 "$work/paper.db" "SELECT COUNT(*) FROM trials")
  [ -z "$baseline" ] && baseline=$median
  echo "$isa $best $cpu $trials $baseline $median" | awk '{
    printf "%-8s of '"$repeats"': best %6.2f s wall (%6.2f s CPU), median %6.2f s, %d trials, %8.0f trials/s at the median, %4.2fx the doubles path\n",
      $1, $2, $3, $6, $4, $4 / $6, $5 / $6 }'
  echo "         every run:$walls s"
done
