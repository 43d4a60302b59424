#!/usr/bin/env bash
# scansim scene keys | default: every key of the schema listed once with unit, default and
# meaning; angles name their _deg form; the default scene printed as YAML loads back and
# resolves to itself; every listed key is accepted by run --set with its listed default.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
mkdir -p "$out"
"$scansim" scene keys > "$out/keys.txt" || fail "scene keys: exit $?"
head -1 "$out/keys.txt" | grep -q '^KEY  *UNIT  *DEFAULT  *MEANING$' || fail "keys header: $(head -1 "$out/keys.txt")"
n=$(($(wc -l < "$out/keys.txt") - 1))
[ "$n" -gt 100 ] || fail "only $n keys listed"
dups=$(tail -n +2 "$out/keys.txt" | awk '{print $1}' | sort | uniq -d)
[ -z "$dups" ] || fail "keys listed twice: $dups"
line() { grep "^$1 " "$out/keys.txt" || fail "key $1 not listed"; }
line servo.azimuth.K_p | grep -q 'V/rad .* position loop proportional gain' || fail "K_p line: $(line servo.azimuth.K_p)"
line scanner.alpha | grep -qF '(or scanner.alpha_deg in deg)' || fail "alpha does not name its _deg form"
line aircraft.initial.pqr | grep -qF 'pqr_deg in deg/s' || fail "pqr does not name its deg/s form"
line demand.mode | grep -qF '(one of: axes, hold_inertial, mission)' || fail "demand.mode does not list its values"
# the default scene: loads back, and its resolved copy is the same text (after the header)
"$scansim" scene default > "$out/default.yaml" || fail "scene default: exit $?"
"$scansim" run "$out/default.yaml" --until 0.01 --out "$out/run" > /dev/null 2>&1 || fail "the default scene does not run"
diff <(tail -n +3 "$out/default.yaml") <(tail -n +3 "$out/run/scene.resolved.yaml") > /dev/null ||
  fail "the default scene resolves to another scene"
# the listed defaults are the default scene's values: set every numeric key to its listed
# default through --set and the resolved scene does not change
# (units have spaces: the DEFAULT column is found by its place in the header)
args=()
while read -r key value; do
  case "$value" in \[*|\"*|true|false) continue ;; esac
  case "$key" in *"[i]."*) continue ;; esac # a list element's key: its default, not a key to set
  [[ $value =~ ^-?[0-9] ]] && args+=(--set "$key=$value")
done < <(awk 'NR == 1 { c = index($0, "DEFAULT"); next }
              { v = substr($0, c); sub(/ .*/, "", v); print $1, v }' "$out/keys.txt")
[ "${#args[@]}" -gt 200 ] || fail "too few numeric keys (${#args[@]} arguments)"
echo "${args[*]}" | grep -qF -- "--set aircraft.Ixx=" || fail "a key with a unit of two words was not read"
# a derived value set explicitly stops following its base; the `derived` list, set last, makes
# the derived ones follow again as in the default scene
args+=(--set "derived=$(sed -n 's/^derived: //p' "$out/run/scene.resolved.yaml")")
"$scansim" run "$out/default.yaml" --until 0.01 --out "$out/again" "${args[@]}" > /dev/null 2>&1 ||
  fail "setting the listed defaults fails"
diff <(tail -n +3 "$out/run/scene.resolved.yaml") <(tail -n +3 "$out/again/scene.resolved.yaml") > /dev/null ||
  fail "a listed default is not the default scene's value"
# a prefix lists that section only
"$scansim" scene keys servo.elevation > "$out/el.txt" || fail "scene keys PREFIX: exit $?"
[ "$(tail -n +2 "$out/el.txt" | grep -vc '^servo\.elevation\.')" -eq 0 ] || fail "scene keys servo.elevation lists other keys"
[ "$(tail -n +2 "$out/el.txt" | wc -l)" -eq "$(grep -c '^servo\.elevation\.' "$out/keys.txt")" ] || fail "scene keys servo.elevation misses keys"
# help and bad usage
"$scansim" scene --help > "$out/help" || fail "scene --help: exit $?"
grep -q "keys" "$out/help" && grep -q "default" "$out/help" || fail "scene --help: $(cat "$out/help")"
"$scansim" scene keys --help | grep -q "KEY_deg" || fail "scene keys --help"
set +e
"$scansim" scene > /dev/null 2>&1; a=$?
"$scansim" scene frobnicate > /dev/null 2>&1; b=$?
"$scansim" scene keys no.such.section > /dev/null 2>&1; c=$?
"$scansim" scene default extra > /dev/null 2>&1; d=$?
set -e
[ "$a" -eq 2 ] && [ "$b" -eq 2 ] && [ "$c" -eq 2 ] && [ "$d" -eq 2 ] || fail "bad usage exit codes $a $b $c $d"
echo "cli scene: ok ($n keys)"
