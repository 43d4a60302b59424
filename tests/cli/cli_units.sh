#!/bin/bash
# Units one way (issue 16, item 5): every CSV table a scansim command writes, NAME.csv, has
# NAME.units.csv beside it ("column,unit,description") naming each of the table's columns
# exactly once, in the table's order, each with a unit. Runs every command that writes a
# table (run, compare, servo step and bode, bg simulate, validate, sweep, tune) on short
# inputs and checks each table it wrote; the list of tables expected per command makes a
# command that stops writing one fail too.
# usage: cli_units.sh SCANSIM SOURCE_DIR OUT_DIR
set -u
bin=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out" && mkdir -p "$out"

run() { "$@" > "$out/last.log" 2>&1 || { cat "$out/last.log" >&2; fail "$* exited $?"; }; }

run "$bin" run "$src/scenes/servo-step.yaml" --until 0.05 --out "$out/run"
run "$bin" run "$src/scenes/servo-step.yaml" --until 0.05 --set servo.azimuth.K_p=120 --out "$out/run2"
run "$bin" compare "$out/run" "$out/run2" --out "$out/compare"
run "$bin" servo step --axis az --deg 1 --t-end 0.05 --out "$out/step"
run "$bin" servo bode --axis el --loop position --out "$out/bode"
run "$bin" bg simulate "$src/bondgraph/models/rlc.yaml" --until 0.01 --out "$out/bg"
run "$bin" validate "$src/scenes/servo-step.yaml" --until 0.02 --out "$out/validate"
run "$bin" sweep "$src/scenes/sweeps/servo-step-grid.yaml" -j 1 --out "$out/sweep"
run "$bin" tune "$src/tests/study/data/tune_zeta.yaml" -j 1 --out "$out/tune"

# the tables each command must have written (relative to $out)
expected="run/timeseries.csv run/events.csv run2/timeseries.csv run2/events.csv
compare/compare.csv step/step.csv bode/bode.csv bg/bg.csv validate/validate.csv
validate/servo-step/simbody/timeseries.csv validate/servo-step/simbody/events.csv
validate/servo-step/simbody/energy.csv validate/servo-step/bondgraph/timeseries.csv
validate/servo-step/bondgraph/events.csv validate/servo-step/bondgraph/energy.csv
sweep/results.csv sweep/journal.csv tune/results.csv"
found=$(cd "$out" && find . -name '*.csv' ! -name '*.units.csv' | sed 's|^\./||' | sort)
for f in $expected; do
  echo "$found" | grep -qx "$f" || fail "$f was not written"
done

n=0
for f in $found; do
  csv="$out/$f"
  units="${csv%.csv}.units.csv"
  [ -f "$units" ] || fail "$f has no units sidecar ${units#$out/}"
  [ "$(head -1 "$units")" = "column,unit,description" ] || fail "${units#$out/}: header is not column,unit,description"
  # the table's header: its first line, or the second for the sweep journal (its first line
  # is the sweep's identity)
  line=1
  case "$f" in */journal.csv) line=2 ;; esac
  header=$(sed -n "${line}p" "$csv" | tr ',' '\n')
  named=$(tail -n +2 "$units" | cut -d, -f1)
  [ "$header" = "$named" ] || fail "${units#$out/} does not name the columns of $f in order:
$(diff <(echo "$header") <(echo "$named"))"
  dups=$(echo "$named" | sort | uniq -d)
  [ -z "$dups" ] || fail "${units#$out/} names a column twice: $dups"
  # every row: a name, a non-empty unit, a description
  awk -F, 'NR > 1 && ($2 == "" || NF < 3) { printf "row %d (%s) has no unit\n", NR, $1; bad = 1 }
           END { exit bad }' "$units" || fail "${units#$out/}: a column without a unit"
  n=$((n + 1))
done
echo "cli_units: $n tables, each with a units sidecar naming every column once with a unit"
