#!/usr/bin/env bash
# scansim run on the servo-step scene: exit 0, the four files, the named SI columns, one row
# per output sample (1 kHz over 1.2 s: 1201 rows), and a summary that says ok.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
# a track.png from an earlier run in this directory (the servo-step aircraft stays put, so this
# run draws none): it must not be left looking like this run's
mkdir -p "$out"
echo "an earlier run's figure" > "$out/track.png"
"$scansim" run "$src/scenes/servo-step.yaml" --out "$out" > "$out.log" 2>&1 || fail "exit code $?"
[ ! -e "$out/track.png" ] || fail "an earlier run's track.png was left beside this run's figures"
for f in timeseries.csv events.csv summary.json scene.resolved.yaml; do
  [ -s "$out/$f" ] || fail "missing $out/$f"
done
header=$(head -1 "$out/timeseries.csv")
for col in t x y z psi theta phi p q r alpha epsilon alpha_dot epsilon_dot alpha_d epsilon_d \
           alpha_rate_d epsilon_rate_d i_az i_el u_az u_el mode_az mode_el; do
  echo ",$header," | grep -q ",$col," || fail "column $col missing"
done
rows=$(($(wc -l < "$out/timeseries.csv") - 1))
[ "$rows" -eq 1201 ] || fail "expected 1201 rows, got $rows"
check_csv_complete "$out/timeseries.csv"
grep -q '"status": "ok"' "$out/summary.json" || fail "summary does not say ok"
grep -q 'step,"azimuth demand steps to 5 deg"' "$out/events.csv" || fail "azimuth step event missing"
# the resolved scene loads back and runs the same: same final row
"$scansim" run "$out/scene.resolved.yaml" --out "$out/again" > /dev/null 2>&1 || fail "resolved scene does not run"
[ "$(tail -1 "$out/timeseries.csv")" = "$(tail -1 "$out/again/timeseries.csv")" ] || fail "resolved scene gives another result"
# bad usage and bad input: exit 2 with a message naming the file and line
if "$scansim" run > /dev/null 2>&1; then fail "no scene accepted"; fi
printf 'scene: x\nservo:\n  azimuth:\n    L_a: 0\n' > "$out/bad.yaml"
set +e
msg=$("$scansim" run "$out/bad.yaml" --out "$out/bad" 2>&1); code=$?
set -e
[ "$code" -eq 2 ] || fail "bad scene: exit code $code"
echo "$msg" | grep -q "bad.yaml:4: servo.azimuth.L_a: must be > 0" || fail "bad scene message: $msg"
echo "cli run: ok"
