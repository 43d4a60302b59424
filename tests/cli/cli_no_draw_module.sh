#!/usr/bin/env bash
# A scansim program without its drawing module (lib/scansim/libscansim_render_draw.so missing
# beside it): the run still writes its tables and summary, then fails naming the module and
# every place it was looked for (it said "plots: out of memory"); frames are refused at once
# with the same reason. Then PLplot without its drivers.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
mkdir -p "$out/bin"
cp "$scansim" "$out/bin/scansim" # no lib/scansim/ beside this copy
set +e
"$out/bin/scansim" run "$src/scenes/servo-step.yaml" --until 0.2 --out "$out/run" > "$out/log" 2>&1; code=$?
set -e
cat "$out/log"
[ "$code" -ne 0 ] || fail "a run whose plots cannot be drawn exited 0"
grep -q "plots: the drawing module libscansim_render_draw.so: not found; looked for $out/bin/" "$out/log" ||
  fail "the message does not name the module and where it was looked for"
grep -q "out of memory" "$out/log" && fail "a missing module reported as out of memory"
check_csv_complete "$out/run/timeseries.csv"
[ -s "$out/run/summary.json" ] || fail "no summary.json"
set +e
"$out/bin/scansim" run "$src/scenes/servo-step.yaml" --until 0.2 --frames --out "$out/frames" > "$out/log2" 2>&1; code=$?
set -e
cat "$out/log2"
[ "$code" -ne 0 ] || fail "frames without the drawing module exited 0"
grep -q "output.frames: the drawing module libscansim_render_draw.so: not found" "$out/log2" ||
  fail "the frames' message does not name the module"
# PLplot without its drivers (PLPLOT_DRV_DIR empty) would end the process from plinit, even
# from the preloading thread while the scene runs: the run must end normally, with its tables,
# a summary that says why, and no empty PNG left behind.
mkdir -p "$out/no_drivers"
set +e
PLPLOT_DRV_DIR="$out/no_drivers" "$scansim" run "$src/scenes/servo-step.yaml" --until 0.2 --out "$out/nodrv" > "$out/log3" 2>&1; code=$?
set -e
cat "$out/log3"
[ "$code" -eq 1 ] || fail "exit code $code without PLplot's drivers, expected 1"
grep -q "PLplot has no extcairo device" "$out/log3" || fail "the message does not name PLplot's device"
grep -q "IMMEDIATE EXIT" "$out/log3" && fail "PLplot ended the process"
check_csv_complete "$out/nodrv/timeseries.csv"
grep -q '"status": "failed"' "$out/nodrv/summary.json" || fail "summary does not say failed"
[ ! -e "$out/nodrv/scanner.png" ] || fail "an empty scanner.png was left"
echo "cli without the drawing module or PLplot's drivers: ok"
