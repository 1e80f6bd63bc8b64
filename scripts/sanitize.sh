#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build (clang, build-asan/) of the fast suites
# and the fuzz targets, run as CI's sanitizer step (scripts/test.sh).
#   unit suites:  graph, komorebi (light space), profile, reference, scene, sun, vk, walkthrough,
#                 wind (no device), plus each fuzz target's seed corpus replayed once;
#   vk suites:    vk_gpu_tests, graph_vk_tests and the open-sky / sun-down cases of
#                 komorebi_physics_tests (the module's real passes) on lavapipe under
#                 synchronization validation.
# Leaks: detected in the unit suites and the fuzz targets (third-party leaks suppressed by name
# in scripts/lsan.supp, none of Komorebi's). The vk suites run with detect_leaks=0: the
# Vulkan loader dlcloses the driver and the layer before LSan looks, so their allocations show
# as "<unknown module>" and cannot be told apart or suppressed. A Vulkan object our code
# forgets is still caught there: the validation layer reports it at vkDestroyDevice and
# GpuTest fails on the message. ASan's other checks and UBSan stay on for them.
# Usage: sanitize.sh [--fuzz-seconds N]  (N > 0 also fuzzes each target for N seconds)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
# Paths under the checkout hash relative, so a clone in another folder reuses ccache's objects.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
build="${KOMOREBI_ASAN_BUILD:-$root/build-asan}"
fuzz_seconds=0
if [ "${1:-}" = "--fuzz-seconds" ]; then fuzz_seconds="$2"; fi
bash "$root/scripts/install-deps.sh"

unit=(graph_unit_tests komorebi_unit_tests profile_tests komorebi_reference_tests komorebi_scene_tests
      komorebi_sun_tests vk_unit_tests walkthrough_unit_tests wind_unit_tests)
gpu=(vk_gpu_tests graph_vk_tests)
physics_filter='OpenSky*:*SunBelowTheHorizon*' # komorebi_physics_tests: the passes end to end, fast
fuzz=(fuzz_gltf_load fuzz_sun_image)

san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -Wno-unknown-warning-option"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_FLAGS="$san -fsanitize=fuzzer-no-link" -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" \
    -DCMAKE_EXE_LINKER_FLAGS="$san" -DKOMOREBI_FUZZ=ON -DKOMOREBI_BUILD_BENCHMARKS=OFF >/dev/null
fi
start=$(date +%s)
ninja -C "$build" -j "$(nproc)" "${unit[@]}" "${gpu[@]}" komorebi_physics_tests "${fuzz[@]}"
echo "sanitize: built in $(( $(date +%s) - start )) s"

export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
logs="$build/sanitize-logs"
rm -rf "$logs" && mkdir -p "$logs"
run_one() { # name command...
  local name="$1"; shift
  if "$@" >"$logs/$name.log" 2>&1; then echo "sanitize: ok   $name"; else echo "sanitize: FAIL $name"; return 1; fi
}
export -f run_one
export logs build
start=$(date +%s)
status=0
printf '%s\n' "${unit[@]}" |
  xargs -P "$(nproc)" -I{} bash -c 'run_one {} "$build/bin/{}" --gtest_brief=1' || status=1
printf '%s\n' "${gpu[@]}" | ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
  xargs -P "$(nproc)" -I{} bash -c 'run_one {} "$build/bin/{}" --gtest_brief=1' || status=1
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" run_one komorebi_physics_tests \
  "$build/bin/komorebi_physics_tests" --gtest_brief=1 --gtest_filter="$physics_filter" || status=1
# The fuzz targets with full allocation stacks, as scripts/fuzz.sh runs them (lsan.supp names
# a third-party frame beyond libstdc++, which the fast unwinder cannot pass).
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" run_one fuzz_gltf_load.corpus "$build/bin/fuzz_gltf_load" -runs=0 "$root/tests/fuzz/corpus/gltf_load" "$root/tests/data" || status=1
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" run_one fuzz_sun_image.corpus "$build/bin/fuzz_sun_image" -runs=0 "$root/tests/fuzz/corpus/sun_image" \
  "$root/tests/data" "$root/samples/assets" || status=1
if [ "$fuzz_seconds" -gt 0 ]; then
  KOMOREBI_FUZZ_SEED="${KOMOREBI_FUZZ_SEED:-1}" bash "$root/scripts/fuzz.sh" "$fuzz_seconds" || status=1
fi
echo "sanitize: ran in $(( $(date +%s) - start )) s"
if [ $status -ne 0 ]; then
  for f in "$logs"/*.log; do
    grep -qE "FAILED|ERROR: |runtime error|SUMMARY" "$f" && { echo "---- $f"; tail -60 "$f"; }
  done
fi
exit $status
