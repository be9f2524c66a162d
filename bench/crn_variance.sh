#!/usr/bin/env bash
# How much common random numbers narrow the interval on a difference between two points, at
# equal trials: schemas/examples/paired/crn-variance.json runs each comparison twice, with
# independent and with common random numbers, and `bikeofc compare` gives the 95% interval
# of each difference. Prints, per comparison and quantity, both widths, their ratio and the
# trials the independent run would need for the common run's width (width ~ 1/sqrt(n)).
#   bench/crn_variance.sh [BUILD_DIR] [DB]
set -euo pipefail
build_dir=${1:-build}
bikeofc="$build_dir/cli/bikeofc"
spec="$(dirname "$0")/../schemas/examples/paired/crn-variance.json"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
db=${2:-$work/crn.db}
if [ ! -s "$db" ]; then
  "$bikeofc" run "$spec" --db "$db" --workers 2 --quiet > /dev/null
fi
trials=$(grep -m1 '"trials"' "$spec" | tr -dc 0-9)

# compare_both INDEPENDENT_ID COMMON_ID POINT_A POINT_B LABEL
compare_both() {
  local independent common
  independent=$("$bikeofc" compare "$1:$3" "$1:$4" --db "$db" --format csv | tail -n +2)
  common=$("$bikeofc" compare "$2:$3" "$2:$4" --db "$db" --format csv | tail -n +2)
  paste -d '|' <(echo "$independent") <(echo "$common") |
    awk -F'|' -v label="$5" -v trials="$trials" '{
      split($1, i, ","); split($2, c, ",");
      wi = i[6] - i[5]; wc = c[6] - c[5];
      ratio = wc > 0 ? wi / wc : 0;
      printf "%-34s %-14s %8.4g %8.4g  %9.4g %9.4g %6.2f %8.0f\n", label, i[1], i[4], c[4], wi, wc,
             ratio, (ratio > 0 ? trials * ratio * ratio : 0) }'
}

printf "%-34s %-14s %8s %8s  %9s %9s %6s %8s\n" comparison quantity "diff ind" "diff crn" \
  "width ind" "width crn" ratio "n ind"
echo "(n ind: trials per point the independent run needs for the common run's width; $trials were run)"
speeds=(0.9 0.9167 0.9333 0.95 0.9667 0.9833 1.0 1.0167 1.0333 1.05 1.0667 1.0833 1.1)
for p in $(seq 0 11); do
  compare_both 1 2 "$p" "$((p + 1))" "speed_fraction ${speeds[$p]} - ${speeds[$((p + 1))]}"
done
for j in 0 1 2; do
  compare_both 3 4 "$((2 * j))" "$((2 * j + 1))" "naive - predictive at $((40 + 20 * j)) ms"
done
compare_both 5 6 0 1 "motor_fraction 0.5 - 2"
