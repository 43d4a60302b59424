#!/usr/bin/env bash
# A sweep killed (SIGKILL) part-way resumes when started again with the same file and DIR:
# the rows finished before the kill are not run again, a half-written row is dropped, and the
# final results.csv is byte for byte that of an uninterrupted run.
set -euo pipefail
scansim=$1 src=$2 out=$3
fail() { echo "sweep_kill_resume: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
sweep="$src/tests/study/data/kill.yaml"
"$scansim" sweep "$sweep" --out "$out/whole" -j 1 > "$out/whole.log" 2>&1 || fail "uninterrupted run failed"
"$scansim" sweep "$sweep" --out "$out/killed" -j 1 > "$out/killed.log" 2>&1 &
pid=$!
for _ in $(seq 1 2000); do  # wait for 3 finished rows (2 header lines + 3)
  [ -f "$out/killed/journal.csv" ] && [ "$(wc -l < "$out/killed/journal.csv")" -ge 5 ] && break
  sleep 0.005
done
kill -9 "$pid" 2>/dev/null || fail "the sweep ended before it could be killed"
wait "$pid" 2>/dev/null || true
[ ! -f "$out/killed/results.csv" ] || fail "a killed sweep should not have written results.csv"
before=$(($(wc -l < "$out/killed/journal.csv") - 2))
[ "$before" -ge 3 ] && [ "$before" -lt 12 ] || fail "killed with $before rows done"
printf '11,130,28,ok,"",99' >> "$out/killed/journal.csv"   # a torn last row
"$scansim" sweep "$sweep" --out "$out/killed" -j 2 > "$out/resume.log" 2>&1 || fail "resume failed: $(cat "$out/resume.log")"
grep -q "($before resumed, $((12 - before)) run now, 0 failed)" "$out/resume.log" \
  || fail "expected $before resumed rows: $(cat "$out/resume.log")"
cmp "$out/whole/results.csv" "$out/killed/results.csv" || fail "the resumed results.csv differs"
echo "sweep_kill_resume: killed after $before rows; resumed; results.csv identical"
