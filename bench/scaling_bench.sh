#!/usr/bin/env bash
# Scaling benchmark (issue 6): how the throughput of one fixed sweep grows with worker
# processes and threads, on loopback and across hosts (the three network namespaces of
# tests/deploy/netns-lab), against the core in process on the same cores; then where the
# coordinator itself becomes the bottleneck, with tiny trials and ever smaller jobs.
#
#   bench/scaling_bench.sh BUILD_DIR [TRIALS_PER_POINT] [TINY_TRIALS] [REPEATS]
#
# BUILD_DIR holds the programs (cli/bikeofc, coordinator/..., worker/...). The sweep is
# 3 SDP points x TRIALS_PER_POINT (default 2000) trials of 60 s; each figure is the best
# of REPEATS (default 2) runs, the least disturbed by other work. Every service is started
# through deploy/bin/bikeofc-launch with deploy/bikeofc.env, as in production; the
# cross-host runs need root (ip netns) and are left out, saying so, without it.
#
# Measures:
#   in process   `bikeofc trial --threads N` per point: the core alone, no DDS, no SQLite.
#   runner       coordinator + W workers x T threads; the rate is trials stored per second
#                from the submission to the last stored trial (the coordinator's own "done
#                ... ms" figure; start-up and discovery excluded). Efficiency: that rate
#                over the in-process rate on min(W x T, cores) threads (the same cores).
#                Coordinator CPU: its user + system time over that interval, in % of one core.
#   coordinator  trials of 0.1 s (5 control intervals, a few us of work each) in jobs of
#                1 .. 1024 trials on 2 workers x 4 threads: what is left is the
#                coordinator's cost per job (messages) and per trial (SQLite rows). Its CPU
#                time per job and per trial gives the rates at which it would fill one
#                core: the ceiling it reaches once enough workers, anywhere, feed it.
# Everything shares this machine's cores: on a small machine the workers, the
# coordinator and the in-process baseline compete, so read rates with the load printed.
set -euo pipefail

