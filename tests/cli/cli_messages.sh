#!/usr/bin/env bash
# What the commands say to a user (a review's findings): `scansim servo step` says "not
# settled" for a response that limit-cycles (not the end time), and summary.json gives null;
# `servo bode` notes a conditionally stable loop with a small lower gain margin; `scansim run --help` describes
# --engine, and a wrong engine is reported as the option typed; the controller example's
# overshoot is never negative (the definition of servo step and summary.json: 0 when the
# response never passes the target).
# usage: cli_messages.sh SCANSIM SOURCE_DIR WORKDIR [EXAMPLE_PID_2KHZ]
set -u
scansim=$1 src=$2 work=$3 example=${4:-}
source "$src/tests/cli/cli_lib.sh"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1

# K_p = 5000: u slams +-10 V, theta_L swings 0.61-1.35 deg about the 1 deg target
out=$("$scansim" servo step --axis az --deg 1 --set servo.azimuth.K_p=5000 --t-end 0.5 --out ss 2>err.txt) ||
  fail "servo step failed: $(cat err.txt)"
grep -q "^settling_s=not settled" <<<"$out" || fail "a limit cycle must be 'not settled': $out"
grep -q "^rise_s=0\.0" <<<"$out" || fail "it does rise (10-90 % in ~13 ms): $out"
# the default gains settle: a number, well inside the record
out=$("$scansim" servo step --axis az --deg 1 --t-end 0.5 --out ok 2>err.txt) || fail "servo step failed"
settle=$(sed -n 's/^settling_s=\([0-9.]*\)$/\1/p' <<<"$out")
[ -n "$settle" ] && awk -v s="$settle" 'BEGIN { exit !(s > 0.05 && s < 0.4) }' ||
  fail "the default azimuth step settles in 0.05-0.4 s: $out"

# servo bode on that loop: PM 99.9 deg and GM inf, but the lower gain margin is 3.2 dB, so it
# notes (stderr) that the loop is conditionally stable and points to servo step; stdout keeps
# its key=value lines. The shipped gains (lower margins 49.8 / 58.1 dB) get no note.
out=$("$scansim" servo bode --axis az --loop position --set servo.azimuth.K_p=5000 --out bode_lc 2>err.txt) ||
  fail "servo bode failed: $(cat err.txt)"
grep -q "^gain_margin_low_db=3\.1" <<<"$out" || fail "K_p = 5000: lower gain margin about 3.2 dB: $out"
grep -q "note: gain_margin_low_db=3\.2 is below 20 dB: the loop is conditionally stable" err.txt &&
  grep -q "limit-cycle" err.txt && grep -q "scansim servo step --axis az" err.txt ||
  fail "K_p = 5000: bode must note the conditional stability and point to servo step: $(cat err.txt)"
grep -q "note" <<<"$out" && fail "the note goes to stderr, not among the key=value lines: $out"
for axis in az el; do
  "$scansim" servo bode --axis $axis --loop position --out bode_$axis >/dev/null 2>err.txt ||
    fail "servo bode $axis failed: $(cat err.txt)"
  [ -s err.txt ] && fail "the shipped $axis gains need no note: $(cat err.txt)"
done

# summary.json the same: the limit cycle of a full run (5 deg step at 0.05 s) ending at 0.35 s,
# on a 5 ms sample inside the band as the response crosses it, has not settled (null; before:
# 0.297 s); the default gains settle (0.21 s)
"$scansim" run "$src/scenes/servo-step.yaml" --set servo.azimuth.K_p=5000 --set output.plots=false \
  --until 0.35 --out lc >/dev/null 2>err.txt || fail "run lc failed: $(cat err.txt)"
grep -q '"settling_s": null' lc/summary.json || fail "a limit cycle's summary must say settling_s null: $(grep settling lc/summary.json)"
"$scansim" run "$src/scenes/servo-step.yaml" --set output.plots=false --out settles >/dev/null 2>err.txt ||
  fail "run settles failed: $(cat err.txt)"
grep -q '"azimuth": {.*"settling_s": 0\.2' settles/summary.json ||
  grep -A3 '"azimuth"' settles/summary.json | grep -q '"settling_s": 0\.2' ||
  fail "the default step settles in 0.2x s: $(grep settling settles/summary.json)"

# run --help describes every option of its usage line, --engine included
help=$("$scansim" run --help) || fail "run --help failed"
grep -q "^  --engine NAME" <<<"$help" || fail "run --help does not describe --engine"
for opt in --set --frames --fps --size --camera --out --until --engine; do
  grep -q -- "$opt" <<<"$help" || fail "run --help does not mention $opt"
done
# a wrong value is reported as the option the user typed
"$scansim" run "$src/scenes/servo-step.yaml" --engine bondgrph --out bad >/dev/null 2>err.txt
rc=$?
[ $rc -eq 2 ] || fail "--engine bondgrph must exit 2, got $rc"
grep -q "scansim run: --engine bondgrph: engine: unknown value 'bondgrph'" err.txt ||
  fail "the message must name --engine bondgrph: $(cat err.txt)"
grep -q -- "--set engine" err.txt && fail "the message names --set, not typed: $(cat err.txt)"
"$scansim" run "$src/scenes/servo-step.yaml" --frames --fps -3 --out bad >/dev/null 2>err.txt
grep -q "scansim run: --fps -3:" err.txt || fail "the message must name --fps -3: $(cat err.txt)"
"$scansim" run "$src/scenes/servo-step.yaml" --set engine=nope --out bad >/dev/null 2>err.txt
grep -q "scansim run: --set engine=nope:" err.txt || fail "a --set keeps its own name: $(cat err.txt)"

# the PID example: overshoot >= 0, and its printed metrics parse as numbers
if [ -n "$example" ]; then
  out=$("$example" "$src/scenes/servo-step.yaml" 2>err.txt) || fail "$example failed: $(cat err.txt)"
  os=$(sed -n 's/^overshoot_pct=//p' <<<"$out")
  awk -v o="$os" 'BEGIN { exit !(o != "" && o + 0 >= 0) }' || fail "overshoot_pct must be >= 0: $out"
  grep -Eq "^settling_s=([0-9.]+|not settled)$" <<<"$out" || fail "settling_s: $out"
fi
echo "cli_messages: all checks passed"
