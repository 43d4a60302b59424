#!/usr/bin/env bash
# The same sweep (a 6-row Latin hypercube) serially, on 2 threads and on mpirun -np 3
# (oversubscribed: 2 worker ranks and the master) gives byte for byte the same results.csv.
set -euo pipefail
scansim=$1 src=$2 out=$3 mpirun=$4
fail() { echo "sweep_mpi: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
sweep="$src/tests/study/data/mc.yaml"
"$scansim" sweep "$sweep" --out "$out/serial" -j 1 > "$out/serial.log" 2>&1 || fail "serial run: $(cat "$out/serial.log")"
"$scansim" sweep "$sweep" --out "$out/j2" -j 2 > "$out/j2.log" 2>&1 || fail "-j 2 run: $(cat "$out/j2.log")"
"$mpirun" --allow-run-as-root --oversubscribe -np 3 "$scansim" sweep "$sweep" --out "$out/mpi" \
  > "$out/mpi.log" 2>&1 || fail "mpirun: $(cat "$out/mpi.log")"
grep -q "on 2 worker ranks" "$out/mpi.log" || fail "mpirun did not run on 2 worker ranks: $(cat "$out/mpi.log")"
[ "$(wc -l < "$out/serial/results.csv")" -eq 7 ] || fail "expected a header and 6 rows"
[ "$(grep -c ',ok,' "$out/serial/results.csv")" -eq 6 ] || fail "not every row is ok"
cmp "$out/serial/results.csv" "$out/j2/results.csv" || fail "-j 2 differs from the serial run"
cmp "$out/serial/results.csv" "$out/mpi/results.csv" || fail "mpirun -np 3 differs from the serial run"
echo "sweep_mpi: serial, -j 2 and mpirun -np 3 give the same results.csv"
