#!/usr/bin/env bash
# What bounds one coordinator (issue 31; README "What bounds a coordinator"): the fleet
# bench (build/bench/fleet_bench) loads a real bikeofc-coordinator with simulated worker
# slots, real DDS participants speaking the real protocol on loopback, each slot as fast
# as a core through the runner (4,400 SDP trials/s). Three series, each row one
# fleet_bench run:
#   1. the stored-row ceiling: the one-row INSERT path of old (BIKEOFC_INSERT_ROWS=1)
#      against the multi-row default, alternating, at 256 slots (1.1 M trials/s offered:
#      more than either stores), job size 1024;
#   2. job size: 256 slots at job sizes 64 .. 4096 (messages against rows);
#   3. the fleet: 64 .. 1024 slots at job size 1024, trial rows against summary blocks
#      ("store": "summary").
#
#   bench/scaling_bench.sh BUILD_DIR [SECONDS] [REPEATS]
#
# SECONDS (default 15) is each run's measuring window (after an 8 s warm-up; below some
# 10 s the stored rate shows the flushes' steps rather than the rate); REPEATS
# (default 2) the runs per row of series 1. Prints a Markdown table per series and
# appends every run's JSON report to BUILD_DIR/scaling_bench.jsonl. On a small machine the
# bench's own processes share the cores with the coordinator: their CPU is the "bench"
# column, and what the coordinator could get is the cores less that.
set -euo pipefail

[ $# -ge 1 ] || { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$(readlink -f "$1")
seconds=${2:-15}
repeats=${3:-2}
bench="$build/bench/fleet_bench"
[ -x "$bench" ] || { echo "no $bench (cmake --build $1 --target fleet_bench)" >&2; exit 2; }
jsonl="$build/scaling_bench.jsonl"

# A DDS domain id no test or other benchmark holds (the tests' lock files, runner_harness.hpp).
for id in $(seq 1 230); do
  exec {domain_lock}> "/tmp/bikeofc-test-domain-$id.lock"
  if flock -n "$domain_lock"; then domain=$id; break; fi
  exec {domain_lock}>&-
done
[ -n "${domain:-}" ] || { echo "no free DDS domain id" >&2; exit 1; }

# run ARGS...: one fleet_bench run; prints its JSON report's line.
run() {
  "$bench" --domain "$domain" --seconds "$seconds" --json "$jsonl" "$@" | tail -n 1
}

# row JSON LABEL: a table row from a report.
row() {
  python3 -c '
import json, sys
r = json.loads(sys.argv[1])
def f(key, form, scale=1):  # "-" where the run measured nothing (null in the report)
    return "-" if r.get(key) is None else form % (scale * r[key])
print("| %s | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
    sys.argv[2], r["slots"], r["job_size"], f("offered_trials_per_second", "%.0f"),
    f("returned_trials_per_second", "%.0f"), f("stored_trials_per_second", "%.0f"),
    f("jobs_per_second", "%.0f"), f("coordinator_cores", "%.2f"),
    f("coordinator_us_per_stored_row", "%.2f"), f("coordinator_peak_rss_mib", "%.0f"),
    f("assignment_latency_ms_p50", "%.1f"), f("slots_busy_fraction", "%.1f%%", 100),
    f("bench_cores", "%.2f")))
' "$1" "$2"
}

header() {
  echo
  echo "$1"
  echo
  echo "| path | slots | job size | offered/s | returned/s | stored/s | jobs/s | coordinator cores | us per row | peak RSS MiB | latency p50 ms | slots busy | bench cores |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
}

echo "$(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load before: $(cut -d' ' -f1-3 /proc/loadavg); DDS domain $domain; window $seconds s"

header "1. Stored rows: the one-row INSERT path against multi-row INSERTs (256 slots x 4,400 trials/s, jobs of 1024)"
for repeat in $(seq 1 "$repeats"); do
  row "$(run --slots 256 --processes 4 --workers-per-process 4 --job-size 1024 --coordinator-env BIKEOFC_INSERT_ROWS=1)" "one row per INSERT"
  row "$(run --slots 256 --processes 4 --workers-per-process 4 --job-size 1024)" "64 rows per INSERT"
done

header "2. Job size (256 slots x 4,400 trials/s)"
for job_size in 64 256 1024 4096; do
  row "$(run --slots 256 --processes 4 --workers-per-process 4 --job-size "$job_size")" "64 rows per INSERT"
done

header "3. The fleet (jobs of 1024, 4,400 trials/s per slot): trial rows and summary blocks"
for slots in 64 256 1024; do
  row "$(run --slots "$slots" --processes 4 --workers-per-process 4 --job-size 1024)" "64 rows per INSERT"
  row "$(run --slots "$slots" --processes 4 --workers-per-process 4 --job-size 1024 --store summary)" "summary blocks"
done
