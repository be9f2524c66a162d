#!/usr/bin/env bash
# docs/DATABASE.md's Python example on a real database: `bikeofc run` on a small spec, then
# docs/examples/read_results.py, whose per-point skid % must be what `bikeofc results` says.
# Arguments: the bikeofc binary, the source directory.
set -euo pipefail
bikeofc=$1
source_dir=$2
directory=$(mktemp -d)
trap 'rm -rf "$directory"' EXIT
cat >"$directory/spec.json" <<'SPEC'
{"name": "example", "model": "sdp", "trials": 4, "duration": 2, "dt": 0.01, "seed": 1,
 "parameters": {"noise": 0.05}, "sweep": {"speed_fraction": [0.9, 1.1]}}
SPEC
"$bikeofc" run "$directory/spec.json" --db "$directory/results.db" --workers 1 --quiet >/dev/null
printed=$(python3 "$source_dir/docs/examples/read_results.py" "$directory/results.db")
echo "$printed"
grep -qF "experiment 1 'example': 2 points, 8 trials" <<<"$printed"
for point in 0 1; do
  skid=$("$bikeofc" results 1 --db "$directory/results.db" --format json |
    python3 -c "import json, sys; rows = json.load(sys.stdin); print(f\"{rows[$point]['skid_pct']:.1f}\")")
  grep -qF "point $point (speed_fraction = " <<<"$printed"
  grep -E "point $point \(" <<<"$printed" | grep -qF ": $skid% skid"
done
echo "database example: ok"
