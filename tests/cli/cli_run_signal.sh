#!/usr/bin/env bash
# SIGINT and SIGTERM during `scansim run` (issue 14, item 2): the run stops at the next step,
# the files hold what was computed (complete timeseries rows, events, a summary with status
# "interrupted" and the time reached) and the exit code is 128 + the signal (130, 143).
# The signal is sent by this script once the run has written rows, so it lands mid-run.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
mkdir -p "$out"

interrupt() { # interrupt SIGNAL EXPECTED_CODE
  local sig=$1 want=$2 dir="$out/$1"
  # search-orbit over 600 s takes minutes: a signal is sure to find it running
  "$scansim" run "$src/scenes/search-orbit.yaml" --until 600 --out "$dir" > "$out/$sig.log" 2>&1 &
  local pid=$!
  for _ in $(seq 600); do # wait (up to 60 s) for a few rows to be written
    [ -f "$dir/timeseries.csv" ] && [ "$(wc -l < "$dir/timeseries.csv")" -gt 20 ] && break
    sleep 0.1
  done
  kill -s "$sig" "$pid"
  set +e
  wait "$pid"; local code=$?
  set -e
  cat "$out/$sig.log"
  [ "$code" -eq "$want" ] || fail "$sig: exit code $code, expected $want"
  grep -q "interrupted by SIG$sig" "$out/$sig.log" || fail "$sig: the message does not name the signal"
  grep -q '"status": "interrupted"' "$dir/summary.json" || fail "$sig: summary does not say interrupted"
  local t_end rows last_t
  t_end=$(sed -n 's/.*"simulated_time_s": \([0-9.e+-]*\),.*/\1/p' "$dir/summary.json")
  check_csv_complete "$dir/timeseries.csv"
  rows=$(($(wc -l < "$dir/timeseries.csv") - 1))
  last_t=$(tail -1 "$dir/timeseries.csv" | cut -d, -f1)
  # the rows reach the time stopped at (output every 0.04 s) and it is well before 600 s
  awk -v a="$last_t" -v b="$t_end" -v n="$rows" 'BEGIN { exit !(n > 20 && a <= b && b - a < 0.04 + 1e-9 && b < 600) }' ||
    fail "$sig: rows ($rows, last t $last_t) do not reach the time stopped at, $t_end s"
  grep -q "\"message\": \"interrupted by SIG$sig at t = " "$dir/summary.json" || fail "$sig: summary message"
  head -1 "$dir/events.csv" | grep -q '^t,kind,detail$' || fail "$sig: events.csv header"
  echo "$sig: ok (exit $code, $rows complete rows, stopped at t = $t_end s)"
}
interrupt INT 130
interrupt TERM 143
