#!/usr/bin/env bash
# The same sweeps serially, on 2 threads and on mpirun -np 3 (oversubscribed: 2 worker ranks
# and the master) give byte for byte the same results.csv: a 3 x 2 grid with two impossible
# rows (recorded as failed whichever rank ran them) and a 6-row Latin hypercube.
set -euo pipefail
scansim=$1 src=$2 out=$3 mpirun=$4
fail() { echo "sweep_mpi: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
for name in grid_fail mc; do
  sweep="$src/tests/study/data/$name.yaml" o="$out/$name"
  "$scansim" sweep "$sweep" --out "$o/serial" -j 1 > "$o.serial.log" 2>&1 || fail "$name serial: $(cat "$o.serial.log")"
  "$scansim" sweep "$sweep" --out "$o/j2" -j 2 > "$o.j2.log" 2>&1 || fail "$name -j 2: $(cat "$o.j2.log")"
  "$mpirun" --allow-run-as-root --oversubscribe -np 3 "$scansim" sweep "$sweep" --out "$o/mpi" \
    > "$o.mpi.log" 2>&1 || fail "$name mpirun: $(cat "$o.mpi.log")"
  grep -q "on 2 worker ranks" "$o.mpi.log" || fail "$name: mpirun did not run on 2 worker ranks: $(cat "$o.mpi.log")"
  [ "$(wc -l < "$o/serial/results.csv")" -eq 7 ] || fail "$name: expected a header and 6 rows"
  cmp "$o/serial/results.csv" "$o/j2/results.csv" || fail "$name: -j 2 differs from the serial run"
  cmp "$o/serial/results.csv" "$o/mpi/results.csv" || fail "$name: mpirun -np 3 differs from the serial run"
done
[ "$(grep -c ',ok,' "$out/mc/serial/results.csv")" -eq 6 ] || fail "mc: not every row is ok"
[ "$(grep -c ',SCN_ERR_PARAMETER,' "$out/grid_fail/mpi/results.csv")" -eq 2 ] || fail "grid: the two impossible rows"
[ "$(grep -c ',ok,' "$out/grid_fail/mpi/results.csv")" -eq 4 ] || fail "grid: the four good rows"
echo "sweep_mpi: serial, -j 2 and mpirun -np 3 give the same results.csv (grid with failures, LHS)"
