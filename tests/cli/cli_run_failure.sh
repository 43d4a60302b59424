#!/usr/bin/env bash
# A run that fails part-way (the aircraft pitches through the 89 deg Cardan limit, docs/model.md
# section 7) ends with exit code 1 and a clear message, and leaves valid results: complete
# CSV rows up to the failure and a summary that says it failed and when.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
mkdir -p "$out"
sed -e 's/    velocity: \[250, 0, 0\]/    velocity: [250, 0, 0]\n    theta_deg: 80\n    pqr: [0, 3, 0]/' \
    -e 's/rate: 100$/rate: 1000/' "$src/scenes/maneuver-hold.yaml" > "$out/pitch-up.yaml"
grep -q 'theta_deg: 80' "$out/pitch-up.yaml" || fail "could not make the failing scene"
set +e
"$scansim" run "$out/pitch-up.yaml" --out "$out/run" > "$out/log" 2>&1; code=$?
set -e
cat "$out/log"
[ "$code" -eq 1 ] || fail "exit code $code, expected 1"
grep -q "89 deg" "$out/log" || fail "the message does not name the Cardan limit"
grep -q '"status": "failed"' "$out/run/summary.json" || fail "summary does not say failed"
t_fail=$(sed -n 's/.*"simulated_time_s": \([0-9.e+-]*\),.*/\1/p' "$out/run/summary.json")
rows=$(($(wc -l < "$out/run/timeseries.csv") - 1))
check_csv_complete "$out/run/timeseries.csv"
last_t=$(tail -1 "$out/run/timeseries.csv" | cut -d, -f1)
awk -v a="$last_t" -v b="$t_fail" -v n="$rows" 'BEGIN { exit !(n > 10 && a <= b && b - a < 2e-3) }' ||
  fail "rows ($rows, last t $last_t) do not reach the failure time $t_fail"
echo "cli run failure: ok ($rows complete rows, failed at t = $t_fail s)"