[ $# -ge 1 ] || { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' >&2; exit 2; }
build=$(readlink -f "$1")
trials=${2:-2000}
tiny_trials=${3:-40000}
repeats=${4:-2}
root=$(dirname "$(readlink -f "$0")")/..
root=$(readlink -f "$root")
launcher="$root/deploy/bin/bikeofc-launch"
env_file="$root/deploy/bikeofc.env"
lab="$root/tests/deploy/netns-lab"
bikeofc="$build/cli/bikeofc"
cores=$(nproc)
ticks=$(getconf CLK_TCK)
speeds=(0.95 1.0 1.05)

work=$(mktemp -d)
prefix="bikeofc-lab-$$-bench"
lab_up=false
service_pids=()
stop_services() {
  local pid
  for pid in "${service_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${service_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  service_pids=()
}
cleanup() {
  local pid
  for pid in "${service_pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  if $lab_up; then "$lab" down "$prefix"; fi
  rm -rf "$work"
}
trap cleanup EXIT

# A DDS domain id no test or other benchmark holds (the tests' lock files, runner_harness.hpp).
for id in $(seq 1 230); do
  exec {domain_lock}> "/tmp/bikeofc-test-domain-$id.lock"
  if flock -n "$domain_lock"; then domain=$id; break; fi
  exec {domain_lock}>&-
done
[ -n "${domain:-}" ] || { echo "no free DDS domain id" >&2; exit 1; }

export BIKEOFC_DEPLOYMENT="bench-$$" BIKEOFC_DOMAIN="$domain" BIKEOFC_SECURITY_DIR='' BIKEOFC_INSECURE=true BIKEOFC_DEPLOY_DIR="$root/deploy"
export BIKEOFC_COORDINATOR="$build/coordinator/bikeofc-coordinator" BIKEOFC_WORKER="$build/worker/bikeofc-worker"
export BIKEOFC_CLI="$bikeofc"

# run_on HOST COMMAND...: replaces this (sub)shell with COMMAND on a host of the current
# transport ("loopback": this machine's lo; "netns": c, a or b of the lab), with that
# host's launcher settings. ip netns exec, bikeofc-launch and env all exec in turn, so the
# process keeps its PID down to the bikeofc program: killed by PID, nothing survives.
transport=loopback
run_on() {
  local host=$1; shift
  if [ "$transport" = loopback ]; then
    export BIKEOFC_DDS_INTERFACE=lo BIKEOFC_DDS_PEERS=127.0.0.1
    exec "$@"
  fi
  local interface=eth0
  [ "$host" != c ] || interface=lab0
  export BIKEOFC_DDS_INTERFACE=$interface BIKEOFC_DDS_PEERS=10.231.77.1
  if [ "$transport" = secure ]; then export BIKEOFC_SECURITY_DIR="$work/pki/hosts/$host"; fi
  exec ip netns exec "$prefix-$host" "$@"
}
# start_on HOST LOG COMMAND...: run_on in the background, its PID kept for stop_services.
start_on() {
  local host=$1 log=$2; shift 2
  (run_on "$host" "$@") > "$log" 2>&1 &
  service_pids+=("$!")
}

cpu_seconds() { awk -v t="$ticks" '{ printf "%.3f", ($14 + $15) / t }' "/proc/$1/stat"; }

# sweep SPEC WORKERS THREADS: runs SPEC on a fresh coordinator and WORKERS workers (on
# hosts a and b in turn), and sets sweep_result to "trials jobs milliseconds
# coordinator_cpu_seconds". Runs in this shell, so that the EXIT trap knows every PID.
sweep() {
  local spec=$1 workers=$2 threads=$3
  local db="$work/sweep.db" log="$work/coordinator.log"
  rm -f "$db"* "$log" "$work"/worker-*.log
  start_on c "$log" env BIKEOFC_DATABASE="$db" "$launcher" "$env_file" coordinator
  local coordinator=${service_pids[-1]}
  local i host
  for ((i = 0; i < workers; i++)); do
    host=a
    [ $((i % 2)) -eq 0 ] || host=b
    start_on "$host" "$work/worker-$i.log" env BIKEOFC_WORKER_THREADS="$threads" "$launcher" "$env_file" worker
  done
  local deadline=$((SECONDS + 30))
  until [ "$(grep -c ' joined with ' "$log" 2>/dev/null || true)" -ge "$workers" ]; do
    [ $SECONDS -lt $deadline ] || { echo "workers did not join:" >&2; cat "$log" >&2; exit 1; }
    sleep 0.05
  done
  sleep 0.3
  if [ "$(grep -c ' joined with ' "$log")" -ne "$workers" ]; then
    echo "more workers than started joined: a stray process on DDS domain $domain?" >&2; cat "$log" >&2; exit 1
  fi
  local before
  before=$(cpu_seconds "$coordinator")
  (run_on c "$launcher" "$env_file" bikeofc submit "$spec") > /dev/null
  deadline=$((SECONDS + 300))
  until grep -q ') done: ' "$log"; do
    [ $SECONDS -lt $deadline ] || { echo "sweep did not finish:" >&2; tail "$log" >&2; exit 1; }
    sleep 0.02
  done
  local after
  after=$(cpu_seconds "$coordinator")
  local line
  line=$(grep ') done: ' "$log")
  local jobs
  jobs=$(sed -n 's/.* x [0-9]* trials, \([0-9]*\) jobs of .*/\1/p' "$log" | head -1)
  stop_services
  sweep_result=$(echo "$line" | sed -n 's/.* done: \([0-9]*\) trials stored, [0-9]* failed, \([0-9]*\) ms$/\1 \2/p' |
    awk -v j="$jobs" -v b="$before" -v a="$after" '{ print $1, j, $2, a - b }')
}

spec_file() {  # NAME TRIALS DURATION JOB_SIZE POINTS
  local name=$1 count=$2 duration=$3 job_size=$4 points=$5 job=""
  [ "$job_size" = auto ] || job="\"job_size\": $job_size,"
  cat > "$work/$name.json" <<SPEC
{"name": "$name", "model": "sdp", "trials": $count, "duration": $duration, "dt": 0.01, "seed": 1, $job
 "parameters": {"noise": 0.015, "damping": "literal"},
 "sweep": {"speed_fraction": {"linspace": [0.95, 1.05, $points]}}}
SPEC
  echo "$work/$name.json"
}

tiny_spec_file() {  # NAME TRIALS JOB_SIZE: trials of 0.1 s, at most 100,000 per point (the spec's limit)
  local points=$((($2 + 99999) / 100000))
  spec_file "$1" $(($2 / points)) 0.1 "$3" "$points"
}

in_process_rate() {  # THREADS: trials per second of the whole sweep in process, best of $repeats
  local threads=$1 start end i r best=0 rate
  for ((r = 0; r < repeats; r++)); do
    start=$(date +%s.%N)
    for i in "${!speeds[@]}"; do
      "$bikeofc" trial --model sdp --duration 60 --dt 0.01 --noise 0.015 --damping literal \
        --speed-fraction "${speeds[$i]}" --seed 1 --point "$i" --trials "$trials" --threads "$threads" --json > /dev/null
    done
    end=$(date +%s.%N)
    rate=$(awk -v n=$((trials * ${#speeds[@]})) -v s="$start" -v e="$end" 'BEGIN { printf "%.1f", n / (e - s) }')
    best=$(awk -v a="$best" -v b="$rate" 'BEGIN { print (b > a) ? b : a }')
  done
  echo "$best"
}

# best_sweep SPEC WORKERS THREADS: sweep $repeats times; sets sweep_result to the fastest run's.
best_sweep() {
  local r best="" best_rate=0 rate
  for ((r = 0; r < repeats; r++)); do
    sweep "$@"
    rate=$(echo "$sweep_result" | awk '{ print $1 / ($3 / 1000) }')
    if [ -z "$best" ] || awk -v a="$rate" -v b="$best_rate" 'BEGIN { exit !(a > b) }'; then
      best=$sweep_result
      best_rate=$rate
    fi
  done
  sweep_result=$best
}

where() {
  case $1 in
    netns) echo "3 namespaces" ;;
    secure) echo "3 namespaces, DDS Security" ;;
    *) echo loopback ;;
  esac
}

echo "# bikeofc scaling benchmark"
echo
echo "$(date -u +%Y-%m-%dT%H:%MZ), $cores cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "sweep: 3 SDP points x $trials trials of 60 s; best of $repeats runs each; DDS domain $domain; lease $(sed -n 's/^BIKEOFC_DDS_LEASE=//p' "$env_file" | tr -d '"')"
echo

declare -A in_process
for threads in 1 $cores; do in_process[$threads]=$(in_process_rate "$threads"); done
echo "| in process | threads | trials/s |"
echo "|---|---:|---:|"
for threads in 1 $cores; do echo "| bikeofc trial | $threads | ${in_process[$threads]} |"; done
echo

transports=(loopback)
if [ "$(id -u)" -eq 0 ] && "$lab" up "$prefix" > /dev/null 2> "$work/lab.err"; then
  lab_up=true
  transports+=(netns)
else
  echo "(cross-host runs left out: the network lab cannot be made here: $(cat "$work/lab.err" 2> /dev/null))"
  echo
fi

sweep_spec=$(spec_file scaling "$trials" 60 auto 3)
echo "| transport | workers x threads | trials/s | efficiency vs in process on the same cores | coordinator CPU |"
echo "|---|---|---:|---:|---:|"
for transport in "${transports[@]}"; do
  for workers in 1 2 4; do
    for threads in 1 2; do
      best_sweep "$sweep_spec" "$workers" "$threads"
      read -r stored _ ms cpu <<< "$sweep_result"
      slots=$((workers * threads))
      same_cores=$((slots < cores ? slots : cores))
      base=${in_process[$same_cores]:-${in_process[$cores]}}
      awk -v t="$(where "$transport")" -v w="$workers" -v th="$threads" -v n="$stored" -v ms="$ms" -v b="$base" \
        -v c="$cpu" -v sc="$same_cores" 'BEGIN {
          rate = n / (ms / 1000)
          printf "| %s | %d x %d | %.0f | %.0f%% (%d thread%s: %.0f/s) | %.1f%% |\n", t, w, th, rate, 100 * rate / b, sc,
            (sc > 1 ? "s" : ""), b, 100 * c / (ms / 1000)
        }'
    done
  done
done
echo

# Coordinator CPU per job and per stored trial, and the rates at which it would fill one
# core: where it becomes the bottleneck once enough workers (anywhere) feed it.
echo "Coordinator limit: trials of 0.1 s, 2 workers x 4 threads, $tiny_trials trials (more for big jobs) per run"
echo
echo "| transport | job size | jobs/s | trials/s | coordinator CPU | CPU per job | ceiling at one core (jobs/s, trials/s) |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for transport in "${transports[@]}"; do
  for job_size in 1 4 16 64 256 1024; do
    # More trials for bigger jobs, so that every run lasts long enough to measure.
    count=$((tiny_trials * (job_size < 16 ? 1 : job_size / 16)))
    [ "$count" -le 1000000 ] || count=1000000
    tiny_spec=$(tiny_spec_file "tiny-$job_size" "$count" "$job_size")
    best_sweep "$tiny_spec" 2 4
    read -r stored jobs ms cpu <<< "$sweep_result"
    awk -v t="$(where "$transport")" -v js="$job_size" -v n="$stored" -v j="$jobs" -v ms="$ms" -v c="$cpu" 'BEGIN {
      s = ms / 1000
      printf "| %s | %d | %.0f | %.0f | %.0f%% | %.0f us | %.0f, %.0f |\n", t, js, j / s, n / s, 100 * c / s,
        1e6 * c / j, j / c, n / c
    }'
  done
