#!/usr/bin/env bash
# README command 2: checks the sources' formatting first (scripts/check-format.sh, so that a
# difference fails in seconds; KOMOREBI_FORMAT_CHECK=0 skips it), builds everything and runs
# the whole ctest suite (unit, vk, golden, stress, bench-smoke tiers) on lavapipe with
# validation and synchronization validation, then the sanitizer step: an ASan + UBSan clang
# build of the fast suites and the fuzz targets (scripts/sanitize.sh), with 30 s of fuzzing
# per target. KOMOREBI_SANITIZE=0 skips that step (e.g. when only ctest arguments are being
# tried).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ "${KOMOREBI_FORMAT_CHECK:-1}" != 0 ]; then
  bash "$root/scripts/install-deps.sh" # clang-format
  bash "$root/scripts/check-format.sh"
fi
bash "$root/scripts/build.sh"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp}"
cd "$root/build"
ctest --output-on-failure -j "$(nproc)" "$@"
if [ "${KOMOREBI_SANITIZE:-1}" != 0 ]; then
  bash "$root/scripts/sanitize.sh" --fuzz-seconds "${KOMOREBI_FUZZ_SECONDS:-30}"
fi
