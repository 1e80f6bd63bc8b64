#!/usr/bin/env bash
# Fuzzes the file loaders with libFuzzer (ASan + UBSan build in build-asan/, made by
# scripts/sanitize.sh): fuzz_gltf_load (glTF / GLB scenes) and fuzz_sun_image (sun images
# through OpenImageIO), SECONDS each (default 60), one after the other. New inputs go to
# build-asan/fuzz/<target>/corpus (the seed corpus in tests/fuzz/corpus stays as committed),
# crashes to build-asan/fuzz/<target>/crash-*. Prints executions and time per target; exits
# non-zero when a target crashed, leaked or tripped a sanitizer.
# KOMOREBI_FUZZ_SEED=N fixes libFuzzer's seed (sanitize.sh sets 1 for CI's short run, so a red
# run can be reproduced and a green one is not a lucky draw); unset, each run draws its own.
# Usage: fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${KOMOREBI_ASAN_BUILD:-$root/build-asan}"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(gltf_load sun_image)
# fast_unwind_on_malloc=0: the full stack of each allocation, so LSan can match a suppression
# by the third-party frame that leaked (libstdc++ has no frame pointers: the fast unwinder
# stops there, before OpenImageIO's frame that scripts/lsan.supp names).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
seed=()
[ -n "${KOMOREBI_FUZZ_SEED:-}" ] && seed=(-seed="$KOMOREBI_FUZZ_SEED")
status=0
for t in "${targets[@]}"; do
  bin="$build/bin/fuzz_$t"
  [ -x "$bin" ] || { echo "fuzz: $bin missing; run scripts/sanitize.sh first" >&2; exit 2; }
  work="$build/fuzz/$t"
  mkdir -p "$work/corpus"
  seeds=("$root/tests/fuzz/corpus/$t" "$root/tests/data")
  [ "$t" = sun_image ] && seeds+=("$root/samples/assets")
  log="$work/fuzz-$(date +%Y%m%d-%H%M%S).log"
  rc=0
  t0=$(date +%s)
  # -rss_limit_mb: a file that makes a loader touch gigabytes is a bug. Single mallocs may
  # reach 4 GB: OpenEXR allocates a header attribute of whatever size the file declares
  # (int32) and fails on the short read without touching it (komorebi-render: 140 MB, exit 2).
  "$bin" "$work/corpus" "${seeds[@]}" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
    -malloc_limit_mb=4096 "${seed[@]}" -print_final_stats=1 -artifact_prefix="$work/" >"$log" 2>&1 || rc=$?
  elapsed=$(( $(date +%s) - t0 ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz: $t: exit $rc, $execs executions in $elapsed s, corpus $(ls "$work/corpus" | wc -l) files; log $log"
  if [ $rc -ne 0 ]; then
    status=1
    grep -E "ERROR: |runtime error|SUMMARY|Test unit written" "$log" | head -20
  fi
done
exit $status
