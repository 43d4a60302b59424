#!/usr/bin/env bash
# scansim run SCENE --set KEY=VALUE: the change is in the resolved scene and the run is the run
# of the same change written in the file (same timeseries.csv, byte for byte); a bad key or value
# exits 2 with a message naming the key; --help says what run does and writes.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
mkdir -p "$out"
"$scansim" run "$src/scenes/servo-step.yaml" --until 0.3 --out "$out/set" \
  --set servo.azimuth.K_p=150 --set 'demand.azimuth.steps[0].angle_deg=3' \
  --set=aircraft.initial.position[2]=-3000 > "$out/set.log" 2>&1 || fail "run --set: exit $?"
grep -q '^    K_p: 150 ' "$out/set/scene.resolved.yaml" || fail "K_p=150 not in the resolved scene"
grep -q 'position: \[0, 0, -3000\]' "$out/set/scene.resolved.yaml" || fail "position[2] not set"
# the same change written in the file
sed -e 's/- {t: 0.05, angle_deg: 5}/- {t: 0.05, angle_deg: 3}/' \
    -e 's/^  fixed: true/  fixed: true\n  initial:\n    position: [0, 0, -3000]/' \
    "$src/scenes/servo-step.yaml" > "$out/edited.yaml"
printf 'servo:\n  azimuth:\n    K_p: 150\n' >> "$out/edited.yaml"
grep -q 'angle_deg: 3' "$out/edited.yaml" || fail "could not edit the scene"
"$scansim" run "$out/edited.yaml" --until 0.3 --out "$out/file" > /dev/null 2>&1 || fail "edited scene: exit $?"
cmp -s "$out/set/timeseries.csv" "$out/file/timeseries.csv" || fail "--set and the edited file give other results"
# and the change changed the run: the plain scene ends elsewhere
"$scansim" run "$src/scenes/servo-step.yaml" --until 0.3 --out "$out/plain" > /dev/null 2>&1
[ "$(tail -1 "$out/plain/timeseries.csv")" != "$(tail -1 "$out/set/timeseries.csv")" ] || fail "--set changed nothing"
# errors: exit 2, the key named, nothing run
expect_refused() { # ARG... then the text the message must contain is the last argument
  local want=${!#} code
  set +e
  msg=$("$scansim" run "$src/scenes/servo-step.yaml" --out "$out/bad" "${@:1:$#-1}" 2>&1); code=$?
  set -e
  [ "$code" -eq 2 ] || fail "$*: exit code $code"
  echo "$msg" | grep -qF -- "$want" || fail "$*: message '$msg' lacks '$want'"
  [ ! -e "$out/bad" ] || fail "$*: wrote results although refused"
}
expect_refused --set servo.azimuth.K_q=1 "servo.azimuth.K_q: unknown key"
expect_refused --set servo.elevation.L_a=0 "servo.elevation.L_a: must be > 0"
expect_refused --set aircraft.fixed=maybe "aircraft.fixed:"
expect_refused --set demand.mode=wander "demand.mode: unknown value 'wander'"
expect_refused --set 'scanner.alpha=0.5' --set 'aircraft.initial.theta_deg=85' "aircraft.initial.theta_deg: 85.0 deg is beyond"
expect_refused --set nothing "--set takes KEY=VALUE"
# --help: what run does and writes
"$scansim" run --help > "$out/help" || fail "run --help: exit $?"
for word in --set timeseries.csv events.csv summary.json scene.resolved.yaml "scene keys"; do
  grep -qF -- "$word" "$out/help" || fail "run --help does not mention $word"
done
echo "cli run --set: ok"
