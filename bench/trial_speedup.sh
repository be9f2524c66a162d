#!/usr/bin/env bash
# The batched trial's speed-up per core (issue 13), measured so that the verdict survives a
# noisy machine: trial_bench runs every loop one by one and in each lane width REPEATS
# times, the repetitions of all of them in random order (Google Benchmark's random
# interleaving), so that a slow spell of the machine falls on scalar and batched runs alike.
# Per loop and width: the median trials per second of each, their ratio, and the range of
# the ratio over the repetitions (lowest batched against highest scalar, and the reverse).
# Usage: bench/trial_speedup.sh [BUILD_DIR] [REPEATS] [MIN_TIME_S]
set -euo pipefail
build_dir=${1:-build}
repeats=${2:-7}
min_time=${3:-0.5}
bench="$build_dir/bench/trial_bench"

echo "trial_bench, $repeats repetitions interleaved, ${min_time} s each; $(nproc) cores;" \
  "load: $(cut -d' ' -f1-3 /proc/loadavg)"
"$bench" --benchmark_filter='Trial' --benchmark_repetitions="$repeats" \
  --benchmark_enable_random_interleaving=true --benchmark_min_time="$min_time" \
  --benchmark_format=csv 2>/dev/null | awk -F, '
  # One row per repetition: "BM_<Loop>" (scalar) or "BM_<Loop>Batched/<width>", items/s in
  # column 7, the instruction set in column 8.
  NR > 1 && $1 !~ /_(mean|median|stddev|cv)"$/ {
    name = $1; gsub(/"/, "", name); sub(/^BM_/, "", name)
    n = ++count[name]; rate[name, n] = $7; label[name] = $8; gsub(/"/, "", label[name])
    if (name !~ /Batched/) loops[name] = 1; else widths[name] = 1
  }
  function median(name,    n, i, j, t, v) {
    n = count[name]
    for (i = 1; i <= n; ++i) v[i] = rate[name, i]
    for (i = 2; i <= n; ++i) for (j = i; j > 1 && v[j - 1] > v[j]; --j) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
  }
  function lowest(name,    i, m) { m = rate[name, 1]; for (i = 2; i <= count[name]; ++i) if (rate[name, i] < m) m = rate[name, i]; return m }
  function highest(name,    i, m) { m = rate[name, 1]; for (i = 2; i <= count[name]; ++i) if (rate[name, i] > m) m = rate[name, i]; return m }
  END {
    printf "%-40s %8s %12s %12s %8s %15s\n", "loop", "isa", "scalar/s", "batched/s", "ratio", "ratio range"
    for (batched in widths) {
      loop = batched; sub(/Batched\/[0-9]+$/, "", loop)
      if (!(loop in loops)) continue
      printf "%-40s %8s %12.1f %12.1f %7.2fx %6.2fx-%5.2fx\n", batched, label[batched],
        median(loop), median(batched), median(batched) / median(loop),
        lowest(batched) / highest(loop), highest(batched) / lowest(loop) | "sort"
    }
  }'
