#!/usr/bin/env bash
# scansim tune serially, on 2 threads, under mpirun -np 3 (oversubscribed: the master and 2
# worker ranks that share each point's judges) and under mpirun -np 1 (serial fallback) gives
# byte for byte the same results.csv and best.yaml (tests/study/data/tune_mpi.yaml: two
# gains, four judges, 32 evaluations). Part of its box makes one judge fail: those points
# must be in the history with that judge's status and message and the other judges' figures,
# whichever rank ran them, and the best point must still be found (feasible).
set -euo pipefail
scansim=$1 src=$2 out=$3 mpirun=$4
fail() { echo "tune_mpi: $*" >&2; exit 1; }
tune="$src/tests/study/data/tune_mpi.yaml"
rm -rf "$out"; mkdir -p "$out"
"$scansim" tune "$tune" --out "$out/serial" -j 1 --quiet > "$out/serial.log" 2>&1 || fail "serial: $(cat "$out/serial.log")"
"$scansim" tune "$tune" --out "$out/j2" -j 2 --quiet > "$out/j2.log" 2>&1 || fail "-j 2: $(cat "$out/j2.log")"
"$mpirun" --allow-run-as-root --oversubscribe -np 3 "$scansim" tune "$tune" --out "$out/mpi" --quiet \
  > "$out/mpi.log" 2>&1 || fail "mpirun -np 3: $(cat "$out/mpi.log")"
"$mpirun" --allow-run-as-root -np 1 "$scansim" tune "$tune" --out "$out/mpi1" --quiet --no-plots \
  > "$out/mpi1.log" 2>&1 || fail "mpirun -np 1: $(cat "$out/mpi1.log")"
grep -q "on 2 worker ranks" "$out/mpi.log" || fail "mpirun -np 3 did not run on 2 worker ranks: $(cat "$out/mpi.log")"
grep -q "on 2 threads" "$out/j2.log" || fail "-j 2 did not run on 2 threads: $(cat "$out/j2.log")"
# every judge of every point went through the farm: 32 evaluations x 4 judges
grep -q "master: 128 judges handed out" "$out/mpi.log" || fail "not 128 judges handed out: $(cat "$out/mpi.log")"
for run in j2 mpi mpi1; do
  for f in results.csv best.yaml; do
    cmp "$out/serial/$f" "$out/$run/$f" || fail "$run: $f differs from the serial run"
  done
done
csv="$out/mpi/results.csv"
[ "$(wc -l < "$csv")" -eq 33 ] || fail "expected a header and 32 evaluations"
# the history is in evaluation order: the first field of row k is k
awk -F, 'NR > 1 && $1 != NR - 2 { exit 1 }' "$csv" || fail "rows out of evaluation order"
# failed points: the scene judge refused, the rig and Bode judges' figures recorded (field 9 is
# small.overshoot_pct; a point whose judges all failed would leave it empty)
nfail=$(grep -c ',SCN_ERR_PARAMETER,"wide: ' "$csv" || true)
[ "$nfail" -ge 1 ] || fail "no point where the scene judge failed (the box reaches K_v > 11.7)"
grep ',SCN_ERR_PARAMETER,"wide: ' "$csv" | awk -F'"' '{ split($3, f, ","); if (f[4] == "") exit 1 }' \
  || fail "a failed point lost the other judges' figures"
[ "$(grep -c ',ok,' "$csv")" -eq $((32 - nfail)) ] || fail "every other point must be ok"
grep -q "NO POINT MEETS" "$out/mpi.log" && fail "no feasible point found"
echo "tune_mpi: serial, -j 2, mpirun -np 3 and -np 1 give the same results.csv and best.yaml ($nfail failed points)"
