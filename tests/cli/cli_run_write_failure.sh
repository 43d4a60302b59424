#!/usr/bin/env bash
# Write failures on the output path (issue 14, item 3): each results file in turn is made
# unwritable (a symbolic link to /dev/full: the disk is full; a directory in its place: it
# cannot be opened). The run must end with a message naming the file, a non-zero exit, and
# never a summary that says ok.
set -euo pipefail
scansim=$1 src=$2 out=$3
. "$src/tests/cli/cli_lib.sh"
rm -rf "$out"
mkdir -p "$out"
scene="$src/scenes/servo-step.yaml"

check() { # check FILE HOW
  local file=$1 how=$2 dir="$out/$1-$2"
  mkdir -p "$dir"
  if [ "$how" = full ]; then ln -s /dev/full "$dir/$file"; else mkdir "$dir/$file"; fi
  set +e
  "$scansim" run "$scene" --until 0.2 --out "$dir" > "$dir.log" 2>&1; local code=$?
  set -e
  [ "$code" -ne 0 ] || { cat "$dir.log"; fail "$file ($how): exit code 0"; }
  grep -q "$dir/$file" "$dir.log" || { cat "$dir.log"; fail "$file ($how): the message does not name the file"; }
  if [ "$file" != summary.json ] && [ -f "$dir/summary.json" ]; then
    grep -q '"status": "ok"' "$dir/summary.json" && fail "$file ($how): the summary says ok"
    grep -q '"status": "failed"' "$dir/summary.json" || fail "$file ($how): the summary does not say failed"
  fi
  grep -q '^scansim run: .*simulated in' "$dir.log" && fail "$file ($how): a success line was printed"
  echo "$file ($how): ok (exit $code: $(grep -m1 "$dir/$file" "$dir.log"))"
}
for f in scene.resolved.yaml timeseries.csv events.csv summary.json; do
  check "$f" full
  check "$f" dir
done

# The disk fills up during the run: a file size limit (ulimit -f, with SIGXFSZ ignored so the
# write fails with EFBIG) stops timeseries.csv part-way. The run fails naming the file, the
# summary says failed, and the table still ends with a complete row.
dir="$out/mid-run"
set +e
( trap '' XFSZ; ulimit -f 100; exec "$scansim" run "$scene" --until 1.0 --set output.plots=false --out "$dir" ) > "$dir.log" 2>&1; code=$?
set -e
cat "$dir.log"
[ "$code" -eq 1 ] || fail "mid-run: exit code $code, expected 1"
grep -q "$dir/timeseries.csv: File too large" "$dir.log" || fail "mid-run: the message does not name timeseries.csv"
grep -q '"status": "failed"' "$dir/summary.json" || fail "mid-run: the summary does not say failed"
grep -q 'timeseries.csv: File too large' "$dir/summary.json" || fail "mid-run: the summary does not say why"
check_csv_complete "$dir/timeseries.csv"
rows=$(($(wc -l < "$dir/timeseries.csv") - 1))
[ "$rows" -gt 10 ] && [ "$rows" -lt 1000 ] || fail "mid-run: $rows rows: the limit did not stop the run part-way"
[ -z "$(tail -c1 "$dir/timeseries.csv")" ] || fail "mid-run: the table ends inside a row"
echo "mid-run: ok ($rows complete rows before the limit)"
