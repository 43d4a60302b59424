#!/usr/bin/env bash
# Run every libFuzzer harness of fuzz/ (built by `make fuzz` into build-fuzz/fuzz/) for
# FUZZ_SECONDS each (default 300), from a working corpus seeded by fuzz/corpus/<name>/, with
# its dictionary. Prints executions, coverage (cov: edges, ft: features) and corpus size per
# harness, and where crashes went. FUZZ_MERGE=1 then minimises the working corpus back into
# fuzz/corpus/<name>/ (replayed by ctest). A finding (crash-*, leak-*, timeout-*, oom-*) goes
# into build-fuzz/findings/<name>/: fix it and copy the input to tests/fuzz/regressions/<name>/.
# usage: scripts/fuzz.sh [BUILD_DIR] [HARNESS...]
set -uo pipefail
build=${1:-build-fuzz}
shift || true
src=$(cd "$(dirname "$0")/.." && pwd)
seconds=${FUZZ_SECONDS:-300}
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(scene bg cli_args)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TMPDIR=${TMPDIR:-/tmp}
status=0
for h in "${harnesses[@]}"; do
  work="$build/fuzz-work/$h" findings="$build/findings/$h"
  mkdir -p "$work" "$findings"
  cp -n "$src/fuzz/corpus/$h/"* "$work/" 2>/dev/null || true
  dict=()
  [ -f "$src/fuzz/dict/$h.dict" ] && dict=(-dict="$src/fuzz/dict/$h.dict")
  log="$build/fuzz-$h.log"
  mask=0 # the messages of a FUZZ_CHECK stay in the log; the CLI harness prints usage errors
  [ "$h" = cli_args ] && mask=2
  echo "== fuzz_$h: ${seconds} s, corpus $work, findings $findings"
  "$build/fuzz/fuzz_$h" "$work" "${dict[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -close_fd_mask="$mask" -print_final_stats=1 -artifact_prefix="$findings/" > "$log" 2>&1
  rc=$?
  # the last status line and the final statistics
  grep -E '^#[0-9]+' "$log" | tail -1
  grep -E 'stat::number_of_executed_units|stat::peak_rss_mb|stat::new_units_added' "$log"
  ls "$findings" | sed 's/^/  finding: /'
  [ $rc -eq 0 ] || { echo "fuzz_$h stopped with $rc (see $log)"; status=1; }
  if [ "${FUZZ_MERGE:-0}" = 1 ]; then
    mkdir -p "$build/fuzz-merged/$h" && rm -rf "$build/fuzz-merged/$h"/*
    "$build/fuzz/fuzz_$h" -merge=1 -close_fd_mask=2 "$build/fuzz-merged/$h" "$work" >> "$log" 2>&1
    rm -f "$src/fuzz/corpus/$h/"* && cp "$build/fuzz-merged/$h/"* "$src/fuzz/corpus/$h/"
    echo "  merged: $(ls "$src/fuzz/corpus/$h" | wc -l) inputs in fuzz/corpus/$h/"
  fi
done
exit $status
