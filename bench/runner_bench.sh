#!/usr/bin/env bash
# Throughput of the runner against the core in process, for the same sweep:
#   in process: `bikeofc trial --threads 2` per sweep point (the core on both cores, no
#               DDS, no database);
#   runner:     `bikeofc run --workers 2` (coordinator + 2 single-threaded workers on
#               loopback DDS, results stored in SQLite), end to end including start-up,
#               submission, shutdown and the summary table.
# Target (issue 3): runner >= 90% of in process. Usage:
#   bench/runner_bench.sh [BUILD_DIR] [TRIALS_PER_POINT] [REPEATS]
set -euo pipefail
build_dir=${1:-build-runner}
trials=${2:-2000}
repeats=${3:-3}
bikeofc="$build_dir/cli/bikeofc"
speeds=(0.95 1.0 1.05)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cat > "$work/spec.json" <<SPEC
{"name": "runner-bench", "model": "sdp", "trials": $trials, "duration": 60, "dt": 0.01, "seed": 1,
 "parameters": {"noise": 0.015, "damping": "literal"},
 "sweep": {"speed_fraction": [${speeds[0]}, ${speeds[1]}, ${speeds[2]}]}}
SPEC
total=$(( trials * ${#speeds[@]} ))
# Each measurement prints "<wall s> <cpu s>" (cpu: user + sys of the process and of every
# descendant it waited for: coordinator and workers for `bikeofc run`). CPU per trial is the
# overhead measure that survives a busy machine; wall-clock rates need idle cores.
measure() {
  local out
  out=$( { /usr/bin/time -f "%e %U %S" "$@" > /dev/null; } 2>&1 | tail -1)
  echo "$out" | awk '{ printf "%s %.3f\n", $1, $2 + $3 }'
}

in_process() {
  local wall=0 cpu=0 w c
  for i in "${!speeds[@]}"; do
    read -r w c < <(measure "$bikeofc" trial --model sdp --duration 60 --dt 0.01 --noise 0.015 --damping literal \
      --speed-fraction "${speeds[$i]}" --seed 1 --point "$i" --trials "$trials" --threads 2 --json)
    wall=$(echo "$wall $w" | awk '{ print $1 + $2 }')
    cpu=$(echo "$cpu $c" | awk '{ print $1 + $2 }')
  done
  echo "$wall $cpu"
}

runner() {
  rm -f "$work"/bench.db*
  measure "$bikeofc" run "$work/spec.json" --db "$work/bench.db" --workers 2 --threads-per-worker 1 --quiet
}

echo "sweep: ${#speeds[@]} points x $trials SDP trials of 60 s ($total trials); $(nproc) cores; load: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq 1 "$repeats"); do
  read -r wall_a cpu_a < <(in_process)
  read -r wall_b cpu_b < <(runner)
  echo "$wall_a $cpu_a $wall_b $cpu_b" | awk -v r="$r" -v n="$total" '{
    printf "run %d: in process %7.1f trials/s (%.3f ms CPU/trial)   bikeofc run %7.1f trials/s (%.3f ms CPU/trial)   rate ratio %5.1f%%   CPU ratio %5.1f%%\n",
      r, n / $1, 1000 * $2 / n, n / $3, 1000 * $4 / n, 100 * $1 / $3, 100 * $2 / $4 }'
done