done
echo

# What DDS Security costs: the same runs with every host certified (deploy/make-security).
if $lab_up; then
  "$root/deploy/make-security" "$work/pki" ca "$BIKEOFC_DEPLOYMENT" "$domain" > /dev/null
  "$root/deploy/make-security" "$work/pki" host c coordinator > /dev/null
  "$root/deploy/make-security" "$work/pki" host a worker > /dev/null
  "$root/deploy/make-security" "$work/pki" host b worker > /dev/null
  echo "DDS Security (authentication, access control, encrypted data), against the same runs without it"
  echo
  echo "| transport | run | jobs/s | trials/s | coordinator CPU |"
  echo "|---|---|---:|---:|---:|"
  for transport in netns secure; do
    best_sweep "$sweep_spec" 2 1
    read -r stored jobs ms cpu <<< "$sweep_result"
    awk -v t="$(where "$transport")" -v n="$stored" -v j="$jobs" -v ms="$ms" -v c="$cpu" 'BEGIN {
      s = ms / 1000; printf "| %s | sweep, 2 x 1 | %.0f | %.0f | %.1f%% |\n", t, j / s, n / s, 100 * c / s }'
    tiny_spec=$(tiny_spec_file tiny-secure "$tiny_trials" 1)
    best_sweep "$tiny_spec" 2 4
    read -r stored jobs ms cpu <<< "$sweep_result"
    awk -v t="$(where "$transport")" -v n="$stored" -v j="$jobs" -v ms="$ms" -v c="$cpu" 'BEGIN {
      s = ms / 1000; printf "| %s | 0.1 s trials, job size 1, 2 x 4 | %.0f | %.0f | %.0f%% |\n", t, j / s, n / s, 100 * c / s }'
  done
  echo
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
